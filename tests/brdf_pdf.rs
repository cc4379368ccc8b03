//! The pdfs of the BRDF samplers: they integrate to the probability that the sampler
//! returns a direction (1 where the whole lobe is above the horizon), they agree with
//! the samplers, they are > 0 wherever the BRDF is, and the samplers' directions are unit
//! vectors above the surface.
//!
//! The quadratures run on the f64 twin (`phong::f64::brdf`, the same source), so their
//! error is the quadrature's, not f32 rounding.

mod brdf_common;

use brdf_common::*;
use glam::{DVec3, Vec3};
use phong::Rgb;
use phong::brdf::{self as b32, BlinnPhongNorm};
use phong::f64::brdf as b64;
use proptest::prelude::*;

/// The viewer at polar angle `theta` in the xz plane, for N = +Z.
fn viewer(theta: f64) -> DVec3 {
    DVec3::new(theta.sin(), 0.0, theta.cos())
}

/// Quadrature tolerance. The 2D rule (`hemisphere_integral` at `resolution(n)`: ≥ 12
/// Gauss–Legendre nodes per lobe width) is measured against the closed forms at V = N to
/// 2e-9 (printed). For a tilted viewer the reference is the 1D Simpson integral of the
/// sampler's acceptance probability, whose integrand has a kink (where a whole azimuth
/// circle of the lobe clears the horizon) and so converges only as O(h): measured
/// difference ≤ 3e-5 (printed). 1e-4 leaves a margin of 3 and still catches a constant off by
/// 0.01 %: a wrong `n+1` (vs `n+2`) is off by 1/(n+2) ≥ 0.1 % for every n ≤ 1000.
const QUAD_TOL: f64 = 1e-4;

// n = 1000 needs 500 × 1000 nodes: one viewer only, to keep the debug run short.
const SWEEP: [f64; 7] = [0.0, 0.5, 1.0, 4.0, 20.0, 100.0, 1000.0];
const VIEWS_DEG: [f64; 4] = [0.0, 30.0, 60.0, 80.0];

fn views(n: f64) -> &'static [f64] {
    if n > 100.0 { &[60.0] } else { &VIEWS_DEG }
}

#[test]
fn cosine_pdf_integrates_to_one() {
    let total = hemisphere_integral(96, |l| b64::cosine_pdf(DVec3::Z, l));
    println!("cosine: |∫ pdf − 1| = {:.3e}", (total - 1.0).abs());
    assert!((total - 1.0).abs() < QUAD_TOL, "∫ cos θ/π dω = {total}, expected 1");
}

#[test]
fn modified_phong_pdf_integrates_to_its_acceptance_probability() {
    let (mut worst, mut worst_closed): (f64, f64) = (0.0, 0.0);
    for n in SWEEP {
        for &deg in views(n) {
            let v = viewer(deg.to_radians());
            let total = hemisphere_integral(resolution(n), |l| b64::modified_phong_pdf(DVec3::Z, l, v, n));
            // The lobe axis R_V is tilted from N by θ_V; at n = 0 the sampler is uniform
            // on the hemisphere: everything is accepted.
            let beta = if n > 0.0 { deg.to_radians() } else { 0.0 };
            let expected = accept_probability_phong(beta, n);
            worst = worst.max((total - expected).abs());
            assert!(
                (total - expected).abs() < QUAD_TOL,
                "n = {n}, θ_V = {deg}°: ∫ pdf dω = {total}, P(accept) = {expected}"
            );
            if deg == 0.0 {
                worst_closed = worst_closed.max((total - 1.0).abs());
                assert!((total - 1.0).abs() < QUAD_TOL, "n = {n}, V = N: ∫ pdf dω = {total}, expected 1");
            }
        }
    }
    println!("modified Phong: max |∫ pdf − P(accept)| = {worst:.3e}; at V = N, max |∫ pdf − 1| = {worst_closed:.3e}");
}

#[test]
fn blinn_phong_pdf_integrates_to_its_acceptance_probability() {
    let (mut worst, mut worst_closed): (f64, f64) = (0.0, 0.0);
    for n in SWEEP {
        for &deg in views(n) {
            let v = viewer(deg.to_radians());
            let total = hemisphere_integral(resolution(n), |l| b64::blinn_phong_pdf(DVec3::Z, l, v, n));
            let expected = accept_probability_blinn(deg.to_radians(), n);
            worst = worst.max((total - expected).abs());
            assert!(
                (total - expected).abs() < QUAD_TOL,
                "n = {n}, θ_V = {deg}°: ∫ pdf dω = {total}, P(accept) = {expected}"
            );
            if deg == 0.0 {
                // Closed form at V = N: half vectors beyond 45° are rejected,
                // P = 1 − cos(45°)^(n+1) = 1 − 2^(−(n+1)/2).
                let closed = 1.0 - 2f64.powf(-(n + 1.0) / 2.0);
                worst_closed = worst_closed.max((total - closed).abs());
                assert!((total - closed).abs() < QUAD_TOL, "n = {n}, V = N: ∫ pdf dω = {total}, expected {closed}");
            }
        }
    }
    println!(
        "Blinn-Phong: max |∫ pdf − P(accept)| = {worst:.3e}; at V = N, max |∫ pdf − (1 − 2^(−(n+1)/2))| = {worst_closed:.3e}"
    );
}

