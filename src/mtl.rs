//! Wavefront MTL materials: the mapping from a `newmtl` block's statements (`illum`, `Ka`,
//! `Kd`, `Ks`, `Ke`, `Ns`, and the ones it cannot express) to a [`Material`], with a
//! report of what it dropped. No parser: read the file with a crate such as `tobj` (or
//! with the `tobj` feature, [`Material::from_tobj`](crate::Material::from_tobj)) and pass
//! the statements in.

use super::error::{ParameterError, finite_non_negative};
use super::material::Material;
use super::real::Real;
use super::rgb::Rgb;
use crate::lobe::Lobe;
use crate::math;
use crate::mtl_report::{MtlColorSpace, MtlDropped, MtlFeature};
use core::fmt;

/// The statements of one MTL material, as numbers; `None` (or `false`) where the file
/// has no such statement.
///
/// Start from [`Mtl::EMPTY`] and fill in what the file says:
/// `Mtl { kd: Some(Rgb::new(0.8, 0.1, 0.1)), ..Mtl::EMPTY }`. What a missing statement
/// means is [`Material::from_mtl`]'s business (documented there), not the caller's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mtl {
    /// `illum`: the illumination model number, 0–10 in the MTL spec.
    pub illum: Option<u32>,
    /// `Ka`: ambient reflectance.
    pub ka: Option<Rgb>,
    /// `Kd`: diffuse reflectance (the colour, for `illum 0`).
    pub kd: Option<Rgb>,
    /// `Ks`: specular reflectance.
    pub ks: Option<Rgb>,
    /// `Ke`: emissive colour (an extension most exporters write; tobj parses it).
    pub ke: Option<Rgb>,
    /// `Ns`: the specular exponent, 0 to 1000 in the MTL spec.
    pub ns: Option<Real>,
    /// `d`: dissolve, 1 = opaque (a file's `Tr t` means `d = 1 − t`). Not modelled:
    /// below 1 it is reported as [`MtlFeature::Dissolve`].
    pub dissolve: Option<Real>,
    /// `Ni`: index of refraction. Not modelled: other than 1 it is reported as
    /// [`MtlFeature::OpticalDensity`].
    pub optical_density: Option<Real>,
    /// Whether the block has any texture map statement (`map_Kd`, `map_bump`, `refl`, ...).
    pub maps: bool,
    /// Whether the block has any PBR extension statement (`Pr`, `Pm`, `Ps`, `Pc`, `Pcr`,
    /// `aniso`, `anisor`, `norm`, `map_P*`).
    pub pbr: bool,
}

impl Mtl {
    /// A block with no statements at all.
    pub const EMPTY: Mtl = Mtl {
        illum: None,
        ka: None,
        kd: None,
        ks: None,
        ke: None,
        ns: None,
        dissolve: None,
        optical_density: None,
        maps: false,
        pbr: false,
    };
}

/// The result of [`Material::from_mtl`]: the material, the MTL model it implements and
/// what was dropped to get there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MtlMapping {
    /// The material.
    pub material: Material,
    /// The MTL model the material implements: 0, 1 or 2 (`illum` 3–10 become 2; a
    /// missing `illum` becomes 1 or 2).
    pub illum: u32,
    /// The file's features the material does not express (empty for `illum` 0–2 without
    /// transparency, `Ni`, maps or PBR statements).
    pub dropped: MtlDropped,
}

/// Why an [`Mtl`] could not be mapped to a [`Material`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MtlError {
    /// An `illum` value outside the MTL spec's 0–10.
    UnknownIllum(u32),
    /// `illum` 3–10 in strict mode ([`Material::from_mtl_strict`]), which refuses to drop
    /// features.
    UnsupportedIllum(u32),
    /// A value that is not finite and ≥ 0; the field is named as in MTL (`"Kd.g"`, `"Ns"`).
    Invalid(ParameterError),
}

