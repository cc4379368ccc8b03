//! Where the batch loop's per-sample normals and positions come from: given per sample (the
//! public [`Samples`]), or interpolated in registers from barycentric weights, either on one
//! triangle (a Phong-shaded span) or on a per-sample triangle of a table (a deferred
//! renderer's gathered samples).
//!
//! Interpolated in the loop, a sample's `N = w₀·n₀ + w₁·n₁ + w₂·n₂` (the face normal where
//! it cancels: `‖N‖² ≤ 10⁻⁸·(|w₀| + |w₁| + |w₂|)²` or `‖N‖² = ∞`; NaN kept) and, only when
//! the scene reads positions, `P = p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)` (where a component of it
//! is not finite, `w₀·p₀ + w₁·p₁ + w₂·p₂`) are formed from the weights with separate
//! multiplies and adds in the order of [`PhongShading::interpolate`](crate::shading::PhongShading::interpolate)
//! (no FMA: the same bits on every loop), so the loop sees exactly the normals and positions
//! the span used to write to its buffers and read back: the same outputs, bit for bit,
//! without the 24 bytes per sample of stores and loads. The per-sample path recomputes a
//! sample's `N` and `P` by the same operations in scalar code.
//!
//! A table is read lane by lane (safe code has no gathers): per block of `W·U` samples,
//! where every sample is of one triangle its constants are broadcast as for a span; else
//! each lane's `N` and `P` are interpolated in scalar code into a block-sized stack array
//! and loaded from there.

#![allow(clippy::needless_range_loop, reason = "the loops over components index several register arrays in step")]

use glam::Vec3;

use super::isa::Isa;
use super::{Samples, Soa3, SoaRgb};
use crate::shading::PhongTriangle;

/// The largest number of samples per iteration (`W·U`), for the tail's and the table's
/// buffers (the loop's own limit).
pub(super) const MAX_STEP: usize = 32;

/// A triangle's constants as the loop broadcasts them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Corners {
    /// Unit vertex normals `n₀, n₁, n₂`.
    n: [[f32; 3]; 3],
    /// The unit face normal.
    face: [f32; 3],
    /// The corners `p₀, p₁, p₂`.
    p: [[f32; 3]; 3],
    /// `p₁ − p₀` and `p₂ − p₀` (rounded as `PhongShading::interpolate` rounds them).
    e: [[f32; 3]; 2],
}

impl Corners {
    /// The constants of `t`.
    #[inline(always)]
    pub(crate) fn of(t: &PhongTriangle) -> Corners {
        let [n0, n1, n2] = t.normals();
        let [p0, p1, p2] = t.positions();
        Corners {
            n: [n0.into(), n1.into(), n2.into()],
            face: t.face().into(),
            p: [p0.into(), p1.into(), p2.into()],
            e: [(p1 - p0).into(), (p2 - p0).into()],
        }
    }
}

/// The normals and positions of a batch's samples.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Geometry<'a> {
    /// Given per sample.
    Given { normals: Soa3<'a>, positions: Option<Soa3<'a>> },
    /// On one triangle, at the weights `bary` (`x` holds the `w₀`s); positions formed only
    /// if `positions`.
    Triangle { corners: &'a Corners, bary: Soa3<'a>, positions: bool },
    /// Sample `i` on `table[ids[i]]` (NaN normal and position past the table's end).
    Table { table: &'a [PhongTriangle], ids: &'a [u32], bary: Soa3<'a>, positions: bool },
}

/// What the loop shades: the geometry and the optional per-sample albedo of [`Samples`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Input<'a> {
    pub(crate) geometry: Geometry<'a>,
    pub(crate) diffuse: Option<SoaRgb<'a>>,
    pub(crate) specular: Option<SoaRgb<'a>>,
}

impl<'a> From<Samples<'a>> for Input<'a> {
    #[inline(always)]
    fn from(s: Samples<'a>) -> Input<'a> {
        Input {
            geometry: Geometry::Given { normals: s.normals, positions: s.positions },
            diffuse: s.diffuse,
            specular: s.specular,
        }
    }
}

/// The per-sample inputs of one iteration, in registers.
pub(super) struct Regs<I: Isa, const U: usize> {
    pub(super) n: [[I::F; U]; 3],
    pub(super) p: [[I::F; U]; 3],
}

