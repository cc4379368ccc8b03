//! Each reflection term, and `Lighting::shade` in a renderer's per-pixel loop next to a
//! naive, hand-written glam version of the same formula (no clamps beyond the formula's own
//! `max`, no NaN or overflow handling, no scaled normalisation): the cost of the crate's
//! guarantees, which should be close to nothing (issue 11's target: `shade` within 1.1×
//! naive with 1–4 lights).
//!
//! Run: `cargo bench --bench terms`. Before the criterion groups, an interleaved table
//! prints `shade` / naive ratios measured in one run (rounds alternate the variants, the
//! minimum and median per variant are kept): `cargo bench --bench terms -- --ratios-only`
//! prints the table alone, and `TERMS_ONLY=points/phong/1` (a prefix of `scene/lobe/lights`)
//! its rows of that prefix alone.
//!
//! **The loop is a renderer's.** Every variant runs the same [`pixels`] loop: read `N` and
//! `P` from their buffers, shade, store the colour in an output buffer, as a deferred
//! shader or a rasteriser's span does, and as `examples/tradeoff.rs`'s scalar rows do. The
//! buffers pass through `black_box` once per pass, not per sample: an earlier version of
//! this bench put each normal through `black_box`, which stored it as 8 + 4 bytes and
//! reloaded it as 4 + 8 (a store-forwarding stall at the head of every sample's chain, in
//! both columns), and summed the channels instead of storing them. That added the same
//! stall to `shade` and to the naive formula, pulling the ratio toward 1, and it let
//! `shade` be inlined where the tradeoff loop called it out of line (issue 11: 1.02–1.14×
//! here against 1.5× slower there, same build). `shade` is now `#[inline(always)]`.
//!
//! **Scenes.** `points`: 1–4 unattenuated point lights and a local eye (both lobes);
//! `tile` and `local`: the tradeoff example's two scenes (one directional light and an
//! infinite eye; one point light attenuated by `(1, 0.1, 0.01)` and a local eye), on its
//! tile of normals. The naive formula reads its lights from a slice, as `shade` does, with
//! the attenuation only where the scene has one.
//!
//! **Which baseline is "the same formula".** `shade` normalises the normal (its contract
//! takes a normal of any length); the `naive` column uses the (unit) normal as given, the
//! `naive+N` column normalises it with glam's `normalize`, as the issue's own naive loops
//! do (`benches/common/scenario.rs`, the C peer): `naive+N` is the same formula, and the
//! target is read against it. `naive` is the lower bound beside it.

#[path = "common/scenario.rs"]
mod scenario;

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

/// A light as the naive formula reads it.
#[derive(Clone, Copy)]
enum NaiveLight {
    /// Unit direction toward the light, colour.
    Directional(Vec3, Vec3),
    /// Position, colour: no attenuation.
    Point(Vec3, Vec3),
    /// Position, colour, `(kc, kl, kq)`.
    Attenuated(Vec3, Vec3, [f32; 3]),
}

/// The naive formula's eye.
#[derive(Clone, Copy)]
enum NaiveEye {
    Infinite(Vec3),
    Local(Vec3),
}

/// A naive `shade`: the same formula written out directly with glam vectors as colours.
#[inline(always)]
fn naive_shade(ambient: Vec3, lights: &[NaiveLight], eye: NaiveEye, m: &Material, p: Vec3, n: Vec3) -> Vec3 {
    let (ka, kd, ks): (Vec3, Vec3, Vec3) = (m.ambient().into(), m.diffuse().into(), m.specular().into());
    let v = match eye {
        NaiveEye::Infinite(d) => d,
        NaiveEye::Local(e) => (e - p).normalize(),
    };
    let mut c = ambient * ka;
    for light in lights {
        let (l, color, f) = match *light {
            NaiveLight::Directional(l, color) => (l, color, None),
            NaiveLight::Point(at, color) => ((at - p).normalize(), color, None),
            NaiveLight::Attenuated(at, color, [kc, kl, kq]) => {
                let d = at - p;
                let dist = d.length();
                (d / dist, color, Some(1.0 / (kc + kl * dist + kq * dist * dist)))
            }
        };
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            continue;
        }
        let spec = match m.lobe() {
            Lobe::BlinnPhong => n.dot((l + v).normalize()).max(0.0).powf(m.shininess()),
            Lobe::Phong => (-l).reflect(n).dot(v).max(0.0).powf(m.shininess()),
        };
        let term = color * (kd * n_dot_l + ks * spec);
        c += match f {
            Some(f) => term * f,
            None => term,
        };
    }
    c
}

