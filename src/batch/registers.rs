//! The batch path's vector loop, for every scene: directional and point lights, spot cones,
//! an infinite or a local viewer, both lobes, two-sided lighting, per-sample albedo. Written
//! once over the [`Isa`] vocabulary and compiled for AVX-512 (16 lanes), AVX2 + FMA (8 lanes)
//! and plain lane arrays ([`Portable`](super::isa::Portable), vectorised by the compiler for
//! any target).
//!
//! Why by hand: an auto-vectorised loop over lane arrays kept values on the stack between
//! steps and ran the power's squarings as one serial chain per block (`perf annotate`).
//! Here every value stays in a register, `U` registers of samples go through each iteration
//! so that their dependency chains overlap, and the work per sample is cut:
//! - `1/√x` (for `‖N‖`, `‖p_light − p‖`, `‖eye − p‖`, `‖L + V‖`) is the hardware's approximate
//!   reciprocal square root and **one** Newton step `y ← y·(3/2 − (x/2)·y²)`, which squares
//!   the relative error: `vrsqrt14ps` (≤ 2⁻¹⁴) leaves (3/2)·2⁻²⁸ ≈ 5.6e-9 plus rounding,
//!   about 1 ulp; `vrsqrtps` (≤ 1.5·2⁻¹²) leaves 3.4·2⁻²⁴ ≈ 2.0e-7, about 2–3 ulp. The
//!   portable form starts from the classic bit-level guess (≤ 3.4e-2) and takes three steps
//!   (1.8e-3, 4.6e-6, then rounding: a few ulp);
//! - `N` itself is never normalised: `N̂·X = (N·X)·(1/‖N‖)` for every `X`; Phong's
//!   `R·V = 2(N̂·L)(N̂·V) − L·V` without forming `R`; with two-sided lighting the sign of
//!   `N̂·V` is folded into `1/‖N‖`;
//! - a point light costs `L = d·(1/‖d‖)`, `dist = ‖d‖²·(1/‖d‖)` and one division
//!   `1/(kc + dist·(kl + dist·kq))`, or nothing per sample without distance terms (`1/kc`
//!   is folded into the light's weights); a spot cone costs a dot product, a compare and its
//!   `c^e` by [`PolyWide`] (0.63 ulp, as `powf`);
//! - each light carries `wa`, `wd`, `ws` (see [`scene`](super::scene)); without albedo the
//!   sum starts from the ambient term and is the output, so there is no final pass; with
//!   albedo the diffuse and specular sums are multiplied once per sample after the light
//!   loop (`fma(Σd, kd', amb)`, then `fma(Σs, ks', ·)`; a colour not given is an add), and
//!   the albedo is loaded only then;
//! - the common scene (directional lights with a precomputed `H`, an infinite eye,
//!   one-sided) runs its own copy of the loop, without the per-sample `V`, `L`, factors and
//!   branches of the general one, whose state stayed live across the light loop and spilled;
//! - the [`Integer`](crate::power::Integer), [`IntegerWide`](crate::power::IntegerWide),
//!   [`PolyFast`](crate::power::PolyFast) and [`PolyFine`](crate::power::PolyFine) kernels
//!   are inlined as vector code (found through the hidden [`PowerKernel::shape`], and
//!   compiled only for the kernel type's own shape, `PowerKernel::SHAPE_KIND`); the two
//!   polynomial ones in the same operations and order as their `pow_block`, so with the
//!   same bits (about 30 and 34 operations per register); every other kernel runs its own
//!   `pow_block` on the lanes (stored to a 16-lane block and loaded back).
//!
//! **The rare cases are not on this path.** A sample goes to the per-sample path
//! ([`rare`](super::rare), the scalar reference itself) when its normal's `‖N‖²` is not in
//! `[2⁻¹⁰³, ∞)`; when `‖eye − p‖²` or `‖p_light − p‖²` is not (NaN or overflowing
//! positions, a sample at the eye or at a light); when per-sample Blinn-Phong has
//! `‖L + V‖ < 1/4` (`H` ill-conditioned); when a per-sample factor (attenuation × spot)
//! exceeds [`BIG`] = 2³⁰; when a decision's value is within 2⁻²⁰ of its threshold (`N̂·V`
//! for two-sided lighting, `N̂·L` for the highlight's gate, a spot's `c − cos(cutoff)`:
//! there the two paths' rounding could decide apart); for a back-facing sample of a scene
//! with a back material; and, with albedo, when the sum of the output channels' magnitudes
//! is not below 2¹⁰⁰ (so every channel is below it; NaN and ∞ fail the test). A whole scene outside [`Scene::ordinary`]'s range goes there too. In the range
//! kept, every value is finite and no product can overflow, on this path or the scalar one,
//! so the two agree in class and differ only by rounding (the bound in the
//! [batch docs](super)).
//!
//! The tail of a slice is padded to a whole iteration and goes through the same code, so each
//! sample's result depends on its own inputs only, never on where a slice is split
//! (`tests/threads.rs` checks that bit for bit).

#![allow(clippy::needless_range_loop, reason = "the loops over U index several register arrays in step")]

use glam::Vec3;

use super::isa::{Body, Isa};
use super::rare;
use super::scene::{BIG, PREPARED, Prepared, Scene, TINY, Weights, prepare};
use super::{Samples, Soa3, SoaRgb, SoaRgbMut};
use crate::Viewer;
use crate::power::poly::{EXP2_FAST, EXP2_FINE, FRAC_1_SQRT_2_BITS, LOG2_FAST, LOG2_FINE, LOG2_ZERO, MAGIC};
use crate::power::{PolyWide, PowerKernel, Shape};

/// The largest number of samples per iteration (`W·U`), for the tail's buffers.
const MAX_STEP: usize = 32;

