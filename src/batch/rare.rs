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
    // `i` is in range (lengths checked); NaN past the end, never a panic (no-panic/).
    let get = |s: &[f32]| s.get(i).copied().unwrap_or(f32::NAN);
    let n = samples.normals;
    let normal = unit(Vec3::new(get(n.x), get(n.y), get(n.z)));
    let p = samples.positions.map_or(Vec3::ZERO, |p| Vec3::new(get(p.x), get(p.y), get(p.z)));
    let parts = scene.lighting.shade_parts_with(kernel, &scene.material, p, normal);
    if samples.diffuse.is_none() && samples.specular.is_none() {
        return parts.total();
    }
    let at = |c: Option<super::SoaRgb<'_>>| c.map_or(Rgb::WHITE, |c| Rgb::new(get(c.r), get(c.g), get(c.b)));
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
    // Indices in range by the callers (no-panic/ proves no path panics): `w ≥ 1` (a lane
    // count), `fine` holds `len / w` words, `at + len` is within the slices.
    let w = w.max(1);
    for j in 0..len {
        if fine.get(j / w).is_some_and(|f| f & (1 << (j % w)) == 0) {
            let c = sample(scene, kernel, samples, at + j);
            if let (Some(r), Some(g), Some(b)) = (out.r.get_mut(at + j), out.g.get_mut(at + j), out.b.get_mut(at + j)) {
                (*r, *g, *b) = (c.r, c.g, c.b);
            }
        }
    }
}

/// Every sample through [`sample`]: for scenes outside the range the vector loop is proved
/// for (see [`Scene::ordinary`]).
#[cold]
#[inline(never)]
pub(super) fn all<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: &Samples<'_>, out: &mut SoaRgbMut<'_>) {
    // The three outputs have one length (checked by the callers).
    for (i, ((r, g), b)) in out.r.iter_mut().zip(out.g.iter_mut()).zip(out.b.iter_mut()).enumerate() {
        let c = sample(scene, kernel, samples, i);
        (*r, *g, *b) = (c.r, c.g, c.b);
    }
}
