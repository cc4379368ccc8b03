//! What the two specular lobes share: the clamp of the base, the power with `0^0 = 1`,
//! and telling NaN inputs from overflow.

use super::super::real::{Real, Vec3};
use crate::math;

/// `x` clamped to [0, 1]; NaN stays NaN.
#[inline(always)]
pub(crate) fn clamp_unit(x: Real) -> Real {
    x.clamp(0.0, 1.0)
}

/// `clamp(base, 0, 1)^n` with `0^0 = 1`, negative `n` read as 0, NaN in either → NaN.
///
/// IEEE `pow` returns 1 for `NaN^0` and `1^NaN`, which would hide a NaN input: both are
/// caught here. For `n > 0`: `0^n = 0`, `1^n = 1`, and `x^∞ = 0` for `x < 1`, so the
/// result stays in [0, 1] for every exponent, huge or infinite.
#[inline(always)]
pub(crate) fn lobe_power(base: Real, shininess: Real) -> Real {
    let x = clamp_unit(base);
    if shininess > 0.0 {
        math::powf(x, shininess)
    } else if x.is_nan() || shininess.is_nan() {
        Real::NAN
    } else {
        1.0
    }
}

/// The result for a computation that came out NaN: NaN if an input holds a NaN,
/// otherwise (finite or infinite inputs whose products overflowed to `∞ − ∞`) `fallback`.
#[cold]
pub(crate) fn nan_if_any(vectors: &[Vec3], fallback: Real) -> Real {
    if vectors.iter().any(|v| v.is_nan()) { Real::NAN } else { fallback }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_edge_cases() {
        assert_eq!(lobe_power(0.0, 0.0), 1.0); // 0^0 = 1
        assert_eq!(lobe_power(-0.5, 0.0), 1.0); // clamped to 0, then 0^0
        assert_eq!(lobe_power(0.3, -2.0), 1.0); // negative n read as 0
        assert_eq!(lobe_power(0.0, 5.0), 0.0);
        assert_eq!(lobe_power(1.0, 1e30), 1.0);
        assert_eq!(lobe_power(1.5, 3.0), 1.0); // clamped to 1
        assert_eq!(lobe_power(0.999, Real::INFINITY), 0.0);
        assert!(lobe_power(Real::NAN, 0.0).is_nan());
        assert!(lobe_power(1.0, Real::NAN).is_nan());
        assert!(lobe_power(Real::NAN, 2.0).is_nan());
    }
}
