//! Criterion bench of the frame benchmark (`examples/frame.rs`): the 1280 × 720 frame of the
//! 107 008-triangle scene, by stage group: the shared raster stage, then from the same
//! visibility buffer the naive per-pixel path (a) and the crate's path (b: choose, spans,
//! encode), single-threaded and with `rayon` when built with `--features rayon`.
//!
//! `cargo bench --bench frame` (add `--features rayon` for the parallel path). The per-stage
//! table in `docs/performance.md` comes from `cargo run --release --example frame`, which
//! interleaves the paths round by round.

#![allow(unreachable_pub, reason = "example modules: `pub` marks what a renderer copying them would export")]

#[path = "../examples/common/mod.rs"]
mod common;

use common::frame::{self, Stages};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let (w, h) = (1280, 720);
    let scene = frame::scene();
    let vis = frame::raster(&scene, w, h);
    let mut g = c.benchmark_group("frame/1280x720");
    g.sample_size(10).warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(4));
    g.bench_function("raster (visibility buffer)", |b| b.iter(|| frame::raster(black_box(&scene), w, h)));
    g.bench_function("(a) naive per-pixel shade + encode", |b| {
        let mut f = frame::NaiveFrame::default();
        b.iter(|| frame::naive(&scene, black_box(&vis), &mut Stages::default(), &mut f))
    });
    g.bench_function("(b) crate: choose + spans + encode, 1 thread", |b| {
        let mut f = frame::CrateFrame::new(&scene);
        b.iter(|| frame::crate_path(&scene, black_box(&vis), &mut Stages::default(), frame::CHOOSE_FROM, &mut f))
    });
    #[cfg(feature = "rayon")]
    g.bench_function("(b) crate: choose + spans + encode, rayon", |b| {
        let mut f = frame::CrateFrame::new(&scene);
        b.iter(|| frame::crate_path_par(&scene, black_box(&vis), &mut Stages::default(), frame::CHOOSE_FROM, &mut f))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
