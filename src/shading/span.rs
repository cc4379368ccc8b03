//! Shaded spans: a prepared triangle shaded at many samples in one call, through the
//! [batch](crate::batch) path.
//!
//! A rasteriser finds the samples a triangle covers (a row of pixels, or every pixel of the
//! triangle) and their perspective-corrected barycentric weights; a *span* is that list, in
//! structure-of-arrays form. [`Prepared::shade_span`] writes their linear RGB:
//!
//! | scheme | per sample |
//! |---|---|
//! | [`Flat`](super::Flat) | the face colour, copied |
//! | [`Gouraud`](super::Gouraud) | `w₀·C₀ + w₁·C₁ + w₂·C₂`, the same operations as `at` |
//! | [`PhongShading`](super::PhongShading) | `N = Σ wᵢ·nᵢ` (the face normal where it cancels), `P = Σ wᵢ·pᵢ`, then [`batch::shade`](crate::batch::shade) |
//!
//! Phong shading interpolates [`SPAN_CHUNK`] samples at a time into stack buffers (one fused
//! loop the compiler vectorises, compiled for AVX-512, AVX2 and the baseline and picked at
//! run time like the batch loop; the same operations in the same order as
//! [`Triangle::normal_at`](super::Triangle::normal_at), so the cancelling-normal test picks
//! the face normal for exactly the same samples) and hands each chunk to the batch loop,
//! which normalises `N`. Positions are interpolated only when the scene reads them (a point
//! or spot light, or a [`Viewer::Local`] eye).
//!
//! # Many spans, one batch call
//! [`shade_span`](Prepared::shade_span) prepares the scene for every call (a few hundred
//! nanoseconds for six lights), which outweighs shading a 24-pixel span. A renderer shades
//! faster in either of two ways, both giving the same bits as `shade_span`:
//! - [`shade_span_with`](Prepared::shade_span_with): the span on a
//!   [`PreparedScene`] built once per material;
//! - gathering: [`PhongShading::interpolate`] writes the spans of many triangles of one
//!   material into one buffer of normals and positions, and one
//!   [`PreparedScene::shade`] call per few thousand samples shades them all. A deferred
//!   renderer gathers only each sample's triangle and weights and interpolates the whole
//!   buffer in one pass with [`PhongTriangle::interpolate_many`](super::PhongTriangle::interpolate_many),
//!   from a table of [`PhongTriangle`](super::PhongTriangle)s prepared once per mesh.

use super::phong_shading::PhongShading;
use super::scheme::Prepared;
use super::triangle::CANCELLED;
use crate::batch::{BatchError, PreparedScene, Samples, SceneRef, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use crate::power::{Exact, PowerKernel, Precision};
use crate::{Lighting, Rgb, ShadeParts, Source, Viewer};
use glam::Vec3;

/// Samples a Phong-shaded span interpolates per batch call: 1024 on 64-bit targets, 256
/// elsewhere.
///
/// 1024 samples of normals and positions are 24 KiB of stack, in L1 with the output chunk,
/// and each batch call's set-up and its loop's tail are spread over four times as many
/// samples as with 256 (`cargo bench --bench span`, sun scene: the span from 2.0× to
/// 1.65× the batch on pre-interpolated normals). On 32-bit targets (microcontrollers, whose
/// whole RAM may be a few tens of KiB) 256 samples keep the buffers at 6 KiB.
pub const SPAN_CHUNK: usize = if cfg!(target_pointer_width = "64") { 1024 } else { 256 };

/// The samples of a span: their barycentric weights and, optionally, per-sample colours
/// (a texture's) that multiply the material's reflectances, as in the batch path's
/// [`Samples`].
///
/// - `bary`: the weights `(w₀, w₁, w₂)` of each sample as three slices (`x` holds the
///   `w₀`s), perspective-corrected by the caller and summing to 1, as for
///   [`at`](Prepared::at).
/// - `diffuse`: per-sample albedo `A_d ≥ 0` multiplying `kd`; `specular`: `A_s ≥ 0`
///   multiplying `ks`. Sample `i` is then `ambient + A_d[i] ⊙ diffuse + A_s[i] ⊙ specular`
///   with the parts of [`Lighting::shade_parts`] (the albedo does not touch
///   `ke + Ia ⊙ ka`); Gouraud interpolates the three parts of its vertices separately and
///   flat shading keeps those of its one evaluation, so the texture stays sharp whatever
///   the scheme.
///
/// ```
/// use phong::batch::{Soa3, SoaRgb};
/// use phong::shading::Span;
/// let (w0, w1, w2) = ([1.0_f32, 0.5], [0.0_f32, 0.5], [0.0_f32, 0.0]);
/// let red = ([1.0_f32; 2], [0.0_f32; 2], [0.0_f32; 2]);
/// let s = Span::new(Soa3 { x: &w0, y: &w1, z: &w2 }).with_diffuse(SoaRgb { r: &red.0, g: &red.1, b: &red.2 });
/// assert!(s.diffuse.is_some() && s.specular.is_none());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Span<'a> {
    /// The barycentric weights.
    pub bary: Soa3<'a>,
    /// Per-sample diffuse albedo (multiplies `kd`), if any.
    pub diffuse: Option<SoaRgb<'a>>,
    /// Per-sample specular colour (multiplies `ks`), if any.
    pub specular: Option<SoaRgb<'a>>,
}

