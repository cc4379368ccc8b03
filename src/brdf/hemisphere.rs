//! The gate every BRDF and pdf of this module shares: both directions strictly above the
//! surface.

use super::super::real::{Real, Vec3};

/// `x > 0`, false for NaN: the form of every gate in this module.
#[inline(always)]
pub(super) fn is_positive(x: Real) -> bool {
    x > 0.0
}

/// The least positive `Real` (`2⁻¹⁴⁹` in f32): what a density that must not be 0 rounds to.
pub(super) const LEAST_POSITIVE: Real = Real::MIN_POSITIVE * Real::EPSILON;

/// `c·x` for a density constant `c > 0` and a lobe value `x ≥ 0`, never 0 where `x > 0`:
/// a product that underflows (a subnormal `x` times `c < 1`) gives the least positive
/// `Real` instead, so a pdf is > 0 wherever the BRDF it samples is.
#[inline(always)]
pub(super) fn positive_product(c: Real, x: Real) -> Real {
    not_underflowed(c * x, x)
}

/// `d`, a density computed from a lobe value `x ≥ 0`, or the least positive `Real` where
/// `d` underflowed to 0 although `x > 0`.
#[inline(always)]
pub(super) fn not_underflowed(d: Real, x: Real) -> Real {
    if d == 0.0 && x > 0.0 { LEAST_POSITIVE } else { d }
}

/// `Some((N·L, N·V))` when both are > 0, else `None` (also for NaN).
#[inline(always)]
pub(super) fn both_above(n: Vec3, l: Vec3, v: Vec3) -> Option<(Real, Real)> {
    let (nl, nv) = (n.dot(l), n.dot(v));
    if nl > 0.0 && nv > 0.0 { Some((nl, nv)) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gate() {
        assert_eq!(both_above(Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::Z), Some((0.8, 1.0)));
        assert_eq!(both_above(Vec3::Z, Vec3::X, Vec3::Z), None); // grazing L
        assert_eq!(both_above(Vec3::Z, Vec3::Z, Vec3::new(0.0, 0.6, -0.8)), None); // V below
        assert_eq!(both_above(Vec3::Z, Vec3::splat(Real::NAN), Vec3::Z), None);
    }

    #[test]
    fn positive_products_do_not_underflow_to_zero() {
        assert_eq!(positive_product(0.5, 0.25), 0.125);
        assert_eq!(positive_product(0.25, 0.0), 0.0);
        // 2⁻¹⁴⁹·0.25 rounds to 0: the least positive value instead.
        assert_eq!(positive_product(0.25, LEAST_POSITIVE), LEAST_POSITIVE);
        assert_eq!(LEAST_POSITIVE.to_bits(), 1); // the least subnormal, in f32 and f64
    }
}
