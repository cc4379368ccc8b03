//! A GPU-friendly, `#[repr(C)]` layout of [`Material`]: 64 bytes that read the same as a
//! GLSL/WGSL/HLSL struct under std140 and std430 rules, for uniform or storage buffers.

use crate::{Lobe, Material, Rgb};

/// [`Material`] laid out for a shader: four 16-byte rows, each an RGB colour followed by
/// one 4-byte scalar in the slot a `vec3` leaves free.
///
/// | bytes | field | GLSL (std140 / std430) | WGSL |
/// |---|---|---|---|
/// | 0–11, 12–15 | `ambient`, `shininess` | `vec3 ambient; float shininess;` | `ambient: vec3<f32>, shininess: f32,` |
/// | 16–27, 28–31 | `diffuse`, `lobe` | `vec3 diffuse; uint lobe;` | `diffuse: vec3<f32>, lobe: u32,` |
/// | 32–43, 44–47 | `specular`, `_pad0` | `vec3 specular; float _pad0;` | `specular: vec3<f32>, _pad0: f32,` |
/// | 48–59, 60–63 | `emission`, `_pad1` | `vec3 emission; float _pad1;` | `emission: vec3<f32>, _pad1: f32,` |
///
/// A `vec3` is 16-byte aligned and 12 bytes long in both std140 and std430 (and in WGSL's
/// uniform and storage layouts), so a scalar right after it packs into bytes 12–15 of
/// its row; the struct is 64 bytes and 16-byte aligned in the shader, so an array of them
/// has a 64-byte stride under both rules. There is no hidden padding on the Rust side
/// (every byte belongs to a field), which is what makes it `bytemuck::Pod` with the
/// `bytemuck` feature. Colours are linear RGB, as in [`Material`]; `lobe` is
/// [`GpuMaterial::LOBE_PHONG`] (0) or [`GpuMaterial::LOBE_BLINN_PHONG`] (1).
///
/// The type itself needs no feature; `bytemuck` adds `Pod` and `Zeroable`, so that
/// `bytemuck::bytes_of(&gpu)` gives the 64 bytes to upload. Shaders work in f32, so
/// there is no f64 twin: upload the f32 [`Material`].
///
/// ```
/// use phong::{GpuMaterial, Lobe, Material, Rgb};
/// let m = Material::builder().ambient(Rgb::splat(0.1)).diffuse(Rgb::new(0.8, 0.2, 0.2)).specular(Rgb::splat(0.5)).shininess(32.0).build()?
///     .with_lobe(Lobe::Phong);
/// let gpu = GpuMaterial::from(m);
/// assert_eq!(core::mem::size_of::<GpuMaterial>(), 64);
/// assert_eq!((gpu.diffuse, gpu.shininess, gpu.lobe), ([0.8, 0.2, 0.2], 32.0, GpuMaterial::LOBE_PHONG));
/// # Ok::<(), phong::MaterialError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
#[repr(C)]
pub struct GpuMaterial {
    /// `ka`, linear RGB (bytes 0–11).
    pub ambient: [f32; 3],
    /// The specular exponent `n` (bytes 12–15).
    pub shininess: f32,
    /// `kd`, linear RGB (bytes 16–27).
    pub diffuse: [f32; 3],
    /// The lobe: [`GpuMaterial::LOBE_PHONG`] or [`GpuMaterial::LOBE_BLINN_PHONG`] (bytes 28–31).
    pub lobe: u32,
    /// `ks`, linear RGB (bytes 32–43).
    pub specular: [f32; 3],
    /// Padding, 0 (bytes 44–47).
    pub _pad0: f32,
    /// `ke`, linear RGB (bytes 48–59).
    pub emission: [f32; 3],
    /// Padding, 0 (bytes 60–63).
    pub _pad1: f32,
}

impl GpuMaterial {
    /// The `lobe` value for Phong's `max(R·V, 0)^n`.
    pub const LOBE_PHONG: u32 = 0;
    /// The `lobe` value for Blinn-Phong's `max(N·H, 0)^n`.
    pub const LOBE_BLINN_PHONG: u32 = 1;
}

