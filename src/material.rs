//! Surface material: the reflectances `ka`, `kd`, `ks`, the emission, the shininess `n`
//! and which specular lobe to use; built by name ([`MaterialBuilder`]), so the three
//! colours cannot be swapped by position.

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
///   The classic model makes `ks` one number, because a highlight has the colour of the
///   light, not of the object (the light bounces off the surface before it is filtered by
///   the pigment): give `Rgb::splat(ks)`. Wavefront MTL (`Ks r g b`) and OpenGL
///   (`GL_SPECULAR`) allow RGB, e.g. for tinted metals, so the type does too.
/// - `emission` (`ke`): light the surface gives off itself, added unlit; default black.
/// - `shininess` (`n`): the specular exponent, ≥ 0; 1 to a few hundred in practice, the
///   larger the narrower the highlight. `n = 0` makes the lobe 1 over the whole lit side.
/// - `lobe`: [`Lobe::BlinnPhong`] (default) or [`Lobe::Phong`]. For a similar highlight,
///   Blinn-Phong needs about four times Phong's exponent.
///
/// Build one by naming each field ([`Material::builder`]); the fields left out keep the
/// values of [`Material::default`] (three.js's `MeshPhongMaterial`):
///
/// ```
/// use phong::{Lobe, Material, Rgb};
/// let m = Material::builder()
///     .ambient(Rgb::splat(0.1))
///     .diffuse(Rgb::new(0.8, 0.2, 0.2))
///     .specular(Rgb::splat(0.5))
///     .shininess(50.0)
///     .lobe(Lobe::Phong)
///     .build()?;
/// assert_eq!(m.diffuse(), Rgb::new(0.8, 0.2, 0.2));
/// assert_eq!(m.shininess(), 50.0);
/// assert_eq!(m.lobe(), Lobe::Phong);
/// assert_eq!(m.emission(), Rgb::BLACK); // not named: the default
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

/// The specular reflectance of three.js's `MeshPhongMaterial`, the sRGB code `0x11` per
/// channel decoded to linear: `((17/255 + 0.055)/1.055)^2.4 ≈ 0.0056054` (IEC 61966-2-1).
const THREE_JS_SPECULAR: Real = 0.005_605_392;

impl Default for Material {
    /// three.js's `MeshPhongMaterial` defaults: diffuse white, specular `0x111111`,
    /// shininess 30, emission black, the Blinn-Phong lobe; ambient white.
    ///
    /// Source: three.js `src/materials/MeshPhongMaterial.js` sets
    /// `color = new Color(0xffffff)`, `specular = new Color(0x111111)`, `shininess = 30`,
    /// `emissive = new Color(0x000000)`. A hex colour there is sRGB-encoded
    /// (`Color.setHex(hex, colorSpace = SRGBColorSpace)`, converted to the linear working
    /// space), so in this crate's linear RGB:
    ///
    /// | field | value | from |
    /// |---|---|---|
    /// | `diffuse` (`kd`) | 1.0 | `0xffffff` |
    /// | `specular` (`ks`) | ≈ 0.0056054 | `0x111111`: code 17 decoded, `((17/255 + 0.055)/1.055)^2.4` |
    /// | `shininess` (`n`) | 30 | |
    /// | `emission` (`ke`) | 0 | `0x000000` |
    /// | `ambient` (`ka`) | 1.0 | three.js has no ambient reflectance: it multiplies the ambient light by the diffuse colour, i.e. `ka = kd` |
    /// | `lobe` | [`Lobe::BlinnPhong`] | three.js's Phong material evaluates `(N·H)^n` |
    ///
    /// (three.js also scales its Blinn-Phong lobe by the normalisation `(n/2 + 1)/π`; this
    /// crate's classic lobe has no such factor; see [`crate::brdf`] for the normalised
    /// forms.) For OpenGL's defaults, see [`Material::OPENGL_DEFAULT`].
    ///
    /// ```
    /// use phong::{Lobe, Material, Rgb};
    /// let m = Material::default();
    /// assert_eq!((m.diffuse(), m.ambient(), m.emission()), (Rgb::WHITE, Rgb::WHITE, Rgb::BLACK));
    /// assert_eq!((m.shininess(), m.lobe()), (30.0, Lobe::BlinnPhong));
    /// // 0x11 = 17 in sRGB is 0.0056054 of full scale in linear light:
    /// assert!((m.specular().g - 0.0056054).abs() < 1e-7);
    /// ```
    fn default() -> Material {
        Material {
            ambient: Rgb::WHITE,
            diffuse: Rgb::WHITE,
            specular: Rgb::splat(THREE_JS_SPECULAR),
            emission: Rgb::BLACK,
            shininess: 30.0,
            lobe: Lobe::BlinnPhong,
        }
    }
}