impl<'a> Span<'a> {
    /// Weights only: the material's own reflectances everywhere.
    ///
    /// ```
    /// use phong::batch::Soa3;
    /// let w = [1.0_f32];
    /// assert!(phong::shading::Span::new(Soa3 { x: &w, y: &w, z: &w }).diffuse.is_none());
    /// ```
    #[must_use]
    pub fn new(bary: Soa3<'a>) -> Span<'a> {
        Span { bary, diffuse: None, specular: None }
    }

    /// With a per-sample diffuse albedo (multiplies `kd`).
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgb};
    /// let w = [1.0_f32];
    /// let s = phong::shading::Span::new(Soa3 { x: &w, y: &w, z: &w }).with_diffuse(SoaRgb { r: &w, g: &w, b: &w });
    /// assert!(s.diffuse.is_some());
    /// ```
    #[must_use]
    pub fn with_diffuse(self, diffuse: SoaRgb<'a>) -> Span<'a> {
        Span { diffuse: Some(diffuse), ..self }
    }

    /// With a per-sample specular colour (multiplies `ks`).
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgb};
    /// let w = [1.0_f32];
    /// let s = phong::shading::Span::new(Soa3 { x: &w, y: &w, z: &w }).with_specular(SoaRgb { r: &w, g: &w, b: &w });
    /// assert!(s.specular.is_some());
    /// ```
    #[must_use]
    pub fn with_specular(self, specular: SoaRgb<'a>) -> Span<'a> {
        Span { specular: Some(specular), ..self }
    }

    /// Samples `start..end` of every slice (lengths already checked; empty slices otherwise,
    /// never a panic: `no-panic/` proves the span entry points).
    fn slice(&self, start: usize, end: usize) -> Span<'a> {
        let cut = |x: &'a [f32]| x.get(start..end).unwrap_or_default();
        let c = |s: SoaRgb<'a>| SoaRgb { r: cut(s.r), g: cut(s.g), b: cut(s.b) };
        Span {
            bary: Soa3 { x: cut(self.bary.x), y: cut(self.bary.y), z: cut(self.bary.z) },
            diffuse: self.diffuse.map(c),
            specular: self.specular.map(c),
        }
    }
}

impl<'a> From<Soa3<'a>> for Span<'a> {
    /// [`Span::new`].
    fn from(bary: Soa3<'a>) -> Span<'a> {
        Span::new(bary)
    }
}

