//! The material-level API: the energy check and rescale, the combined sampler's estimate
//! of the albedo, and the f32 API against its f64 twin.

mod brdf_common;

use brdf_common::*;
use glam::{DVec3, Vec3};
use phong::Rgb;
use phong::brdf::{self as b32, BlinnPhongNorm, Brdf, BrdfError, SpecularLobe, check_energy, conserve_energy};
use phong::f64::brdf as b64;
use proptest::prelude::*;

#[test]
fn energy_check_names_the_channel_and_new_refuses() {
    let e = check_energy(Rgb::new(0.5, 0.5, 0.9), Rgb::new(0.5, 0.4, 0.2)).unwrap_err();
    assert_eq!((e.channel(), e.diffuse(), e.specular()), ("b", 0.9, 0.2));
    // r: 0.5 + 0.5 = 1 exactly is allowed.
    assert!(check_energy(Rgb::new(0.5, 0.5, 0.5), Rgb::new(0.5, 0.4, 0.2)).is_ok());
    let err = Brdf::new(Rgb::new(0.5, 0.5, 0.9), Rgb::new(0.5, 0.4, 0.2), 10.0, SpecularLobe::default()).unwrap_err();
    assert_eq!(err, BrdfError::Energy(e));
    let err = Brdf::new(Rgb::new(0.5, f32::NAN, 0.5), Rgb::BLACK, 10.0, SpecularLobe::default()).unwrap_err();
    assert!(matches!(err, BrdfError::Parameter(p) if p.field() == "diffuse.g"), "{err:?}");
    let err = Brdf::new(Rgb::BLACK, Rgb::BLACK, f32::INFINITY, SpecularLobe::default()).unwrap_err();
    assert!(matches!(err, BrdfError::Parameter(p) if p.field() == "shininess"), "{err:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, rng_seed: proptest::test_runner::RngSeed::Fixed(0x656e_6572), failure_persistence: None, ..ProptestConfig::default() })]

    /// The rescale always passes the check, keeps the hue (one common factor), touches
    /// nothing that already passed, and puts the brightest channel at 1 (to rounding).
    #[test]
    fn rescale_passes_the_check_and_keeps_the_hue(
        kd in proptest::array::uniform3(0.0f32..4.0), ks in proptest::array::uniform3(0.0f32..4.0),
    ) {
        let (kd, ks) = (Rgb::new(kd[0], kd[1], kd[2]), Rgb::new(ks[0], ks[1], ks[2]));
        let (kd2, ks2) = conserve_energy(kd, ks);
        prop_assert!(check_energy(kd2, ks2).is_ok(), "{:?} {:?} → {:?} {:?}", kd, ks, kd2, ks2);
        let s = (kd + ks).max_channel();
        if s <= 1.0 {
            prop_assert_eq!((kd2, ks2), (kd, ks));
        } else {
            prop_assert!(((kd2 + ks2).max_channel() - 1.0).abs() < 4.0 * f32::EPSILON);
            for (a, b) in [(kd.r, kd2.r), (kd.g, kd2.g), (kd.b, kd2.b), (ks.r, ks2.r), (ks.g, ks2.g), (ks.b, ks2.b)] {
                prop_assert!((b - a / s).abs() <= 4.0 * f32::EPSILON * (a / s).max(f32::MIN_POSITIVE), "{} → {} (s = {})", a, b, s);
            }
        }
    }

    /// The f32 API against the f64 twin (same source): relative agreement to the f32
    /// rounding of the inputs, amplified n-fold by the power.
    #[test]
    fn f32_matches_the_f64_twin(
        a in (0.0f64..1.0, 0.0f64..1.0), b in (0.0f64..1.0, 0.0f64..1.0), n in 0.0f32..300.0,
    ) {
        let up = |d: DVec3| DVec3::new(d.x, d.y, d.z.abs()).as_vec3();
        let (l, v) = (up(sphere_dir([a.0, a.1])), up(sphere_dir([b.0, b.1])));
        let (l64, v64, n64) = (l.as_dvec3(), v.as_dvec3(), f64::from(n));
        let pairs = [
            (b32::modified_phong(Vec3::Z, l, v, n), b64::modified_phong(DVec3::Z, l64, v64, n64)),
            (b32::blinn_phong(Vec3::Z, l, v, n, BlinnPhongNorm::Exact), b64::blinn_phong(DVec3::Z, l64, v64, n64, b64::BlinnPhongNorm::Exact)),
            (b32::modified_phong_pdf(Vec3::Z, l, v, n), b64::modified_phong_pdf(DVec3::Z, l64, v64, n64)),
            (b32::blinn_phong_pdf(Vec3::Z, l, v, n), b64::blinn_phong_pdf(DVec3::Z, l64, v64, n64)),
        ];
        for (i, (x, y)) in pairs.into_iter().enumerate() {
            // The f32 cosine is off by a few ulps absolute; x^n turns that into
            // n·(ulps)/cos relative: bound it with cos ≥ 0.05, or absolutely below.
            let tol = (n64 + 16.0) * 2e-6 * y.abs() + 1e-6;
            prop_assert!((f64::from(x) - y).abs() < tol, "#{}: L = {}, V = {}, n = {}: f32 {} vs f64 {}", i, l, v, n, x, y);
        }
    }
}

/// The combined sampler is an unbiased estimator of the albedo: the mean of
/// `weight = f_r·(N·L)/pdf` over 40 000 samples (fixed seed) agrees with the quadrature of
/// `f_r·(N·L)` within 5 standard errors of the mean (the sample standard deviation / √N)
/// plus 1e-4 for the quadrature.
#[test]
fn combined_sampler_estimates_the_albedo() {
    const N: usize = 40_000;
    let v = DVec3::new(0.5, 0.0, 0.75f64.sqrt());
    for (seed, lobe, lobe64, n) in [
        (1, SpecularLobe::ModifiedPhong, b64::SpecularLobe::ModifiedPhong, 40.0),
        (
            2,
            SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact),
            b64::SpecularLobe::BlinnPhong(b64::BlinnPhongNorm::Exact),
            80.0,
        ),
        (3, SpecularLobe::ModifiedPhong, b64::SpecularLobe::ModifiedPhong, 0.0),
    ] {
        let m = Brdf::new(Rgb::new(0.6, 0.3, 0.1), Rgb::splat(0.35), n, lobe).unwrap();
        let m64 = b64::Brdf::new(phong::f64::Rgb::new(0.6, 0.3, 0.1), phong::f64::Rgb::splat(0.35), n.into(), lobe64)
            .unwrap();
        let want = hemisphere_integral(resolution(n.into()), |l| m64.eval(DVec3::Z, l, v).r * l.z);
        let mut r = rng(seed);
        let (mut sum, mut sum2) = (0.0, 0.0);
        for _ in 0..N {
            let w = m.sample(Vec3::Z, v.as_vec3(), uniforms(&mut r)).map_or(0.0, |s| f64::from(s.weight().r));
            sum += w;
            sum2 += w * w;
        }
        let mean = sum / N as f64;
        let se = ((sum2 / N as f64 - mean * mean) / N as f64).sqrt();
        println!("{lobe:?}, n = {n}: MC albedo {mean:.5} ± {se:.5}, quadrature {want:.5}");
        assert!((mean - want).abs() < 5.0 * se + 1e-4, "{lobe:?}, n = {n}: MC {mean} ± {se}, quadrature {want}");
    }
}

