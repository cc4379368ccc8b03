//! The vectorised block loop of [`batch`](super) and its run-time CPU dispatch.
//!
//! Everything per lane is written as plain loops over `[f32; LANES]` arrays, free of
//! branches that depend on the data (selects only), so the compiler turns each loop into
//! one or a few vector instructions. `multiversion` compiles [`dispatch`] for AVX-512,
//! AVX2+FMA and the baseline and picks one at run time (`std`) or at compile time (no
//! `std`). Measured on the development machine (see `docs/performance.md`): the
//! autovectorised AVX-512 clone uses 512-bit registers on a default build.

#![allow(clippy::needless_range_loop, reason = "lane loops index several arrays in step; that is what vectorises")]

use crate::Viewer;
use crate::power::shade_with::n_dot_h_scaled;
use crate::power::{LANES, PowerKernel, mad};
use glam::Vec3;

use super::scene::{Prepared, Scene, TINY, Weights, prepare};
use super::{Samples, Soa3, SoaRgb, SoaRgbMut};

type Lanes = [f32; LANES];

/// `(‖v‖, v/‖v‖)` exactly as the scalar path (`length_and_unit`): direct when `‖v‖²` is a
/// normal finite number, else rescaled by the largest component; `(0, 0)` for zero.
#[cold]
#[inline(never)]
fn unit_scalar(v: Vec3) -> (f32, Vec3) {
    let len2 = v.length_squared();
    if (TINY..f32::INFINITY).contains(&len2) {
        let len = crate::math::sqrt(len2);
        return (len, v / len);
    }
    if v.is_nan() {
        return (f32::NAN, Vec3::splat(f32::NAN));
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return (0.0, Vec3::ZERO);
    }
    let u = v / m;
    let len_u = crate::math::sqrt(u.length_squared());
    (m * len_u, u / len_u)
}

/// `(‖d‖, d/‖d‖)` per lane, dividing as the scalar path does; lanes whose squared length
/// is zero, tiny, huge or NaN are redone by [`unit_scalar`].
#[inline(always)]
fn unit_lanes(d: &[Lanes; 3]) -> (Lanes, [Lanes; 3]) {
    let mut len = [0.0; LANES];
    let mut odd = false;
    for i in 0..LANES {
        let l2 = d[0][i] * d[0][i] + d[1][i] * d[1][i] + d[2][i] * d[2][i];
        odd |= !(TINY..f32::INFINITY).contains(&l2);
        len[i] = crate::math::sqrt(l2);
    }
    let mut u = [[0.0; LANES]; 3];
    for (uc, dc) in u.iter_mut().zip(d) {
        for i in 0..LANES {
            uc[i] = dc[i] / len[i];
        }
    }
    if odd {
        for i in 0..LANES {
            let (l, v) = unit_scalar(Vec3::new(d[0][i], d[1][i], d[2][i]));
            let l2 = d[0][i] * d[0][i] + d[1][i] * d[1][i] + d[2][i] * d[2][i];
            if !(TINY..f32::INFINITY).contains(&l2) {
                len[i] = l;
                (u[0][i], u[1][i], u[2][i]) = (v.x, v.y, v.z);
            }
        }
    }
    (len, u)
}

/// `1/√x` for normal positive `x`: the classic bit-level first guess (≤ 3.4e-2 relative)
/// and three Newton steps `y ← y·(3/2 − x/2·y²)`, each about squaring the relative error
/// (1.8e-3, 4.6e-6, then f32 rounding), so the result is within a few ulp — cheaper than
/// a `sqrt` and a division, which are the slowest vector instructions.
#[inline(always)]
fn rsqrt<const FMA: bool>(x: f32) -> f32 {
    let h = 0.5 * x;
    let mut y = f32::from_bits(0x5f37_5a86_u32.wrapping_sub(x.to_bits() >> 1));
    y *= mad::<FMA>(-h * y, y, 1.5);
    y *= mad::<FMA>(-h * y, y, 1.5);
    y *= mad::<FMA>(-h * y, y, 1.5);
    y
}

