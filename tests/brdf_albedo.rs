//! Directional albedo `a(V) = ∫ f_r(L, V)·(N·L) dω_L` of every normalised lobe: = kd for
//! Lambert, ≤ 1 for every n of a sweep (and = 1 at normal incidence) for the modified
//! Phong and exact Blinn-Phong lobes, the closed forms at normal incidence for the other
//! two Blinn-Phong constants, and the n = 0 invariant `f_r = 1/π`.
//!
//! Quadrature on the f64 twin: `hemisphere_integral` (4-point Gauss–Legendre in θ, panels
//! clustered at the horizon; midpoint in φ), at ≥ 12 nodes per lobe width. The integrand
//! `f_r·cos θ` is continuous (it goes to 0 at the horizon), so the rule converges fast;
//! measured error against the closed forms at V = N: below 1e-6 (printed). Tolerance
//! 1e-4: catches a normalisation constant wrong by 0.01 %.

mod brdf_common;

use brdf_common::*;
use glam::{DVec3, Vec3};
use phong::brdf::{self as b32, BlinnPhongNorm};
use phong::f64::brdf as b64;
use std::f64::consts::FRAC_1_PI;

const QUAD_TOL: f64 = 1e-4;
const SWEEP: [f64; 12] = [0.0, 0.25, 0.5, 1.0, 2.0, 5.0, 8.8, 20.0, 50.0, 100.0, 200.0, 1000.0];

fn viewer(deg: f64) -> DVec3 {
    let a = deg.to_radians();
    DVec3::new(a.sin(), 0.0, a.cos())
}

/// The viewers for a lobe of exponent n: the largest n only at two angles, for run time.
fn views(n: f64) -> &'static [f64] {
    if n > 200.0 { &[0.0, 60.0] } else { &[0.0, 30.0, 60.0, 85.0] }
}

/// The albedo by quadrature. `f_r·cos θ` is smooth enough that 5/8 of the pdf tests'
/// resolution (about 6 nodes per lobe width) still gives errors below 1e-6 (printed), at
/// 40 % of the run time.
fn albedo(n: f64, v: DVec3, f: impl Fn(DVec3, DVec3) -> f64) -> f64 {
    hemisphere_integral(resolution(n) * 5 / 8, |l| f(l, v) * l.z)
}

#[derive(Clone, Copy, Debug)]
enum Lobe {
    ModifiedPhong,
    Blinn(b64::BlinnPhongNorm),
}

fn eval(lobe: Lobe, n: f64) -> impl Fn(DVec3, DVec3) -> f64 {
    move |l, v| match lobe {
        Lobe::ModifiedPhong => b64::modified_phong(DVec3::Z, l, v, n),
        Lobe::Blinn(norm) => b64::blinn_phong(DVec3::Z, l, v, n, norm),
    }
}

/// The albedo at V = N in closed form (derivations in docs/brdf.md):
/// modified Phong and exact Blinn-Phong 1; otherwise C(n)/C_exact(n) with
/// `C_exact(n)⁻¹ = 8π(2^(−n/2) + n)/((n+2)(n+4))` the integral of the bare lobe.
fn albedo_at_normal(lobe: Lobe, n: f64) -> f64 {
    let bare = (2f64.powf(-n / 2.0) + n) / ((n + 2.0) * (n + 4.0)); // ∫ (N·H)^n cos θ dω / (8π)
    match lobe {
        Lobe::ModifiedPhong | Lobe::Blinn(b64::BlinnPhongNorm::Exact) => 1.0,
        Lobe::Blinn(b64::BlinnPhongNorm::Approximate) => (n + 8.0) * bare,
        Lobe::Blinn(b64::BlinnPhongNorm::Microfacet) => (n + 2.0) * bare,
    }
}

/// `(N·L)/π` is a low-degree trigonometric polynomial: the quadrature is exact to rounding
/// (measured 3e-14), so Lambert is checked to 1e-9, which catches `1/π` rounded to 5 digits.
const LAMBERT_TOL: f64 = 1e-9;

#[test]
fn lambert_albedo_is_kd_for_every_view() {
    let kd = phong::f64::Rgb::new(0.2, 0.5, 0.8);
    let m = b64::Brdf::new(kd, phong::f64::Rgb::BLACK, 10.0, b64::SpecularLobe::ModifiedPhong).unwrap();
    for deg in [0.0, 30.0, 60.0, 85.0] {
        let v = viewer(deg);
        let a = albedo(0.0, v, |l, v| b64::lambert(DVec3::Z, l, v));
        assert!((a - 1.0).abs() < LAMBERT_TOL, "θ_V = {deg}°: Lambert albedo {a}, expected 1");
        for (ch, want) in [(0, kd.r), (1, kd.g), (2, kd.b)] {
            let a = albedo(0.0, v, |l, v| {
                let f = m.eval(DVec3::Z, l, v);
                [f.r, f.g, f.b][ch]
            });
            assert!((a - want).abs() < LAMBERT_TOL, "θ_V = {deg}°, channel {ch}: albedo {a}, expected kd = {want}");
        }
    }
}

