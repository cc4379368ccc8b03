//! Surface material: the reflectances `ka`, `kd`, `ks`, the emission, the shininess `n`
//! and which specular lobe to use.

use super::error::{MaterialError, ParameterError, finite_non_negative};
use super::real::Real;
use super::rgb::Rgb;
use crate::lobe::Lobe;

/// The optical properties of a surface in the classic illumination model.
///
/// `I = ke + Ia ⊙ ka + Σᵢ Iᵢ ⊙ (kd·(N·Lᵢ) + ks·lobeᵢ)`, see
/// [`Lighting::shade`](super::Lighting::shade).
///
/// - `ambient` (`ka`), `diffuse` (`kd`) and `specular` (`ks`): reflectances per linear-RGB
///   channel, usually in [0, 1] (values above 1 are allowed but no longer conserve energy).
///   The seed document makes `ks` one number, because a highlight has the colour of the
///   light, not of the object (the light bounces off the surface before it is filtered by
///   the pigment): give `Rgb::splat(ks)`. Wavefront MTL (`Ks r g b`) and OpenGL
///   (`GL_SPECULAR`) allow RGB, e.g. for tinted metals, so the type does too.
/// - `emission` (`ke`): light the surface gives off itself, added unlit; default black.
/// - `shininess` (`n`): the specular exponent, ≥ 0; 1 to a few hundred in practice, the
///   larger the narrower the highlight. `n = 0` makes the lobe 1 over the whole lit side.
/// - `lobe`: [`Lobe::BlinnPhong`] (default) or [`Lobe::Phong`]. For a similar highlight,
///   Blinn-Phong needs about four times Phong's exponent.
///
/// ```
/// use phong::{Lobe, Material, Rgb};
/// let m = Material::new(Rgb::splat(0.1), Rgb::new(0.8, 0.2, 0.2), Rgb::splat(0.5), 50.0)?
///     .with_lobe(Lobe::Phong)
///     .with_emission(Rgb::splat(0.05))?;
/// assert_eq!(m.shininess(), 50.0);
/// assert_eq!(m.lobe(), Lobe::Phong);
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(into = "super::serde_forms::MaterialForm", try_from = "super::serde_forms::MaterialForm")
)]
pub struct Material {
    pub(crate) ambient: Rgb,
    pub(crate) diffuse: Rgb,
    pub(crate) specular: Rgb,
    pub(crate) emission: Rgb,
    pub(crate) shininess: Real,
    pub(crate) lobe: Lobe,
}

