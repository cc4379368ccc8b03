//! `PhongTriangle::interpolate_many` (many samples of many triangles, from a table prepared
//! once per mesh) gives, sample by sample, the same bits as `PhongShading::interpolate` on
//! that sample's triangle: on random tables and random runs of equal triangles (lengths
//! 1 to 40, so runs cross the 16-sample blocks and the 64-sample boundary words), on
//! cancelling vertex normals (the face-normal fallback), on zero-area faces, on ids past
//! the table (NaN), with and without positions.

use glam::Vec3;
use phong::batch::{Soa3, Soa3Mut};
use phong::shading::{PhongShading, PhongTriangle, Triangle};
use phong::{Lighting, Material, Rgb, Viewer};
use proptest::prelude::*;

/// A triangle from 18 numbers in [−1, 1]; `kind` 1 makes the vertex normals cancel at the
/// midpoint of edge 0–1, `kind` 2 makes the corners collinear (zero area).
fn triangle(v: &[f32], kind: u8) -> Triangle {
    let p = |i: usize| Vec3::new(v[i], v[i + 1], v[i + 2]);
    let (p0, p1, mut p2) = (p(0), p(3), p(6));
    let (n0, mut n1, n2) = (p(9), p(12), p(15));
    if kind == 1 {
        n1 = -n0;
    }
    if kind == 2 {
        p2 = p0 + (p1 - p0) * 0.5;
    }
    Triangle::new([p0, p1, p2], [n0, n1, n2])
}

/// What `PhongShading::interpolate` gives at one sample of `t`.
fn reference(t: &Triangle, w: [f32; 3], positions: bool) -> (Vec3, Vec3) {
    let s = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    let p = PhongShading::new(&s, &Material::OPENGL_DEFAULT, t);
    let (mut n, mut q) = ([[0.0_f32]; 3], [[0.0_f32]; 3]);
    let [nx, ny, nz] = &mut n;
    let [qx, qy, qz] = &mut q;
    p.interpolate(
        Soa3 { x: &[w[0]], y: &[w[1]], z: &[w[2]] },
        Soa3Mut { x: nx, y: ny, z: nz },
        positions.then_some(Soa3Mut { x: qx, y: qy, z: qz }),
    )
    .unwrap();
    (Vec3::new(n[0][0], n[1][0], n[2][0]), Vec3::new(q[0][0], q[1][0], q[2][0]))
}

/// Bit-for-bit equality (NaN equals NaN).
fn same(a: Vec3, b: Vec3) -> bool {
    a.to_array().iter().zip(b.to_array()).all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn interpolate_many_equals_phong_shading_interpolate(
        tris in prop::collection::vec((prop::collection::vec(-1.0_f32..1.0, 18), 0_u8..3), 1..8),
        runs in prop::collection::vec((0_u32..9, 1_usize..41), 1..24),
        seed in any::<u64>(),
        positions in any::<bool>(),
    ) {
        let table_tris: Vec<Triangle> = tris.iter().map(|(v, k)| triangle(v, *k)).collect();
        let table: Vec<PhongTriangle> = table_tris.iter().map(PhongTriangle::new).collect();
        // Runs of ids (some past the table), random weights summing to 1, a corner or an
        // edge midpoint now and then (where the cancelling normals meet).
        let mut ids = Vec::new();
        for &(id, len) in &runs {
            ids.extend(std::iter::repeat_n(id, len));
        }
        let n = ids.len();
        let mut state = seed | 1;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut w: [Vec<f32>; 3] = Default::default();
        for i in 0..n {
            let v = match i % 7 {
                0 => [1.0, 0.0, 0.0],
                1 => [0.5, 0.5, 0.0],
                _ => {
                    let (a, b, c) = (next(), next(), next() + 1e-3);
                    let s = a + b + c;
                    [a / s, b / s, c / s]
                }
            };
            for k in 0..3 {
                w[k].push(v[k]);
            }
        }
        let (mut nx, mut ny, mut nz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut qx, mut qy, mut qz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        PhongTriangle::interpolate_many(
            &table,
            &ids,
            Soa3 { x: &w[0], y: &w[1], z: &w[2] },
            Soa3Mut { x: &mut nx, y: &mut ny, z: &mut nz },
            positions.then_some(Soa3Mut { x: &mut qx, y: &mut qy, z: &mut qz }),
        )
        .unwrap();
        for i in 0..n {
            let wi = [w[0][i], w[1][i], w[2][i]];
            let (got_n, got_q) = (Vec3::new(nx[i], ny[i], nz[i]), Vec3::new(qx[i], qy[i], qz[i]));
            let (want_n, want_q) = match table_tris.get(ids[i] as usize) {
                Some(t) => reference(t, wi, positions),
                None => (Vec3::NAN, if positions { Vec3::NAN } else { Vec3::ZERO }),
            };
            prop_assert!(
                same(got_n, want_n) && same(got_q, want_q),
                "sample {i} of {n}, id {}, weights {wi:?}: normal {got_n} vs {want_n}, position {got_q} vs {want_q}",
                ids[i]
            );
        }
    }
}

#[test]
fn every_length_check_names_its_slice() {
    let t = PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]));
    let (w, short) = ([1.0_f32; 3], [1.0_f32; 2]);
    let ids = [0_u32; 3];
    for bad in 0..9 {
        let s = |i: usize| if i == bad { &short[..] } else { &w[..] };
        let (mut o, mut p) = ([[0.0_f32; 3]; 3], [[0.0_f32; 3]; 3]);
        let [ox, oy, oz] = &mut o;
        let [px, py, pz] = &mut p;
        let (ox, oy, oz) = (
            &mut ox[..if bad == 3 { 2 } else { 3 }],
            &mut oy[..if bad == 4 { 2 } else { 3 }],
            &mut oz[..if bad == 5 { 2 } else { 3 }],
        );
        let (px, py, pz) = (
            &mut px[..if bad == 6 { 2 } else { 3 }],
            &mut py[..if bad == 7 { 2 } else { 3 }],
            &mut pz[..if bad == 8 { 2 } else { 3 }],
        );
        let e = PhongTriangle::interpolate_many(
            &[t],
            &ids,
            Soa3 { x: s(0), y: s(1), z: s(2) },
            Soa3Mut { x: ox, y: oy, z: oz },
            Some(Soa3Mut { x: px, y: py, z: pz }),
        );
        let names = [
            "bary.x",
            "bary.y",
            "bary.z",
            "normals.x",
            "normals.y",
            "normals.z",
            "positions.x",
            "positions.y",
            "positions.z",
        ];
        assert_eq!(
            e,
            Err(phong::batch::BatchError::LengthMismatch { slice: names[bad], expected: 3, found: 2 }),
            "slice {bad}"
        );
    }
}
