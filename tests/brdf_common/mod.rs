//! Helpers shared by the `brdf_*` integration tests: a seeded random source, quadrature
//! over the hemisphere, the sampler's own acceptance probabilities, and the χ² critical
//! value. Everything here is computed in f64, independently of the crate's code paths
//! (its own frames, its own formulas).

#![allow(dead_code, reason = "each test file uses a different subset of the helpers")]

use glam::DVec3;
use proptest::prelude::RngExt;
use proptest::test_runner::{RngAlgorithm, TestRng};
use std::f64::consts::PI;

/// A deterministic random source (ChaCha, fixed seed): the tests never change from run to run.
pub(crate) fn rng(seed: u8) -> TestRng {
    TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32])
}

/// Two uniforms in [0, 1), as the samplers take them.
pub(crate) fn uniforms(rng: &mut TestRng) -> [f32; 2] {
    [rng.random::<f32>(), rng.random::<f32>()]
}

/// The unit direction at polar angle `theta` from +Z, azimuth `phi`.
pub(crate) fn polar(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos())
}

/// 4-point Gauss–Legendre nodes on [−1, 1].
pub(crate) const GL_X: [f64; 4] =
    [-0.861_136_311_594_052_6, -0.339_981_043_584_856_3, 0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
/// 4-point Gauss–Legendre weights (sum 2).
pub(crate) const GL_W: [f64; 4] =
    [0.347_854_845_137_453_9, 0.652_145_154_862_546_1, 0.652_145_154_862_546_1, 0.347_854_845_137_453_9];

/// `∫ g(L) dω` over the upper hemisphere of N = +Z.
///
/// In θ: composite 4-point Gauss–Legendre (exact for degree 7 per panel, error O(h⁸)) in
/// `s ∈ [0, 1]` with `θ = (π/2)(1 − (1 − s)²)`, `n_theta/4` panels (`n_theta` nodes). The
/// map clusters nodes at the horizon, where `cos^n θ` with `n < 1` has an unbounded
/// derivative (`cos θ ≈ (π/2)(1 − s)²` makes it smooth in `s`); the horizon is the boundary of
/// the domain, so an integrand that jumps there (a pdf cut by the horizon) costs no accuracy.
/// In φ ∈ [0, 2π): the midpoint rule with `2·n_theta` cells, which converges exponentially
/// for a smooth periodic integrand.
pub(crate) fn hemisphere_integral(n_theta: usize, mut g: impl FnMut(DVec3) -> f64) -> f64 {
    let panels = n_theta.div_ceil(4);
    let n_phi = 2 * 4 * panels;
    let (ds, dp) = (1.0 / panels as f64, 2.0 * PI / n_phi as f64);
    let mut sum = 0.0;
    for i in 0..panels {
        for (x, w) in GL_X.iter().zip(GL_W) {
            let s = (i as f64 + 0.5 + 0.5 * x) * ds;
            let theta = 0.5 * PI * (1.0 - (1.0 - s) * (1.0 - s));
            let jacobian = PI * (1.0 - s) * theta.sin(); // dθ/ds · sin θ
            let mut ring = 0.0;
            for j in 0..n_phi {
                ring += g(polar(theta, (j as f64 + 0.5) * dp));
            }
            sum += 0.5 * w * ring * jacobian;
        }
    }
    sum * ds * dp
}

/// A resolution for [`hemisphere_integral`] that puts about 10 Gauss–Legendre nodes across
/// a lobe of exponent `n` (angular width ~ 1/√n), and at least 64 nodes in θ.
pub(crate) fn resolution(n: f64) -> usize {
    ((0.5 * PI) / (0.1 / (n + 1.0).sqrt())).ceil().max(64.0) as usize
}

/// `∫₀^b f(x) dx` by composite Simpson with `k` (even) intervals.
pub(crate) fn simpson(a: f64, b: f64, k: usize, f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / k as f64;
    let mut s = f(a) + f(b);
    for i in 1..k {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// The probability that a direction drawn from `(m+1)/(2π)·cos^m α` about an axis tilted by
/// `beta` from the normal lands strictly above the horizon.
///
/// In the sampler's own coordinates, for a given α the direction is above the horizon
/// when `N·L = cos α cos β + sin α sin β cos φ > 0`, i.e. `cos φ > x = −cot α cot β`: a
/// fraction `acos(clamp(x, −1, 1))/π` of the azimuths. The density of α is
/// `(m+1) cos^m α sin α` on [0, π/2]; with `c = cos α = (1 − w)^(1/(m+1))` it is uniform in
/// `w`, so Simpson in `w` needs no resolution of the peak (20 000 intervals; the integrand
/// has one kink, where `x = −1`, so the error is O(h²) ≈ 1e-8 at worst).
pub(crate) fn accept_probability_phong(beta: f64, m: f64) -> f64 {
    simpson(0.0, 1.0, 20_000, |w| {
        let c = (1.0 - w).max(0.0).powf(1.0 / (m + 1.0));
        let s = (1.0 - c * c).max(0.0).sqrt();
        if s == 0.0 || beta == 0.0 {
            return 1.0;
        }
        // N·L > 0  ⇔  cos φ > −c·cos β/(s·sin β)
        let x = (-c * beta.cos() / (s * beta.sin())).clamp(-1.0, 1.0);
        x.acos() / PI
    })
}

/// The probability that the Blinn-Phong sampler (H from `(m+1)/(2π)·cos^m θ_H` about N,
/// `L = 2(V·H)H − V`) returns a direction strictly above the horizon, for a viewer at
/// `theta_v` from the normal.
///
/// `N·L = 2(V·H)cos θ_H − cos θ_V > 0` with `V·H = sin θ_V sin θ_H cos φ + cos θ_V cos θ_H`
/// is `cos φ > (cos θ_V/(2 cos θ_H) − cos θ_V cos θ_H)/(sin θ_V sin θ_H)`; it implies
/// `V·H > 0`. The φ-fraction is `acos(clamp(x))/π`; θ_H is integrated as above.
pub(crate) fn accept_probability_blinn(theta_v: f64, m: f64) -> f64 {
    let (cv, sv) = (theta_v.cos(), theta_v.sin());
    simpson(0.0, 1.0, 20_000, |w| {
        let c = (1.0 - w).max(0.0).powf(1.0 / (m + 1.0));
        let s = (1.0 - c * c).max(0.0).sqrt();
        if c == 0.0 {
            return 0.0;
        }
        if s == 0.0 || sv == 0.0 {
            // H at the pole or V = N: N·L = 2c² − 1 (for V = N) or cos θ_V > 0 (H = N).
            let n_dot_l = if sv == 0.0 { 2.0 * c * c - 1.0 } else { cv };
            return if n_dot_l > 0.0 { 1.0 } else { 0.0 };
        }
        let x = ((cv / (2.0 * c) - cv * c) / (sv * s)).clamp(-1.0, 1.0);
        x.acos() / PI
    })
}

/// The upper critical value of the χ² distribution with `k` degrees of freedom at
/// significance α, given `z_alpha` = the standard normal quantile at 1 − α.
///
/// Wilson & Hilferty (1931): `(X²/k)^(1/3)` is close to normal with mean `1 − 2/(9k)` and
/// variance `2/(9k)`, so `X²_crit ≈ k·(1 − 2/(9k) + z·√(2/(9k)))³`; for k ≥ 30 its error in
/// the tail probability is below 10 % of α.
pub(crate) fn chi_square_critical(k: usize, z_alpha: f64) -> f64 {
    let k = k as f64;
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z_alpha * a.sqrt()).powi(3)
}

/// The standard normal quantile at 1 − 0.001 (tables: 3.0902).
pub(crate) const Z_0_001: f64 = 3.090_232;

/// A unit vector from two uniforms, uniform on the sphere (tests' own map, not the crate's).
pub(crate) fn sphere_dir(u: [f64; 2]) -> DVec3 {
    let z = 1.0 - 2.0 * u[0];
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u[1];
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// An orthonormal frame `(t, b)` about a unit axis, by cross products with the axis
/// farthest from it (the tests' own frame, independent of the crate's).
pub(crate) fn frame(axis: DVec3) -> (DVec3, DVec3) {
    let helper = if axis.x.abs() < 0.6 { DVec3::X } else { DVec3::Y };
    let t = helper.cross(axis).normalize();
    (t, axis.cross(t))
}