/// From this many samples (1.5 MB in and out) the outputs are aligned to cache lines first:
/// measured on 64 M samples, 0.95–1.01× the `memcpy` floor aligned against 1.20–1.29×
/// unaligned (two A/B pairs); in-cache tiles gain nothing from it.
const STREAMING: usize = 1 << 16;

/// Where a decision is taken on a rounded value (the side by the sign of `N̂·V`, the
/// highlight's gate by the sign of `N̂·L`, a spot cone by `c ≥ cos(cutoff)`), values closer
/// than this to the threshold could be decided differently by the two paths' rounding, so
/// the sample goes to the scalar one.
const EDGE: f32 = 1.0 / 1_048_576.0;

/// `‖L + V‖²` below this (`L` and `V` more than ≈ 166° apart) leaves per-sample Blinn-Phong
/// to the scalar path: `H = (L + V)/‖L + V‖` turns the two paths' few-ulp differences in
/// `L` and `V` into `≈ 2⁻²²/‖L + V‖` in the base, which stays within the stated 2⁻²⁰ only
/// for `‖L + V‖ ≥ 1/4`. (A uniform `H`, directional light and infinite viewer, is formed from
/// the same `L + V` on both paths and needs no such limit.)
const NEAR_OPPOSITE: f32 = 0.0625;

/// With albedo, outputs from this magnitude on are redone by the scalar path (whose
/// products may overflow where these fused ones did not).
const LARGE_OUT: f32 = 1.267_650_6e30;

// No `array::map` or other library closures over vectors in the loop: they are compiled
// outside the token's target features, so each intrinsic inside became a call with its
// operands on the stack (`perf` showed `_mm512_sub_ps` and `try_map` as the local scene's
// hottest symbols, ≈ 40% of its time). Arrays of vectors are written out component by
// component instead.

/// Which power the loop inlines (a const parameter, so each loop is compiled for one).
const POW_INTEGER: u8 = 0;
const POW_INTEGER_WIDE: u8 = 1;
const POW_OPAQUE: u8 = 2;
const POW_POLY_FAST: u8 = 3;
const POW_POLY_FINE: u8 = 4;

/// One light as the loop reads it.
#[derive(Clone, Copy, Debug)]
struct Lamp {
    /// A point light (else directional).
    point: bool,
    /// Directional: `L` (unit). Point: the light's position.
    l: [f32; 3],
    /// Directional with an infinite viewer: `H` (unit; 0 where `L = −V`) and `L·V`.
    h: Option<([f32; 3], f32)>,
    /// Point light with distance terms: `(kc, kl, kq)`.
    att: Option<[f32; 3]>,
    /// Point light in a cone: axis `D`, `cos(cutoff)` and `c^e`.
    spot: Option<([f32; 3], f32, PolyWide)>,
    /// The weights, with any uniform factor (a directional light's spot, `1/kc`) folded in.
    w: Weights,
}

/// The loop's form of a prepared light (`None`: it contributes nothing).
fn lamp(p: &Prepared, viewer: Viewer) -> Option<Lamp> {
    match *p {
        Prepared::Off => None,
        Prepared::Directional { l, w, half } => {
            let v = match viewer {
                Viewer::Infinite(v) => Some(v),
                Viewer::Local(_) => None,
            };
            let h = half.zip(v).map(|((s, inv), v)| ((s * inv).into(), l.dot(v)));
            Some(Lamp { point: false, l: l.into(), h, att: None, spot: None, w })
        }
        Prepared::Point { at, w, attenuation: a, spot } => {
            let distance = a.linear != 0.0 || a.quadratic != 0.0;
            let w = if distance { w } else { w.scaled(1.0 / a.constant) };
            Some(Lamp {
                point: true,
                l: at.into(),
                h: None,
                att: distance.then_some([a.constant, a.linear, a.quadratic]),
                spot: spot.map(|s| (s.direction().into(), s.cos_cutoff, PolyWide::new(s.exponent()))),
                w,
            })
        }
    }
}

/// What every block reads: the lights and the material, as broadcast scalars.
struct Ctx<'d> {
    lamps: &'d [Lamp],
    /// The scene's lights beyond the [`PREPARED`] first, prepared per iteration.
    more: &'d [crate::Light],
    ambient: [f32; 3],
    light_ambient: bool,
    specular_on: bool,
    phong: bool,
    /// `Some(eye)` for a local viewer.
    eye: Option<[f32; 3]>,
    /// `V` for an infinite viewer.
    v: [f32; 3],
    two_sided: bool,
    back_material: bool,
    pw: (u32, f32),
}

/// Shades `scene` with `kernel`, `U` registers of samples per iteration, on a CPU that has
/// `I` (the token proves it). Lengths are checked by the caller.
pub(super) fn shade<I: Isa, const U: usize, K: PowerKernel>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    mut out: SoaRgbMut<'_>,
) {
    const { assert!(I::W * U <= MAX_STEP && (I::W * U).is_multiple_of(16), "whole 16-lane blocks per iteration") };
    if !scene.ordinary {
        rare::all(scene, kernel, &samples, &mut out);
        return;
    }
    if samples.diffuse.is_some() || samples.specular.is_some() {
        by_shape::<I, U, K, true>(isa, scene, kernel, samples, out);
    } else {
        by_shape::<I, U, K, false>(isa, scene, kernel, samples, out);
    }
}

