//! The model: ambient light, the lights and the viewer, and the sum over lights.

use super::light::Light;
use super::material::Material;
use super::real::{Real, Vec3};
use super::reflection::{blinn_phong_lit, phong_lit};
use super::rgb::Rgb;
use super::viewer::Viewer;
use crate::lobe::Lobe;

/// The three sums of the illumination equation, kept apart.
///
/// What OpenGL's separate specular colour (`GL_SEPARATE_SPECULAR_COLOR`) and texturing
/// need: a texture modulates `ambient + diffuse`, and the highlight is added after.
/// [`total`](ShadeParts::total) is exactly what [`Lighting::shade`] returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadeParts {
    /// `ke + Ia ⊙ ka`: emission plus the ambient term.
    pub ambient: Rgb,
    /// `kd ⊙ Σᵢ fᵢ·Iᵢ·(N·Lᵢ)`, over the lights with `N·Lᵢ > 0`.
    pub diffuse: Rgb,
    /// `ks ⊙ Σᵢ fᵢ·Iᵢ·lobeᵢ`, over the lights with `N·Lᵢ > 0`.
    pub specular: Rgb,
}

impl ShadeParts {
    /// `ambient + diffuse + specular`, in that order (so it equals [`Lighting::shade`]
    /// bit for bit).
    ///
    /// ```
    /// use phong::{Rgb, ShadeParts};
    /// let p = ShadeParts { ambient: Rgb::splat(0.25), diffuse: Rgb::splat(0.5), specular: Rgb::splat(0.125) };
    /// assert_eq!(p.total(), Rgb::splat(0.875));
    /// ```
    #[inline]
    #[must_use]
    pub fn total(&self) -> Rgb {
        self.ambient + self.diffuse + self.specular
    }
}

/// A lit scene as the shading formula sees it: the ambient light `Ia`, a slice of lights
/// and the viewer.
///
/// Borrows the lights, so it needs no allocator (`no_std`); build it once per frame (or
/// per object) and call [`shade`](Lighting::shade) per point.
///
/// ```
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// // OpenGL's default state: scene ambient 0.2, light 0 white on +z, default material.
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
/// let c = scene.shade(&Material::OPENGL_DEFAULT, Vec3::ZERO, Vec3::Z);
/// // 0.2·0.2 + 0.8·1 = 0.84
/// assert!((c.r - 0.84).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Lighting<'a> {
    ambient: Rgb,
    lights: &'a [Light],
    viewer: Viewer,
}