impl Prepared<'_> {
    /// Shades a span: the colour at each of many barycentric weights, written as linear
    /// RGB (unclamped). For Phong shading the power is computed by `kernel` (built for the
    /// material's exponent, as in [`batch::shade`](crate::batch::shade)); flat and Gouraud shading evaluated
    /// the model when they were prepared and ignore it.
    ///
    /// - `span`: the weights (and optional per-sample albedo, see [`Span`]); a [`Soa3`] of
    ///   weights converts with `.into()`.
    /// - `out`: as many samples as `span`.
    /// - Result without albedo: flat and Gouraud shading give exactly what
    ///   [`at`](Prepared::at) gives (the same operations in the same order); Phong shading
    ///   gives `shade_with(kernel, material, P(w), N(w))` within the batch path's stated
    ///   bound (see [`batch`](crate::batch)): a few ulp in the normalisation, amplified by
    ///   the exponent in the highlight. With [`Exact`] that is `at`'s value up to that bound.
    /// - Errors (nothing written): [`BatchError::LengthMismatch`] if a slice's length
    ///   differs from `span.bary.x`'s; for Phong shading, the batch's
    ///   [`BatchError::ExponentMismatch`] if `kernel` was built for another exponent.
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgbMut};
    /// use phong::power::Exact;
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Z]);
    /// // Two samples: vertex 0 (N = +z, N·L = 1) and halfway to vertex 1 (N·L = 1/√2).
    /// let (w0, w1, w2) = ([1.0, 0.5], [0.0, 0.5], [0.0, 0.0]);
    /// let bary = Soa3 { x: &w0, y: &w1, z: &w2 };
    /// let (mut r, mut g, mut b) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// let p = Scheme::Phong.prepare(&s, &m, &t);
    /// p.shade_span(&Exact::new(1.0), bary.into(), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-6 && (r[1] - 0.707_106_8).abs() < 1e-6);
    /// // Gouraud interpolates the vertex colours 1 and 0: 0.5 halfway.
    /// Scheme::Gouraud.prepare(&s, &m, &t).shade_span(&Exact::new(1.0), bary.into(),
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert_eq!(r, [1.0, 0.5]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade_span<K: PowerKernel>(&self, kernel: &K, span: Span<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        check_lengths(&span, &out)?;
        match self {
            Prepared::Flat(f) => {
                match (span.diffuse, span.specular) {
                    (None, None) => fill(f.color(), out),
                    _ => flat_textured(&f.parts, &span, out),
                }
                Ok(())
            }
            Prepared::Gouraud(g) => {
                match (span.diffuse, span.specular) {
                    (None, None) => gouraud(g.colors(), span.bary, out),
                    _ => gouraud_textured(&g.parts, &span, out),
                }
                Ok(())
            }
            Prepared::Phong(p) => {
                // The scene prepared once per span, not per chunk.
                let scene = SceneRef::new(&p.lighting, &p.material, kernel)?;
                phong(p, span, out, |s, o| scene.shade(s, o))
            }
        }
    }

    /// [`shade_span`](Prepared::shade_span) with the kernel chosen by the output precision,
    /// as [`batch::shade_at`](crate::batch::shade_at) chooses it: the cheapest kernel meeting `precision` for the
    /// material's exponent (used by Phong shading only).
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgbMut};
    /// use phong::power::Precision;
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(50.0).build()?;
    /// // +x and −x cancel halfway: the face normal +z is used there, H = +z, 1⁵⁰ = 1.
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    /// let (w0, w1, w2) = ([0.5], [0.5], [0.0]);
    /// let (mut r, mut g, mut b) = ([0.0], [0.0], [0.0]);
    /// Scheme::Phong.prepare(&s, &m, &t).shade_span_at(Precision::Srgb8, Soa3 { x: &w0, y: &w1, z: &w2 }.into(),
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-5);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade_span_at(&self, precision: Precision, span: Span<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        check_lengths(&span, &out)?;
        match self {
            Prepared::Phong(p) => {
                let kernel = precision.kernel(p.material.shininess());
                let scene = SceneRef::with_kernel(&p.lighting, &p.material, &kernel)?;
                phong(p, span, out, |s, o| scene.shade(s, o))
            }
            // The kernel is not used by flat and Gouraud shading.
            _ => self.shade_span(&Exact::new(1.0), span, out),
        }
    }
}

impl Prepared<'_> {
    /// [`shade_span`](Prepared::shade_span) on a scene prepared once
    /// ([`PreparedScene`]), so that a span pays only for its samples, not for preparing the
    /// lights. The kernel is the scene's.
    ///
    /// - Result: the same bits as `shade_span(scene.kernel(), span, out)`. Phong shading
    ///   reads the lighting and material from `scene` when they equal the triangle's own
    ///   (compared field by field, the lights by address or value); otherwise (a scene
    ///   prepared for another material) it shades as `shade_span` would, with the triangle's
    ///   own lighting and material and the scene's kernel: correct, only slower.
    /// - Errors (nothing written): as [`shade_span`](Prepared::shade_span) with the scene's
    ///   kernel; so [`BatchError::ExponentMismatch`] for a Phong-shaded triangle whose
    ///   material's exponent is not the scene's.
    ///
    /// ```
    /// use phong::batch::{PreparedScene, Soa3, SoaRgbMut};
    /// use phong::power::Exact;
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let scene = PreparedScene::new(&s, &m, Exact::new(1.0))?; // once per material
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Z]);
    /// // Vertex 0 (N = +z, N·L = 1) and halfway to vertex 1 (N·L = 1/√2).
    /// let (w0, w1, w2) = ([1.0, 0.5], [0.0, 0.5], [0.0, 0.0]);
    /// let (mut r, mut g, mut b) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// Scheme::Phong.prepare(&s, &m, &t).shade_span_with(&scene, Soa3 { x: &w0, y: &w1, z: &w2 }.into(),
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-6 && (r[1] - 0.707_106_8).abs() < 1e-6);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade_span_with<K: PowerKernel>(
        &self,
        scene: &PreparedScene<'_, K>,
        span: Span<'_>,
        out: SoaRgbMut<'_>,
    ) -> Result<(), BatchError> {
        match self {
            Prepared::Phong(p) if same_scene(p, scene) => {
                check_lengths(&span, &out)?;
                phong(p, span, out, |s, o| scene.shade(s, o))
            }
            _ => self.shade_span(scene.kernel(), span, out),
        }
    }
}