/// `&x[i..]`, in range wherever it is called; empty otherwise, never a panic.
#[inline(always)]
fn from(x: &[f32], i: usize) -> &[f32] {
    x.get(i..).unwrap_or_default()
}

impl<'a> Input<'a> {
    /// The same samples without positions (a scene that reads none).
    #[inline(always)]
    pub(super) fn without_positions(self) -> Input<'a> {
        let geometry = match self.geometry {
            Geometry::Given { normals, .. } => Geometry::Given { normals, positions: None },
            Geometry::Triangle { corners, bary, .. } => Geometry::Triangle { corners, bary, positions: false },
            Geometry::Table { table, ids, bary, .. } => Geometry::Table { table, ids, bary, positions: false },
        };
        Input { geometry, ..self }
    }

    /// The samples `range`, `None` if it is out of range of any slice: every slice of `Some`
    /// has the length `range.len()`, which the optimiser then knows. Inlined: the loop calls
    /// it per iteration.
    #[inline(always)]
    pub(super) fn try_slice(&self, range: core::ops::Range<usize>) -> Option<Input<'a>> {
        let cut = |x: &'a [f32]| x.get(range.clone());
        let v = |s: Soa3<'a>| Some(Soa3 { x: cut(s.x)?, y: cut(s.y)?, z: cut(s.z)? });
        let c = |s: SoaRgb<'a>| Some(SoaRgb { r: cut(s.r)?, g: cut(s.g)?, b: cut(s.b)? });
        let geometry = match self.geometry {
            Geometry::Given { normals, positions } => Geometry::Given {
                normals: v(normals)?,
                positions: match positions {
                    Some(x) => Some(v(x)?),
                    None => None,
                },
            },
            Geometry::Triangle { corners, bary, positions } => {
                Geometry::Triangle { corners, bary: v(bary)?, positions }
            }
            Geometry::Table { table, ids, bary, positions } => {
                Geometry::Table { table, ids: ids.get(range.clone())?, bary: v(bary)?, positions }
            }
        };
        Some(Input {
            geometry,
            diffuse: match self.diffuse {
                Some(x) => Some(c(x)?),
                None => None,
            },
            specular: match self.specular {
                Some(x) => Some(c(x)?),
                None => None,
            },
        })
    }

    /// [`try_slice`](Input::try_slice), or no samples if out of range (never: the lengths
    /// are checked first).
    pub(super) fn slice(&self, range: core::ops::Range<usize>) -> Input<'a> {
        let empty = Soa3 { x: &[], y: &[], z: &[] };
        self.try_slice(range).unwrap_or(Input {
            geometry: Geometry::Given { normals: empty, positions: None },
            diffuse: None,
            specular: None,
        })
    }

    /// Sample `i`'s normal (not normalised) and position (zero where the loop reads none),
    /// the values the loop shades: for the per-sample path. NaN out of range (never).
    #[inline(always)]
    pub(super) fn at(&self, i: usize) -> (Vec3, Vec3) {
        let get = |s: &[f32]| s.get(i).copied().unwrap_or(f32::NAN);
        let vec = |s: Soa3<'_>| Vec3::new(get(s.x), get(s.y), get(s.z));
        match self.geometry {
            Geometry::Given { normals, positions } => (vec(normals), positions.map_or(Vec3::ZERO, vec)),
            Geometry::Triangle { corners, bary, positions } => {
                interpolated(corners, [get(bary.x), get(bary.y), get(bary.z)], positions)
            }
            Geometry::Table { table, ids, bary, positions } => {
                let c = Corners::of(triangle(table, ids.get(i).copied()));
                interpolated(&c, [get(bary.x), get(bary.y), get(bary.z)], positions)
            }
        }
    }

    /// The normals and positions of one iteration (`self` cut to `W·U` samples).
    #[inline(always)]
    pub(super) fn regs<I: Isa, const U: usize>(&self, isa: I) -> Regs<I, U> {
        let zero = isa.splat(0.0);
        let mut r = Regs::<I, U> { n: [[zero; U]; 3], p: [[zero; U]; 3] };
        match self.geometry {
            Geometry::Given { normals, positions } => {
                for u in 0..U {
                    let i = u * I::W;
                    r.n[0][u] = isa.load(from(normals.x, i));
                    r.n[1][u] = isa.load(from(normals.y, i));
                    r.n[2][u] = isa.load(from(normals.z, i));
                    if let Some(p) = positions {
                        r.p[0][u] = isa.load(from(p.x, i));
                        r.p[1][u] = isa.load(from(p.y, i));
                        r.p[2][u] = isa.load(from(p.z, i));
                    }
                }
            }
            Geometry::Triangle { corners, bary, positions } => broadcast(isa, corners, bary, positions, &mut r),
            Geometry::Table { table, ids, bary, positions } => lanes(isa, table, ids, bary, positions, &mut r),
        }
        r
    }
}

