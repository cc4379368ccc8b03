//! A GPU-friendly, `#[repr(C)]` layout of [`Light`]: 96 bytes that read the same as the
//! WGSL struct `GpuLight` of [`wgsl::MODEL`](crate::wgsl::MODEL) and as a GLSL/HLSL struct
//! under std140 and std430 rules.

use crate::{Light, Source};

/// [`Light`] laid out for a shader: six 16-byte rows, each a 3-vector followed by one
/// 4-byte scalar in the slot a `vec3` leaves free.
///
/// | bytes | field | WGSL |
/// |---|---|---|
/// | 0–11, 12–15 | `position`, `kind` | `position: vec3<f32>, kind: u32,` |
/// | 16–27, 28–31 | `spot_direction`, `spot_cos_cutoff` | `spot_direction: vec3<f32>, spot_cos_cutoff: f32,` |
/// | 32–43, 44–47 | `attenuation`, `spot_exponent` | `attenuation: vec3<f32>, spot_exponent: f32,` |
/// | 48–59, 60–63 | `ambient`, `spot` | `ambient: vec3<f32>, spot: u32,` |
/// | 64–75, 76–79 | `diffuse`, `_pad0` | `diffuse: vec3<f32>, _pad0: f32,` |
/// | 80–91, 92–95 | `specular`, `_pad1` | `specular: vec3<f32>, _pad1: f32,` |
///
/// The rules are those of [`GpuMaterial`](crate::GpuMaterial): a `vec3` is 16-byte aligned
/// and 12 bytes long in std140, std430 and WGSL's uniform and storage layouts, so a scalar
/// after it fills bytes 12–15 of its row; the struct is 96 bytes, 16-byte aligned in the
/// shader, so an array of lights has a 96-byte stride. Every byte belongs to a field, which
/// makes it `bytemuck::Pod` with the `bytemuck` feature.
///
/// The colours are OpenGL 2.1's three per-light colours (§2.14.1 of the specification):
/// `ambient` is added as `f·Ia ⊙ ka` wherever the light reaches (lit side or not), `diffuse`
/// and `specular` scale the two terms. `From<Light>` copies [`Light::ambient`],
/// [`Light::diffuse`] and [`Light::specular`]; a one-colour light has `ambient` = black and
/// `diffuse` = `specular`, for which the WGSL `phong_shade` computes exactly what
/// [`Lighting::shade`](crate::Lighting::shade) does, in the same order of operations.
///
/// Directions are stored normalised, as [`Light`] holds them; `spot_cos_cutoff` is the
/// cosine the CPU compares with, so GPU and CPU test the cone edge against the same number.
/// Without a cone, `spot` is 0 and the spot fields are 0. Colours are linear RGB. Shaders
/// work in f32, so there is no f64 twin.
///
/// ```
/// use phong::{GpuLight, Light, Rgb};
/// use glam::Vec3;
/// let lamp = Light::point(Vec3::new(0.0, 4.0, 0.0), Rgb::new(1.0, 0.5, 0.25))
///     .with_attenuation(1.0, 0.0, 0.25)?
///     .with_spot(Vec3::new(0.0, -2.0, 0.0), 0.0, 4.0)?;
/// let gpu = GpuLight::from(lamp);
/// assert_eq!(core::mem::size_of::<GpuLight>(), 96);
/// assert_eq!((gpu.kind, gpu.position, gpu.attenuation), (GpuLight::POINT, [0.0, 4.0, 0.0], [1.0, 0.0, 0.25]));
/// // The axis is normalised; cos(0) = 1; one colour becomes diffuse and specular.
/// assert_eq!((gpu.spot, gpu.spot_direction, gpu.spot_cos_cutoff), (1, [0.0, -1.0, 0.0], 1.0));
/// assert_eq!((gpu.ambient, gpu.diffuse, gpu.specular), ([0.0; 3], [1.0, 0.5, 0.25], [1.0, 0.5, 0.25]));
/// # Ok::<(), phong::LightError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
#[repr(C)]
pub struct GpuLight {
    /// A point light's position, or a directional light's unit direction toward the
    /// light (bytes 0–11).
    pub position: [f32; 3],
    /// [`GpuLight::DIRECTIONAL`] or [`GpuLight::POINT`] (bytes 12–15).
    pub kind: u32,
    /// The unit spot axis `D`, from the light outward; zero without a cone (bytes 16–27).
    pub spot_direction: [f32; 3],
    /// `cos(cutoff)` of the cone, in [0, 1]; 0 without a cone (bytes 28–31).
    pub spot_cos_cutoff: f32,
    /// `(kc, kl, kq)`: attenuation `1 / (kc + kl·d + kq·d²)`; ignored by directional
    /// lights (bytes 32–43).
    pub attenuation: [f32; 3],
    /// The spot exponent `e` ≥ 0; 0 without a cone (bytes 44–47).
    pub spot_exponent: f32,
    /// The light's ambient colour `Iaᵢ`, linear RGB (bytes 48–59).
    pub ambient: [f32; 3],
    /// 1 with a spot cone, 0 without (bytes 60–63).
    pub spot: u32,
    /// The light's diffuse colour `Idᵢ`, linear RGB (bytes 64–75).
    pub diffuse: [f32; 3],
    /// Padding, 0 (bytes 76–79).
    pub _pad0: f32,
    /// The light's specular colour `Isᵢ`, linear RGB (bytes 80–91).
    pub specular: [f32; 3],
    /// Padding, 0 (bytes 92–95).
    pub _pad1: f32,
}

