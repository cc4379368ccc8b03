//! `batch::par_shade` / `par_shade_at` (the `rayon` feature) give the same bits as the serial
//! `batch::shade` / `shade_at`: every loop (the hand-written uniform loop, the portable
//! one for point and spot lights and local eyes), both lobes, several kernels, lengths
//! around the parallel chunk and the serial path's streaming threshold, odd normals (zero,
//! tiny, huge, NaN) among ordinary ones; and the same errors, found before anything is
//! written.
#![cfg(feature = "rayon")]

use glam::Vec3;
use phong::batch::{BatchError, PAR_CHUNK, Samples, Soa3, SoaRgb, SoaRgbMut, par_shade, par_shade_at, shade, shade_at};
use phong::power::{Integer, PolyFast, Precision, Table};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// A linear congruential generator in [−1, 1): deterministic inputs.
fn inputs(count: usize) -> [Vec<f32>; 6] {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((state >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
    };
    let mut v: [Vec<f32>; 6] = Default::default();
    for i in 0..count {
        for (k, c) in v.iter_mut().enumerate() {
            let x = next();
            c.push(if k == 2 {
                x.abs() + 0.2
            } else if k >= 3 {
                4.0 * x
            } else {
                x
            });
        }
        // Odd normals now and then, in the middle of blocks: zero, tiny, huge, NaN.
        if i % 997 == 5 {
            let odd = [0.0, 1e-30, 1e30, f32::NAN][(i / 997) % 4];
            for c in &mut v[..3] {
                c[i] = odd;
            }
        }
    }
    v
}

fn scenes() -> Vec<(&'static str, Vec<Light>, Viewer)> {
    let sun = Light::directional(Vec3::new(1.0, 1.0, 1.0), Rgb::WHITE);
    let point = Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::splat(0.8)).with_attenuation(1.0, 0.1, 0.01).unwrap();
    let spot = Light::point(Vec3::new(-1.0, 1.0, 2.0), Rgb::new(1.0, 0.5, 0.2))
        .with_spot(Vec3::new(0.3, -0.4, -1.0), 0.6, 8.0)
        .unwrap();
    let many: Vec<Light> = (0..18)
        .map(|i| Light::directional(Vec3::new((i as f32).cos(), (i as f32).sin(), 1.0), Rgb::splat(0.1)))
        .collect();
    vec![
        ("uniform (sun, infinite eye)", vec![sun], Viewer::Infinite(Vec3::Z)),
        ("local (point light, local eye)", vec![point], Viewer::Local(Vec3::new(0.0, 0.0, 4.0))),
        ("mixed (sun, point, spot; local eye)", vec![sun, point, spot], Viewer::Local(Vec3::new(0.0, 0.0, 4.0))),
        ("18 suns", many, Viewer::Infinite(Vec3::new(0.0, 0.6, 0.8))),
    ]
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Runs `f` as the serial and as the parallel call and compares every output bit.
fn same_bits(what: &str, len: usize, f: impl Fn(bool, SoaRgbMut<'_>)) {
    let mut serial = [vec![0.0; len], vec![0.0; len], vec![0.0; len]];
    let mut parallel = [vec![1.0; len], vec![1.0; len], vec![1.0; len]];
    let [r, g, b] = &mut serial;
    f(false, SoaRgbMut { r, g, b });
    let [r, g, b] = &mut parallel;
    f(true, SoaRgbMut { r, g, b });
    for c in 0..3 {
        if bits(&serial[c]) != bits(&parallel[c]) {
            let i = (0..len).find(|&i| serial[c][i].to_bits() != parallel[c][i].to_bits()).unwrap();
            panic!(
                "{what}, {len} samples, channel {c}, sample {i}: serial {} parallel {}",
                serial[c][i], parallel[c][i]
            );
        }
    }
}

#[test]
fn par_shade_is_bit_identical_to_shade() {
    // 2¹⁶ + 5 samples take the serial path's streaming mode (aligned outputs) in one call.
    let lengths = [0, 1, 17, PAR_CHUNK, PAR_CHUNK + 1, 3 * PAR_CHUNK + 17, 3 * PAR_CHUNK + 18, (1 << 16) + 5];
    let all = inputs(*lengths.iter().max().unwrap());
    let albedo: Vec<Vec<f32>> = all[3..].iter().map(|c| c.iter().map(|x| x.abs() / 4.0).collect()).collect();
    for (name, lights, viewer) in scenes() {
        let scene = Lighting::new(Rgb::splat(0.1), &lights, viewer);
        for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
            let m = Material::builder()
                .ambient(Rgb::splat(0.2))
                .diffuse(Rgb::new(0.8, 0.4, 0.1))
                .specular(Rgb::splat(0.5))
                .shininess(50.0)
                .build()
                .unwrap()
                .with_lobe(lobe);
            for &len in &lengths {
                let n = Soa3 { x: &all[0][..len], y: &all[1][..len], z: &all[2][..len] };
                let p = Soa3 { x: &all[3][..len], y: &all[4][..len], z: &all[5][..len] };
                // Per-sample albedo on half the runs (the positions' |components| as colours).
                let a = SoaRgb { r: &albedo[0][..len], g: &albedo[1][..len], b: &albedo[2][..len] };
                let samples = if len % 2 == 1 {
                    Samples::new(n).with_positions(p).with_diffuse(a).with_specular(a)
                } else {
                    Samples::new(n).with_positions(p)
                };
                let what = format!("{name}, {lobe:?}, albedo {}", len % 2 == 1);
                let k = Integer::new(50.0).unwrap();
                same_bits(&format!("{what}, integer"), len, |par, out| {
                    let run = if par { par_shade::<Integer> } else { shade::<Integer> };
                    run(&scene, &m, &k, samples, out).unwrap();
                });
                if len > 1 << 16 {
                    continue; // the other kernels: shorter slices, to keep the test quick
                }
                let k = PolyFast::new(37.5);
                let m37 = Material::builder()
                    .ambient(m.ambient())
                    .diffuse(m.diffuse())
                    .specular(m.specular())
                    .shininess(37.5)
                    .build()
                    .unwrap()
                    .with_lobe(lobe);
                same_bits(&format!("{what}, poly-fast n = 37.5"), len, |par, out| {
                    let run = if par { par_shade::<PolyFast> } else { shade::<PolyFast> };
                    run(&scene, &m37, &k, samples, out).unwrap();
                });
                let k = Table::new(50.0);
                same_bits(&format!("{what}, table"), len, |par, out| {
                    let run = if par { par_shade::<Table> } else { shade::<Table> };
                    run(&scene, &m, &k, samples, out).unwrap();
                });
                for precision in [Precision::Srgb8, Precision::F32Reference] {
                    same_bits(&format!("{what}, {precision:?}"), len, |par, out| {
                        let k = if par {
                            par_shade_at(&scene, &m, precision, samples, out)
                        } else {
                            shade_at(&scene, &m, precision, samples, out)
                        };
                        assert_eq!(k.unwrap(), precision.kernel(50.0));
                    });
                }
            }
        }
    }
}

#[test]
fn par_shade_refuses_what_shade_refuses_and_writes_nothing() {
    let len = 3 * PAR_CHUNK;
    let v = inputs(len);
    let n = Soa3 { x: &v[0], y: &v[1], z: &v[2] };
    let short = Soa3 { x: &v[3][..len - 1], y: &v[4][..len - 1], z: &v[5][..len - 1] };
    let point = [Light::point(Vec3::ONE, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::splat(0.1), &point, Viewer::Infinite(Vec3::Z));
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.5))
        .shininess(8.0)
        .build()
        .unwrap();
    let k = Integer::new(8.0).unwrap();
    let (mut r, mut g, mut b) = (vec![7.0; len], vec![7.0; len], vec![7.0; len]);
    // A point light needs positions.
    let e = par_shade(&scene, &m, &k, Samples::new(n), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    assert_eq!(e, Err(BatchError::PositionsRequired));
    // A kernel for another exponent.
    let other = Integer::new(9.0).unwrap();
    let e =
        par_shade(&scene, &m, &other, Samples::new(n).with_positions(n), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    assert!(matches!(e, Err(BatchError::ExponentMismatch { .. })), "{e:?}");
    // Positions one short.
    let e =
        par_shade(&scene, &m, &k, Samples::new(n).with_positions(short), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    assert!(matches!(e, Err(BatchError::LengthMismatch { .. })), "{e:?}");
    // Output one short.
    let e = par_shade_at(
        &scene,
        &m,
        Precision::Srgb8,
        Samples::new(n).with_positions(n),
        SoaRgbMut { r: &mut r, g: &mut g[1..], b: &mut b },
    );
    assert!(matches!(e, Err(BatchError::LengthMismatch { .. })), "{e:?}");
    assert!(r.iter().chain(&g).chain(&b).all(|&x| x == 7.0), "a refused call wrote");
}
