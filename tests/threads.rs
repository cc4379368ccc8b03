//! Threads and determinism: every public type is `Send + Sync` (checked at compile time),
//! and results are deterministic — the same inputs give the same bits on any thread and,
//! for the batch path, however the samples are split into calls (whole slice, chunks of
//! any size, odd lengths, lengths below one 16-lane block).

use glam::Vec3;
use phong::batch::{self, BatchError, Samples, Soa3, SoaRgbMut};
use phong::power::{
    ErrorBound, Exact, Integer, IntegerWide, Kernel, PolyFast, PolyFine, PolyWide, Precision, Schlick,
    SphericalGaussian, Table,
};
use phong::shading::{ErrorBounds, Flat, Gouraud, PhongShading, Prepared, Scheme, Triangle};
use phong::srgb::Srgb8;
use phong::{
    Attenuation, Incident, Light, Lighting, Lobe, Material, ParameterError, Rgb, ShadeParts, Source, Spot, Viewer,
};

/// Compiles only if `T: Send + Sync`.
fn send_sync<T: Send + Sync>() {}

#[test]
fn every_public_type_is_send_and_sync() {
    send_sync::<Rgb>();
    send_sync::<Srgb8>();
    send_sync::<Light>();
    send_sync::<Source>();
    send_sync::<Attenuation>();
    send_sync::<Spot>();
    send_sync::<Incident>();
    send_sync::<Viewer>();
    send_sync::<Material>();
    send_sync::<Lobe>();
    send_sync::<Lighting<'static>>();
    send_sync::<ShadeParts>();
    send_sync::<ParameterError>();
    send_sync::<Triangle>();
    send_sync::<Flat>();
    send_sync::<Gouraud>();
    send_sync::<PhongShading<'static>>();
    send_sync::<Scheme>();
    send_sync::<Prepared<'static>>();
    send_sync::<ErrorBounds>();
    send_sync::<Exact>();
    send_sync::<Integer>();
    send_sync::<IntegerWide>();
    send_sync::<PolyFast>();
    send_sync::<PolyFine>();
    send_sync::<PolyWide>();
    send_sync::<Table>();
    send_sync::<Schlick>();
    send_sync::<SphericalGaussian>();
    send_sync::<Kernel>();
    send_sync::<Precision>();
    send_sync::<ErrorBound>();
    send_sync::<Soa3<'static>>();
    send_sync::<SoaRgbMut<'static>>();
    send_sync::<BatchError>();
    send_sync::<phong::f64::Rgb>();
    send_sync::<phong::f64::Light>();
    send_sync::<phong::f64::Material>();
    send_sync::<phong::f64::Lighting<'static>>();
    send_sync::<phong::f64::Viewer>();
    send_sync::<phong::f64::ParameterError>();
}

/// A deterministic spread of `count` not-necessarily-unit normals and positions (a
/// linear congruential generator: no dependence on a random seed).
fn samples(count: usize) -> [Vec<f32>; 6] {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    };
    let mut out: [Vec<f32>; 6] = Default::default();
    for _ in 0..count {
        for (k, v) in out.iter_mut().enumerate() {
            // Normals lean toward +z so most samples are lit; positions within ±4.
            let x = next();
            v.push(match k {
                2 => x.abs() + 0.2,
                3..=5 => 4.0 * x,
                _ => x,
            });
        }
    }
    out
}

struct Case {
    lights: Vec<Light>,
    viewer: Viewer,
    material: Material,
}

