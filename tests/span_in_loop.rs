//! The batch loop's in-register interpolation gives the bits of interpolating first: a
//! Phong-shaded span (`Prepared::shade_span_on`) equals `PhongShading::interpolate` followed
//! by `PreparedScene::shade_on`, and `PreparedScene::shade_triangles_on` equals
//! `PhongTriangle::interpolate_many` followed by `shade_on`, sample by sample and bit for
//! bit, on every loop the CPU has (each forced through `Loop`): random triangles (some
//! with vertex normals that cancel, some of zero area, some with edges that overflow f32),
//! random weights (corners and edge midpoints among them), scenes with and without
//! positions, with and without albedo, tables with runs of one triangle and ids past the
//! table.

use glam::Vec3;
use phong::batch::{Loop, PreparedScene, Samples, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use phong::power::Precision;
use phong::shading::{PhongShading, PhongTriangle, Scheme, Span, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};
use proptest::prelude::*;

const LOOPS: [Loop; 3] = [Loop::Auto, Loop::Avx2, Loop::Portable];

/// A triangle from 18 numbers in [−1, 1]: `kind` 1 makes vertex normals 0 and 1 opposite
/// (they cancel at the edge's midpoint), 2 makes the corners collinear (zero area), 3 puts
/// the corners near ±f32::MAX (the edges overflow: positions take the weighted sum).
fn triangle(v: &[f32], kind: u8) -> Triangle {
    let p = |i: usize| Vec3::new(v[i], v[i + 1], v[i + 2]);
    let (mut p0, mut p1, mut p2) = (p(0), p(3), p(6));
    let (n0, mut n1, n2) = (p(9), p(12), p(15));
    match kind {
        1 => n1 = -n0,
        2 => p2 = p0 + (p1 - p0) * 0.5,
        3 => {
            let big = 3.0e38;
            (p0, p1, p2) = (Vec3::splat(-big), Vec3::new(big, 0.0, 0.0), Vec3::new(0.0, big, 0.0));
        }
        _ => {}
    }
    Triangle::new([p0, p1, p2], [n0, n1, n2])
}

/// The scenes: a sun and an infinite eye (no positions read), a point light with
/// attenuation and a local eye, a spot and a sun two-sided with a local eye.
fn lights() -> [Vec<Light>; 3] {
    let spot =
        Light::point(Vec3::new(0.0, 0.5, 2.0), Rgb::new(0.9, 0.8, 0.7)).with_spot(Vec3::NEG_Z, 0.9, 4.0).unwrap();
    [
        vec![Light::directional(Vec3::new(0.3, 0.4, 1.0), Rgb::WHITE)],
        vec![Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap()],
        vec![spot, Light::directional(Vec3::new(-0.5, 0.2, 1.0), Rgb::splat(0.5))],
    ]
}

fn lighting(lights: &[Light], which: usize) -> Lighting<'_> {
    match which {
        0 => Lighting::new(Rgb::splat(0.1), lights, Viewer::Infinite(Vec3::Z)),
        1 => Lighting::new(Rgb::splat(0.1), lights, Viewer::Local(Vec3::new(0.0, 0.0, 4.0))),
        _ => Lighting::new(Rgb::splat(0.1), lights, Viewer::Local(Vec3::new(0.2, -0.3, 3.0))).with_two_sided(true),
    }
}

fn material(shininess: f32, phong: bool) -> Material {
    let lobe = if phong { phong::Lobe::Phong } else { phong::Lobe::BlinnPhong };
    Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.8, 0.3, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(shininess)
        .lobe(lobe)
        .build()
        .unwrap()
}

/// Weights for `n` samples: random ones summing to 1, with corners and an edge midpoint
/// (where opposite normals cancel) among them.
fn weights(n: usize, seed: u64) -> [Vec<f32>; 3] {
    let mut state = seed | 1;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut w: [Vec<f32>; 3] = Default::default();
    for i in 0..n {
        let v = match i % 9 {
            0 => [1.0, 0.0, 0.0],
            1 => [0.5, 0.5, 0.0],
            2 => [0.0, 0.0, 1.0],
            _ => {
                let (a, b) = (next(), next());
                let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
                [1.0 - a - b, a, b]
            }
        };
        for (c, x) in w.iter_mut().zip(v) {
            c.push(x);
        }
    }
    w
}

/// Bit-for-bit equality of the three output planes (NaN equals NaN); the first sample that
/// differs otherwise.
fn differs(a: &[Vec<f32>; 3], b: &[Vec<f32>; 3]) -> Option<(usize, [f32; 3], [f32; 3])> {
    let same = |x: f32, y: f32| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan());
    (0..a[0].len())
        .find(|&i| (0..3).any(|c| !same(a[c][i], b[c][i])))
        .map(|i| (i, [a[0][i], a[1][i], a[2][i]], [b[0][i], b[1][i], b[2][i]]))
}

fn planes(n: usize) -> [Vec<f32>; 3] {
    [vec![0.0; n], vec![0.0; n], vec![0.0; n]]
}

fn out(p: &mut [Vec<f32>; 3]) -> SoaRgbMut<'_> {
    let [r, g, b] = p;
    SoaRgbMut { r, g, b }
}

fn soa(p: &[Vec<f32>; 3]) -> Soa3<'_> {
    Soa3 { x: &p[0], y: &p[1], z: &p[2] }
}

