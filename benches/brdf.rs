//! Costs of `phong::brdf`, each beside its naive baseline:
//!
//! - `blinn_phong` with the exact constant (Giesen: one `exp2` and a division per call)
//!   against the `(n+8)/(8π)` approximation, whose only point is to be cheaper;
//! - `sample_modified_phong`, whose inversion is written `1 − cos α = −expm1(ln_1p(−u)/(m+1))`
//!   for precision, against the naive `cos α = u^(1/(m+1))`, `sin α = √(1 − cos²α)` form
//!   (below, in this file: it is not in the library);
//! - the combined `Brdf::sample`.
//!
//! `cargo bench --bench brdf`

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec3;
use phong::Rgb;
use phong::brdf::{self, BlinnPhongNorm, Brdf, SpecularLobe};
use std::hint::black_box;

/// 1024 fixed (L, V, u) triples above N = +Z, from a small LCG (deterministic, no deps).
fn inputs() -> Vec<(Vec3, Vec3, [f32; 2])> {
    let mut s = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (s >> 40) as f32 / (1u64 << 24) as f32
    };
    (0..1024)
        .map(|_| {
            let mut dir = || Vec3::new(next() * 2.0 - 1.0, next() * 2.0 - 1.0, next() + 0.05).normalize();
            (dir(), dir(), [next(), next()])
        })
        .collect()
}

/// The naive power-cosine sampler about the mirror direction (Mitsuba 0.6's form).
fn naive_sample_modified_phong(n: Vec3, v: Vec3, m: f32, u: [f32; 2]) -> Option<Vec3> {
    let r = n * (2.0 * n.dot(v)) - v;
    let cos = u[0].powf(1.0 / (m + 1.0));
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u[1];
    let (t, b) = r.any_orthonormal_pair();
    let l = t * (sin * phi.cos()) + b * (sin * phi.sin()) + r * cos;
    (n.dot(l) > 0.0).then_some(l)
}

fn bench(c: &mut Criterion) {
    let data = inputs();
    let mut g = c.benchmark_group("blinn_phong 1024 evaluations, n = 64");
    for (name, norm) in [("exact", BlinnPhongNorm::Exact), ("approximate (n+8)/(8π)", BlinnPhongNorm::Approximate)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                data.iter()
                    .map(|&(l, v, _)| brdf::blinn_phong(Vec3::Z, black_box(l), v, black_box(64.0), norm))
                    .sum::<f32>()
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("modified Phong sampling 1024 draws, n = 64");
    g.bench_function("naive u^(1/(n+1)) (baseline)", |b| {
        b.iter(|| {
            data.iter()
                .filter_map(|&(_, v, u)| naive_sample_modified_phong(Vec3::Z, black_box(v), black_box(64.0), u))
                .fold(0.0, |a, l| a + l.z)
        })
    });
    g.bench_function("sample_modified_phong (expm1/ln_1p, with pdf)", |b| {
        b.iter(|| {
            data.iter()
                .filter_map(|&(_, v, u)| brdf::sample_modified_phong(Vec3::Z, black_box(v), black_box(64.0), u))
                .fold(0.0, |a, s| a + s.direction.z + s.pdf)
        })
    });
    g.finish();

    let m = Brdf::new(Rgb::new(0.5, 0.3, 0.2), Rgb::splat(0.4), 64.0, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact))
        .unwrap();
    c.bench_function("Brdf::sample 1024 draws (Blinn-Phong exact, n = 64)", |b| {
        b.iter(|| data.iter().filter_map(|&(_, v, u)| m.sample(Vec3::Z, black_box(v), u)).fold(0.0, |a, s| a + s.pdf))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
