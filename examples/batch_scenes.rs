//! Batch timings per scene type, every loop, interleaved rounds: the uniform scene (one
//! sun, infinite viewer), the "local" scene (one point light at (1, 2, 3) with attenuation
//! (1, 0.1, 0.01), eye at (0, 0, 4), positions on z = 0 in [−1, 1]²), 4 point lights + 1 spot
//! with the local eye; n = 50 (integer kernels) and n = 37.5 (poly-fast); with and without
//! per-sample diffuse albedo. 4096-sample tile, Blinn-Phong, unnormalised normals.
//!
//! `cargo run --release --example batch_scenes` prints median ns/sample per case and the
//! ratios the issues set targets for (each ratio the median of per-round ratios).

#[path = "../benches/common/scenario.rs"]
mod scenario;

use glam::Vec3;
use phong::batch::{Loop, Samples, Soa3, SoaRgb, SoaRgbMut, shade_on};
use phong::power::{Kernel, PolyFast, Precision};
use phong::{Light, Lighting, Rgb, Viewer};
use std::hint::black_box;
use std::time::Instant;

const TILE: usize = scenario::TILE;
const ROUNDS: usize = 15;
const REPS: usize = 20;

struct Case {
    name: String,
    lights: Vec<Light>,
    viewer: Viewer,
    kernel: Kernel,
    shininess: f32,
    which: Loop,
    albedo: bool,
}

fn point(at: Vec3) -> Light {
    Light::point(at, Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let n = scenario::normals(TILE);
    let mut pos = [vec![], vec![], vec![]];
    for i in 0..TILE {
        pos[0].push((i % 64) as f32 / 63.0 * 2.0 - 1.0);
        pos[1].push((i / 64) as f32 / 63.0 * 2.0 - 1.0);
        pos[2].push(0.0);
    }
    let alb = [vec![0.5f32; TILE], vec![0.7; TILE], vec![0.9; TILE]];
    let eye = Viewer::Local(Vec3::new(0.0, 0.0, 4.0));
    let mut five: Vec<Light> = (0..4).map(|i| point(Vec3::new(1.0 - i as f32, 2.0, 3.0))).collect();
    five.push(point(Vec3::new(0.0, 0.0, 3.0)).with_spot(Vec3::NEG_Z, 0.6, 8.0).unwrap());
    let scenes = [
        ("uniform", scenario::lights(1), scenario::VIEWER),
        ("local", vec![point(Vec3::new(1.0, 2.0, 3.0))], eye),
        ("4 points + spot", five, eye),
    ];
    let mut cases = Vec::new();
    for (scene, lights, viewer) in &scenes {
        for (kname, shininess, kernel) in [
            ("Srgb8", 50.0, Precision::Srgb8.kernel(50.0)),
            ("F32Reference", 50.0, Precision::F32Reference.kernel(50.0)),
            ("poly-fast n=37.5", 37.5, Kernel::PolyFast(PolyFast::new(37.5))),
        ] {
            for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
                for albedo in [false, true] {
                    cases.push(Case {
                        name: format!("{scene} | {kname} | {which:?}{}", if albedo { " | albedo" } else { "" }),
                        lights: lights.clone(),
                        viewer: *viewer,
                        kernel,
                        shininess,
                        which,
                        albedo,
                    });
                }
            }
        }
    }
    // `BATCH_SCENES_ONLY=<text>` keeps the cases whose name contains it (for `perf record`);
    // the ratios are then skipped.
    let only = std::env::var("BATCH_SCENES_ONLY").ok();
    // `BATCH_SCENES_ROUNDS=<n>` runs more rounds (a profile needs seconds, not milliseconds).
    let rounds = std::env::var("BATCH_SCENES_ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(ROUNDS);
    if let Some(o) = &only {
        // A trailing `$` asks for the whole name.
        cases.retain(|c| o.strip_suffix('$').map_or(c.name.contains(o.as_str()), |w| c.name == w));
    }
    let mut out = [vec![0.0f32; TILE], vec![0.0; TILE], vec![0.0; TILE]];
    let mut t = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (c, ts) in cases.iter().zip(&mut t) {
            let scene = Lighting::new(scenario::AMBIENT, &c.lights, c.viewer);
            let m = scenario::material(c.shininess);
            let start = Instant::now();
            for _ in 0..REPS {
                let [r, g, b] = &mut out;
                let mut s = Samples::new(Soa3 { x: &n[0], y: &n[1], z: &n[2] }).with_positions(Soa3 {
                    x: &pos[0],
                    y: &pos[1],
                    z: &pos[2],
                });
                if c.albedo {
                    s = s.with_diffuse(SoaRgb { r: &alb[0], g: &alb[1], b: &alb[2] });
                }
                let o = SoaRgbMut { r, g, b };
                // The concrete kernel (as `shade_kernel` does), so its shape is inlined.
                match &c.kernel {
                    Kernel::Integer(k) => shade_on(c.which, &scene, &m, k, black_box(s), o),
                    Kernel::IntegerWide(k) => shade_on(c.which, &scene, &m, k, black_box(s), o),
                    Kernel::PolyFast(k) => shade_on(c.which, &scene, &m, k, black_box(s), o),
                    k => shade_on(c.which, &scene, &m, k, black_box(s), o),
                }
                .unwrap();
                black_box(&out);
            }
            ts.push(start.elapsed().as_secs_f64() / (REPS * TILE) as f64 * 1e9);
        }
    }
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("model name")).map(|l| l.split(':').nth(1).unwrap_or("").trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".to_owned());
    println!("{cpu}, {rounds} interleaved rounds of {REPS} × {TILE} samples\n");
    println!("| case | ns/sample (median) | min | max |\n|---|---:|---:|---:|");
    for (c, ts) in cases.iter().zip(&t) {
        let mut v = ts.clone();
        let (lo, hi) = (v.iter().copied().fold(f64::MAX, f64::min), v.iter().copied().fold(0.0, f64::max));
        println!("| {} | {:.3} | {lo:.3} | {hi:.3} |", c.name, median(&mut v));
    }
    if only.is_some() {
        return;
    }
    let idx = |name: &str| cases.iter().position(|c| c.name == name).unwrap();
    let ratio = |a: &str, b: &str| {
        let (a, b) = (idx(a), idx(b));
        let mut r: Vec<f64> = t[a].iter().zip(&t[b]).map(|(x, y)| x / y).collect();
        median(&mut r)
    };
    println!("\n| ratio | median of per-round ratios |\n|---|---:|");
    for which in ["Auto", "Avx2", "Portable"] {
        for scene in ["uniform", "local"] {
            println!(
                "| {scene}, {which}: poly-fast n = 37.5 / Srgb8 n = 50 | {:.2} |",
                ratio(&format!("{scene} | poly-fast n=37.5 | {which}"), &format!("{scene} | Srgb8 | {which}"))
            );
            println!(
                "| {scene}, {which}: Srgb8 with albedo / without | {:.2} |",
                ratio(&format!("{scene} | Srgb8 | {which} | albedo"), &format!("{scene} | Srgb8 | {which}"))
            );
        }
        let five = ratio(&format!("4 points + spot | Srgb8 | {which}"), &format!("local | Srgb8 | {which}"));
        println!(
            "| {which}: 4 points + spot / 1 point (Srgb8) | {five:.2} (each extra light ≈ {:.2}× the first) |",
            (five - 1.0) / 4.0
        );
    }
}
