//! Flat shading: one colour for the whole face.

use super::triangle::Triangle;
use crate::{Lighting, Material, Rgb, ShadeParts};
use glam::Vec3;

/// Flat shading, prepared: the model evaluated once per face, the same colour everywhere.
///
/// `C(w) = shade(centroid, face normal)` for every sample `w`, with the centroid
/// `(p₀ + p₁ + p₂)/3` and the geometric [face normal](Triangle::face_normal) (turned to
/// agree with the vertex normals). This is the faceted look of the gallery's flat-shaded sphere:
/// a curved surface shows its polygons.
///
/// OpenGL's `glShadeModel(GL_FLAT)` is different: it lights every vertex with its own
/// vertex normal and then paints the face with the colour of one *provoking* vertex (the
/// last by default, the first with `GL_FIRST_VERTEX_CONVENTION`; Direct3D uses the
/// first). [`Flat::provoking`] gives that variant; it costs nothing extra.
///
/// Two-sided lighting ([`Lighting::with_two_sided`]) decides the side once per face, from
/// the face normal at the centroid (OpenGL decides per polygon too, from its winding).
///
/// ```
/// use phong::shading::{Flat, Triangle};
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
/// let matte = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::splat(0.5)).specular(Rgb::BLACK).shininess(1.0).build()?;
/// // Vertex normals tilted, but the face normal is +z: N·L = 1, so 0.5 everywhere.
/// let tilted = [Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.6, 0.0, 0.8), Vec3::new(0.0, 0.6, 0.8)];
/// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], tilted);
/// let flat = Flat::new(&scene, &matte, &t);
/// assert!((flat.at(Vec3::new(0.2, 0.3, 0.5)).g - 0.5).abs() < 1e-6);
/// assert_eq!(flat.at(Vec3::X), flat.at(Vec3::Z));
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flat {
    color: Rgb,
    /// The colour's ambient, diffuse and specular parts (`color` is `parts.total()`), for
    /// spans with per-sample albedo.
    pub(super) parts: ShadeParts,
}

impl Flat {
    /// Prepares flat shading: one call of [`Lighting::shade`] at the centroid with the
    /// face normal.
    ///
    /// ```
    /// use phong::shading::{Flat, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.5), &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.5)).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// // 0.5·0.2 + 0.5·0.8 = 0.5
    /// assert!((Flat::new(&scene, &m, &t).color().r - 0.5).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn new(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle) -> Flat {
        Flat::from_parts(lighting.shade_parts(material, triangle.centroid(), triangle.face_normal()))
    }

    /// OpenGL-style flat shading: the colour of the provoking vertex, lit at its position
    /// with its own (normalised) vertex normal.
    ///
    /// `vertex` is 0, 1 or 2 (OpenGL's default, the last vertex, is 2); larger values are
    /// read as 2, so this never panics. A zero vertex normal is replaced by the face
    /// normal.
    ///
    /// ```
    /// use phong::shading::{Flat, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::Z, Vec3::new(0.6, 0.0, 0.8)]);
    /// // Last vertex: N·L = 0.8 over the whole face; first vertex: 1.
    /// assert!((Flat::provoking(&scene, &m, &t, 2).at(Vec3::X).r - 0.8).abs() < 1e-6);
    /// assert!((Flat::provoking(&scene, &m, &t, 0).at(Vec3::Z).r - 1.0).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn provoking(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle, vertex: usize) -> Flat {
        let i = vertex.min(2);
        let (normals, _) = triangle.unit_normals();
        Flat::from_parts(lighting.shade_parts(material, triangle.positions[i], normals[i]))
    }

    /// `shade_parts(..).total()` is `shade(..)` bit for bit.
    fn from_parts(parts: ShadeParts) -> Flat {
        Flat { color: parts.total(), parts }
    }

    /// The face's colour (linear RGB, unclamped, as [`Lighting::shade`] returns it).
    ///
    /// ```
    /// use phong::shading::{Flat, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let dark = Lighting::new(Rgb::splat(0.5), &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([glam::Vec3::ZERO, glam::Vec3::X, glam::Vec3::Y], [glam::Vec3::Z; 3]);
    /// // Ambient only: 0.5 · 0.2.
    /// assert!((Flat::new(&dark, &phong::Material::OPENGL_DEFAULT, &t).color().b - 0.1).abs() < 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn color(&self) -> Rgb {
        self.color
    }

    /// The colour at barycentric weights `bary`: the face colour, whatever `bary` is.
    ///
    /// ```
    /// use phong::shading::{Flat, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let s = Lighting::new(Rgb::WHITE, &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// let f = Flat::new(&s, &Material::OPENGL_DEFAULT, &t);
    /// assert_eq!(f.at(Vec3::new(0.1, 0.2, 0.7)), Rgb::splat(0.2)); // ambient 1 · ka 0.2
    /// ```
    #[inline]
    #[must_use]
    pub fn at(&self, bary: Vec3) -> Rgb {
        let _ = bary;
        self.color
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Light, Viewer};

    #[test]
    fn flat_uses_the_centroid_for_a_point_light() {
        // Light 1 unit above the centroid (1/3, 1/3, 0) of a +z face: N·L = 1 there, while
        // at the corner (0, 0, 0) it would be 1/√(1 + 2/9) ≈ 0.9045.
        let lights = [Light::point(Vec3::new(1.0 / 3.0, 1.0 / 3.0, 1.0), Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::WHITE)
            .specular(Rgb::BLACK)
            .shininess(1.0)
            .build()
            .unwrap();
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
        let c = Flat::new(&s, &m, &t).color();
        assert!((c.r - 1.0).abs() < 1e-6, "{c:?}");
        let corner = Flat::provoking(&s, &m, &t, 0).color();
        assert!((corner.r - 0.904_534).abs() < 1e-5, "{corner:?}");
        // Out-of-range provoking index reads as the last vertex.
        assert_eq!(Flat::provoking(&s, &m, &t, 7), Flat::provoking(&s, &m, &t, 2));
    }
}
