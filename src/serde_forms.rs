//! The `serde` forms of the validated types (feature `serde`): what [`Material`], [`Light`]
//! and [`Spot`] look like when serialised, and the validation on the way back in.
//!
//! The plain value types ([`Rgb`], [`Lobe`](crate::Lobe), [`Source`],
//! [`Attenuation`](super::Attenuation), [`Viewer`](super::Viewer)) derive `Serialize` and
//! `Deserialize` field by field. The three types below keep invariants that a constructor
//! establishes (reflectances finite and ≥ 0, unit directions, `cos(cutoff)` cached), so
//! they serialise through a plain "form" and deserialise by running the same constructors:
//! a file cannot smuggle in a negative shininess or a spot cone wider than π/2. The error
//! is the constructors' [`ParameterError`], reported by the deserialiser as a custom error
//! (`"invalid shininess = -1: must be finite and >= 0"`).
//!
//! Round trips are exact: a serialised direction is already unit length, and is kept as
//! stored when it is unit to within 4 ulps (normalising it again could move it by one
//! ulp); any other direction is normalised, as the constructors do. In `phong::f64` a
//! direction that is an f32 value widened (a light converted from the f32 API keeps its
//! f32 unit direction) is kept when it is unit to within 4 f32 ulps. A spot's cached
//! `cos(cutoff)` is not serialised but recomputed, so a spot widened from f32 comes back
//! with the f64 cosine of its (exact) cutoff in place of the widened f32 cosine.

use super::direction::unit_or_zero;
use super::error::ParameterError;
use super::light::{Attenuation, Light, Source, Spot};
use super::material::Material;
use super::real::{Real, Vec3};
use super::rgb::Rgb;
use crate::lobe::Lobe;
use serde::{Deserialize, Serialize};

/// `v` if it is unit length to within 4 ulps of 1 (as every stored direction is), else
/// `v / ‖v‖` (or zero), as the constructors do. In f64, an f32 direction widened exactly
/// (`From<phong::Light>`) is unit only to f32's 4 ulps, and is kept too.
fn unit_as_stored(v: Vec3) -> Vec3 {
    // |‖v‖² − 1| ≤ 4ε: normalising again would change v by at most an ulp; keep it exact.
    let off = (v.length_squared() - 1.0).abs();
    if off <= 4.0 * Real::EPSILON || (off <= 4.0 * Real::from(f32::EPSILON) && is_f32(v)) { v } else { unit_or_zero(v) }
}

/// Whether every component of `v` is an f32 value (always, in the f32 instantiation).
#[allow(clippy::unnecessary_cast, reason = "an identity in the f32 instantiation, a narrowing test in the f64 one")]
fn is_f32(v: Vec3) -> bool {
    v.to_array().iter().all(|&c| Real::from(c as f32) == c)
}

/// The serialised form of a [`Material`]: its six properties, by name.
///
/// `emission` (default black) and `lobe` (default Blinn-Phong) may be left out.
#[derive(Serialize, Deserialize)]
#[serde(rename = "Material", deny_unknown_fields)]
pub(crate) struct MaterialForm {
    ambient: Rgb,
    diffuse: Rgb,
    specular: Rgb,
    #[serde(default)]
    emission: Rgb,
    shininess: Real,
    #[serde(default)]
    lobe: Lobe,
}

impl From<Material> for MaterialForm {
    fn from(m: Material) -> MaterialForm {
        MaterialForm {
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            emission: m.emission,
            shininess: m.shininess,
            lobe: m.lobe,
        }
    }
}

impl TryFrom<MaterialForm> for Material {
    type Error = ParameterError;
    /// [`Material::builder`], then [`Material::with_emission`] and [`Material::with_lobe`].
    fn try_from(f: MaterialForm) -> Result<Material, ParameterError> {
        Ok(Material::builder()
            .ambient(f.ambient)
            .diffuse(f.diffuse)
            .specular(f.specular)
            .shininess(f.shininess)
            .build()?
            .with_emission(f.emission)?
            .with_lobe(f.lobe))
    }
}