impl<'a> Lighting<'a> {
    /// The scene: ambient light colour `ambient` (`Ia`, linear RGB ≥ 0), the `lights`,
    /// and the `viewer` (an `Infinite` direction is normalised here, once).
    ///
    /// ```
    /// use phong::{Lighting, Rgb, Viewer};
    /// let scene = Lighting::new(Rgb::splat(0.1), &[], Viewer::Infinite(glam::Vec3::new(0.0, 0.0, 3.0)));
    /// assert_eq!(scene.viewer(), Viewer::Infinite(glam::Vec3::Z));
    /// assert!(scene.lights().is_empty());
    /// ```
    #[must_use]
    pub fn new(ambient: Rgb, lights: &'a [Light], viewer: Viewer) -> Lighting<'a> {
        Lighting { ambient, lights, viewer: viewer.normalized() }
    }

    /// The ambient light colour `Ia`.
    ///
    /// ```
    /// let s = phong::Lighting::new(phong::Rgb::splat(0.2), &[], phong::Viewer::OPENGL_DEFAULT);
    /// assert_eq!(s.ambient(), phong::Rgb::splat(0.2));
    /// ```
    #[must_use]
    pub fn ambient(&self) -> Rgb {
        self.ambient
    }

    /// The lights.
    ///
    /// ```
    /// let l = [phong::Light::directional(glam::Vec3::Z, phong::Rgb::WHITE)];
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &l, phong::Viewer::OPENGL_DEFAULT);
    /// assert_eq!(s.lights().len(), 1);
    /// ```
    #[must_use]
    pub fn lights(&self) -> &'a [Light] {
        self.lights
    }

    /// The viewer (an `Infinite` direction normalised).
    ///
    /// ```
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &[], phong::Viewer::Local(glam::Vec3::ONE));
    /// assert_eq!(s.viewer(), phong::Viewer::Local(glam::Vec3::ONE));
    /// ```
    #[must_use]
    pub fn viewer(&self) -> Viewer {
        self.viewer
    }

    /// The colour of a surface point: the seed's illumination equation, summed over the
    /// lights, in linear RGB.
    ///
    /// `I = ke + Ia ⊙ ka + Σᵢ fᵢ·Iᵢ ⊙ (kd·(N·Lᵢ) + ks·lobe(N, Lᵢ, V))`
    ///
    /// where `fᵢ` is light `i`'s attenuation × spot factor ([`Light::incident`]), the lobe
    /// is the material's ([`phong`](super::reflection::phong) or
    /// [`blinn_phong`](super::reflection::blinn_phong)), and a light counts only where
    /// `N·Lᵢ > 0`.
    ///
    /// - `position`: the point, in the same space as the lights and viewer;
    /// - `normal`: the **unit** surface normal there, pointing out of the surface.
    ///
    /// Output: unclamped (HDR) linear RGB, ≥ 0 for valid lights; call
    /// [`Rgb::saturate`] for OpenGL's clamp, then encode to sRGB for display. No
    /// highlight where `V` is undefined (see [`Viewer`]) or where `ks = 0` (the lobe is
    /// then not evaluated at all). A NaN normal gives NaN wherever a light reaches the
    /// point; a NaN position gives NaN where it is read (point lights, a local viewer).
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.5), &lights, Viewer::Infinite(Vec3::Z));
    /// let m = Material::builder().ambient(Rgb::splat(0.5)).diffuse(Rgb::splat(0.5)).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// // 0.5·0.5 + 0.5·0.8 = 0.65
    /// let c = scene.shade(&m, Vec3::ZERO, Vec3::Z);
    /// assert!((c.g - 0.65).abs() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn shade(&self, material: &Material, position: Vec3, normal: Vec3) -> Rgb {
        self.shade_parts(material, position, normal).total()
    }

    /// [`shade`](Lighting::shade), with the emission+ambient, diffuse and specular sums
    /// returned separately; `shade_parts(..).total() == shade(..)` exactly.
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.8)).specular(Rgb::splat(0.5)).shininess(10.0).build()?;
    /// let p = scene.shade_parts(&m, Vec3::ZERO, Vec3::Z);
    /// assert!((p.ambient.r - 0.04).abs() < 1e-7);
    /// assert_eq!(p.diffuse, Rgb::splat(0.8));
    /// assert_eq!(p.specular, Rgb::splat(0.5)); // H = N: the lobe is 1
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn shade_parts(&self, material: &Material, position: Vec3, normal: Vec3) -> ShadeParts {
        let v = self.viewer.direction_if_normalized(position);
        // `v != 0` is also true for a NaN `v`, so NaN still reaches the result.
        let specular_on = material.specular != Rgb::BLACK && v != Vec3::ZERO;
        let mut diffuse = Rgb::BLACK;
        let mut specular = Rgb::BLACK;
        for light in self.lights {
            let incident = light.incident(position);
            let l = incident.to_light;
            let n_dot_l = normal.dot(l);
            // The gate: no light from behind. A NaN N·L is let through, to show in the
            // result.
            if n_dot_l <= 0.0 || incident.factor == 0.0 {
                continue;
            }
            // ∞·0 → 0 (not NaN) here and below: a light colour times a huge factor (an
            // inverse-square light very close) can overflow where a factor is exactly 0.
            // Only an infinite factor can meet a zero channel; the common finite case is a
            // plain product.
            let e = if incident.factor < Real::INFINITY {
                light.color * incident.factor
            } else {
                light.color.mul_limit(Rgb::splat(incident.factor))
            };
            // N·L > 0 (or NaN) here, so this product cannot be ∞·0.
            diffuse += e * n_dot_l.clamp(0.0, 1.0);
            if specular_on {
                let lobe = match material.lobe {
                    Lobe::BlinnPhong => blinn_phong_lit(normal, l, v, material.shininess),
                    Lobe::Phong => phong_lit(normal, l, v, n_dot_l, material.shininess),
                };
                // A zero lobe adds exactly nothing (and skipping it avoids ∞·0); NaN is
                // added, to show in the result.
                if lobe != 0.0 {
                    specular += e * lobe;
                }
            }
        }
        ShadeParts {
            ambient: material.emission + self.ambient * material.ambient,
            diffuse: diffuse.mul_limit(material.diffuse),
            specular: specular.mul_limit(material.specular),
        }
    }
}