/// A renderer's per-pixel loop: read the normal and position of each sample, shade it,
/// store the colour. The buffers go through `black_box` once per pass (not per sample), so
/// nothing is folded across passes and every sample is loaded and stored as a renderer's is.
#[inline(always)]
fn pixels<C: Copy>(ns: &[Vec3], ps: &[Vec3], out: &mut [C], shade: impl Fn(Vec3, Vec3) -> C) {
    let (ns, ps) = black_box((ns, ps));
    for ((o, &n), &p) in out.iter_mut().zip(ns).zip(ps) {
        *o = shade(p, n);
    }
    black_box(out);
}

/// One scene of the table: the crate's lights and viewer, the naive formula's, the samples.
struct Scene {
    name: &'static str,
    ambient: Rgb,
    lights: Vec<Light>,
    viewer: Viewer,
    naive_lights: Vec<NaiveLight>,
    naive_eye: NaiveEye,
    material: Material,
    ns: Vec<Vec3>,
    ps: Vec<Vec3>,
}

impl Scene {
    /// `count` unattenuated point lights around the samples, an eye at (0, 0, 10), random
    /// unit normals and positions in a ball of radius 0.5.
    fn points(count: usize, lobe: Lobe) -> Scene {
        let raw: Vec<(Vec3, Vec3)> =
            units(6, count).into_iter().zip(units(7, count)).map(|(d, c)| (d * 8.0, c.abs())).collect();
        let eye = Vec3::new(0.0, 0.0, 10.0);
        Scene {
            name: "points",
            ambient: Rgb::splat(0.2),
            lights: raw.iter().map(|&(p, c)| Light::point(p, c.into())).collect(),
            viewer: Viewer::Local(eye),
            naive_lights: raw.iter().map(|&(p, c)| NaiveLight::Point(p, c)).collect(),
            naive_eye: NaiveEye::Local(eye),
            material: Material::builder()
                .ambient(Rgb::splat(0.1))
                .diffuse(Rgb::new(0.7, 0.2, 0.2))
                .specular(Rgb::splat(0.5))
                .shininess(SHININESS)
                .build()
                .unwrap()
                .with_lobe(lobe),
            ns: units(4, SAMPLES),
            ps: units(5, SAMPLES).into_iter().map(|u| u * 0.5).collect(),
        }
    }

    /// The tradeoff example's tile scene: one directional light toward (1, 1, 1), an
    /// infinite eye on +z, its 4096 normals (normalised, as its scalar loop passes them).
    fn tile() -> Scene {
        let to_light = Vec3::ONE.normalize();
        let [x, y, z] = scenario::normals(scenario::TILE);
        let ns = (0..scenario::TILE).map(|i| Vec3::new(x[i], y[i], z[i]).normalize()).collect();
        Scene {
            name: "tile",
            ambient: scenario::AMBIENT,
            lights: scenario::lights(1),
            viewer: scenario::VIEWER,
            naive_lights: vec![NaiveLight::Directional(to_light, Vec3::ONE)],
            naive_eye: NaiveEye::Infinite(Vec3::Z),
            material: scenario::material(SHININESS),
            ns,
            ps: vec![Vec3::ZERO; scenario::TILE],
        }
    }

    /// The tradeoff example's local scene: one point light at (1, 2, 3) attenuated by
    /// (1, 0.1, 0.01), an eye at (0, 0, 4), positions on z = 0, the tile's normals.
    fn local() -> Scene {
        let [x, y, z] = scenario::normals(scenario::TILE);
        let [px, py, pz] = scenario::positions(scenario::TILE);
        Scene {
            name: "local",
            ambient: scenario::AMBIENT,
            lights: scenario::local_lights(),
            viewer: scenario::LOCAL_VIEWER,
            naive_lights: vec![NaiveLight::Attenuated(scenario::LOCAL_LIGHT, Vec3::ONE, scenario::LOCAL_ATTENUATION)],
            naive_eye: NaiveEye::Local(scenario::LOCAL_EYE),
            material: scenario::material(SHININESS),
            ns: (0..scenario::TILE).map(|i| Vec3::new(x[i], y[i], z[i]).normalize()).collect(),
            ps: (0..scenario::TILE).map(|i| Vec3::new(px[i], py[i], pz[i])).collect(),
        }
    }