/// Named construction of a [`Material`]: one method per field, validated once by
/// [`build`](MaterialBuilder::build).
///
/// Start from [`Material::builder`] (the [`Default`] values) or from an existing material
/// with [`Material::to_builder`]; set the fields you mean by name, in any order; call
/// `build`. A colour cannot land in the wrong slot, because no slot is positional.
///
/// ```
/// use phong::{Material, Rgb};
/// let matte = Material::builder().diffuse(Rgb::new(0.6, 0.3, 0.2)).specular(Rgb::BLACK).build()?;
/// let glossy = matte.to_builder().specular(Rgb::splat(0.4)).shininess(80.0).build()?;
/// assert_eq!(glossy.diffuse(), matte.diffuse());
/// assert_eq!(glossy.specular(), Rgb::splat(0.4));
/// // Validation happens in `build`, and the error names the field:
/// let e = Material::builder().diffuse(Rgb::new(0.5, -0.1, 0.5)).build().unwrap_err();
/// assert_eq!((e.field(), e.value()), ("diffuse.g", -0.1));
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use = "a MaterialBuilder does nothing until `.build()`"]
pub struct MaterialBuilder {
    ambient: Rgb,
    diffuse: Rgb,
    specular: Rgb,
    emission: Rgb,
    shininess: Real,
    lobe: Lobe,
}

impl MaterialBuilder {
    /// Sets the ambient reflectance `ka` (linear RGB, each channel finite and ≥ 0).
    pub fn ambient(self, ka: Rgb) -> MaterialBuilder {
        MaterialBuilder { ambient: ka, ..self }
    }

    /// Sets the diffuse reflectance `kd` (linear RGB, each channel finite and ≥ 0).
    pub fn diffuse(self, kd: Rgb) -> MaterialBuilder {
        MaterialBuilder { diffuse: kd, ..self }
    }

    /// Sets the specular reflectance `ks` (linear RGB, each channel finite and ≥ 0;
    /// `Rgb::splat(ks)` for the classic scalar `ks`).
    pub fn specular(self, ks: Rgb) -> MaterialBuilder {
        MaterialBuilder { specular: ks, ..self }
    }

    /// Sets the emissive colour `ke` (linear RGB, each channel finite and ≥ 0), added
    /// unlit.
    pub fn emission(self, ke: Rgb) -> MaterialBuilder {
        MaterialBuilder { emission: ke, ..self }
    }

    /// Sets the specular exponent `n` (finite, ≥ 0).
    pub fn shininess(self, n: Real) -> MaterialBuilder {
        MaterialBuilder { shininess: n, ..self }
    }

    /// Sets the specular lobe.
    pub fn lobe(self, lobe: Lobe) -> MaterialBuilder {
        MaterialBuilder { lobe, ..self }
    }

