//! Prints `src/srgb/tables.rs`: the two tables of the f32 sRGB conversions, computed from
//! the f64 reference curve (`phong::srgb::reference`).
//!
//! `cargo run --example srgb_tables > src/srgb/tables.rs` regenerates the file; CI runs it
//! and checks that the committed file is what it prints. The crate's unit tests check every
//! entry against the reference independently of this program.

use phong::srgb::reference;

/// The smallest f32 in [0, 1] whose reference code is at least `k` (k in 1..=255): a binary
/// search over the bit patterns, which are ordered like the values for non-negative floats,
/// on a step function that never decreases (checked exhaustively by the tests).
fn threshold(k: u8) -> f32 {
    let (mut lo, mut hi) = (0u32, 1.0f32.to_bits()); // code(lo) < k ≤ code(hi)
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if reference::encode_u8(f32::from_bits(mid)) >= k { hi = mid } else { lo = mid }
    }
    f32::from_bits(hi)
}

/// The reference's code before rounding, `255·encode(x)`, in f64.
fn code_value(bits: u32) -> f64 {
    let x = f64::from(f32::from_bits(bits));
    255.0 * if x <= 0.003_130_8 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 }
}

/// The segment estimate's table: for each of the 104 segments of [2⁻¹³, 1) (13 octaves × 8,
/// by the float's exponent and top 3 mantissa bits), a line `a(t) = bias·2⁻⁸ + scale·t·2⁻¹⁶`
/// over the next 8 mantissa bits `t`, fitted to the code value at both ends of every
/// sub-interval of `t` (the code value is monotone, so those are its extremes). Returns the
/// packed entries `bias << 16 | scale` and the worst error in codes.
fn segments() -> (Vec<u32>, f64) {
    let min_bits = (127 - 13) << 23;
    let mut entries = Vec::new();
    let mut worst = 0.0f64;
    for i in 0..104u32 {
        let start = min_bits + (i << 20);
        let ends = |j: u32| (code_value(start + (j << 12)), code_value(start + (j << 12) + 4095));
        let mid = |j: u32| {
            let (lo, hi) = ends(j);
            (lo + hi) / 2.0
        };
        let slope = (mid(255) - mid(0)) / 255.0;
        let scale = (slope * 65536.0).round();
        // Centre the line between the deviations above and below it.
        let (mut above, mut below) = (f64::MIN, f64::MAX);
        for j in 0..256 {
            let (lo, hi) = ends(j);
            let line = scale / 65536.0 * f64::from(j);
            above = above.max(hi - line);
            below = below.min(lo - line);
        }
        let bias = ((above + below) / 2.0 * 256.0).round();
        assert!((0.0..65536.0).contains(&bias) && (0.0..65536.0).contains(&scale), "segment {i} does not pack");
        for j in 0..256 {
            let (lo, hi) = ends(j);
            let a = bias / 256.0 + scale / 65536.0 * f64::from(j);
            worst = worst.max((a - lo).abs()).max((a - hi).abs());
        }
        entries.push(((bias as u32) << 16) | scale as u32);
    }
    (entries, worst)
}

fn main() {
    println!("//! Tables of the f32 sRGB conversions, generated from the f64 reference curve by");
    println!("//! `cargo run --example srgb_tables > src/srgb/tables.rs`; do not edit by hand.");
    println!("//! `src/srgb/fast.rs` tests every threshold against the reference, `src/srgb/mod.rs` every");
    println!("//! decoded value; `tests/srgb_exhaustive.rs` tests the segments on every f32 they cover.");
    println!();
    println!("/// `THRESHOLDS[k]` (k in 1..=255) is the smallest f32 whose nearest 8-bit sRGB code is");
    println!("/// at least `k`; `THRESHOLDS[0] = 0` and `THRESHOLDS[256] = +∞` (no input reaches 256).");
    println!("#[rustfmt::skip]");
    println!("pub(super) static THRESHOLDS: [f32; 257] = [");
    let mut row = Vec::new();
    row.push("0.0".to_string());
    for k in 1..=255u8 {
        row.push(format!("f32::from_bits(0x{:08x})", threshold(k).to_bits()));
    }
    row.push("f32::INFINITY".to_string());
    for chunk in row.chunks(4) {
        println!("    {},", chunk.join(", "));
    }
    println!("];");
    println!();
    let (segments, worst) = segments();
    assert!(worst < 0.25, "segment estimate off by {worst} codes");
    println!("/// The segment estimate of `super::fast::encode_u8`: entry `i` covers the f32 bit patterns");
    println!("/// `2⁻¹³ + i·2²⁰ ..` (exponent and top 3 mantissa bits); `bias << 16 | scale` give the code");
    println!(
        "/// value `bias·2⁻⁸ + scale·t·2⁻¹⁶` at the next 8 mantissa bits `t`, within {:.3} codes.",
        (worst * 1000.0).ceil() / 1000.0
    );
    println!("#[rustfmt::skip]");
    println!("pub(super) static SEGMENTS: [u32; 104] = [");
    let hex: Vec<String> = segments.iter().map(|e| format!("0x{e:08x}")).collect();
    for chunk in hex.chunks(8) {
        println!("    {},", chunk.join(", "));
    }
    println!("];");
    println!();
    println!("/// `DECODED[k]` is code `k` decoded: the f64 curve at `k / 255`, rounded once to f32.");
    println!("#[rustfmt::skip]");
    println!("pub(super) static DECODED: [f32; 256] = [");
    let decoded: Vec<String> =
        (0..=255u8).map(|k| format!("f32::from_bits(0x{:08x})", reference::decode_u8(k).to_bits())).collect();
    for chunk in decoded.chunks(4) {
        println!("    {},", chunk.join(", "));
    }
    println!("];");
}