/// Scenes that take each path of the batch code: directional + infinite viewer (H
/// normalised once per light), point lights + local viewer (per-sample L and V), a spot,
/// both lobes.
fn cases() -> Vec<Case> {
    let m = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::new(0.7, 0.5, 0.3))
        .specular(Rgb::splat(0.4))
        .shininess(37.0)
        .build()
        .unwrap();
    vec![
        Case {
            lights: vec![Light::directional(Vec3::new(0.3, 0.4, 1.0), Rgb::WHITE)],
            viewer: Viewer::OPENGL_DEFAULT,
            material: m,
        },
        Case {
            lights: vec![
                Light::point(Vec3::new(2.0, 3.0, 6.0), Rgb::new(1.0, 0.8, 0.6))
                    .with_attenuation(1.0, 0.05, 0.01)
                    .unwrap(),
                Light::point(Vec3::new(-5.0, 1.0, 3.0), Rgb::splat(0.5))
                    .with_spot(Vec3::new(5.0, -1.0, -3.0), 0.6, 4.0)
                    .unwrap(),
                Light::directional(Vec3::new(-0.2, 0.1, 1.0), Rgb::splat(0.3)),
            ],
            viewer: Viewer::Local(Vec3::new(0.0, 0.0, 8.0)),
            material: m.with_lobe(Lobe::Phong),
        },
    ]
}

/// Bits of a batch call over `range` of the samples.
fn batch_bits(
    scene: &Lighting<'_>,
    m: &Material,
    k: &Kernel,
    s: &[Vec<f32>; 6],
    lo: usize,
    hi: usize,
) -> Vec<[u32; 3]> {
    let n = Soa3 { x: &s[0][lo..hi], y: &s[1][lo..hi], z: &s[2][lo..hi] };
    let p = Soa3 { x: &s[3][lo..hi], y: &s[4][lo..hi], z: &s[5][lo..hi] };
    let len = hi - lo;
    let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    batch::shade_kernel(scene, m, k, Samples::new(n).with_positions(p), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })
        .unwrap();
    (0..len).map(|i| [r[i].to_bits(), g[i].to_bits(), b[i].to_bits()]).collect()
}

/// The kernels that matter for the batch path: the exact one, one per precision tier.
fn kernels(n: f32) -> Vec<Kernel> {
    let mut k = vec![Kernel::Exact(Exact::new(n)), Kernel::PolyFast(PolyFast::new(n))];
    k.extend(Precision::ALL.map(|p| p.kernel(n)));
    k
}

#[test]
fn batch_results_do_not_depend_on_how_the_slice_is_split() {
    // 16 lanes per block: lengths below, at and around one and two blocks, and odd.
    let total = 101;
    let s = samples(total);
    for case in cases() {
        let scene = Lighting::new(Rgb::splat(0.2), &case.lights, case.viewer);
        for k in kernels(case.material.shininess()) {
            let whole = batch_bits(&scene, &case.material, &k, &s, 0, total);
            for chunk in [1, 2, 3, 5, 7, 15, 16, 17, 31, 32, 33, 50, 100] {
                let mut pieces = Vec::with_capacity(total);
                let mut lo = 0;
                while lo < total {
                    let hi = (lo + chunk).min(total);
                    pieces.extend(batch_bits(&scene, &case.material, &k, &s, lo, hi));
                    lo = hi;
                }
                for (i, (a, b)) in whole.iter().zip(&pieces).enumerate() {
                    assert_eq!(a, b, "{k:?}: sample {i} differs between the whole slice and chunks of {chunk}");
                }
            }
            // Uneven splits at every offset of one block.
            for cut in 0..=17 {
                let mut pieces = batch_bits(&scene, &case.material, &k, &s, 0, cut);
                pieces.extend(batch_bits(&scene, &case.material, &k, &s, cut, total));
                assert_eq!(whole, pieces, "{k:?}: split at {cut}");
            }
        }
    }
}