// Hand-worked cases, including the seed's examples and OpenGL's default state.
#[cfg(test)]
mod tests {
    use super::super::real::Real;
    use super::*;
    use crate::math;

    fn close(a: Rgb, b: Rgb, tol: Real) -> bool {
        (a - b).abs().max_channel() <= tol
    }

    #[test]
    fn opengl_default_state() {
        // Scene ambient 0.2, material ambient 0.2 / diffuse 0.8, light 0 white on +z,
        // infinite viewer on +z. N = +z: 0.04 + 0.8 = 0.84.
        let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::OPENGL_DEFAULT;
        assert!(close(s.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::splat(0.84), 1e-6));
        // N at 60° from the light: cos = 0.5 → 0.04 + 0.4.
        let n = Vec3::new(0.0, math::sqrt(0.75 as Real), 0.5);
        assert!(close(s.shade(&m, Vec3::ZERO, n), Rgb::splat(0.44), 1e-6));
        // Facing away: ambient only.
        assert!(close(s.shade(&m, Vec3::ZERO, Vec3::NEG_Z), Rgb::splat(0.04), 1e-7));
    }

    #[test]
    fn seed_ambient_plus_lambert_with_three_coloured_lights() {
        // I = Ia·ka + Σ Ii·kd·(N·Li), three lights, RGB throughout.
        let lights = [
            Light::directional(Vec3::Z, Rgb::new(1.0, 0.0, 0.0)),
            Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::new(0.0, 1.0, 0.0)),
            Light::directional(Vec3::new(0.0, -0.8, 0.6), Rgb::new(0.0, 0.0, 1.0)),
        ];
        let s = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::splat(1.0))
            .diffuse(Rgb::new(0.5, 0.5, 0.5))
            .specular(Rgb::BLACK)
            .shininess(0.0)
            .build()
            .unwrap();
        let c = s.shade(&m, Vec3::ZERO, Vec3::Z);
        // r: 0.1 + 0.5·1, g: 0.1 + 0.5·0.8, b: 0.1 + 0.5·0.6
        assert!(close(c, Rgb::new(0.6, 0.5, 0.4), 1e-6), "{c:?}");
    }

    #[test]
    fn highlight_has_the_light_colour_and_moves_with_the_viewer() {
        let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::new(1.0, 0.5, 0.25))];
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::splat(1.0))
            .shininess(50.0)
            .build()
            .unwrap();
        let mirror = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::new(0.0, -0.6, 0.8)));
        assert!(close(mirror.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::new(1.0, 0.5, 0.25), 1e-6));
        let above = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
        // N·H = 3/√10, (N·H)^50 = 0.9^25.
        let expect = math::powf(0.9 as Real, 25.0);
        let c = above.shade(&m, Vec3::ZERO, Vec3::Z);
        assert!((c.r - expect).abs() <= 64.0 * Real::EPSILON * expect, "{c:?}");
    }

    #[test]
    fn parts_sum_to_shade_and_emission_is_unlit() {
        let lights = [Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)];
        let s = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
        let m = Material::builder()
            .ambient(Rgb::splat(0.3))
            .diffuse(Rgb::splat(0.6))
            .specular(Rgb::splat(0.4))
            .shininess(16.0)
            .build()
            .unwrap()
            .with_emission(Rgb::new(0.0, 0.0, 0.5))
            .unwrap();
        let p = s.shade_parts(&m, Vec3::ZERO, Vec3::Z);
        assert_eq!(p.total(), s.shade(&m, Vec3::ZERO, Vec3::Z));
        assert!(close(p.ambient, Rgb::new(0.06, 0.06, 0.56), 1e-6));
        let dark = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
        assert_eq!(dark.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::new(0.0, 0.0, 0.5));
    }

    #[test]
    fn no_highlight_where_the_viewer_direction_is_undefined() {
        let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &lights, Viewer::Local(Vec3::ZERO));
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::WHITE)
            .shininess(0.0)
            .build()
            .unwrap();
        assert_eq!(s.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::BLACK);
    }
}
