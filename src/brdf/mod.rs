//! The physically based form: energy-normalised BRDFs, importance sampling and pdfs, for
//! ray tracers and path tracers.
//!
//! The classic terms of [`reflection`](super::reflection) are *lighting formulas*: `kd·(N·L)`
//! and `ks·lobe` are multiplied by a light's intensity and summed. A ray tracer needs the
//! *bidirectional reflectance distribution function* `f_r(L, V)` instead, in sr⁻¹, which it
//! integrates against incoming radiance:
//!
//! `L_o(V) = ∫_Ω f_r(L, V) · L_i(L) · (N·L) dω_L`
//!
//! For that integral to conserve energy, the *directional albedo*
//! `a(V) = ∫_Ω f_r(L, V)·(N·L) dω_L` must stay ≤ 1. The classic lobes do not: `(R·V)^n`
//! alone reflects more the wider it is, and its albedo depends on `n`. This module divides
//! each lobe by its integral:
//!
//! | lobe | `f_r` (per unit reflectance) | albedo at `V = N` |
//! | --- | --- | --- |
//! | [`lambert`] | `1/π` | 1 |
//! | [`modified_phong`] (Lafortune & Willems 1994) | `(n+2)/(2π)·max(R·V, 0)^n` | 1 |
//! | [`blinn_phong`], [`BlinnPhongNorm::Exact`] (Giesen 2009) | `(n+2)(n+4)/(8π(2^(−n/2)+n))·max(N·H, 0)^n` | 1 |
//! | [`blinn_phong`], [`BlinnPhongNorm::Approximate`] | `(n+8)/(8π)·max(N·H, 0)^n` | up to 1.0752 (n ≈ 8.8) |
//!
//! A material is `f_r = kd·lambert + ks·lobe` ([`Brdf`]); it conserves energy when
//! `kd + ks ≤ 1` per channel ([`check_energy`], [`conserve_energy`]). `docs/brdf.md` derives
//! every constant and sampling formula and charts the albedo against `n`.
//!
//! # Sampling
//! Every lobe has a sampler that maps two uniform numbers `u ∈ [0, 1)²` (the caller owns the
//! random source) to a direction `L` and its probability density, and a `*_pdf(N, L, V)`
//! function that returns the same density for any `L`:
//! [`sample_cosine`]/[`cosine_pdf`], [`sample_modified_phong`]/[`modified_phong_pdf`],
//! [`sample_blinn_phong`]/[`blinn_phong_pdf`], and [`Brdf::sample`]/[`Brdf::pdf`], which
//! picks a lobe by its weight. The pdf is > 0 wherever `f_r` > 0, so no energy is
//! unsampleable; a sampled direction that falls below the surface (the tail of a glossy
//! lobe near grazing angles) is returned as `None`, and the pdf functions are 0 there: they
//! are the density of the samples that are returned, and integrate to `P(Some)` ≤ 1.
//!
//! # Conventions
//! - As everywhere in the crate, `N`, `L`, `V` point **away from the surface** and are
//!   **unit length**. `f_r` is symmetric in `L` and `V` (Helmholtz reciprocity).
//! - **Both directions must be strictly above the surface** (`N·L > 0` and `N·V > 0`),
//!   otherwise `f_r` and every pdf are 0. This is stricter than the classic terms, which
//!   only gate on `N·L`.
//! - `n` (the shininess) is finite and ≥ 0; negative `n` is read as 0. `0^0 = 1`, as in the
//!   classic terms: at `n = 0` both normalised specular lobes are the constant `1/π` over
//!   the whole upper hemisphere (the invariant tf-graphics tests). `n = ∞` (a mirror, a
//!   delta distribution) has no finite BRDF: the lobe functions then return NaN or ∞, and
//!   [`Brdf::new`] refuses it.
//! - Pure functions: `no_std`, no allocation, no panic. NaN in a direction makes the
//!   `> 0` gates fail, so `f_r` and the pdfs give 0 and the samplers `None`.
//! - Every power `x^n` of a lobe goes through one private function (today the crate's
//!   `powf` shim), so that it can be routed through the crate's power kernels in one place.
//!
//! ```
//! use phong::brdf::{Brdf, SpecularLobe};
//! use phong::Rgb;
//! use glam::Vec3;
//! let plastic = Brdf::new(Rgb::splat(0.5), Rgb::splat(0.25), 20.0, SpecularLobe::ModifiedPhong)?;
//! let (n, v) = (Vec3::Z, Vec3::Z);
//! // One bounce of a path tracer: sample L from the BRDF, weight = f_r·(N·L)/pdf.
//! if let Some(s) = plastic.sample(n, v, [0.3, 0.7]) {
//!     let weight = s.value * (s.cos_theta / s.pdf);
//!     // kd + ks ≤ 1 and the pdf follows f_r closely: the weight stays bounded.
//!     assert!(weight.max_channel() <= 1.5);
//! }
//! # Ok::<(), phong::brdf::BrdfError>(())
//! ```

mod blinn_phong;
mod cosine;
mod energy;
mod frame;
mod hemisphere;
mod lambert;
mod lobe_sampling;
mod material_sampler;
mod modified_phong;
mod power;
mod sampling;

pub use blinn_phong::{BlinnPhongNorm, blinn_phong, blinn_phong_normalization};
pub use cosine::{cosine_pdf, sample_cosine};
pub use energy::{EnergyError, check_energy, conserve_energy};
pub use lambert::lambert;
pub use lobe_sampling::{blinn_phong_pdf, modified_phong_pdf, sample_blinn_phong, sample_modified_phong};
pub use material_sampler::{Brdf, BrdfError, BrdfSample, SpecularLobe};
pub use modified_phong::{modified_phong, modified_phong_normalization};
pub use sampling::Sample;
