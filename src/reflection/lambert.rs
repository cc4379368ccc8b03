//! The Lambert (diffuse) term.

use super::super::real::{Real, Vec3};
use super::lobe::{clamp_unit, nan_if_any};

/// Lambert's cosine law `max(N·L, 0)`: the diffuse term before `kd` and the light colour.
///
/// - `n`: unit surface normal; `l`: unit direction from the surface toward the light.
///
/// Output in [0, 1]: `cos θ` for θ in [0°, 90°], exactly 0 at and past 90° (never
/// negative: a surface facing away from the light receives nothing). It does not depend
/// on the viewer. For non-unit input the dot product is clamped to [0, 1]; if it
/// overflows to `∞ − ∞` (components beyond ~1e19) the result is 0. NaN in, NaN out.
///
/// ```
/// use phong::reflection::lambert;
/// use glam::Vec3;
/// assert_eq!(lambert(Vec3::Z, Vec3::Z), 1.0); // light straight above
/// assert_eq!(lambert(Vec3::Z, Vec3::new(0.6, 0.0, 0.8)), 0.8); // cos θ = 0.8
/// assert_eq!(lambert(Vec3::Z, Vec3::X), 0.0); // grazing, 90°
/// assert_eq!(lambert(Vec3::Z, Vec3::NEG_Z), 0.0); // behind: zero, not −1
/// ```
#[inline]
#[must_use]
pub fn lambert(n: Vec3, l: Vec3) -> Real {
    let c = clamp_unit(n.dot(l));
    if c.is_nan() { nan_if_any(&[n, l], 0.0) } else { c }
}

// Hand-worked cases: each value is exact in binary floating point.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        assert_eq!(lambert(Vec3::Z, Vec3::new(0.0, 0.6, 0.8)), 0.8);
        // 0.6·0.8 + 0.8·0.6 = 0.96, within an ulp (0.6 and 0.8 are not exact in binary).
        let c = lambert(Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, 0.8, 0.6));
        assert!((c - 0.96).abs() <= Real::EPSILON, "{c}");
        assert_eq!(lambert(Vec3::Y, Vec3::new(0.0, -0.6, 0.8)), 0.0);
        // Rounding can push N·L of unit vectors just above 1: clamped.
        assert_eq!(lambert(Vec3::splat(0.6), Vec3::splat(0.6)), 1.0);
    }

    #[test]
    fn total_on_overflow_and_nan() {
        let h = Real::MAX / 2.0;
        // h·h + (−h·h) is ∞ − ∞ in floating point: a finite input, so 0, not NaN.
        assert_eq!(lambert(Vec3::new(h, h, 0.0), Vec3::new(h, -h, 0.0)), 0.0);
        assert!(lambert(Vec3::new(Real::NAN, 0.0, 0.0), Vec3::Z).is_nan());
    }
}