/// Monte Carlo check of the acceptance probabilities themselves against the f32 samplers:
/// the fraction of `Some` over 20 000 draws is within 4.5 standard errors
/// (`√(p(1−p)/N)`, plus 1e-3 for the continuity of tiny p) of the quadrature's value.
#[test]
fn samplers_accept_as_often_as_their_pdf_mass() {
    let mut rng = rng(7);
    const N: usize = 20_000;
    for n in [1.0_f32, 20.0] {
        for deg in [30.0_f64, 80.0] {
            let v = viewer(deg.to_radians()).as_vec3();
            let mut hits = [0usize; 2];
            for _ in 0..N {
                hits[0] += usize::from(b32::sample_modified_phong(Vec3::Z, v, n, uniforms(&mut rng)).is_some());
                hits[1] += usize::from(b32::sample_blinn_phong(Vec3::Z, v, n, uniforms(&mut rng)).is_some());
            }
            let expected = [
                accept_probability_phong(deg.to_radians(), n.into()),
                accept_probability_blinn(deg.to_radians(), n.into()),
            ];
            for (name, h, p) in [("modified Phong", hits[0], expected[0]), ("Blinn-Phong", hits[1], expected[1])] {
                let frac = h as f64 / N as f64;
                let tol = 4.5 * (p * (1.0 - p) / N as f64).sqrt() + 1e-3;
                assert!(
                    (frac - p).abs() < tol,
                    "{name}, n = {n}, θ_V = {deg}°: P(Some) = {frac}, expected {p} ± {tol}"
                );
            }
        }
    }
}

fn unit_dir() -> impl Strategy<Value = Vec3> {
    (0.0f64..1.0, 0.0f64..1.0).prop_map(|(a, b)| sphere_dir([a, b]).as_vec3())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, rng_seed: proptest::test_runner::RngSeed::Fixed(0x6272_6466), failure_persistence: None, ..ProptestConfig::default() })]

    /// Every sample: unit length (to 8 ulps), strictly above the surface, and carrying
    /// exactly the pdf that the matching pdf function returns for it.
    #[test]
    fn samples_are_unit_above_and_carry_their_pdf(
        nrm in unit_dir(), v in unit_dir(), n in prop_oneof![Just(0.0f32), 0.0f32..2000.0],
        u0 in 0.0f32..1.0, u1 in 0.0f32..1.0,
    ) {
        let v = if nrm.dot(v) < 0.0 { -v } else { v };
        let tol = 8.0 * f32::EPSILON;
        if let Some(s) = b32::sample_cosine(nrm, [u0, u1]) {
            prop_assert!((s.direction.length() - 1.0).abs() < tol, "cosine: {s:?}");
            prop_assert!(nrm.dot(s.direction) > 0.0 && s.pdf > 0.0);
            prop_assert_eq!(s.pdf, b32::cosine_pdf(nrm, s.direction));
        } else {
            prop_assert!(false, "the cosine sampler always returns a direction for a unit normal");
        }
        if let Some(s) = b32::sample_modified_phong(nrm, v, n, [u0, u1]) {
            prop_assert!((s.direction.length() - 1.0).abs() < tol, "modified Phong: {s:?}");
            prop_assert!(nrm.dot(s.direction) > 0.0 && s.pdf > 0.0);
            prop_assert_eq!(s.pdf, b32::modified_phong_pdf(nrm, s.direction, v, n));
        }
        if let Some(s) = b32::sample_blinn_phong(nrm, v, n, [u0, u1]) {
            prop_assert!((s.direction.length() - 1.0).abs() < tol, "Blinn-Phong: {s:?}");
            prop_assert!(nrm.dot(s.direction) > 0.0 && s.pdf > 0.0);
            prop_assert_eq!(s.pdf, b32::blinn_phong_pdf(nrm, s.direction, v, n));
        }
    }

    /// No unsampleable energy: wherever a lobe's f_r > 0, its sampler's pdf > 0, and the
    /// pdfs are 0 where either direction is at or below the surface.
    #[test]
    fn pdf_is_positive_wherever_the_brdf_is(
        nrm in unit_dir(), l in unit_dir(), v in unit_dir(), n in prop_oneof![Just(0.0f32), 0.0f32..2000.0],
    ) {
        let fl = b32::lambert(nrm, l, v);
        let fp = b32::modified_phong(nrm, l, v, n);
        let fb = b32::blinn_phong(nrm, l, v, n, BlinnPhongNorm::Exact);
        let (pl, pp, pb) = (b32::cosine_pdf(nrm, l), b32::modified_phong_pdf(nrm, l, v, n), b32::blinn_phong_pdf(nrm, l, v, n));
        prop_assert!(fl == 0.0 || pl > 0.0, "Lambert f = {fl}, pdf = {pl}");
        prop_assert!(fp == 0.0 || pp > 0.0, "modified Phong f = {fp}, pdf = {pp}");
        prop_assert!(fb == 0.0 || pb > 0.0, "Blinn-Phong f = {fb}, pdf = {pb}");
        if nrm.dot(l) <= 0.0 || nrm.dot(v) <= 0.0 {
            prop_assert_eq!((fl, fp, fb, pp, pb), (0.0, 0.0, 0.0, 0.0, 0.0));
        }
    }
}

