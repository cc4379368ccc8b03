//! What the samplers return, and the two warps they are built from: the cosine-weighted
//! disk warp and the power-cosine warp about an axis.
//!
//! Each maps a point `u = (u₀, u₁)` of the unit square `[0, 1)²` to a unit direction with a
//! known density over solid angle. Both put `θ = 0` at `u₀ = 0` and never reach the
//! equator (`cos θ > 0` for every `u₀ < 1`), so a sample always has a positive density.

use super::super::real::{Real, Vec3, consts};
use super::frame::to_world;
use crate::math;

/// A sampled direction and its probability density.
///
/// - `direction`: unit vector `L`, pointing away from the surface, strictly above it.
/// - `pdf`: the density of `direction` with respect to solid angle (sr⁻¹), > 0: the value
///   the matching `*_pdf` function returns for it.
///
/// The Monte Carlo estimate of `∫ f_r·L_i·(N·L) dω` from one sample is
/// `f_r(L, V)·L_i(L)·(N·L) / pdf`.
///
/// ```
/// use phong::brdf::{cosine_pdf, sample_cosine};
/// use glam::Vec3;
/// let s = sample_cosine(Vec3::Z, [0.0, 0.0]).unwrap();
/// // u₀ = 0 is the pole: L = N, pdf = cos θ/π = 1/π.
/// assert_eq!(s.direction, Vec3::Z);
/// assert!((s.pdf - 0.3183099).abs() < 1e-7);
/// assert_eq!(s.pdf, cosine_pdf(Vec3::Z, s.direction));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The sampled unit direction, away from the surface.
    pub direction: Vec3,
    /// Its probability density per unit solid angle (sr⁻¹), > 0.
    pub pdf: Real,
}

/// The cosine-weighted direction about `axis` for `u`: density `cos θ/π`.
///
/// Malley's method with the polar map of the disk: a uniform point of the unit disk
/// (`r = √u₀`, `φ = 2πu₁`) projected up to the hemisphere, `cos θ = √(1 − u₀)`.
/// `1 − u₀` is exact for `u₀ ≥ 1/2` and `u₀ < 1` keeps the local `cos θ ≥ 2⁻¹²` in f32
/// (the world-space `N·L` is that up to the frame's rounding, see
/// [`sample_cosine`](super::sample_cosine)).
#[inline(always)]
pub(super) fn cosine_direction(axis: Vec3, u: [Real; 2]) -> Vec3 {
    let r = math::sqrt(u[0]);
    let z = math::sqrt(1.0 - u[0]);
    let phi = 2.0 * consts::PI * u[1];
    to_world(axis, r * math::cos(phi), r * math::sin(phi), z)
}

/// The direction about `axis` with density `(m+1)/(2π)·cos^m α` over the hemisphere
/// `cos α > 0` around `axis`, for `u`.
///
/// Inverting the CDF of `cos α` (`P(cos α > c) = 1 − c^(m+1)`) gives
/// `cos α = (1 − u₀)^(1/(m+1))`. Written as `1 − cos α = −expm1(ln(1 − u₀)/(m+1))`,
/// with `ln(1 − u₀) = ln_1p(−u₀)`, it keeps full relative precision in `1 − cos α`
/// and so in `sin α = √((1 − cos α)(1 + cos α))` for sharp lobes, where `cos α` rounds to
/// a few values next to 1 (in f32, over the 2²⁴ uniforms `u = k/2²⁴`, the naive
/// `u^(1/(m+1))` takes about 17 100 distinct values at `m = 10⁴` and 250 at `m = 10⁶`,
/// and its smallest step off the axis, `cos α = 1 − 2⁻²⁴`, is already `sin α ≈ 3.5e-4`;
/// this form resolves the lobe to full precision).
/// `m = 0` gives the uniform hemisphere.
#[inline(always)]
pub(super) fn power_cosine_direction(axis: Vec3, m: Real, u: [Real; 2]) -> Vec3 {
    let one_minus_cos = -math::exp_m1(math::ln_1p(-u[0]) / (m + 1.0));
    let cos = 1.0 - one_minus_cos;
    let sin = math::sqrt(one_minus_cos * (1.0 + cos));
    let phi = 2.0 * consts::PI * u[1];
    to_world(axis, sin * math::cos(phi), sin * math::sin(phi), cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warps_by_hand() {
        // u₀ = 0: the axis itself, for both warps.
        assert_eq!(cosine_direction(Vec3::Z, [0.0, 0.3]), Vec3::Z);
        assert_eq!(power_cosine_direction(Vec3::Z, 5.0, [0.0, 0.3]), Vec3::Z);
        // Cosine warp, u = (3/4, 0): r = √3/2, cos θ = 1/2, φ = 0 → (0.866025, 0, 0.5).
        let d = cosine_direction(Vec3::Z, [0.75, 0.0]);
        assert!((d - Vec3::new(0.866_025_4, 0.0, 0.5)).length() < 1e-6, "{d}");
        // Power-cosine warp, m = 1, u₀ = 3/4: cos α = (1/4)^(1/2) = 1/2.
        let d = power_cosine_direction(Vec3::Z, 1.0, [0.75, 0.0]);
        assert!((d.z - 0.5).abs() < 1e-6 && (d.length() - 1.0).abs() < 1e-6, "{d}");
        // m = 0, u₀ = 0.9: uniform, cos α = 0.1.
        let d = power_cosine_direction(Vec3::Z, 0.0, [0.9, 0.25]);
        assert!((d.z - 0.1).abs() < 1e-6, "{d}");
    }

    #[test]
    fn sharp_lobes_are_resolved() {
        // m = 1e6: 1 − cos α = −expm1(ln(1 − u)/(m+1)) ≈ 0.693/1e6 at u = 1/2, so
        // sin α ≈ √(2·6.93e-7) = 1.1774e-3 — the naive u^(1/(m+1)) gives 1 − cos α = 0 or ±2^-24.
        let d = power_cosine_direction(Vec3::Z, 1e6, [0.5, 0.0]);
        let sin = (d.x * d.x + d.y * d.y).sqrt();
        assert!((sin - 1.177_4e-3).abs() < 1e-6, "{sin}");
    }
}
