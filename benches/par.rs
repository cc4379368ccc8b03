//! Criterion bench of `batch::par_shade` (the `rayon` feature) against the serial
//! `batch::shade` on 2²⁰ samples, in the batch scenario's uniform scene (sun, infinite eye),
//! a local one (point light with attenuation, local eye) and a five-light one (four point
//! lights and a spot, local eye), all at `Precision::Srgb8`.
//!
//! `cargo bench --features rayon --bench par`. Target (issue 11): ≥ 1.8× serial on 2 cores.
//!
//! Beside each scene, the *memory floor*: the same bytes the batch call reads and writes
//! (three normal streams, three position streams where the scene reads positions, three
//! output streams), moved by a loop that does no shading (`out = nx + ny + nz`, and the
//! positions added where read), serial and split into the same chunks on the same pool. Its
//! parallel speed-up is what the two cores' shared memory bandwidth allows a streaming
//! call; a `par_shade` speed-up close to it is limited by memory, not by the split.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use phong::batch::{PAR_CHUNK, Samples, Soa3, SoaRgbMut, par_shade_at, shade_at};
use phong::power::Precision;
use phong::{Light, Lighting, Material, Rgb, Viewer};
use rayon::prelude::*;
use std::hint::black_box;
use std::time::Duration;

const COUNT: usize = 1 << 20;

fn bench(c: &mut Criterion) {
    // Normals (u, v, 1) and positions (u, v, 0) on a 1024 × 1024 grid of [−1, 1]².
    let mut n: [Vec<f32>; 3] = Default::default();
    let mut p: [Vec<f32>; 3] = Default::default();
    for i in 0..COUNT {
        let (u, v) = ((i % 1024) as f32 / 1023.0 * 2.0 - 1.0, (i / 1024) as f32 / 1023.0 * 2.0 - 1.0);
        for (k, x) in [u, v, 1.0].into_iter().enumerate() {
            n[k].push(x);
        }
        for (k, x) in [u, v, 0.0].into_iter().enumerate() {
            p[k].push(x);
        }
    }
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.8, 0.1, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let sun = [Light::directional(Vec3::ONE, Rgb::WHITE)];
    let point = [Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap()];
    // Five lights (four points and a spot): the loop's arithmetic, not the memory traffic,
    // sets the time, which is where a second core can help most.
    let attenuated = |at: Vec3| Light::point(at, Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap();
    let mut five: Vec<Light> = (0..4).map(|i| attenuated(Vec3::new(1.0 - i as f32, 2.0, 3.0))).collect();
    five.push(attenuated(Vec3::new(0.0, 0.0, 3.0)).with_spot(Vec3::NEG_Z, 0.6, 8.0).unwrap());
    let eye = Viewer::Local(Vec3::new(0.0, 0.0, 4.0));
    let scenes = [
        ("sun, infinite eye", Lighting::new(Rgb::splat(0.1), &sun, Viewer::Infinite(Vec3::Z)), false),
        ("point light, local eye", Lighting::new(Rgb::splat(0.1), &point, eye), true),
        ("4 points + spot, local eye", Lighting::new(Rgb::splat(0.1), &five, eye), true),
    ];
    let normals = Soa3 { x: &n[0], y: &n[1], z: &n[2] };
    let positions = Soa3 { x: &p[0], y: &p[1], z: &p[2] };
    let samples = Samples::new(normals).with_positions(positions);
    let mut out = [vec![0.0; COUNT], vec![0.0; COUNT], vec![0.0; COUNT]];
    println!("rayon threads: {}", rayon::current_num_threads());
    for (name, scene, reads_positions) in &scenes {
        let mut g = c.benchmark_group(format!("par/2^20/{name}"));
        g.throughput(Throughput::Elements(COUNT as u64));
        g.warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3)).sample_size(20);
        g.bench_function("serial shade_at", |b| {
            b.iter(|| {
                let [r, g, b] = &mut out;
                shade_at(scene, &m, Precision::Srgb8, black_box(samples), SoaRgbMut { r, g, b }).unwrap();
            })
        });
        g.bench_function("par_shade_at", |b| {
            b.iter(|| {
                let [r, g, b] = &mut out;
                par_shade_at(scene, &m, Precision::Srgb8, black_box(samples), SoaRgbMut { r, g, b }).unwrap();
            })
        });
        let pos = reads_positions.then_some(positions);
        g.bench_function("memory floor, serial", |b| {
            b.iter(|| {
                let [r, g, b] = &mut out;
                stream(black_box(normals), pos, r, g, b);
            })
        });
        g.bench_function("memory floor, parallel", |b| {
            b.iter(|| {
                let [r, g, b] = &mut out;
                // The chunks `par_shade` cuts (four per thread, whole multiples of PAR_CHUNK).
                let pieces = 4 * rayon::current_num_threads();
                let chunk = COUNT.div_ceil(pieces).next_multiple_of(PAR_CHUNK).max(PAR_CHUNK);
                (r.par_chunks_mut(chunk), g.par_chunks_mut(chunk), b.par_chunks_mut(chunk))
                    .into_par_iter()
                    .enumerate()
                    .for_each(|(i, (r, g, b))| {
                        let at = i * chunk..i * chunk + r.len();
                        let n = black_box(normals);
                        let n = Soa3 { x: &n.x[at.clone()], y: &n.y[at.clone()], z: &n.z[at.clone()] };
                        let p = pos.map(|p| Soa3 { x: &p.x[at.clone()], y: &p.y[at.clone()], z: &p.z[at.clone()] });
                        stream(n, p, r, g, b);
                    });
            })
        });
        g.finish();
    }
}

/// The memory floor's loop: reads every stream the batch call reads, writes the three it
/// writes, and does no shading.
fn stream(n: Soa3<'_>, p: Option<Soa3<'_>>, r: &mut [f32], g: &mut [f32], b: &mut [f32]) {
    let s = n.x.iter().zip(n.y).zip(n.z).map(|((x, y), z)| x + y + z);
    match p {
        None => {
            for (((r, g), b), s) in r.iter_mut().zip(g.iter_mut()).zip(b.iter_mut()).zip(s) {
                (*r, *g, *b) = (s, s, s);
            }
        }
        Some(p) => {
            let q = p.x.iter().zip(p.y).zip(p.z).map(|((x, y), z)| x + y + z);
            for ((((r, g), b), s), q) in r.iter_mut().zip(g.iter_mut()).zip(b.iter_mut()).zip(s).zip(q) {
                (*r, *g, *b) = (s + q, s, q);
            }
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
