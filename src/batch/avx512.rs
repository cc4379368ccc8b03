//! The batch path's hand-written AVX-512 loop for *uniform* scenes: every light directional
//! and the viewer infinite, so `L`, `V` and `H` are broadcast constants and a sample costs
//! only arithmetic on its own normal.
//!
//! Why by hand: the portable block loop of [`simd`](super::simd) is auto-vectorised, and
//! `perf annotate` showed LLVM keeping lane arrays on the stack between steps and running
//! the power's squarings as one serial chain per block. Here every value stays in a `zmm`
//! register, two blocks of 16 samples go through each iteration so that their dependency
//! chains overlap, and the work per sample is cut:
//! - `1/‖N‖` is `vrsqrt14ps` (relative error ≤ 2⁻¹⁴) and one Newton step
//!   `y ← y·(3/2 − (‖N‖²/2)·y²)`, which squares the error: (3/2)·2⁻²⁸ ≈ 5.6e-9 plus rounding,
//!   a few ulp, as the portable path's bit-level guess and three steps;
//! - `N` itself is never normalised: `N̂·L = (N·L)·(1/‖N‖)`, `N̂·H = (N·H)·(1/‖N‖)` with `H`
//!   unit (worked out once per light), and Phong's `R·V = 2(N̂·L)(N̂·V) − L·V`, which is
//!   `reflect(−L, N̂)·V` for a unit `N̂` without forming `R`;
//! - the [`Integer`](crate::power::Integer) and [`IntegerWide`](crate::power::IntegerWide)
//!   kernels are inlined as vector code (found through the hidden
//!   [`PowerKernel::shape`]); every other kernel runs its own `pow_block` on the register's
//!   16 lanes.
//!
//! Samples with a zero, tiny, huge or NaN normal are redone one at a time by the portable
//! loop, which treats them exactly as the scalar path does; so every `N·L` and base kept
//! from this loop is finite and no NaN needs carrying. The tail of fewer than 32 samples is
//! padded and goes through the same code, so each sample's result depends on its own inputs
//! only, never on where a slice is split (`tests/threads.rs` checks that bit for bit).
//!
//! Safe code only: the intrinsics are called through [`pulp`]'s `V4` token, whose methods are
//! safe because the token can only exist on a CPU with AVX-512 (`V4::try_new` detects it at
//! run time, or at compile time without `std`), and `V4::vectorize` compiles the loop with
//! those features enabled, in a default build and under `-C target-cpu=native` alike;
//! `bytemuck` (re-exported by pulp) casts between `[f32; 16]` and `__m512`. Every function
//! here is `#[inline(always)]` so that it is compiled inside that context.

#![allow(clippy::needless_range_loop, reason = "the loops over U index several register arrays in step")]

use core::arch::x86_64::{__m512, __m512d, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LT_OQ};

use pulp::bytemuck::cast;
use pulp::x86::V4;

use glam::Vec3;

use super::simd::{Prepared, Scene, TINY, blocks};
use super::{Soa3, SoaRgbMut};
use crate::Viewer;
use crate::power::{PowerKernel, Shape};

/// Lanes per register.
const W: usize = 16;
/// Registers (blocks of 16 samples) per iteration: two independent chains keep both FMA
/// ports busy while one block waits on a multiply's latency.
const U: usize = 2;
/// Samples per iteration.
const STEP: usize = W * U;

type V = [__m512; U];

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
    /// `kd ⊙ colour · spot factor`: the diffuse term's weight per channel.
    ed: [f32; 3],
    /// `ks ⊙ colour · spot factor`: the highlight's weight per channel.
    es: [f32; 3],
}

const OFF: Dir = Dir { l: [0.0; 3], h: [0.0; 3], lv: 0.0, ed: [0.0; 3], es: [0.0; 3] };

/// Shades a uniform scene (`scene.uniform`) with `kernel`, on a CPU with AVX-512 (the
/// token proves it).
pub(super) fn uniform<K: PowerKernel>(simd: V4, scene: &Scene<'_>, kernel: &K, normals: Soa3<'_>, out: SoaRgbMut<'_>) {
    match kernel.shape() {
        Shape::Integer { n, below } => run::<K, POW_INTEGER>(simd, scene, kernel, (n, below), normals, out),
        Shape::IntegerWide { n, below } => run::<K, POW_INTEGER_WIDE>(simd, scene, kernel, (n, below), normals, out),
        Shape::Opaque => run::<K, POW_OPAQUE>(simd, scene, kernel, (0, 0.0), normals, out),
    }
}

