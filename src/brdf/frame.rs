//! A local frame about a unit axis: where the samplers build their directions.
//!
//! The frame is glam's [`any_orthonormal_pair`](glam::Vec3::any_orthonormal_pair), which is
//! the branchless construction of Duff, Burgess, Christensen, Hery, Kensler, Liani and
//! Villemin, "Building an Orthonormal Basis, Revisited" (JCGT 6(1), 2017):
//!
//! `s = sign(z), a = −1/(s + z), b = x·y·a`,
//! `T = (1 + s·x²·a, s·b, −s·x)`, `B = (b, s + y²·a, −y)`.
//!
//! It has no branch and no near-singular case: the only division is by `s + z` with
//! `|s + z| ≥ 1`, so its error is a few ulps for every unit axis, including `±Z` and the
//! neighbourhood of `z = −1`, where Frisvad's 2012 version divides by `1 + z` and loses
//! precision. (`sign(−0) = −1`, which keeps `s + z` away from 0 at `z = −0` too.)

use super::super::real::{Real, Vec3};

/// `local.x·T + local.y·B + local.z·axis`, with `(T, B, axis)` orthonormal.
#[inline(always)]
pub(super) fn to_world(axis: Vec3, x: Real, y: Real, z: Real) -> Vec3 {
    let (t, b) = axis.any_orthonormal_pair();
    t * x + b * y + axis * z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_orthonormal_even_at_the_poles() {
        for axis in [Vec3::Z, Vec3::NEG_Z, Vec3::X, Vec3::new(0.0, 0.6, -0.8), Vec3::new(0.6, 0.8, -0.0)] {
            let (t, b) = axis.any_orthonormal_pair();
            for (what, got) in [("t·t", t.dot(t)), ("b·b", b.dot(b))] {
                assert!((got - 1.0).abs() < 4.0 * Real::EPSILON, "{axis}: {what} = {got}");
            }
            for (what, got) in [("t·b", t.dot(b)), ("t·axis", t.dot(axis)), ("b·axis", b.dot(axis))] {
                assert!(got.abs() < 4.0 * Real::EPSILON, "{axis}: {what} = {got}");
            }
            // local z maps to the axis itself
            assert_eq!(to_world(axis, 0.0, 0.0, 1.0), axis);
        }
    }
}
