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
    let normal = unit(Vec3::new(get(n.x, i), get(n.y, i), get(n.z, i)));
    let p = samples.positions.map_or(Vec3::ZERO, |p| Vec3::new(get(p.x, i), get(p.y, i), get(p.z, i)));
    let parts = scene.lighting.shade_parts_with(kernel, &scene.material, p, normal);
    if samples.diffuse.is_none() && samples.specular.is_none() {
        return parts.total();
    }
    let at = |c: Option<super::SoaRgb<'_>>| c.map_or(Rgb::WHITE, |c| Rgb::new(get(c.r, i), get(c.g, i), get(c.b, i)));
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
    // Register `k`'s bit `b` is sample `at + k·w + b`; written without `/` and `%` by `w`
    // and with `get`, so that no panic path is compiled (no-panic/).
    let mut j = 0;
    for &f in fine {
        for b in 0..w {
            if j >= len {
                return;
            }
            if (f >> b) & 1 == 0 {
                put(out, at + j, sample(scene, kernel, samples, at + j));
            }
            j += 1;
        }
    }
}

/// Sample `i` of a slice: always in range here (the lengths are checked first); NaN
/// otherwise, never a panic (no-panic/).
fn get(s: &[f32], i: usize) -> f32 {
    s.get(i).copied().unwrap_or(f32::NAN)
}

/// Writes `c` to output sample `i` (in range; nothing otherwise, never a panic).
fn put(out: &mut SoaRgbMut<'_>, i: usize, c: Rgb) {
    if let (Some(r), Some(g), Some(b)) = (out.r.get_mut(i), out.g.get_mut(i), out.b.get_mut(i)) {
        (*r, *g, *b) = (c.r, c.g, c.b);
    }
}

/// Every sample through [`sample`]: for scenes outside the range the vector loop is proved
/// for (see [`Scene::ordinary`]).
#[cold]
#[inline(never)]
pub(super) fn all<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: &Samples<'_>, out: &mut SoaRgbMut<'_>) {
    for i in 0..out.r.len() {
        put(out, i, sample(scene, kernel, samples, i));
    }
}
