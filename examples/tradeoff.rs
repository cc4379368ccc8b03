//! Speed against accuracy, measured on this machine: the power kernels' chart, the shading
//! schemes' chart and the batch ratio table.
//!
//! `cargo run --release --example tradeoff` writes
//! - `docs/img/tradeoff-kernels.svg` and `.csv`: worst relative error (log) against
//!   nanoseconds per sample, one point per kernel and exponent;
//! - `docs/img/tradeoff-shading.svg` and `.csv`: maximum per-pixel error (what the
//!   chooser bounds; the CSV also has the mean) against cost per pixel
//!   for flat, Gouraud and Phong shading and the chooser (`phong::shading`), on a sphere at
//!   five tessellations;
//! - `docs/img/batch-default-tile.csv` and `batch-default-stream.csv` (`batch-native-*` when
//!   built with `-C target-cpu=native`): the batch path next to the naive Rust loop, the C
//!   peer and the memory floor, as medians of ratios measured side by side in one run;
//! - `docs/img/batch-default-local.csv`: the same for the local scene (one attenuated point
//!   light at (1, 2, 3), eye at (0, 0, 4), positions on z = 0), against its own naive Rust
//!   loop and C peer (`benches/c/peer.c local`); each of its 31 interleaved rounds keeps the
//!   best of 4 windows of 50 passes per candidate, which a loaded machine needs;
//! - `docs/img/tradeoff-batch.svg`: both batch tables as bars of the speed-up over the C peer.
//!
//! Options: `--quick` (fewer rounds and a sparser accuracy sweep), `--batch-only`,
//! `--shading-only`, `--no-stream` (skip the 64 M-sample streaming run), `--no-local` (skip
//! the local scene), `--redraw` (no measuring: redraw the charts from the committed CSVs).
//! Progress goes to stderr.

#[path = "../benches/common/scenario.rs"]
mod scenario;

// plotters' text layout (ab_glyph, enabled for the gallery's labels) needs a registered
// font for the SVG captions: the examples share the gallery's font loader.
#[allow(dead_code, reason = "only the font registration is used here")]
#[path = "common/text.rs"]
mod text;

#[path = "common/charts.rs"]
mod charts;

use phong::batch::{Loop, Samples, Soa3, SoaRgbMut};
use phong::power::{Kernel, PowerKernel, Precision, pow_slice};
use phong::shading::{Scheme, Triangle};
use phong::{Lighting, Rgb};
use scenario::{AMBIENT, Peer, TILE, VIEWER};
use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

const EXPONENTS: [f32; 8] = [0.5, 1.0, 5.0, 10.0, 50.0, 128.0, 500.0, 1000.0];
const FLOOR: f64 = 1.0 / 16384.0;

struct Opts {
    quick: bool,
    batch_only: bool,
    stream: bool,
    local: bool,
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("model name")).map(|l| l.split(':').nth(1).unwrap_or("").trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    #[cfg(target_arch = "x86_64")]
    let simd = if std::arch::is_x86_feature_detected!("avx512f") {
        "AVX-512"
    } else if std::arch::is_x86_feature_detected!("avx2") {
        "AVX2"
    } else {
        "SSE2"
    };
    #[cfg(not(target_arch = "x86_64"))]
    let simd = "";
    format!("{cpu}, {simd}, {cores} cores ({})", build())
}

fn build() -> &'static str {
    if cfg!(target_feature = "avx512f") { "target-cpu=native" } else { "default build" }
}

fn rustc() -> String {
    std::process::Command::new("rustc")
        .arg("-V")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map_or_else(|| "rustc".into(), |s| s.trim().to_owned())
}

/// Every f32 in [1 − 2⁻¹¹, 1], a uniform sweep of [0, 1] and a geometric one to 2⁻⁴⁰.
fn sweep(quick: bool) -> Vec<f32> {
    let mut xs = Vec::new();
    let lo = (1.0_f32 - 1.0 / 2048.0).to_bits();
    xs.extend((lo..=1.0_f32.to_bits()).map(f32::from_bits));
    let m = if quick { 1 << 18 } else { 1 << 22 };
    xs.extend((0..=m).map(|i| i as f32 / m as f32));
    xs.extend((0..=40 * 256).map(|k| (-(k as f32) / 256.0).exp2()));
    xs
}

