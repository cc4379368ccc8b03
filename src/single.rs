//! The f32 instantiation of the precision-generic sources, re-exported at the crate root.
//!
//! `phong::f64` (in `f64.rs`) compiles the very same files with `f64` and `DVec3`.

#[path = "real.rs"]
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
