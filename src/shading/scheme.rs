//! The three schemes as one enum, so a rasteriser can switch scheme per triangle without
//! generics in its inner loop.

use super::flat::Flat;
use super::gouraud::Gouraud;
use super::phong_shading::PhongShading;
use super::triangle::Triangle;
use crate::{Lighting, Material, Rgb};
use glam::Vec3;

/// An interpolation scheme, ordered by cost: `Flat < Gouraud < Phong`.
///
/// | scheme | per triangle | per sample |
/// |---|---|---|
/// | [`Flat`] | 1 `shade` | nothing |
/// | [`Gouraud`] | 3 `shade` | 3 colour multiply-adds |
/// | [`PhongShading`] | 3 normalisations | 1 normalisation + 1 `shade` |
///
/// [`Scheme::cheapest`] picks the cheapest one that stays within a tolerance of Phong
/// shading; [`Scheme::prepare`] does the per-triangle work of the chosen one.
///
/// ```
/// use phong::shading::Scheme;
/// assert!(Scheme::Flat < Scheme::Gouraud && Scheme::Gouraud < Scheme::Phong);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Scheme {
    /// One colour per face ([`Flat`]).
    Flat,
    /// Colours at the vertices, interpolated ([`Gouraud`]).
    Gouraud,
    /// Normals interpolated, the model per sample ([`PhongShading`]); the reference the
    /// other two are measured against.
    Phong,
}

impl Scheme {
    /// Does this scheme's per-triangle work for `triangle` and returns the prepared form.
    ///
    /// ```
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Z]);
    /// let mid = Vec3::new(0.5, 0.5, 0.0); // between N = +z (N·L = 1) and N = +x (0)
    /// assert_eq!(Scheme::Gouraud.prepare(&s, &m, &t).at(mid), Rgb::splat(0.5));
    /// assert!((Scheme::Phong.prepare(&s, &m, &t).at(mid).r - 0.707_106_8).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn prepare<'a>(self, lighting: &Lighting<'a>, material: &Material, triangle: &Triangle) -> Prepared<'a> {
        match self {
            Scheme::Flat => Prepared::Flat(Flat::new(lighting, material, triangle)),
            Scheme::Gouraud => Prepared::Gouraud(Gouraud::new(lighting, material, triangle)),
            Scheme::Phong => Prepared::Phong(PhongShading::new(lighting, material, triangle)),
        }
    }
}

/// A triangle prepared for one of the three schemes: what [`Scheme::prepare`] returns.
///
/// ```
/// use phong::shading::{Prepared, Scheme, Triangle};
/// use phong::{Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let s = Lighting::new(Rgb::WHITE, &[], Viewer::OPENGL_DEFAULT);
/// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
/// let p: Prepared<'_> = Scheme::Flat.prepare(&s, &Material::OPENGL_DEFAULT, &t);
/// assert!(matches!(p, Prepared::Flat(_)));
/// assert_eq!(p.at(Vec3::splat(1.0 / 3.0)), Rgb::splat(0.2)); // ambient 1 · ka 0.2
/// ```
#[derive(Clone, Copy, Debug)]
pub enum Prepared<'a> {
    /// Flat shading.
    Flat(Flat),
    /// Gouraud shading.
    Gouraud(Gouraud),
    /// Phong shading.
    Phong(PhongShading<'a>),
}

impl Prepared<'_> {
    /// The colour at perspective-corrected barycentric weights `bary` (summing to 1), by
    /// the prepared scheme: linear RGB, unclamped.
    ///
    /// ```
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// // Equal normals, directional light, infinite viewer: every scheme gives N·L = 1.
    /// for scheme in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
    ///     assert!((scheme.prepare(&s, &m, &t).at(Vec3::new(0.2, 0.3, 0.5)).g - 1.0).abs() < 1e-6);
    /// }
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn at(&self, bary: Vec3) -> Rgb {
        match self {
            Prepared::Flat(f) => f.at(bary),
            Prepared::Gouraud(g) => g.at(bary),
            Prepared::Phong(p) => p.at(bary),
        }
    }

    /// Which scheme this is.
    ///
    /// ```
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let s = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([glam::Vec3::ZERO, glam::Vec3::X, glam::Vec3::Y], [glam::Vec3::Z; 3]);
    /// assert_eq!(Scheme::Gouraud.prepare(&s, &Material::OPENGL_DEFAULT, &t).scheme(), Scheme::Gouraud);
    /// ```
    #[inline]
    #[must_use]
    pub fn scheme(&self) -> Scheme {
        match self {
            Prepared::Flat(_) => Scheme::Flat,
            Prepared::Gouraud(_) => Scheme::Gouraud,
            Prepared::Phong(_) => Scheme::Phong,
        }
    }
}
