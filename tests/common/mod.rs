//! Shared test support: the one tolerance table, input strategies, and a checker whose
//! failure message prints the inputs, the expected and the actual value.
#![allow(dead_code, reason = "each test file uses a different subset of the helpers")]

pub mod reference;
pub mod tolerance;

use glam::{DVec3, Vec3};
use proptest::prelude::*;
use std::fmt::Debug;

/// A unit vector in f32, uniform enough on the sphere for property tests.
pub fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, -1.0f32..=1.0, -1.0f32..=1.0)
        .prop_filter("not too short to normalise", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

/// Shininess over the range that matters: 0 (the 0^0 case), small, typical, huge.
pub fn shininess() -> impl Strategy<Value = f32> {
    prop_oneof![Just(0.0f32), 0.0f32..4.0, 1.0f32..200.0, 200.0f32..5000.0]
}

/// Any finite f32, with the specials weighted in: zeros, subnormals, huge values.
pub fn any_finite() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => -2.0f32..2.0,
        1 => Just(0.0f32),
        1 => Just(-0.0f32),
        1 => prop::num::f32::SUBNORMAL | prop::num::f32::POSITIVE | prop::num::f32::NEGATIVE,
        1 => prop::num::f32::NORMAL | prop::num::f32::POSITIVE | prop::num::f32::NEGATIVE,
    ]
}

/// A vector of any finite components.
pub fn any_finite_vec() -> impl Strategy<Value = Vec3> {
    (any_finite(), any_finite(), any_finite()).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Widens an f32 vector exactly.
pub fn wide(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// Panics with the inputs, expected and actual values when `|actual - expected| > tol`.
#[track_caller]
pub fn check_close(what: &str, inputs: &dyn Debug, expected: f64, actual: f64, tol: f64) {
    let err = (actual - expected).abs();
    // A NaN error (NaN actual or expected) must fail too.
    if err.is_nan() || err > tol {
        panic!(
            "{what}: |actual - expected| = {err:e} > tolerance {tol:e}\n  inputs:   {inputs:?}\n  expected: {expected:e}\n  actual:   {actual:e}"
        );
    }
}

/// Panics with the inputs and the value when `cond` is false.
#[track_caller]
pub fn check(what: &str, inputs: &dyn Debug, value: &dyn Debug, cond: bool) {
    if !cond {
        panic!("{what} does not hold\n  inputs: {inputs:?}\n  value:  {value:?}");
    }
}
