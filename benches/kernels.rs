//! Criterion benches of every power kernel over a 4096-sample tile of `N·H` values, next to
//! the naive baseline (`f32::powf` in a plain loop).
//!
//! `cargo bench --bench kernels`. The same measurement, as a table and the chart, is
//! `cargo run --release --example tradeoff`.

#[path = "common/scenario.rs"]
mod scenario;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use phong::power::{Kernel, PowerKernel, pow_slice};
use std::hint::black_box;
use std::time::Duration;

fn bases() -> Vec<f32> {
    let n = scenario::normals(scenario::TILE);
    let h = (glam::Vec3::ONE.normalize() + glam::Vec3::Z).normalize();
    (0..scenario::TILE).map(|i| glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize().dot(h).clamp(0.0, 1.0)).collect()
}

fn kernels(c: &mut Criterion) {
    let src = bases();
    for n in [0.5_f32, 5.0, 50.0, 1000.0] {
        let mut g = c.benchmark_group(format!("kernels/n={n}"));
        g.throughput(Throughput::Elements(src.len() as u64));
        g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
        let mut buf = src.clone();
        g.bench_function("naive f32::powf loop", |b| {
            b.iter(|| {
                buf.copy_from_slice(&src);
                for x in buf.iter_mut() {
                    *x = x.powf(n);
                }
                black_box(&buf);
            })
        });
        for k in Kernel::every(n) {
            g.bench_with_input(BenchmarkId::from_parameter(k.name()), &k, |b, k| {
                b.iter(|| {
                    buf.copy_from_slice(&src);
                    pow_slice(k, black_box(&mut buf));
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, kernels);
criterion_main!(benches);
