//! A triangle's Phong-shading inputs prepared once per mesh, and the interpolation of many
//! samples of many triangles in one pass (a deferred renderer's visibility buffer).

use super::span::{interpolate, interpolate_normals};
use super::triangle::Triangle;
use crate::batch::{BatchError, Soa3, Soa3Mut};
use glam::Vec3;

/// Samples a run of one triangle is interpolated in at a time (one AVX-512 register, two
/// AVX2 registers per component).
const LANES: usize = 16;

/// A triangle prepared for Phong shading without a scene: its unit vertex normals, its unit
/// face normal (the fallback where the interpolated normal cancels) and its corners, what
/// [`PhongShading::new`](super::PhongShading::new) computes from a [`Triangle`] before it
/// copies the lighting and the material.
///
/// A renderer builds one per mesh triangle once, when it loads (uploads) the mesh, and keeps
/// them in a slice indexed by triangle: [`PhongTriangle::interpolate_many`] then reads the
/// normals and positions of any mix of triangles' samples from it, in the order a
/// visibility buffer holds them, without preparing anything per frame.
///
/// ```
/// use phong::shading::{PhongTriangle, Triangle};
/// use glam::Vec3;
/// // A vertex normal of length 2 is stored unit; the face normal is +z.
/// let t = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z * 2.0, Vec3::Z, Vec3::X]));
/// assert_eq!(t.normals(), [Vec3::Z, Vec3::Z, Vec3::X]);
/// assert_eq!(t.face(), Vec3::Z);
/// assert_eq!(t.positions(), [Vec3::ZERO, Vec3::X, Vec3::Y]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
// 84 bytes padded to 96, so that a row never straddles more than two cache lines.
#[repr(C, align(32))]
pub struct PhongTriangle {
    normals: [Vec3; 3],
    face: Vec3,
    positions: [Vec3; 3],
}

impl PhongTriangle {
    /// What an index past the table reads: NaN everywhere, so its samples shade NaN.
    const MISSING: PhongTriangle =
        PhongTriangle { normals: [Vec3::NAN; 3], face: Vec3::NAN, positions: [Vec3::NAN; 3] };

    /// Prepares a triangle: the vertex normals made unit (a zero one replaced by the face
    /// normal) and the face normal ([`Triangle::face_normal`]), exactly as
    /// [`PhongShading::new`](super::PhongShading::new) prepares them; the corners as given.
    ///
    /// ```
    /// use phong::shading::{PhongTriangle, Triangle};
    /// use glam::Vec3;
    /// // A zero vertex normal takes the face normal (+z for this counter-clockwise face).
    /// let t = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::ZERO, Vec3::Z, Vec3::Z]));
    /// assert_eq!(t.normals()[0], Vec3::Z);
    /// ```
    #[must_use]
    pub fn new(triangle: &Triangle) -> PhongTriangle {
        let (normals, face) = triangle.unit_normals();
        PhongTriangle { normals, face, positions: triangle.positions }
    }

    /// The unit vertex normals.
    ///
    /// ```
    /// use phong::shading::{PhongTriangle, Triangle};
    /// use glam::Vec3;
    /// let t = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Y * 3.0; 3]));
    /// assert_eq!(t.normals(), [Vec3::Y; 3]);
    /// ```
    #[must_use]
    pub fn normals(&self) -> [Vec3; 3] {
        self.normals
    }

    /// The unit face normal, turned to agree with the vertex normals.
    ///
    /// ```
    /// use phong::shading::{PhongTriangle, Triangle};
    /// use glam::Vec3;
    /// // Clockwise seen from +z, vertex normals −z: the face normal is −z.
    /// let t = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::Y, Vec3::X], [Vec3::NEG_Z; 3]));
    /// assert_eq!(t.face(), Vec3::NEG_Z);
    /// ```
    #[must_use]
    pub fn face(&self) -> Vec3 {
        self.face
    }

    /// The corners, as given.
    ///
    /// ```
    /// use phong::shading::{PhongTriangle, Triangle};
    /// use glam::Vec3;
    /// let t = PhongTriangle::new(&Triangle::new([Vec3::ONE, Vec3::X, Vec3::Y], [Vec3::Z; 3]));
    /// assert_eq!(t.positions()[0], Vec3::ONE);
    /// ```
    #[must_use]
    pub fn positions(&self) -> [Vec3; 3] {
        self.positions
    }