/// `table[id]`, or NaN everywhere past its end.
#[inline(always)]
fn triangle(table: &[PhongTriangle], id: Option<u32>) -> &PhongTriangle {
    id.and_then(|i| table.get(i as usize)).unwrap_or(&PhongTriangle::MISSING)
}

/// One sample's `N` (or the face normal where it cancels) and, if `positions`, `P`: the
/// scalar form of [`broadcast`], the same operations in the same order.
#[inline(always)]
fn interpolated(c: &Corners, [w0, w1, w2]: [f32; 3], positions: bool) -> (Vec3, Vec3) {
    let [n0, n1, n2] = c.n;
    let m = [
        n0[0] * w0 + n1[0] * w1 + n2[0] * w2,
        n0[1] * w0 + n1[1] * w1 + n2[1] * w2,
        n0[2] * w0 + n1[2] * w1 + n2[2] * w2,
    ];
    let len2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
    let scale = w0.abs() + w1.abs() + w2.abs();
    // `!(a <= b)` rather than `a > b`: NaN keeps `m`.
    let keep = !(len2 <= PhongTriangle::CANCELLED * scale * scale || len2 == f32::INFINITY);
    let n = Vec3::from(if keep { m } else { c.face });
    if !positions {
        return (n, Vec3::ZERO);
    }
    let [p0, p1, p2] = c.p;
    let [e1, e2] = c.e;
    let q =
        Vec3::new(p0[0] + e1[0] * w1 + e2[0] * w2, p0[1] + e1[1] * w1 + e2[1] * w2, p0[2] + e1[2] * w1 + e2[2] * w2);
    if q.is_finite() {
        return (n, q);
    }
    (
        n,
        Vec3::new(
            p0[0] * w0 + p1[0] * w1 + p2[0] * w2,
            p0[1] * w0 + p1[1] * w1 + p2[1] * w2,
            p0[2] * w0 + p1[2] * w1 + p2[2] * w2,
        ),
    )
}

/// `a·b` then `+ c`, two roundings (no FMA: the bits of the scalar interpolation).
#[inline(always)]
fn mul_add<I: Isa>(isa: I, a: I::F, b: I::F, c: I::F) -> I::F {
    isa.add(c, isa.mul(a, b))
}

/// One register's triangle constants, per lane (broadcast, or selected run by run).
#[derive(Clone, Copy)]
struct Lanes<F> {
    n: [[F; 3]; 3],
    face: [F; 3],
    p0: [F; 3],
    e: [[F; 3]; 2],
}

impl<F: Copy> Lanes<F> {
    /// The constants of `c`, each through `f` (a broadcast).
    #[inline(always)]
    fn of(c: &Corners, f: impl Fn(f32) -> F) -> Lanes<F> {
        let v = |x: [f32; 3]| [f(x[0]), f(x[1]), f(x[2])];
        Lanes { n: [v(c.n[0]), v(c.n[1]), v(c.n[2])], face: v(c.face), p0: v(c.p[0]), e: [v(c.e[0]), v(c.e[1])] }
    }
}