/// [`shade`] for the kernel's [`Shape`], with per-sample albedo (`A`) or without.
#[inline(always)]
fn by_shape<I: Isa, const U: usize, K: PowerKernel, const A: bool>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) {
    // The kernel's kind is a constant of its type: each kernel type compiles the loop for its
    // own shape only (a kind-`ANY` type, for all of them: the crate's `Kernel` enum never
    // gets here, `simd::run` passes the kernel it holds); a shape that contradicts the kind
    // (not one of this crate's kernels) takes the scalar path rather than a second loop.
    let opaque = (0, 0.0);
    match K::SHAPE_KIND {
        Shape::KIND_OPAQUE => run::<I, U, K, POW_OPAQUE, A>(isa, scene, kernel, opaque, samples, out),
        Shape::KIND_INTEGER => match kernel.shape() {
            Shape::Integer { n, below } => run::<I, U, K, POW_INTEGER, A>(isa, scene, kernel, (n, below), samples, out),
            _ => mismatch(scene, kernel, samples, out),
        },
        Shape::KIND_INTEGER_WIDE => match kernel.shape() {
            Shape::IntegerWide { n, below } => {
                run::<I, U, K, POW_INTEGER_WIDE, A>(isa, scene, kernel, (n, below), samples, out);
            }
            _ => mismatch(scene, kernel, samples, out),
        },
        Shape::KIND_POLY_FAST => match kernel.shape() {
            Shape::PolyFast { n } => run::<I, U, K, POW_POLY_FAST, A>(isa, scene, kernel, (0, n), samples, out),
            _ => mismatch(scene, kernel, samples, out),
        },
        Shape::KIND_POLY_FINE => match kernel.shape() {
            Shape::PolyFine { n } => run::<I, U, K, POW_POLY_FINE, A>(isa, scene, kernel, (0, n), samples, out),
            _ => mismatch(scene, kernel, samples, out),
        },
        _ => match kernel.shape() {
            Shape::Integer { n, below } => run::<I, U, K, POW_INTEGER, A>(isa, scene, kernel, (n, below), samples, out),
            Shape::IntegerWide { n, below } => {
                run::<I, U, K, POW_INTEGER_WIDE, A>(isa, scene, kernel, (n, below), samples, out);
            }
            Shape::PolyFast { n } => run::<I, U, K, POW_POLY_FAST, A>(isa, scene, kernel, (0, n), samples, out),
            Shape::PolyFine { n } => run::<I, U, K, POW_POLY_FINE, A>(isa, scene, kernel, (0, n), samples, out),
            Shape::Opaque => run::<I, U, K, POW_OPAQUE, A>(isa, scene, kernel, opaque, samples, out),
        },
    }
}

/// A kernel whose `shape` contradicts its `SHAPE_KIND`: every sample by the scalar path.
#[cold]
fn mismatch<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: Samples<'_>, mut out: SoaRgbMut<'_>) {
    rare::all(scene, kernel, &samples, &mut out);
}

/// `x·d` summed over three components, `d` broadcast.
#[inline(always)]
fn dot<I: Isa>(isa: I, x: I::F, y: I::F, z: I::F, d: [f32; 3]) -> I::F {
    isa.fmadd(x, isa.splat(d[0]), isa.fmadd(y, isa.splat(d[1]), isa.mul(z, isa.splat(d[2]))))
}

/// `a·b` summed over three components, both per lane.
#[inline(always)]
fn dot3<I: Isa>(isa: I, a: [I::F; 3], b: [I::F; 3]) -> I::F {
    isa.fmadd(a[0], b[0], isa.fmadd(a[1], b[1], isa.mul(a[2], b[2])))
}

/// `1/√x`: the approximation and one Newton step (see the module docs for the error).
#[inline(always)]
fn rsqrt<I: Isa>(isa: I, x: I::F) -> I::F {
    let y = isa.rsqrt_approx(x);
    let h = isa.mul(x, isa.splat(0.5));
    isa.mul(y, isa.fnmadd(isa.mul(h, y), y, isa.splat(1.5)))
}

/// Bit `i` set where lane `i` of `x` is in `[TINY, ∞)` (false for NaN).
#[inline(always)]
fn ordinary_len2<I: Isa>(isa: I, x: I::F) -> u32 {
    isa.bits(isa.and(isa.ge(x, isa.splat(TINY)), isa.lt(x, isa.splat(f32::INFINITY))))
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

/// A kernel's own block code on the lanes, one 16-lane block at a time (one AVX-512
/// register, two AVX2 ones, one portable one): `W·U` is a multiple of 16 for all, so every
/// move is fixed-size.
#[inline(always)]
fn opaque<I: Isa, const U: usize, K: PowerKernel>(isa: I, kernel: &K, x: [I::F; U]) -> [I::F; U] {
    let per = 16 / I::W;
    let mut r = x;
    for g in 0..U / per {
        let mut b = [0.0_f32; 16];
        for j in 0..per {
            isa.store(&mut b[j * I::W..], x[g * per + j]);
        }
        if I::FMA {
            kernel.pow_block::<true>(&mut b);
        } else {
            kernel.pow_block::<false>(&mut b);
        }
        for j in 0..per {
            r[g * per + j] = isa.load(&b[j * I::W..]);
        }
    }
    r
}

/// `a·b + c` as the power kernels' `mad::<FMA>` computes it: fused where the loop's
/// multiply-adds are (`I::FMA`) and `std` provides `mul_add` to the kernels' block code,
/// else a product and a sum, so that [`poly`] gives the bits of `pow_block` on every loop
/// and in every feature set.
#[inline(always)]
fn mad<I: Isa>(isa: I, a: I::F, b: I::F, c: I::F) -> I::F {
    if cfg!(feature = "std") { isa.fmadd(a, b, c) } else { isa.add(isa.mul(a, b), c) }
}

/// Horner's scheme `c₀ + t·(c₁ + t·(c₂ + …))` in the order of the kernels' `horner`.
#[inline(always)]
fn horner<I: Isa, const N: usize>(isa: I, c: &[f32; N], t: I::F) -> I::F {
    let mut r = isa.splat(c[N - 1]);
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        r = mad(isa, r, t, isa.splat(c[i]));
    }
    r
}