    fn lobe_name(&self) -> &'static str {
        if self.material.lobe() == Lobe::Phong { "phong" } else { "blinn_phong" }
    }

    /// The three variants, each one pass over the samples into `out`.
    fn naive(&self, out: &mut [Vec3]) {
        let a = Vec3::from(self.ambient);
        pixels(&self.ns, &self.ps, out, |p, n| {
            naive_shade(a, &self.naive_lights, self.naive_eye, &self.material, p, n)
        });
    }

    fn naive_n(&self, out: &mut [Vec3]) {
        let a = Vec3::from(self.ambient);
        pixels(&self.ns, &self.ps, out, |p, n| {
            naive_shade(a, &self.naive_lights, self.naive_eye, &self.material, p, n.normalize())
        });
    }

    fn shade(&self, scene: &Lighting<'_>, out: &mut [Rgb]) {
        pixels(&self.ns, &self.ps, out, |p, n| scene.shade(&self.material, p, n));
    }

    /// The naive formula is the scene `shade` computes (up to rounding), so a wrong
    /// baseline cannot make the table.
    fn check(&self) {
        let scene = Lighting::new(self.ambient, &self.lights, self.viewer);
        let (mut a, mut b) = (vec![Rgb::BLACK; self.ns.len()], vec![Vec3::ZERO; self.ns.len()]);
        self.shade(&scene, &mut a);
        self.naive_n(&mut b);
        for (x, y) in a.iter().zip(&b) {
            let d = (Vec3::from(*x) - *y).abs().max_element();
            assert!(d < 1e-4, "{}: shade {x:?}, naive {y:?}", self.name);
        }
    }
}

fn shade(c: &mut Criterion) {
    let mut g = c.benchmark_group("shade");
    for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
        for count in [1usize, 2, 3, 4, 16] {
            let s = Scene::points(count, lobe);
            let scene = Lighting::new(s.ambient, &s.lights, s.viewer);
            g.throughput(Throughput::Elements(s.ns.len() as u64));
            let (mut rgb, mut vec) = (vec![Rgb::BLACK; s.ns.len()], vec![Vec3::ZERO; s.ns.len()]);
            let lobe_name = s.lobe_name();
            g.bench_with_input(BenchmarkId::new(format!("{lobe_name}/phong"), count), &count, |b, _| {
                b.iter(|| s.shade(&scene, &mut rgb))
            });
            g.bench_with_input(BenchmarkId::new(format!("{lobe_name}/naive+N"), count), &count, |b, _| {
                b.iter(|| s.naive_n(&mut vec))
            });
        }
    }
    g.finish();
}

/// The interleaved ratio table: per scene, lobe and light count, the naive formula, the
/// naive formula with the normal normalised (the same work as `shade`'s contract) and
/// `shade`, timed in alternating rounds of about 0.1 ms each (short enough that most rounds
/// run undisturbed on a loaded machine); the minimum over rounds in ns per sample (the
/// least disturbed round, the usual estimator under contention), the median beside it, and
/// the ratios of the minima: `shade` to naive+N and `shade` to naive.
fn ratios() {
    const ROUNDS: usize = 301;
    let mut scenes = Vec::new();
    for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
        scenes.extend((1..=4).map(|count| Scene::points(count, lobe)));
    }
    scenes.push(Scene::tile());
    scenes.push(Scene::local());
    println!("shade vs naive in a per-pixel loop, ns/sample: min (median) of {ROUNDS} interleaved rounds");
    println!(
        "{:<7} {:<12} {:>6} {:>16} {:>16} {:>16} {:>8} {:>8}",
        "scene", "lobe", "lights", "naive", "naive+N", "shade", "/naive+N", "/naive"
    );
    // `TERMS_ONLY=points/phong/1` (a prefix of `scene/lobe/lights`) times those rows alone,
    // e.g. to profile one of them.
    let only = std::env::var("TERMS_ONLY").unwrap_or_default();
    for s in scenes.iter().filter(|s| format!("{}/{}/{}", s.name, s.lobe_name(), s.lights.len()).starts_with(&only)) {
        s.check();
        let scene = Lighting::new(s.ambient, &s.lights, s.viewer);
        let len = s.ns.len();
        // About 0.1 ms per round: 2 passes of 1024 samples, 1 of the 4096-sample tile.
        let reps = (2048 / len).max(1);
        let (mut rgb, mut vec) = (vec![Rgb::BLACK; len], vec![Vec3::ZERO; len]);
        let mut time = |f: &mut dyn FnMut(&mut [Rgb], &mut [Vec3])| {
            let t = Instant::now();
            for _ in 0..reps {
                f(&mut rgb, &mut vec);
            }
            t.elapsed().as_secs_f64() * 1e9 / (reps * len) as f64
        };
        let mut t = [Vec::new(), Vec::new(), Vec::new()];
        for _ in 0..ROUNDS {
            t[0].push(time(&mut |_, v| s.naive(v)));
            t[1].push(time(&mut |_, v| s.naive_n(v)));
            t[2].push(time(&mut |r, _| s.shade(&scene, r)));
        }
        let stats = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            (v[0], v[v.len() / 2])
        };
        let [(a, am), (b, bm), (c, cm)] = t.each_mut().map(stats);
        let cell = |min: f64, med: f64| format!("{min:.2} ({med:.2})");
        println!(
            "{:<7} {:<12} {:>6} {:>16} {:>16} {:>16} {:>8.3} {:>8.3}",
            s.name,
            s.lobe_name(),
            s.lights.len(),
            cell(a, am),
            cell(b, bm),
            cell(c, cm),
            c / b,
            c / a
        );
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
