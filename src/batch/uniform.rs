//! The batch path's hand-written vector loop for *uniform* scenes: every light directional
//! and the viewer infinite, so `L`, `V` and `H` are broadcast constants and a sample costs
//! only arithmetic on its own normal. Written once over the [`Isa`] vocabulary and compiled
//! for AVX-512 (16 lanes) and AVX2 + FMA (8 lanes).
//!
//! Why by hand: the portable block loop of [`simd`](super::simd) is auto-vectorised, and
//! `perf annotate` showed LLVM keeping lane arrays on the stack between steps and running
//! the power's squarings as one serial chain per block. Here every value stays in a
//! register, `U` registers of samples go through each iteration so that their dependency
//! chains overlap, and the work per sample is cut:
//! - `1/‖N‖` is the hardware's approximate reciprocal square root (`vrsqrt14ps`, relative
//!   error ≤ 2⁻¹⁴; `vrsqrtps`, ≤ 1.5·2⁻¹²) and one Newton step
//!   `y ← y·(3/2 − (‖N‖²/2)·y²)`, which squares the error: (3/2)·2⁻²⁸ ≈ 5.6e-9, resp.
//!   ≈ 2.0e-7, plus rounding; a few ulp, as the portable path's bit-level guess and three
//!   steps;
//! - `N` itself is never normalised: `N̂·L = (N·L)·(1/‖N‖)`, `N̂·H = (N·H)·(1/‖N‖)` with `H`
//!   unit (worked out once per light), and Phong's `R·V = 2(N̂·L)(N̂·V) − L·V`, which is
//!   `reflect(−L, N̂)·V` for a unit `N̂` without forming `R`;
//! - each light carries `kd ⊙ colour` and `ks ⊙ colour`, and the sum starts from the ambient
//!   term, so a light costs six FMAs and there is no final pass;
//! - the [`Integer`](crate::power::Integer) and [`IntegerWide`](crate::power::IntegerWide)
//!   kernels are inlined as vector code (found through the hidden
//!   [`PowerKernel::shape`]); every other kernel runs its own `pow_block` on the lanes.
//!
//! Samples with a zero, tiny, huge or NaN normal are redone one at a time by the portable
//! loop, which treats them exactly as the scalar path does; so every `N·L` and base kept
//! from this loop is finite and no NaN needs carrying. The tail of a slice is padded to a
//! whole iteration and goes through the same code, so each sample's result depends on its own
//! inputs only, never on where a slice is split (`tests/threads.rs` checks that bit for bit).
//!
//! Safe code only: the intrinsics are called through [`pulp`]'s `V4` / `V3` tokens (see
//! [`isa`](super::isa)). Every function here is `#[inline(always)]`, so that all of it is
//! compiled inside the token's `vectorize`, with the features enabled, in a default build and
//! under `-C target-cpu=native` alike.

#![allow(clippy::needless_range_loop, reason = "the loops over U index several register arrays in step")]

use glam::Vec3;

use super::isa::Isa;
use super::scene::{Prepared, Scene, TINY};
use super::simd::blocks;
use super::{Samples, Soa3, SoaRgb, SoaRgbMut};
use crate::Viewer;
use crate::power::{PowerKernel, Shape};

/// The largest number of samples per iteration (`W·U`), for the tail's buffers.
const MAX_STEP: usize = 32;

/// From this many samples (1.5 MB in and out) the outputs are aligned to cache lines first:
/// measured on 64 M samples, 0.95–1.01× the `memcpy` floor aligned against 1.20–1.29×
/// unaligned (two A/B pairs); in-cache tiles gain nothing from it.
const STREAMING: usize = 1 << 16;

/// Which power the loop inlines (a const parameter, so each loop is compiled for one).
const POW_INTEGER: u8 = 0;
const POW_INTEGER_WIDE: u8 = 1;
const POW_OPAQUE: u8 = 2;

/// One directional light as the loop reads it.
#[derive(Clone, Copy)]
struct Dir {
    /// `L` (unit).
    l: [f32; 3],
    /// `H` (unit), or 0 where `L = −V` (then the base is 0, as in the portable path).
    h: [f32; 3],
    /// `L·V`, for Phong's `R·V`.
    lv: f32,
    /// `wd · spot factor`: the diffuse term's weight per channel.
    ed: [f32; 3],
    /// `ws · spot factor`: the highlight's weight per channel.
    es: [f32; 3],
}