fn ulp(r: f64) -> f64 {
    let r = r.max(f64::from(f32::MIN_POSITIVE));
    2f64.powi(r.log2().floor() as i32 - 23)
}

#[derive(Clone, Copy, Default)]
struct Worst {
    rel: f64,
    rel_at: f32,
    ulps: f64,
    ulps_at: f32,
}

fn accuracy(k: &Kernel, xs: &[f32], reference: &[f64]) -> Worst {
    let mut got = xs.to_vec();
    pow_slice(k, &mut got);
    let mut w = Worst::default();
    for ((&x, &g), &r) in xs.iter().zip(&got).zip(reference) {
        let d = (f64::from(g) - r).abs();
        let rel = d / r.max(FLOOR);
        let u = d / ulp(r);
        if rel > w.rel {
            (w.rel, w.rel_at) = (rel, x);
        }
        if u > w.ulps {
            (w.ulps, w.ulps_at) = (u, x);
        }
    }
    w
}

/// Runs every candidate once per round, interleaved; returns per-candidate ns/sample per round.
fn rounds(
    names: &[String],
    runs: &mut [Box<dyn FnMut() -> Duration + '_>],
    samples: usize,
    n_rounds: usize,
) -> Vec<Vec<f64>> {
    let mut t = vec![Vec::new(); runs.len()];
    for r in 0..n_rounds {
        for (i, run) in runs.iter_mut().enumerate() {
            let d = run();
            t[i].push(d.as_secs_f64() * 1e9 / samples as f64);
        }
        eprint!("\r  round {}/{n_rounds}", r + 1);
    }
    eprintln!();
    let _ = names;
    t
}

fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Times `reps` calls of `f` over `samples` samples.
fn timed(reps: u32, mut f: impl FnMut()) -> Duration {
    let t = Instant::now();
    for _ in 0..reps {
        f();
    }
    t.elapsed()
}

fn kernels_chart(opts: &Opts) -> std::io::Result<()> {
    eprintln!("accuracy sweep and kernel timing ({})...", if opts.quick { "quick" } else { "full" });
    let xs = sweep(opts.quick);
    // Bases for timing: the tile's N·H values (what the batch feeds the kernel).
    let n = scenario::normals(TILE);
    let h = (glam::Vec3::ONE.normalize() + glam::Vec3::Z).normalize();
    let bases: Vec<f32> =
        (0..TILE).map(|i| glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize().dot(h).clamp(0.0, 1.0)).collect();
    let mut csv = String::from("kernel,n,ns_per_sample,worst_relative,relative_at_x,worst_ulps,ulps_at_x\n");
    let mut points: Vec<(String, f32, f64, f64)> = Vec::new();
    let n_rounds = if opts.quick { 5 } else { 15 };
    for &e in &EXPONENTS {
        let reference: Vec<f64> = xs.iter().map(|&x| f64::from(x).powf(f64::from(e))).collect();
        let ks: Vec<Kernel> = Kernel::every(e).collect();
        let names: Vec<String> = ks.iter().map(|k| k.name().to_owned()).collect();
        let mut bufs: Vec<Vec<f32>> = ks.iter().map(|_| bases.clone()).collect();
        let mut runs: Vec<Box<dyn FnMut() -> Duration + '_>> = Vec::new();
        for (k, buf) in ks.iter().zip(bufs.iter_mut()) {
            let reps = if matches!(k, Kernel::Exact(_)) { 20 } else { 200 };
            let src = &bases;
            runs.push(Box::new(move || {
                let d = timed(reps, || {
                    buf.copy_from_slice(src);
                    pow_slice(k, black_box(buf));
                });
                d / reps
            }));
        }
        eprintln!(" n = {e}:");
        let t = rounds(&names, &mut runs, TILE, n_rounds);
        drop(runs);
        for (i, k) in ks.iter().enumerate() {
            let w = accuracy(k, &xs, &reference);
            let ns = median(&t[i]);
            writeln!(csv, "{},{e},{ns:.4},{:.4e},{:.9},{:.4e},{:.9e}", k.name(), w.rel, w.rel_at, w.ulps, w.ulps_at)
                .unwrap();
            println!(
                "{:>18} n = {e:>6}: {ns:7.3} ns/sample, worst rel {:.3e} at x = {:.8}, {:.3e} ulp at x = {:.8e}",
                k.name(),
                w.rel,
                w.rel_at,
                w.ulps,
                w.ulps_at
            );
            points.push((k.name().to_owned(), e, ns, w.rel));
        }
    }
    std::fs::create_dir_all("docs/img")?;
    std::fs::write("docs/img/tradeoff-kernels.csv", &csv)?;
    draw_kernels(&points).map_err(|e| std::io::Error::other(e.to_string()))?;
    eprintln!("wrote docs/img/tradeoff-kernels.svg and .csv");
    Ok(())
}

fn draw_kernels(points: &[(String, f32, f64, f64)]) -> Result<(), Box<dyn std::error::Error>> {
    let tolerances: Vec<(String, f64)> = [Precision::Srgb8, Precision::Hdr10, Precision::F16]
        .iter()
        .map(|p| (format!("{p:?}"), f64::from(p.tolerance())))
        .collect();
    let title = format!("Specular power kernels: error against time — {}", machine());
    charts::kernels("docs/img/tradeoff-kernels.svg", &title, points, &tolerances)
}

fn batch_table(opts: &Opts) -> std::io::Result<()> {
    let shininess = 50.0;
    let n = scenario::normals(TILE);
    let mut out = [vec![0.0; TILE], vec![0.0; TILE], vec![0.0; TILE]];
    let m = scenario::material(shininess);
    let one = scenario::lights(1);
    let reps = 400;
    let mut peer = Peer::start(TILE, shininess);
    let tiers: Vec<(String, Kernel)> = Precision::ALL
        .iter()
        .map(|p| (format!("batch {p:?} ({})", p.kernel(shininess).name()), p.kernel(shininess)))
        .collect();
    let extra: Vec<(String, Kernel)> = Kernel::every(shininess)
        .filter(|k| !tiers.iter().any(|t| t.1.name() == k.name()))
        .map(|k| (format!("batch kernel {}", k.name()), k))
        .collect();
    let light_sets: Vec<Vec<phong::Light>> = [2usize, 4, 8, 16].iter().map(|&c| scenario::lights(c)).collect();
    let mut names: Vec<String> = vec!["naive Rust scalar powf".into()];
    if peer.is_some() {
        names.push("C peer (gcc+libmvec)".into());
    }
    names.push("scalar Lighting::shade loop".into());
    let mut runs: Vec<Box<dyn FnMut() -> Duration + '_>> = Vec::new();
    {
        let n = &n;
        let out = std::cell::RefCell::new(&mut out);
        let out = &out;
        runs.push(Box::new(move || {
            timed(reps, || scenario::naive_scalar(black_box(n), &mut out.borrow_mut(), shininess))
        }));
        if let Some(p) = peer.as_mut() {
            runs.push(Box::new(move || p.time(u64::from(reps))));
        }
        let scene1 = Lighting::new(AMBIENT, &one, VIEWER);
        let m = &m;
        runs.push(Box::new(move || {
            timed(reps, || {
                let mut o = out.borrow_mut();
                for i in 0..TILE {
                    let nn = glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
                    let c: Rgb = scene1.shade(m, glam::Vec3::ZERO, nn);
                    (o[0][i], o[1][i], o[2][i]) = (c.r, c.g, c.b);
                }
                black_box(&o);
            })
        }));
        for (name, k) in tiers.iter().chain(&extra) {
            names.push(name.clone());
            runs.push(batch_run(Loop::Auto, Lighting::new(AMBIENT, &one, VIEWER), *k, m, n, None, false, out, reps));
        }
        // The same tile on the other loops this machine can run: the hand-written AVX2 one
        // and the auto-vectorised one (what CPUs without AVX-512, resp. scenes with point
        // lights or a local viewer, get).
        for p in [Precision::Srgb8, Precision::F32Reference] {
            for (which, what) in [(Loop::Avx2, "AVX2 loop"), (Loop::Portable, "portable loop")] {
                names.push(format!("batch {p:?}, {what}"));
                runs.push(batch_run(
                    which,
                    Lighting::new(AMBIENT, &one, VIEWER),
                    p.kernel(shininess),
                    m,
                    n,
                    None,
                    false,
                    out,
                    reps,
                ));
            }
        }
        for ls in &light_sets {
            names.push(format!("batch Srgb8, {} lights", ls.len()));
            runs.push(batch_run(
                Loop::Auto,
                Lighting::new(AMBIENT, ls, VIEWER),
                Precision::Srgb8.kernel(shininess),
                m,
                n,
                None,
                false,
                out,
                reps,
            ));
        }
        // The same tiers through the kernel's own type (what `shade_at` runs); rows the
        // tables of earlier versions did not have.
        for p in [Precision::Srgb8, Precision::F32Reference] {
            for (which, what) in [(Loop::Auto, ""), (Loop::Avx2, ", AVX2 loop")] {
                names.push(format!("batch {p:?}{what}, concrete kernel type"));
                runs.push(batch_run(
                    which,
                    Lighting::new(AMBIENT, &one, VIEWER),
                    p.kernel(shininess),
                    m,
                    n,
                    None,
                    true,
                    out,
                    reps,
                ));
            }
        }
        eprintln!("batch table: 4096-sample tile, 1 directional light, infinite viewer, Blinn-Phong, n = 50...");
        let t = rounds(&names, &mut runs, TILE * reps as usize, if opts.quick { 7 } else { 21 });
        drop(runs);
        report(&names, &t, peer.is_some(), "tile")?;
    }
    drop(peer);
    if opts.local {
        local_table(opts)?;
    }
    draw_batch().map_err(|e| std::io::Error::other(e.to_string()))?;
    if opts.stream {
        stream_table(opts)?;
    }
    Ok(())
}

/// The local scene (issue 11's): one attenuated point light, a local eye, positions on the
/// z = 0 plane; the naive Rust loop and the C peer normalise N, L, V and H per sample.
fn local_table(opts: &Opts) -> std::io::Result<()> {
    let shininess = 50.0;
    let n = scenario::normals(TILE);
    let p = scenario::positions(TILE);
    let mut out = [vec![0.0; TILE], vec![0.0; TILE], vec![0.0; TILE]];
    let m = scenario::material(shininess);
    let lights = scenario::local_lights();
    let scene = || Lighting::new(AMBIENT, &lights, scenario::LOCAL_VIEWER);
    check_naive_local(&scene(), &m, &n, &p);
    const BEST: usize = 4;
    let reps = 50;
    let mut peer = Peer::start_scene(TILE, shininess, "local");
    if let Some(peer) = peer.as_mut() {
        check_peer(&scene(), &m, &n, &p, &peer.outputs(TILE));
    }
    let mut names: Vec<String> = vec!["naive Rust scalar (glam, powf)".into()];
    if peer.is_some() {
        names.push("C peer (gcc+libmvec)".into());
    }
    names.push("scalar Lighting::shade loop".into());
    let mut runs: Vec<Box<dyn FnMut() -> Duration + '_>> = Vec::new();
    {
        let (n, p, m) = (&n, &p, &m);
        let out = std::cell::RefCell::new(&mut out);
        let out = &out;
        runs.push(Box::new(move || {
            timed(reps, || scenario::naive_local(black_box(n), black_box(p), &mut out.borrow_mut(), shininess))
        }));
        if let Some(peer) = peer.as_mut() {
            runs.push(Box::new(move || peer.time(u64::from(reps))));
        }
        let scalar = scene();
        runs.push(Box::new(move || {
            timed(reps, || {
                let mut o = out.borrow_mut();
                for i in 0..TILE {
                    let nn = glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
                    let pp = glam::Vec3::new(p[0][i], p[1][i], p[2][i]);
                    let c: Rgb = scalar.shade(m, pp, nn);
                    (o[0][i], o[1][i], o[2][i]) = (c.r, c.g, c.b);
                }
                black_box(&o);
            })
        }));
        for pr in Precision::ALL {
            names.push(format!("batch {pr:?} ({})", pr.kernel(shininess).name()));
            runs.push(batch_run(Loop::Auto, scene(), pr.kernel(shininess), m, n, Some(p), false, out, reps));
        }
        for pr in [Precision::Srgb8, Precision::F32Reference] {
            for (which, what) in [(Loop::Avx2, "AVX2 loop"), (Loop::Portable, "portable loop")] {
                names.push(format!("batch {pr:?}, {what}"));
                runs.push(batch_run(which, scene(), pr.kernel(shininess), m, n, Some(p), false, out, reps));
            }
        }
        for pr in [Precision::Srgb8, Precision::F32Reference] {
            for (which, what) in [(Loop::Auto, ""), (Loop::Avx2, ", AVX2 loop")] {
                names.push(format!("batch {pr:?}{what}, concrete kernel type"));
                runs.push(batch_run(which, scene(), pr.kernel(shininess), m, n, Some(p), true, out, reps));
            }
        }
        eprintln!(
            "local table: 4096-sample tile, 1 point light (1, 2, 3) att. (1, 0.1, 0.01), eye (0, 0, 4), Blinn-Phong, n = 50..."
        );
        // On a loaded machine a candidate's window is often cut by another process: each
        // round keeps the best of BEST windows of `reps` passes (preemption only adds time),
        // and there are more rounds than the tile table's.
        let mut runs: Vec<Box<dyn FnMut() -> Duration + '_>> = runs
            .into_iter()
            .map(|mut f| -> Box<dyn FnMut() -> Duration + '_> {
                Box::new(move || (0..BEST).map(|_| f()).min().unwrap_or_default())
            })
            .collect();
        let t = rounds(&names, &mut runs, TILE * reps as usize, if opts.quick { 11 } else { 31 });
        drop(runs);
        report(&names, &t, peer.is_some(), "local")?;
    }
    Ok(())
}

