//! Classic shading mathematics: the ambient, Lambert, Phong and Blinn-Phong terms, linear
//! RGB, lights and the sum over lights, as pure `no_std` functions on [`glam`] vectors.
//!
//! ```
//! use phong::{Light, Lighting, Material, Rgb, Viewer, glam::Vec3, srgb::Srgb8};
//!
//! let lights = [Light::directional(Vec3::new(1.0, 1.0, 1.0), Rgb::WHITE)];
//! let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Infinite(Vec3::Z));
//! let plastic = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::new(0.8, 0.1, 0.1)).specular(Rgb::splat(0.5)).shininess(50.0).build()?;
//!
//! let c = scene.shade(&plastic, Vec3::ZERO, Vec3::Z); // linear, HDR
//! // By hand: N·L = 1/√3 ≈ 0.57735, N·H = (1 + 1/√3)/‖L + V‖ ≈ 0.88807, 0.88807^50 ≈ 0.00264.
//! // r = 0.1·0.2 + 0.8·0.57735 + 0.5·0.00264 ≈ 0.48320; g = b ≈ 0.07906.
//! assert!((c.r - 0.48320).abs() < 1e-4 && (c.g - 0.07906).abs() < 1e-4);
//! let pixel = Srgb8::from_linear(c); // encode once, at the edge: 255·0.72420, 255·0.31150
//! assert_eq!(pixel, Srgb8::new(185, 79, 79));
//! # Ok::<(), phong::MaterialError>(())
//! ```
//!
//! # The model
//! The classic illumination equation (Phong 1975, with Blinn's 1977 half-vector lobe as
//! an option and OpenGL 2.1's emission and light factors), per point and per channel:
//!
//! `I = ke + Ia ⊙ ka + Σᵢ fᵢ·Iᵢ ⊙ (kd·max(N·Lᵢ, 0) + ks·lobe(N, Lᵢ, V))`
//!
//! with `lobe` either Phong's `max(R·V, 0)^n` or Blinn's `max(N·H, 0)^n`, both 0 where
//! `N·Lᵢ ≤ 0`. The terms are in [`reflection`]; [`Lighting::shade`] sums them over the
//! lights of a scene, with each light's attenuation and spot factor `fᵢ`.
//!
//! # Conventions
//! - **Directions point away from the surface.** `N` is the outward normal, `L` points
//!   from the surface toward the light, `V` from the surface toward the viewer. (glam's
//!   `reflect` takes the incident direction, so `R = (-L).reflect(N)`.)
//! - **Unit length.** The `n`, `l`, `v` arguments of the [`reflection`] functions must be
//!   unit vectors. [`Lighting::shade`] normalises its normal, as the batch path does. Light and viewer
//!   directions given to constructors ([`Light::directional`], [`Light::with_spot`],
//!   [`Viewer::Infinite`] through [`Lighting::new`]) may have any length: they are
//!   normalised once, there. Positions are in any one space (world or eye) of your choice.
//! - **Linear colour.** All colours ([`Rgb`]) are linear RGB: light adds and scales
//!   linearly only there. sRGB ([`srgb::Srgb8`]) is for the edges: decode inputs, encode
//!   the result. The types cannot be mixed by accident.
//! - **Angles** are in radians (the spot cutoff; OpenGL uses degrees).
//! - **Total functions.** Every term returns a value in [0, 1] for every finite input,
//!   and nothing panics. NaN inputs give NaN results (details per function).
//!
//! # Reflection model vs. shading scheme
//! *Phong reflection* (this crate's [`reflection::phong`]) is a lighting formula;
//! *Phong shading* is a way of interpolating normals across a triangle before applying a
//! formula. They share a name and nothing else; this crate keeps them in separate modules.
//! Flat, Gouraud and Phong shading, and a chooser of the cheapest one a triangle needs,
//! are in [`shading`].
//!
//! # Precision
//! The crate root is f32. [`f64`](mod@f64) is the same API in f64, compiled from the same
//! sources: the numerical reference to check f32 results against. Import it under another
//! name, `use phong::f64 as reference;`: a plain `use phong::f64;` shadows the primitive
//! type's module in that scope, so `f64::consts::PI` or `f64::EPSILON` stop resolving.
//! `From` widens f32 values into the twin exactly; `to_f32` narrows them back.
//!
//! # glam
//! The API takes glam **0.34** vectors; the crate re-exports that glam as
//! [`phong::glam`](glam), so `use phong::glam::Vec3;` always names the right version.
//!
//! # Features
//! - `std` (default): maths from `std`.
//! - `libm`: maths from the [`libm`](https://docs.rs/libm) crate, for targets without
//!   `std` (build with `--no-default-features --features libm`). When both are on, `libm`
//!   is used, as glam does. One of the two is required.
//! - `approx`: [`approx`](https://docs.rs/approx) 0.5's `AbsDiffEq`, `RelativeEq` and
//!   `UlpsEq` for [`Rgb`] (the version glam's own `approx` support uses).
//! - `serde`: `Serialize` and `Deserialize` for [`Rgb`], [`Material`], [`Light`] and the
//!   types they contain ([`Source`], [`Attenuation`], [`Spot`], [`Lobe`], [`Viewer`]), in
//!   both precisions; deserialising runs the validating constructors, so a file cannot
//!   hold a material or light they would refuse. Turns on `glam/serde`.
//! - `bytemuck`: `Pod` and `Zeroable` for [`Rgb`], [`GpuMaterial`], [`GpuLight`] and
//!   [`GpuViewer`] (the material, light and viewer laid out for std140/std430 shader
//!   buffers; [`wgsl`] is the shader side). Turns on `glam/bytemuck`.
//! - `tobj`: [`Material::from_tobj`] and [`Mtl::from_tobj`], an MTL material read by
//!   [`tobj`](https://docs.rs/tobj) mapped in one call (needs `std`).
//! - `mint`: glam's own [`mint`](https://docs.rs/mint) conversions, so `mint::Vector3`
//!   values from other crates convert to the `Vec3` this API takes with `.into()`.
//! - `rayon`: `batch::par_shade` and `batch::par_shade_at`, the batch path split into
//!   cache-sized chunks across `rayon`'s thread pool, bit-identical to the serial calls.
//!   Turns on `std`.
//!
//! The crate is `#![no_std]` unless `std` is on, never allocates (lights come in as a
//! slice), and contains no `unsafe` code.

