//! The f32 sRGB encoder against the f64 reference: the exact same byte for every f32.
//!
//! - `encoders_match_the_reference_near_every_code_boundary` (debug, every run): 257
//!   patterns on each side of each of the 255 code boundaries, a stride through all of
//!   [0, 1], and the special values. Fast enough for a debug build.
//! - `encoders_match_the_reference_for_every_f32_in_0_1` (`#[ignore]`d; CI runs it with
//!   `cargo test --release --test srgb_exhaustive -- --ignored` in `.ci/embedded-check`):
//!   all 1 065 353 217 bit patterns from 0 to 1, through the scalar encoder and both batch
//!   encoders on every loop (AVX-512, AVX2 forced, portable: whichever this CPU has); it also
//!   measures the worst error of the batch loops' estimate (which their exactness argument
//!   bounds) and the worst ulp error of the continuous `encode`/`decode`.

use phong::Rgb;
use phong::batch::Loop;
use phong::srgb::{self, Srgb8, encode_rgb8_on, encode_rgba8_on, reference};

/// Every loop the batch encoders have: the best here, AVX2 forced (on an AVX-512 machine),
/// and the portable one-value-at-a-time loop.
const LOOPS: [Loop; 3] = [Loop::Auto, Loop::Avx2, Loop::Portable];

/// The scalar path, `Srgb8::from_linear`, and both batch encoders on every loop, each
/// against the reference byte; the failure message prints the input's bits and both bytes.
fn check_all_encoders(xs: &[f32]) {
    let n = xs.len();
    let want_x: Vec<u8> = xs.iter().map(|&x| reference::encode_u8(x)).collect();
    // Three different channel orders so every position of a pixel sees every input.
    let (gi, bi) = (|i: usize| n - 1 - i, |i: usize| (i + n / 2) % n);
    let g: Vec<f32> = (0..n).map(|i| xs[gi(i)]).collect();
    let b: Vec<f32> = (0..n).map(|i| xs[bi(i)]).collect();
    let mut outs = Vec::new();
    for which in LOOPS {
        let mut rgb = vec![0u8; 3 * n];
        let mut rgba = vec![0u8; 4 * n];
        encode_rgb8_on(which, xs, &g, &b, &mut rgb).unwrap();
        encode_rgba8_on(which, xs, &g, &b, 0xA5, &mut rgba).unwrap();
        outs.push((which, rgb, rgba));
    }
    for i in 0..n {
        let want = [want_x[i], want_x[gi(i)], want_x[bi(i)]];
        let inputs = [xs[i], g[i], b[i]];
        let scalar = srgb::encode_u8(xs[i]);
        if scalar != want[0] {
            panic!("encode_u8({:e} = 0x{:08x}) = {scalar}, reference {}", xs[i], xs[i].to_bits(), want[0]);
        }
        let px = Srgb8::from_linear(Rgb::new(xs[i], g[i], b[i]));
        let fail = |what: &str, got: [u8; 3]| {
            panic!(
                "{what}: inputs {inputs:?} (bits {:08x?}): got {got:?}, reference {want:?}",
                inputs.map(f32::to_bits)
            )
        };
        if [px.r, px.g, px.b] != want {
            fail("Srgb8::from_linear", [px.r, px.g, px.b]);
        }
        for (which, rgb, rgba) in &outs {
            if rgb[3 * i..3 * i + 3] != want {
                fail(&format!("encode_rgb8 on {which:?}"), [rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]]);
            }
            if rgba[4 * i..4 * i + 3] != want {
                fail(&format!("encode_rgba8 on {which:?}"), [rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]]);
            }
            assert_eq!(rgba[4 * i + 3], 0xA5, "alpha byte at pixel {i} on {which:?}");
        }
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

/// How far the AVX-512 and the AVX2 loops' estimates of `255·encode(x)` are from the f64 code
/// value, in codes (0 where there is no vector loop to measure).
fn estimate_error(x: f32) -> [f64; 2] {
    #[cfg(all(target_arch = "x86_64", feature = "simd", feature = "std"))]
    {
        let xd = f64::from(x);
        let exact = 255.0 * if xd <= 0.003_130_8 { 12.92 * xd } else { 1.055 * xd.powf(1.0 / 2.4) - 0.055 };
        srgb::vector_estimate(x).map(|e| (e - exact).abs())
    }
    #[cfg(not(all(target_arch = "x86_64", feature = "simd", feature = "std")))]
    {
        let _ = x;
        [0.0; 2]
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
                    let mut est = [(0.0f64, 0.0f32); 2];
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
                            for (worst, e) in est.iter_mut().zip(estimate_error(x)) {
                                if e > worst.0 {
                                    *worst = (e, x);
                                }
                            }
                        }
                        start += threads * CHUNK;
                    }
                    (enc, dec, est)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).fold(((0, 0.0), (0, 0.0), [(0.0, 0.0); 2]), |a, b| {
            (
                if b.0.0 > a.0.0 { b.0 } else { a.0 },
                if b.1.0 > a.1.0 { b.1 } else { a.1 },
                [0, 1].map(|i| if b.2[i].0 > a.2[i].0 { b.2[i] } else { a.2[i] }),
            )
        })
    });
    // The sure test of src/srgb/x86.rs needs each estimate within 2⁻¹² codes, less the last
    // two roundings (to f32 and to an integer, less than 2⁻¹⁶ codes together).
    let need = 2f64.powi(-12) - 2f64.powi(-16);
    for (name, (e, x)) in ["AVX-512", "AVX2"].into_iter().zip(worst.2) {
        println!("{name} vector estimate: worst {e:.3e} codes at x = {x:e}");
        assert!(e < need, "{name} vector estimate off by {e:e} codes at {x:e} (needs < {need:e})");
    }
    println!(
        "encode: worst {} ulps at x = {:e}; decode: worst {} ulps at c = {:e}",
        worst.0.0, worst.0.1, worst.1.0, worst.1.1
    );
    // The continuous f32 curves: the bound their docs state.
    assert!(worst.0.0 <= 4, "encode: {} ulps at {:e}", worst.0.0, worst.0.1);
    assert!(worst.1.0 <= 8, "decode: {} ulps at {:e}", worst.1.0, worst.1.1);
}