const OFF: Dir = Dir { l: [0.0; 3], h: [0.0; 3], lv: 0.0, ed: [0.0; 3], es: [0.0; 3] };

/// Shades a uniform scene (`scene.uniform`) with `kernel`, `U` registers of samples per
/// iteration, on a CPU that has `I` (the token proves it).
pub(super) fn uniform<I: Isa, const U: usize, K: PowerKernel>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) {
    const { assert!(I::W * U <= MAX_STEP && (I::W * U).is_multiple_of(16), "whole 16-lane blocks per iteration") };
    if samples.diffuse.is_some() || samples.specular.is_some() {
        by_shape::<I, U, K, true>(isa, scene, kernel, samples, out);
    } else {
        by_shape::<I, U, K, false>(isa, scene, kernel, samples, out);
    }
}

/// [`uniform`] for the kernel's [`Shape`], with per-sample albedo (`A`) or without.
#[inline(always)]
fn by_shape<I: Isa, const U: usize, K: PowerKernel, const A: bool>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) {
    match kernel.shape() {
        Shape::Integer { n, below } => run::<I, U, K, POW_INTEGER, A>(isa, scene, kernel, (n, below), samples, out),
        Shape::IntegerWide { n, below } => {
            run::<I, U, K, POW_INTEGER_WIDE, A>(isa, scene, kernel, (n, below), samples, out);
        }
        Shape::Opaque => run::<I, U, K, POW_OPAQUE, A>(isa, scene, kernel, (0, 0.0), samples, out),
    }
}

/// `a·x + b·y + c·z` per lane.
#[inline(always)]
fn dot<I: Isa>(isa: I, x: I::F, y: I::F, z: I::F, d: [f32; 3]) -> I::F {
    isa.fmadd(x, isa.splat(d[0]), isa.fmadd(y, isa.splat(d[1]), isa.mul(z, isa.splat(d[2]))))
}

/// `x^n` for every element by repeated squaring over the bits of `n`, with `mul` the
/// element's product (one register, or a pair of f64 registers); the multiplication by 1 for
/// the lowest set bit is skipped. `None` for `n = 0`.
#[inline(always)]
fn square_and_multiply<T: Copy, const U: usize>(mut x: [T; U], n: u32, mul: impl Fn(T, T) -> T) -> Option<[T; U]> {
    let mut acc: Option<[T; U]> = None;
    let mut m = n;
    while m != 0 {
        if m & 1 != 0 {
            acc = Some(match acc {
                None => x,
                Some(mut a) => {
                    for u in 0..U {
                        a[u] = mul(a[u], x[u]);
                    }
                    a
                }
            });
        }
        m >>= 1;
        if m != 0 {
            for u in 0..U {
                x[u] = mul(x[u], x[u]);
            }
        }
    }
    acc
}

/// `clamp(x, 0, 1)^n` for the kernel selected by `P` (finite `x`).
#[inline(always)]
fn pow<I: Isa, const U: usize, K: PowerKernel, const P: u8>(
    isa: I,
    kernel: &K,
    (n, below): (u32, f32),
    x: [I::F; U],
) -> [I::F; U] {
    if P == POW_OPAQUE {
        // The kernel's own block code, one 16-lane block at a time (one AVX-512 register, or
        // two AVX2 ones): W·U is a multiple of 16 for both, so every move is fixed-size.
        let per = 16 / I::W;
        let mut r = x;
        for g in 0..U / per {
            let mut b = [0.0_f32; 16];
            for j in 0..per {
                isa.store(&mut b[j * I::W..], x[g * per + j]);
            }
            kernel.pow_block::<true>(&mut b);
            for j in 0..per {
                r[g * per + j] = isa.load(&b[j * I::W..]);
            }
        }
        return r;
    }
    // Clamp and flush in one: x ≥ below (> 0 for n > 0) → min(x, 1), else 0. For n = 0,
    // below = 0 and the result is 1 whatever the base.
    let mut c = x;
    for u in 0..U {
        c[u] = isa.keep(isa.ge(x[u], isa.splat(below)), isa.min(x[u], isa.splat(1.0)));
    }
    if P == POW_INTEGER {
        return square_and_multiply(c, n, |a, b| isa.mul(a, b)).unwrap_or([isa.splat(1.0); U]);
    }
    // f64: each register widened to two, squared and multiplied, rounded once.
    let mut wide = [isa.widen(c[0]); U];
    for u in 0..U {
        wide[u] = isa.widen(c[u]);
    }
    match square_and_multiply(wide, n, |a, b| [isa.mul_d(a[0], b[0]), isa.mul_d(a[1], b[1])]) {
        Some(p) => {
            for u in 0..U {
                c[u] = isa.narrow(p[u]);
            }
            c
        }
        None => [isa.splat(1.0); U], // n = 0
    }
}

