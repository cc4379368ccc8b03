//! Importance sampling of the cosine-weighted hemisphere: the ideal sampler for the
//! [`lambert`](super::lambert) BRDF, whose integrand `f_r·(N·L)` is proportional to `N·L`.

use super::super::real::{Real, Vec3, consts};
use super::hemisphere::positive_product;
use super::sampling::{Sample, cosine_direction};

/// The density of [`sample_cosine`]: `max(N·L, 0)/π` (sr⁻¹).
///
/// - `n`: unit normal; `l`: unit direction away from the surface.
/// - Output in [0, 1/π]; 0 where `N·L ≤ 0` (and for NaN), > 0 (at least the least
///   positive float) where `N·L > 0`, even for a subnormal `N·L`. It integrates to 1 over the
///   hemisphere. With it, a Lambertian sample's weight `f_r·(N·L)/pdf` is exactly `kd`.
///
/// ```
/// use phong::brdf::cosine_pdf;
/// use glam::Vec3;
/// // N·L = 0.8: 0.8/π = 0.254648
/// assert!((cosine_pdf(Vec3::Z, Vec3::new(0.6, 0.0, 0.8)) - 0.254648).abs() < 1e-6);
/// assert_eq!(cosine_pdf(Vec3::Z, Vec3::NEG_Z), 0.0);
/// ```
#[inline]
#[must_use]
pub fn cosine_pdf(n: Vec3, l: Vec3) -> Real {
    let c = n.dot(l);
    // A subnormal N·L must not round to a zero density (Lambert's f_r = 1/π is > 0 there).
    if c > 0.0 { positive_product(consts::FRAC_1_PI, c) } else { 0.0 }
}

/// A direction about `n` with density `cos θ/π`, from two uniforms `u ∈ [0, 1)²`.
///
/// Malley's method: a uniform point on the unit disk (polar map, `r = √u₀`, `φ = 2πu₁`)
/// lifted to the hemisphere, `cos θ = √(1 − u₀)`; the frame about `n` is Duff et al.'s
/// (2017). See `docs/brdf.md` for the derivation.
///
/// - `n`: unit normal; `u`: two independent uniforms in [0, 1) (the caller's random
///   source; values outside [0, 1) are not checked and give some direction).
/// - Output: `Some` with a unit `direction`, `N·L ≥ 2⁻¹² − 2⁻²¹ ≈ 2.4366e-4` (in f32:
///   the local `cos θ = √(1 − u₀)` is ≥ `2⁻¹²` for `u₀ < 1`, and rotating it into the frame
///   of `n` and taking `N·L` round it by a few `2⁻²⁴`; measured lowest 2.4382e-4), and
///   `pdf = cosine_pdf(n, direction) > 0`; `None` only if `n` is not a unit vector
///   badly enough that the direction lands at or below the surface (or holds NaN).
///
/// ```
/// use phong::brdf::sample_cosine;
/// use glam::Vec3;
/// // u = (3/4, 0): cos θ = √(1/4) = 1/2, pdf = 1/(2π) = 0.159155
/// let s = sample_cosine(Vec3::Z, [0.75, 0.0]).unwrap();
/// assert!((s.direction.z - 0.5).abs() < 1e-6);
/// assert!((s.pdf - 0.159155).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn sample_cosine(n: Vec3, u: [Real; 2]) -> Option<Sample> {
    let direction = cosine_direction(n, u);
    let pdf = cosine_pdf(n, direction);
    if pdf > 0.0 { Some(Sample { direction, pdf }) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        // u = (0, ·): the pole, pdf 1/π.
        let s = sample_cosine(Vec3::X, [0.0, 0.5]).unwrap();
        assert!((s.direction - Vec3::X).length() < 1e-7, "{s:?}");
        assert!((s.pdf - consts::FRAC_1_PI).abs() < 1e-7);
        // The last float below 1: still strictly above the surface.
        let s = sample_cosine(Vec3::Z, [1.0 - Real::EPSILON / 2.0, 0.0]).unwrap();
        assert!(s.direction.z > 0.0 && s.pdf > 0.0, "{s:?}");
    }
}
