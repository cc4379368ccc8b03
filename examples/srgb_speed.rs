//! The sRGB encoders timed side by side: interleaved rounds in one process, median ns per
//! pixel and the speed-up over the f64 reference, so the ratios share the machine's load.
//!
//! Run: `cargo run --release --example srgb_speed` (the numbers in `docs/performance.md` and
//! the CHANGELOG come from this; `cargo bench --bench srgb` measures the public four with
//! criterion). The batch encoders run on every loop this CPU has: the best (AVX-512 here),
//! AVX2 forced, and the portable one-value-at-a-time loop.

use phong::Rgb;
use phong::batch::Loop;
use phong::srgb::{Srgb8, encode_rgb8_on, encode_rgba8_on, reference};
use std::hint::black_box;
use std::time::Instant;

/// Short rounds (a few µs each for the batch loops), so that on a loaded machine most rounds
/// run unpreempted: the minimum is then close to the machine's unloaded speed, the median
/// shows the load (and, for AVX-512, the wake-up of the wide units at the start of a round).
const PIXELS: usize = 4096;
const ROUNDS: usize = 1001;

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

fn main() {
    let (r, g, b) = (channel(1), channel(2), channel(3));
    let mut out3 = vec![0u8; 3 * PIXELS];
    let mut out4 = vec![0u8; 4 * PIXELS];
    let names = [
        "f64 reference, per pixel",
        "Srgb8::from_linear, per pixel",
        "encode_rgb8, best loop",
        "encode_rgb8, AVX2 forced",
        "encode_rgb8, portable loop",
        "encode_rgba8, best loop",
        "encode_rgba8, AVX2 forced",
        "encode_rgba8, portable loop",
    ];
    let loops = [Loop::Auto, Loop::Avx2, Loop::Portable];
    let mut ran = [true; 3];
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for _ in 0..ROUNDS {
        for (which, t) in times.iter_mut().enumerate() {
            // One untimed call first for the batch loops: the AVX-512 units wake up at the
            // start of a burst (its first microseconds run slowly), and a round of 4096
            // pixels would otherwise time mostly that, not the steady rate of a
            // framebuffer-sized call.
            match which {
                0 | 1 => {}
                2..=4 => _ = encode_rgb8_on(loops[which - 2], &r, &g, &b, &mut out3),
                _ => _ = encode_rgba8_on(loops[which - 5], &r, &g, &b, 255, &mut out4),
            }
            let start = Instant::now();
            match which {
                0 => {
                    for i in 0..PIXELS {
                        let px = [r[i], g[i], b[i]].map(reference::encode_u8);
                        out3[3 * i..3 * i + 3].copy_from_slice(&px);
                    }
                }
                1 => {
                    for i in 0..PIXELS {
                        let px = Srgb8::from_linear(Rgb::new(black_box(r[i]), g[i], b[i]));
                        out3[3 * i..3 * i + 3].copy_from_slice(&<[u8; 3]>::from(px));
                    }
                }
                2..=4 => ran[which - 2] &= encode_rgb8_on(loops[which - 2], black_box(&r), &g, &b, &mut out3).unwrap(),
                _ => {
                    ran[which - 5] &= encode_rgba8_on(loops[which - 5], black_box(&r), &g, &b, 255, &mut out4).unwrap()
                }
            }
            black_box((&out3, &out4));
            t.push(start.elapsed().as_secs_f64() * 1e9 / PIXELS as f64);
        }
    }
    for t in &mut times {
        t.sort_by(f64::total_cmp);
    }
    let (min, med): (Vec<f64>, Vec<f64>) = times.iter().map(|t| (t[0], t[t.len() / 2])).unzip();
    println!("{PIXELS} pixels per round, {ROUNDS} interleaved rounds:");
    println!("| encoder | ns / pixel, min | ns / pixel, median | speed-up over the f64 reference (min, median) |");
    println!("|---|---:|---:|---:|");
    for (i, name) in names.iter().enumerate() {
        if i >= 2 && !ran[(i - 2) % 3] {
            println!("| {name} | not on this CPU | | |");
            continue;
        }
        println!("| {name} | {:.3} | {:.3} | {:.1}×, {:.1}× |", min[i], med[i], min[0] / min[i], med[0] / med[i]);
    }
}