/// One register's `N`, and `P` if `positions`, from its lanes' constants (see the module
/// docs for the formulas); also the mask of lanes whose fast-form `P` is finite.
#[inline(always)]
fn interpolate_reg<I: Isa>(isa: I, w: [I::F; 3], c: &Lanes<I::F>, positions: bool) -> ([I::F; 3], [I::F; 3], I::M) {
    let inf = isa.splat(f32::INFINITY);
    let [n0, n1, n2] = c.n;
    // (n₀·w₀ + n₁·w₁) + n₂·w₂ per component, as `n0.x * w0 + n1.x * w1 + n2.x * w2`.
    let m: [I::F; 3] =
        core::array::from_fn(|k| mul_add(isa, w[2], n2[k], mul_add(isa, w[1], n1[k], isa.mul(w[0], n0[k]))));
    let len2 = isa.add(isa.add(isa.mul(m[0], m[0]), isa.mul(m[1], m[1])), isa.mul(m[2], m[2]));
    let scale = isa.add(isa.add(isa.abs(w[0]), isa.abs(w[1])), isa.abs(w[2]));
    let limit = isa.mul(isa.mul(isa.splat(PhongTriangle::CANCELLED), scale), scale);
    // Cancelled where ‖m‖² ≤ limit or ‖m‖² = ∞ (‖m‖² ≥ 0 or NaN); NaN keeps m.
    let (cut, huge) = (isa.le(len2, limit), isa.ge(len2, inf));
    let n: [I::F; 3] = core::array::from_fn(|k| isa.select(huge, c.face[k], isa.select(cut, c.face[k], m[k])));
    if !positions {
        return (n, [isa.splat(0.0); 3], isa.ge(inf, inf));
    }
    let [e1, e2] = c.e;
    // (p₀ + e₁·w₁) + e₂·w₂, as `p0.x + e1.x * w1 + e2.x * w2`.
    let q: [I::F; 3] = core::array::from_fn(|k| mul_add(isa, w[2], e2[k], mul_add(isa, w[1], e1[k], c.p0[k])));
    let finite = isa.and(isa.and(isa.lt(isa.abs(q[0]), inf), isa.lt(isa.abs(q[1]), inf)), isa.lt(isa.abs(q[2]), inf));
    (n, q, finite)
}

/// The lanes of the block at register `u` whose mask bits are clear: their positions by
/// the weighted sum `(w₀·p₀ + w₁·p₁) + w₂·p₂` (the cold form, where an edge overflowed or
/// an input is NaN), the triangle's corners broadcast.
#[inline(always)]
fn cold_positions<I: Isa>(isa: I, w: [I::F; 3], c: &Corners, finite: I::M, q: [I::F; 3]) -> [I::F; 3] {
    let [p0, p1, p2] = c.p;
    core::array::from_fn(|k| {
        let s =
            mul_add(isa, w[2], isa.splat(p2[k]), mul_add(isa, w[1], isa.splat(p1[k]), isa.mul(w[0], isa.splat(p0[k]))));
        isa.select(finite, q[k], s)
    })
}

/// The weights of register `u` of a block.
#[inline(always)]
fn weights<I: Isa>(isa: I, bary: Soa3<'_>, u: usize) -> [I::F; 3] {
    let i = u * I::W;
    [isa.load(from(bary.x, i)), isa.load(from(bary.y, i)), isa.load(from(bary.z, i))]
}

/// One iteration's `N` and `P` on one triangle, its constants broadcast (see the module
/// docs for the formulas).
#[inline(always)]
fn broadcast<I: Isa, const U: usize>(isa: I, c: &Corners, bary: Soa3<'_>, positions: bool, r: &mut Regs<I, U>) {
    let all = if I::W == 32 { u32::MAX } else { (1 << I::W) - 1 };
    let lanes = Lanes::of(c, |x| isa.splat(x));
    for u in 0..U {
        let w = weights(isa, bary, u);
        let (n, mut q, finite) = interpolate_reg(isa, w, &lanes, positions);
        if positions && isa.bits(finite) != all {
            q = cold_positions(isa, w, c, finite, q);
        }
        for k in 0..3 {
            r.n[k][u] = n[k];
            r.p[k][u] = q[k];
        }
    }
}

/// `0, 1, 2, …`: each lane's place in an iteration.
const IOTA: [f32; MAX_STEP] = {
    let mut a = [0.0; MAX_STEP];
    let mut i = 0;
    while i < MAX_STEP {
        a[i] = i as f32;
        i += 1;
    }
    a
};