#[test]
fn rescaling_handles_sums_that_overflow() {
    // Regression: kd + ks = 2e38 + 2e38 overflowed to ∞ and `conserve_energy` (and so
    // `Brdf::new_rescaled`) returned the material unchanged, far from conserving energy.
    let (kd, ks) = conserve_energy(Rgb::splat(2e38), Rgb::splat(2e38));
    assert_eq!((kd, ks), (Rgb::splat(0.5), Rgb::splat(0.5)));
    let m =
        Brdf::new_rescaled(Rgb::new(3e38, 1.0, 0.0), Rgb::new(3e38, 2.0, 1e38), 10.0, SpecularLobe::default()).unwrap();
    assert!(check_energy(m.diffuse(), m.specular()).is_ok(), "{m:?}");
    assert_eq!((m.diffuse().r, m.specular().r), (0.5, 0.5));
    // Huge but not overflowing: divided by s, not multiplied by a subnormal 1/s.
    // (1/s ≈ 3.2e-39 is subnormal here.)
    let (kd, ks) = conserve_energy(Rgb::new(3e38, 0.0, 0.0), Rgb::new(1e37, 0.0, 0.0));
    assert!(check_energy(kd, ks).is_ok(), "{kd:?} {ks:?}");
    let want = 3e38_f64 / (3e38_f64 + 1e37_f64);
    assert!((f64::from(kd.r) - want).abs() <= 1e-7 && (f64::from(kd.r + ks.r) - 1.0).abs() <= 2e-7, "{kd:?} {ks:?}");
}

#[test]
fn specular_probability_is_the_channel_mean_not_luminance() {
    // The documented weight (docs/brdf.md, "Combined sampler"): channel means, 0.5 here;
    // Mitsuba 0.6's luminance weight would be 0.4657.
    let m = Brdf::new(Rgb::new(0.5, 0.3, 0.1), Rgb::new(0.2, 0.3, 0.4), 10.0, SpecularLobe::ModifiedPhong).unwrap();
    assert!((m.specular_probability() - 0.5).abs() < 1e-7, "{}", m.specular_probability());
}