/// [`PolyFast`](crate::power::PolyFast) / [`PolyFine`](crate::power::PolyFine)'s
/// `clamp(x, 0, 1)^n = exp2(n·log2 x)` in registers, the same operations in the same order
/// as their `pow_block` (see `src/power/poly.rs` for the reduction), so the same bits for
/// every finite `x` (`tests/batch_register_kernels.rs` checks it on every loop):
/// `log2` from the bit split `x = 2^e·(1 + u)` and a degree-`L` polynomial, `exp2` from
/// `2^k` built in the exponent field and a degree-`E` polynomial; about 30 operations per
/// register for [`PolyFast`](crate::power::PolyFast), 34 for
/// [`PolyFine`](crate::power::PolyFine), integer ones included.
///
/// `max`/`min` clamp where the kernels call `f32::clamp`: they differ only for NaN (not on
/// this path) and in the sign of a zero, which `x > 0` and `2^(±0)` do not see.
#[inline(always)]
fn poly<I: Isa, const L: usize, const E: usize>(isa: I, n: f32, lp: &[f32; L], ep: &[f32; E], x: I::F) -> I::F {
    let zero = isa.splat(0.0);
    let one = isa.splat(1.0);
    let x = isa.min(isa.max(x, zero), one);
    // log2: e = (bits − bits(1/√2)) >> 23 (arithmetic), m = bits − (e << 23), u = m − 1.
    let bits = isa.to_bits(x);
    let e = isa.shr23(isa.sub_i(bits, isa.splat_i(FRAC_1_SQRT_2_BITS as i32)));
    let u = isa.sub(isa.of_bits(isa.sub_i(bits, isa.shl23(e))), one);
    let l = mad(isa, u, horner(isa, lp, u), isa.to_f32(e));
    let l = isa.select(isa.gt(x, zero), l, isa.splat(LOG2_ZERO));
    let y = isa.mul(isa.splat(n), l);
    // exp2 for y ≤ 0: k = round(y) through 1.5·2²³, f = y − k, 2^k in the exponent field.
    let yc = isa.min(isa.max(y, isa.splat(-126.0)), zero);
    let t = isa.add(yc, isa.splat(MAGIC));
    let k = isa.sub(t, isa.splat(MAGIC));
    let f = isa.sub(yc, k);
    let q = mad(isa, f, horner(isa, ep, f), one);
    let kb = isa.sub_i(isa.to_bits(t), isa.splat_i(MAGIC.to_bits() as i32));
    let scale = isa.of_bits(isa.shl23(isa.add_i(kb, isa.splat_i(127))));
    isa.keep(isa.ge(y, isa.splat(-126.0)), isa.mul(q, scale))
}