/// One iteration's `N` and `P` from a table: broadcast where the block is one triangle;
/// else, per register, each run of one triangle's constants selected into the lanes it
/// covers (a block of `W·U ≤ 32` samples has a few runs: a visibility buffer's average
/// run is a few pixels), then one interpolation for the register. Where a fast-form
/// position is not finite (rare), that register's lanes are interpolated one by one in
/// scalar code instead.
#[inline(always)]
fn lanes<I: Isa, const U: usize>(
    isa: I,
    table: &[PhongTriangle],
    ids: &[u32],
    bary: Soa3<'_>,
    positions: bool,
    r: &mut Regs<I, U>,
) {
    let first = ids.first().copied();
    if ids.iter().all(|&i| Some(i) == first) {
        let c = Corners::of(triangle(table, first));
        broadcast(isa, &c, bary, positions, r);
        return;
    }
    let all = if I::W == 32 { u32::MAX } else { (1 << I::W) - 1 };
    let step = I::W * U;
    // Bit j: a run starts at sample j (sample 0 always; `ids` has `step ≤ 32` samples).
    let mut starts = 1_u32;
    for (j, pair) in ids.windows(2).enumerate() {
        starts |= u32::from(pair.first() != pair.last()) << ((j + 1) & 31);
    }
    let zero = isa.splat(0.0);
    for u in 0..U {
        let (lo, hi) = (u * I::W, (u + 1) * I::W);
        let at = isa.load(from(&IOTA, lo));
        let mut c = Lanes { n: [[zero; 3]; 3], face: [zero; 3], p0: [zero; 3], e: [[zero; 3]; 2] };
        let mut bits = starts;
        while bits != 0 {
            let a = bits.trailing_zeros() as usize;
            bits &= bits.wrapping_sub(1);
            let b = if bits == 0 { step } else { bits.trailing_zeros() as usize };
            if b <= lo || a >= hi {
                continue;
            }
            let t = Corners::of(triangle(table, ids.get(a).copied()));
            let m = isa.and(isa.ge(at, isa.splat(a as f32)), isa.lt(at, isa.splat(b as f32)));
            let t = Lanes::of(&t, |x| isa.splat(x));
            let pick = |x: [I::F; 3], y: [I::F; 3]| {
                [isa.select(m, x[0], y[0]), isa.select(m, x[1], y[1]), isa.select(m, x[2], y[2])]
            };
            c.n = [pick(t.n[0], c.n[0]), pick(t.n[1], c.n[1]), pick(t.n[2], c.n[2])];
            c.face = pick(t.face, c.face);
            if positions {
                c.p0 = pick(t.p0, c.p0);
                c.e = [pick(t.e[0], c.e[0]), pick(t.e[1], c.e[1])];
            }
        }
        let w = weights(isa, bary, u);
        let (n, q, finite) = interpolate_reg(isa, w, &c, positions);
        for k in 0..3 {
            r.n[k][u] = n[k];
            r.p[k][u] = q[k];
        }
        if positions && isa.bits(finite) != all {
            scalar_lanes(isa, table, ids, bary, u, r);
        }
    }
}

/// Register `u` of a table block, lane by lane in scalar code through a stack array (the
/// cold form of [`lanes`]).
#[cold]
#[inline(never)]
fn scalar_lanes<I: Isa, const U: usize>(
    isa: I,
    table: &[PhongTriangle],
    ids: &[u32],
    bary: Soa3<'_>,
    u: usize,
    r: &mut Regs<I, U>,
) {
    let mut n = [[0.0_f32; MAX_STEP]; 3];
    let mut p = [[0.0_f32; MAX_STEP]; 3];
    let lo = u * I::W;
    let weights = from(bary.x, lo).iter().zip(from(bary.y, lo)).zip(from(bary.z, lo));
    let ids = ids.get(lo..).unwrap_or_default();
    for (j, ((&id, ((&w0, &w1), &w2)), _)) in ids.iter().zip(weights).zip(0..I::W).enumerate() {
        let c = Corners::of(triangle(table, Some(id)));
        let (m, q) = interpolated(&c, [w0, w1, w2], true);
        let (m, q): ([f32; 3], [f32; 3]) = (m.into(), q.into());
        for ((n, p), (m, q)) in n.iter_mut().zip(p.iter_mut()).zip(m.into_iter().zip(q)) {
            if let (Some(nk), Some(pk)) = (n.get_mut(j), p.get_mut(j)) {
                (*nk, *pk) = (m, q);
            }
        }
    }
    for k in 0..3 {
        r.n[k][u] = isa.load(&n[k]);
        r.p[k][u] = isa.load(&p[k]);
    }
}

