//! An independent, deliberately naive f64 implementation of the seed's illumination
//! equation with OpenGL's light semantics, written from the formulas (not from the
//! crate's sources), used to check both `Lighting::shade` and its f64 twin.
//!
//! `I = ke + Ia ⊙ ka + Σᵢ fᵢ·Iᵢ ⊙ (kd·(N·Lᵢ) + ks·lobeᵢ)`, lights with `N·Lᵢ ≤ 0` skipped,
//! `fᵢ = 1 / (kc + kl·d + kq·d²)` for point lights (1 for directional ones).

use super::tolerance::*;
use glam::DVec3;
use phong::{Light, Lobe, Material, Rgb, Source, Viewer};

/// The reference colour and, per channel, the error bound an f32 evaluation must meet.
pub struct Reference {
    pub color: [f64; 3],
    pub bound: [f64; 3],
    /// Whether some light has `|N·L|` inside the gate band (f32 may gate differently).
    pub near_gate: bool,
}

fn c64(c: Rgb) -> [f64; 3] {
    [c.r.into(), c.g.into(), c.b.into()]
}

/// Spot cones are not modelled here: callers pass lights without one.
pub fn shade(ambient: Rgb, lights: &[Light], viewer: Viewer, m: &Material, p: glam::Vec3, n: glam::Vec3) -> Reference {
    let (p, n) = (p.as_dvec3(), n.as_dvec3());
    let v = match viewer {
        Viewer::Infinite(d) => d.as_dvec3(),
        Viewer::Local(eye) => eye.as_dvec3() - p,
    };
    let v = if v.length() == 0.0 { DVec3::ZERO } else { v / v.length() };
    let (ka, kd, ks, ke) = (c64(m.ambient()), c64(m.diffuse()), c64(m.specular()), c64(m.emission()));
    let ia = c64(ambient);
    let s = f64::from(m.shininess());
    let mut color = [0.0; 3];
    let mut bound = [0.0; 3];
    for k in 0..3 {
        color[k] = ke[k] + ia[k] * ka[k];
        bound[k] = SHADE_REL * color[k];
    }
    let mut near_gate = false;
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
        let i = c64(light.color());
        for k in 0..3 {
            let w = f * i[k];
            let diffuse = w * kd[k] * n_dot_l;
            let specular = w * ks[k] * lobe;
            color[k] += diffuse + specular;
            bound[k] += SHADE_REL * (diffuse + specular) + w * kd[k] * SHADE_DOT_ABS + w * ks[k] * lobe_err;
        }
    }
    Reference { color, bound, near_gate }
}