/// The same property on the sharpest configurations, where the powers underflow: the
/// BRDF and its pdf read the same cosine through the same power, so they reach 0 together.
#[test]
fn pdf_and_brdf_underflow_together() {
    let v = Vec3::new(0.6, 0.0, 0.8);
    for n in [1e3_f32, 1e5, 1e7, 3e38] {
        for k in 0..2000 {
            let t = k as f32 / 2000.0 * 1.5;
            let l = Vec3::new(-t.sin(), 0.0, t.cos());
            let (fp, pp) = (b32::modified_phong(Vec3::Z, l, v, n), b32::modified_phong_pdf(Vec3::Z, l, v, n));
            let (fb, pb) =
                (b32::blinn_phong(Vec3::Z, l, v, n, BlinnPhongNorm::Exact), b32::blinn_phong_pdf(Vec3::Z, l, v, n));
            assert!(fp == 0.0 || pp > 0.0, "n = {n}, L = {l}: modified Phong f = {fp}, pdf = {pp}");
            assert!(fb == 0.0 || pb > 0.0, "n = {n}, L = {l}: Blinn-Phong f = {fb}, pdf = {pb}");
        }
    }
}

/// A small deterministic generator (SplitMix64): the stress test below needs millions of
/// configurations, more than proptest's shrinking can afford.
struct Mix(u64);
impl Mix {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }
    /// 32 random bits.
    fn bits(&mut self) -> u32 {
        (self.next() * 16_777_216.0) as u32 ^ ((self.next() * 256.0) as u32) << 24
    }
    /// A unit direction from arbitrary f32 bit patterns (tiny, subnormal and huge
    /// components, scaled to ±1 and normalised): the fuzzer's kind of input.
    fn any_dir(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(f32::from_bits(self.bits()), f32::from_bits(self.bits()), f32::from_bits(self.bits()));
            let m = v.abs().max_element();
            if v.is_finite() && m > 0.0 {
                let u = (v / m).normalize();
                if u.is_finite() {
                    return u;
                }
            }
        }
    }
    /// A unit direction with elevation `10^(−e)` above the xy plane, `e` up to 12, at
    /// azimuth `φ`: grazing configurations, and the subnormal-prone powers of tiny cosines.
    fn grazing(&mut self, phi: f32) -> Vec3 {
        let z = 10f32.powf(-12.0 * self.next());
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z).normalize()
    }
}