/// Whether `scene` was prepared from `p`'s lighting and material.
fn same_scene<K: PowerKernel>(p: &PhongShading<'_>, scene: &PreparedScene<'_, K>) -> bool {
    let (a, b) = (&p.lighting, scene.lighting());
    p.material == *scene.material()
        && (core::ptr::eq(a.lights(), b.lights()) || a.lights() == b.lights())
        && a.ambient() == b.ambient()
        && a.viewer() == b.viewer()
        && a.two_sided() == b.two_sided()
        && a.back_material() == b.back_material()
}

impl PhongShading<'_> {
    /// The normals (and positions) Phong shading hands to the batch loop at many
    /// barycentric weights, written to the caller's buffers: for gathering the spans of
    /// many triangles of one material and shading them with one [`PreparedScene::shade`]
    /// call per few thousand samples.
    ///
    /// Per sample `i` with weights `w = (w₀, w₁, w₂)` (`bary.x[i]`, `bary.y[i]`,
    /// `bary.z[i]`):
    /// - `normals[i] = w₀·n₀ + w₁·n₁ + w₂·n₂` with the unit vertex normals, **not
    ///   normalised** (the batch loop normalises), or the unit face normal where that
    ///   cancels (`‖m‖² ≤ 10⁻⁸·(|w₀| + |w₁| + |w₂|)²`, the test of
    ///   [`normal_at`](PhongShading::normal_at), on the same operations: the same samples
    ///   fall back); a NaN stays NaN (the batch then gives NaN, as `at` does);
    /// - `positions[i] = p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)`, the operations of
    ///   [`Triangle::position_at`](super::Triangle::position_at) (exact at a corner), if
    ///   `positions` is given (needed when [`PreparedScene::needs_positions`]).
    ///
    /// Shading these with [`PreparedScene::shade`] gives the same bits as
    /// [`Prepared::shade_span`] on the same span.
    /// Error (nothing written): [`BatchError::LengthMismatch`] if a slice's length differs
    /// from `bary.x`'s.
    ///
    /// ```
    /// use phong::batch::{Soa3, Soa3Mut};
    /// use phong::shading::{PhongShading, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let s = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::X]);
    /// let p = PhongShading::new(&s, &Material::OPENGL_DEFAULT, &t);
    /// // Halfway along the edge from vertex 0 to vertex 1: N = (½, 0, ½), P = (½, 0, 0).
    /// let (w0, w1, w2) = ([0.5], [0.5], [0.0]);
    /// let (mut nx, mut ny, mut nz) = ([0.0], [0.0], [0.0]);
    /// let (mut px, mut py, mut pz) = ([0.0], [0.0], [0.0]);
    /// p.interpolate(
    ///     Soa3 { x: &w0, y: &w1, z: &w2 },
    ///     Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
    ///     Some(Soa3Mut { x: &mut px, y: &mut py, z: &mut pz }),
    /// )?;
    /// assert_eq!((nx[0], ny[0], nz[0]), (0.5, 0.0, 0.5));
    /// assert_eq!((px[0], py[0], pz[0]), (0.5, 0.0, 0.0));
    /// # Ok::<(), phong::batch::BatchError>(())
    /// ```
    pub fn interpolate(
        &self,
        bary: Soa3<'_>,
        normals: Soa3Mut<'_>,
        positions: Option<Soa3Mut<'_>>,
    ) -> Result<(), BatchError> {
        let expected = bary.x.len();
        let lengths = [
            ("bary.y", Some(bary.y.len())),
            ("bary.z", Some(bary.z.len())),
            ("normals.x", Some(normals.x.len())),
            ("normals.y", Some(normals.y.len())),
            ("normals.z", Some(normals.z.len())),
            ("positions.x", positions.as_ref().map(|p| p.x.len())),
            ("positions.y", positions.as_ref().map(|p| p.y.len())),
            ("positions.z", positions.as_ref().map(|p| p.z.len())),
        ];
        crate::batch::same_lengths(expected, &lengths)?;
        let Soa3Mut { x, y, z } = normals;
        interpolate_chunk(self, [bary.x, bary.y, bary.z], [x, y, z], positions.map(|q| [q.x, q.y, q.z]));
        Ok(())
    }
}

