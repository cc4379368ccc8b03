//! Private helpers that turn a vector into a unit direction without losing precision,
//! overflowing or inventing a direction.
//!
//! `v / ‖v‖` is computed directly when `‖v‖²` is a normal, finite number. When the squares
//! underflow (‖v‖ below about 1e-19 in f32) or overflow (above about 1e19), `v` is first
//! divided by its largest component, which is exact in direction, so any finite non-zero
//! vector gets its true direction. A zero vector gives zero (no direction), NaN gives NaN.

use super::real::{Lanes, Real, Vec3};
use crate::math;

/// Below this, `‖v‖²` may have lost bits to underflow: take the scaled path.
const TINY: Real = Real::MIN_POSITIVE / Real::EPSILON;

/// `(‖v‖, v / ‖v‖)`, or `(0, 0)` for the zero vector; NaN in, NaN out.
///
/// Always inlined: the common case is one range check, a square root and a division,
/// and an out-of-line call returned its `(Real, Vec3)` through memory (perf,
/// `benches/terms.rs`); the rare cases stay in a cold function. The cold functions take
/// components, not `Vec3`s: a `Vec3` argument is passed through a stack copy, written as
/// 8 + 4 bytes, which the inlined hot path then read back as 4 + 8 (a store-forwarding
/// stall on every call, even where the cold path is never taken).
#[inline(always)]
pub(crate) fn length_and_unit(v: Vec3) -> (Real, Vec3) {
    let len2 = v.length_squared();
    if (TINY..Real::INFINITY).contains(&len2) {
        let len = math::sqrt(len2);
        (len, divided(v, len))
    } else {
        length_and_unit_scaled(v.x, v.y, v.z)
    }
}

/// `v / len`, as one division of three lanes (`Vec3A`, one SSE register for `f32`) where
/// `Vec3`'s is a scalar and a two-lane division: one divider operation fewer per unit
/// vector, of the three or four each `shade` sample needs. Lane-wise IEEE: the same bits.
#[inline(always)]
fn divided(v: Vec3, len: Real) -> Vec3 {
    Vec3::from(Lanes::from(v) / len)
}

/// `v / ‖v‖`, or zero for the zero vector; NaN in, NaN out.
#[inline(always)]
pub(crate) fn unit_or_zero(v: Vec3) -> Vec3 {
    length_and_unit(v).1
}

/// `(‖to − from‖, (to − from)/‖to − from‖)` for two points, also where the difference
/// of two finite points overflows f32 (e.g. `3e38 − (−3e38)`): then both are halved first
/// (exact for such magnitudes) and the length doubled, so the direction stays exact and
/// the length becomes `+∞` only if it truly exceeds `Real::MAX`. Zero for equal points;
/// NaN in, NaN out; an infinite point gives NaN (no single direction).
///
/// Always inlined, as [`length_and_unit`]; everything but the common case is in
/// [`length_and_unit_between_rare`].
#[inline(always)]
pub(crate) fn length_and_unit_between(to: Vec3, from: Vec3) -> (Real, Vec3) {
    let d = to - from;
    let len2 = d.length_squared();
    if (TINY..Real::INFINITY).contains(&len2) {
        // The common case: one range check, as in `length_and_unit`.
        let len = math::sqrt(len2);
        (len, divided(d, len))
    } else {
        length_and_unit_between_rare(to.x, to.y, to.z, from.x, from.y, from.z)
    }
}

/// [`length_and_unit_between`] where `‖to − from‖²` is outside `[TINY, ∞)`: tiny, huge,
/// zero, infinite, NaN, or a finite difference that overflowed.
#[cold]
#[inline(never)]
fn length_and_unit_between_rare(tx: Real, ty: Real, tz: Real, fx: Real, fy: Real, fz: Real) -> (Real, Vec3) {
    let (to, from) = (Vec3::new(tx, ty, tz), Vec3::new(fx, fy, fz));
    let d = to - from;
    if d.is_finite() || !(to.is_finite() && from.is_finite()) {
        length_and_unit_scaled(d.x, d.y, d.z)
    } else {
        overflowed_difference(to, from)
    }
}

/// [`length_and_unit_between`] for finite points whose difference overflowed.
#[cold]
fn overflowed_difference(to: Vec3, from: Vec3) -> (Real, Vec3) {
    let (half, unit) = length_and_unit(to * 0.5 - from * 0.5);
    (half * 2.0, unit)
}

/// The slow, exact-in-direction path for tiny, huge, zero, infinite and NaN vectors.
#[cold]
#[inline(never)]
fn length_and_unit_scaled(x: Real, y: Real, z: Real) -> (Real, Vec3) {
    let v = Vec3::new(x, y, z);
    if v.is_nan() {
        return (Real::NAN, Vec3::splat(Real::NAN));
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return (0.0, Vec3::ZERO);
    }
    // Dividing by the largest |component| puts it at exactly ±1: no under- or overflow
    // below. For an infinite component this gives NaN (no single direction), documented.
    let u = v / m;
    let len_u = math::sqrt(u.length_squared());
    (m * len_u, u / len_u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_on_axis_and_pythagorean_vectors() {
        assert_eq!(length_and_unit(Vec3::new(3.0, 0.0, 4.0)), (5.0, Vec3::new(0.6, 0.0, 0.8)));
        assert_eq!(length_and_unit(Vec3::new(0.0, -2.0, 0.0)), (2.0, Vec3::NEG_Y));
    }

    #[test]
    fn tiny_and_huge_keep_their_direction() {
        let s = Real::MIN_POSITIVE; // squares underflow to zero
        assert_eq!(unit_or_zero(Vec3::new(3.0 * s, 0.0, 4.0 * s)), Vec3::new(0.6, 0.0, 0.8));
        let h = Real::MAX / 8.0; // squares overflow to infinity
        assert_eq!(unit_or_zero(Vec3::new(3.0 * h, 4.0 * h, 0.0)), Vec3::new(0.6, 0.8, 0.0));
    }

    #[test]
    fn overflowing_differences_keep_their_direction() {
        // 0.75·MAX − (−0.75·MAX) = 1.5·MAX overflows; the direction is +x, the length ∞.
        let a = Vec3::new(0.75 * Real::MAX, 0.0, 0.0);
        assert_eq!(length_and_unit_between(a, -a), (Real::INFINITY, Vec3::X));
        // (0, 0.75·MAX, 0.5·MAX) − (0, −0.75·MAX, −0.5·MAX): direction (0, 3, 2)/√13.
        let b = Vec3::new(0.0, 0.75 * Real::MAX, 0.5 * Real::MAX);
        let (d, u) = length_and_unit_between(b, -b);
        assert_eq!(d, Real::INFINITY);
        let e = Vec3::new(0.0, 3.0, 2.0) / math::sqrt(13.0 as Real);
        assert!((u - e).abs().max_element() <= 2.0 * Real::EPSILON, "{u:?}");
        assert_eq!(length_and_unit_between(Vec3::new(0.0, 3.0, 4.0), Vec3::ZERO), (5.0, Vec3::new(0.0, 0.6, 0.8)));
        assert!(length_and_unit_between(Vec3::splat(Real::INFINITY), Vec3::ZERO).1.is_nan());
    }

    #[test]
    fn zero_gives_zero_and_nan_gives_nan() {
        assert_eq!(length_and_unit(Vec3::ZERO), (0.0, Vec3::ZERO));
        assert!(unit_or_zero(Vec3::new(0.0, Real::NAN, 0.0)).is_nan());
    }
}