/// Checks the three channels of a colour; `fields` names them.
fn valid_rgb(fields: [&'static str; 3], c: Rgb) -> Result<Rgb, ParameterError> {
    Ok(Rgb::new(
        finite_non_negative(fields[0], c.r)?,
        finite_non_negative(fields[1], c.g)?,
        finite_non_negative(fields[2], c.b)?,
    ))
}

impl Material {
    /// OpenGL's default material: ambient 0.2, diffuse 0.8, specular 0, emission 0,
    /// shininess 0 (Blinn-Phong, as OpenGL).
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// assert_eq!(Material::OPENGL_DEFAULT.diffuse(), Rgb::splat(0.8));
    /// ```
    pub const OPENGL_DEFAULT: Material = Material {
        ambient: Rgb::splat(0.2),
        diffuse: Rgb::splat(0.8),
        specular: Rgb::BLACK,
        emission: Rgb::BLACK,
        shininess: 0.0,
        lobe: Lobe::BlinnPhong,
    };

    /// A material from `ka`, `kd`, `ks` and `n`, with no emission and the Blinn-Phong lobe.
    ///
    /// Every channel and the shininess must be finite and ≥ 0; otherwise the error names
    /// the first offending field (`"ambient.r"`, ..., `"specular.b"`, `"shininess"`) and
    /// its value. Reflectances above 1 are accepted (they amplify light; the energy
    /// check is the caller's).
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// assert!(Material::new(Rgb::splat(0.1), Rgb::splat(0.7), Rgb::splat(0.2), 32.0).is_ok());
    /// let e = Material::new(Rgb::BLACK, Rgb::BLACK, Rgb::BLACK, f32::NAN).unwrap_err();
    /// assert_eq!(e.field(), "shininess");
    /// ```
    pub fn new(ambient: Rgb, diffuse: Rgb, specular: Rgb, shininess: Real) -> Result<Material, MaterialError> {
        Ok(Material {
            ambient: valid_rgb(["ambient.r", "ambient.g", "ambient.b"], ambient)?,
            diffuse: valid_rgb(["diffuse.r", "diffuse.g", "diffuse.b"], diffuse)?,
            specular: valid_rgb(["specular.r", "specular.g", "specular.b"], specular)?,
            emission: Rgb::BLACK,
            shininess: finite_non_negative("shininess", shininess)?,
            lobe: Lobe::BlinnPhong,
        })
    }

    /// The same material with another specular lobe.
    ///
    /// ```
    /// use phong::{Lobe, Material};
    /// let m = Material::OPENGL_DEFAULT.with_lobe(Lobe::Phong);
    /// assert_eq!(m.lobe(), Lobe::Phong);
    /// ```
    #[must_use]
    pub fn with_lobe(self, lobe: Lobe) -> Material {
        Material { lobe, ..self }
    }

    /// The same material with an emissive colour `ke` (linear RGB, finite, ≥ 0).
    ///
    /// Emission is added to the result unlit, whatever the lights. The error names
    /// `"emission.r"`, `"emission.g"` or `"emission.b"`.
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// let m = Material::OPENGL_DEFAULT.with_emission(Rgb::new(1.0, 0.5, 0.0))?;
    /// assert_eq!(m.emission(), Rgb::new(1.0, 0.5, 0.0));
    /// assert!(Material::OPENGL_DEFAULT.with_emission(Rgb::splat(-1.0)).is_err());
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    pub fn with_emission(self, emission: Rgb) -> Result<Material, MaterialError> {
        let emission = valid_rgb(["emission.r", "emission.g", "emission.b"], emission)?;
        Ok(Material { emission, ..self })
    }

    /// The ambient reflectance `ka`.
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.ambient(), phong::Rgb::splat(0.2));
    /// ```
    #[must_use]
    pub fn ambient(&self) -> Rgb {
        self.ambient
    }

    /// The diffuse reflectance `kd`.
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.diffuse(), phong::Rgb::splat(0.8));
    /// ```
    #[must_use]
    pub fn diffuse(&self) -> Rgb {
        self.diffuse
    }

    /// The specular reflectance `ks`.
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.specular(), phong::Rgb::BLACK);
    /// ```
    #[must_use]
    pub fn specular(&self) -> Rgb {
        self.specular
    }

    /// The emissive colour `ke`.
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.emission(), phong::Rgb::BLACK);
    /// ```
    #[must_use]
    pub fn emission(&self) -> Rgb {
        self.emission
    }

    /// The specular exponent `n` (≥ 0).
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.shininess(), 0.0);
    /// ```
    #[must_use]
    pub fn shininess(&self) -> Real {
        self.shininess
    }

    /// The specular lobe.
    ///
    /// ```
    /// assert_eq!(phong::Material::OPENGL_DEFAULT.lobe(), phong::Lobe::BlinnPhong);
    /// ```
    #[must_use]
    pub fn lobe(&self) -> Lobe {
        self.lobe
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_first_bad_field() {
        let ok = Rgb::splat(0.5);
        let cases = [
            (Rgb::new(0.0, 0.0, -1.0), ok, ok, 1.0, "ambient.b", -1.0),
            (ok, Rgb::new(Real::INFINITY, 0.0, 0.0), ok, 1.0, "diffuse.r", Real::INFINITY),
            (ok, ok, Rgb::new(0.0, -0.5, 0.0), 1.0, "specular.g", -0.5),
            (ok, ok, ok, -3.0, "shininess", -3.0),
        ];
        for (ka, kd, ks, n, field, value) in cases {
            let e = Material::new(ka, kd, ks, n).unwrap_err();
            assert_eq!((e.field(), e.value()), (field, value));
        }
    }

    #[test]
    fn builders_keep_the_rest() {
        let m = Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.3), 20.0)
            .unwrap()
            .with_lobe(Lobe::Phong)
            .with_emission(Rgb::splat(0.25))
            .unwrap();
        assert_eq!(m.ambient(), Rgb::splat(0.1));
        assert_eq!(m.diffuse(), Rgb::splat(0.6));
        assert_eq!(m.specular(), Rgb::splat(0.3));
        assert_eq!(m.emission(), Rgb::splat(0.25));
        assert_eq!(m.shininess(), 20.0);
        assert_eq!(m.lobe(), Lobe::Phong);
        assert_eq!(Material::OPENGL_DEFAULT.with_emission(Rgb::splat(Real::NAN)).unwrap_err().field(), "emission.r");
    }
}
