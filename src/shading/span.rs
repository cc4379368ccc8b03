//! Shaded spans: a prepared triangle shaded at many samples in one call, through the
//! [batch](crate::batch) path.
//!
//! A rasteriser finds the samples a triangle covers (a row of pixels, or every pixel of the
//! triangle) and their perspective-corrected barycentric weights; a *span* is that list, in
//! structure-of-arrays form. [`Prepared::shade_span`] writes their linear RGB:
//!
//! | scheme | per sample |
//! |---|---|
//! | [`Flat`](super::Flat) | the face colour, copied |
//! | [`Gouraud`](super::Gouraud) | `w₀·C₀ + w₁·C₁ + w₂·C₂`, the same operations as `at` |
//! | [`PhongShading`](super::PhongShading) | `N = Σ wᵢ·nᵢ` (the face normal where it cancels), `P = Σ wᵢ·pᵢ`, then [`batch::shade`] |
//!
//! Phong shading interpolates [`SPAN_CHUNK`] samples at a time into stack buffers (plain lane
//! loops the compiler vectorises, the same operations in the same order as
//! [`Triangle::normal_at`](super::Triangle::normal_at), so the cancelling-normal test picks
//! the face normal for exactly the same samples) and hands each chunk to the batch loop,
//! which normalises `N`. Positions are interpolated only when the scene reads them (a point
//! or spot light, or a [`Viewer::Local`] eye).

use super::phong_shading::PhongShading;
use super::scheme::Prepared;
use super::triangle::CANCELLED;
use crate::batch::{self, BatchError, Soa3, SoaRgbMut};
use crate::power::{PowerKernel, Precision};
use crate::{Lighting, Rgb, Source, Viewer};
use glam::Vec3;

/// Samples a Phong-shaded span interpolates per batch call: 256 samples of normals and
/// positions are 6 KiB of stack, in L1 with the output chunk, and long enough that the
/// batch call's per-call set-up (preparing the lights) is amortised.
pub const SPAN_CHUNK: usize = 256;

