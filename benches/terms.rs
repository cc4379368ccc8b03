//! Each reflection term and `Lighting::shade` with 1–4 and 16 lights, next to a naive,
//! hand-written glam version of the same formula (no clamps beyond the formula's own
//! `max`, no NaN or overflow handling, no scaled normalisation): the cost of the crate's
//! guarantees, which should be close to nothing (target: `shade` within 1.1× naive with
//! 1–4 lights).
//!
//! Run: `cargo bench --bench terms`. Each iteration evaluates 1024 samples. Before the
//! criterion groups, an interleaved table prints `shade` / naive ratios measured in one run
//! (rounds alternate the variants, the minimum and median per variant are kept):
//! `cargo bench --bench terms -- --ratios-only` prints the table alone.
//!
//! The work is not quite the same: `shade` normalises the normal (its contract takes a
//! normal of any length, issue 15's "one normal policy"), the naive formula uses it as
//! given (the inputs are unit). The headline ratio is against the naive formula as it is;
//! the `naive+N` column is the naive formula with `N` normalised too (glam's `normalize`),
//! to show what that part of the contract costs.
//!
//! `naive_shade` is always inlined, as `shade` is: left to the compiler it was called
//! out of line in one build and inlined in the next (after an unrelated edit of this
//! file), which moved the baseline by up to 1.6× (Blinn-Phong, one light: 56 ns against
//! 35 ns per sample on the same machine).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group};
use glam::Vec3;
use phong::reflection::{blinn_phong, lambert, phong};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use std::hint::black_box;
use std::time::Instant;

const SAMPLES: usize = 1024;
const SHININESS: f32 = 50.0;

/// Deterministic pseudo-random unit vectors (SplitMix64), mostly in the upper hemisphere.
fn units(seed: u64, count: usize) -> Vec<Vec3> {
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    (0..count).map(|_| Vec3::new(next(), next(), next().abs() + 0.2).normalize()).collect()
}

fn naive_phong(n: Vec3, l: Vec3, v: Vec3, s: f32) -> f32 {
    if n.dot(l) <= 0.0 {
        return 0.0;
    }
    (-l).reflect(n).dot(v).max(0.0).powf(s)
}

fn naive_blinn(n: Vec3, l: Vec3, v: Vec3, s: f32) -> f32 {
    if n.dot(l) <= 0.0 {
        return 0.0;
    }
    n.dot((l + v).normalize()).max(0.0).powf(s)
}

fn terms(c: &mut Criterion) {
    let (ns, ls, vs) = (units(1, SAMPLES), units(2, SAMPLES), units(3, SAMPLES));
    let mut g = c.benchmark_group("terms");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.bench_function("lambert/phong", |b| b.iter(|| ns.iter().zip(&ls).map(|(&n, &l)| lambert(n, l)).sum::<f32>()));
    g.bench_function("lambert/naive", |b| b.iter(|| ns.iter().zip(&ls).map(|(&n, &l)| n.dot(l).max(0.0)).sum::<f32>()));
    type Lobe3 = fn(Vec3, Vec3, Vec3, f32) -> f32;
    for (name, f) in [
        ("phong/phong", phong as Lobe3),
        ("phong/naive", naive_phong),
        ("blinn_phong/phong", blinn_phong),
        ("blinn_phong/naive", naive_blinn),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let s = black_box(SHININESS);
                ns.iter().zip(&ls).zip(&vs).map(|((&n, &l), &v)| f(n, l, v, s)).sum::<f32>()
            })
        });
    }
    g.finish();
}

/// The sum of the three channels (every channel is computed and read).
fn channels(c: Rgb) -> f32 {
    c.r + c.g + c.b
}

/// A naive `shade`: the same formula written out directly with glam vectors as colours.
#[inline(always)]
fn naive_shade(ambient: Vec3, lights: &[(Vec3, Vec3)], eye: Vec3, m: &Material, p: Vec3, n: Vec3) -> Vec3 {
    let (ka, kd, ks): (Vec3, Vec3, Vec3) = (m.ambient().into(), m.diffuse().into(), m.specular().into());
    let v = (eye - p).normalize();
    let mut c = ambient * ka;
    for &(pos, color) in lights {
        let l = (pos - p).normalize();
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            continue;
        }
        let spec = match m.lobe() {
            Lobe::BlinnPhong => n.dot((l + v).normalize()).max(0.0).powf(m.shininess()),
            Lobe::Phong => (-l).reflect(n).dot(v).max(0.0).powf(m.shininess()),
        };
        c += color * (kd * n_dot_l + ks * spec);
    }
    c
}