#[test]
fn normalised_lobes_reflect_at_most_what_they_receive() {
    let lobes =
        [Lobe::ModifiedPhong, Lobe::Blinn(b64::BlinnPhongNorm::Exact), Lobe::Blinn(b64::BlinnPhongNorm::Microfacet)];
    for lobe in lobes {
        let (mut max, mut at, mut worst_closed): (f64, (f64, f64), f64) = (0.0, (0.0, 0.0), 0.0);
        for n in SWEEP {
            for &deg in views(n) {
                let a = albedo(n, viewer(deg), eval(lobe, n));
                if a > max {
                    (max, at) = (a, (n, deg));
                }
                assert!(a <= 1.0 + QUAD_TOL, "{lobe:?}, n = {n}, θ_V = {deg}°: albedo {a} > 1");
                assert!(a > 0.0, "{lobe:?}, n = {n}, θ_V = {deg}°: albedo {a}");
                if deg == 0.0 {
                    let closed = albedo_at_normal(lobe, n);
                    worst_closed = worst_closed.max((a - closed).abs());
                    assert!(
                        (a - closed).abs() < QUAD_TOL,
                        "{lobe:?}, n = {n}, V = N: albedo {a}, closed form {closed}"
                    );
                }
            }
        }
        println!(
            "{lobe:?}: max albedo over the sweep = {max:.9} (n = {}, θ_V = {}°); |quadrature − closed form| ≤ {worst_closed:.1e}",
            at.0, at.1
        );
    }
}

#[test]
fn approximate_blinn_phong_constant_overshoots_by_its_closed_form() {
    let lobe = Lobe::Blinn(b64::BlinnPhongNorm::Approximate);
    let mut max: (f64, f64) = (0.0, 0.0);
    for n in SWEEP {
        let a = albedo(n, DVec3::Z, eval(lobe, n));
        let closed = albedo_at_normal(lobe, n);
        assert!((a - closed).abs() < QUAD_TOL, "n = {n}: albedo {a}, closed form {closed}");
        if n > 0.0 {
            assert!(a > 1.0, "n = {n}: the (n+8)/(8π) constant should overshoot, albedo {a}");
        }
        if a > max.0 {
            max = (a, n);
        }
        // Off normal incidence it reflects less than at V = N.
        for &deg in &views(n)[1..] {
            let off = albedo(n, viewer(deg), eval(lobe, n));
            assert!(off <= a + QUAD_TOL, "n = {n}, θ_V = {deg}°: albedo {off} > albedo at V = N {a}");
        }
    }
    println!("Approximate: max albedo over the sweep = {:.6} (n = {}, V = N)", max.0, max.1);
    assert!((max.0 - 1.0752).abs() < 2e-4, "max overshoot {max:?}, docs say 1.0752 at n ≈ 8.8");
}

/// At n = 0 both normalised lobes are the constant 1/π over the upper hemisphere (the
/// invariant tf-graphics' `phong_test.py` checks: `shininess = 0` gives `albedo/π`).
#[test]
fn shininess_zero_gives_one_over_pi() {
    let mut rng = rng(3);
    for _ in 0..2000 {
        let l = sphere_dir([rng.random_f64(), rng.random_f64()]).as_vec3();
        let v = sphere_dir([rng.random_f64(), rng.random_f64()]).as_vec3();
        let (l, v) = (
            Vec3::new(l.x, l.y, l.z.abs().max(1e-3)).normalize(),
            Vec3::new(v.x, v.y, v.z.abs().max(1e-3)).normalize(),
        );
        let want = std::f32::consts::FRAC_1_PI;
        for (name, got) in [
            ("modified Phong", b32::modified_phong(Vec3::Z, l, v, 0.0)),
            ("Blinn-Phong exact", b32::blinn_phong(Vec3::Z, l, v, 0.0, BlinnPhongNorm::Exact)),
            ("Blinn-Phong approximate", b32::blinn_phong(Vec3::Z, l, v, 0.0, BlinnPhongNorm::Approximate)),
        ] {
            assert!((got - want).abs() <= 2.0 * f32::EPSILON * want, "{name}: L = {l}, V = {v}: {got}, expected 1/π");
        }
    }
    assert!((b64::modified_phong_normalization(0.0) - FRAC_1_PI).abs() < 1e-16);
}

/// Small extension trait: f64 uniforms from the shared random source.
trait RandomF64 {
    fn random_f64(&mut self) -> f64;
}

impl RandomF64 for proptest::test_runner::TestRng {
    fn random_f64(&mut self) -> f64 {
        use proptest::prelude::RngExt;
        self.random::<f64>()
    }
}