/// The naive local loop must be the scene the crate shades: it is compared once with
/// `Lighting::shade` (the same formula; `f32::powf` and the crate's normalisation differ by
/// rounding only), so a wrong baseline cannot make the table.
fn check_naive_local(scene: &Lighting<'_>, m: &phong::Material, n: &[Vec<f32>; 3], p: &[Vec<f32>; 3]) {
    let mut naive = [vec![0.0; TILE], vec![0.0; TILE], vec![0.0; TILE]];
    scenario::naive_local(n, p, &mut naive, m.shininess());
    let mut worst = 0.0f32;
    for i in 0..TILE {
        let nn = glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
        let c = scene.shade(m, glam::Vec3::new(p[0][i], p[1][i], p[2][i]), nn);
        for (a, b) in [c.r, c.g, c.b].into_iter().zip([naive[0][i], naive[1][i], naive[2][i]]) {
            worst = worst.max((a - b).abs());
        }
    }
    assert!(worst < 1e-5, "naive local loop differs from Lighting::shade by {worst}");
    eprintln!("naive local loop matches Lighting::shade within {worst:.1e}");
}

/// The C peer must shade the scene the crate shades: its outputs are compared once with
/// `Lighting::shade` (gcc's `-ffast-math` reciprocal square roots and libmvec's `powf` differ
/// from the crate's by a few ulp of the inputs, raised to the 50th power at most).
fn check_peer(scene: &Lighting<'_>, m: &phong::Material, n: &[Vec<f32>; 3], p: &[Vec<f32>; 3], peer: &[[f32; 3]]) {
    let mut worst = 0.0f32;
    for (i, c_out) in peer.iter().enumerate() {
        let nn = glam::Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
        let c = scene.shade(m, glam::Vec3::new(p[0][i], p[1][i], p[2][i]), nn);
        for (a, b) in [c.r, c.g, c.b].into_iter().zip(*c_out) {
            worst = worst.max((a - b).abs());
        }
    }
    assert!(worst < 1e-4, "the local C peer differs from Lighting::shade by {worst}");
    eprintln!("local C peer matches Lighting::shade within {worst:.1e}");
}

