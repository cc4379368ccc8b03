//! The scalar and vector types of the f32 API (the crate root).
//!
//! The precision-generic sources (`rgb.rs`, `light.rs`, `reflection/`, ...) are compiled
//! twice: once under the crate root with these aliases, once under `phong::f64` with
//! `real64.rs`. They name their types only through `Real` and `Vec3`.

/// The scalar type of this instantiation.
pub(crate) type Real = f32;
/// The 3-vector type of this instantiation.
pub(crate) type Vec3 = glam::Vec3;
/// Mathematical constants of this precision.
pub(crate) use core::f32::consts;
/// Three lanes in one SIMD register where glam has one (`Vec3A`: SSE2, NEON, WASM simd128),
/// for sums of colours (`lighting.rs`).
pub(crate) type Lanes = glam::Vec3A;
