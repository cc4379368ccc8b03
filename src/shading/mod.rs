//! Shading schemes: flat, Gouraud and Phong shading of a triangle, and a chooser that
//! picks the cheapest one a triangle needs.
//!
//! A *shading scheme* decides where on a triangle the lighting model is evaluated and how
//! the results are spread over the face; the model itself (ambient, Lambert, and the
//! specular lobes including Phong's `(R·V)^n`) is the [reflection model](crate::reflection),
//! summed over lights by [`Lighting::shade`](crate::Lighting::shade). Classic texts
//! insist the two are not the same thing: *Phong shading* ([`PhongShading`]) is an
//! interpolation scheme that can drive either lobe, and the Phong *reflection model*
//! ([`reflection::phong`](crate::reflection::phong)) can be used with any scheme.
//!
//! | scheme | evaluates the model | then |
//! |---|---|---|
//! | [`Flat`] | once, at the centroid with the face normal | one colour per face |
//! | [`Gouraud`] | at the three vertices | interpolates the colours |
//! | [`PhongShading`] | per sample, with the interpolated, renormalised normal | — |
//!
//! Every scheme has a *prepared* form: `new(&lighting, &material, &triangle)` does the
//! per-triangle work once, then `at(bary)` answers per sample. [`Scheme`] names the three
//! and [`Scheme::prepare`] returns a [`Prepared`] enum, so a rasteriser can switch scheme
//! per triangle without generics in its inner loop. [`Scheme::cheapest`] chooses, per
//! triangle, the cheapest scheme whose error against Phong shading stays within a
//! tolerance; `docs/shading.md` derives its bound and measures it.
//!
//! **Spans.** [`Prepared::shade_span`] shades many samples of one prepared triangle in one
//! call (barycentric weights in, linear RGB out, structure of arrays): flat shading fills,
//! Gouraud interpolates its vertex colours, Phong shading interpolates normals and
//! positions in chunks of [`SPAN_CHUNK`] and shades them through the [batch](crate::batch)
//! path. That is how a rasteriser should call the schemes: per span, not per pixel.
//!
//! **Barycentric weights.** `bary = (w₀, w₁, w₂)` are the weights of the three vertices,
//! summing to 1. A rasteriser interpolating in screen space must *perspective-correct*
//! them first (interpolate `wᵢ/z` and `1/z` linearly, then divide), as GPUs do for every
//! varying; the schemes do not know about the projection.
//!
//! **Precision.** f32 only (the crate root's types); there is no f64 twin of this module.
//! Nothing allocates, everything is `no_std`.
//!
//! ```
//! use phong::shading::{Scheme, Triangle};
//! use phong::{Light, Lighting, Material, Rgb, Viewer};
//! use glam::Vec3;
//! let lights = [Light::directional(Vec3::new(0.0, 0.0, 1.0), Rgb::WHITE)];
//! let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
//! let m = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.7)).specular(Rgb::splat(0.3)).shininess(40.0).build()?;
//! let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::Z, Vec3::Z]);
//!
//! let scheme = Scheme::cheapest(&scene, &m, &t, 0.5 / 255.0);
//! let shader = scheme.prepare(&scene, &m, &t);
//! for bary in [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.25, 0.25, 0.5)] {
//!     // Equal normals, directional light, infinite viewer: H = N = +z everywhere,
//!     // so every point is 0.1·0.2 + 0.7 + 0.3 = 1.02.
//!     assert!((shader.at(bary).r - 1.02).abs() < 1e-5);
//! }
//! # Ok::<(), phong::MaterialError>(())
//! ```

mod chooser;
mod flat;
mod gouraud;
mod phong_shading;
mod phong_triangle;
mod scheme;
mod span;
mod triangle;

pub use chooser::ErrorBounds;
pub use flat::Flat;
pub use gouraud::Gouraud;
pub use phong_shading::PhongShading;
pub use phong_triangle::PhongTriangle;
pub use scheme::{Prepared, Scheme};
pub use span::{SPAN_CHUNK, Span};
pub use triangle::Triangle;
