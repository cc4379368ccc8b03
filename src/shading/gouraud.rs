//! Gouraud shading: the model at the three vertices, the colours interpolated.

use super::triangle::Triangle;
use crate::{Lighting, Material, Rgb, ShadeParts};
use glam::Vec3;

/// Gouraud shading (1971), prepared: the three vertex colours, interpolated per sample.
///
/// `Cᵢ = shade(pᵢ, nᵢ)` once per vertex, then `C(w) = w₀·C₀ + w₁·C₁ + w₂·C₂`. Cheap and
/// smooth, but the model is only ever evaluated at the corners: a highlight that falls
/// inside the face without reaching a vertex is lost (the classic warning against Gouraud; see
/// [`Scheme::cheapest`](super::Scheme::cheapest) for how to detect it).
///
/// The vertex normals are normalised once here (a zero one is replaced by the face normal).
/// `bary` must be perspective-corrected barycentric weights summing to 1.
///
/// Two-sided lighting ([`Lighting::with_two_sided`]) decides the side per vertex (OpenGL:
/// per polygon), so a face whose vertex normals straddle the silhouette blends the two.
///
/// ```
/// use phong::shading::{Gouraud, Triangle};
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
/// // N·L = 1, 0.8, 0.6 at the corners.
/// let n = [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::new(0.0, 0.8, 0.6)];
/// let g = Gouraud::new(&scene, &m, &Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], n));
/// // (1 + 0.8 + 0.6)/3 = 0.8 at the centroid
/// assert!((g.at(Vec3::splat(1.0 / 3.0)).r - 0.8).abs() < 1e-6);
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gouraud {
    colors: [Rgb; 3],
    /// The vertex colours' ambient, diffuse and specular parts (`colors[i]` is
    /// `parts[i].total()`), for spans with per-sample albedo.
    pub(super) parts: [ShadeParts; 3],
}

impl Gouraud {
    /// Prepares Gouraud shading: three calls of [`Lighting::shade`], one per vertex.
    ///
    /// ```
    /// use phong::shading::{Gouraud, Triangle};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let s = Lighting::new(Rgb::WHITE, &[], Viewer::OPENGL_DEFAULT);
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// assert_eq!(Gouraud::new(&s, &Material::OPENGL_DEFAULT, &t).colors(), [Rgb::splat(0.2); 3]);
    /// ```
    #[must_use]
    pub fn new(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle) -> Gouraud {
        let ([n0, n1, n2], _) = triangle.unit_normals();
        let [p0, p1, p2] = triangle.positions;
        // `shade_parts(..).total()` is `shade(..)` bit for bit. Written out rather than as
        // `[0, 1, 2].map(|i| …p[i]…)`: with `shade_parts` inlined, the optimiser no longer
        // proved those indices in range, and the no-panic proof failed.
        let parts = [
            lighting.shade_parts(material, p0, n0),
            lighting.shade_parts(material, p1, n1),
            lighting.shade_parts(material, p2, n2),
        ];
        Gouraud { colors: parts.map(|q| q.total()), parts }
    }

    /// The three vertex colours `C₀, C₁, C₂` (linear, unclamped).
    ///
    /// ```
    /// use phong::shading::{Gouraud, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::NEG_Z, Vec3::Z]);
    /// // The second vertex faces away: black.
    /// assert_eq!(Gouraud::new(&s, &m, &t).colors()[1], Rgb::BLACK);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn colors(&self) -> [Rgb; 3] {
        self.colors
    }

    /// The colour at barycentric weights `bary = (w₀, w₁, w₂)`: `w₀·C₀ + w₁·C₁ + w₂·C₂`.
    ///
    /// Exactly `Cᵢ` at vertex `i` (weights `(1, 0, 0)`, ...). Weights outside [0, 1]
    /// extrapolate (and may give negative channels). A vertex colour that overflowed to
    /// `∞` (huge but valid lights or materials) contributes nothing where its weight is 0
    /// (`∞·0` is read as 0, the limit of the finite product), so the colour is NaN only
    /// for NaN input, or where extrapolating weights meet `∞` and `−∞`.
    ///
    /// ```
    /// use phong::shading::{Gouraud, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::NEG_Z, Vec3::Z]);
    /// // Halfway between a lit (1) and an unlit (0) vertex: 0.5.
    /// assert_eq!(Gouraud::new(&s, &m, &t).at(Vec3::new(0.5, 0.5, 0.0)), Rgb::splat(0.5));
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn at(&self, bary: Vec3) -> Rgb {
        let [a, b, c] = self.colors;
        let mix = a * bary.x + b * bary.y + c * bary.z;
        if mix.is_nan() { self.at_limit(bary) } else { mix }
    }

    /// The cold path of [`at`](Gouraud::at): `∞·0 → 0` channel by channel.
    #[cold]
    fn at_limit(&self, bary: Vec3) -> Rgb {
        let [a, b, c] = self.colors;
        a.mul_limit(Rgb::splat(bary.x)) + b.mul_limit(Rgb::splat(bary.y)) + c.mul_limit(Rgb::splat(bary.z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Light, Viewer};

    #[test]
    fn vertex_colours_are_reproduced_exactly() {
        let l = [Light::directional(Vec3::new(1.0, 2.0, 3.0), Rgb::new(1.0, 0.5, 0.25))];
        let s = Lighting::new(Rgb::splat(0.1), &l, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::splat(0.3))
            .diffuse(Rgb::splat(0.6))
            .specular(Rgb::splat(0.4))
            .shininess(20.0)
            .build()
            .unwrap();
        let n = [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::new(0.0, 0.8, 0.6)];
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], n);
        let g = Gouraud::new(&s, &m, &t);
        for (i, w) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            assert_eq!(g.at(w), g.colors()[i]);
        }
        // Colours at the corners are the model there: vertex 0 has N = +z, N·L = 3/√14.
        let expect = s.shade(&m, Vec3::ZERO, Vec3::Z);
        assert_eq!(g.colors()[0], expect);
    }
}