#![cfg_attr(not(feature = "std"), no_std)]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![allow(clippy::duplicate_mod, reason = "phong::f64 compiles the same precision-generic sources again, by design")]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "phong needs a maths backend: enable the `std` feature (the default) or the `libm` feature \
     (for no_std targets: `--no-default-features --features libm`)"
);

mod gpu_light;
mod gpu_material;
mod gpu_viewer;
mod lobe;
mod math;
mod mtl_report;
#[cfg(feature = "tobj")]
mod mtl_tobj;
mod single;

pub mod batch;
pub mod f64;
pub mod power;
pub mod shading;
pub mod srgb;
pub mod wgsl;

/// The [`glam`] this crate's API is written in (glam **0.34**), re-exported.
///
/// Vectors passed to phong must be this glam's `Vec3`/`DVec3`: a `Vec3` of any other glam
/// version is a different type (error E0308). Write `use phong::glam::Vec3;` instead of
/// adding glam to your own `Cargo.toml`, or pin the same version there (`glam = "0.34"`).
///
/// ```
/// use phong::glam::Vec3;
/// assert_eq!(phong::reflection::lambert(Vec3::Z, Vec3::Z), 1.0);
/// ```
pub use glam;
pub use gpu_light::GpuLight;

pub use gpu_material::GpuMaterial;
pub use gpu_viewer::GpuViewer;
pub use single::*;

/// The README's Rust examples, compiled and run as doctests so they stay true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
