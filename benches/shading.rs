//! Cost of the chooser next to the cost of shading a small triangle with each scheme.
//!
//! ```text
//! cargo bench --bench shading
//! ```
//!
//! - `chooser/cheapest`: `Scheme::cheapest` alone, 1 directional light + infinite viewer,
//!   and 3 point lights + local viewer;
//! - `chooser/naive_dense_sampling`: the naive baseline it replaces, deciding by sampling
//!   the three schemes on a 16-subdivision barycentric grid (153 samples);
//! - `triangle/{flat,gouraud,phong}/N`: prepare the scheme and shade `N` samples
//!   (`N` = 1, 16, 64: a triangle of that many pixels);
//! - `triangle/cheapest_then_prepared/N`: the chooser, then the chosen scheme;
//! - `triangle_away_from_highlight/...`: the same on a face where Gouraud suffices.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::Vec3;
use phong::shading::{Flat, Gouraud, PhongShading, Scheme, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};
use std::hint::black_box;
use std::time::Duration;

const TOL: f32 = 0.5 / 255.0;

/// A face of a 5120-face sphere (spread ≈ 2°) around `axis`: with the sun of the bench,
/// (0.3, 0.2, 0.93) is near the highlight (the chooser picks Phong), (−0.6, 0.78, 0.1)
/// is lit but far from it (the chooser picks Gouraud).
fn triangle(axis: Vec3) -> Triangle {
    let axis = axis.normalize();
    let (t1, t2) = axis.any_orthonormal_pair();
    let th = 0.035_f32;
    let mut n = [Vec3::ZERO; 3];
    for (i, ni) in n.iter_mut().enumerate() {
        let a = std::f32::consts::TAU * i as f32 / 3.0;
        *ni = (axis * th.cos() + (t1 * a.cos() + t2 * a.sin()) * th.sin()).normalize();
    }
    Triangle::new(n, n)
}

/// `count` barycentric weights spread over the triangle.
fn samples(count: usize) -> Vec<Vec3> {
    (0..count)
        .map(|i| {
            let a = ((i as f32 + 0.5) * 0.618_034).fract();
            let b = ((i as f32 + 0.5) / count as f32) * (1.0 - a);
            Vec3::new(a, b, 1.0 - a - b)
        })
        .collect()
}

fn naive_choice(s: &Lighting<'_>, m: &Material, t: &Triangle) -> Scheme {
    let (f, g, p) = (Flat::new(s, m, t), Gouraud::new(s, m, t), PhongShading::new(s, m, t));
    let (mut ef, mut eg) = (0.0_f32, 0.0_f32);
    let k = 16;
    for i in 0..=k {
        for j in 0..=k - i {
            let (a, b) = (i as f32 / k as f32, j as f32 / k as f32);
            let w = Vec3::new(a, b, 1.0 - a - b);
            let truth = p.at(w);
            ef = ef.max((f.at(w) - truth).abs().max_channel());
            eg = eg.max((g.at(w) - truth).abs().max_channel());
        }
    }
    if ef <= TOL {
        Scheme::Flat
    } else if eg <= TOL {
        Scheme::Gouraud
    } else {
        Scheme::Phong
    }
}

fn bench(c: &mut Criterion) {
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.7, 0.3, 0.2))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let t = triangle(Vec3::new(0.3, 0.2, 0.93));
    let away = triangle(Vec3::new(-0.6, 0.78, 0.1));
    let sun = [Light::directional(Vec3::new(1.0, 1.0, 2.0), Rgb::WHITE)];
    let simple = Lighting::new(Rgb::splat(0.1), &sun, Viewer::Infinite(Vec3::Z));
    let lamps = [
        Light::point(Vec3::new(3.0, 2.0, 4.0), Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap(),
        Light::point(Vec3::new(-3.0, 1.0, 3.0), Rgb::splat(0.5)),
        Light::point(Vec3::new(0.0, -4.0, 2.0), Rgb::splat(0.3)),
    ];
    let rich = Lighting::new(Rgb::splat(0.1), &lamps, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));

    let mut g = c.benchmark_group("chooser");
    for (name, s) in [("1 sun, eye at infinity", &simple), ("3 point lights, local eye", &rich)] {
        g.bench_with_input(BenchmarkId::new("shade_once", name), s, |b, s| {
            b.iter(|| black_box(s).shade(black_box(&m), black_box(Vec3::ZERO), black_box(Vec3::Z)))
        });
        g.bench_with_input(BenchmarkId::new("cheapest", name), s, |b, s| {
            b.iter(|| Scheme::cheapest(black_box(s), black_box(&m), black_box(&t), TOL))
        });
        g.bench_with_input(BenchmarkId::new("naive_dense_sampling", name), s, |b, s| {
            b.iter(|| naive_choice(black_box(s), black_box(&m), black_box(&t)))
        });
    }
    g.bench_function("cheapest/1 sun, face away from the highlight", |b| {
        b.iter(|| Scheme::cheapest(black_box(&simple), black_box(&m), black_box(&away), TOL))
    });
    g.bench_function("shade_once/1 sun, face away from the highlight", |b| {
        b.iter(|| black_box(&simple).shade(black_box(&m), black_box(away.positions[0]), black_box(away.normals[0])))
    });
    g.finish();

    let mut g = c.benchmark_group("triangle_away_from_highlight");
    for count in [16usize, 64] {
        let w = samples(count);
        let id = format!("sun, {count} px");
        g.bench_with_input(BenchmarkId::new("phong", &id), &w, |b, w| {
            b.iter(|| {
                let p = PhongShading::new(black_box(&simple), &m, black_box(&away));
                w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
            })
        });
        g.bench_with_input(BenchmarkId::new("cheapest_then_prepared", &id), &w, |b, w| {
            b.iter(|| {
                let p = Scheme::cheapest(black_box(&simple), &m, black_box(&away), TOL).prepare(&simple, &m, &away);
                w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("triangle");
    for (light_name, s) in [("sun", &simple), ("3 lamps", &rich)] {
        for count in [1usize, 16, 64] {
            let w = samples(count);
            let id = format!("{light_name}, {count} px");
            g.bench_with_input(BenchmarkId::new("flat", &id), &w, |b, w| {
                b.iter(|| {
                    let p = Flat::new(black_box(s), &m, black_box(&t));
                    w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
                })
            });
            g.bench_with_input(BenchmarkId::new("gouraud", &id), &w, |b, w| {
                b.iter(|| {
                    let p = Gouraud::new(black_box(s), &m, black_box(&t));
                    w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
                })
            });
            g.bench_with_input(BenchmarkId::new("phong", &id), &w, |b, w| {
                b.iter(|| {
                    let p = PhongShading::new(black_box(s), &m, black_box(&t));
                    w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
                })
            });
            g.bench_with_input(BenchmarkId::new("cheapest_then_prepared", &id), &w, |b, w| {
                b.iter(|| {
                    let p = Scheme::cheapest(black_box(s), &m, black_box(&t), TOL).prepare(s, &m, &t);
                    w.iter().fold(0.0, |acc, &x| acc + p.at(x).r)
                })
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