impl From<Material> for GpuMaterial {
    /// Copies every field exactly; the padding is 0.
    ///
    /// ```
    /// let gpu = phong::GpuMaterial::from(phong::Material::OPENGL_DEFAULT);
    /// assert_eq!((gpu.ambient, gpu.diffuse), ([0.2; 3], [0.8; 3]));
    /// assert_eq!(gpu.lobe, phong::GpuMaterial::LOBE_BLINN_PHONG);
    /// ```
    fn from(m: Material) -> GpuMaterial {
        let rgb = |c: Rgb| -> [f32; 3] { c.into() };
        GpuMaterial {
            ambient: rgb(m.ambient()),
            shininess: m.shininess(),
            diffuse: rgb(m.diffuse()),
            lobe: match m.lobe() {
                Lobe::Phong => GpuMaterial::LOBE_PHONG,
                Lobe::BlinnPhong => GpuMaterial::LOBE_BLINN_PHONG,
            },
            specular: rgb(m.specular()),
            _pad0: 0.0,
            emission: rgb(m.emission()),
            _pad1: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::mem::{align_of, offset_of, size_of};

    #[test]
    fn layout_matches_the_std140_table() {
        assert_eq!((size_of::<GpuMaterial>(), align_of::<GpuMaterial>()), (64, 4));
        let offsets = [
            offset_of!(GpuMaterial, ambient),
            offset_of!(GpuMaterial, shininess),
            offset_of!(GpuMaterial, diffuse),
            offset_of!(GpuMaterial, lobe),
            offset_of!(GpuMaterial, specular),
            offset_of!(GpuMaterial, _pad0),
            offset_of!(GpuMaterial, emission),
            offset_of!(GpuMaterial, _pad1),
        ];
        assert_eq!(offsets, [0, 12, 16, 28, 32, 44, 48, 60]);
    }

    #[test]
    fn copies_every_field() {
        let m = Material::builder()
            .ambient(Rgb::new(0.5, 0.25, 0.125))
            .diffuse(Rgb::splat(0.75))
            .specular(Rgb::new(1.0, 0.0, 0.5))
            .shininess(7.0)
            .build()
            .unwrap()
            .with_emission(Rgb::new(0.0, 2.0, 0.0))
            .unwrap()
            .with_lobe(Lobe::Phong);
        let g = GpuMaterial::from(m);
        assert_eq!(g.ambient, [0.5, 0.25, 0.125]);
        assert_eq!(g.diffuse, [0.75; 3]);
        assert_eq!(g.specular, [1.0, 0.0, 0.5]);
        assert_eq!(g.emission, [0.0, 2.0, 0.0]);
        assert_eq!((g.shininess, g.lobe, g._pad0, g._pad1), (7.0, GpuMaterial::LOBE_PHONG, 0.0, 0.0));
    }

    #[cfg(feature = "bytemuck")]
    #[test]
    fn bytes_are_the_fields_in_order() {
        let g = GpuMaterial::from(Material::OPENGL_DEFAULT);
        let bytes = bytemuck::bytes_of(&g);
        assert_eq!(bytes.len(), 64);
        assert_eq!(&bytes[16..20], &0.8f32.to_ne_bytes()); // diffuse.r
        assert_eq!(&bytes[28..32], &1u32.to_ne_bytes()); // lobe = Blinn-Phong
    }

    #[cfg(feature = "bytemuck")]
    #[test]
    fn rgb_is_three_packed_channels() {
        let c: Rgb = bytemuck::cast([0.25f32, 0.5, 1.0]);
        assert_eq!(c, Rgb::new(0.25, 0.5, 1.0));
        let colours = [Rgb::new(1.0, 2.0, 3.0), Rgb::new(4.0, 5.0, 6.0)];
        assert_eq!(bytemuck::cast_slice::<Rgb, f32>(&colours), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let wide: crate::f64::Rgb = bytemuck::Zeroable::zeroed();
        assert_eq!(wide, crate::f64::Rgb::BLACK);
    }
}
