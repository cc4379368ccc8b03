//! The reflection model: the terms of the classic illumination equation at one point.
//!
//! `I = Ia ⊙ ka + Σᵢ Iᵢ ⊙ (kd·lambert(N, Lᵢ) + ks·lobe(N, Lᵢ, V))`
//!
//! This module holds the *lighting model*, evaluated at a point: [`ambient`], [`lambert`]
//! and the two specular lobes, [`phong`] (Phong 1975, `(R·V)^n`) and [`blinn_phong`]
//! (Blinn 1977, `(N·H)^n`). It is not *Phong shading*, the interpolation scheme that
//! interpolates normals across a triangle and calls this model per pixel; the classic
//! texts insist the two are different things, and so does the crate: smoothing
//! schemes (flat, Gouraud, [Phong shading](crate::shading::PhongShading)) are kept out of
//! this module, in [`shading`](crate::shading). The sum over
//! lights, with attenuation and spot cones, is [`Lighting::shade`](super::Lighting::shade).
//!
//! # Conventions
//! - `N`, `L`, `V` all point **away from the surface**: `L` toward the light, `V` toward
//!   the viewer. All three must be **unit length** for the results to mean what the
//!   formulas say.
//! - Results are in [0, 1] for *every* finite input, unit or not (the functions are total:
//!   no panic, no NaN, no value outside [0, 1]). Non-unit vectors are evaluated as
//!   written and clamped; the values are then no longer cosines.
//! - Both specular lobes are gated: 0 wherever `N·L ≤ 0` (no highlight on the unlit side,
//!   as OpenGL's fixed function and the ARB `LIT` rule). The base is clamped to [0, 1]
//!   before the power, and `0^0 = 1`: shininess 0 gives 1 over the whole lit side.
//! - NaN: a NaN in `N` or `L` gives NaN. A NaN in `V` or in the shininess gives NaN on
//!   the lit side (`N·L > 0`) and 0 on the unlit side, where the gate means they are
//!   never read. Negative shininess is treated as 0.

mod ambient;
mod blinn_phong;
mod lambert;
mod lobe;
mod phong;

pub use ambient::ambient;
pub use blinn_phong::blinn_phong;
pub(crate) use blinn_phong::blinn_phong_lit;
pub use lambert::lambert;
pub use phong::phong;
pub(crate) use phong::phong_lit;