type Out<'a> = std::cell::RefCell<&'a mut [Vec<f32>; 3]>;

/// One timed candidate: `reps` batch calls over the tile (with positions `p` when the scene
/// reads them). Through `shade_on` with the run-time `Kernel`, as in every earlier version of
/// this table (so old and new binaries time the same call), or with `concrete` with the
/// kernel's own type, as `batch::shade_at` and `shade_kernel` call it.
#[allow(clippy::too_many_arguments, reason = "one timed case: its scene, kernel, loop and buffers")]
fn batch_run<'a>(
    which: Loop,
    scene: Lighting<'a>,
    k: Kernel,
    m: &'a phong::Material,
    n: &'a [Vec<f32>; 3],
    p: Option<&'a [Vec<f32>; 3]>,
    concrete: bool,
    out: &'a Out<'a>,
    reps: u32,
) -> Box<dyn FnMut() -> Duration + 'a> {
    Box::new(move || {
        timed(reps, || {
            let mut o = out.borrow_mut();
            let [r, g, b] = &mut **o;
            let mut s = Samples::new(Soa3 { x: &n[0], y: &n[1], z: &n[2] });
            if let Some(p) = p {
                s = s.with_positions(Soa3 { x: &p[0], y: &p[1], z: &p[2] });
            }
            let o3 = SoaRgbMut { r, g, b };
            match (concrete, &k) {
                (true, Kernel::Integer(k)) => phong::batch::shade_on(which, &scene, m, k, s, o3),
                (true, Kernel::IntegerWide(k)) => phong::batch::shade_on(which, &scene, m, k, s, o3),
                _ => phong::batch::shade_on(which, &scene, m, &k, s, o3),
            }
            .unwrap();
            black_box(&o);
        })
    })
}

