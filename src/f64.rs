//! The f64 twin of the scalar API: the numerical reference.
//!
//! Every item of the crate root's shading API exists here with `f64` scalars and
//! [`glam::DVec3`] vectors: [`Rgb`], [`Light`], [`Material`], [`Lighting`],
//! [`reflection`], ... It is not a hand-written copy: `src/f64.rs` compiles the very same
//! source files as the f32 API, with `Real = f64` and `Vec3 = DVec3`, so the two can only
//! differ by rounding. The examples in the item docs are written for the f32 API; they
//! read the same here with `f64` and `DVec3`.
//!
//! Use it to check f32 results: widen the f32 scene with the `From` conversions below
//! (which copy the stored, already-normalised f32 values exactly, so both evaluate the
//! same scene), shade both, and compare. [`Lobe`] is shared by both APIs.
//!
//! ```
//! use phong::{f64 as reference, Light, Lighting, Material, Rgb, Viewer};
//! use glam::Vec3;
//! let lights = [Light::directional(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)];
//! let m = Material::new(Rgb::splat(0.1), Rgb::splat(0.6), Rgb::splat(0.4), 64.0)?;
//! let n = Vec3::new(0.2, 0.3, 0.9).normalize();
//! let c = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, n);
//!
//! let lights64 = [reference::Light::from(lights[0])];
//! let scene64 = reference::Lighting::new(reference::Rgb::splat(0.2), &lights64, Viewer::OPENGL_DEFAULT.into());
//! let c64 = scene64.shade(&m.into(), glam::DVec3::ZERO, n.as_dvec3());
//! assert!((f64::from(c.g) - c64.g).abs() < 1e-6);
//! # Ok::<(), phong::MaterialError>(())
//! ```

#[path = "real64.rs"]
mod real;

#[path = "brdf/mod.rs"]
pub mod brdf;
#[path = "direction.rs"]
mod direction;
#[path = "error.rs"]
mod error;
#[path = "light.rs"]
mod light;
#[path = "lighting.rs"]
mod lighting;
#[path = "material.rs"]
mod material;
#[path = "mtl.rs"]
mod mtl;
#[path = "reflection/mod.rs"]
pub mod reflection;
#[path = "rgb.rs"]
mod rgb;
#[cfg(feature = "serde")]
#[path = "serde_forms.rs"]
mod serde_forms;
#[path = "viewer.rs"]
mod viewer;

pub use crate::lobe::Lobe;
pub use error::{LightError, MaterialError, ParameterError};
pub use light::{Attenuation, Incident, Light, Source, Spot};
pub use lighting::{Lighting, ShadeParts};
pub use material::Material;
pub use mtl::{Mtl, MtlError};
pub use rgb::Rgb;
pub use viewer::Viewer;

// Widening conversions from the f32 API: exact, field by field.

impl From<crate::Rgb> for Rgb {
    /// Widens each channel exactly.
    fn from(c: crate::Rgb) -> Rgb {
        Rgb::new(c.r.into(), c.g.into(), c.b.into())
    }
}

impl From<crate::Source> for Source {
    /// Widens the stored direction or position exactly.
    fn from(s: crate::Source) -> Source {
        match s {
            crate::Source::Directional { to_light } => Source::Directional { to_light: to_light.as_dvec3() },
            crate::Source::Point { position } => Source::Point { position: position.as_dvec3() },
        }
    }
}

impl From<crate::Attenuation> for Attenuation {
    /// Widens the three coefficients exactly.
    fn from(a: crate::Attenuation) -> Attenuation {
        Attenuation { constant: a.constant.into(), linear: a.linear.into(), quadratic: a.quadratic.into() }
    }
}

impl From<crate::Spot> for Spot {
    /// Widens the stored cone exactly, including the f32 `cos(cutoff)`.
    fn from(s: crate::Spot) -> Spot {
        Spot {
            direction: s.direction.as_dvec3(),
            cutoff: s.cutoff.into(),
            cos_cutoff: s.cos_cutoff.into(),
            exponent: s.exponent.into(),
        }
    }
}

impl From<crate::Light> for Light {
    /// Widens the light exactly (directions already normalised in f32 are kept as stored).
    fn from(l: crate::Light) -> Light {
        Light {
            source: l.source.into(),
            ambient: l.ambient.into(),
            diffuse: l.diffuse.into(),
            specular: l.specular.into(),
            attenuation: l.attenuation.into(),
            spot: l.spot.map(Spot::from),
        }
    }
}

impl From<crate::Material> for Material {
    /// Widens every reflectance and the shininess exactly.
    fn from(m: crate::Material) -> Material {
        Material {
            ambient: m.ambient.into(),
            diffuse: m.diffuse.into(),
            specular: m.specular.into(),
            emission: m.emission.into(),
            shininess: m.shininess.into(),
            lobe: m.lobe,
        }
    }
}

impl From<crate::Viewer> for Viewer {
    /// Widens the direction or eye position exactly.
    fn from(v: crate::Viewer) -> Viewer {
        match v {
            crate::Viewer::Infinite(d) => Viewer::Infinite(d.as_dvec3()),
            crate::Viewer::Local(e) => Viewer::Local(e.as_dvec3()),
        }
    }
}
