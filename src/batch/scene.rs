//! The prepared scene both batch loops read: the lights with everything that is the same for
//! all samples worked out once per call.
//!
//! Per light `i` the loops need three colour weights, OpenGL 2.1 §2.14.1's products of the
//! light's colours with the material's reflectances:
//!
//! - ambient `wa = Ia_i ⊙ ka`, diffuse `wd = Id_i ⊙ kd`, specular `ws = Is_i ⊙ ks`;
//! - contribution `att·spot·(wa + max(N·L, 0)·wd + f·ws·lobe)`, `f` the gate (0 where
//!   `N·L ≤ 0`); the ambient product is attenuated and spotted too, but never gated.
//!
//! Today's [`Light`] has one colour for all three and no ambient part, so `wa = 0` and
//! `wd = colour ⊙ kd`, `ws = colour ⊙ ks`. [`Scene::two_sided`] is the flag for lighting the
//! back of a surface with the normal flipped where `N·V < 0`; [`Lighting`] has no such mode
//! yet, so it is always `false`.

use crate::{Attenuation, Light, Lighting, Material, Rgb, Source, Spot, Viewer};
use glam::Vec3;

/// Below this, squared lengths may have lost bits to underflow (as in the scalar code).
pub(super) const TINY: f32 = f32::MIN_POSITIVE / f32::EPSILON;
/// Lights prepared once per call; more lights are prepared per block.
pub(super) const PREPARED: usize = 16;

/// A light's three colour weights (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Weights {
    /// `wa = Ia_i ⊙ ka`.
    pub(super) ambient: Rgb,
    /// `wd = Id_i ⊙ kd`.
    pub(super) diffuse: Rgb,
    /// `ws = Is_i ⊙ ks`.
    pub(super) specular: Rgb,
}

impl Weights {
    /// Every weight scaled by `f` (a uniform attenuation × spot factor).
    pub(super) fn scaled(self, f: f32) -> Weights {
        let f = Rgb::splat(f);
        Weights { ambient: self.ambient * f, diffuse: self.diffuse * f, specular: self.specular * f }
    }
}

/// One light, with everything that is the same for all samples worked out once.
#[derive(Clone, Copy, Debug)]
pub(super) enum Prepared {
    /// Contributes nothing (zero factor or zero direction).
    Off,
    /// Directional: `L` and the factor are uniform (folded into `w`). `half = (s, inv)` when
    /// the viewer is infinite too: `N·H = (N·s)·inv`.
    Directional { l: Vec3, w: Weights, half: Option<(Vec3, f32)> },
    /// Point light: `L`, distance and attenuation per sample.
    Point { at: Vec3, w: Weights, attenuation: Attenuation, spot: Option<Spot> },
}

/// The scene as the batch loops read it.
#[derive(Debug)]
#[allow(dead_code, reason = "`lighting` is read by the rare-sample path, `two_sided` once `Lighting` has the mode")]
pub(super) struct Scene<'a> {
    /// The scene as given: the reference the rare samples are shaded with.
    pub(super) lighting: Lighting<'a>,
    /// The material as given.
    pub(super) material: Material,
    pub(super) lights: &'a [Light],
    pub(super) prepared: [Prepared; PREPARED],
    pub(super) viewer: Viewer,
    /// `ke + Ia ⊙ ka`: emission plus the scene's ambient light.
    pub(super) ambient: Rgb,
    /// Any light has a non-zero ambient weight (never today; see the module docs).
    pub(super) light_ambient: bool,
    pub(super) specular_on: bool,
    pub(super) phong: bool,
    /// Light the back with the flipped normal where `N·V < 0` (see the module docs).
    pub(super) two_sided: bool,
    /// All lights directional (and prepared), viewer infinite: `L`, `V`, `H` uniform.
    pub(super) uniform: bool,
}

/// `(s, 1/‖s‖)` such that `N·normalize(s) = (N·s')·inv`, rescaled when `‖s‖²` would
/// under- or overflow; `(0, 0)` for `s = 0`.
fn half_vector(s: Vec3) -> (Vec3, f32) {
    let len2 = s.length_squared();
    if (TINY..f32::INFINITY).contains(&len2) {
        return (s, 1.0 / crate::math::sqrt(len2));
    }
    let m = s.abs().max_element();
    if m == 0.0 || m.is_nan() {
        return (Vec3::ZERO, 0.0);
    }
    let t = s / m;
    (t, 1.0 / crate::math::sqrt(t.length_squared()))
}

/// The three weights of `light` on `material` (see the module docs).
fn weights(light: &Light, material: &Material) -> Weights {
    let c = light.color();
    Weights { ambient: Rgb::BLACK, diffuse: c * material.diffuse(), specular: c * material.specular() }
}

/// `light` prepared for `viewer` and `material`.
pub(super) fn prepare(light: &Light, viewer: Viewer, material: &Material) -> Prepared {
    let w = weights(light, material);
    match light.source() {
        Source::Directional { to_light } => {
            let factor = light.spot().map_or(1.0, |s| s.factor(-to_light));
            if factor == 0.0 || to_light == Vec3::ZERO {
                return Prepared::Off;
            }
            let half = match viewer {
                Viewer::Infinite(v) => Some(half_vector(to_light + v)),
                Viewer::Local(_) => None,
            };
            Prepared::Directional { l: to_light, w: w.scaled(factor), half }
        }
        Source::Point { position } => {
            Prepared::Point { at: position, w, attenuation: light.attenuation(), spot: light.spot() }
        }
    }
}

impl<'a> Scene<'a> {
    /// Prepares the first [`PREPARED`] lights; the loops prepare any further ones per block.
    pub(super) fn new(lighting: &Lighting<'a>, material: &Material) -> Scene<'a> {
        let viewer = lighting.viewer();
        let lights = lighting.lights();
        let mut prepared = [Prepared::Off; PREPARED];
        for (p, l) in prepared.iter_mut().zip(lights) {
            *p = prepare(l, viewer, material);
        }
        let v_defined = match viewer {
            Viewer::Infinite(v) => v != Vec3::ZERO,
            Viewer::Local(_) => true,
        };
        Scene {
            lighting: *lighting,
            material: *material,
            lights,
            prepared,
            viewer,
            ambient: material.emission() + lighting.ambient() * material.ambient(),
            light_ambient: lights.iter().any(|l| weights(l, material).ambient != Rgb::BLACK),
            specular_on: material.specular() != Rgb::BLACK && v_defined,
            phong: material.lobe() == crate::Lobe::Phong,
            two_sided: false,
            uniform: matches!(viewer, Viewer::Infinite(_))
                && lights.len() <= PREPARED
                && lights.iter().all(|l| matches!(l.source(), Source::Directional { .. })),
        }
    }

    /// Point lights and a local viewer read positions.
    pub(super) fn needs_positions(&self) -> bool {
        matches!(self.viewer, Viewer::Local(_))
            || self.lights.iter().any(|l| matches!(l.source(), Source::Point { .. }))
    }
}
