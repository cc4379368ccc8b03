//! The energy-normalised Lambertian BRDF, `1/π`: the physically based form of the classic
//! [`reflection::lambert`](super::super::reflection::lambert) term `max(N·L, 0)`.

use super::super::real::{Real, Vec3, consts};
use super::hemisphere::both_above;

/// The Lambertian BRDF per unit diffuse reflectance: `f_r = 1/π` (sr⁻¹) above the surface.
///
/// Multiply by `kd` for a surface of reflectance `kd`. The classic term `kd·max(N·L, 0)`
/// is `π·f_r·kd·(N·L)`: the `N·L` belongs to the rendering integral, not to the BRDF, and
/// `1/π` makes the directional albedo `∫ f_r·(N·L) dω = 1` for every `V` (the integral of
/// `N·L` over the hemisphere is `π`).
///
/// - `n`: unit normal; `l`, `v`: unit directions away from the surface.
/// - Output: `1/π ≈ 0.31831` when `N·L > 0` and `N·V > 0`, else 0 (NaN gives 0).
/// - Sample it with [`sample_cosine`](super::sample_cosine).
///
/// ```
/// use phong::brdf::lambert;
/// use glam::Vec3;
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// // 1/π = 0.318309886...
/// assert!((lambert(Vec3::Z, l, Vec3::Z) - 0.3183099).abs() < 1e-7);
/// // Viewer below the surface: nothing.
/// assert_eq!(lambert(Vec3::Z, l, Vec3::new(0.0, 0.6, -0.8)), 0.0);
/// ```
#[inline]
#[must_use]
pub fn lambert(n: Vec3, l: Vec3, v: Vec3) -> Real {
    if both_above(n, l, v).is_some() { consts::FRAC_1_PI } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        // Constant on the upper hemisphere, whatever the angles.
        let v = Vec3::new(0.0, 0.6, 0.8);
        assert_eq!(lambert(Vec3::Z, Vec3::Z, v), consts::FRAC_1_PI);
        assert_eq!(lambert(Vec3::Z, Vec3::new(1.0, 0.0, 1e-3).normalize(), v), consts::FRAC_1_PI);
        // Grazing light: gated.
        assert_eq!(lambert(Vec3::Z, Vec3::X, v), 0.0);
    }
}
