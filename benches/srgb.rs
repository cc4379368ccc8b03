//! The sRGB edge: the exact f32 encoder (scalar `Srgb8::from_linear`, batch `encode_rgb8` /
//! `encode_rgba8`) next to the naive baseline, the f64 reference curve per channel
//! (`srgb::reference::encode_u8`), on the same 4096 pixels of shaded-looking values.
//!
//! Run: `cargo bench --bench srgb`. Throughput is in pixels. For ratios from interleaved
//! rounds in one process, `cargo run --release --example srgb_speed`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use phong::Rgb;
use phong::srgb::{self, Srgb8, reference};
use std::hint::black_box;

const PIXELS: usize = 4096;

/// Deterministic linear values over [0, 1.1] (a few HDR values clamp), SplitMix64.
fn channel(seed: u64) -> Vec<f32> {
    let mut state = seed;
    (0..PIXELS)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32 * 1.1
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let (r, g, b) = (channel(1), channel(2), channel(3));
    let mut out3 = vec![0u8; 3 * PIXELS];
    let mut out4 = vec![0u8; 4 * PIXELS];
    let mut group = c.benchmark_group("srgb/encode");
    group.throughput(Throughput::Elements(PIXELS as u64));
    group.bench_function("f64 reference, per pixel (naive baseline)", |bch| {
        bch.iter(|| {
            for i in 0..PIXELS {
                let px = [r[i], g[i], b[i]].map(reference::encode_u8);
                out3[3 * i..3 * i + 3].copy_from_slice(&px);
            }
            black_box(&mut out3);
        });
    });
    group.bench_function("Srgb8::from_linear, per pixel", |bch| {
        bch.iter(|| {
            for i in 0..PIXELS {
                let px = Srgb8::from_linear(Rgb::new(r[i], g[i], b[i]));
                out3[3 * i..3 * i + 3].copy_from_slice(&<[u8; 3]>::from(px));
            }
            black_box(&mut out3);
        });
    });
    group.bench_function("encode_rgb8, batch", |bch| {
        bch.iter(|| srgb::encode_rgb8(black_box(&r), black_box(&g), black_box(&b), black_box(&mut out3)));
    });
    group.bench_function("encode_rgba8, batch", |bch| {
        bch.iter(|| srgb::encode_rgba8(black_box(&r), black_box(&g), black_box(&b), 255, black_box(&mut out4)));
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