/// `LengthMismatch` naming the first slice whose length differs from `span.bary.x`'s.
fn check_lengths(span: &Span<'_>, out: &SoaRgbMut<'_>) -> Result<(), BatchError> {
    let expected = span.bary.x.len();
    let rgb = |s: Option<SoaRgb<'_>>| s.map_or([None; 3], |c| [Some(c.r.len()), Some(c.g.len()), Some(c.b.len())]);
    let [dr, dg, db] = rgb(span.diffuse);
    let [sr, sg, sb] = rgb(span.specular);
    let lengths = [
        ("bary.y", Some(span.bary.y.len())),
        ("bary.z", Some(span.bary.z.len())),
        ("diffuse.r", dr),
        ("diffuse.g", dg),
        ("diffuse.b", db),
        ("specular.r", sr),
        ("specular.g", sg),
        ("specular.b", sb),
        ("out.r", Some(out.r.len())),
        ("out.g", Some(out.g.len())),
        ("out.b", Some(out.b.len())),
    ];
    crate::batch::same_lengths(expected, &lengths)
}

/// Whether the batch loop reads positions: a point (or spot) light, or a local eye.
fn needs_positions(lighting: &Lighting<'_>) -> bool {
    matches!(lighting.viewer(), Viewer::Local(_))
        || lighting.lights().iter().any(|l| matches!(l.source(), Source::Point { .. }))
}

/// Flat shading: the face colour everywhere.
fn fill(c: Rgb, out: SoaRgbMut<'_>) {
    out.r.fill(c.r);
    out.g.fill(c.g);
    out.b.fill(c.b);
}

/// Gouraud shading: `(C₀·w₀ + C₁·w₁) + C₂·w₂` per channel, the order of `Gouraud::at`
/// (Rust never fuses these into FMAs, so the result is the same bits).
fn gouraud([c0, c1, c2]: [Rgb; 3], bary: Soa3<'_>, out: SoaRgbMut<'_>) {
    let SoaRgbMut { r, g, b } = out;
    for (o, (a, b, c)) in [(&mut *r, (c0.r, c1.r, c2.r)), (&mut *g, (c0.g, c1.g, c2.g)), (&mut *b, (c0.b, c1.b, c2.b))]
    {
        for (((o, &w0), &w1), &w2) in o.iter_mut().zip(bary.x).zip(bary.y).zip(bary.z) {
            *o = a * w0 + b * w1 + c * w2;
        }
    }
    // `Gouraud::at`'s cold path: where the mix is NaN (a vertex colour ∞ times a weight 0),
    // `∞·0 → 0` channel by channel, the same operations as `Gouraud::at_limit`.
    for (i, ((r, g), b)) in r.iter_mut().zip(g.iter_mut()).zip(b.iter_mut()).enumerate() {
        if r.is_nan() || g.is_nan() || b.is_nan() {
            let w = Vec3::new(at(bary.x, i), at(bary.y, i), at(bary.z, i));
            let c = c0.mul_limit(Rgb::splat(w.x)) + c1.mul_limit(Rgb::splat(w.y)) + c2.mul_limit(Rgb::splat(w.z));
            (*r, *g, *b) = (c.r, c.g, c.b);
        }
    }
}

/// One channel of a textured sample: `ambient + A_d·diffuse + A_s·specular`, with the
/// albedo 1 where none is given.
#[inline(always)]
fn textured(ambient: f32, diffuse: f32, specular: f32, a_d: Option<&[f32]>, a_s: Option<&[f32]>, i: usize) -> f32 {
    let d = a_d.map_or(diffuse, |a| at(a, i) * diffuse);
    let s = a_s.map_or(specular, |a| at(a, i) * specular);
    ambient + d + s
}

/// `x[start..end]` of an output (in range; empty otherwise, never a panic: `no-panic/`).
fn cut(x: &mut [f32], start: usize, end: usize) -> &mut [f32] {
    x.get_mut(start..end).unwrap_or_default()
}

/// Sample `i` of a slice: in range wherever it is called (the lengths are checked first);
/// NaN otherwise, never a panic (`no-panic/`).
#[inline(always)]
fn at(s: &[f32], i: usize) -> f32 {
    s.get(i).copied().unwrap_or(f32::NAN)
}