impl GpuLight {
    /// The `kind` of a light at infinity.
    pub const DIRECTIONAL: u32 = 0;
    /// The `kind` of a light at a point.
    pub const POINT: u32 = 1;
}

impl From<Light> for GpuLight {
    /// Copies every field exactly (directions as the light holds them, normalised);
    /// the three colours are the light's own (for a one-colour light: ambient black,
    /// diffuse = specular = its colour).
    ///
    /// ```
    /// use phong::{GpuLight, Light, Rgb};
    /// let sun = GpuLight::from(Light::directional(glam::Vec3::new(0.0, 0.0, 3.0), Rgb::WHITE));
    /// assert_eq!((sun.kind, sun.position, sun.spot), (GpuLight::DIRECTIONAL, [0.0, 0.0, 1.0], 0));
    /// assert_eq!(sun.attenuation, [1.0, 0.0, 0.0]); // OpenGL's default, unused
    /// ```
    fn from(light: Light) -> GpuLight {
        let (position, kind) = match light.source() {
            Source::Directional { to_light } => (to_light, GpuLight::DIRECTIONAL),
            Source::Point { position } => (position, GpuLight::POINT),
        };
        let a = light.attenuation();
        let (spot, spot_direction, spot_cos_cutoff, spot_exponent) = match light.spot() {
            Some(s) => (1, s.direction().to_array(), s.cos_cutoff, s.exponent()),
            None => (0, [0.0; 3], 0.0, 0.0),
        };
        GpuLight {
            position: position.to_array(),
            kind,
            spot_direction,
            spot_cos_cutoff,
            attenuation: [a.constant, a.linear, a.quadratic],
            spot_exponent,
            ambient: light.ambient().into(),
            spot,
            diffuse: light.diffuse().into(),
            _pad0: 0.0,
            specular: light.specular().into(),
            _pad1: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rgb;
    use core::mem::{align_of, offset_of, size_of};
    use glam::Vec3;

    #[test]
    fn layout_is_six_rows_of_sixteen_bytes() {
        assert_eq!((size_of::<GpuLight>(), align_of::<GpuLight>()), (96, 4));
        let offsets = [
            offset_of!(GpuLight, position),
            offset_of!(GpuLight, kind),
            offset_of!(GpuLight, spot_direction),
            offset_of!(GpuLight, spot_cos_cutoff),
            offset_of!(GpuLight, attenuation),
            offset_of!(GpuLight, spot_exponent),
            offset_of!(GpuLight, ambient),
            offset_of!(GpuLight, spot),
            offset_of!(GpuLight, diffuse),
            offset_of!(GpuLight, _pad0),
            offset_of!(GpuLight, specular),
            offset_of!(GpuLight, _pad1),
        ];
        assert_eq!(offsets, [0, 12, 16, 28, 32, 44, 48, 60, 64, 76, 80, 92]);
    }

    #[test]
    fn copies_a_spot_point_light() {
        let l = Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::new(0.5, 0.25, 2.0))
            .with_attenuation(0.5, 0.25, 0.125)
            .unwrap()
            .with_spot(Vec3::new(0.0, 0.0, -4.0), core::f32::consts::FRAC_PI_3, 8.0)
            .unwrap();
        let g = GpuLight::from(l);
        assert_eq!((g.position, g.kind), ([1.0, 2.0, 3.0], GpuLight::POINT));
        assert_eq!((g.spot, g.spot_direction, g.spot_exponent), (1, [0.0, 0.0, -1.0], 8.0));
        // The CPU's own cosine, bit for bit (cos(π/3) = 0.5 up to rounding).
        assert_eq!(g.spot_cos_cutoff, l.spot().unwrap().cos_cutoff);
        assert!((g.spot_cos_cutoff - 0.5).abs() < 1e-6);
        assert_eq!(g.attenuation, [0.5, 0.25, 0.125]);
        assert_eq!((g.ambient, g.diffuse, g.specular), ([0.0; 3], [0.5, 0.25, 2.0], [0.5, 0.25, 2.0]));
        assert_eq!((g._pad0, g._pad1), (0.0, 0.0));
    }

    #[test]
    fn a_directional_light_stores_its_unit_direction() {
        let g = GpuLight::from(Light::directional(Vec3::new(0.0, -3.0, 4.0), Rgb::WHITE));
        assert_eq!((g.position, g.kind, g.spot), ([0.0, -0.6, 0.8], GpuLight::DIRECTIONAL, 0));
        assert_eq!((g.spot_direction, g.spot_cos_cutoff, g.spot_exponent), ([0.0; 3], 0.0, 0.0));
    }

    #[cfg(feature = "bytemuck")]
    #[test]
    fn bytes_are_the_fields_in_order() {
        let g = GpuLight::from(Light::point(Vec3::new(7.0, 0.0, 0.0), Rgb::splat(0.75)));
        let bytes = bytemuck::bytes_of(&g);
        assert_eq!(bytes.len(), 96);
        assert_eq!(&bytes[0..4], &7.0f32.to_ne_bytes()); // position.x
        assert_eq!(&bytes[12..16], &1u32.to_ne_bytes()); // kind = point
        assert_eq!(&bytes[32..36], &1.0f32.to_ne_bytes()); // kc
        assert_eq!(&bytes[64..68], &0.75f32.to_ne_bytes()); // diffuse.r
        assert_eq!(&bytes[80..84], &0.75f32.to_ne_bytes()); // specular.r
    }
}