/// Regression for the fuzzer's 106 in 3.0 M: `pdf = 0` where `f_r > 0`, from (a) a
/// density constant below 1 times a subnormal power, which rounded to 0, and (b) grazing
/// `L ≈ −V`, where `V·H = v.dot(h)` cancelled to ≤ 0.
#[test]
fn pdf_is_positive_wherever_the_brdf_is_at_grazing_angles() {
    let mut r = Mix(0x7064_6630);
    let kinds = [
        b32::Brdf::new(Rgb::splat(0.5), Rgb::splat(0.5), 1.0, b32::SpecularLobe::ModifiedPhong).unwrap(),
        b32::Brdf::new(Rgb::BLACK, Rgb::splat(0.9), 1.0, b32::SpecularLobe::default()).unwrap(),
    ];
    let mut bad = Vec::new();
    let mut cases = 0u64;
    for _ in 0..250_000 {
        let phi = 2.0 * core::f32::consts::PI * r.next();
        let v = r.grazing(phi);
        // L opposite V (to within 1e-3 rad in azimuth) half of the time, anywhere otherwise.
        let dphi = if r.next() < 0.5 { core::f32::consts::PI + (r.next() - 0.5) * 2e-3 } else { 6.3 * r.next() };
        let l = r.grazing(phi + dphi);
        let n = [0.0, 0.5, 2.0, 5.0, 20.0, 1e3][(r.next() * 6.0) as usize];
        cases += 1;
        let checks = [
            ("cosine", b32::lambert(Vec3::Z, l, v), b32::cosine_pdf(Vec3::Z, l)),
            ("modified Phong", b32::modified_phong(Vec3::Z, l, v, n), b32::modified_phong_pdf(Vec3::Z, l, v, n)),
            (
                "Blinn-Phong",
                b32::blinn_phong(Vec3::Z, l, v, n, BlinnPhongNorm::Exact),
                b32::blinn_phong_pdf(Vec3::Z, l, v, n),
            ),
        ];
        for (name, f, p) in checks {
            if f > 0.0 && (p <= 0.0 || p.is_nan()) && bad.len() < 20 {
                bad.push(format!("{name}: n = {n}, L = {l:?}, V = {v:?}: f_r = {f:e}, pdf = {p:e}"));
            }
        }
        for m in &kinds {
            let m = b32::Brdf::new(m.diffuse(), m.specular(), n, m.lobe()).unwrap();
            let (f, p) = (m.eval(Vec3::Z, l, v).max_channel(), m.pdf(Vec3::Z, l, v));
            if f > 0.0 && (p <= 0.0 || p.is_nan()) && bad.len() < 20 {
                bad.push(format!("Brdf {:?}: n = {n}, L = {l:?}, V = {v:?}: f_r = {f:e}, pdf = {p:e}", m.lobe()));
            }
        }
    }
    assert!(bad.is_empty(), "{} of {cases} configurations:\n{}", bad.len(), bad.join("\n"));
}

#[test]
fn subnormal_powers_keep_a_positive_pdf() {
    // (n+1)/(2π) < ½ for n = 2: times the least subnormal power it rounded to 0, while
    // f_r's (n+2)/(2π) ≈ 0.64 rounds up to the least subnormal.
    let z = 3.7e-23_f32; // z² ≈ 1.4e-45, the least subnormal
    let l = Vec3::new((1.0 - z * z).sqrt(), 0.0, z);
    let f = b32::modified_phong(Vec3::Z, l, Vec3::Z, 2.0);
    assert!(f > 0.0, "{f:e}");
    assert!(b32::modified_phong_pdf(Vec3::Z, l, Vec3::Z, 2.0) > 0.0);
    // N·L = 2⁻¹⁴⁹: N·L/π rounded to 0 where Lambert's 1/π is not.
    let l = Vec3::new(1.0, 0.0, f32::from_bits(1));
    assert!(b32::lambert(Vec3::Z, l, Vec3::Z) > 0.0);
    assert_eq!(b32::cosine_pdf(Vec3::Z, l), f32::from_bits(1));
    let m = b32::Brdf::new(Rgb::splat(0.5), Rgb::splat(0.5), 2.0, b32::SpecularLobe::ModifiedPhong).unwrap();
    assert!(m.eval(Vec3::Z, l, Vec3::Z).max_channel() > 0.0);
    assert!(m.pdf(Vec3::Z, l, Vec3::Z) > 0.0);
    // Opposite grazing L and V with ‖L + V‖ ≈ 2e-39: V·H ≈ 1e-39 and N·H ≈ 0.1, so at
    // n = 10⁶ the power is 0; (n+1)/(2π)/(4 V·H) = ∞ times it was NaN (a reordering of
    // this fix, caught by a sweep over arbitrary bits). The density is 0, and the
    // material's mixture still > 0 where its diffuse f_r is.
    let (l, v) = (Vec3::new(-1.0, 1e-39, 1e-40), Vec3::new(1.0, 1e-39, 1e-40));
    assert_eq!(b32::blinn_phong_pdf(Vec3::Z, l, v, 1e6), 0.0);
    let m = b32::Brdf::new(Rgb::splat(0.3), Rgb::splat(0.6), 1e6, b32::SpecularLobe::default()).unwrap();
    assert!(m.eval(Vec3::Z, l, v).max_channel() > 0.0);
    assert!(m.pdf(Vec3::Z, l, v) > 0.0, "{}", m.pdf(Vec3::Z, l, v));
}