fn report(names: &[String], t: &[Vec<f64>], have_peer: bool, what: &str) -> std::io::Result<()> {
    let naive = &t[0];
    let peer = if have_peer { Some(&t[1]) } else { None };
    let ratio_med = |a: &[f64], b: &[f64]| median(&a.iter().zip(b).map(|(x, y)| x / y).collect::<Vec<_>>());
    let mut csv = String::from("case,ns_per_sample,speedup_vs_naive_rust,speedup_vs_c_peer\n");
    println!("\n{what}: {} | {} | C peer: {} {}", machine(), rustc(), Peer::compiler(), scenario::PEER_FLAGS.join(" "));
    println!(
        "| case | ns/sample (median) | × naive Rust | × C peer | × C peer, per-round min–max |\n|---|---:|---:|---:|---:|"
    );
    for (i, name) in names.iter().enumerate() {
        let ns = median(&t[i]);
        let vs_naive = ratio_med(naive, &t[i]);
        let vs_peer = peer.map_or(f64::NAN, |p| ratio_med(p, &t[i]));
        let spread = peer.map_or_else(String::new, |p| {
            let r: Vec<f64> = p.iter().zip(&t[i]).map(|(x, y)| x / y).collect();
            let (lo, hi) = (r.iter().copied().fold(f64::INFINITY, f64::min), r.iter().copied().fold(0.0, f64::max));
            format!("{lo:.2}–{hi:.2}")
        });
        println!("| {name} | {ns:.3} | {vs_naive:.2} | {vs_peer:.2} | {spread} |");
        writeln!(csv, "{name},{ns:.4},{vs_naive:.3},{vs_peer:.3}").unwrap();
    }
    let file =
        format!("docs/img/batch-{}-{what}.csv", if cfg!(target_feature = "avx512f") { "native" } else { "default" });
    std::fs::create_dir_all("docs/img")?;
    std::fs::write(&file, csv)?;
    eprintln!("wrote {file}");
    Ok(())
}

