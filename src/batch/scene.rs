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
//! A one-colour [`Light`] has `Ia_i = 0` and `Id_i = Is_i`. [`Scene::two_sided`] is
//! [`Lighting::two_sided`]: where `N·V < 0` the normal is flipped (and a back material, if
//! the scene has one, is used: those samples take the per-sample path).
//!
//! [`Scene::ordinary`] says whether the scene lies in the range where the vector loop is
//! proved to give the scalar path's class (finite there): every colour, reflectance and
//! attenuation coefficient finite with magnitude ≤ [`BIG`], every position and direction
//! finite with magnitude ≤ 2⁶⁰. Then no product of a colour, a reflectance and a factor
//! ≤ `BIG` (checked per sample) can overflow on either path, and no `∞·0` arises; any
//! other scene is shaded sample by sample by the scalar path (`src/batch/rare.rs`).

use crate::{Attenuation, Light, Lighting, Material, Rgb, Source, Spot, Viewer};
use glam::Vec3;

/// Below this, squared lengths may have lost bits to underflow (as in the scalar code).
pub(super) const TINY: f32 = f32::MIN_POSITIVE / f32::EPSILON;
/// Lights prepared once per call; more lights are prepared per block.
pub(super) const PREPARED: usize = 16;
/// `2³⁰`: the largest colour, reflectance, attenuation coefficient or per-sample factor
/// the vector loop takes (see the module docs); three such products stay below `2⁹⁰·16`.
pub(super) const BIG: f32 = 1_073_741_824.0;
/// `2⁶⁰`: the largest coordinate of a light, eye or direction the vector loop takes.
const FAR: f32 = 1.152_921_5e18;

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
    /// No light.
    pub(super) const ZERO: Weights = Weights { ambient: Rgb::BLACK, diffuse: Rgb::BLACK, specular: Rgb::BLACK };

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
    /// Two-sided with a back material: back-facing samples take the per-sample path.
    pub(super) back_material: bool,
    /// The scene is in the vector loop's range (see the module docs).
    pub(super) ordinary: bool,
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
    Weights {
        ambient: light.ambient() * material.ambient(),
        diffuse: light.diffuse() * material.diffuse(),
        specular: light.specular() * material.specular(),
    }
}

/// `|x| ≤ m` for every channel (false for NaN).
fn within(c: Rgb, m: f32) -> bool {
    c.abs().max_channel() <= m && !c.is_nan()
}

/// `|x| ≤ m` for every component (false for NaN).
fn within3(v: Vec3, m: f32) -> bool {
    v.abs().max_element() <= m && !v.is_nan()
}

/// The scene is in the vector loop's range (see the module docs).
fn ordinary(lighting: &Lighting<'_>, material: &Material) -> bool {
    let m_ok =
        |m: &Material| [m.ambient(), m.diffuse(), m.specular(), m.emission()].into_iter().all(|c| within(c, BIG));
    let viewer_ok = match lighting.viewer() {
        Viewer::Infinite(v) | Viewer::Local(v) => within3(v, FAR),
    };
    let light_ok = |l: &Light| {
        let a = l.attenuation();
        let at = match l.source() {
            Source::Directional { to_light } => within3(to_light, FAR),
            // Without distance terms the factor is 1/kc for every sample.
            Source::Point { position } => {
                within3(position, FAR) && (a.linear != 0.0 || a.quadratic != 0.0 || 1.0 / a.constant <= BIG)
            }
        };
        let spot_ok = l.spot().is_none_or(|s| within3(s.direction(), FAR) && s.exponent() <= BIG);
        at && spot_ok
            && [l.ambient(), l.diffuse(), l.specular()].into_iter().all(|c| within(c, BIG))
            && [a.constant, a.linear, a.quadratic].into_iter().all(|k| (0.0..=BIG).contains(&k))
    };
    within(lighting.ambient(), BIG)
        && viewer_ok
        && m_ok(material)
        && lighting.back_material().is_none_or(m_ok)
        && lighting.lights().iter().all(light_ok)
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
            two_sided: lighting.two_sided(),
            back_material: lighting.two_sided() && lighting.back_material().is_some(),
            ordinary: ordinary(lighting, material),
        }
    }

    /// Point lights and a local viewer read positions.
    pub(super) fn needs_positions(&self) -> bool {
        matches!(self.viewer, Viewer::Local(_))
            || self.lights.iter().any(|l| matches!(l.source(), Source::Point { .. }))
    }
}
