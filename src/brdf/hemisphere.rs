//! The gate every BRDF and pdf of this module shares: both directions strictly above the
//! surface.

use super::super::real::{Real, Vec3};

/// `x > 0`, false for NaN: the form of every gate in this module.
#[inline(always)]
pub(super) fn is_positive(x: Real) -> bool {
    x > 0.0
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
}
