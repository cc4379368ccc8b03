//! A GPU-friendly, `#[repr(C)]` layout of [`Viewer`]: 16 bytes that read the same as the
//! WGSL struct `GpuViewer` of [`wgsl::MODEL`](crate::wgsl::MODEL) (std140 and std430).

use crate::Viewer;

/// [`Viewer`] laid out for a shader: one 16-byte row, a 3-vector and a flag.
///
/// | bytes | field | WGSL |
/// |---|---|---|
/// | 0–11, 12–15 | `position`, `local` | `position: vec3<f32>, local: u32,` |
///
/// For `Viewer::Infinite(d)`, `position` is `d` normalised (as
/// [`Lighting::new`](crate::Lighting::new) does once; zero for a zero `d`, which gives no
/// highlight) and `local` is 0; for `Viewer::Local(eye)`, `position` is `eye` and `local`
/// is 1. `bytemuck::Pod` with the `bytemuck` feature.
///
/// ```
/// use phong::{GpuViewer, Viewer};
/// use glam::Vec3;
/// let far = GpuViewer::from(Viewer::Infinite(Vec3::new(0.0, 3.0, 4.0)));
/// assert_eq!((far.position, far.local), ([0.0, 0.6, 0.8], 0));
/// let eye = GpuViewer::from(Viewer::Local(Vec3::new(1.0, 2.0, 3.0)));
/// assert_eq!((eye.position, eye.local), ([1.0, 2.0, 3.0], 1));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
#[repr(C)]
pub struct GpuViewer {
    /// The unit direction toward an infinite viewer, or a local viewer's position
    /// (bytes 0–11).
    pub position: [f32; 3],
    /// 0 for a viewer at infinity, 1 for a local viewer (bytes 12–15).
    pub local: u32,
}

impl From<Viewer> for GpuViewer {
    /// The direction normalised (infinite viewer) or the eye position (local viewer).
    ///
    /// ```
    /// let v = phong::GpuViewer::from(phong::Viewer::OPENGL_DEFAULT);
    /// assert_eq!((v.position, v.local), ([0.0, 0.0, 1.0], 0));
    /// ```
    fn from(viewer: Viewer) -> GpuViewer {
        match viewer {
            // `to_viewer` of an infinite viewer is its normalised direction, at any point.
            Viewer::Infinite(_) => GpuViewer { position: viewer.to_viewer(glam::Vec3::ZERO).to_array(), local: 0 },
            Viewer::Local(eye) => GpuViewer { position: eye.to_array(), local: 1 },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::mem::{align_of, offset_of, size_of};

    #[test]
    fn layout_is_one_row() {
        assert_eq!((size_of::<GpuViewer>(), align_of::<GpuViewer>()), (16, 4));
        assert_eq!((offset_of!(GpuViewer, position), offset_of!(GpuViewer, local)), (0, 12));
    }

    #[test]
    fn a_zero_direction_stays_zero() {
        let v = GpuViewer::from(Viewer::Infinite(glam::Vec3::ZERO));
        assert_eq!((v.position, v.local), ([0.0; 3], 0));
    }
}