/// `[r, g, b]`.
fn arr(c: Rgb) -> [f32; 3] {
    c.into()
}

/// The albedo channels `[r, g, b]` of an optional per-sample colour.
fn channels<'a>(c: Option<SoaRgb<'a>>) -> [Option<&'a [f32]>; 3] {
    c.map_or([None; 3], |c| [Some(c.r), Some(c.g), Some(c.b)])
}

/// Flat shading with albedo: the face's parts, the per-sample colours multiplied in.
fn flat_textured(parts: &ShadeParts, span: &Span<'_>, out: SoaRgbMut<'_>) {
    let (a_d, a_s) = (channels(span.diffuse), channels(span.specular));
    let p = |c: usize| (arr(parts.ambient)[c], arr(parts.diffuse)[c], arr(parts.specular)[c]);
    for (c, o) in [out.r, out.g, out.b].into_iter().enumerate() {
        let (a, d, s) = p(c);
        for (i, o) in o.iter_mut().enumerate() {
            *o = textured(a, d, s, a_d[c], a_s[c], i);
        }
    }
}

/// Gouraud shading with albedo: the vertices' ambient, diffuse and specular parts
/// interpolated separately, the per-sample colours multiplied into the last two.
fn gouraud_textured(parts: &[ShadeParts; 3], span: &Span<'_>, out: SoaRgbMut<'_>) {
    let (a_d, a_s) = (channels(span.diffuse), channels(span.specular));
    let w = span.bary;
    let lerp = |v: [f32; 3], i: usize| v[0] * at(w.x, i) + v[1] * at(w.y, i) + v[2] * at(w.z, i);
    for (c, o) in [out.r, out.g, out.b].into_iter().enumerate() {
        let part = |f: fn(&ShadeParts) -> Rgb| parts.each_ref().map(|q| arr(f(q))[c]);
        let (a, d, s) = (part(|q| q.ambient), part(|q| q.diffuse), part(|q| q.specular));
        for (i, o) in o.iter_mut().enumerate() {
            *o = textured(lerp(a, i), lerp(d, i), lerp(s, i), a_d[c], a_s[c], i);
        }
    }
}

/// Spans up to this long use buffers of this size instead of [`SPAN_CHUNK`]: zeroing the
/// 6 KiB of the full-size buffers costs more than shading a few samples (most triangles
/// of a detailed mesh cover a few dozen pixels).
const SHORT: usize = 64;

/// Phong shading: interpolate [`SPAN_CHUNK`] normals (and positions if needed) into stack
/// buffers, then `shade` them through the batch.
fn phong(
    p: &PhongShading<'_>,
    span: Span<'_>,
    out: SoaRgbMut<'_>,
    shade: impl FnMut(Samples<'_>, SoaRgbMut<'_>) -> Result<(), BatchError>,
) -> Result<(), BatchError> {
    if span.bary.x.len() <= SHORT {
        phong_chunks::<SHORT>(p, span, out, shade)
    } else {
        phong_chunks::<SPAN_CHUNK>(p, span, out, shade)
    }
}

/// [`phong`] with buffers of `N` samples.
fn phong_chunks<const N: usize>(
    p: &PhongShading<'_>,
    span: Span<'_>,
    out: SoaRgbMut<'_>,
    mut shade: impl FnMut(Samples<'_>, SoaRgbMut<'_>) -> Result<(), BatchError>,
) -> Result<(), BatchError> {
    let with_positions = needs_positions(&p.lighting);
    let mut n = [[0.0_f32; N]; 3];
    let mut q = [[0.0_f32; N]; 3];
    let len = span.bary.x.len();
    let mut start = 0;
    while start < len {
        let m = (len - start).min(N);
        let end = start + m;
        let chunk = span.slice(start, end);
        let w = [chunk.bary.x, chunk.bary.y, chunk.bary.z];
        {
            let ([nx, ny, nz], [qx, qy, qz]) = (&mut n, &mut q);
            let q = with_positions.then_some([&mut qx[..m], &mut qy[..m], &mut qz[..m]]);
            interpolate_chunk(p, w, [&mut nx[..m], &mut ny[..m], &mut nz[..m]], q);
        }
        let positions = with_positions.then(|| Soa3 { x: &q[0][..m], y: &q[1][..m], z: &q[2][..m] });
        let samples = Samples {
            normals: Soa3 { x: &n[0][..m], y: &n[1][..m], z: &n[2][..m] },
            positions,
            diffuse: chunk.diffuse,
            specular: chunk.specular,
        };
        let chunk = SoaRgbMut { r: cut(out.r, start, end), g: cut(out.g, start, end), b: cut(out.b, start, end) };
        shade(samples, chunk)?;
        start = end;
    }
    Ok(())
}