/// One call of [`whole_steps`], run by `V4::vectorize` with the AVX-512 features enabled
/// (everything it calls is `#[inline(always)]`, so all of it is compiled for them; each
/// `(K, P)` gets one copy of the loop).
struct Steps<'a, 'c, 'n, 'o, K, const P: u8> {
    simd: V4,
    ctx: &'a Ctx<'c>,
    scene: &'a Scene<'c>,
    kernel: &'a K,
    normals: Soa3<'n>,
    out: SoaRgbMut<'o>,
}

impl<K: PowerKernel, const P: u8> pulp::NullaryFnOnce for Steps<'_, '_, '_, '_, K, P> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        whole_steps::<K, P>(self.simd, self.ctx, self.scene, self.kernel, self.normals, self.out);
    }
}

#[inline(always)]
fn load(s: &[f32]) -> __m512 {
    let a: [f32; W] = s[..W].try_into().unwrap_or([0.0; W]);
    cast(a)
}

#[inline(always)]
fn store(s: &mut [f32], v: __m512) {
    s[..W].copy_from_slice(&cast::<__m512, [f32; W]>(v));
}

#[inline(always)]
fn splat(simd: V4, x: f32) -> __m512 {
    simd.avx512f._mm512_set1_ps(x)
}

/// `a·x + b·y + c·z` per lane.
#[inline(always)]
fn dot(simd: V4, x: __m512, y: __m512, z: __m512, d: [f32; 3]) -> __m512 {
    simd.avx512f._mm512_fmadd_ps(
        x,
        splat(simd, d[0]),
        simd.avx512f._mm512_fmadd_ps(y, splat(simd, d[1]), simd.avx512f._mm512_mul_ps(z, splat(simd, d[2]))),
    )
}

/// `x^n` by repeated squaring over the bits of `n`, `x` already clamped: the multiplication
/// by 1 for the lowest set bit is skipped.
#[inline(always)]
fn square_and_multiply(simd: V4, mut c: V, n: u32) -> V {
    let mut acc = [splat(simd, 1.0); U];
    let mut first = true;
    let mut m = n;
    while m != 0 {
        if m & 1 != 0 {
            for u in 0..U {
                acc[u] = if first { c[u] } else { simd.avx512f._mm512_mul_ps(acc[u], c[u]) };
            }
            first = false;
        }
        m >>= 1;
        if m != 0 {
            for u in 0..U {
                c[u] = simd.avx512f._mm512_mul_ps(c[u], c[u]);
            }
        }
    }
    acc
}

/// The same in f64: each register widened to two, squared and multiplied, rounded once.
#[inline(always)]
fn square_and_multiply_wide(simd: V4, c: V, n: u32) -> V {
    let mut lo: [__m512d; U] = [simd.avx512f._mm512_cvtps_pd(simd.avx512f._mm512_castps512_ps256(c[0])); U];
    let mut hi: [__m512d; U] = lo;
    for u in 0..U {
        lo[u] = simd.avx512f._mm512_cvtps_pd(simd.avx512f._mm512_castps512_ps256(c[u]));
        hi[u] = simd.avx512f._mm512_cvtps_pd(simd.avx512dq._mm512_extractf32x8_ps::<1>(c[u]));
    }
    let mut acc_lo = lo;
    let mut acc_hi = hi;
    let mut first = true;
    let mut m = n;
    while m != 0 {
        if m & 1 != 0 {
            for u in 0..U {
                if first {
                    (acc_lo[u], acc_hi[u]) = (lo[u], hi[u]);
                } else {
                    acc_lo[u] = simd.avx512f._mm512_mul_pd(acc_lo[u], lo[u]);
                    acc_hi[u] = simd.avx512f._mm512_mul_pd(acc_hi[u], hi[u]);
                }
            }
            first = false;
        }
        m >>= 1;
        if m != 0 {
            for u in 0..U {
                lo[u] = simd.avx512f._mm512_mul_pd(lo[u], lo[u]);
                hi[u] = simd.avx512f._mm512_mul_pd(hi[u], hi[u]);
            }
        }
    }
    let mut r = c;
    for u in 0..U {
        r[u] = if first {
            splat(simd, 1.0) // n = 0
        } else {
            simd.avx512dq._mm512_insertf32x8::<1>(
                simd.avx512f._mm512_castps256_ps512(simd.avx512f._mm512_cvtpd_ps(acc_lo[u])),
                simd.avx512f._mm512_cvtpd_ps(acc_hi[u]),
            )
        };
    }
    r
}

