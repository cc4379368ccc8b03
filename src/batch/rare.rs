//! The per-sample path of the batch loops: the samples the vector loop does not take (see
//! [`registers`](super::registers)) are shaded here, one at a time, by the scalar reference
//! itself, so that they get exactly its values, NaN and ∞ included.

use glam::Vec3;

use super::scene::Scene;
use super::{Samples, SoaRgbMut};
use crate::Rgb;
use crate::power::PowerKernel;

/// `n / ‖n‖` computed in f64 and rounded once: exact for every finite f32 vector (no
/// under- or overflow of `‖n‖²` in f64); zero stays zero (unlit); a NaN or infinite
/// component gives NaN (no direction).
#[must_use]
pub(super) fn unit(n: Vec3) -> Vec3 {
    let d = n.as_dvec3();
    let len = d.length();
    if len == 0.0 { Vec3::ZERO } else { (d / len).as_vec3() }
}

/// Sample `i` as the contract defines it: `parts = shade_parts_with(kernel, material, p,
/// unit(n))`, then `parts.ambient + A_d ⊙ parts.diffuse + A_s ⊙ parts.specular` (albedo 1
/// where not given, `∞·0 → 0` as the scalar path's products), which is `shade_with` itself
/// without albedo.
#[cold]
#[inline(never)]
pub(super) fn sample<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: &Samples<'_>, i: usize) -> Rgb {
    let n = samples.normals;
    let normal = unit(Vec3::new(n.x[i], n.y[i], n.z[i]));
    let p = samples.positions.map_or(Vec3::ZERO, |p| Vec3::new(p.x[i], p.y[i], p.z[i]));
    let parts = scene.lighting.shade_parts_with(kernel, &scene.material, p, normal);
    if samples.diffuse.is_none() && samples.specular.is_none() {
        return parts.total();
    }
    let at = |c: Option<super::SoaRgb<'_>>| c.map_or(Rgb::WHITE, |c| Rgb::new(c.r[i], c.g[i], c.b[i]));
    parts.ambient + parts.diffuse.mul_limit(at(samples.diffuse)) + parts.specular.mul_limit(at(samples.specular))
}

/// Redoes the samples `at + j` (`j < len`) whose bit `j % w` of `fine[j / w]` is clear.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments, reason = "the loop's state, passed to its cold path")]
pub(super) fn redo<K: PowerKernel>(
    scene: &Scene<'_>,
    kernel: &K,
    samples: &Samples<'_>,
    out: &mut SoaRgbMut<'_>,
    at: usize,
    len: usize,
    fine: &[u32],
    w: usize,
) {
    for j in 0..len {
        if fine[j / w] & (1 << (j % w)) == 0 {
            let c = sample(scene, kernel, samples, at + j);
            (out.r[at + j], out.g[at + j], out.b[at + j]) = (c.r, c.g, c.b);
        }
    }
}

/// Every sample through [`sample`]: for scenes outside the range the vector loop is proved
/// for (see [`Scene::ordinary`]).
#[cold]
#[inline(never)]
pub(super) fn all<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: &Samples<'_>, out: &mut SoaRgbMut<'_>) {
    for i in 0..out.r.len() {
        let c = sample(scene, kernel, samples, i);
        (out.r[i], out.g[i], out.b[i]) = (c.r, c.g, c.b);
    }
}