/// The normal made unit, `n·(1/‖n‖)` with `1/‖n‖` from [`rsqrt`] (≈ 2 ulp); zero, tiny,
/// huge and NaN lanes through the exact [`unit_scalar`] (a zero normal stays zero: unlit).
#[inline(always)]
fn normalize_lanes<const FMA: bool>(raw: &[Lanes; 3]) -> [Lanes; 3] {
    let mut inv = [0.0; LANES];
    let mut odd = false;
    for i in 0..LANES {
        let l2 = raw[0][i] * raw[0][i] + raw[1][i] * raw[1][i] + raw[2][i] * raw[2][i];
        odd |= !(TINY..f32::INFINITY).contains(&l2);
        inv[i] = rsqrt::<FMA>(l2);
    }
    let mut n = [[0.0; LANES]; 3];
    for (nc, rc) in n.iter_mut().zip(raw) {
        for i in 0..LANES {
            nc[i] = rc[i] * inv[i];
        }
    }
    if odd {
        fix_normals(raw, &mut n);
    }
    n
}

/// The cold path of [`normalize_lanes`].
#[cold]
#[inline(never)]
fn fix_normals(raw: &[Lanes; 3], n: &mut [Lanes; 3]) {
    for i in 0..LANES {
        let v = Vec3::new(raw[0][i], raw[1][i], raw[2][i]);
        if !(TINY..f32::INFINITY).contains(&v.length_squared()) {
            let (_, u) = unit_scalar(v);
            (n[0][i], n[1][i], n[2][i]) = (u.x, u.y, u.z);
        }
    }
}

/// Per-block accumulators: the lights' ambient, diffuse and specular sums per channel.
struct Sums {
    ambient: [Lanes; 3],
    diffuse: [Lanes; 3],
    specular: [Lanes; 3],
}

/// The per-sample albedo of one block, if given.
struct Albedo {
    diffuse: Option<[Lanes; 3]>,
    specular: Option<[Lanes; 3]>,
}

impl Sums {
    /// `ke + Ia ⊙ ka + Σ ambient + A_d ⊙ Σ diffuse + A_s ⊙ Σ specular` per lane.
    #[inline(always)]
    fn total(&mut self, scene: &Scene<'_>, albedo: &Albedo) -> [Lanes; 3] {
        if let Some(a) = &albedo.diffuse {
            for c in 0..3 {
                for i in 0..LANES {
                    self.diffuse[c][i] *= a[c][i];
                }
            }
        }
        if let Some(a) = &albedo.specular {
            for c in 0..3 {
                for i in 0..LANES {
                    self.specular[c][i] *= a[c][i];
                }
            }
        }
        let a = [scene.ambient.r, scene.ambient.g, scene.ambient.b];
        let mut out = [[0.0; LANES]; 3];
        for c in 0..3 {
            for i in 0..LANES {
                out[c][i] = a[c] + self.ambient[c][i] + self.diffuse[c][i] + self.specular[c][i];
            }
        }
        out
    }
}

/// Adds one light whose `N·L`, factor (attenuation × spot) and lobe base (per lane) are
/// known, with weights `w`: the ambient part, the gate, the diffuse term and the kernel.
/// `lit` is the gate, `spec` masks the highlight (the gate, and no highlight where `V` is
/// undefined).
#[inline(always)]
#[allow(clippy::too_many_arguments, reason = "one inlined step of the block loop; the arguments are its registers")]
fn add_light<K: PowerKernel, const FMA: bool>(
    scene: &Scene<'_>,
    kernel: &K,
    sums: &mut Sums,
    ndl: &Lanes,
    factor: &Lanes,
    w: &Weights,
    lit: &[bool; LANES],
    spec: &[bool; LANES],
    base: &mut Lanes,
) {
    if scene.light_ambient {
        for (c, wa) in [w.ambient.r, w.ambient.g, w.ambient.b].into_iter().enumerate() {
            for i in 0..LANES {
                sums.ambient[c][i] += wa * factor[i];
            }
        }
    }
    for (c, wd) in [w.diffuse.r, w.diffuse.g, w.diffuse.b].into_iter().enumerate() {
        for i in 0..LANES {
            let d = sums.diffuse[c][i] + wd * factor[i] * ndl[i].clamp(0.0, 1.0);
            sums.diffuse[c][i] = if lit[i] { d } else { sums.diffuse[c][i] };
        }
    }
    if scene.specular_on {
        kernel.pow_block::<FMA>(base);
        for (c, ws) in [w.specular.r, w.specular.g, w.specular.b].into_iter().enumerate() {
            for i in 0..LANES {
                let s = sums.specular[c][i] + ws * factor[i] * base[i];
                sums.specular[c][i] = if spec[i] { s } else { sums.specular[c][i] };
            }
        }
    }
}