/// The serialised form of a [`Spot`]: axis, cutoff (radians) and exponent; the cached
/// cosine is recomputed.
#[derive(Serialize, Deserialize)]
#[serde(rename = "Spot", deny_unknown_fields)]
pub(crate) struct SpotForm {
    direction: Vec3,
    cutoff: Real,
    exponent: Real,
}

impl From<Spot> for SpotForm {
    fn from(s: Spot) -> SpotForm {
        SpotForm { direction: s.direction, cutoff: s.cutoff, exponent: s.exponent }
    }
}

impl TryFrom<SpotForm> for Spot {
    type Error = ParameterError;
    /// The checks of [`Light::with_spot`], which builds the cone.
    fn try_from(f: SpotForm) -> Result<Spot, ParameterError> {
        let carrier = Light::directional(Vec3::ZERO, Rgb::BLACK).with_spot(Vec3::ZERO, f.cutoff, f.exponent)?;
        let Some(spot) = carrier.spot else { unreachable!("with_spot always sets the cone") };
        Ok(Spot { direction: unit_as_stored(f.direction), ..spot })
    }
}

/// The serialised form of a [`Light`]. `attenuation` (default none) and `spot` (default
/// none) may be left out.
///
/// Colours: a one-colour light (ambient black, diffuse = specular) is written as
/// `color`; any other as `ambient`, `diffuse` and `specular`. On reading, `diffuse` and
/// `specular` default to `color`, and `ambient` to black, so `{"color": c}` is the
/// one-colour light and `{"color": c, "ambient": a}` adds an ambient colour; a light
/// without `color` needs both `diffuse` and `specular` (error field `"color"`).
#[derive(Serialize, Deserialize)]
#[serde(rename = "Light", deny_unknown_fields)]
pub(crate) struct LightForm {
    source: Source,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    color: Option<Rgb>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ambient: Option<Rgb>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    diffuse: Option<Rgb>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    specular: Option<Rgb>,
    #[serde(default)]
    attenuation: Attenuation,
    #[serde(default)]
    spot: Option<Spot>,
}

impl From<Light> for LightForm {
    fn from(l: Light) -> LightForm {
        let one_colour = l.ambient == Rgb::BLACK && l.diffuse == l.specular;
        let (color, ambient, diffuse, specular) = if one_colour {
            (Some(l.diffuse), None, None, None)
        } else {
            (None, Some(l.ambient), Some(l.diffuse), Some(l.specular))
        };
        LightForm { source: l.source, color, ambient, diffuse, specular, attenuation: l.attenuation, spot: l.spot }
    }
}

impl TryFrom<LightForm> for Light {
    type Error = ParameterError;
    /// [`Light::directional`] or [`Light::point`], then the checks of
    /// [`Light::with_attenuation`]; the spot was checked when it was read.
    fn try_from(f: LightForm) -> Result<Light, ParameterError> {
        let (Some(diffuse), Some(specular)) = (f.diffuse.or(f.color), f.specular.or(f.color)) else {
            return Err(ParameterError {
                field: "color",
                value: Real::NAN,
                expected: "a light needs `color`, or both `diffuse` and `specular`",
            });
        };
        let light = match f.source {
            Source::Directional { to_light } => Light {
                source: Source::Directional { to_light: unit_as_stored(to_light) },
                ..Light::directional(Vec3::ZERO, diffuse)
            },
            Source::Point { position } => Light::point(position, diffuse),
        };
        let light = light.with_specular(specular).with_ambient(f.ambient.unwrap_or(Rgb::BLACK));
        let a = f.attenuation;
        Ok(Light { spot: f.spot, ..light.with_attenuation(a.constant, a.linear, a.quadratic)? })
    }
}