#[test]
fn results_are_the_same_bits_on_every_thread() {
    let total = 203;
    let s = samples(total);
    for case in cases() {
        let scene = Lighting::new(Rgb::splat(0.2), &case.lights, case.viewer);
        let m = case.material;
        let k = Precision::Srgb8.kernel(m.shininess());
        // Scalar and batch results on this thread...
        let scalar = |lo: usize, hi: usize| -> Vec<[u32; 3]> {
            (lo..hi)
                .map(|i| {
                    let n = Vec3::new(s[0][i], s[1][i], s[2][i]).normalize();
                    let c = scene.shade(&m, Vec3::new(s[3][i], s[4][i], s[5][i]), n);
                    [c.r.to_bits(), c.g.to_bits(), c.b.to_bits()]
                })
                .collect()
        };
        let here_scalar = scalar(0, total);
        let here_batch = batch_bits(&scene, &m, &k, &s, 0, total);
        // ...against four threads, each doing all of it, and four threads doing a quarter
        // each (the usual way to parallelise a frame).
        std::thread::scope(|sc| {
            let whole: Vec<_> =
                (0..4).map(|_| sc.spawn(|| (scalar(0, total), batch_bits(&scene, &m, &k, &s, 0, total)))).collect();
            for h in whole {
                let (a, b) = h.join().unwrap();
                assert_eq!(a, here_scalar, "scalar shade differs on another thread");
                assert_eq!(b, here_batch, "batch shade differs on another thread");
            }
            let quarter = total.div_ceil(4);
            let parts: Vec<_> = (0..4)
                .map(|t| {
                    let (lo, hi) = (t * quarter, ((t + 1) * quarter).min(total));
                    let (scalar, scene, s, k) = (&scalar, &scene, &s, &k);
                    sc.spawn(move || (scalar(lo, hi), batch_bits(scene, &m, k, s, lo, hi)))
                })
                .collect();
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for h in parts {
                let (x, y) = h.join().unwrap();
                a.extend(x);
                b.extend(y);
            }
            assert_eq!(a, here_scalar, "scalar shade differs when split across threads");
            assert_eq!(b, here_batch, "batch shade differs when split across threads");
        });
    }
}

#[test]
fn shading_schemes_and_the_chooser_are_deterministic_across_threads() {
    let lights = [Light::directional(Vec3::new(0.2, 0.3, 1.0), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.5))
        .shininess(60.0)
        .build()
        .unwrap();
    let t = Triangle::new(
        [Vec3::ZERO, Vec3::X, Vec3::Y],
        [Vec3::new(0.3, 0.0, 1.0).normalize(), Vec3::new(-0.2, 0.2, 1.0).normalize(), Vec3::Z],
    );
    let run = || {
        let mut out = Vec::new();
        for s in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
            let p = s.prepare(&scene, &m, &t);
            for i in 0..=10 {
                for j in 0..=(10 - i) {
                    let w = Vec3::new(i as f32 / 10.0, j as f32 / 10.0, (10 - i - j) as f32 / 10.0);
                    let c = p.at(w);
                    out.push([c.r.to_bits(), c.g.to_bits(), c.b.to_bits()]);
                }
            }
        }
        (out, Scheme::cheapest(&scene, &m, &t, 1.0 / 255.0))
    };
    let here = run();
    std::thread::scope(|sc| {
        for h in (0..4).map(|_| sc.spawn(run)).collect::<Vec<_>>() {
            assert_eq!(h.join().unwrap(), here);
        }
    });
}

#[test]
fn length_mismatch_is_an_error_not_a_panic() {
    // The decision (documented in docs/stability.md): a mismatch is a recoverable
    // `BatchError::LengthMismatch`, nothing is written, because a renderer assembling
    // slices from buffers should get an error value, not an abort.
    let scene = Lighting::new(Rgb::splat(0.1), &[], Viewer::OPENGL_DEFAULT);
    let z = [1.0f32; 5];
    let (mut r, mut g, mut b) = ([9.0f32; 5], [9.0f32; 5], [9.0f32; 5]);
    let res = batch::shade(
        &scene,
        &Material::OPENGL_DEFAULT,
        &Exact::new(1.0),
        Soa3 { x: &z, y: &z[..4], z: &z }.into(),
        SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
    );
    let want = BatchError::LengthMismatch { slice: "normals.y", expected: 5, found: 4 };
    assert_eq!(res, Err(want));
    assert_eq!((r, g, b), ([9.0; 5], [9.0; 5], [9.0; 5]));
    assert_eq!(want.to_string(), "batch slice normals.y has 4 samples, the normals have 5");
}