/// The sub-slices `at..at + len` of the inputs and outputs.
fn part<'a>(s: Samples<'a>, out: &'a mut SoaRgbMut<'_>, at: usize, len: usize) -> (Samples<'a>, SoaRgbMut<'a>) {
    let r = at..at + len;
    (s.slice(r.clone()), SoaRgbMut { r: &mut out.r[r.clone()], g: &mut out.g[r.clone()], b: &mut out.b[r] })
}

/// What every block reads: the lights and the material, as broadcast scalars.
struct Ctx<'d> {
    dirs: &'d [Dir],
    ambient: [f32; 3],
    specular_on: bool,
    phong: bool,
    v: [f32; 3],
    pw: (u32, f32),
}

/// Shades `U` registers of samples: the RGB registers, and per register a mask of the lanes
/// whose normal was ordinary (`TINY ≤ ‖N‖² < ∞`); the other lanes hold garbage and are redone
/// by the caller. Each lane's result depends on that lane's normal alone.
#[inline(always)]
fn block<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    kernel: &K,
    [nx, ny, nz]: [[I::F; U]; 3],
    albedo: &[[[I::F; U]; 3]; 2],
) -> ([[I::F; U]; 3], [u32; U]) {
    let zero = isa.splat(0.0);
    let mut inv = [zero; U];
    let mut fine = [0; U];
    for u in 0..U {
        let l2 = isa.fmadd(nx[u], nx[u], isa.fmadd(ny[u], ny[u], isa.mul(nz[u], nz[u])));
        // TINY ≤ ‖N‖² < ∞ (false for NaN); the other lanes go to the portable loop.
        fine[u] = isa.bits(isa.and(isa.ge(l2, isa.splat(TINY)), isa.lt(l2, isa.splat(f32::INFINITY))));
        let y = isa.rsqrt_approx(l2);
        let h = isa.mul(l2, isa.splat(0.5));
        inv[u] = isa.mul(y, isa.fnmadd(isa.mul(h, y), y, isa.splat(1.5)));
    }
    let mut ndv = [zero; U];
    if ctx.specular_on && ctx.phong {
        for u in 0..U {
            ndv[u] = isa.mul(dot(isa, nx[u], ny[u], nz[u], ctx.v), inv[u]);
        }
    }
    // Without albedo, accumulated straight into the output from the ambient term; with it,
    // the diffuse and specular sums apart, each multiplied by its albedo at the end.
    let amb = [[isa.splat(ctx.ambient[0]); U], [isa.splat(ctx.ambient[1]); U], [isa.splat(ctx.ambient[2]); U]];
    let mut rgb = if A { [[zero; U]; 3] } else { amb };
    let mut spec = [[zero; U]; 3];
    for d in ctx.dirs {
        let mut ndl = [zero; U];
        let mut base = [zero; U];
        for u in 0..U {
            ndl[u] = isa.mul(dot(isa, nx[u], ny[u], nz[u], d.l), inv[u]);
            let c = isa.min(isa.max(ndl[u], zero), isa.splat(1.0));
            for (ch, w) in rgb.iter_mut().zip(d.ed) {
                ch[u] = isa.fmadd(isa.splat(w), c, ch[u]);
            }
            if ctx.specular_on {
                base[u] = if ctx.phong {
                    isa.fmsub(isa.mul(ndl[u], isa.splat(2.0)), ndv[u], isa.splat(d.lv))
                } else {
                    isa.mul(dot(isa, nx[u], ny[u], nz[u], d.h), inv[u])
                };
            }
        }
        if ctx.specular_on {
            let p = pow::<I, U, K, P>(isa, kernel, ctx.pw, base);
            for u in 0..U {
                // The gate: no highlight where N·L ≤ 0.
                let p = isa.keep(isa.gt(ndl[u], zero), p[u]);
                for (ch, w) in (if A { &mut spec } else { &mut rgb }).iter_mut().zip(d.es) {
                    ch[u] = isa.fmadd(isa.splat(w), p, ch[u]);
                }
            }
        }
    }
    if A {
        for c in 0..3 {
            for u in 0..U {
                rgb[c][u] = isa.fmadd(spec[c][u], albedo[1][c][u], isa.fmadd(rgb[c][u], albedo[0][c][u], amb[c][u]));
            }
        }
    }
    (rgb, fine)
}

