//! Prints `src/srgb/tables.rs`: the tables and constants of the f32 sRGB conversions,
//! computed from the f64 reference curve (`phong::srgb::reference`).
//!
//! `cargo run --example srgb_tables > src/srgb/tables.rs` regenerates the file; CI runs it
//! and checks that the committed file is what it prints. The crate's unit tests check every
//! entry against the reference independently of this program.

use phong::srgb::reference;

/// Where the bucket table starts: 2⁻¹³, below which every input encodes to 0 (code value
/// 3294.6 · 2⁻¹³ = 0.40).
const BUCKET_MIN: u32 = (127 - 13) << 23;

/// The smallest f32 in [0, 1] whose reference code is at least `k` (k in 1..=255): a binary
/// search over the bit patterns, which are ordered like the values for non-negative floats,
/// on a step function that never decreases (checked exhaustively by the tests).
fn threshold(k: u8) -> u32 {
    let (mut lo, mut hi) = (0u32, 1.0f32.to_bits()); // code(lo) < k ≤ code(hi)
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if reference::encode_u8(f32::from_bits(mid)) >= k { hi = mid } else { lo = mid }
    }
    hi
}

/// The bucket table: bucket `i` holds the f32 bit patterns `BUCKET_MIN + i·2¹⁶ ..` (2¹⁶
/// consecutive floats). Two code boundaries are at least 100 925 patterns apart (at
/// x ≈ 0.506, asserted here), so a bucket holds at most one: with `base` the code of its
/// first float and `t` the offset of the boundary in it (2¹⁶ if none), the entry is
/// `(base << 16) + 2¹⁶ − t`, and the code of the float at offset `o` is `(entry + o) >> 16`
/// (`base + 1` exactly when `o ≥ t`). Returns the entries and the closest two boundaries.
fn buckets() -> (Vec<u32>, u32) {
    let bounds: Vec<u32> = (1..=255u8).map(threshold).collect();
    let closest = bounds.windows(2).map(|w| w[1] - w[0]).min().unwrap_or(0);
    assert!(closest > 1 << 16, "two code boundaries within one bucket");
    let n = (1.0f32.to_bits() - BUCKET_MIN) >> 16;
    let entries = (0..n)
        .map(|i| {
            let start = BUCKET_MIN + (i << 16);
            let base = u32::from(reference::encode_u8(f32::from_bits(start)));
            let t = bounds.iter().find(|&&b| b > start && b < start + (1 << 16)).map_or(1 << 16, |&b| b - start);
            (base << 16) + (1 << 16) - t
        })
        .collect();
    (entries, closest)
}

/// `m^(5/12)` on [1, 2] by degree-6 Chebyshev interpolation, as coefficients of `1, m, …, m⁶`
/// (monomials in `m` itself, so the vector code needs no `m − 1`: measured within 4.5e-7
/// relative in f32 Horner, `tests/srgb_exhaustive.rs` bounds the whole estimate).
fn polynomial() -> Vec<f64> {
    const N: usize = 7;
    let nodes: Vec<f64> =
        (0..N).map(|i| 1.5 + 0.5 * ((2 * i + 1) as f64 * std::f64::consts::PI / (2 * N) as f64).cos()).collect();
    // Solve the Vandermonde system by Gauss–Jordan elimination with partial pivoting.
    let mut a: Vec<Vec<f64>> =
        nodes.iter().map(|&m| (0..N).map(|j| m.powi(j as i32)).chain([m.powf(5.0 / 12.0)]).collect()).collect();
    for c in 0..N {
        let p = (c..N).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs())).unwrap_or(c);
        a.swap(c, p);
        let pivot = a[c].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != c {
                let f = row[c] / pivot[c];
                for (x, p) in row.iter_mut().zip(&pivot).skip(c) {
                    *x -= f * p;
                }
            }
        }
    }
    (0..N).map(|i| a[i][N] / a[i][i]).collect()
}

fn hex_rows(values: &[String], per_row: usize) {
    for chunk in values.chunks(per_row) {
        println!("    {},", chunk.join(", "));
    }
}

fn main() {
    println!("//! Tables of the f32 sRGB conversions, generated from the f64 reference curve by");
    println!("//! `cargo run --example srgb_tables > src/srgb/tables.rs`; do not edit by hand.");
    println!("//! `src/srgb/fast.rs` tests every bucket against the reference, `src/srgb/mod.rs` every");
    println!("//! decoded value; `tests/srgb_exhaustive.rs` tests all of them on every f32 in [0, 1].");
    println!();
    let (buckets, closest) = buckets();
    println!("/// The exact encoder's buckets (`super::fast::encode_u8`): entry `i` covers the 2¹⁶ f32 bit");
    println!("/// patterns from `2⁻¹³ + i·2¹⁶`; `(entry + low 16 bits) >> 16` is the nearest code. Two code");
    println!("/// boundaries are at least {closest} patterns apart, so each bucket holds at most one.");
    println!("#[rustfmt::skip]");
    println!("pub(super) static BUCKETS: [u32; {}] = [", buckets.len());
    hex_rows(&buckets.iter().map(|e| format!("0x{e:08x}")).collect::<Vec<_>>(), 8);
    println!("];");
    println!();
    println!("/// `255 · 1.055 · 2^(5e/12)` for the octaves `e = −9 ..= −1` of the vector estimate");
    println!("/// (`super::x86`): the code value is `SCALE[e + 9] · m^(5/12) − 255 · 0.055` for");
    println!("/// `x = 2^e · m`, `m` in [1, 2).");
    println!(
        "#[cfg_attr(not(all(target_arch = \"x86_64\", feature = \"simd\")), allow(dead_code, reason = \"x86-64 vector path only\"))]"
    );
    println!("#[rustfmt::skip]");
    println!("pub(super) static SCALE: [f32; 9] = [");
    let scale: Vec<String> = (-9..=-1)
        .map(|e| {
            format!(
                "f32::from_bits(0x{:08x})",
                ((255.0 * 1.055 * 2f64.powf(5.0 * f64::from(e) / 12.0)) as f32).to_bits()
            )
        })
        .collect();
    hex_rows(&scale, 3);
    println!("];");
    println!();
    println!("/// `m^(5/12) ≈ Σ POLY[j]·mʲ` on [1, 2]: degree-6 Chebyshev interpolation (nodes");
    println!("/// `1.5 + ½·cos((2i + 1)π/14)`).");
    println!(
        "#[cfg_attr(not(all(target_arch = \"x86_64\", feature = \"simd\")), allow(dead_code, reason = \"x86-64 vector path only\"))]"
    );
    println!("#[rustfmt::skip]");
    println!("pub(super) static POLY: [f32; 7] = [");
    let poly: Vec<String> =
        polynomial().iter().map(|&c| format!("f32::from_bits(0x{:08x})", (c as f32).to_bits())).collect();
    hex_rows(&poly, 4);
    println!("];");
    println!();
    println!("/// `DECODED[k]` is code `k` decoded: the f64 curve at `k / 255`, rounded once to f32.");
    println!("#[rustfmt::skip]");
    println!("pub(super) static DECODED: [f32; 256] = [");
    let decoded: Vec<String> =
        (0..=255u8).map(|k| format!("f32::from_bits(0x{:08x})", reference::decode_u8(k).to_bits())).collect();
    hex_rows(&decoded, 4);
    println!("];");
}