    /// The normals (and positions) Phong shading hands to the batch loop, for many samples
    /// of many triangles: sample `i` lies on triangle `table[ids[i]]` at weights
    /// `(bary.x[i], bary.y[i], bary.z[i])`. For gathering a visibility buffer's samples of
    /// one material and shading them with one [`PreparedScene::shade`](crate::batch::PreparedScene::shade)
    /// call per thousand or so samples.
    ///
    /// - Per sample, the operations of [`PhongShading::interpolate`](super::PhongShading::interpolate)
    ///   on that triangle: `normals[i] = w₀·n₀ + w₁·n₁ + w₂·n₂`, not normalised, or the face
    ///   normal where it cancels (`‖m‖² ≤ 10⁻⁸·(|w₀| + |w₁| + |w₂|)²`); `positions[i] =
    ///   p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)` if `positions` is given. So the results are the
    ///   same bits as `PhongShading::new(…, &triangle).interpolate(…)` on each sample, and
    ///   shading them gives the bits of [`Prepared::shade_span`](super::Prepared::shade_span).
    /// - Consecutive samples of one triangle (a visibility buffer's runs along a row) are
    ///   interpolated 16 at a time with that triangle's data held in registers;
    ///   samples need not be grouped, but the pass is fastest when they are.
    /// - An index not below `table.len()` gives NaN normals and positions (and so NaN
    ///   colours from the batch), never a panic.
    /// - Error (nothing written): [`BatchError::LengthMismatch`] if a slice's length
    ///   differs from `ids`'s.
    ///
    /// ```
    /// use phong::batch::{Soa3, Soa3Mut};
    /// use phong::shading::{PhongTriangle, Triangle};
    /// use glam::Vec3;
    /// let up = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::X]));
    /// let far = PhongTriangle::new(&Triangle::new([Vec3::Z; 3], [Vec3::Y; 3]));
    /// let table = [up, far];
    /// // Sample 0: halfway from vertex 0 to vertex 1 of `up`: N = (½, 0, ½), P = (½, 0, 0).
    /// // Sample 1: on `far`, whose corners coincide: N = +y, P = (0, 0, 1).
    /// let (w0, w1, w2) = ([0.5, 0.2], [0.5, 0.3], [0.0, 0.5]);
    /// let (mut nx, mut ny, mut nz) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// let (mut px, mut py, mut pz) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// PhongTriangle::interpolate_many(
    ///     &table,
    ///     &[0, 1],
    ///     Soa3 { x: &w0, y: &w1, z: &w2 },
    ///     Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
    ///     Some(Soa3Mut { x: &mut px, y: &mut py, z: &mut pz }),
    /// )?;
    /// assert_eq!((nx[0], ny[0], nz[0]), (0.5, 0.0, 0.5));
    /// assert_eq!((px[0], py[0], pz[0]), (0.5, 0.0, 0.0));
    /// assert_eq!((nx[1], ny[1], nz[1]), (0.0, 0.2 + 0.3 + 0.5, 0.0));
    /// assert_eq!((px[1], py[1], pz[1]), (0.0, 0.0, 1.0));
    /// # Ok::<(), phong::batch::BatchError>(())
    /// ```
    pub fn interpolate_many(
        table: &[PhongTriangle],
        ids: &[u32],
        bary: Soa3<'_>,
        normals: Soa3Mut<'_>,
        positions: Option<Soa3Mut<'_>>,
    ) -> Result<(), BatchError> {
        let expected = ids.len();
        let lengths = [
            ("bary.x", Some(bary.x.len())),
            ("bary.y", Some(bary.y.len())),
            ("bary.z", Some(bary.z.len())),
            ("normals.x", Some(normals.x.len())),
            ("normals.y", Some(normals.y.len())),
            ("normals.z", Some(normals.z.len())),
            ("positions.x", positions.as_ref().map(|p| p.x.len())),
            ("positions.y", positions.as_ref().map(|p| p.y.len())),
            ("positions.z", positions.as_ref().map(|p| p.z.len())),
        ];
        crate::batch::same_lengths(expected, &lengths)?;
        let Soa3Mut { x, y, z } = normals;
        interpolate_runs(table, ids, [bary.x, bary.y, bary.z], [x, y, z], positions.map(|q| [q.x, q.y, q.z]));
        Ok(())
    }
}