/// Redoes, one sample at a time through the portable loop, the samples among the `len` at
/// `at` whose normal was not ordinary (`fine` bit clear).
#[inline(never)]
#[cold]
#[allow(clippy::too_many_arguments, reason = "the loop's state, passed to its cold path")]
fn redo_odd<K: PowerKernel, const U: usize>(
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: &mut SoaRgbMut<'_>,
    at: usize,
    len: usize,
    fine: [u32; U],
    w: usize,
) {
    for i in 0..len {
        if fine[i / w] & (1 << (i % w)) == 0 {
            let (s, o) = part(samples, out, at + i, 1);
            blocks::<K, false>(scene, kernel, s, o);
        }
    }
}

/// Prepares the lights once, then runs the loop over the whole iterations and the padded tail.
#[inline(always)]
fn run<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    pw: (u32, f32),
    samples: Samples<'_>,
    mut out: SoaRgbMut<'_>,
) {
    let v = match scene.viewer {
        Viewer::Infinite(v) => v,
        Viewer::Local(_) => Vec3::ZERO,
    };
    let mut dirs = [OFF; 16];
    let mut count = 0;
    for p in scene.prepared.iter().take(scene.lights.len()) {
        if let Prepared::Directional { l, w, half } = *p {
            let (s, inv) = half.unwrap_or((Vec3::ZERO, 0.0));
            let (ed, es) = (w.diffuse, w.specular);
            dirs[count] =
                Dir { l: l.into(), h: (s * inv).into(), lv: l.dot(v), ed: [ed.r, ed.g, ed.b], es: [es.r, es.g, es.b] };
            count += 1;
        }
    }
    let rgb = |c: crate::Rgb| [c.r, c.g, c.b];
    let ctx = Ctx {
        dirs: &dirs[..count],
        ambient: rgb(scene.ambient),
        specular_on: scene.specular_on,
        phong: scene.phong,
        v: v.into(),
        pw,
    };
    let step = I::W * U;
    let total = out.r.len();
    // Slices too long to stay in cache: peel samples until the red output starts on a
    // 64-byte line (the three outputs of one allocation pattern usually share the offset),
    // so that whole-register stores fill whole cache lines on their way to memory.
    let head = if total >= STREAMING { ((16 - (out.r.as_ptr() as usize / 4) % 16) % 16).min(total) } else { 0 };
    padded::<I, U, K, P, A>(isa, &ctx, scene, kernel, samples, &mut out, 0, head);
    let full = head + (total - head) / step * step;
    let (s, o) = part(samples, &mut out, head, full - head);
    isa.vectorize(Steps::<I, U, K, P, A> { isa, ctx: &ctx, scene, kernel, samples: s, out: o });
    padded::<I, U, K, P, A>(isa, &ctx, scene, kernel, samples, &mut out, full, total - full);
}