fn stream_table(opts: &Opts) -> std::io::Result<()> {
    let count = if opts.quick { 1 << 24 } else { 1 << 26 };
    eprintln!("streaming {count} samples (allocating {} MB)...", (count * 24) >> 20);
    let shininess = 50.0;
    let n = scenario::normals(count);
    let mut out = [vec![0.0; count], vec![0.0; count], vec![0.0; count]];
    let m = scenario::material(shininess);
    let one = scenario::lights(1);
    let scene = Lighting::new(AMBIENT, &one, VIEWER);
    let k = Precision::Srgb8.kernel(shininess);
    let out = std::cell::RefCell::new(&mut out);
    let names = vec!["memory floor (copy 3 → 3 floats)".to_owned(), format!("batch Srgb8 ({})", k.name())];
    let mut runs: Vec<Box<dyn FnMut() -> Duration + '_>> = vec![
        Box::new(|| timed(1, || scenario::stream_floor(black_box(&n), &mut out.borrow_mut()))),
        Box::new(|| {
            timed(1, || {
                let mut o = out.borrow_mut();
                let [r, g, b] = &mut **o;
                phong::batch::shade_kernel(
                    &scene,
                    &m,
                    &k,
                    Soa3 { x: &n[0], y: &n[1], z: &n[2] }.into(),
                    SoaRgbMut { r, g, b },
                )
                .unwrap();
            })
        }),
    ];
    let t = rounds(&names, &mut runs, count, if opts.quick { 3 } else { 7 });
    drop(runs);
    let floor = median(&t[0]);
    let ours = median(&t[1]);
    let ratio = median(&t[1].iter().zip(&t[0]).map(|(a, b)| a / b).collect::<Vec<_>>());
    println!(
        "\nstreaming {count} samples: memory floor {floor:.3} ns/sample, batch {ours:.3} ns/sample, batch / floor = {ratio:.2}"
    );
    let file =
        format!("docs/img/batch-{}-stream.csv", if cfg!(target_feature = "avx512f") { "native" } else { "default" });
    std::fs::write(
        &file,
        format!("case,ns_per_sample\nmemory floor,{floor:.4}\nbatch Srgb8,{ours:.4}\nratio,{ratio:.3}\n"),
    )?;
    Ok(())
}