/// [`PhongTriangle::interpolate_many`] after its length checks, compiled for AVX-512, AVX2
/// and the baseline and picked at run time (`multiversion`), as the span's interpolation is.
///
/// Cut into runs of one triangle; a run is interpolated [`LANES`] samples at a time into
/// `c..c + LANES` even where it ends before `c + LANES`: the samples past its end are
/// overwritten by the runs after it (every sample belongs to one), so each block has a
/// constant length the compiler turns into straight-line vector code. Only the last
/// `LANES − 1` samples of the buffers take a variable-length block.
#[cfg_attr(
    feature = "simd",
    multiversion::multiversion(targets(
        "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
        "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
        "aarch64+neon",
    ))
)]
fn interpolate_runs(
    table: &[PhongTriangle],
    ids: &[u32],
    w: [&[f32]; 3],
    n: [&mut [f32]; 3],
    mut q: Option<[&mut [f32]; 3]>,
) {
    let len = ids.len();
    let [nx, ny, nz] = n;
    // Every access below is `get`/`get_mut`/`first_chunk` (the lengths are checked equal
    // first, so none falls back): no panic path is compiled (no-panic/ proves it).
    let mut run = |start: usize, end: usize| {
        let t = ids.get(start).and_then(|&i| table.get(i as usize)).unwrap_or(&PhongTriangle::MISSING);
        let mut c = start;
        while c < end {
            // A full block where one fits before the end of the buffers (arrays, so the
            // length is a constant), else the rest of the run.
            let full = (chunk(w[0], c), chunk(w[1], c), chunk(w[2], c));
            let n = (chunk_mut(nx, c), chunk_mut(ny, c), chunk_mut(nz, c));
            if let ((Some(w0), Some(w1), Some(w2)), (Some(x), Some(y), Some(z))) = (full, n) {
                block(t, [w0, w1, w2], [x, y, z], q.as_mut().map(|[x, y, z]| [tail(x, c), tail(y, c), tail(z, c)]));
            } else {
                let r = c..end;
                let w = [cut(w[0], r.clone()), cut(w[1], r.clone()), cut(w[2], r.clone())];
                interpolate_normals(
                    &t.normals,
                    t.face,
                    w,
                    [cut_mut(nx, r.clone()), cut_mut(ny, r.clone()), cut_mut(nz, r.clone())],
                );
                if let Some([qx, qy, qz]) = &mut q {
                    interpolate(&t.positions, w, [cut_mut(qx, r.clone()), cut_mut(qy, r.clone()), cut_mut(qz, r)]);
                }
            }
            c += LANES;
        }
    };
    // The runs' boundaries 64 samples at a time, as bits (a vector compare), visited in
    // order: one mispredicted branch per 64 samples instead of one per run, as a
    // sample-by-sample scan for the end of each run would take.
    let mut start = 0;
    let mut base = 0;
    while base < len {
        let mut mask = boundaries(ids, base);
        while mask != 0 {
            let end = base + mask.trailing_zeros() as usize;
            mask &= mask - 1;
            run(start, end);
            start = end;
        }
        base += 64;
    }
    if start < len {
        run(start, len);
    }
}

/// `x[c..c + LANES]` as an array, if in range.
#[inline(always)]
fn chunk(x: &[f32], c: usize) -> Option<&[f32; LANES]> {
    x.get(c..)?.first_chunk::<LANES>()
}

/// [`chunk`] for an output.
#[inline(always)]
fn chunk_mut(x: &mut [f32], c: usize) -> Option<&mut [f32; LANES]> {
    x.get_mut(c..)?.first_chunk_mut::<LANES>()
}

/// `x[c..]` of an output (in range; empty otherwise, never a panic).
#[inline(always)]
fn tail(x: &mut [f32], c: usize) -> &mut [f32] {
    x.get_mut(c..).unwrap_or_default()
}

/// `x[r]` (in range; empty otherwise, never a panic).
#[inline(always)]
fn cut(x: &[f32], r: core::ops::Range<usize>) -> &[f32] {
    x.get(r).unwrap_or_default()
}

/// [`cut`] for an output.
#[inline(always)]
fn cut_mut(x: &mut [f32], r: core::ops::Range<usize>) -> &mut [f32] {
    x.get_mut(r).unwrap_or_default()
}

/// Bit `j` set where sample `base + j` (below `ids.len()`) starts a new run: its triangle
/// is not the one of the sample before it. Sample 0 starts no run (it is the first).
#[inline(always)]
fn boundaries(ids: &[u32], base: usize) -> u64 {
    let mut mask = 0;
    let before = base.checked_sub(1).and_then(|b| ids.get(b..)).and_then(|s| s.first_chunk::<65>());
    if let Some(pair) = before {
        // `pair[j]` is sample `base + j − 1`: a whole word of compares, constant length.
        for (j, w) in pair.windows(2).enumerate() {
            mask |= u64::from(w.first() != w.last()) << j;
        }
    } else {
        // The first word (sample `base` = 0 starts no run) or the last, shorter one.
        let from = base.saturating_sub(1);
        let part = ids.get(from..ids.len().min(base + 64)).unwrap_or_default();
        let skip = usize::from(base == 0);
        for (j, w) in part.windows(2).enumerate() {
            mask |= u64::from(w.first() != w.last()) << (j + skip);
        }
    }
    mask
}

