//! The `tobj` feature: an MTL material as read by [`tobj`] to [`Mtl`] and [`Material`].

use crate::{Material, Mtl, MtlColorSpace, MtlError, MtlMapping, Rgb};

/// Statements tobj keeps as unknown parameters that this crate reports as PBR extensions.
const PBR_KEYS: [&str; 9] = ["Pr", "Pm", "Ps", "Pc", "Pcr", "aniso", "anisor", "norm", "Pl"];

impl Mtl {
    /// The statements of a material read by `tobj` (feature `tobj`).
    ///
    /// tobj's fields map one to one (`illumination_model` → `illum`, `ambient` → `ka`,
    /// `diffuse` → `kd`, `specular` → `ks`, `emissive` → `ke`, `shininess` → `ns`,
    /// `dissolve` → `dissolve`, `optical_density` → `optical_density`). From its unknown
    /// parameters: `Tr t` gives `dissolve = 1 − t` when there is no `d`; any `map_*`,
    /// `refl`, `bump`, `disp` or `decal` statement, or a tobj texture field, sets `maps`;
    /// PBR statements (`Pr`, `Pm`, `Ps`, `Pc`, `Pcr`, `aniso`, `anisor`, `norm`, `Pl`,
    /// `map_P*`) set `pbr`. A `Tr` that is not a number is ignored.
    ///
    /// ```
    /// let mut t = tobj::Material::default();
    /// t.diffuse = Some([0.5, 0.5, 0.5]);
    /// t.unknown_param.insert("Tr".into(), "0.25".into());
    /// let mtl = phong::Mtl::from_tobj(&t);
    /// assert_eq!((mtl.illum, mtl.dissolve), (None, Some(0.75)));
    /// ```
    #[must_use]
    pub fn from_tobj(m: &tobj::Material) -> Mtl {
        let rgb = |c: Option<[f32; 3]>| c.map(Rgb::from);
        let unknown = |key: &str| m.unknown_param.contains_key(key);
        let tr = m.unknown_param.get("Tr").and_then(|t| t.trim().parse::<f32>().ok());
        let textures = [
            &m.ambient_texture,
            &m.diffuse_texture,
            &m.specular_texture,
            &m.normal_texture,
            &m.shininess_texture,
            &m.dissolve_texture,
        ];
        let map_key = |k: &str| {
            (k.starts_with("map_") && !k.starts_with("map_P")) || ["refl", "bump", "disp", "decal"].contains(&k)
        };
        Mtl {
            illum: m.illumination_model.map(u32::from),
            ka: rgb(m.ambient),
            kd: rgb(m.diffuse),
            ks: rgb(m.specular),
            ke: rgb(m.emissive),
            ns: m.shininess,
            dissolve: m.dissolve.or(tr.map(|t| 1.0 - t)),
            optical_density: m.optical_density,
            maps: textures.iter().any(|t| t.is_some()) || m.unknown_param.keys().any(|k| map_key(k)),
            pbr: PBR_KEYS.iter().any(|k| unknown(k)) || m.unknown_param.keys().any(|k| k.starts_with("map_P")),
        }
    }
}

impl Material {
    /// [`Material::from_mtl`] of [`Mtl::from_tobj`]: a material read by `tobj`, mapped in
    /// one call, with the model used and the dropped features (feature `tobj`).
    ///
    /// ```
    /// use phong::{Material, MtlColorSpace, Rgb};
    /// // A Cornell box wall: no illum line, Ks 0 0 0 → lit, Lambert only.
    /// let mut t = tobj::Material::default();
    /// (t.ambient, t.diffuse, t.specular) = (Some([0.0; 3]), Some([1.0, 0.0, 0.0]), Some([0.0; 3]));
    /// let m = Material::from_tobj(&t, MtlColorSpace::Linear)?;
    /// assert_eq!((m.illum, m.material.diffuse(), m.dropped.is_empty()), (1, Rgb::new(1.0, 0.0, 0.0), true));
    /// # Ok::<(), phong::MtlError>(())
    /// ```
    pub fn from_tobj(m: &tobj::Material, space: MtlColorSpace) -> Result<MtlMapping, MtlError> {
        Material::from_mtl(&Mtl::from_tobj(m), space)
    }
}