/// A UV sphere of radius 1 with `k` longitude segments and `k/2` latitude bands: triangles
/// with the true (unit) normals at the vertices.
fn sphere(k: usize) -> Vec<Triangle> {
    let rows = (k / 2).max(2);
    let at = |i: usize, j: usize| {
        let th = std::f32::consts::PI * i as f32 / rows as f32;
        let ph = std::f32::consts::TAU * j as f32 / k as f32;
        glam::Vec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos())
    };
    let mut t = Vec::new();
    for i in 0..rows {
        for j in 0..k {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if i > 0 {
                t.push(Triangle::new([a, b, d], [a, b, d]));
            }
            if i + 1 < rows {
                t.push(Triangle::new([b, c, d], [b, c, d]));
            }
        }
    }
    t
}

/// Per-pixel error against cost per pixel for flat, Gouraud and Phong shading and the
/// chooser (`Scheme::cheapest` with half an 8-bit step), on a sphere at several
/// tessellations. "Pixels" are a barycentric grid on every front-facing triangle; the
/// reference is the model at the true sphere normal there.
fn shading_chart(opts: &Opts) -> std::io::Result<()> {
    eprintln!("shading chart: sphere, flat / Gouraud / Phong shading / chooser...");
    let lights = [phong::Light::directional(glam::Vec3::new(1.0, 1.0, 2.0), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::splat(0.1), &lights, VIEWER);
    let m = phong::Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.7, 0.2, 0.2))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let tol = 0.5 / 255.0;
    let grid = 8;
    let bary: Vec<glam::Vec3> = (0..=grid)
        .flat_map(|i| (0..=grid - i).map(move |j| (i, j)))
        .map(|(i, j)| {
            let (u, v) = (i as f32 / grid as f32, j as f32 / grid as f32);
            glam::Vec3::new(1.0 - u - v, u, v)
        })
        .collect();
    let mut csv = String::from("scheme,segments,triangles,pixels,ns_per_pixel,mean_error,max_error\n");
    let mut points: Vec<(String, usize, f64, f64)> = Vec::new();
    let reps = if opts.quick { 2 } else { 5 };
    for k in [6usize, 12, 24, 48, 96] {
        let tris: Vec<Triangle> = sphere(k).into_iter().filter(|t| t.face_normal().z > 0.0).collect();
        let pixels = tris.len() * bary.len();
        let reference: Vec<Rgb> = tris
            .iter()
            .flat_map(|t| {
                bary.iter().map(|&b| {
                    let p = t.position_at(b);
                    scene.shade(&m, p, p.normalize())
                })
            })
            .collect();
        for name in ["flat", "gouraud", "phong", "chooser"] {
            let mut out = vec![Rgb::BLACK; pixels];
            let mut best = f64::INFINITY;
            for _ in 0..reps {
                let t0 = Instant::now();
                let mut o = 0;
                for t in &tris {
                    let scheme = match name {
                        "flat" => Scheme::Flat,
                        "gouraud" => Scheme::Gouraud,
                        "phong" => Scheme::Phong,
                        _ => Scheme::cheapest(&scene, &m, t, tol),
                    };
                    let sh = scheme.prepare(&scene, &m, t);
                    for &b in &bary {
                        out[o] = sh.at(b);
                        o += 1;
                    }
                }
                black_box(&out);
                best = best.min(t0.elapsed().as_secs_f64() * 1e9 / pixels as f64);
            }
            let errs: Vec<f64> =
                out.iter().zip(&reference).map(|(a, b)| f64::from((*a - *b).abs().max_channel())).collect();
            let mean = errs.iter().sum::<f64>() / errs.len() as f64;
            let max = errs.iter().copied().fold(0.0, f64::max);
            writeln!(csv, "{name},{k},{},{pixels},{best:.3},{mean:.4e},{max:.4e}", tris.len()).unwrap();
            println!("{name:>8} k = {k:>3}: {best:7.2} ns/pixel (min of {reps}), mean error {mean:.3e}, max {max:.3e}");
            points.push((name.to_owned(), k, best, max));
        }
    }
    std::fs::write("docs/img/tradeoff-shading.csv", &csv)?;
    draw_shading(&points).map_err(|e| std::io::Error::other(e.to_string()))?;
    eprintln!("wrote docs/img/tradeoff-shading.svg and .csv");
    Ok(())
}