/// A tail's samples copied into whole-iteration buffers, padded (normal +z, weights
/// (1, 0, 0) on the first triangle, position 0, albedo 1).
pub(super) struct Padded {
    /// The normals or the weights.
    a: [[f32; MAX_STEP]; 3],
    p: Option<[[f32; MAX_STEP]; 3]>,
    d: Option<[[f32; MAX_STEP]; 3]>,
    s: Option<[[f32; MAX_STEP]; 3]>,
    ids: [u32; MAX_STEP],
}

/// `x[r]`, in range wherever it is called; empty otherwise, never a panic.
fn within(x: &[f32], r: core::ops::Range<usize>) -> &[f32] {
    x.get(r).unwrap_or_default()
}

impl Padded {
    /// The samples `r` (fewer than [`MAX_STEP`]) of `src`.
    #[inline(always)]
    pub(super) fn new(src: &Input<'_>, r: core::ops::Range<usize>) -> Padded {
        // Copies by zipping (in range, `len < W·U ≤ MAX_STEP`; never a panic: no-panic/).
        let copy = |to: &mut [f32], from: &[f32]| to.iter_mut().zip(from).for_each(|(t, &f)| *t = f);
        let fill = |s: Soa3<'_>, pad: [f32; 3]| {
            let mut a = [[pad[0]; MAX_STEP], [pad[1]; MAX_STEP], [pad[2]; MAX_STEP]];
            copy(&mut a[0], within(s.x, r.clone()));
            copy(&mut a[1], within(s.y, r.clone()));
            copy(&mut a[2], within(s.z, r.clone()));
            a
        };
        let rgb = |c: SoaRgb<'_>| fill(Soa3 { x: c.r, y: c.g, z: c.b }, [1.0; 3]);
        let mut ids = [0; MAX_STEP];
        let (a, p) = match src.geometry {
            Geometry::Given { normals, positions } => {
                (fill(normals, [0.0, 0.0, 1.0]), positions.map(|p| fill(p, [0.0; 3])))
            }
            Geometry::Triangle { bary, .. } => (fill(bary, [1.0, 0.0, 0.0]), None),
            Geometry::Table { ids: from_ids, bary, .. } => {
                let first = from_ids.get(r.start).copied().unwrap_or(0);
                ids = [first; MAX_STEP];
                ids.iter_mut().zip(from_ids.get(r.clone()).unwrap_or_default()).for_each(|(t, &f)| *t = f);
                (fill(bary, [1.0, 0.0, 0.0]), None)
            }
        };
        Padded { a, p, d: src.diffuse.map(rgb), s: src.specular.map(rgb), ids }
    }

    /// The padded samples as a source of `len` samples (`src`: the one they came from).
    #[inline(always)]
    pub(super) fn source<'b>(&'b self, src: &Input<'b>, len: usize) -> Input<'b> {
        let cut = |a: &'b [f32; MAX_STEP]| a.get(..len).unwrap_or_default();
        let soa = |a: &'b [[f32; MAX_STEP]; 3]| Soa3 { x: cut(&a[0]), y: cut(&a[1]), z: cut(&a[2]) };
        let col = |a: &'b [[f32; MAX_STEP]; 3]| SoaRgb { r: cut(&a[0]), g: cut(&a[1]), b: cut(&a[2]) };
        let geometry = match src.geometry {
            Geometry::Given { .. } => Geometry::Given { normals: soa(&self.a), positions: self.p.as_ref().map(soa) },
            Geometry::Triangle { corners, positions, .. } => {
                Geometry::Triangle { corners, bary: soa(&self.a), positions }
            }
            Geometry::Table { table, positions, .. } => {
                Geometry::Table { table, ids: self.ids.get(..len).unwrap_or_default(), bary: soa(&self.a), positions }
            }
        };
        Input { geometry, diffuse: self.d.as_ref().map(col), specular: self.s.as_ref().map(col) }
    }
}