fn shade(c: &mut Criterion) {
    let ns = units(4, SAMPLES);
    let ps: Vec<Vec3> = units(5, SAMPLES).into_iter().map(|u| u * 0.5).collect();
    let eye = Vec3::new(0.0, 0.0, 10.0);
    let mut g = c.benchmark_group("shade");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
        let m = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::new(0.7, 0.2, 0.2))
            .specular(Rgb::splat(0.5))
            .shininess(SHININESS)
            .build()
            .unwrap()
            .with_lobe(lobe);
        for count in [1usize, 2, 3, 4, 16] {
            let raw: Vec<(Vec3, Vec3)> =
                units(6, count).into_iter().zip(units(7, count)).map(|(d, c)| (d * 8.0, c.abs())).collect();
            let lights: Vec<Light> = raw.iter().map(|&(p, c)| Light::point(p, c.into())).collect();
            let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Local(eye));
            let lobe_name = if lobe == Lobe::Phong { "phong" } else { "blinn_phong" };
            g.bench_with_input(BenchmarkId::new(format!("{lobe_name}/phong"), count), &count, |b, _| {
                b.iter(|| ns.iter().zip(&ps).map(|(&n, &p)| channels(scene.shade(&m, p, black_box(n)))).sum::<f32>())
            });
            g.bench_with_input(BenchmarkId::new(format!("{lobe_name}/naive"), count), &count, |b, _| {
                b.iter(|| {
                    ns.iter()
                        .zip(&ps)
                        .map(|(&n, &p)| naive_shade(Vec3::splat(0.2), &raw, eye, &m, p, black_box(n)).element_sum())
                        .sum::<f32>()
                })
            });
        }
    }
    g.finish();
}

/// The interleaved ratio table: per lobe and light count, the naive formula, `shade`, and
/// the naive formula with the normal normalised (the same work as `shade`'s contract),
/// timed in alternating rounds of about 0.1 ms each (short enough that most rounds run
/// undisturbed on a loaded machine); the minimum over rounds in ns per sample (the least
/// disturbed round, the usual estimator under contention), the median beside it, and the
/// ratios of the minima: `shade` to naive and `shade` to naive+N.
fn ratios() {
    const ROUNDS: usize = 301;
    const REPS: usize = 2;
    let ns = units(4, SAMPLES);
    let ps: Vec<Vec3> = units(5, SAMPLES).into_iter().map(|u| u * 0.5).collect();
    let eye = Vec3::new(0.0, 0.0, 10.0);
    println!("shade vs naive, ns/sample: min (median) of {ROUNDS} interleaved rounds of {REPS}x{SAMPLES} samples");
    println!(
        "{:<12} {:>6} {:>16} {:>16} {:>7} {:>16} {:>7}",
        "lobe", "lights", "naive", "shade", "ratio", "naive+N", "ratio"
    );
    // Every channel of the result is summed, in both: the naive function is inlined here,
    // and reading one channel would let the compiler drop the other two from it alone.
    for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
        let m = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::new(0.7, 0.2, 0.2))
            .specular(Rgb::splat(0.5))
            .shininess(SHININESS)
            .build()
            .unwrap()
            .with_lobe(lobe);
        for count in 1usize..=4 {
            let raw: Vec<(Vec3, Vec3)> =
                units(6, count).into_iter().zip(units(7, count)).map(|(d, c)| (d * 8.0, c.abs())).collect();
            let lights: Vec<Light> = raw.iter().map(|&(p, c)| Light::point(p, c.into())).collect();
            let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Local(eye));
            let time = |f: &dyn Fn() -> f32| {
                let t = Instant::now();
                for _ in 0..REPS {
                    black_box(f());
                }
                t.elapsed().as_secs_f64() * 1e9 / (REPS * SAMPLES) as f64
            };
            let naive = || {
                ns.iter()
                    .zip(&ps)
                    .map(|(&n, &p)| naive_shade(Vec3::splat(0.2), &raw, eye, &m, p, black_box(n)).element_sum())
                    .sum()
            };
            let shade = || ns.iter().zip(&ps).map(|(&n, &p)| channels(scene.shade(&m, p, black_box(n)))).sum();
            let naive_n = || {
                ns.iter()
                    .zip(&ps)
                    .map(|(&n, &p)| {
                        naive_shade(Vec3::splat(0.2), &raw, eye, &m, p, black_box(n).normalize()).element_sum()
                    })
                    .sum()
            };
            let mut t = [Vec::new(), Vec::new(), Vec::new()];
            for _ in 0..ROUNDS {
                t[0].push(time(&naive));
                t[1].push(time(&shade));
                t[2].push(time(&naive_n));
            }
            let stats = |v: &mut Vec<f64>| {
                v.sort_by(f64::total_cmp);
                (v[0], v[v.len() / 2])
            };
            let [(a, am), (b, bm), (c, cm)] = t.each_mut().map(stats);
            let name = if lobe == Lobe::Phong { "phong" } else { "blinn_phong" };
            let cell = |min: f64, med: f64| format!("{min:.2} ({med:.2})");
            println!(
                "{name:<12} {count:>6} {:>16} {:>16} {:>7.3} {:>16} {:>7.3}",
                cell(a, am),
                cell(b, bm),
                b / a,
                cell(c, cm),
                b / c
            );
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = terms, shade
}
fn main() {
    ratios();
    if std::env::args().any(|a| a == "--ratios-only") {
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