impl Prepared<'_> {
    /// Shades a span: the colour at each of many barycentric weights, written as linear
    /// RGB (unclamped). For Phong shading the power is computed by `kernel` (built for the
    /// material's exponent, as in [`batch::shade`]); flat and Gouraud shading evaluated
    /// the model when they were prepared and ignore it.
    ///
    /// - `bary`: the weights `(w₀, w₁, w₂)` of each sample as three slices (`x` holds the
    ///   `w₀`s), perspective-corrected by the caller and summing to 1, as for
    ///   [`at`](Prepared::at).
    /// - `out`: as many samples as `bary`.
    /// - Result: flat and Gouraud shading give exactly what [`at`](Prepared::at) gives (the
    ///   same operations in the same order); Phong shading gives
    ///   `shade_with(kernel, material, P(w), N(w))`, within the batch path's stated bound
    ///   (see [`batch`](crate::batch)): a few ulp in the normalisation, amplified by the
    ///   exponent in the highlight. With [`Exact`](crate::power::Exact) that is `at`'s value
    ///   up to that bound.
    /// - Errors (nothing written): [`BatchError::LengthMismatch`] if the slices differ in
    ///   length.
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgbMut};
    /// use phong::power::Exact;
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::new(Rgb::BLACK, Rgb::WHITE, Rgb::BLACK, 1.0)?;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Z]);
    /// // Two samples: vertex 0 (N = +z, N·L = 1) and halfway to vertex 1 (N·L = 1/√2).
    /// let (w0, w1, w2) = ([1.0, 0.5], [0.0, 0.5], [0.0, 0.0]);
    /// let (mut r, mut g, mut b) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    /// let p = Scheme::Phong.prepare(&s, &m, &t);
    /// p.shade_span(&Exact::new(1.0), Soa3 { x: &w0, y: &w1, z: &w2 },
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-6 && (r[1] - 0.707_106_8).abs() < 1e-6);
    /// // Gouraud interpolates the vertex colours 1 and 0: 0.5 halfway.
    /// Scheme::Gouraud.prepare(&s, &m, &t).shade_span(&Exact::new(1.0), Soa3 { x: &w0, y: &w1, z: &w2 },
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert_eq!(r, [1.0, 0.5]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade_span<K: PowerKernel>(&self, kernel: &K, bary: Soa3<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        check_lengths(&bary, &out)?;
        match self {
            Prepared::Flat(f) => {
                fill(f.color(), out);
                Ok(())
            }
            Prepared::Gouraud(g) => {
                gouraud(g.colors(), bary, out);
                Ok(())
            }
            Prepared::Phong(p) => {
                phong(p, bary, out, |n, q, o| batch::shade(&p.lighting, &p.material, kernel, n, q, o))
            }
        }
    }

    /// [`shade_span`](Prepared::shade_span) with the kernel chosen by the output precision,
    /// as [`batch::shade_at`] chooses it: the cheapest kernel meeting `precision` for the
    /// material's exponent (used by Phong shading only).
    ///
    /// ```
    /// use phong::batch::{Soa3, SoaRgbMut};
    /// use phong::power::Precision;
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::new(Rgb::BLACK, Rgb::BLACK, Rgb::WHITE, 50.0)?;
    /// // +x and −x cancel halfway: the face normal +z is used there, H = +z, 1⁵⁰ = 1.
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    /// let (w0, w1, w2) = ([0.5], [0.5], [0.0]);
    /// let (mut r, mut g, mut b) = ([0.0], [0.0], [0.0]);
    /// Scheme::Phong.prepare(&s, &m, &t).shade_span_at(Precision::Srgb8, Soa3 { x: &w0, y: &w1, z: &w2 },
    ///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-5);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade_span_at(&self, precision: Precision, bary: Soa3<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        check_lengths(&bary, &out)?;
        match self {
            Prepared::Phong(p) => {
                let kernel = precision.kernel(p.material.shininess());
                phong(p, bary, out, |n, q, o| batch::shade_kernel(&p.lighting, &p.material, &kernel, n, q, o))
            }
            _ => self.shade_span(&crate::power::Exact::new(1.0), bary, out),
        }
    }
}

/// `LengthMismatch` unless the weights and the output all have one length.
fn check_lengths(bary: &Soa3<'_>, out: &SoaRgbMut<'_>) -> Result<(), BatchError> {
    match bary.len() {
        Some(n) if out.len() == Some(n) => Ok(()),
        _ => Err(BatchError::LengthMismatch),
    }
}

/// Whether the batch loop reads positions: a point (or spot) light, or a local eye.
fn needs_positions(lighting: &Lighting<'_>) -> bool {
    matches!(lighting.viewer(), Viewer::Local(_))
        || lighting.lights().iter().any(|l| matches!(l.source(), Source::Point { .. }))
}

/// Flat shading: the face colour everywhere.
fn fill(c: Rgb, out: SoaRgbMut<'_>) {
    out.r.fill(c.r);
    out.g.fill(c.g);
    out.b.fill(c.b);
}

/// Gouraud shading: `(C₀·w₀ + C₁·w₁) + C₂·w₂` per channel, the order of `Gouraud::at`
/// (Rust never fuses these into FMAs, so the result is the same bits).
fn gouraud([c0, c1, c2]: [Rgb; 3], bary: Soa3<'_>, out: SoaRgbMut<'_>) {
    for (o, (a, b, c)) in [(out.r, (c0.r, c1.r, c2.r)), (out.g, (c0.g, c1.g, c2.g)), (out.b, (c0.b, c1.b, c2.b))] {
        for (((o, &w0), &w1), &w2) in o.iter_mut().zip(bary.x).zip(bary.y).zip(bary.z) {
            *o = a * w0 + b * w1 + c * w2;
        }
    }
}

/// Spans up to this long use buffers of this size instead of [`SPAN_CHUNK`]: zeroing the
/// 6 KiB of the full-size buffers costs more than shading a few samples (most triangles
/// of a detailed mesh cover a few dozen pixels).
const SHORT: usize = 64;

