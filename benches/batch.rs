//! Criterion benches of the batch path: a 4096-sample tile (1 directional light, infinite
//! viewer, Blinn-Phong, n = 50, unnormalised normals) at every precision tier, next to the
//! naive scalar Rust loop, the scalar `Lighting::shade` loop and the C peer
//! (`benches/c/peer.c`, gcc `-O3 -ffast-math -march=native`, powf through libmvec, timed
//! by itself and reported through `iter_custom`); 1 to 16 lights; and a 16 M-sample
//! streaming run against the memory floor.
//!
//! The hand-written AVX-512 and AVX2 loops are also timed beside the auto-vectorised
//! (portable) loop they replace, through the hidden `batch::shade_on`.
//!
//! `cargo bench --bench batch`. The ratio table in `docs/performance.md` comes from
//! `cargo run --release --example tradeoff`, which interleaves the same candidates.

#[path = "common/scenario.rs"]
mod scenario;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use phong::batch::{Loop, Soa3, SoaRgbMut, shade_kernel, shade_on};
use phong::power::{Kernel, PowerKernel, Precision};
use phong::{Lighting, Material};
use scenario::{AMBIENT, TILE, VIEWER};
use std::hint::black_box;
use std::time::Duration;

fn run(scene: &Lighting<'_>, m: &Material, k: &Kernel, n: &[Vec<f32>; 3], out: &mut [Vec<f32>; 3]) {
    let [r, g, b] = out;
    shade_kernel(scene, m, k, Soa3 { x: &n[0], y: &n[1], z: &n[2] }.into(), SoaRgbMut { r, g, b }).unwrap();
}

fn tile(c: &mut Criterion) {
    let shininess = 50.0;
    let n = scenario::normals(TILE);
    let mut out = [vec![0.0; TILE], vec![0.0; TILE], vec![0.0; TILE]];
    let m = scenario::material(shininess);
    let one = scenario::lights(1);
    let scene = Lighting::new(AMBIENT, &one, VIEWER);
    let mut g = c.benchmark_group("batch/tile-4096/n=50");
    g.throughput(Throughput::Elements(TILE as u64));
    g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
    g.bench_function("naive Rust scalar powf", |b| {
        b.iter(|| scenario::naive_scalar(black_box(&n), &mut out, shininess))
    });
    if let Some(mut peer) = scenario::Peer::start(TILE, shininess) {
        g.bench_function("C peer gcc+libmvec", |b| b.iter_custom(|iters| peer.time(iters)));
    }
    g.bench_function("scalar Lighting::shade loop", |b| {
        b.iter(|| {
            for i in 0..TILE {
                let nn = glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
                let col = scene.shade(&m, glam::Vec3::ZERO, nn);
                (out[0][i], out[1][i], out[2][i]) = (col.r, col.g, col.b);
            }
            black_box(&out);
        })
    });
    for p in Precision::ALL {
        let k = p.kernel(shininess);
        g.bench_function(format!("batch {p:?} ({})", k.name()), |b| {
            b.iter(|| run(&scene, &m, &k, black_box(&n), &mut out))
        });
    }
    for k in Kernel::every(shininess) {
        g.bench_function(format!("batch kernel {}", k.name()), |b| {
            b.iter(|| run(&scene, &m, &k, black_box(&n), &mut out))
        });
    }
    g.finish();

    // The hand-written loops beside the auto-vectorised one they replace, on the same tile.
    let mut g = c.benchmark_group("batch/loops/n=50");
    g.throughput(Throughput::Elements(TILE as u64));
    g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
    for p in [Precision::Srgb8, Precision::F32Reference] {
        let k = p.kernel(shininess);
        for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
            g.bench_function(format!("{p:?} {which:?}"), |b| {
                b.iter(|| {
                    let [r, gr, bl] = &mut out;
                    let n = black_box(&n);
                    let o = SoaRgbMut { r, g: gr, b: bl };
                    shade_on(which, &scene, &m, &k, Soa3 { x: &n[0], y: &n[1], z: &n[2] }.into(), o).unwrap()
                })
            });
        }
    }
    g.finish();

    let mut g = c.benchmark_group("batch/lights/n=50/Srgb8");
    g.throughput(Throughput::Elements(TILE as u64));
    g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
    let k = Precision::Srgb8.kernel(shininess);
    for count in [1, 2, 4, 8, 16] {
        let ls = scenario::lights(count);
        let scene = Lighting::new(AMBIENT, &ls, VIEWER);
        g.bench_function(format!("{count} lights"), |b| b.iter(|| run(&scene, &m, &k, black_box(&n), &mut out)));
    }
    g.finish();
}

fn stream(c: &mut Criterion) {
    let count = 1 << 24;
    let n = scenario::normals(count);
    let mut out = [vec![0.0; count], vec![0.0; count], vec![0.0; count]];
    let m = scenario::material(50.0);
    let one = scenario::lights(1);
    let scene = Lighting::new(AMBIENT, &one, VIEWER);
    let k = Precision::Srgb8.kernel(50.0);
    let mut g = c.benchmark_group("batch/stream-16M");
    g.throughput(Throughput::Elements(count as u64));
    g.sample_size(10).warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(5));
    g.bench_function("memory floor (copy 3 → 3 floats)", |b| {
        b.iter(|| scenario::stream_floor(black_box(&n), &mut out))
    });
    g.bench_function(format!("batch Srgb8 ({})", k.name()), |b| {
        b.iter(|| run(&scene, &m, &k, black_box(&n), &mut out))
    });
    g.finish();
}

criterion_group!(benches, tile, stream);
criterion_main!(benches);
