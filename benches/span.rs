//! Criterion benches of shaded spans: one triangle, 4096 samples on a grid inside it, in
//! two scenes (the batch scenario's sun and infinite eye; a point light with attenuation
//! and a local eye). Beside the span, its baseline and its floor:
//! - naive: a loop over `Prepared::at` (the scalar path, one sample at a time);
//! - floor: `batch::shade_at` on normals and positions interpolated beforehand (outside
//!   the timing), which is the work a span adds its interpolation to.
//!
//! `cargo bench --bench span`. Targets (issue 13): span ≤ 1.3× the floor, ≥ 10× the naive
//! loop.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use phong::batch::{Samples, Soa3, SoaRgbMut, shade_at};
use phong::power::Precision;
use phong::shading::{Scheme, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};
use std::hint::black_box;
use std::time::Duration;

const COUNT: usize = 4096;

/// Barycentric weights of a 91 × 91 grid's points inside the triangle, first `COUNT`.
fn weights() -> [Vec<f32>; 3] {
    let mut w: [Vec<f32>; 3] = Default::default();
    'grid: for i in 0..91 {
        for j in 0..91 - i {
            let (a, b) = (i as f32 / 92.0 + 0.005, j as f32 / 92.0 + 0.005);
            for (c, v) in w.iter_mut().zip([1.0 - a - b, a, b]) {
                c.push(v);
            }
            if w[0].len() == COUNT {
                break 'grid;
            }
        }
    }
    w
}

fn bench(c: &mut Criterion) {
    let w = weights();
    let t = Triangle::new(
        [Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)],
        [
            Vec3::new(-0.4, -0.3, 1.0).normalize(),
            Vec3::new(0.4, -0.3, 1.0).normalize(),
            Vec3::new(0.0, 0.5, 1.0).normalize(),
        ],
    );
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.8, 0.1, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let sun = [Light::directional(Vec3::ONE, Rgb::WHITE)];
    let point = [Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap()];
    let scenes = [
        ("sun, infinite eye", Lighting::new(Rgb::splat(0.1), &sun, Viewer::Infinite(Vec3::Z))),
        ("point light, local eye", Lighting::new(Rgb::splat(0.1), &point, Viewer::Local(Vec3::new(0.0, 0.0, 4.0)))),
    ];
    let bary = Soa3 { x: &w[0], y: &w[1], z: &w[2] };
    let mut out = [vec![0.0; COUNT], vec![0.0; COUNT], vec![0.0; COUNT]];
    for (name, scene) in &scenes {
        let mut g = c.benchmark_group(format!("span/{COUNT}/{name}"));
        g.throughput(Throughput::Elements(COUNT as u64));
        g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
        for scheme in [Scheme::Phong, Scheme::Gouraud, Scheme::Flat] {
            let p = scheme.prepare(scene, &m, &t);
            g.bench_function(format!("{scheme:?}: naive loop over Prepared::at"), |b| {
                b.iter(|| {
                    for i in 0..COUNT {
                        let col = p.at(black_box(Vec3::new(w[0][i], w[1][i], w[2][i])));
                        (out[0][i], out[1][i], out[2][i]) = (col.r, col.g, col.b);
                    }
                    black_box(&out);
                })
            });
            g.bench_function(format!("{scheme:?}: span shade_span_at(Srgb8)"), |b| {
                b.iter(|| {
                    let [r, g, b] = &mut out;
                    p.shade_span_at(Precision::Srgb8, black_box(bary).into(), SoaRgbMut { r, g, b }).unwrap();
                })
            });
        }
        // The floor: normals and positions interpolated beforehand, as `at` would.
        let mut n: [Vec<f32>; 3] = Default::default();
        let mut q: [Vec<f32>; 3] = Default::default();
        for ((&w0, &w1), &w2) in w[0].iter().zip(&w[1]).zip(&w[2]) {
            let wi = Vec3::new(w0, w1, w2);
            let (nn, pp) = (t.normal_at(wi), t.position_at(wi));
            for k in 0..3 {
                n[k].push(nn[k]);
                q[k].push(pp[k]);
            }
        }
        g.bench_function("Phong: batch shade_at(Srgb8) on pre-interpolated normals", |b| {
            b.iter(|| {
                let [r, g, b] = &mut out;
                shade_at(
                    scene,
                    &m,
                    Precision::Srgb8,
                    Samples::new(black_box(Soa3 { x: &n[0], y: &n[1], z: &n[2] })).with_positions(Soa3 {
                        x: &q[0],
                        y: &q[1],
                        z: &q[2],
                    }),
                    SoaRgbMut { r, g, b },
                )
                .unwrap();
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
