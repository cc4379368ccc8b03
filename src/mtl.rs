//! Wavefront MTL materials: the mapping from a `newmtl` block's lighting statements
//! (`illum`, `Ka`, `Kd`, `Ks`, `Ns`) to a [`Material`]. No parser: read the file with a
//! crate such as `tobj` and pass the numbers in.

use super::error::{ParameterError, finite_non_negative};
use super::material::Material;
use super::real::Real;
use super::rgb::Rgb;
use crate::lobe::Lobe;
use core::fmt;

/// The lighting statements of one MTL material, as numbers.
///
/// Fill in what the file says; for a statement the file leaves out, the usual loaders'
/// defaults are `Ka 0 0 0`, `Kd 0 0 0`, `Ks 0 0 0`, `Ns 0` and `illum 0` (e.g. `tobj`
/// returns `None` for each). MTL colours are plain reflectances, taken here as linear RGB
/// (that is how renderers use them; an `Kd` picked from an sRGB colour picker should be
/// decoded first with [`srgb::decode`](crate::srgb::decode)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mtl {
    /// `illum`: the illumination model number. 0, 1 and 2 are implemented.
    pub illum: u32,
    /// `Ka`: ambient reflectance.
    pub ka: Rgb,
    /// `Kd`: diffuse reflectance (the colour, for `illum 0`).
    pub kd: Rgb,
    /// `Ks`: specular reflectance.
    pub ks: Rgb,
    /// `Ns`: the specular exponent, 0 to 1000 in the MTL spec.
    pub ns: Real,
}

/// Why an [`Mtl`] could not be mapped to a [`Material`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MtlError {
    /// An `illum` model this crate does not implement (3–10 need ray tracing, reflection
    /// maps, transparency or shadow matting; anything above 10 is not in the spec).
    UnsupportedIllum(u32),
    /// A value that is not finite and ≥ 0; the field is named as in MTL (`"Kd.g"`, `"Ns"`).
    Invalid(ParameterError),
}

impl fmt::Display for MtlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MtlError::UnsupportedIllum(n) => write!(
                f,
                "MTL illum {n} is not supported: phong implements illum 0 (colour = Kd, unlit), \
                 1 (ambient + Lambert) and 2 (ambient + Lambert + Blinn-Phong highlight)"
            ),
            MtlError::Invalid(e) => write!(f, "MTL {e}"),
        }
    }
}

impl core::error::Error for MtlError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            MtlError::UnsupportedIllum(_) => None,
            MtlError::Invalid(e) => Some(e),
        }
    }
}

impl From<ParameterError> for MtlError {
    fn from(e: ParameterError) -> MtlError {
        MtlError::Invalid(e)
    }
}

