//! The f32 sRGB encoder against the f64 reference: the exact same byte for every f32.
//!
//! - `encoders_match_the_reference_near_every_code_boundary` (debug, every run): 257
//!   patterns on each side of each of the 255 code boundaries, a stride through all of
//!   [0, 1], and the special values. Fast enough for a debug build.
//! - `encoders_match_the_reference_for_every_f32_in_0_1` (`#[ignore]`d; CI runs it with
//!   `cargo test --release --test srgb_exhaustive -- --ignored` in `.ci/embedded-check`):
//!   all 1 065 353 217 bit patterns from 0 to 1, through the scalar encoder and both batch
//!   encoders; it also measures the worst ulp error of the continuous `encode`/`decode`.

use phong::Rgb;
use phong::srgb::{self, Srgb8, encode_rgb8, encode_rgba8, reference};

/// The scalar path, `Srgb8::from_linear`, and both batch encoders on `xs`, each against the
/// reference byte; the failure message prints the input's bits and both bytes.
fn check_all_encoders(xs: &[f32]) {
    let n = xs.len();
    // Three different channel orders so every position of a pixel sees every input.
    let g: Vec<f32> = xs.iter().rev().copied().collect();
    let b: Vec<f32> = (0..n).map(|i| xs[(i + n / 2) % n]).collect();
    let mut rgb = vec![0u8; 3 * n];
    let mut rgba = vec![0u8; 4 * n];
    encode_rgb8(xs, &g, &b, &mut rgb).unwrap();
    encode_rgba8(xs, &g, &b, 0xA5, &mut rgba).unwrap();
    for i in 0..n {
        let want = [xs[i], g[i], b[i]].map(reference::encode_u8);
        let scalar = srgb::encode_u8(xs[i]);
        if scalar != want[0] {
            panic!("encode_u8({:e} = 0x{:08x}) = {scalar}, reference {}", xs[i], xs[i].to_bits(), want[0]);
        }
        let px = Srgb8::from_linear(Rgb::new(xs[i], g[i], b[i]));
        let got = [
            [px.r, px.g, px.b],
            [rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]],
            [rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]],
        ];
        for (what, got) in ["Srgb8::from_linear", "encode_rgb8", "encode_rgba8"].iter().zip(got) {
            if got != want {
                panic!(
                    "{what}: inputs {:?} (bits {:08x?}): got {got:?}, reference {want:?}",
                    [xs[i], g[i], b[i]],
                    [xs[i], g[i], b[i]].map(f32::to_bits)
                );
            }
        }
        assert_eq!(rgba[4 * i + 3], 0xA5, "alpha byte at pixel {i}");
    }
}

/// The first f32 of each code (from the reference, by bisection on the bit patterns).
fn boundaries() -> Vec<u32> {
    (1..=255u8)
        .map(|k| {
            let (mut lo, mut hi) = (0u32, 1.0f32.to_bits());
            while hi - lo > 1 {
                let mid = lo + (hi - lo) / 2;
                if reference::encode_u8(f32::from_bits(mid)) >= k { hi = mid } else { lo = mid }
            }
            hi
        })
        .collect()
}

#[test]
fn encoders_match_the_reference_near_every_code_boundary() {
    let mut xs = Vec::new();
    for t in boundaries() {
        xs.extend((t - 128..=t + 128).map(f32::from_bits));
    }
    // A stride through every exponent of [0, 1].
    xs.extend((0..=1.0f32.to_bits()).step_by(4099).map(f32::from_bits));
    // Specials: the clamps and NaN (0), both zeros, subnormals, the knee of the curve.
    xs.extend([
        0.0,
        -0.0,
        1.0,
        f32::from_bits(0x3f7f_ffff),
        f32::from_bits(1),
        f32::MIN_POSITIVE,
        0.003_130_8,
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        -1.0,
        -f32::MIN_POSITIVE,
        1.000_001,
        2.0,
        f32::MAX,
        f32::MIN,
    ]);
    check_all_encoders(&xs);
    for (x, want) in
        [(f32::NAN, 0), (-1.0, 0), (f32::NEG_INFINITY, 0), (2.0, 255), (f32::INFINITY, 255), (f32::MAX, 255)]
    {
        assert_eq!(srgb::encode_u8(x), want, "encode_u8({x})");
    }
}

/// Largest distance in ulps between `a` and `b` (both finite and non-negative).
fn ulps(a: f32, b: f32) -> u32 {
    a.to_bits().abs_diff(b.to_bits())
}

#[test]
#[ignore = "exhaustive: ~1.07e9 inputs, run in release by .ci/embedded-check"]
fn encoders_match_the_reference_for_every_f32_in_0_1() {
    const CHUNK: u32 = 1 << 16;
    let end = 1.0f32.to_bits() + 1;
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get()) as u32;
    let worst = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                s.spawn(move || {
                    let (mut enc, mut dec) = ((0u32, 0.0f32), (0u32, 0.0f32));
                    let mut start = t * CHUNK;
                    while start < end {
                        let xs: Vec<f32> = (start..(start + CHUNK).min(end)).map(f32::from_bits).collect();
                        check_all_encoders(&xs);
                        for &x in &xs {
                            let e = ulps(srgb::encode(x), reference::encode(x));
                            let d = ulps(srgb::decode(x), reference::decode(x));
                            if e > enc.0 {
                                enc = (e, x);
                            }
                            if d > dec.0 {
                                dec = (d, x);
                            }
                        }
                        start += threads * CHUNK;
                    }
                    (enc, dec)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).fold(((0, 0.0), (0, 0.0)), |a, b| {
            (if b.0.0 > a.0.0 { b.0 } else { a.0 }, if b.1.0 > a.1.0 { b.1 } else { a.1 })
        })
    });
    println!(
        "encode: worst {} ulps at x = {:e}; decode: worst {} ulps at c = {:e}",
        worst.0.0, worst.0.1, worst.1.0, worst.1.1
    );
    // The continuous f32 curves: the bound their docs state.
    assert!(worst.0.0 <= 4, "encode: {} ulps at {:e}", worst.0.0, worst.0.1);
    assert!(worst.1.0 <= 8, "decode: {} ulps at {:e}", worst.1.0, worst.1.1);
}