/// The lobe base per lane for per-lane `L`: Phong's `R·V` with `R = 2(N·L)N − L`, or
/// Blinn's `N·(L+V)/‖L+V‖` (lanes where `‖L+V‖²` under- or overflows redone by the exact
/// scalar path). `v` per lane, or `v_uniform` when `None`.
#[inline(always)]
fn lobe_base(
    phong: bool,
    n: &[Lanes; 3],
    l: &[Lanes; 3],
    ndl: &Lanes,
    v: Option<&[Lanes; 3]>,
    v_uniform: Vec3,
    base: &mut Lanes,
) {
    let vu = [[v_uniform.x; LANES], [v_uniform.y; LANES], [v_uniform.z; LANES]];
    let v = v.unwrap_or(&vu);
    if phong {
        for i in 0..LANES {
            let k = 2.0 * ndl[i];
            let r = [n[0][i] * k - l[0][i], n[1][i] * k - l[1][i], n[2][i] * k - l[2][i]];
            base[i] = r[0] * v[0][i] + r[1] * v[1][i] + r[2] * v[2][i];
        }
        return;
    }
    let mut odd = false;
    for i in 0..LANES {
        let s = [l[0][i] + v[0][i], l[1][i] + v[1][i], l[2][i] + v[2][i]];
        let len2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
        odd |= !(TINY..f32::INFINITY).contains(&len2);
        base[i] = (n[0][i] * s[0] + n[1][i] * s[1] + n[2][i] * s[2]) / crate::math::sqrt(len2);
    }
    if odd {
        for i in 0..LANES {
            let s = Vec3::new(l[0][i] + v[0][i], l[1][i] + v[1][i], l[2][i] + v[2][i]);
            if !(TINY..f32::INFINITY).contains(&s.length_squared()) {
                base[i] = n_dot_h_scaled(Vec3::new(n[0][i], n[1][i], n[2][i]), s);
            }
        }
    }
}

/// Shades one block of [`LANES`] samples: unit normals `n` (already normalised), positions
/// `p` if the scene needs them; writes RGB into `out`.
#[inline(always)]
fn block<K: PowerKernel, const FMA: bool>(
    scene: &Scene<'_>,
    kernel: &K,
    n: &[Lanes; 3],
    p: Option<&[Lanes; 3]>,
) -> Sums {
    let zero = [[0.0; LANES]; 3];
    let mut sums = Sums { ambient: zero, diffuse: zero, specular: zero };
    // V per lane for a local viewer (zero where undefined: no highlight there).
    let local_v = match (scene.viewer, p) {
        (Viewer::Local(eye), Some(p)) => {
            let mut d = [[0.0; LANES]; 3];
            for i in 0..LANES {
                d[0][i] = eye.x - p[0][i];
                d[1][i] = eye.y - p[1][i];
                d[2][i] = eye.z - p[2][i];
            }
            Some(unit_lanes(&d).1)
        }
        _ => None,
    };
    let v_uniform = match scene.viewer {
        Viewer::Infinite(v) => v,
        Viewer::Local(_) => Vec3::ZERO,
    };
    let mut extra;
    for (idx, light) in scene.lights.iter().enumerate() {
        let prep = match scene.prepared.get(idx) {
            Some(p) => p,
            None => {
                extra = prepare(light, scene.viewer, &scene.material);
                &extra
            }
        };
        let mut ndl = [0.0; LANES];
        let mut lit = [false; LANES];
        let mut base = [0.0; LANES];
        let mut factor = [1.0; LANES];
        let w = match *prep {
            Prepared::Off => continue,
            Prepared::Directional { l, w, half } => {
                for i in 0..LANES {
                    ndl[i] = n[0][i] * l.x + n[1][i] * l.y + n[2][i] * l.z;
                    // Not `ndl > 0`: a NaN N·L must pass the gate to show in the result.
                    lit[i] = ndl[i] > 0.0 || ndl[i].is_nan();
                }
                if scene.specular_on {
                    let l_lanes = [[l.x; LANES], [l.y; LANES], [l.z; LANES]];
                    match (half, &local_v) {
                        (Some((s, inv)), _) if !scene.phong => {
                            for i in 0..LANES {
                                base[i] = (n[0][i] * s.x + n[1][i] * s.y + n[2][i] * s.z) * inv;
                            }
                        }
                        (_, v) => lobe_base(scene.phong, n, &l_lanes, &ndl, v.as_ref(), v_uniform, &mut base),
                    }
                }
                w
            }
            Prepared::Point { at, w, attenuation, spot } => {
                let Some(p) = p else { continue };
                let mut d = [[0.0; LANES]; 3];
                for i in 0..LANES {
                    d[0][i] = at.x - p[0][i];
                    d[1][i] = at.y - p[1][i];
                    d[2][i] = at.z - p[2][i];
                }
                let (dist, l) = unit_lanes(&d);
                for i in 0..LANES {
                    factor[i] =
                        1.0 / (attenuation.constant + dist[i] * (attenuation.linear + dist[i] * attenuation.quadratic));
                }
                if let Some(s) = spot {
                    for i in 0..LANES {
                        factor[i] *= s.factor(Vec3::new(-l[0][i], -l[1][i], -l[2][i]));
                    }
                }
                for i in 0..LANES {
                    ndl[i] = n[0][i] * l[0][i] + n[1][i] * l[1][i] + n[2][i] * l[2][i];
                    lit[i] = (ndl[i] > 0.0 || ndl[i].is_nan()) && factor[i] != 0.0;
                }
                if scene.specular_on {
                    lobe_base(scene.phong, n, &l, &ndl, local_v.as_ref(), v_uniform, &mut base);
                }
                w
            }
        };
        let mut spec = lit;
        if let Some(v) = &local_v {
            // No highlight where V is undefined (the sample is at the eye).
            for i in 0..LANES {
                spec[i] = lit[i] && !(v[0][i] == 0.0 && v[1][i] == 0.0 && v[2][i] == 0.0);
            }
        }
        add_light::<K, FMA>(scene, kernel, &mut sums, &ndl, &factor, &w, &lit, &spec, &mut base);
    }
    sums
}

