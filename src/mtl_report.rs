//! What the MTL mapping needs besides numbers, shared by the f32 API and its f64 twin:
//! the colour space of the file's colours, and the report of the features it dropped.

use core::fmt;

/// How an MTL file's colours (`Ka`, `Kd`, `Ks`, `Ke`) are encoded: an explicit argument of
/// [`Material::from_mtl`](crate::Material::from_mtl), because loaders disagree.
///
/// The MTL specification gives no colour space. Renderers that shade in linear light and
/// take the numbers as they stand (tinyobjloader's and tobj's users, most offline
/// renderers, the Cornell box files) mean [`Linear`](MtlColorSpace::Linear). three.js's
/// `MTLLoader` reads `Kd`, `Ks` and `Ke` as sRGB-encoded and decodes them into its linear
/// working space, which is [`Srgb`](MtlColorSpace::Srgb) (values picked in a colour
/// picker are sRGB, too). The same file renders differently under the two: 0.5 means 50 %
/// of the light linearly, but 21 % once decoded as sRGB.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MtlColorSpace {
    /// The numbers are linear reflectances, used as they stand.
    Linear,
    /// The numbers are sRGB-encoded (IEC 61966-2-1): each channel is decoded,
    /// `c ≤ 0.04045 ? c/12.92 : ((c + 0.055)/1.055)^2.4`, the curve extended above 1.
    Srgb,
}

/// A feature of an MTL material that this lighting model cannot express, dropped by the
/// mapping and reported in [`MtlDropped`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MtlFeature {
    /// Reflection of the scene (`illum` 3–9): ray-traced or from a reflection map.
    Reflection,
    /// Ray tracing requested (`illum` 3–7).
    RayTracing,
    /// Fresnel-weighted reflection (`illum` 5 and 7).
    Fresnel,
    /// Glass-like transparency of `illum` 4 and 9 (the highlight stays, the body is
    /// see-through).
    Glass,
    /// Refraction through the surface (`illum` 6 and 7).
    Refraction,
    /// Shadows cast onto invisible surfaces (`illum` 10).
    ShadowMatte,
    /// Partial opacity: `d` below 1 (or `Tr` above 0).
    Dissolve,
    /// An index of refraction `Ni` other than 1.
    OpticalDensity,
    /// Texture maps (`map_Kd`, `map_Ks`, `map_bump`, `refl`, ...).
    Maps,
    /// Physically based extensions (`Pr`, `Pm`, `Ps`, `Pc`, `Pcr`, `aniso`, `anisor`,
    /// `norm`, their maps).
    Pbr,
}

impl MtlFeature {
    /// Every feature, in the order [`MtlDropped::iter`] lists them.
    pub const ALL: [MtlFeature; 10] = [
        MtlFeature::Reflection,
        MtlFeature::RayTracing,
        MtlFeature::Fresnel,
        MtlFeature::Glass,
        MtlFeature::Refraction,
        MtlFeature::ShadowMatte,
        MtlFeature::Dissolve,
        MtlFeature::OpticalDensity,
        MtlFeature::Maps,
        MtlFeature::Pbr,
    ];

    /// A short name for logs, naming the MTL statement where there is one.
    ///
    /// ```
    /// assert_eq!(phong::MtlFeature::Dissolve.name(), "transparency (d/Tr)");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            MtlFeature::Reflection => "reflection",
            MtlFeature::RayTracing => "ray tracing",
            MtlFeature::Fresnel => "Fresnel reflection",
            MtlFeature::Glass => "glass transparency",
            MtlFeature::Refraction => "refraction",
            MtlFeature::ShadowMatte => "shadow matte",
            MtlFeature::Dissolve => "transparency (d/Tr)",
            MtlFeature::OpticalDensity => "index of refraction (Ni)",
            MtlFeature::Maps => "texture maps",
            MtlFeature::Pbr => "PBR extensions",
        }
    }

    fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// The set of [`MtlFeature`]s a mapping dropped: empty when the material is expressed
/// exactly. Log it with [`Display`](fmt::Display) (`"reflection, ray tracing"`, or
/// `"nothing"`).
///
/// ```
/// use phong::{MtlDropped, MtlFeature};
/// let d = MtlDropped::NONE.with(MtlFeature::Maps).with(MtlFeature::Dissolve);
/// assert!(d.contains(MtlFeature::Maps) && !d.contains(MtlFeature::Pbr));
/// assert_eq!(d.to_string(), "transparency (d/Tr), texture maps");
/// assert_eq!(MtlDropped::NONE.to_string(), "nothing");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MtlDropped(u16);

impl MtlDropped {
    /// Nothing dropped.
    pub const NONE: MtlDropped = MtlDropped(0);

    /// The same set with `feature` added.
    #[must_use]
    pub fn with(self, feature: MtlFeature) -> MtlDropped {
        MtlDropped(self.0 | feature.bit())
    }

    /// The same set with `feature` added if `on`.
    #[must_use]
    pub(crate) fn with_if(self, feature: MtlFeature, on: bool) -> MtlDropped {
        if on { self.with(feature) } else { self }
    }

    /// Whether `feature` was dropped.
    #[must_use]
    pub fn contains(self, feature: MtlFeature) -> bool {
        self.0 & feature.bit() != 0
    }

    /// Whether nothing was dropped.
    #[must_use]
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The dropped features, in [`MtlFeature::ALL`]'s order.
    pub fn iter(self) -> impl Iterator<Item = MtlFeature> {
        MtlFeature::ALL.into_iter().filter(move |f| self.contains(*f))
    }
}

impl fmt::Display for MtlDropped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_empty() {
            return f.write_str("nothing");
        }
        for (i, feature) in self.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(feature.name())?;
        }
        Ok(())
    }
}