/// The normals (and positions if `q` is given) of one chunk, compiled for AVX-512, AVX2 and
/// the baseline and picked at run time as the batch loop is (`multiversion`): a default
/// build is SSE2 only, which made this the span's largest cost. No FMA contraction happens
/// (Rust never fuses), so every clone gives the same bits as `Triangle::normal_at`.
#[cfg_attr(
    feature = "simd",
    multiversion::multiversion(targets(
        "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
        "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
        "aarch64+neon",
    ))
)]
fn interpolate_chunk(p: &PhongShading<'_>, w: [&[f32]; 3], n: [&mut [f32]; 3], q: Option<[&mut [f32]; 3]>) {
    interpolate_normals(&p.normals, p.face, w, n);
    if let Some(q) = q {
        interpolate(&p.positions, w, q);
    }
}

/// `p = p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)` per component, exactly the operations of
/// `Triangle::position_at` (exact at a corner and on a point face); where any component of
/// that is not finite (an edge overflowed, or NaN input), `w₀·p₀ + w₁·p₁ + w₂·p₂`, as
/// `position_at`'s cold path. `w₀` is read only there.
#[inline(always)]
pub(super) fn interpolate(v: &[Vec3; 3], w: [&[f32]; 3], out: [&mut [f32]; 3]) {
    let [p0, p1, p2] = *v;
    let (e1, e2) = (p1 - p0, p2 - p0);
    let [ox, oy, oz] = out;
    // The fast form for every sample, and whether all came out finite (one test per
    // chunk, not a select per sample: the cold form is almost never needed).
    let mut finite = true;
    {
        let outs = ox.iter_mut().zip(oy.iter_mut()).zip(oz.iter_mut());
        let weights = w[1].iter().zip(w[2]);
        for (((ox, oy), oz), (&w1, &w2)) in outs.zip(weights) {
            *ox = p0.x + e1.x * w1 + e2.x * w2;
            *oy = p0.y + e1.y * w1 + e2.y * w2;
            *oz = p0.z + e1.z * w1 + e2.z * w2;
            finite &= ox.is_finite() & oy.is_finite() & oz.is_finite();
        }
    }
    if !finite {
        interpolate_cold(v, w, [ox, oy, oz]);
    }
}

/// [`interpolate`]'s cold form: where a sample's fast form is not finite, `w₀·p₀ + w₁·p₁ +
/// w₂·p₂` per component, as `Triangle::position_at`'s cold path.
#[cold]
fn interpolate_cold(v: &[Vec3; 3], w: [&[f32]; 3], out: [&mut [f32]; 3]) {
    let [p0, p1, p2] = *v;
    let [ox, oy, oz] = out;
    let outs = ox.iter_mut().zip(oy.iter_mut()).zip(oz.iter_mut());
    let weights = w[0].iter().zip(w[1]).zip(w[2]);
    for (((ox, oy), oz), ((&w0, &w1), &w2)) in outs.zip(weights) {
        if !(ox.is_finite() && oy.is_finite() && oz.is_finite()) {
            *ox = p0.x * w0 + p1.x * w1 + p2.x * w2;
            *oy = p0.y * w0 + p1.y * w1 + p2.y * w2;
            *oz = p0.z * w0 + p1.z * w1 + p2.z * w2;
        }
    }
}