/// One block of [`LANES`] samples of triangle `t` (`q`: the positions from the block's
/// first sample on, at least [`LANES`] long since the normals are).
#[inline(always)]
fn block(t: &PhongTriangle, w: [&[f32; LANES]; 3], n: [&mut [f32; LANES]; 3], q: Option<[&mut [f32]; 3]>) {
    let [x, y, z] = n;
    interpolate_normals(&t.normals, t.face, [w[0], w[1], w[2]], [x, y, z]);
    if let Some([qx, qy, qz]) = q
        && let (Some(qx), Some(qy), Some(qz)) =
            (qx.first_chunk_mut::<LANES>(), qy.first_chunk_mut::<LANES>(), qz.first_chunk_mut::<LANES>())
    {
        interpolate(&t.positions, [w[0], w[1], w[2]], [qx, qy, qz]);
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_longer_than_a_block_and_an_unknown_index() {
        // Two triangles with constant normals +x and +y; 37 samples: 20 of the first,
        // 1 of an index past the table, 16 of the second (blocks overrun both runs).
        let a = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X; 3]));
        let b = PhongTriangle::new(&Triangle::new([Vec3::Z, Vec3::X, Vec3::Y], [Vec3::Y; 3]));
        let mut ids = [0_u32; 37];
        ids[20] = 7;
        ids[21..].fill(1);
        let (w0, w1, w2) = ([1.0_f32; 37], [0.0_f32; 37], [0.0_f32; 37]);
        let (mut nx, mut ny, mut nz) = ([0.0; 37], [0.0; 37], [0.0; 37]);
        let (mut px, mut py, mut pz) = ([0.0; 37], [0.0; 37], [0.0; 37]);
        PhongTriangle::interpolate_many(
            &[a, b],
            &ids,
            Soa3 { x: &w0, y: &w1, z: &w2 },
            Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
            Some(Soa3Mut { x: &mut px, y: &mut py, z: &mut pz }),
        )
        .unwrap();
        for i in 0..37 {
            // At w = (1, 0, 0): N = n₀ and P = p₀ exactly.
            let (n, p) = match i {
                0..20 => (Vec3::X, Vec3::ZERO),
                20 => (Vec3::NAN, Vec3::NAN),
                _ => (Vec3::Y, Vec3::Z),
            };
            let (gn, gp) = (Vec3::new(nx[i], ny[i], nz[i]), Vec3::new(px[i], py[i], pz[i]));
            if i == 20 {
                assert!(gn.is_nan() && gp.is_nan(), "sample {i}: {gn} {gp}");
            } else {
                assert_eq!((gn, gp), (n, p), "sample {i}");
            }
        }
    }

    #[test]
    fn an_overflowing_edge_takes_the_weighted_sum_as_position_at_does() {
        // Corners of opposite sign near f32::MAX: p₁ − p₀ overflows, so `position_at` (and
        // the pass) fall back to w₀·p₀ + w₁·p₁ + w₂·p₂ for every sample of this triangle.
        let big = 3.0e38_f32;
        let tri = Triangle::new([Vec3::splat(-big), Vec3::new(big, 0.0, 0.0), Vec3::new(0.0, big, 0.0)], [Vec3::Z; 3]);
        let table = [PhongTriangle::new(&tri)];
        let w0 = [1.0, 0.5, 0.25, 0.0, 0.2];
        let w1 = [0.0, 0.5, 0.25, 1.0, 0.3];
        let w2 = [0.0, 0.0, 0.5, 0.0, 0.5];
        let (mut nx, mut ny, mut nz) = ([0.0; 5], [0.0; 5], [0.0; 5]);
        let (mut px, mut py, mut pz) = ([0.0; 5], [0.0; 5], [0.0; 5]);
        PhongTriangle::interpolate_many(
            &table,
            &[0; 5],
            Soa3 { x: &w0, y: &w1, z: &w2 },
            Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
            Some(Soa3Mut { x: &mut px, y: &mut py, z: &mut pz }),
        )
        .unwrap();
        for i in 0..5 {
            let want = tri.position_at(Vec3::new(w0[i], w1[i], w2[i]));
            assert!(want.is_finite(), "sample {i}: {want}");
            assert_eq!(Vec3::new(px[i], py[i], pz[i]), want, "sample {i}");
        }
    }

    #[test]
    fn a_short_slice_names_itself_and_writes_nothing() {
        let a = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X; 3]));
        let w = [1.0_f32; 2];
        let (mut nx, mut ny, mut nz) = ([7.0; 2], [7.0; 2], [7.0; 1]);
        let e = PhongTriangle::interpolate_many(
            &[a],
            &[0, 0],
            Soa3 { x: &w, y: &w, z: &w },
            Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
            None,
        );
        assert_eq!(e, Err(BatchError::LengthMismatch { slice: "normals.z", expected: 2, found: 1 }));
        assert_eq!(nx, [7.0; 2]);
    }
}
