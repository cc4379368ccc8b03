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
//! same scene), shade both, and compare. [`Lobe`] is shared by both APIs. The other way,
//! [`Rgb::to_f32`], [`Viewer::to_f32`], [`Material::to_f32`] and [`Light::to_f32`] narrow
//! a value of the twin to the f32 API, rounding each number to the nearest f32; the last
//! two re-validate, since a number beyond `f32::MAX` rounds to ∞.
//!
//! **Import it under another name**, as below: `use phong::f64;` would shadow the
//! primitive type's module in that scope, and `f64::consts::PI` or `f64::EPSILON` would
//! then look inside this module and fail to resolve.
//!
//! ```
//! use phong::{f64 as reference, Light, Lighting, Material, Rgb, Viewer};
//! use glam::Vec3;
//! let lights = [Light::directional(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)];
//! let m = Material::builder().ambient(Rgb::splat(0.1)).diffuse(Rgb::splat(0.6)).specular(Rgb::splat(0.4)).shininess(64.0).build()?;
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
pub use crate::mtl_report::{MtlColorSpace, MtlDropped, MtlFeature};
pub use error::{LightError, MaterialError, ParameterError};
pub use light::{Attenuation, Incident, Light, Source, Spot};
pub use lighting::{Lighting, ShadeParts};
pub use material::{Material, MaterialBuilder};
pub use mtl::{Mtl, MtlError, MtlMapping};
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

// Narrowing conversions to the f32 API: each number rounded to the nearest f32 (`as f32`).

impl Rgb {
    /// The colour in the f32 API, each channel rounded to the nearest f32.
    ///
    /// Channels beyond ±`f32::MAX` become ±∞ (an [`Rgb`] may hold any value); NaN stays NaN.
    ///
    /// ```
    /// use phong::f64 as reference;
    /// assert_eq!(reference::Rgb::new(0.5, 0.25, 1.0).to_f32(), phong::Rgb::new(0.5, 0.25, 1.0));
    /// assert_eq!(reference::Rgb::splat(1e300).to_f32().r, f32::INFINITY);
    /// ```
    #[must_use]
    pub fn to_f32(self) -> crate::Rgb {
        #[allow(clippy::cast_possible_truncation, reason = "narrowing to f32 is what this function is for")]
        crate::Rgb::new(self.r as f32, self.g as f32, self.b as f32)
    }
}

impl Viewer {
    /// The viewer in the f32 API, its direction or eye position rounded to f32.
    ///
    /// ```
    /// use phong::{f64 as reference, glam::{DVec3, Vec3}};
    /// let v = reference::Viewer::Local(DVec3::new(0.0, 1.5, 4.0)).to_f32();
    /// assert_eq!(v, phong::Viewer::Local(Vec3::new(0.0, 1.5, 4.0)));
    /// ```
    #[must_use]
    pub fn to_f32(self) -> crate::Viewer {
        match self {
            Viewer::Infinite(d) => crate::Viewer::Infinite(d.as_vec3()),
            Viewer::Local(e) => crate::Viewer::Local(e.as_vec3()),
        }
    }
}

impl Material {
    /// The material in the f32 API: every reflectance and the shininess rounded to f32,
    /// emission and lobe kept, then validated again as [`crate::Material::builder`] does.
    ///
    /// Errors: [`crate::MaterialError`] naming the field when a value rounds to ∞ (it is
    /// above `f32::MAX ≈ 3.4·10³⁸`). A value this twin accepted is otherwise finite and
    /// ≥ 0, and stays so.
    ///
    /// ```
    /// use phong::{f64 as reference, Rgb};
    /// let m = reference::Material::default().with_emission(reference::Rgb::splat(0.5))?;
    /// let narrow = m.to_f32()?;
    /// assert_eq!(narrow.emission(), Rgb::splat(0.5));
    /// assert_eq!(narrow.shininess(), 30.0);
    /// let huge = reference::Material::builder().shininess(1e300).build()?;
    /// assert_eq!(huge.to_f32().unwrap_err().field(), "shininess");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn to_f32(&self) -> Result<crate::Material, crate::MaterialError> {
        crate::Material::builder()
            .ambient(self.ambient.to_f32())
            .diffuse(self.diffuse.to_f32())
            .specular(self.specular.to_f32())
            .emission(self.emission.to_f32())
            .shininess(narrow(self.shininess))
            .lobe(self.lobe)
            .build()
    }
}

impl Light {
    /// The light in the f32 API, rebuilt through the f32 constructors from its values
    /// rounded to f32: [`crate::Light::directional`] or [`crate::Light::point`],
    /// [`with_attenuation`](crate::Light::with_attenuation) and
    /// [`with_spot`](crate::Light::with_spot), so directions are normalised again in f32
    /// and every value is validated again.
    ///
    /// Errors: [`crate::LightError`] when an attenuation coefficient or the spot's
    /// exponent rounds to ∞ (is above `f32::MAX`).
    ///
    /// ```
    /// use phong::{f64 as reference, glam::{DVec3, Vec3}, Rgb, Source};
    /// let l = reference::Light::point(DVec3::new(0.0, 2.0, 0.0), reference::Rgb::WHITE)
    ///     .with_attenuation(1.0, 0.5, 0.25)?;
    /// let narrow = l.to_f32()?;
    /// assert_eq!(narrow.source(), Source::Point { position: Vec3::new(0.0, 2.0, 0.0) });
    /// assert_eq!(narrow.attenuation().linear, 0.5);
    /// assert_eq!(narrow.color(), Rgb::WHITE);
    /// let lamp = l.with_ambient(reference::Rgb::splat(0.25)).to_f32()?; // all three colours narrow
    /// assert_eq!((lamp.ambient(), lamp.specular()), (Rgb::splat(0.25), Rgb::WHITE));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn to_f32(&self) -> Result<crate::Light, crate::LightError> {
        let light = match self.source {
            Source::Directional { to_light } => crate::Light::directional(to_light.as_vec3(), crate::Rgb::BLACK),
            Source::Point { position } => crate::Light::point(position.as_vec3(), crate::Rgb::BLACK),
        };
        let light = light
            .with_ambient(self.ambient.to_f32())
            .with_diffuse(self.diffuse.to_f32())
            .with_specular(self.specular.to_f32());
        let a = self.attenuation;
        let light = light.with_attenuation(narrow(a.constant), narrow(a.linear), narrow(a.quadratic))?;
        match self.spot {
            Some(s) => light.with_spot(s.direction.as_vec3(), narrow(s.cutoff), narrow(s.exponent)),
            None => Ok(light),
        }
    }
}

/// `x` rounded to the nearest f32 (±∞ beyond ±`f32::MAX`).
#[allow(clippy::cast_possible_truncation, reason = "narrowing to f32 is what this function is for")]
fn narrow(x: f64) -> f32 {
    x as f32
}