/// Phong shading: interpolate [`SPAN_CHUNK`] normals (and positions if needed) into stack
/// buffers, then `shade` them through the batch.
fn phong(
    p: &PhongShading<'_>,
    bary: Soa3<'_>,
    out: SoaRgbMut<'_>,
    shade: impl FnMut(Soa3<'_>, Option<Soa3<'_>>, SoaRgbMut<'_>) -> Result<(), BatchError>,
) -> Result<(), BatchError> {
    if bary.x.len() <= SHORT {
        phong_chunks::<SHORT>(p, bary, out, shade)
    } else {
        phong_chunks::<SPAN_CHUNK>(p, bary, out, shade)
    }
}

/// [`phong`] with buffers of `N` samples.
fn phong_chunks<const N: usize>(
    p: &PhongShading<'_>,
    bary: Soa3<'_>,
    out: SoaRgbMut<'_>,
    mut shade: impl FnMut(Soa3<'_>, Option<Soa3<'_>>, SoaRgbMut<'_>) -> Result<(), BatchError>,
) -> Result<(), BatchError> {
    let with_positions = needs_positions(&p.lighting);
    let mut n = [[0.0_f32; N]; 3];
    let mut q = [[0.0_f32; N]; 3];
    let len = bary.x.len();
    let mut start = 0;
    while start < len {
        let m = (len - start).min(N);
        let end = start + m;
        let w = [&bary.x[start..end], &bary.y[start..end], &bary.z[start..end]];
        let [nx, ny, nz] = &mut n;
        interpolate_normals(&p.normals, p.face, w, [&mut nx[..m], &mut ny[..m], &mut nz[..m]]);
        let positions = if with_positions {
            let [qx, qy, qz] = &mut q;
            interpolate(&p.positions, w, [&mut qx[..m], &mut qy[..m], &mut qz[..m]]);
            Some(Soa3 { x: &q[0][..m], y: &q[1][..m], z: &q[2][..m] })
        } else {
            None
        };
        let normals = Soa3 { x: &n[0][..m], y: &n[1][..m], z: &n[2][..m] };
        shade(
            normals,
            positions,
            SoaRgbMut { r: &mut out.r[start..end], g: &mut out.g[start..end], b: &mut out.b[start..end] },
        )?;
        start = end;
    }
    Ok(())
}

/// `v = (v₀·w₀ + v₁·w₁) + v₂·w₂` per component, the order of `Triangle::position_at`.
#[inline]
fn interpolate(v: &[Vec3; 3], w: [&[f32]; 3], out: [&mut [f32]; 3]) {
    for (k, o) in out.into_iter().enumerate() {
        let (a, b, c) = (v[0][k], v[1][k], v[2][k]);
        for (((o, &w0), &w1), &w2) in o.iter_mut().zip(w[0]).zip(w[1]).zip(w[2]) {
            *o = a * w0 + b * w1 + c * w2;
        }
    }
}

/// `m = Σ wᵢ·nᵢ`, or `face` where it cancels: `‖m‖² ≤ 10⁻⁸·(|w₀| + |w₁| + |w₂|)²` (or is
/// infinite), exactly the test of `Triangle::normal_at` on the same operations; a NaN `m`
/// is kept (the batch then gives NaN, as `at` does). `m` is left unnormalised: the batch
/// loop normalises every normal anyway.
#[inline]
fn interpolate_normals(normals: &[Vec3; 3], face: Vec3, w: [&[f32]; 3], out: [&mut [f32]; 3]) {
    let [ox, oy, oz] = out;
    interpolate(normals, w, [&mut *ox, &mut *oy, &mut *oz]);
    for i in 0..ox.len() {
        let (x, y, z) = (ox[i], oy[i], oz[i]);
        let len2 = x * x + y * y + z * z;
        let scale = w[0][i].abs() + w[1][i].abs() + w[2][i].abs();
        // `!(a <= b)` rather than `a > b`: NaN keeps `m`.
        let keep = !(len2 <= CANCELLED * scale * scale || len2 == f32::INFINITY);
        ox[i] = if keep { x } else { face.x };
        oy[i] = if keep { y } else { face.y };
        oz[i] = if keep { z } else { face.z };
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::Exact;
    use crate::shading::{Scheme, Triangle};
    use crate::{Light, Material};

    fn run(p: &Prepared<'_>, w: [&[f32]; 3]) -> Vec<Rgb> {
        let n = w[0].len();
        let (mut r, mut g, mut b) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        p.shade_span(
            &Exact::new(1.0),
            Soa3 { x: w[0], y: w[1], z: w[2] },
            SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
        )
        .unwrap();
        (0..n).map(|i| Rgb::new(r[i], g[i], b[i])).collect()
    }

    #[test]
    fn a_point_light_over_the_middle_of_a_long_span() {
        // Light at (0.5, 0, 1) over the edge from (0,0,0) to (1,0,0); N = +z everywhere.
        // Along the edge at x: N·L = 1/√((x − 0.5)² + 1): 1 at x = 0.5, 1/√1.25 at the ends.
        let l = [Light::point(Vec3::new(0.5, 0.0, 1.0), Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
        let m = Material::new(Rgb::BLACK, Rgb::WHITE, Rgb::BLACK, 1.0).unwrap();
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
        // More samples than one chunk, so the second chunk's positions are checked too.
        let count = SPAN_CHUNK + 3;
        let w1: Vec<f32> = (0..count).map(|i| i as f32 / (count - 1) as f32).collect();
        let w0: Vec<f32> = w1.iter().map(|x| 1.0 - x).collect();
        let w2 = vec![0.0; count];
        let c = run(&Scheme::Phong.prepare(&s, &m, &t), [&w0, &w1, &w2]);
        for (i, c) in c.iter().enumerate() {
            let x = w1[i];
            let want = 1.0 / ((x - 0.5) * (x - 0.5) + 1.0).sqrt();
            assert!((c.r - want).abs() < 1e-5, "sample {i} at x = {x}: {} vs {want}", c.r);
        }
    }

    #[test]
    fn flat_fills_and_gouraud_interpolates() {
        let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
        let m = Material::new(Rgb::BLACK, Rgb::WHITE, Rgb::BLACK, 1.0).unwrap();
        // N·L = 1, 0 (facing away) and 0.8 at the corners; the face normal is +z.
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::NEG_Z, Vec3::new(0.6, 0.0, 0.8)]);
        let w = [&[0.5, 0.0, 0.25][..], &[0.5, 0.0, 0.25][..], &[0.0, 1.0, 0.5][..]];
        let g = run(&Scheme::Gouraud.prepare(&s, &m, &t), w);
        // 0.5·1 + 0.5·0 = 0.5; 0.8; 0.25 + 0 + 0.4 = 0.65.
        assert_eq!(g[0].r, 0.5);
        assert!((g[1].r - 0.8).abs() < 1e-6 && (g[2].g - 0.65).abs() < 1e-6, "{g:?}");
        let f = run(&Scheme::Flat.prepare(&s, &m, &t), w);
        assert_eq!(f, vec![Rgb::WHITE; 3]);
    }

    #[test]
    fn mismatched_lengths_write_nothing() {
        let s = Lighting::new(Rgb::WHITE, &[], Viewer::OPENGL_DEFAULT);
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
        let p = Scheme::Flat.prepare(&s, &Material::OPENGL_DEFAULT, &t);
        let (mut r, mut g, mut b) = ([7.0; 2], [7.0; 2], [7.0; 1]);
        let w = [1.0, 0.0];
        let out = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
        assert_eq!(p.shade_span(&Exact::new(1.0), Soa3 { x: &w, y: &w, z: &w }, out), Err(BatchError::LengthMismatch));
        assert_eq!(r, [7.0; 2]);
    }
}
