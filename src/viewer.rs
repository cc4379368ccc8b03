//! The viewer: where `V`, the direction toward the eye, comes from.

use super::direction::{length_and_unit_between, unit_or_zero};
use super::real::Vec3;

/// Where the eye is, which fixes `V` (unit, from the surface toward the viewer).
///
/// - `Infinite(to_viewer)`: the eye is far away in direction `to_viewer`, the same `V`
///   everywhere (OpenGL's default, `GL_LIGHT_MODEL_LOCAL_VIEWER = false`, with
///   `V = (0, 0, 1)` in eye space). Cheapest; [`Lighting::new`](super::Lighting::new)
///   normalises the direction once.
/// - `Local(eye)`: the eye is at a point; `V = normalize(eye − p)` per shaded point.
///
/// Where `V` is undefined (a zero `to_viewer`, or `p == eye`) there is no highlight: the
/// specular sum is 0 there.
///
/// ```
/// use phong::Viewer;
/// use glam::Vec3;
/// assert_eq!(Viewer::Infinite(Vec3::new(0.0, 0.0, 5.0)).to_viewer(Vec3::ONE), Vec3::Z);
/// assert_eq!(Viewer::Local(Vec3::new(0.0, 3.0, 4.0)).to_viewer(Vec3::ZERO), Vec3::new(0.0, 0.6, 0.8));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Viewer {
    /// A viewer at infinity, in this direction from every surface point (any length).
    Infinite(Vec3),
    /// A viewer at this position.
    Local(Vec3),
}

impl Viewer {
    /// OpenGL's default viewer: at infinity on the +z axis.
    ///
    /// ```
    /// assert_eq!(phong::Viewer::OPENGL_DEFAULT, phong::Viewer::Infinite(glam::Vec3::Z));
    /// ```
    pub const OPENGL_DEFAULT: Viewer = Viewer::Infinite(Vec3::Z);

    /// The unit direction `V` from `position` toward the viewer, or zero where undefined.
    ///
    /// `normalize(to_viewer)` for `Infinite`, `normalize(eye − position)` for `Local`.
    /// NaN in, NaN out.
    ///
    /// ```
    /// use phong::Viewer;
    /// use glam::Vec3;
    /// let eye = Viewer::Local(Vec3::new(0.0, 0.0, 10.0));
    /// assert_eq!(eye.to_viewer(Vec3::new(0.0, 0.0, 2.0)), Vec3::Z);
    /// assert_eq!(eye.to_viewer(Vec3::new(0.0, 0.0, 10.0)), Vec3::ZERO); // at the eye
    /// ```
    #[inline]
    #[must_use]
    pub fn to_viewer(self, position: Vec3) -> Vec3 {
        match self {
            Viewer::Infinite(d) => unit_or_zero(d),
            Viewer::Local(eye) => length_and_unit_between(eye, position).1,
        }
    }

    /// The same viewer with an `Infinite` direction normalised once.
    pub(crate) fn normalized(self) -> Viewer {
        match self {
            Viewer::Infinite(d) => Viewer::Infinite(unit_or_zero(d)),
            local => local,
        }
    }

    /// `V` at `position` for a viewer made by [`Viewer::normalized`]: no work for
    /// `Infinite`.
    #[inline(always)]
    pub(crate) fn direction_if_normalized(self, position: Vec3) -> Vec3 {
        match self {
            Viewer::Infinite(d) => d,
            Viewer::Local(eye) => length_and_unit_between(eye, position).1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_infinite_needs_no_work_per_point() {
        let v = Viewer::Infinite(Vec3::new(0.0, -4.0, 3.0)).normalized();
        assert_eq!(v, Viewer::Infinite(Vec3::new(0.0, -0.8, 0.6)));
        assert_eq!(v.direction_if_normalized(Vec3::splat(100.0)), Vec3::new(0.0, -0.8, 0.6));
        let l = Viewer::Local(Vec3::new(1.0, 1.0, 1.0));
        assert_eq!(l.normalized(), l);
        assert_eq!(l.direction_if_normalized(Vec3::new(1.0, 1.0, -1.0)), Vec3::Z);
    }
}
