//! An independent, deliberately naive f64 implementation of OpenGL 2.1's lighting
//! equation (§2.14.1), written from the specification's formula (not from the crate's
//! sources), used to check both `Lighting::shade` and its f64 twin.
//!
//! `c = e + a_cs ⊙ a_cm + Σᵢ attᵢ·(a_cli ⊙ a_cm + (n·VP)·d_cli ⊙ d_cm + fᵢ·(n·h)^s·s_cli ⊙ s_cm)`
//! in the specification's names: `attᵢ = 1 / (kc + kl·d + kq·d²)` for point lights (1 for
//! directional ones), `fᵢ = 1` where `n·VP > 0` else 0, and the diffuse term clamped at 0.
//! A one-colour light is `a_cli = 0`, `d_cli = s_cli`. Two-sided lighting
//! (`GL_LIGHT_MODEL_TWO_SIDE`): where `n·v < 0`, `n` is negated and the back material used.

use super::tolerance::*;
use glam::DVec3;
use phong::{Light, Lobe, Material, Rgb, Source, Viewer};

/// The reference colour and, per channel, the error bound an f32 evaluation must meet.
pub struct Reference {
    pub color: [f64; 3],
    pub bound: [f64; 3],
    /// Whether some light has `|N·L|` inside the gate band (f32 may gate differently),
    /// or (two-sided) `|N·V|` is (f32 may choose the other side).
    pub near_gate: bool,
}

fn c64(c: Rgb) -> [f64; 3] {
    [c.r.into(), c.g.into(), c.b.into()]
}

/// Spot cones are not modelled here: callers pass lights without one. One-sided.
pub fn shade(ambient: Rgb, lights: &[Light], viewer: Viewer, m: &Material, p: glam::Vec3, n: glam::Vec3) -> Reference {
    shade_sided(ambient, lights, viewer, None, m, p, n)
}

/// [`shade`] with two-sided lighting when `back` is `Some(back material)`.
pub fn shade_sided(
    ambient: Rgb,
    lights: &[Light],
    viewer: Viewer,
    back: Option<&Material>,
    front: &Material,
    p: glam::Vec3,
    n: glam::Vec3,
) -> Reference {
    // `shade` normalises the normal (its one normal policy): so does the reference.
    let (p, n) = (p.as_dvec3(), n.as_dvec3());
    let n = if n.length() == 0.0 { n } else { n / n.length() };
    let v = match viewer {
        Viewer::Infinite(d) => d.as_dvec3(),
        Viewer::Local(eye) => eye.as_dvec3() - p,
    };
    let v = if v.length() == 0.0 { DVec3::ZERO } else { v / v.length() };
    let mut near_gate = false;
    let (m, n) = match back {
        Some(back) => {
            near_gate |= n.dot(v).abs() <= 2.0 * GATE_BAND;
            if n.dot(v) < 0.0 { (back, -n) } else { (front, n) }
        }
        None => (front, n),
    };
    let (ka, kd, ks, ke) = (c64(m.ambient()), c64(m.diffuse()), c64(m.specular()), c64(m.emission()));
    let ia = c64(ambient);
    let s = f64::from(m.shininess());
    let mut color = [0.0; 3];
    let mut bound = [0.0; 3];
    for k in 0..3 {
        color[k] = ke[k] + ia[k] * ka[k];
        bound[k] = SHADE_REL * color[k];
    }
    for light in lights {
        assert!(light.spot().is_none(), "the reference does not model spot cones");
        let (l, f) = match light.source() {
            Source::Directional { to_light } => (to_light.as_dvec3(), 1.0),
            Source::Point { position } => {
                let d = position.as_dvec3() - p;
                let dist = d.length();
                let a = light.attenuation();
                let (kc, kl, kq) = (f64::from(a.constant), f64::from(a.linear), f64::from(a.quadratic));
                (d / dist, 1.0 / (kc + kl * dist + kq * dist * dist))
            }
        };
        // The light's ambient term: attenuated, not gated by n·VP.
        let la = c64(light.ambient());
        for k in 0..3 {
            let a = f * la[k] * ka[k];
            color[k] += a;
            bound[k] += SHADE_REL * a;
        }
        let n_dot_l = n.dot(l);
        near_gate |= n_dot_l.abs() <= 2.0 * GATE_BAND;
        if n_dot_l <= 0.0 {
            continue;
        }
        let (lobe, lobe_err) = if v == DVec3::ZERO {
            (0.0, 0.0)
        } else {
            let base = match m.lobe() {
                Lobe::Phong => (2.0 * n_dot_l * n - l).dot(v),
                Lobe::BlinnPhong => {
                    let h = l + v;
                    if h.length() == 0.0 { 0.0 } else { n.dot(h) / h.length() }
                }
            }
            .clamp(0.0, 1.0);
            let lobe = if s == 0.0 { 1.0 } else { base.powf(s) };
            (lobe, lobe_tolerance_with(base, s, SHADE_BASE_ABS))
        };
        let (id, is) = (c64(light.diffuse()), c64(light.specular()));
        for k in 0..3 {
            let diffuse = f * id[k] * kd[k] * n_dot_l;
            let specular = f * is[k] * ks[k] * lobe;
            color[k] += diffuse + specular;
            bound[k] +=
                SHADE_REL * (diffuse + specular) + f * id[k] * kd[k] * SHADE_DOT_ABS + f * is[k] * ks[k] * lobe_err;
        }
    }
    Reference { color, bound, near_gate }
}