/// `clamp(x, 0, 1)^n` for the kernel selected by `P` (finite `x`); `pw` is `(n, below)` for
/// the integer kernels, `(0, n)` for the polynomial ones.
#[inline(always)]
fn pow<I: Isa, const U: usize, K: PowerKernel, const P: u8>(
    isa: I,
    kernel: &K,
    (n, below): (u32, f32),
    x: [I::F; U],
) -> [I::F; U] {
    if P == POW_OPAQUE {
        return opaque::<I, U, K>(isa, kernel, x);
    }
    if P == POW_POLY_FAST || P == POW_POLY_FINE {
        let mut r = x;
        for u in 0..U {
            r[u] = if P == POW_POLY_FAST {
                poly::<I, 5, 3>(isa, below, &LOG2_FAST, &EXP2_FAST, x[u])
            } else {
                poly::<I, 6, 5>(isa, below, &LOG2_FINE, &EXP2_FINE, x[u])
            };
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

/// The per-sample inputs of one iteration, in registers.
struct Regs<I: Isa, const U: usize> {
    n: [[I::F; U]; 3],
    p: [[I::F; U]; 3],
}

/// Shades `U` registers of samples: the RGB registers, and per register a mask of the lanes
/// this loop kept (see the module docs); the other lanes hold garbage and are redone by the
/// caller. Each lane's result depends on that lane's inputs alone.
#[inline(always)]
fn block<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool, const S: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    r: &Regs<I, U>,
    albedo: ([Option<SoaRgb<'_>>; 2], usize),
) -> ([[I::F; U]; 3], [u32; U]) {
    let zero = isa.splat(0.0);
    let one = isa.splat(1.0);
    let [nx, ny, nz] = r.n;
    let mut inv = [zero; U];
    let mut fine = [0; U];
    for u in 0..U {
        let l2 = isa.fmadd(nx[u], nx[u], isa.fmadd(ny[u], ny[u], isa.mul(nz[u], nz[u])));
        fine[u] = ordinary_len2(isa, l2);
        inv[u] = rsqrt(isa, l2);
    }
    // V per lane (a local viewer) or broadcast.
    let mut v = [[isa.splat(ctx.v[0]); U], [isa.splat(ctx.v[1]); U], [isa.splat(ctx.v[2]); U]];
    if !S && let Some(eye) = ctx.eye {
        for u in 0..U {
            let d = [
                isa.sub(isa.splat(eye[0]), r.p[0][u]),
                isa.sub(isa.splat(eye[1]), r.p[1][u]),
                isa.sub(isa.splat(eye[2]), r.p[2][u]),
            ];
            let d2 = dot3(isa, d, d);
            fine[u] &= ordinary_len2(isa, d2);
            let rv = rsqrt(isa, d2);
            for c in 0..3 {
                v[c][u] = isa.mul(d[c], rv);
            }
        }
    }
    let v_at = |u: usize| [v[0][u], v[1][u], v[2][u]];
    let mut ndv = [zero; U];
    if (!S && ctx.two_sided) || (ctx.specular_on && ctx.phong) {
        for u in 0..U {
            ndv[u] = isa.mul(dot3(isa, [nx[u], ny[u], nz[u]], v_at(u)), inv[u]);
        }
    }
    if !S && ctx.two_sided {
        for u in 0..U {
            // The side is the sign of N̂·V, folded into 1/‖N‖ (so into every N̂·X below).
            let back = isa.lt(ndv[u], zero);
            fine[u] &= isa.bits(isa.ge(isa.abs(ndv[u]), isa.splat(EDGE)));
            if ctx.back_material {
                fine[u] &= !isa.bits(back);
            }
            let s = isa.select(back, isa.splat(-1.0), one);
            inv[u] = isa.mul(inv[u], s);
            ndv[u] = isa.abs(ndv[u]);
        }
    }
    let amb = [[isa.splat(ctx.ambient[0]); U], [isa.splat(ctx.ambient[1]); U], [isa.splat(ctx.ambient[2]); U]];
    // Without albedo the sums start from the ambient term and are the output.
    let mut diff = if A { [[zero; U]; 3] } else { amb };
    let mut spec = [[zero; U]; 3];
    let mut lamb = [[zero; U]; 3];
    let mut extra = [None; 1];
    let count = if S { ctx.lamps.len() } else { ctx.lamps.len() + ctx.more.len() };
    for idx in 0..count {
        let lp = if idx < ctx.lamps.len() {
            ctx.lamps[idx]
        } else {
            let Some(light) = ctx.more.get(idx - ctx.lamps.len()) else { continue };
            extra[0] = lamp(&prepare(light, scene.viewer, &scene.material), scene.viewer);
            match extra[0] {
                Some(l) => l,
                None => continue,
            }
        };
        let mut ndl = [zero; U];
        let mut base = [zero; U];
        // The per-sample factor (attenuation × spot), where there is one.
        let mut f = [one; U];
        let per_sample_f = !S && (lp.att.is_some() || lp.spot.is_some());
        if !S && lp.point {
            let mut l = [[zero; U]; 3];
            for u in 0..U {
                let d = [
                    isa.sub(isa.splat(lp.l[0]), r.p[0][u]),
                    isa.sub(isa.splat(lp.l[1]), r.p[1][u]),
                    isa.sub(isa.splat(lp.l[2]), r.p[2][u]),
                ];
                let d2 = dot3(isa, d, d);
                fine[u] &= ordinary_len2(isa, d2);
                let rl = rsqrt(isa, d2);
                for c in 0..3 {
                    l[c][u] = isa.mul(d[c], rl);
                }
                if let Some([kc, kl, kq]) = lp.att {
                    let dist = isa.mul(d2, rl);
                    let den = isa.fmadd(dist, isa.fmadd(dist, isa.splat(kq), isa.splat(kl)), isa.splat(kc));
                    f[u] = isa.div(one, den);
                }
            }
            if let Some((axis, cos_cut, cone)) = lp.spot {
                let mut c = [zero; U];
                for u in 0..U {
                    // c = (−L)·D
                    c[u] = isa.sub(zero, dot(isa, l[0][u], l[1][u], l[2][u], axis));
                }
                let pc = opaque::<I, U, PolyWide>(isa, &cone, c);
                for u in 0..U {
                    let inside = isa.and(isa.ge(c[u], isa.splat(cos_cut)), isa.gt(c[u], zero));
                    f[u] = isa.mul(f[u], isa.keep(inside, pc[u]));
                    // At the cone's edge the two paths' rounding may decide differently.
                    fine[u] &= isa.bits(isa.ge(isa.abs(isa.sub(c[u], isa.splat(cos_cut))), isa.splat(EDGE)));
                }
            }
            if per_sample_f {
                for u in 0..U {
                    fine[u] &= isa.bits(isa.le(f[u], isa.splat(BIG)));
                }
            }
            for u in 0..U {
                let lu = [l[0][u], l[1][u], l[2][u]];
                ndl[u] = isa.mul(dot3(isa, [nx[u], ny[u], nz[u]], lu), inv[u]);
                if ctx.specular_on {
                    base[u] = if ctx.phong {
                        isa.fmsub(isa.mul(ndl[u], isa.splat(2.0)), ndv[u], dot3(isa, lu, v_at(u)))
                    } else {
                        let s = [isa.add(lu[0], v[0][u]), isa.add(lu[1], v[1][u]), isa.add(lu[2], v[2][u])];
                        let s2 = dot3(isa, s, s);
                        fine[u] &= isa.bits(isa.ge(s2, isa.splat(NEAR_OPPOSITE)));
                        isa.mul(isa.mul(dot3(isa, [nx[u], ny[u], nz[u]], s), inv[u]), rsqrt(isa, s2))
                    };
                }
            }
        } else {
            for u in 0..U {
                ndl[u] = isa.mul(dot(isa, nx[u], ny[u], nz[u], lp.l), inv[u]);
                if ctx.specular_on {
                    base[u] = match (lp.h, ctx.phong) {
                        (Some((_, lv)), true) => isa.fmsub(isa.mul(ndl[u], isa.splat(2.0)), ndv[u], isa.splat(lv)),
                        (Some((h, _)), false) => isa.mul(dot(isa, nx[u], ny[u], nz[u], h), inv[u]),
                        (None, true) => {
                            let lv = dot(isa, v[0][u], v[1][u], v[2][u], lp.l);
                            isa.fmsub(isa.mul(ndl[u], isa.splat(2.0)), ndv[u], lv)
                        }
                        (None, false) => {
                            let s = [
                                isa.add(isa.splat(lp.l[0]), v[0][u]),
                                isa.add(isa.splat(lp.l[1]), v[1][u]),
                                isa.add(isa.splat(lp.l[2]), v[2][u]),
                            ];
                            let s2 = dot3(isa, s, s);
                            fine[u] &= isa.bits(isa.ge(s2, isa.splat(NEAR_OPPOSITE)));
                            isa.mul(isa.mul(dot3(isa, [nx[u], ny[u], nz[u]], s), inv[u]), rsqrt(isa, s2))
                        }
                    };
                }
            }
        }
        let (wa, wd, ws) = (rgb(lp.w.ambient), rgb(lp.w.diffuse), rgb(lp.w.specular));
        for u in 0..U {
            let mut c = isa.min(isa.max(ndl[u], zero), one);
            if per_sample_f {
                c = isa.mul(f[u], c);
            }
            for ch in 0..3 {
                diff[ch][u] = isa.fmadd(isa.splat(wd[ch]), c, diff[ch][u]);
            }
            if !S && ctx.light_ambient {
                // Not gated by N·L (OpenGL: a light's ambient term has no N·L factor).
                for ch in 0..3 {
                    lamb[ch][u] = isa.fmadd(isa.splat(wa[ch]), f[u], lamb[ch][u]);
                }
            }
        }
        if ctx.specular_on {
            let p = pow::<I, U, K, P>(isa, kernel, ctx.pw, base);
            for u in 0..U {
                // At the gate's edge (N̂·L ≈ 0) the two paths' rounding may decide
                // differently, and the highlight need not be small there.
                fine[u] &= isa.bits(isa.ge(isa.abs(ndl[u]), isa.splat(EDGE)));
                // The gate: no highlight where N·L ≤ 0.
                let mut p = isa.keep(isa.gt(ndl[u], zero), p[u]);
                if per_sample_f {
                    p = isa.mul(f[u], p);
                }
                let acc = if A { &mut spec } else { &mut diff };
                for ch in 0..3 {
                    acc[ch][u] = isa.fmadd(isa.splat(ws[ch]), p, acc[ch][u]);
                }
            }
        }
    }
    let mut o = diff;
    for u in 0..U {
        for c in 0..3 {
            if A {
                // The albedo is loaded here, after the light loop, not with the normals: that
                // kept 12 registers live through it and spilled the sums (`perf annotate`).
                // A colour not given is 1: `fma(s, 1, x) = s + x`, the same bits.
                let i = albedo.1 + u * I::W;
                let d = match albedo.0[0] {
                    Some(a) => isa.fmadd(diff[c][u], isa.load(from(channel(a, c), i)), amb[c][u]),
                    None => isa.add(diff[c][u], amb[c][u]),
                };
                let s = match albedo.0[1] {
                    Some(a) => isa.fmadd(spec[c][u], isa.load(from(channel(a, c), i)), d),
                    None => isa.add(spec[c][u], d),
                };
                o[c][u] = if !S && ctx.light_ambient { isa.add(s, lamb[c][u]) } else { s };
            } else if !S && ctx.light_ambient {
                o[c][u] = isa.add(o[c][u], lamb[c][u]);
            }
        }
        if A {
            // One test for the three channels: |r| + |g| + |b| (rounded up or down, never
            // below the largest of the three; NaN and ∞ fail it) below LARGE_OUT.
            let m = isa.add(isa.add(isa.abs(o[0][u]), isa.abs(o[1][u])), isa.abs(o[2][u]));
            fine[u] &= isa.bits(isa.lt(m, isa.splat(LARGE_OUT)));
        }
    }
    (o, fine)
}

/// Channel `c` (0 red, 1 green, 2 blue) of a colour slice.
#[inline(always)]
fn channel(a: SoaRgb<'_>, c: usize) -> &[f32] {
    match c {
        0 => a.r,
        1 => a.g,
        _ => a.b,
    }
}

fn rgb(c: crate::Rgb) -> [f32; 3] {
    [c.r, c.g, c.b]
}

/// The sub-slices `at..at + len` of the inputs and outputs.
fn part<'a>(s: Samples<'a>, out: &'a mut SoaRgbMut<'_>, at: usize, len: usize) -> (Samples<'a>, SoaRgbMut<'a>) {
    let r = at..at + len;
    let (o, g, b) = (within_mut(out.r, r.clone()), within_mut(out.g, r.clone()), within_mut(out.b, r.clone()));
    (s.slice(r), SoaRgbMut { r: o, g, b })
}

/// `x[r]`, in range wherever it is called (the callers' lengths are checked first); empty
/// otherwise, never a panic (`no-panic/` proves the entry points).
fn within(x: &[f32], r: core::ops::Range<usize>) -> &[f32] {
    x.get(r).unwrap_or_default()
}

/// `&x[i..]`, in range wherever it is called; empty otherwise, never a panic.
#[inline(always)]
fn from(x: &[f32], i: usize) -> &[f32] {
    x.get(i..).unwrap_or_default()
}

/// [`from`] for an output slice.
#[inline(always)]
fn from_mut(x: &mut [f32], i: usize) -> &mut [f32] {
    x.get_mut(i..).unwrap_or_default()
}

/// [`within`] for an output slice.
fn within_mut(x: &mut [f32], r: core::ops::Range<usize>) -> &mut [f32] {
    x.get_mut(r).unwrap_or_default()
}

/// Prepares the lights once, then runs the loop over the whole iterations and the padded tail.
// Not `always`: once per call, and unoptimised builds would put every copy's locals in
// one stack frame.
#[inline]
fn run<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool>(
    isa: I,
    scene: &Scene<'_>,
    kernel: &K,
    pw: (u32, f32),
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) {
    let (eye, v) = match scene.viewer {
        Viewer::Infinite(v) => (None, v),
        Viewer::Local(e) => (Some(e.into()), Vec3::ZERO),
    };
    let off = Lamp { point: false, l: [0.0; 3], h: None, att: None, spot: None, w: Weights::ZERO };
    let mut lamps = [off; PREPARED];
    let mut count = 0;
    let mut ambient = scene.ambient;
    for p in scene.prepared.iter().take(scene.lights.len()) {
        if let Some(l) = lamp(p, scene.viewer) {
            if !l.point && scene.light_ambient {
                // A directional light's ambient part is the same for every sample.
                ambient += l.w.ambient;
            }
            // Always a free slot (`prepared` holds at most `PREPARED`); `get_mut`, not an
            // index, so that no panic path is compiled (no-panic/).
            if let Some(slot) = lamps.get_mut(count) {
                *slot = l;
                count += 1;
            }
        }
    }
    let count = count.min(PREPARED);
    // A directional light's ambient part is in `ambient`; only point lights' per sample.
    let light_ambient =
        scene.light_ambient && scene.lights.iter().any(|l| matches!(l.source(), crate::Source::Point { .. }));
    for l in &mut lamps[..count] {
        if !l.point {
            l.w.ambient = crate::Rgb::BLACK;
        }
    }
    let ctx = Ctx {
        lamps: &lamps[..count],
        more: scene.lights.get(PREPARED..).unwrap_or(&[]),
        ambient: rgb(ambient),
        light_ambient,
        specular_on: scene.specular_on,
        phong: scene.phong,
        eye,
        v: v.into(),
        two_sided: scene.two_sided,
        back_material: scene.back_material,
        pw,
    };
    // Positions the scene does not read (one directional light, an infinite eye) are not
    // loaded: three streams fewer through the loop.
    let mut samples = samples;
    if eye.is_none() && ctx.more.is_empty() && !ctx.lamps.iter().any(|l| l.point) {
        samples.positions = None;
    }
    // The common scene (directional lights only, an infinite eye, one-sided, every light's
    // H known) gets its own copy of the loop, with the per-sample vectors, factors and
    // branches of the others compiled out: in the general copy they stayed live across the
    // light loop and were spilled to the stack (`perf annotate`: the uniform scene ran at
    // half the speed of the loop written for it alone).
    let simple = ctx.eye.is_none()
        && ctx.more.is_empty()
        && !ctx.two_sided
        && !ctx.light_ambient
        && ctx.lamps.iter().all(|l| !l.point && (l.h.is_some() || !ctx.specular_on));
    match K::SHAPE_KIND {
        // A kind-`ANY` kernel type has five shapes already: one copy each (the crate's
        // `Kernel` enum is not one: `simd::run` passes the concrete kernel, which gets both).
        Shape::KIND_ANY => steps::<I, U, K, P, A, false>(isa, &ctx, scene, kernel, samples, out),
        _ if simple => steps::<I, U, K, P, A, true>(isa, &ctx, scene, kernel, samples, out),
        _ => steps::<I, U, K, P, A, false>(isa, &ctx, scene, kernel, samples, out),
    }
}

/// The loop over a slice: the peeled head, whole iterations, the padded tail.
// Not `always`: once per call, and unoptimised builds would put every copy's locals in
// one stack frame.
#[inline]
fn steps<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool, const S: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    mut out: SoaRgbMut<'_>,
) {
    let step = I::W * U;
    let total = out.r.len();
    // Slices too long to stay in cache: peel samples until the red output starts on a
    // 64-byte line (the three outputs of one allocation pattern usually share the offset),
    // so that whole-register stores fill whole cache lines on their way to memory.
    let head = if total >= STREAMING { ((16 - (out.r.as_ptr() as usize / 4) % 16) % 16).min(total) } else { 0 };
    padded::<I, U, K, P, A, S>(isa, ctx, scene, kernel, samples, &mut out, 0, head);
    let full = head + (total - head) / step * step;
    let (s, o) = part(samples, &mut out, head, full - head);
    isa.vectorize(Steps::<I, U, K, P, A, S> { isa, ctx, scene, kernel, samples: s, out: o, tail: false });
    padded::<I, U, K, P, A, S>(isa, ctx, scene, kernel, samples, &mut out, full, total - full);
}

/// The `len < W·U` samples at `at` through the same code, padded with N = +z, position
/// (0, 0, 0) and albedo 1; padding lanes that the loop would not keep are never redone (only
/// the first `len` are).
#[inline(always)]
#[allow(clippy::too_many_arguments, reason = "the loop's state")]
fn padded<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool, const S: bool>(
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
    // Copies by zipping (in range, `len < W·U ≤ MAX_STEP`; never a panic: no-panic/).
    let copy = |to: &mut [f32], from: &[f32]| to.iter_mut().zip(from).for_each(|(t, &f)| *t = f);
    let fill = |s: Soa3<'_>, pad: [f32; 3]| {
        let mut a = [[pad[0]; MAX_STEP], [pad[1]; MAX_STEP], [pad[2]; MAX_STEP]];
        copy(&mut a[0], within(s.x, r.clone()));
        copy(&mut a[1], within(s.y, r.clone()));
        copy(&mut a[2], within(s.z, r.clone()));
        a
    };
    let n = fill(samples.normals, [0.0, 0.0, 1.0]);
    let p = samples.positions.map(|p| fill(p, [0.0; 3]));
    let ad = samples.diffuse.map(|c| fill(as_soa3(c), [1.0; 3]));
    let asp = samples.specular.map(|c| fill(as_soa3(c), [1.0; 3]));
    let padded = Samples {
        normals: soa(&n, step),
        positions: p.as_ref().map(|a| soa(a, step)),
        diffuse: ad.as_ref().map(|a| col(a, step)),
        specular: asp.as_ref().map(|a| col(a, step)),
    };
    let [mut rr, mut g, mut b] = [[0.0_f32; MAX_STEP]; 3];
    let o = SoaRgbMut { r: &mut rr[..step], g: &mut g[..step], b: &mut b[..step] };
    let fine =
        isa.vectorize(Steps::<I, U, K, P, A, S> { isa, ctx, scene, kernel, samples: padded, out: o, tail: true });
    copy(within_mut(out.r, r.clone()), &rr);
    copy(within_mut(out.g, r.clone()), &g);
    copy(within_mut(out.b, r.clone()), &b);
    if let Some(fine) = fine {
        let (s, mut o) = part(samples, out, at, len);
        rare::redo(scene, kernel, &s, &mut o, 0, len, &fine, I::W);
    }
}

fn as_soa3(c: SoaRgb<'_>) -> Soa3<'_> {
    Soa3 { x: c.r, y: c.g, z: c.b }
}

fn soa(a: &[[f32; MAX_STEP]; 3], len: usize) -> Soa3<'_> {
    Soa3 { x: within(&a[0], 0..len), y: within(&a[1], 0..len), z: within(&a[2], 0..len) }
}

fn col(a: &[[f32; MAX_STEP]; 3], len: usize) -> SoaRgb<'_> {
    SoaRgb { r: within(&a[0], 0..len), g: within(&a[1], 0..len), b: within(&a[2], 0..len) }
}