#[test]
fn cosine_samples_stay_above_the_stated_floor() {
    // Regression: the docs promised N·L ≥ 2⁻¹² in f32; the frame's rounding and the dot
    // product's take up to a few 2⁻²⁴ off that (measured 2.4386e-4 < 2⁻¹² = 2.4414e-4).
    // The stated floor is 2⁻¹² − 2⁻²¹.
    let floor = 2f32.powi(-12) - 2f32.powi(-21);
    let mut r = Mix(0x636f_7331);
    let mut lowest = f32::INFINITY;
    for _ in 0..400_000 {
        let n = Vec3::new(r.next() - 0.5, r.next() - 0.5, r.next() - 0.5);
        if n.length_squared() < 1e-4 {
            continue;
        }
        let n = n.normalize();
        for u0 in [1.0 - f32::EPSILON / 2.0, 1.0 - f32::EPSILON] {
            let s = b32::sample_cosine(n, [u0, r.next()]).expect("a unit normal always gives a sample");
            lowest = lowest.min(n.dot(s.direction));
        }
    }
    println!("lowest N·L: {lowest:e} (floor {floor:e})");
    assert!(lowest >= floor, "N·L = {lowest:e} below the stated {floor:e}");
}

#[test]
fn naive_power_cosine_inversion_takes_as_few_values_as_documented() {
    // The figure quoted in `sampling.rs` for the naive f32 `u^(1/(m+1))` (the docs once
    // said "about 40" at m = 10⁴). `powf` is monotone here, so counting changes along
    // increasing u counts distinct values; std and libm may differ by an ulp: ±1 %.
    let distinct = |m: f32| {
        let e = 1.0 / (m + 1.0);
        let mut prev = f32::NAN;
        let mut count = 0u32;
        for k in 0u32..1 << 24 {
            let y = (k as f32 / 16_777_216.0).powf(e);
            if y != prev {
                count += 1;
                prev = y;
            }
        }
        count
    };
    let (a, b) = (distinct(1e4), distinct(1e6));
    assert!((16_950..=17_300).contains(&a), "m = 1e4: {a} distinct values");
    assert!((245..=255).contains(&b), "m = 1e6: {b} distinct values");
}

#[test]
fn pdf_is_positive_wherever_the_brdf_is_over_arbitrary_bits() {
    // Directions from arbitrary bit patterns, flipped above the surface: the sweep that
    // found the NaN of ∞·0 in an intermediate version of the Blinn-Phong pdf (62 in 3 M).
    let mut r = Mix(0x6269_7473);
    let materials = [
        b32::Brdf::new(Rgb::splat(0.3), Rgb::splat(0.6), 1.0, b32::SpecularLobe::default()).unwrap(),
        b32::Brdf::new(Rgb::splat(0.3), Rgb::splat(0.6), 1.0, b32::SpecularLobe::ModifiedPhong).unwrap(),
    ];
    let mut bad = Vec::new();
    for i in 0..200_000 {
        let (nn, l, v) = (r.any_dir(), r.any_dir(), r.any_dir());
        let v = if nn.dot(v) < 0.0 { -v } else { v };
        let l = if nn.dot(l) < 0.0 { -l } else { l };
        let n = [0.0_f32, 0.5, 2.0, 5.0, 20.0, 1e3, 1e6][i % 7];
        let fb = b32::blinn_phong(nn, l, v, n, BlinnPhongNorm::Exact);
        let fp = b32::modified_phong(nn, l, v, n);
        let checks = [
            ("cosine", b32::lambert(nn, l, v), b32::cosine_pdf(nn, l)),
            ("modified Phong", fp, b32::modified_phong_pdf(nn, l, v, n)),
            ("Blinn-Phong", fb, b32::blinn_phong_pdf(nn, l, v, n)),
        ];
        for (name, f, p) in checks {
            if f > 0.0 && (p <= 0.0 || p.is_nan()) && bad.len() < 20 {
                bad.push(format!("{name}: n = {n}, N = {nn:?}, L = {l:?}, V = {v:?}: f_r = {f:e}, pdf = {p:e}"));
            }
        }
        for m in &materials {
            let m = b32::Brdf::new(m.diffuse(), m.specular(), n, m.lobe()).unwrap();
            let (f, p) = (m.eval(nn, l, v).max_channel(), m.pdf(nn, l, v));
            if f > 0.0 && (p <= 0.0 || p.is_nan()) && bad.len() < 20 {
                bad.push(format!(
                    "Brdf {:?}: n = {n}, N = {nn:?}, L = {l:?}, V = {v:?}: f_r = {f:e}, pdf = {p:e}",
                    m.lobe()
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
