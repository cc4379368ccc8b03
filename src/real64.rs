//! The scalar and vector types of the `phong::f64` twin.
//!
//! See `real.rs`: the same sources are compiled again with these aliases.

/// The scalar type of this instantiation.
pub(crate) type Real = f64;
/// The 3-vector type of this instantiation.
pub(crate) type Vec3 = glam::DVec3;
/// Mathematical constants of this precision.
pub(crate) use core::f64::consts;
/// Three lanes for sums of colours (`lighting.rs`); glam has no SIMD `f64` vector.
pub(crate) type Lanes = glam::DVec3;
