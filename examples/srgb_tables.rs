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

/// `m^(5/12)` on [lo, hi] by degree-`n` Chebyshev interpolation (nodes
/// `(lo + hi)/2 + (hi − lo)/2 · cos((2i + 1)π/(2n + 2))`), as coefficients of `1, m, …, mⁿ`
/// (monomials in `m` itself, so the vector code needs no `m − lo`; `tests/srgb_exhaustive.rs`
/// bounds the whole estimate).
fn polynomial(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let n = n + 1;
    let nodes: Vec<f64> = (0..n)
        .map(|i| (lo + hi) / 2.0 + (hi - lo) / 2.0 * ((2 * i + 1) as f64 * std::f64::consts::PI / (2 * n) as f64).cos())
        .collect();
    // Solve the Vandermonde system by Gauss–Jordan elimination with partial pivoting.
    let mut a: Vec<Vec<f64>> =
        nodes.iter().map(|&m| (0..n).map(|j| m.powi(j as i32)).chain([m.powf(5.0 / 12.0)]).collect()).collect();
    for c in 0..n {
        let p = (c..n).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs())).unwrap_or(c);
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
    (0..n).map(|i| a[i][n] / a[i][i]).collect()
}

/// `255 · 1.055 · 2^(5e/12) · k` for the octaves `e = −9 ..= −1`, as f32 bit patterns.
fn scale(k: f64) -> Vec<String> {
    (-9..=-1)
        .map(|e| {
            let s = 255.0 * 1.055 * 2f64.powf(5.0 * f64::from(e) / 12.0) * k;
            format!("f32::from_bits(0x{:08x})", (s as f32).to_bits())
        })
        .collect()
}

fn f32_hex(c: f64) -> String {
    format!("f32::from_bits(0x{:08x})", (c as f32).to_bits())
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
    let vector_only = "#[cfg_attr(not(all(target_arch = \"x86_64\", feature = \"simd\")), allow(dead_code, reason = \"x86-64 vector path only\"))]";
    println!("/// `255 · 1.055 · 2^(5e/12)` for the octaves `e = −9 ..= −1` of the AVX-512 estimate");
    println!("/// (`super::x86`): the code value is `SCALE16[e + 9] · m^(5/12) − 255 · 0.055` for");
    println!("/// `x = 2^e · m`, `m` in [1, 2).");
    println!("{vector_only}");
    println!("#[rustfmt::skip]");
    println!("pub(super) static SCALE16: [f32; 9] = [");
    hex_rows(&scale(1.0), 3);
    println!("];");
    println!();
    println!("/// `m^(5/12) ≈ c₀ + c₁·m + c₂·m²` on the 16 segments `[1 + k/16, 1 + (k + 1)/16]` of [1, 2]");
    println!("/// (the top four mantissa bits), `SEG16[j][k]` = `cⱼ` of segment `k`: degree-2 Chebyshev");
    println!("/// interpolation on each, for the AVX-512 estimate (three 16-entry `vpermps` lookups).");
    println!("{vector_only}");
    println!("#[rustfmt::skip]");
    println!("pub(super) static SEG16: [[f32; 16]; 3] = [");
    let seg: Vec<Vec<f64>> =
        (0..16).map(|k| polynomial(1.0 + f64::from(k) / 16.0, 1.0 + f64::from(k + 1) / 16.0, 2)).collect();
    for j in 0..3 {
        println!("    [");
        hex_rows(&seg.iter().map(|c| f32_hex(c[j])).collect::<Vec<_>>(), 4);
        println!("    ],");
    }
    println!("];");
    println!();
    let poly = polynomial(1.0, 2.0, 6);
    let lead = poly[6];
    println!("/// `255 · 1.055 · 2^(5e/12) · c₆` for the octaves `e = −9 ..= −1` of the AVX2 estimate");
    println!("/// (`super::x86`), `c₆` the m⁶ coefficient of the degree-6 Chebyshev interpolation of");
    println!("/// `m^(5/12)` on [1, 2]: the code value is `SCALE8[e + 9] · (m⁶ + Σ POLY8[j]·mʲ) − 255 · 0.055`.");
    println!("{vector_only}");
    println!("#[rustfmt::skip]");
    println!("pub(super) static SCALE8: [f32; 9] = [");
    hex_rows(&scale(lead), 3);
    println!("];");
    println!();
    println!("/// That interpolation's coefficients of `1, m, …, m⁵` over its m⁶ coefficient (see `SCALE8`):");
    println!("/// Horner's first step is then an addition.");
    println!("{vector_only}");
    println!("#[rustfmt::skip]");
    println!("pub(super) static POLY8: [f32; 6] = [");
    hex_rows(&poly[..6].iter().map(|&c| f32_hex(c / lead)).collect::<Vec<_>>(), 3);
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