/// The `len < W·U` samples at `at` through the same code, padded with N = +z (an ordinary
/// normal) and albedo 1.
#[inline(always)]
#[allow(clippy::too_many_arguments, reason = "the loop's state")]
fn padded<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: &mut SoaRgbMut<'_>,
    at: usize,
    len: usize,
) {
    if len == 0 {
        return;
    }
    let step = I::W * U;
    let r = at..at + len;
    let normals = samples.normals;
    let mut n = [[0.0_f32; MAX_STEP], [0.0; MAX_STEP], [1.0; MAX_STEP]];
    n[0][..len].copy_from_slice(&normals.x[r.clone()]);
    n[1][..len].copy_from_slice(&normals.y[r.clone()]);
    n[2][..len].copy_from_slice(&normals.z[r.clone()]);
    let mut alb = [[[1.0_f32; MAX_STEP]; 3]; 2];
    for (a, given) in alb.iter_mut().zip([samples.diffuse, samples.specular]) {
        if let Some(c) = given {
            a[0][..len].copy_from_slice(&c.r[r.clone()]);
            a[1][..len].copy_from_slice(&c.g[r.clone()]);
            a[2][..len].copy_from_slice(&c.b[r.clone()]);
        }
    }
    let [ad, asp] = &alb;
    let padded = Samples {
        normals: Soa3 { x: &n[0][..step], y: &n[1][..step], z: &n[2][..step] },
        positions: None,
        diffuse: samples.diffuse.map(|_| SoaRgb { r: &ad[0][..step], g: &ad[1][..step], b: &ad[2][..step] }),
        specular: samples.specular.map(|_| SoaRgb { r: &asp[0][..step], g: &asp[1][..step], b: &asp[2][..step] }),
    };
    let [mut rr, mut g, mut b] = [[0.0_f32; MAX_STEP]; 3];
    isa.vectorize(Steps::<I, U, K, P, A> {
        isa,
        ctx,
        scene,
        kernel,
        samples: padded,
        out: SoaRgbMut { r: &mut rr[..step], g: &mut g[..step], b: &mut b[..step] },
    });
    out.r[r.clone()].copy_from_slice(&rr[..len]);
    out.g[r.clone()].copy_from_slice(&g[..len]);
    out.b[r].copy_from_slice(&b[..len]);
}

/// One call of [`whole_steps`], run by the token's `vectorize` with the features enabled
/// (everything it calls is `#[inline(always)]`; each `(I, U, K, P, A)` gets one copy of the
/// loop).
struct Steps<'a, 'c, 's, 'o, I, const U: usize, K, const P: u8, const A: bool> {
    isa: I,
    ctx: &'a Ctx<'c>,
    scene: &'a Scene<'c>,
    kernel: &'a K,
    samples: Samples<'s>,
    out: SoaRgbMut<'o>,
}

impl<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool> pulp::NullaryFnOnce
    for Steps<'_, '_, '_, '_, I, U, K, P, A>
{
    type Output = ();
    #[inline(always)]
    fn call(self) {
        whole_steps::<I, U, K, P, A>(self.isa, self.ctx, self.scene, self.kernel, self.samples, self.out);
    }
}

/// `W` values of `c` at `i`, or 1 where `c` is not given.
#[inline(always)]
fn load_or_one<I: Isa>(isa: I, c: Option<&[f32]>, i: usize) -> I::F {
    match c {
        Some(c) => isa.load(&c[i..]),
        None => isa.splat(1.0),
    }
}

/// The loop over a multiple of `W·U` samples.
#[inline(always)]
fn whole_steps<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) {
    let zero = isa.splat(0.0);
    let step = I::W * U;
    let all = if I::W == 32 { u32::MAX } else { (1 << I::W) - 1 };
    // All slices cut to one length, so the compiler can drop the bounds checks.
    let len = out.r.len();
    let samples = samples.slice(0..len);
    let normals = samples.normals;
    let mut out = SoaRgbMut { r: &mut out.r[..len], g: &mut out.g[..len], b: &mut out.b[..len] };
    let mut at = 0;
    while at + step <= len {
        let mut n = [[zero; U]; 3];
        let mut albedo = [[[zero; U]; 3]; 2];
        for u in 0..U {
            let i = at + u * I::W;
            n[0][u] = isa.load(&normals.x[i..]);
            n[1][u] = isa.load(&normals.y[i..]);
            n[2][u] = isa.load(&normals.z[i..]);
            if A {
                for (a, given) in albedo.iter_mut().zip([samples.diffuse, samples.specular]) {
                    a[0][u] = load_or_one(isa, given.map(|c| c.r), i);
                    a[1][u] = load_or_one(isa, given.map(|c| c.g), i);
                    a[2][u] = load_or_one(isa, given.map(|c| c.b), i);
                }
            }
        }
        let (o, fine) = block::<I, U, K, P, A>(isa, ctx, kernel, n, &albedo);
        for u in 0..U {
            let i = at + u * I::W;
            isa.store(&mut out.r[i..], o[0][u]);
            isa.store(&mut out.g[i..], o[1][u]);
            isa.store(&mut out.b[i..], o[2][u]);
        }
        if fine != [all; U] {
            redo_odd::<K, U>(scene, kernel, samples, &mut out, at, step, fine, I::W);
        }
        at += step;
    }
}