/// [`block`] for scenes whose lights are all directional, with an infinite viewer: `L`,
/// `V` and `H` are the same for every sample, so the loop over a block is pure
/// arithmetic on `N` with broadcast constants.
#[inline(always)]
fn block_uniform<K: PowerKernel, const FMA: bool>(scene: &Scene<'_>, kernel: &K, n: &[Lanes; 3]) -> Sums {
    let mut dr = [0.0; LANES];
    let mut dg = [0.0; LANES];
    let mut db = [0.0; LANES];
    let mut sr = [0.0; LANES];
    let mut sg = [0.0; LANES];
    let mut sb = [0.0; LANES];
    let v = match scene.viewer {
        Viewer::Infinite(v) => v,
        Viewer::Local(_) => Vec3::ZERO,
    };
    for prep in &scene.prepared[..scene.lights.len()] {
        let Prepared::Directional { l, w, half } = *prep else { continue };
        let (ed, es) = (w.diffuse, w.specular);
        let (s, inv) = half.unwrap_or((Vec3::ZERO, 0.0));
        let mut ndl = [0.0; LANES];
        let mut base = [0.0; LANES];
        for i in 0..LANES {
            ndl[i] = n[0][i] * l.x + n[1][i] * l.y + n[2][i] * l.z;
        }
        // Two loops rather than a select per lane: only one lobe's base is computed.
        if scene.phong {
            for i in 0..LANES {
                let k = 2.0 * ndl[i];
                base[i] = (n[0][i] * k - l.x) * v.x + (n[1][i] * k - l.y) * v.y + (n[2][i] * k - l.z) * v.z;
            }
        } else {
            for i in 0..LANES {
                base[i] = (n[0][i] * s.x + n[1][i] * s.y + n[2][i] * s.z) * inv;
            }
        }
        for i in 0..LANES {
            // No select needed: clamp(N·L) is 0 on the unlit side (adding 0 changes
            // nothing) and NaN for a NaN N·L, which must show in the result.
            let d = ndl[i].clamp(0.0, 1.0);
            dr[i] = mad::<FMA>(ed.r, d, dr[i]);
            dg[i] = mad::<FMA>(ed.g, d, dg[i]);
            db[i] = mad::<FMA>(ed.b, d, db[i]);
        }
        if scene.specular_on {
            kernel.pow_block::<FMA>(&mut base);
            for i in 0..LANES {
                // The gate: no highlight where N·L ≤ 0 (a NaN N·L passes).
                let p = if ndl[i] <= 0.0 { 0.0 } else { base[i] };
                sr[i] = mad::<FMA>(es.r, p, sr[i]);
                sg[i] = mad::<FMA>(es.g, p, sg[i]);
                sb[i] = mad::<FMA>(es.b, p, sb[i]);
            }
        }
    }
    Sums { ambient: [[0.0; LANES]; 3], diffuse: [dr, dg, db], specular: [sr, sg, sb] }
}