fn albedo(n: usize, seed: u64) -> [Vec<f32>; 3] {
    let w = weights(n, seed ^ 0x5eed);
    [w[1].clone(), w[2].clone(), w[0].clone()]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn a_phong_span_equals_interpolating_first(
        v in prop::collection::vec(-1.0_f32..1.0, 18),
        kind in 0_u8..4,
        n in 1_usize..140,
        seed in any::<u64>(),
        scene in 0_usize..3,
        shininess in prop_oneof![Just(1.0_f32), Just(8.0), Just(37.5), Just(50.0)],
        phong_lobe in any::<bool>(),
        textured in any::<bool>(),
    ) {
        let t = triangle(&v, kind);
        let ls = lights();
        let s = lighting(&ls[scene], scene);
        let m = material(shininess, phong_lobe);
        let prepared = PreparedScene::at(&s, &m, Precision::Srgb8);
        let w = weights(n, seed);
        let a = albedo(n, seed);
        // The reference: interpolated into buffers, then one batch call.
        let (mut nn, mut q) = (planes(n), planes(n));
        {
            let [nx, ny, nz] = &mut nn;
            let [qx, qy, qz] = &mut q;
            PhongShading::new(&s, &m, &t)
                .interpolate(soa(&w), Soa3Mut { x: nx, y: ny, z: nz }, Some(Soa3Mut { x: qx, y: qy, z: qz }))
                .unwrap();
        }
        let span = Scheme::Phong.prepare(&s, &m, &t);
        for which in LOOPS {
            let mut samples = Samples::new(soa(&nn)).with_positions(soa(&q));
            let mut sp = Span::new(soa(&w));
            if textured {
                let c = SoaRgb { r: &a[0], g: &a[1], b: &a[2] };
                samples = samples.with_diffuse(c).with_specular(c);
                sp = sp.with_diffuse(c).with_specular(c);
            }
            let (mut want, mut got) = (planes(n), planes(n));
            let ran = prepared.shade_on(which, samples, out(&mut want)).unwrap();
            let ran2 = span.shade_span_on(which, prepared.kernel(), sp, out(&mut got)).unwrap();
            prop_assert_eq!(ran, ran2);
            let d = differs(&want, &got);
            prop_assert!(d.is_none(), "{which:?}, kind {kind}, scene {scene}: sample (i, interpolated first, span) {d:?}");
        }
    }

    #[test]
    fn shade_triangles_equals_interpolate_many_then_shade(
        tris in prop::collection::vec((prop::collection::vec(-1.0_f32..1.0, 18), 0_u8..4), 1..6),
        runs in prop::collection::vec((0_u32..7, 1_usize..40), 1..12),
        seed in any::<u64>(),
        scene in 0_usize..3,
        shininess in prop_oneof![Just(1.0_f32), Just(8.0), Just(37.5), Just(50.0)],
        phong_lobe in any::<bool>(),
        textured in any::<bool>(),
    ) {
        let table: Vec<PhongTriangle> = tris.iter().map(|(v, k)| PhongTriangle::new(&triangle(v, *k))).collect();
        let mut ids = Vec::new();
        for &(id, len) in &runs {
            ids.extend(std::iter::repeat_n(id, len));
        }
        let n = ids.len();
        let ls = lights();
        let s = lighting(&ls[scene], scene);
        let m = material(shininess, phong_lobe);
        let prepared = PreparedScene::at(&s, &m, Precision::Srgb8);
        let w = weights(n, seed);
        let a = albedo(n, seed);
        let (mut nn, mut q) = (planes(n), planes(n));
        {
            let [nx, ny, nz] = &mut nn;
            let [qx, qy, qz] = &mut q;
            PhongTriangle::interpolate_many(
                &table,
                &ids,
                soa(&w),
                Soa3Mut { x: nx, y: ny, z: nz },
                Some(Soa3Mut { x: qx, y: qy, z: qz }),
            )
            .unwrap();
        }
        for which in LOOPS {
            let mut samples = Samples::new(soa(&nn)).with_positions(soa(&q));
            let mut sp = Span::new(soa(&w));
            if textured {
                let c = SoaRgb { r: &a[0], g: &a[1], b: &a[2] };
                samples = samples.with_diffuse(c);
                sp = sp.with_diffuse(c);
            }
            let (mut want, mut got) = (planes(n), planes(n));
            let ran = prepared.shade_on(which, samples, out(&mut want)).unwrap();
            let ran2 = prepared.shade_triangles_on(which, &table, &ids, sp, out(&mut got)).unwrap();
            prop_assert_eq!(ran, ran2);
            let d = differs(&want, &got);
            prop_assert!(d.is_none(), "{which:?}, scene {scene}, ids {ids:?}: sample (i, interpolated first, in loop) {d:?}");
        }
    }
}

#[test]
fn a_short_slice_is_named_and_nothing_is_written() {
    let s = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    let prepared = PreparedScene::at(&s, &Material::OPENGL_DEFAULT, Precision::Srgb8);
    let table = [PhongTriangle::new(&Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]))];
    let w = [1.0_f32; 2];
    let (mut r, mut g, mut b) = ([7.0; 2], [7.0; 2], [7.0; 2]);
    let short = [0.0_f32];
    let e = prepared.shade_triangles(
        &table,
        &[0, 0],
        Span::new(Soa3 { x: &w, y: &w, z: &short }),
        SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
    );
    assert_eq!(e, Err(phong::batch::BatchError::LengthMismatch { slice: "bary.z", expected: 2, found: 1 }));
    assert_eq!((r, g, b), ([7.0; 2], [7.0; 2], [7.0; 2]));
}