/// One call of [`whole_steps`], run by the token's `vectorize` with the features enabled
/// (everything it calls is `#[inline(always)]`; each `(I, U, K, P, A, S)` gets one copy of the
/// loop).
struct Steps<'a, 'c, 's, 'o, I, const U: usize, K, const P: u8, const A: bool, const S: bool> {
    isa: I,
    ctx: &'a Ctx<'c>,
    scene: &'a Scene<'c>,
    kernel: &'a K,
    samples: Samples<'s>,
    out: SoaRgbMut<'o>,
    /// A single padded iteration (the tail), whose mask goes back to the caller.
    tail: bool,
}

impl<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool, const S: bool> Body
    for Steps<'_, '_, '_, '_, I, U, K, P, A, S>
{
    /// For a single iteration (the padded tail): its mask, if any lane was not kept; the
    /// whole-iteration loop redoes its own.
    type Output = Option<[u32; MAX_STEP]>;
    #[inline(always)]
    fn call(self) -> Self::Output {
        whole_steps::<I, U, K, P, A, S>(self.isa, self.ctx, self.scene, self.kernel, self.samples, self.out, self.tail)
    }
}

/// The loop over a multiple of `W·U` samples. Lanes not kept are redone by the per-sample
/// path, except for a single iteration (the padded tail), whose mask is returned for the
/// caller to redo only its real samples.
#[inline(always)]
fn whole_steps<I: Isa, const U: usize, K: PowerKernel, const P: u8, const A: bool, const S: bool>(
    isa: I,
    ctx: &Ctx<'_>,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
    tail: bool,
) -> Option<[u32; MAX_STEP]> {
    let zero = isa.splat(0.0);
    let step = I::W * U;
    let all = if I::W == 32 { u32::MAX } else { (1 << I::W) - 1 };
    // All slices cut to one length, so the compiler can drop the bounds checks.
    let len = out.r.len();
    // Out of range never happens (lengths are checked first); returning then, rather than
    // falling back to empty slices, keeps every length exactly `len` for the optimiser.
    let samples = samples.try_slice(0..len)?;
    let SoaRgbMut { r, g, b } = out;
    let (Some(r), Some(g), Some(b)) = (r.get_mut(..len), g.get_mut(..len), b.get_mut(..len)) else { return None };
    let mut out = SoaRgbMut { r, g, b };
    let mut at = 0;
    while at + step <= len {
        // This iteration's samples, every slice `step` long: the loads and stores below are
        // then in bounds by construction (no check left); the one check per slice here is a
        // branch, never taken (out of range cannot happen: the lengths are checked first).
        let Some(blk) = samples.try_slice(at..at + step) else { break };
        let mut r = Regs::<I, U> { n: [[zero; U]; 3], p: [[zero; U]; 3] };
        for u in 0..U {
            let i = u * I::W;
            r.n[0][u] = isa.load(from(blk.normals.x, i));
            r.n[1][u] = isa.load(from(blk.normals.y, i));
            r.n[2][u] = isa.load(from(blk.normals.z, i));
            if let Some(p) = blk.positions {
                r.p[0][u] = isa.load(from(p.x, i));
                r.p[1][u] = isa.load(from(p.y, i));
                r.p[2][u] = isa.load(from(p.z, i));
            }
        }
        let (o, fine) = block::<I, U, K, P, A, S>(isa, ctx, scene, kernel, &r, ([blk.diffuse, blk.specular], 0));
        {
            let (Some(or), Some(og), Some(ob)) =
                (out.r.get_mut(at..at + step), out.g.get_mut(at..at + step), out.b.get_mut(at..at + step))
            else {
                break;
            };
            for u in 0..U {
                let i = u * I::W;
                isa.store(from_mut(or, i), o[0][u]);
                isa.store(from_mut(og, i), o[1][u]);
                isa.store(from_mut(ob, i), o[2][u]);
            }
        }
        if fine != [all; U] {
            if tail {
                let mut m = [0; MAX_STEP];
                m[..U].copy_from_slice(&fine);
                return Some(m);
            }
            rare::redo(scene, kernel, &samples, &mut out, at, step, &fine, I::W);
        }
        at += step;
    }
    None
}