/// Loads `len ≤ LANES` samples at `at` into lane arrays (zeros past `len`).
#[inline(always)]
fn load(s: Soa3<'_>, at: usize, len: usize) -> [Lanes; 3] {
    let mut a = [[0.0; LANES]; 3];
    if len == LANES {
        // Constant-size copies: plain vector loads, no memcpy call.
        a[0].copy_from_slice(&s.x[at..at + LANES]);
        a[1].copy_from_slice(&s.y[at..at + LANES]);
        a[2].copy_from_slice(&s.z[at..at + LANES]);
    } else {
        a[0][..len].copy_from_slice(&s.x[at..at + len]);
        a[1][..len].copy_from_slice(&s.y[at..at + len]);
        a[2][..len].copy_from_slice(&s.z[at..at + len]);
    }
    a
}

/// Stores the first `len ≤ LANES` lanes of `o` at `at`.
#[inline(always)]
fn store(out: &mut SoaRgbMut<'_>, o: &[Lanes; 3], at: usize, len: usize) {
    if len == LANES {
        out.r[at..at + LANES].copy_from_slice(&o[0]);
        out.g[at..at + LANES].copy_from_slice(&o[1]);
        out.b[at..at + LANES].copy_from_slice(&o[2]);
    } else {
        out.r[at..at + len].copy_from_slice(&o[0][..len]);
        out.g[at..at + len].copy_from_slice(&o[1][..len]);
        out.b[at..at + len].copy_from_slice(&o[2][..len]);
    }
}

/// The colour slices as three component slices, for [`load`].
fn rgb_as_soa3(c: SoaRgb<'_>) -> Soa3<'_> {
    Soa3 { x: c.r, y: c.g, z: c.b }
}

/// All blocks; the last one padded with zero normals (unlit) and stored partially.
#[inline(always)]
pub(super) fn blocks<K: PowerKernel, const FMA: bool>(
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    mut out: SoaRgbMut<'_>,
) {
    let total = out.r.len();
    let mut at = 0;
    while at < total {
        let len = LANES.min(total - at);
        let n = normalize_lanes::<FMA>(&load(samples.normals, at, len));
        let albedo = Albedo {
            diffuse: samples.diffuse.map(|c| load(rgb_as_soa3(c), at, len)),
            specular: samples.specular.map(|c| load(rgb_as_soa3(c), at, len)),
        };
        let mut sums = if scene.uniform {
            block_uniform::<K, FMA>(scene, kernel, &n)
        } else {
            let p = samples.positions.map(|p| load(p, at, len));
            block::<K, FMA>(scene, kernel, &n, p.as_ref())
        };
        let o = sums.total(scene, &albedo);
        store(&mut out, &o, at, len);
        at += len;
    }
}

/// The block loop compiled per CPU target, chosen at run time with `std`.
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "aarch64+neon",
))]
fn dispatch<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: Samples<'_>, out: SoaRgbMut<'_>) {
    if multiversion::target::target_cfg_f!(target_feature = "fma") {
        blocks::<K, true>(scene, kernel, samples, out);
    } else {
        blocks::<K, false>(scene, kernel, samples, out);
    }
}

/// Runs the loop `which` asks for, or the best one (lengths already checked by the caller);
/// `false` if `which` was not available and the best one ran instead.
pub(super) fn run<K: PowerKernel>(
    which: super::Loop,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> bool {
    use super::Loop;
    // Uniform scenes on AVX-512 or AVX2 + FMA take the hand-written loop, two registers of
    // samples per iteration on both (measured best; see docs/performance.md).
    #[cfg(target_arch = "x86_64")]
    if scene.uniform && which != Loop::Portable {
        if which == Loop::Auto
            && let Some(v4) = pulp::x86::V4::try_new()
        {
            super::uniform::uniform::<_, 2, K>(v4, scene, kernel, samples, out);
            return true;
        }
        if let Some(v3) = pulp::x86::V3::try_new() {
            super::uniform::uniform::<_, 2, K>(v3, scene, kernel, samples, out);
            return true;
        }
    }
    dispatch(scene, kernel, samples, out);
    match which {
        Loop::Auto | Loop::Portable => true,
        Loop::Avx2 => false,
    }
}
