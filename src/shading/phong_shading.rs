//! Phong shading (1975): interpolate the normal, renormalise, evaluate the model per sample.

use super::triangle::{Triangle, interpolate_normal, interpolate_position};
use crate::{Lighting, Material, Rgb};
use glam::Vec3;

/// Phong shading, prepared: the normal (and the position) interpolated and the model
/// evaluated at every sample.
///
/// This is the interpolation *scheme* of Phong's 1975 thesis; it can drive either
/// specular lobe. The Phong *reflection model*, `(R·V)^n`, is
/// [`reflection::phong`](crate::reflection::phong), a different thing.
///
/// At barycentric weights `w = (w₀, w₁, w₂)` (perspective-corrected, summing to 1):
///
/// `N(w) = normalize(w₀·n₀ + w₁·n₁ + w₂·n₂)`, `P(w) = w₀·p₀ + w₁·p₁ + w₂·p₂` (as
/// [`Triangle::position_at`] evaluates it),
/// `C(w) = shade(P(w), N(w))`.
///
/// The position matters for point lights and a local viewer; it costs nine
/// multiply-adds, so it is always interpolated. Where the interpolated normal cancels
/// (opposite vertex normals, `‖Σ wᵢ·nᵢ‖ < 10⁻⁴`), the face normal is used instead: the
/// colour is always finite for finite input, never NaN and never the black of a zero
/// normal. At a vertex, `N` is that vertex's normal, so the colour is the one
/// [`Gouraud`](super::Gouraud) interpolates, up to rounding.
///
/// Borrows nothing but the lights (it copies the [`Lighting`] and the [`Material`]), hence
/// the lifetime.
///
/// Two-sided lighting ([`Lighting::with_two_sided`]) decides the side per sample, from the
/// interpolated normal (OpenGL: per polygon); a back material is borrowed with the lights.
///
/// ```
/// use phong::shading::{Gouraud, PhongShading, Triangle};
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// // Gouraud's classic failure: a highlight inside the face that misses every vertex.
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
/// let shiny = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(100.0).build()?;
/// let (a, b) = (0.6_f32, 0.8_f32); // vertex normals 36.9° off +z, symmetric
/// let n = [Vec3::new(a, 0.0, b), Vec3::new(-a / 2.0, a * 0.866_025_4, b), Vec3::new(-a / 2.0, -a * 0.866_025_4, b)];
/// let t = Triangle::new([Vec3::X, Vec3::new(-0.5, 0.866, 0.0), Vec3::new(-0.5, -0.866, 0.0)], n);
/// let centre = Vec3::splat(1.0 / 3.0); // the normals average to +z: H = N, the peak
/// assert!((PhongShading::new(&scene, &shiny, &t).at(centre).r - 1.0).abs() < 1e-5);
/// // Gouraud: the vertices see N·H = 0.8, and 0.8^100 ≈ 2e-10.
/// assert!(Gouraud::new(&scene, &shiny, &t).at(centre).r < 1e-9);
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct PhongShading<'a> {
    pub(super) lighting: Lighting<'a>,
    pub(super) material: Material,
    pub(super) positions: [Vec3; 3],
    pub(super) normals: [Vec3; 3],
    pub(super) face: Vec3,
}

impl<'a> PhongShading<'a> {
    /// Prepares Phong shading: normalises the vertex normals and computes the face normal
    /// (the fallback for cancelling normals); no lighting is evaluated yet.
    ///
    /// ```
    /// use phong::shading::{PhongShading, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// // Vertex normals of length 2 are normalised once: N·L = 1 at the first vertex.
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z * 2.0; 3]);
    /// assert!((PhongShading::new(&s, &m, &t).at(Vec3::X).r - 1.0).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn new(lighting: &Lighting<'a>, material: &Material, triangle: &Triangle) -> PhongShading<'a> {
        let (normals, face) = triangle.unit_normals();
        PhongShading { lighting: *lighting, material: *material, positions: triangle.positions, normals, face }
    }

    /// The unit normal used at `bary`: `normalize(Σ wᵢ·nᵢ)`, or the face normal where it
    /// cancels (see [`Triangle::normal_at`]).
    ///
    /// ```
    /// use phong::shading::{PhongShading, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let s = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    /// let p = PhongShading::new(&s, &Material::OPENGL_DEFAULT, &t);
    /// assert_eq!(p.normal_at(Vec3::new(0.5, 0.5, 0.0)), Vec3::Z); // +x and −x cancel
    /// assert_eq!(p.normal_at(Vec3::new(0.0, 0.0, 1.0)), Vec3::Z);
    /// ```
    #[inline]
    #[must_use]
    pub fn normal_at(&self, bary: Vec3) -> Vec3 {
        interpolate_normal(&self.normals, bary, self.face)
    }

    /// The colour at barycentric weights `bary`: `shade(P(w), N(w))`, linear, unclamped.
    ///
    /// ```
    /// use phong::shading::{PhongShading, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Z]);
    /// // Halfway between +z and +x: N = (1, 0, 1)/√2, N·L = 1/√2 (Gouraud would say 0.5).
    /// let c = PhongShading::new(&s, &m, &t).at(Vec3::new(0.5, 0.5, 0.0));
    /// assert!((c.r - 0.707_106_8).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn at(&self, bary: Vec3) -> Rgb {
        let p = interpolate_position(&self.positions, bary);
        self.lighting.shade(&self.material, p, self.normal_at(bary))
    }
}