    /// The material, after checking every value.
    ///
    /// Every channel and the shininess must be finite and ≥ 0; otherwise the error names
    /// the first offending field in the order `ambient`, `diffuse`, `specular`,
    /// `emission`, `shininess` (`"ambient.r"`, ..., `"emission.b"`, `"shininess"`) and
    /// its value. Reflectances above 1 are accepted (they amplify light; the energy
    /// check is the caller's).
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// assert!(Material::builder().shininess(32.0).build().is_ok());
    /// let e = Material::builder().shininess(f32::NAN).build().unwrap_err();
    /// assert_eq!(e.field(), "shininess");
    /// ```
    pub fn build(self) -> Result<Material, MaterialError> {
        Ok(Material {
            ambient: valid_rgb(["ambient.r", "ambient.g", "ambient.b"], self.ambient)?,
            diffuse: valid_rgb(["diffuse.r", "diffuse.g", "diffuse.b"], self.diffuse)?,
            specular: valid_rgb(["specular.r", "specular.g", "specular.b"], self.specular)?,
            emission: valid_rgb(["emission.r", "emission.g", "emission.b"], self.emission)?,
            shininess: finite_non_negative("shininess", self.shininess)?,
            lobe: self.lobe,
        })
    }
}

impl Material {
    /// A builder starting from [`Material::default`] (three.js's `MeshPhongMaterial`):
    /// name the fields to set, then [`build`](MaterialBuilder::build).
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// let m = Material::builder().diffuse(Rgb::new(0.8, 0.1, 0.1)).build()?;
    /// assert_eq!(m.diffuse(), Rgb::new(0.8, 0.1, 0.1));
    /// assert_eq!(m.shininess(), Material::default().shininess());
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    pub fn builder() -> MaterialBuilder {
        Material::default().to_builder()
    }

    /// A builder holding this material's values, to change some of them by name.
    ///
    /// ```
    /// use phong::{Material, Rgb};
    /// let m = Material::OPENGL_DEFAULT.to_builder().specular(Rgb::splat(0.5)).build()?;
    /// assert_eq!((m.diffuse(), m.specular()), (Rgb::splat(0.8), Rgb::splat(0.5)));
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    pub fn to_builder(&self) -> MaterialBuilder {
        MaterialBuilder {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            emission: self.emission,
            shininess: self.shininess,
            lobe: self.lobe,
        }
    }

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
            let e = Material::builder().ambient(ka).diffuse(kd).specular(ks).shininess(n).build().unwrap_err();
            assert_eq!((e.field(), e.value()), (field, value));
        }
    }

    #[test]
    fn builder_sets_each_field_by_name() {
        // Distinct values per field: a setter that wrote the wrong slot would show here.
        let m = Material::builder()
            .specular(Rgb::splat(0.3))
            .ambient(Rgb::splat(0.1))
            .emission(Rgb::splat(0.4))
            .diffuse(Rgb::splat(0.2))
            .shininess(7.0)
            .lobe(Lobe::Phong)
            .build()
            .unwrap();
        assert_eq!(
            (m.ambient(), m.diffuse(), m.specular(), m.emission(), m.shininess(), m.lobe()),
            (Rgb::splat(0.1), Rgb::splat(0.2), Rgb::splat(0.3), Rgb::splat(0.4), 7.0, Lobe::Phong)
        );
        assert_eq!(m.to_builder().build().unwrap(), m);
        // Unnamed fields keep the default.
        let d = Material::default();
        let only_kd = Material::builder().diffuse(Rgb::splat(0.5)).build().unwrap();
        assert_eq!((only_kd.ambient(), only_kd.specular(), only_kd.shininess()), (d.ambient(), d.specular(), 30.0));
        assert_eq!(Material::builder().build().unwrap(), d);
        let e = Material::builder().emission(Rgb::new(0.0, -2.0, 0.0)).build().unwrap_err();
        assert_eq!((e.field(), e.value()), ("emission.g", -2.0));
    }

    #[test]
    fn default_specular_is_0x11_decoded() {
        // IEC 61966-2-1 decoding of code 17: ((17/255 + 0.055)/1.055)^2.4 ≈ 0.0056054.
        let decoded: Real = crate::math::powf((17.0 / 255.0 + 0.055) / 1.055, 2.4);
        let ks = Material::default().specular();
        assert!((ks.r - decoded).abs() < 1e-8, "decoded {decoded}, stored {ks:?}");
        assert_eq!((ks.r, ks.g), (ks.b, ks.b));
    }

    #[test]
    fn builders_keep_the_rest() {
        let m = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::splat(0.6))
            .specular(Rgb::splat(0.3))
            .shininess(20.0)
            .build()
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