/// `clamp(x, 0, 1)^n` for the kernel selected by `P` (finite `x`).
#[inline(always)]
fn pow<K: PowerKernel, const P: u8>(simd: V4, kernel: &K, (n, below): (u32, f32), x: V) -> V {
    if P == POW_OPAQUE {
        let mut r = x;
        for u in 0..U {
            let mut a: [f32; W] = cast(x[u]);
            kernel.pow_block::<true>(&mut a);
            r[u] = cast(a);
        }
        return r;
    }
    // clamp and flush in one: x ≥ below (> 0 for n > 0) → min(x, 1), else 0. For n = 0,
    // below = 0 and the result is 1 whatever the base.
    let mut c = x;
    for u in 0..U {
        let keep = simd.avx512f._mm512_cmp_ps_mask::<_CMP_GE_OQ>(x[u], splat(simd, below));
        c[u] = simd.avx512f._mm512_maskz_min_ps(keep, x[u], splat(simd, 1.0));
    }
    if P == POW_INTEGER { square_and_multiply(simd, c, n) } else { square_and_multiply_wide(simd, c, n) }
}

/// The sub-slices `at..at + len` of the inputs and outputs.
fn part<'a>(n: Soa3<'a>, out: &'a mut SoaRgbMut<'_>, at: usize, len: usize) -> (Soa3<'a>, SoaRgbMut<'a>) {
    let r = at..at + len;
    (
        Soa3 { x: &n.x[r.clone()], y: &n.y[r.clone()], z: &n.z[r.clone()] },
        SoaRgbMut { r: &mut out.r[r.clone()], g: &mut out.g[r.clone()], b: &mut out.b[r] },
    )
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

/// Shades `STEP` samples: the RGB registers, and per register a mask of the lanes whose
/// normal was ordinary (`TINY ≤ ‖N‖² < ∞`); the other lanes hold garbage and are redone by
/// the caller. Each lane's result depends on that lane's normal alone, so results do not
/// depend on where a slice is split.
#[inline(always)]
fn block<K: PowerKernel, const P: u8>(simd: V4, ctx: &Ctx<'_>, kernel: &K, [nx, ny, nz]: [V; 3]) -> ([V; 3], [u16; U]) {
    let zero = simd.avx512f._mm512_setzero_ps();
    let mut inv = [zero; U];
    let mut fine = [0; U];
    for u in 0..U {
        let l2 = simd.avx512f._mm512_fmadd_ps(
            nx[u],
            nx[u],
            simd.avx512f._mm512_fmadd_ps(ny[u], ny[u], simd.avx512f._mm512_mul_ps(nz[u], nz[u])),
        );
        // TINY ≤ ‖N‖² < ∞ (false for NaN); the other lanes go to the portable loop.
        fine[u] = simd.avx512f._mm512_cmp_ps_mask::<_CMP_GE_OQ>(l2, splat(simd, TINY))
            & simd.avx512f._mm512_cmp_ps_mask::<_CMP_LT_OQ>(l2, splat(simd, f32::INFINITY));
        let y = simd.avx512f._mm512_rsqrt14_ps(l2);
        let h = simd.avx512f._mm512_mul_ps(l2, splat(simd, 0.5));
        inv[u] = simd
            .avx512f
            ._mm512_mul_ps(y, simd.avx512f._mm512_fnmadd_ps(simd.avx512f._mm512_mul_ps(h, y), y, splat(simd, 1.5)));
    }
    let mut ndv = [zero; U];
    if ctx.specular_on && ctx.phong {
        for u in 0..U {
            ndv[u] = simd.avx512f._mm512_mul_ps(dot(simd, nx[u], ny[u], nz[u], ctx.v), inv[u]);
        }
    }
    // Accumulated straight into the output, from the ambient term: `kd` and `ks` are folded
    // into each light's weights, so a light costs 6 FMAs and no final pass is needed.
    let mut rgb =
        [[splat(simd, ctx.ambient[0]); U], [splat(simd, ctx.ambient[1]); U], [splat(simd, ctx.ambient[2]); U]];
    for d in ctx.dirs {
        let mut ndl = [zero; U];
        let mut base = [zero; U];
        for u in 0..U {
            ndl[u] = simd.avx512f._mm512_mul_ps(dot(simd, nx[u], ny[u], nz[u], d.l), inv[u]);
            let c = simd.avx512f._mm512_min_ps(simd.avx512f._mm512_max_ps(ndl[u], zero), splat(simd, 1.0));
            for (ch, w) in rgb.iter_mut().zip(d.ed) {
                ch[u] = simd.avx512f._mm512_fmadd_ps(splat(simd, w), c, ch[u]);
            }
            if ctx.specular_on {
                base[u] = if ctx.phong {
                    simd.avx512f._mm512_fmsub_ps(
                        simd.avx512f._mm512_mul_ps(ndl[u], splat(simd, 2.0)),
                        ndv[u],
                        splat(simd, d.lv),
                    )
                } else {
                    simd.avx512f._mm512_mul_ps(dot(simd, nx[u], ny[u], nz[u], d.h), inv[u])
                };
            }
        }
        if ctx.specular_on {
            let p = pow::<K, P>(simd, kernel, ctx.pw, base);
            for u in 0..U {
                // The gate: no highlight where N·L ≤ 0.
                let lit = simd.avx512f._mm512_cmp_ps_mask::<_CMP_GT_OQ>(ndl[u], zero);
                let p = simd.avx512f._mm512_maskz_mov_ps(lit, p[u]);
                for (ch, w) in rgb.iter_mut().zip(d.es) {
                    ch[u] = simd.avx512f._mm512_fmadd_ps(splat(simd, w), p, ch[u]);
                }
            }
        }
    }
    (rgb, fine)
}

/// Redoes, one sample at a time through the portable loop, the lanes of the `len` samples at
/// `at` whose normal was not ordinary.
#[inline(never)]
#[cold]
fn redo_odd<K: PowerKernel>(
    scene: &Scene<'_>,
    kernel: &K,
    normals: Soa3<'_>,
    out: &mut SoaRgbMut<'_>,
    at: usize,
    len: usize,
    fine: [u16; U],
) {
    for i in 0..len {
        if fine[i / W] & (1 << (i % W)) == 0 {
            let (n, o) = part(normals, out, at + i, 1);
            blocks::<K, false>(scene, kernel, n, None, o);
        }
    }
}

#[inline(always)]
/// Prepares the lights once, then runs the loop over the whole blocks and the padded tail.
fn run<K: PowerKernel, const P: u8>(
    simd: V4,
    scene: &Scene<'_>,
    kernel: &K,
    pw: (u32, f32),
    normals: Soa3<'_>,
    mut out: SoaRgbMut<'_>,
) {
    let v = match scene.viewer {
        Viewer::Infinite(v) => v,
        Viewer::Local(_) => Vec3::ZERO,
    };
    let mut dirs = [OFF; 16];
    let mut count = 0;
    for p in scene.prepared.iter().take(scene.lights.len()) {
        if let Prepared::Directional { l, e, half } = *p {
            let (s, inv) = half.unwrap_or((Vec3::ZERO, 0.0));
            let (ed, es) = (scene.diffuse * e, scene.specular * e);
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
    let total = out.r.len();
    let full = total - total % STEP;
    let (n, o) = part(normals, &mut out, 0, full);
    simd.vectorize(Steps::<K, P> { simd, ctx: &ctx, scene, kernel, normals: n, out: o });
    let rest = total - full;
    if rest > 0 {
        // The tail through the same code, padded with N = +z (an ordinary normal).
        let mut n = [[0.0_f32; STEP], [0.0; STEP], [1.0; STEP]];
        n[0][..rest].copy_from_slice(&normals.x[full..]);
        n[1][..rest].copy_from_slice(&normals.y[full..]);
        n[2][..rest].copy_from_slice(&normals.z[full..]);
        let [mut r, mut g, mut b] = [[0.0_f32; STEP]; 3];
        simd.vectorize(Steps::<K, P> {
            simd,
            ctx: &ctx,
            scene,
            kernel,
            normals: Soa3 { x: &n[0], y: &n[1], z: &n[2] },
            out: SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
        });
        out.r[full..].copy_from_slice(&r[..rest]);
        out.g[full..].copy_from_slice(&g[..rest]);
        out.b[full..].copy_from_slice(&b[..rest]);
    }
}

/// The loop over a multiple of `STEP` samples.
#[inline(always)]
fn whole_steps<K: PowerKernel, const P: u8>(
    simd: V4,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    normals: Soa3<'_>,
    out: SoaRgbMut<'_>,
) {
    let zero = simd.avx512f._mm512_setzero_ps();
    // All six slices cut to one length, so the compiler can drop the bounds checks.
    let len = out.r.len();
    let normals = Soa3 { x: &normals.x[..len], y: &normals.y[..len], z: &normals.z[..len] };
    let mut out = SoaRgbMut { r: &mut out.r[..len], g: &mut out.g[..len], b: &mut out.b[..len] };
    let mut at = 0;
    while at + STEP <= len {
        let mut n = [[zero; U]; 3];
        for u in 0..U {
            let i = at + u * W;
            n[0][u] = load(&normals.x[i..]);
            n[1][u] = load(&normals.y[i..]);
            n[2][u] = load(&normals.z[i..]);
        }
        let (o, fine) = block::<K, P>(simd, ctx, kernel, n);
        for u in 0..U {
            let i = at + u * W;
            store(&mut out.r[i..], o[0][u]);
            store(&mut out.g[i..], o[1][u]);
            store(&mut out.b[i..], o[2][u]);
        }
        if fine != [0xFFFF; U] {
            redo_odd(scene, kernel, normals, &mut out, at, STEP, fine);
        }
        at += STEP;
    }
}