fn draw_shading(points: &[(String, usize, f64, f64)]) -> Result<(), Box<dyn std::error::Error>> {
    let title = format!("Shading schemes on a sphere: error against time — {}", machine());
    charts::shading("docs/img/tradeoff-shading.svg", &title, points, 0.5 / 255.0)
}

/// The batch chart, `docs/img/tradeoff-batch.svg`, from this build's batch CSVs (the tile,
/// and the local scene when its CSV exists).
fn draw_batch() -> Result<(), Box<dyn std::error::Error>> {
    let build = if cfg!(target_feature = "avx512f") { "native" } else { "default" };
    let mut panels = Vec::new();
    let tile = charts::read_batch(&format!("docs/img/batch-{build}-tile.csv"))?;
    panels.push(("uniform: 1 sun, infinite eye (4096-sample tile, n = 50)".to_owned(), tile, Vec::new()));
    if let Ok(local) = charts::read_batch(&format!("docs/img/batch-{build}-local.csv")) {
        let targets = vec![("F32Reference".to_owned(), 2.0), ("Srgb8".to_owned(), 3.0)];
        panels.push(("local: 1 point light, local eye (same tile)".to_owned(), local, targets));
    }
    let title = format!("Batch path against the C peer (gcc -O3 -ffast-math -march=native, libmvec) — {}", machine());
    charts::batch("docs/img/tradeoff-batch.svg", &title, &panels)?;
    eprintln!("wrote docs/img/tradeoff-batch.svg");
    Ok(())
}

/// `--redraw`: the charts again from the committed CSVs, without measuring.
fn redraw() -> std::io::Result<()> {
    let other = |e: Box<dyn std::error::Error>| std::io::Error::other(e.to_string());
    draw_kernels(&charts::read_kernels("docs/img/tradeoff-kernels.csv")?).map_err(other)?;
    draw_shading(&charts::read_shading("docs/img/tradeoff-shading.csv")?).map_err(other)?;
    draw_batch().map_err(other)?;
    eprintln!("redrew docs/img/tradeoff-kernels.svg, tradeoff-shading.svg and tradeoff-batch.svg from their CSVs");
    Ok(())
}

fn main() -> std::io::Result<()> {
    text::available();
    let args: Vec<String> = std::env::args().collect();
    let opts = Opts {
        quick: args.iter().any(|a| a == "--quick"),
        batch_only: args.iter().any(|a| a == "--batch-only"),
        stream: !args.iter().any(|a| a == "--no-stream"),
        local: !args.iter().any(|a| a == "--no-local"),
    };
    if args.iter().any(|a| a == "--redraw") {
        return redraw();
    }
    eprintln!("machine: {} | {}", machine(), rustc());
    if args.iter().any(|a| a == "--shading-only") {
        return shading_chart(&opts);
    }
    if !opts.batch_only {
        kernels_chart(&opts)?;
        shading_chart(&opts)?;
    }
    batch_table(&opts)
}