/// Checks an MTL colour, naming its channels after the statement (`"Ka.r"`, ...).
fn mtl_rgb(fields: [&'static str; 3], c: Rgb) -> Result<Rgb, ParameterError> {
    Ok(Rgb::new(
        finite_non_negative(fields[0], c.r)?,
        finite_non_negative(fields[1], c.g)?,
        finite_non_negative(fields[2], c.b)?,
    ))
}

impl Material {
    /// The [`Material`] an MTL block describes, for `illum` 0, 1 and 2.
    ///
    /// The MTL spec's models, and what they become:
    ///
    /// | `illum` | MTL's formula | `Material` |
    /// |---|---|---|
    /// | 0 | `colour = Kd` (constant, no lighting) | emission = `Kd`; ka = kd = ks = 0, n = 0 |
    /// | 1 | `Ka·Ia + Kd·Σ Iᵢ(N·Lᵢ)` | ka = `Ka`, kd = `Kd`, ks = 0, n = 0 |
    /// | 2 | `… + Ks·Σ Iᵢ(N·Hᵢ)^Ns` | ka = `Ka`, kd = `Kd`, ks = `Ks`, n = `Ns`, Blinn-Phong |
    ///
    /// `illum 0` is "colour on, ambient off": the surface shows `Kd` whatever the lights,
    /// which this model expresses as pure emission (`ke` is added unlit), so
    /// [`Lighting::shade`](super::Lighting::shade) returns exactly `Kd`. The MTL formula
    /// for `illum 2` is the half-vector form, hence [`Lobe::BlinnPhong`].
    ///
    /// **`Ns 0` with `illum 2`**, common in exported files, is taken literally: `(N·H)^0 = 1`,
    /// so `Ks` is added uniformly over the whole lit side (a flat wash that ends abruptly
    /// at the terminator, no highlight). Check `ns` before calling if you would rather
    /// treat it as "no highlight".
    ///
    /// Every value (`Ka`, `Kd`, `Ks`, `Ns`) must be finite and ≥ 0, whatever the model,
    /// or the error names it as in MTL (`"Kd.g"`, `"Ns"`); values above 1 are accepted,
    /// as in [`Material::builder`]. Other `illum` values give [`MtlError::UnsupportedIllum`].
    ///
    /// ```
    /// use phong::{Lobe, Material, Mtl, MtlError, Rgb};
    /// let block = Mtl { illum: 2, ka: Rgb::splat(0.1), kd: Rgb::new(0.8, 0.1, 0.1), ks: Rgb::splat(0.5), ns: 96.0 };
    /// let m = Material::from_mtl(&block)?;
    /// assert_eq!((m.specular(), m.shininess(), m.lobe()), (Rgb::splat(0.5), 96.0, Lobe::BlinnPhong));
    ///
    /// let flat = Material::from_mtl(&Mtl { illum: 0, ..block })?;
    /// assert_eq!((flat.emission(), flat.diffuse()), (Rgb::new(0.8, 0.1, 0.1), Rgb::BLACK));
    ///
    /// assert_eq!(Material::from_mtl(&Mtl { illum: 4, ..block }), Err(MtlError::UnsupportedIllum(4)));
    /// let bad = Material::from_mtl(&Mtl { ns: -1.0, ..block }).unwrap_err();
    /// assert_eq!(bad.to_string(), "MTL invalid Ns = -1: must be finite and >= 0");
    /// # Ok::<(), MtlError>(())
    /// ```
    pub fn from_mtl(mtl: &Mtl) -> Result<Material, MtlError> {
        if mtl.illum > 2 {
            return Err(MtlError::UnsupportedIllum(mtl.illum));
        }
        let ka = mtl_rgb(["Ka.r", "Ka.g", "Ka.b"], mtl.ka)?;
        let kd = mtl_rgb(["Kd.r", "Kd.g", "Kd.b"], mtl.kd)?;
        let ks = mtl_rgb(["Ks.r", "Ks.g", "Ks.b"], mtl.ks)?;
        let ns = finite_non_negative("Ns", mtl.ns)?;
        let black = Rgb::BLACK;
        let (ambient, diffuse, specular, emission, shininess) = match mtl.illum {
            0 => (black, black, black, kd, 0.0),
            1 => (ka, kd, black, black, 0.0),
            _ => (ka, kd, ks, black, ns), // illum 2
        };
        // All values were checked above, so these fields need no second validation.
        Ok(Material { ambient, diffuse, specular, emission, shininess, lobe: Lobe::BlinnPhong })
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    const BLOCK: Mtl =
        Mtl { illum: 2, ka: Rgb::splat(0.25), kd: Rgb::new(0.5, 0.25, 0.0), ks: Rgb::splat(0.75), ns: 10.0 };

    #[test]
    fn the_three_models() {
        let m0 = Material::from_mtl(&Mtl { illum: 0, ..BLOCK }).unwrap();
        assert_eq!((m0.ambient, m0.diffuse, m0.specular, m0.emission), (Rgb::BLACK, Rgb::BLACK, Rgb::BLACK, BLOCK.kd));
        let m1 = Material::from_mtl(&Mtl { illum: 1, ..BLOCK }).unwrap();
        assert_eq!((m1.ambient, m1.diffuse, m1.specular, m1.shininess), (BLOCK.ka, BLOCK.kd, Rgb::BLACK, 0.0));
        let m2 = Material::from_mtl(&BLOCK).unwrap();
        assert_eq!((m2.specular, m2.shininess, m2.emission), (BLOCK.ks, 10.0, Rgb::BLACK));
    }

    #[test]
    fn errors_name_mtl_fields() {
        let e = Material::from_mtl(&Mtl { kd: Rgb::new(0.0, -0.5, 0.0), ..BLOCK }).unwrap_err();
        assert_eq!(
            e,
            MtlError::Invalid(ParameterError { field: "Kd.g", value: -0.5, expected: "must be finite and >= 0" })
        );
        assert_eq!(Material::from_mtl(&Mtl { illum: 11, ..BLOCK }), Err(MtlError::UnsupportedIllum(11)));
    }
}