/// `m = Σ wᵢ·nᵢ`, or `face` where it cancels: `‖m‖² ≤ 10⁻⁸·(|w₀| + |w₁| + |w₂|)²` (or is
/// infinite), exactly the test of `Triangle::normal_at` on the same operations; a NaN `m`
/// is kept (the batch then gives NaN, as `at` does). `m` is left unnormalised: the batch
/// loop normalises every normal anyway.
#[inline(always)]
pub(super) fn interpolate_normals(normals: &[Vec3; 3], face: Vec3, w: [&[f32]; 3], out: [&mut [f32]; 3]) {
    let [n0, n1, n2] = *normals;
    let [ox, oy, oz] = out;
    // One fused pass over zipped slices (no indexing, so no bounds checks in the way of
    // the vectoriser).
    let outs = ox.iter_mut().zip(oy.iter_mut()).zip(oz.iter_mut());
    let weights = w[0].iter().zip(w[1]).zip(w[2]);
    for (((ox, oy), oz), ((&w0, &w1), &w2)) in outs.zip(weights) {
        let x = n0.x * w0 + n1.x * w1 + n2.x * w2;
        let y = n0.y * w0 + n1.y * w1 + n2.y * w2;
        let z = n0.z * w0 + n1.z * w1 + n2.z * w2;
        let len2 = x * x + y * y + z * z;
        let scale = w0.abs() + w1.abs() + w2.abs();
        // `!(a <= b)` rather than `a > b`: NaN keeps `m`.
        let keep = !(len2 <= CANCELLED * scale * scale || len2 == f32::INFINITY);
        *ox = if keep { x } else { face.x };
        *oy = if keep { y } else { face.y };
        *oz = if keep { z } else { face.z };
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::{Scheme, Triangle};
    use crate::{Light, Material};

    /// The span of `N` samples (arrays: these tests also run without `std`).
    fn run<const N: usize>(p: &Prepared<'_>, w: [&[f32; N]; 3]) -> [Rgb; N] {
        let (mut r, mut g, mut b) = ([0.0; N], [0.0; N], [0.0; N]);
        p.shade_span(
            &Exact::new(1.0),
            Soa3 { x: w[0], y: w[1], z: w[2] }.into(),
            SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
        )
        .unwrap();
        core::array::from_fn(|i| Rgb::new(r[i], g[i], b[i]))
    }

    #[test]
    fn a_point_light_over_the_middle_of_a_long_span() {
        // Light at (0.5, 0, 1) over the edge from (0,0,0) to (1,0,0); N = +z everywhere.
        // Along the edge at x: N·L = 1/√((x − 0.5)² + 1): 1 at x = 0.5, 1/√1.25 at the ends.
        let l = [Light::point(Vec3::new(0.5, 0.0, 1.0), Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::WHITE)
            .specular(Rgb::BLACK)
            .shininess(1.0)
            .build()
            .unwrap();
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
        // More samples than one chunk, so the second chunk's positions are checked too.
        const COUNT: usize = SPAN_CHUNK + 3;
        let w1: [f32; COUNT] = core::array::from_fn(|i| i as f32 / (COUNT - 1) as f32);
        let w0 = w1.map(|x| 1.0 - x);
        let w2 = [0.0; COUNT];
        let c = run(&Scheme::Phong.prepare(&s, &m, &t), [&w0, &w1, &w2]);
        for (i, c) in c.iter().enumerate() {
            let x = w1[i];
            let want = 1.0 / crate::math::sqrt((x - 0.5) * (x - 0.5) + 1.0);
            assert!((c.r - want).abs() < 1e-5, "sample {i} at x = {x}: {} vs {want}", c.r);
        }
    }

    #[test]
    fn flat_fills_and_gouraud_interpolates() {
        let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::WHITE)
            .specular(Rgb::BLACK)
            .shininess(1.0)
            .build()
            .unwrap();
        // N·L = 1, 0 (facing away) and 0.8 at the corners; the face normal is +z.
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::NEG_Z, Vec3::new(0.6, 0.0, 0.8)]);
        let w = [&[0.5, 0.0, 0.25], &[0.5, 0.0, 0.25], &[0.0, 1.0, 0.5]];
        let g = run(&Scheme::Gouraud.prepare(&s, &m, &t), w);
        // 0.5·1 + 0.5·0 = 0.5; 0.8; 0.25 + 0 + 0.4 = 0.65.
        assert_eq!(g[0].r, 0.5);
        assert!((g[1].r - 0.8).abs() < 1e-6 && (g[2].g - 0.65).abs() < 1e-6, "{g:?}");
        let f = run(&Scheme::Flat.prepare(&s, &m, &t), w);
        assert_eq!(f, [Rgb::WHITE; 3]);
    }

    #[test]
    fn mismatched_lengths_write_nothing() {
        let s = Lighting::new(Rgb::WHITE, &[], Viewer::OPENGL_DEFAULT);
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
        let p = Scheme::Flat.prepare(&s, &Material::OPENGL_DEFAULT, &t);
        let (mut r, mut g, mut b) = ([7.0; 2], [7.0; 2], [7.0; 1]);
        let w = [1.0, 0.0];
        let out = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
        let e = p.shade_span(&Exact::new(1.0), Soa3 { x: &w, y: &w, z: &w }.into(), out);
        assert_eq!(e, Err(BatchError::LengthMismatch { slice: "out.b", expected: 2, found: 1 }));
        assert_eq!(r, [7.0; 2]);
    }
}