impl fmt::Display for MtlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MtlError::UnknownIllum(n) => {
                write!(f, "MTL illum {n} is not an illumination model of the MTL spec (0 to 10)")
            }
            MtlError::UnsupportedIllum(n) => write!(
                f,
                "MTL illum {n} is not supported in strict mode: phong implements illum 0 (colour = Kd, \
                 unlit), 1 (ambient + Lambert) and 2 (ambient + Lambert + Blinn-Phong highlight)"
            ),
            MtlError::Invalid(e) => write!(f, "MTL {e}"),
        }
    }
}

impl core::error::Error for MtlError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            MtlError::UnknownIllum(_) | MtlError::UnsupportedIllum(_) => None,
            MtlError::Invalid(e) => Some(e),
        }
    }
}

impl From<ParameterError> for MtlError {
    fn from(e: ParameterError) -> MtlError {
        MtlError::Invalid(e)
    }
}

/// The sRGB decoding curve (IEC 61966-2-1) for one channel ≥ 0, extended above 1.
fn srgb_decode(c: Real) -> Real {
    if c <= 0.04045 { c / 12.92 } else { math::powf((c + 0.055) / 1.055, 2.4) }
}

/// Checks an MTL colour (`None` reads as black), naming its channels after the statement
/// (`"Ka.r"`, ...), and decodes it from `space`.
fn mtl_rgb(fields: [&'static str; 3], c: Option<Rgb>, space: MtlColorSpace) -> Result<Rgb, ParameterError> {
    let c = c.unwrap_or(Rgb::BLACK);
    let raw = [c.r, c.g, c.b];
    let mut out = [0.0; 3];
    for ((o, &x), field) in out.iter_mut().zip(&raw).zip(fields) {
        let x = finite_non_negative(field, x)?;
        *o = match space {
            MtlColorSpace::Linear => x,
            MtlColorSpace::Srgb => srgb_decode(x),
        };
        if !o.is_finite() {
            return Err(ParameterError { field, value: x, expected: "must be finite once decoded from sRGB" });
        }
    }
    Ok(Rgb::new(out[0], out[1], out[2]))
}

/// The specular exponent a lit material gets when the file has no `Ns`: three.js's
/// `MeshPhongMaterial` default, which is what its `MTLLoader` renders such a material with.
const DEFAULT_NS: Real = 30.0;

impl Material {
    /// The [`Material`] an MTL block describes, with the model used and a report of the
    /// features dropped; colours decoded from `space` (an explicit choice: see
    /// [`MtlColorSpace`]).
    ///
    /// The MTL spec's models, and what they become:
    ///
    /// | `illum` | MTL's formula | `Material` | dropped |
    /// |---|---|---|---|
    /// | 0 | `colour = Kd` (constant, no lighting) | emission = `Kd + Ke`; ka = kd = ks = 0 | |
    /// | 1 | `Ka·Ia + Kd·Σ Iᵢ(N·Lᵢ)` | ka = `Ka`, kd = `Kd`, ks = 0, ke = `Ke` | |
    /// | 2 | `… + Ks·Σ Iᵢ(N·Hᵢ)^Ns` | ka, kd, ks = `Ks`, n = `Ns`, ke, Blinn-Phong | |
    /// | 3 | illum 2 + ray-traced reflection | as illum 2 | reflection, ray tracing |
    /// | 4 | glass + ray-traced reflection | as illum 2 | glass, reflection, ray tracing |
    /// | 5 | Fresnel ray-traced reflection | as illum 2 | reflection, ray tracing, Fresnel |
    /// | 6 | refraction + ray-traced reflection | as illum 2 | reflection, ray tracing, refraction |
    /// | 7 | refraction + Fresnel ray-traced reflection | as illum 2 | + Fresnel |
    /// | 8 | reflection map, no ray tracing | as illum 2 | reflection |
    /// | 9 | glass + reflection map | as illum 2 | glass, reflection |
    /// | 10 | shadows on invisible surfaces | as illum 2 | shadow matte |
    /// | none | — | illum 2 if `Ks` is non-black or `Ns` is given, else illum 1 | |
    ///
    /// Whatever the model, `d < 1` (transparency), `Ni ≠ 1`, texture maps and PBR
    /// statements are dropped and reported too. `illum 3`–`10` keep their local part
    /// (the MTL spec writes each as illum 2's terms plus the ray-traced, reflected or
    /// transmitted ones), so illum 2 is the closest model; use
    /// [`from_mtl_strict`](Material::from_mtl_strict) to refuse them instead.
    ///
    /// **A missing `illum`** (70 of 85 materials in a survey of real files: tinyobjloader's
    /// and tobj's test models, three.js examples, Blender and Maya exports) means a lit
    /// material. tinyobjloader and tobj report it as absent (tinyobjloader's struct
    /// defaults it to 0) and leave the choice to the renderer; three.js's `MTLLoader`
    /// ignores `illum` altogether and always builds a lit `MeshPhongMaterial` with a
    /// highlight; Blender's importer builds a lit Principled BSDF. Treating it as
    /// `illum 0` (unlit `Kd`) would turn every Cornell box into flat colour, so a missing
    /// `illum` is 1, or 2 when the block has a highlight to show (non-black `Ks`, or an
    /// `Ns`).
    ///
    /// **Missing statements**: `Ka`, `Kd`, `Ks`, `Ke` read as black (tinyobjloader's
    /// defaults), `Ns` as 30 for a lit material (three.js's `MeshPhongMaterial` default,
    /// the highlight such a file shows there; `Ns 0` would wash the whole lit side).
    /// `Ns 0` given with illum 2 is taken literally: `(N·H)^0 = 1`, a flat wash of `Ks`.
    ///
    /// Errors: every colour channel and `Ns` must be finite and ≥ 0 (also where the model
    /// does not read it), named as in MTL (`"Kd.g"`, `"Ns"`); `illum` above 10 is
    /// [`MtlError::UnknownIllum`]. Values above 1 are accepted (light sources in Cornell
    /// box files have `Ka 20 20 20`), as in [`Material::builder`].
    ///
    /// ```
    /// use phong::{Lobe, Material, Mtl, MtlColorSpace, MtlError, MtlFeature, Rgb};
    /// let block = Mtl {
    ///     illum: Some(2),
    ///     ka: Some(Rgb::splat(0.1)),
    ///     kd: Some(Rgb::new(0.8, 0.1, 0.1)),
    ///     ks: Some(Rgb::splat(0.5)),
    ///     ns: Some(96.0),
    ///     ..Mtl::EMPTY
    /// };
    /// let m = Material::from_mtl(&block, MtlColorSpace::Linear)?;
    /// assert_eq!((m.illum, m.dropped.is_empty()), (2, true));
    /// assert_eq!((m.material.specular(), m.material.shininess()), (Rgb::splat(0.5), 96.0));
    ///
    /// // No illum line and no highlight: lit, Lambert only.
    /// let plain = Material::from_mtl(&Mtl { kd: Some(Rgb::splat(0.5)), ..Mtl::EMPTY }, MtlColorSpace::Linear)?;
    /// assert_eq!((plain.illum, plain.material.diffuse()), (1, Rgb::splat(0.5)));
    ///
    /// // Maya's illum 4 becomes illum 2, reporting the glass and reflections it drops.
    /// let glass = Material::from_mtl(&Mtl { illum: Some(4), ..block }, MtlColorSpace::Linear)?;
    /// assert_eq!(glass.illum, 2);
    /// assert_eq!(glass.dropped.to_string(), "reflection, ray tracing, glass transparency");
    /// assert_eq!(Material::from_mtl_strict(&Mtl { illum: Some(4), ..block }, MtlColorSpace::Linear),
    ///            Err(MtlError::UnsupportedIllum(4)));
    ///
    /// // sRGB-encoded, as three.js reads MTL colours: 0.5 decodes to 0.21404.
    /// let srgb = Material::from_mtl(&Mtl { kd: Some(Rgb::splat(0.5)), ..Mtl::EMPTY }, MtlColorSpace::Srgb)?;
    /// assert!((srgb.material.diffuse().r - 0.214_041).abs() < 1e-5);
    ///
    /// let bad = Material::from_mtl(&Mtl { ns: Some(-1.0), ..block }, MtlColorSpace::Linear).unwrap_err();
    /// assert_eq!(bad.to_string(), "MTL invalid Ns = -1: must be finite and >= 0");
    /// # Ok::<(), MtlError>(())
    /// ```
    pub fn from_mtl(mtl: &Mtl, space: MtlColorSpace) -> Result<MtlMapping, MtlError> {
        map(mtl, space, false)
    }

    /// [`from_mtl`](Material::from_mtl) in strict mode: `illum` 3–10 are refused with
    /// [`MtlError::UnsupportedIllum`] instead of mapped to illum 2; everything else (a
    /// missing `illum`, the other statements, the report) is as in `from_mtl`.
    ///
    /// ```
    /// use phong::{Material, Mtl, MtlColorSpace, MtlError};
    /// let block = Mtl { illum: Some(3), kd: Some(phong::Rgb::splat(0.5)), ..Mtl::EMPTY };
    /// assert_eq!(Material::from_mtl_strict(&block, MtlColorSpace::Linear), Err(MtlError::UnsupportedIllum(3)));
    /// assert_eq!(Material::from_mtl(&block, MtlColorSpace::Linear)?.illum, 2);
    /// # Ok::<(), MtlError>(())
    /// ```
    pub fn from_mtl_strict(mtl: &Mtl, space: MtlColorSpace) -> Result<MtlMapping, MtlError> {
        map(mtl, space, true)
    }
}

/// The MTL mapping of [`Material::from_mtl`] and [`Material::from_mtl_strict`].
fn map(mtl: &Mtl, space: MtlColorSpace, strict: bool) -> Result<MtlMapping, MtlError> {
    use MtlFeature as F;
    if let Some(n) = mtl.illum.filter(|&n| n > 10) {
        return Err(MtlError::UnknownIllum(n));
    }
    if let Some(n) = mtl.illum.filter(|&n| strict && n > 2) {
        return Err(MtlError::UnsupportedIllum(n));
    }
    let ka = mtl_rgb(["Ka.r", "Ka.g", "Ka.b"], mtl.ka, space)?;
    let kd = mtl_rgb(["Kd.r", "Kd.g", "Kd.b"], mtl.kd, space)?;
    let ks = mtl_rgb(["Ks.r", "Ks.g", "Ks.b"], mtl.ks, space)?;
    let ke = mtl_rgb(["Ke.r", "Ke.g", "Ke.b"], mtl.ke, space)?;
    let ns = match mtl.ns {
        Some(ns) => finite_non_negative("Ns", ns)?,
        None => DEFAULT_NS,
    };
    let illum = mtl.illum.unwrap_or(if ks != Rgb::BLACK || mtl.ns.is_some() { 2 } else { 1 });
    let d = MtlDropped::NONE;
    let dropped = match illum {
        3 => d.with(F::Reflection).with(F::RayTracing),
        4 => d.with(F::Reflection).with(F::RayTracing).with(F::Glass),
        5 => d.with(F::Reflection).with(F::RayTracing).with(F::Fresnel),
        6 => d.with(F::Reflection).with(F::RayTracing).with(F::Refraction),
        7 => d.with(F::Reflection).with(F::RayTracing).with(F::Fresnel).with(F::Refraction),
        8 => d.with(F::Reflection),
        9 => d.with(F::Reflection).with(F::Glass),
        10 => d.with(F::ShadowMatte),
        _ => d,
    }
    .with_if(F::Dissolve, mtl.dissolve.is_some_and(|d| d < 1.0))
    .with_if(F::OpticalDensity, mtl.optical_density.is_some_and(|n| n != 1.0))
    .with_if(F::Maps, mtl.maps)
    .with_if(F::Pbr, mtl.pbr);
    let black = Rgb::BLACK;
    let (ambient, diffuse, specular, emission, shininess, illum) = match illum {
        0 => (black, black, black, kd + ke, 0.0, 0),
        1 => (ka, kd, black, ke, 0.0, 1),
        _ => (ka, kd, ks, ke, ns, 2), // illum 2, and 3–10 mapped onto it
    };
    if !emission.is_finite() {
        // Kd + Ke overflowed (both near Real::MAX).
        return Err(ParameterError { field: "Ke", value: Real::INFINITY, expected: "Kd + Ke must be finite" }.into());
    }
    // All values were checked above, so these fields need no second validation.
    let material = Material { ambient, diffuse, specular, emission, shininess, lobe: Lobe::BlinnPhong };
    Ok(MtlMapping { material, illum, dropped })
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    const BLOCK: Mtl = Mtl {
        illum: Some(2),
        ka: Some(Rgb::splat(0.25)),
        kd: Some(Rgb::new(0.5, 0.25, 0.0)),
        ks: Some(Rgb::splat(0.75)),
        ns: Some(10.0),
        ..Mtl::EMPTY
    };
    const LIN: MtlColorSpace = MtlColorSpace::Linear;

    #[test]
    fn the_three_models() {
        let m0 =
            Material::from_mtl(&Mtl { illum: Some(0), ke: Some(Rgb::splat(0.125)), ..BLOCK }, LIN).unwrap().material;
        assert_eq!(
            (m0.ambient, m0.diffuse, m0.specular, m0.emission),
            (Rgb::BLACK, Rgb::BLACK, Rgb::BLACK, Rgb::new(0.625, 0.375, 0.125))
        );
        let m1 = Material::from_mtl(&Mtl { illum: Some(1), ..BLOCK }, LIN).unwrap().material;
        assert_eq!(
            (m1.ambient, m1.diffuse, m1.specular, m1.shininess),
            (Rgb::splat(0.25), Rgb::new(0.5, 0.25, 0.0), Rgb::BLACK, 0.0)
        );
        let m2 = Material::from_mtl(&BLOCK, LIN).unwrap();
        assert_eq!(
            (m2.material.specular, m2.material.shininess, m2.material.emission),
            (Rgb::splat(0.75), 10.0, Rgb::BLACK)
        );
        assert!(m2.dropped.is_empty());
    }

    #[test]
    fn missing_illum_is_lit() {
        let lambert = Material::from_mtl(&Mtl { illum: None, ks: Some(Rgb::BLACK), ns: None, ..BLOCK }, LIN).unwrap();
        assert_eq!((lambert.illum, lambert.material.specular), (1, Rgb::BLACK));
        let glossy = Material::from_mtl(&Mtl { illum: None, ns: None, ..BLOCK }, LIN).unwrap();
        assert_eq!((glossy.illum, glossy.material.shininess), (2, DEFAULT_NS));
        let ns_only = Material::from_mtl(&Mtl { illum: None, ks: None, ..BLOCK }, LIN).unwrap();
        assert_eq!((ns_only.illum, ns_only.material.shininess), (2, 10.0));
        // Ke is emission, added to a lit material.
        let lamp =
            Material::from_mtl(&Mtl { kd: Some(Rgb::BLACK), ke: Some(Rgb::splat(5.0)), ..Mtl::EMPTY }, LIN).unwrap();
        assert_eq!((lamp.illum, lamp.material.emission), (1, Rgb::splat(5.0)));
    }

    #[test]
    fn illum_3_to_10_become_2_with_a_report() {
        use MtlFeature as F;
        let want: [(u32, &[MtlFeature]); 8] = [
            (3, &[F::Reflection, F::RayTracing]),
            (4, &[F::Reflection, F::RayTracing, F::Glass]),
            (5, &[F::Reflection, F::RayTracing, F::Fresnel]),
            (6, &[F::Reflection, F::RayTracing, F::Refraction]),
            (7, &[F::Reflection, F::RayTracing, F::Fresnel, F::Refraction]),
            (8, &[F::Reflection]),
            (9, &[F::Reflection, F::Glass]),
            (10, &[F::ShadowMatte]),
        ];
        let two = Material::from_mtl(&BLOCK, LIN).unwrap().material;
        for (illum, features) in want {
            let m = Material::from_mtl(&Mtl { illum: Some(illum), ..BLOCK }, LIN).unwrap();
            assert_eq!((m.illum, m.material), (2, two), "illum {illum}");
            assert!(m.dropped.iter().eq(features.iter().copied()), "illum {illum}: {}", m.dropped);
            assert_eq!(
                Material::from_mtl_strict(&Mtl { illum: Some(illum), ..BLOCK }, LIN),
                Err(MtlError::UnsupportedIllum(illum))
            );
        }
        let extras = Mtl { dissolve: Some(0.5), optical_density: Some(1.5), maps: true, pbr: true, ..BLOCK };
        let m = Material::from_mtl_strict(&extras, LIN).unwrap();
        let all = [MtlFeature::Dissolve, MtlFeature::OpticalDensity, MtlFeature::Maps, MtlFeature::Pbr];
        assert!(m.dropped.iter().eq(all), "{}", m.dropped);
        let opaque = Mtl { dissolve: Some(1.0), optical_density: Some(1.0), ..BLOCK };
        assert!(Material::from_mtl(&opaque, LIN).unwrap().dropped.is_empty());
    }

    #[test]
    fn srgb_decodes_every_colour() {
        let m = Material::from_mtl(&Mtl { ke: Some(Rgb::splat(1.0)), ..BLOCK }, MtlColorSpace::Srgb).unwrap().material;
        // 0.25 → ((0.25 + 0.055)/1.055)^2.4 ≈ 0.0508761; 0.75 → 0.522522; 1 → 1; 0 → 0.
        assert!((m.ambient.r - 0.050_876).abs() < 1e-5, "{m:?}");
        assert!((m.specular.g - 0.522_522).abs() < 1e-5, "{m:?}");
        assert!((m.emission.b - 1.0).abs() < 1e-6 && m.diffuse.b == 0.0, "{m:?}");
    }

    #[test]
    fn errors_name_mtl_fields() {
        let e = Material::from_mtl(&Mtl { kd: Some(Rgb::new(0.0, -0.5, 0.0)), ..BLOCK }, LIN).unwrap_err();
        assert_eq!(
            e,
            MtlError::Invalid(ParameterError { field: "Kd.g", value: -0.5, expected: "must be finite and >= 0" })
        );
        assert_eq!(Material::from_mtl(&Mtl { illum: Some(11), ..BLOCK }, LIN), Err(MtlError::UnknownIllum(11)));
        let e = Material::from_mtl(&Mtl { ke: Some(Rgb::new(0.0, 0.0, Real::NAN)), ..BLOCK }, LIN).unwrap_err();
        assert!(matches!(e, MtlError::Invalid(p) if p.field == "Ke.b"), "{e:?}");
        let huge = Mtl { kd: Some(Rgb::splat(Real::MAX)), ..BLOCK };
        let e = Material::from_mtl(&huge, MtlColorSpace::Srgb).unwrap_err();
        assert!(matches!(e, MtlError::Invalid(p) if p.field == "Kd.r"), "{e:?}");
    }
}
