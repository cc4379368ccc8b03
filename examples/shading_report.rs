//! Measures the chooser `Scheme::cheapest` against a dense-sampling oracle and prints the
//! safety and thrift tables of `docs/shading.md`.
//!
//! ```text
//! cargo run --release --example shading_report            # 20 000 random triangles + spheres
//! cargo run --release --example shading_report -- 100000  # more random triangles
//! ```
//!
//! For every triangle: the scheme the chooser picks, and the true largest error of flat
//! and Gouraud shading against Phong shading, max over a barycentric grid of
//! `GRID` subdivisions ((GRID+1)(GRID+2)/2 samples) and over channels. The oracle's
//! cheapest scheme is the cheapest whose sampled error is within the tolerance.
//! - unsafe: the chosen scheme's sampled error exceeds the tolerance;
//! - thrifty failure: the chooser picked a more expensive scheme than the oracle's.

#[allow(dead_code, reason = "the report uses only the icosphere of the shared mesh code")]
#[path = "common/mesh.rs"]
mod mesh;

use glam::Vec3;
use phong::shading::{Flat, Gouraud, PhongShading, Scheme, Triangle};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};

const TOLERANCE: f32 = 0.5 / 255.0;
const GRID: u32 = 48;

/// The sampled largest errors of flat and Gouraud against Phong shading.
fn oracle(lighting: &Lighting<'_>, material: &Material, t: &Triangle) -> (f32, f32) {
    let flat = Flat::new(lighting, material, t);
    let gouraud = Gouraud::new(lighting, material, t);
    let phong = PhongShading::new(lighting, material, t);
    let (mut ef, mut eg) = (0.0_f32, 0.0_f32);
    for i in 0..=GRID {
        for j in 0..=GRID - i {
            let (a, b) = (i as f32 / GRID as f32, j as f32 / GRID as f32);
            let w = Vec3::new(a, b, (1.0 - a - b).max(0.0));
            let truth = phong.at(w);
            ef = ef.max((flat.at(w) - truth).abs().max_channel());
            eg = eg.max((gouraud.at(w) - truth).abs().max_channel());
        }
    }
    (ef, eg)
}

fn oracle_cheapest(ef: f32, eg: f32) -> Scheme {
    if ef <= TOLERANCE {
        Scheme::Flat
    } else if eg <= TOLERANCE {
        Scheme::Gouraud
    } else {
        Scheme::Phong
    }
}

#[derive(Default)]
struct Tally {
    n: usize,
    chosen: [usize; 3],
    oracle: [usize; 3],
    unsafe_count: usize,
    worst_overshoot: f32,
    worst_case: String,
    thrift_fail: usize,
    thrift_by_pair: [[usize; 3]; 3],
}

impl Tally {
    fn add(&mut self, chosen: Scheme, ef: f32, eg: f32, describe: impl FnOnce() -> String) {
        self.n += 1;
        self.chosen[chosen as usize] += 1;
        let best = oracle_cheapest(ef, eg);
        self.oracle[best as usize] += 1;
        let err = match chosen {
            Scheme::Flat => ef,
            Scheme::Gouraud => eg,
            Scheme::Phong => 0.0,
        };
        if err > TOLERANCE {
            self.unsafe_count += 1;
            if err - TOLERANCE > self.worst_overshoot {
                self.worst_overshoot = err - TOLERANCE;
                self.worst_case = describe();
            }
        }
        if chosen > best {
            self.thrift_fail += 1;
        }
        self.thrift_by_pair[best as usize][chosen as usize] += 1;
    }

    fn row(&self, label: &str) -> String {
        let pct = |k: usize| 100.0 * k as f64 / self.n.max(1) as f64;
        format!(
            "| {label} | {} | {:.1} / {:.1} / {:.1} | {:.1} / {:.1} / {:.1} | {} ({:.3}%) | {:.2e} | {} ({:.1}%) |",
            self.n,
            pct(self.chosen[0]),
            pct(self.chosen[1]),
            pct(self.chosen[2]),
            pct(self.oracle[0]),
            pct(self.oracle[1]),
            pct(self.oracle[2]),
            self.unsafe_count,
            pct(self.unsafe_count),
            self.worst_overshoot,
            self.thrift_fail,
            pct(self.thrift_fail),
        )
    }
}

const HEADER: &str = "| set | triangles | chosen F / G / P % | oracle F / G / P % | unsafe | worst overshoot | more expensive than oracle |\n|---|---|---|---|---|---|---|";

fn unit(rng: &mut SmallRng) -> Vec3 {
    loop {
        let v = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        let l2 = v.length_squared();
        if l2 > 1e-4 && l2 <= 1.0 {
            return v / l2.sqrt();
        }
    }
}

fn log_uniform(rng: &mut SmallRng, lo: f32, hi: f32) -> f32 {
    (rng.random_range(lo.ln()..hi.ln())).exp()
}

/// A random surface patch: centre, orientation, size and curvature drawn so that the
/// normal spread runs from 0.001° to 60°, with noisy normals in a fifth of the cases.
fn random_triangle(rng: &mut SmallRng) -> (Triangle, Vec3) {
    let n0 = unit(rng);
    let (t1, t2) = n0.any_orthonormal_pair();
    let centre = Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
    let size = log_uniform(rng, 1e-3, 1.0);
    let curvature = log_uniform(rng, 1e-3, 1.0) / size; // spread ≈ curvature · size: 1e-3 .. 1 rad
    let noisy = rng.random_bool(0.2);
    let mut positions = [Vec3::ZERO; 3];
    let mut normals = [Vec3::ZERO; 3];
    for i in 0..3 {
        let a = std::f32::consts::TAU * (i as f32 / 3.0 + rng.random_range(-0.12..0.12));
        let radius = size * rng.random_range(0.3..1.0);
        let offset = t1 * (radius * a.cos()) + t2 * (radius * a.sin());
        positions[i] = centre + offset;
        let mut n = (n0 + offset * curvature).normalize();
        if noisy {
            n = (n + unit(rng) * rng.random_range(0.0..0.5)).normalize();
        }
        normals[i] = n;
    }
    (Triangle::new(positions, normals), n0)
}

struct Scene {
    lights: Vec<Light>,
    ambient: Rgb,
    viewer: Viewer,
    material: Material,
}

fn describe_again(t: &Triangle, s: &Scene) -> String {
    format!("{t:?} {:?} {:?} {:?} {:?}", s.lights, s.ambient, s.viewer, s.material)
}

fn random_scene(rng: &mut SmallRng, t: &Triangle, n0: Vec3) -> Scene {
    let centre = t.centroid();
    let size = t.positions.iter().map(|p| (*p - centre).length()).fold(0.0, f32::max);
    // The viewer: half at infinity, half local, mostly in front of the patch.
    let to_viewer = (unit(rng) + n0 * 0.8).normalize();
    let viewer = if rng.random_bool(0.5) {
        Viewer::Infinite(to_viewer)
    } else {
        Viewer::Local(centre + to_viewer * log_uniform(rng, 3.0 * size, 20.0).max(3.0 * size))
    };
    let count = rng.random_range(1..=3);
    let mut lights = Vec::new();
    for _ in 0..count {
        // A third of the lights sit near the mirror direction of the viewer, so that the
        // highlight falls on or near the patch.
        let dir = if rng.random_bool(0.35) {
            let mirror = (-to_viewer).reflect(n0);
            (mirror + unit(rng) * log_uniform(rng, 1e-3, 0.5)).normalize()
        } else {
            (unit(rng) + n0 * 0.5).normalize()
        };
        let color = Rgb::new(rng.random_range(0.2..1.5), rng.random_range(0.2..1.5), rng.random_range(0.2..1.5));
        let light = if rng.random_bool(0.5) {
            Light::directional(dir, color)
        } else {
            let d = log_uniform(rng, 3.0 * size, 20.0).max(3.0 * size);
            let mut l = Light::point(centre + dir * d, color);
            if rng.random_bool(0.3) {
                l = l.with_attenuation(1.0, rng.random_range(0.0..0.5), rng.random_range(0.0..0.2)).unwrap();
            }
            if rng.random_bool(0.2) {
                let cutoff = rng.random_range(0.1..1.5);
                let axis = (-dir + unit(rng) * 0.3).normalize();
                l = l
                    .with_spot(axis, cutoff, if rng.random_bool(0.5) { 0.0 } else { rng.random_range(0.0..20.0) })
                    .unwrap();
            }
            l
        };
        lights.push(light);
    }
    let kd = Rgb::new(rng.random_range(0.0..1.0), rng.random_range(0.0..1.0), rng.random_range(0.0..1.0));
    let ks = Rgb::splat(rng.random_range(0.0..1.0));
    let n = if rng.random_bool(0.1) { rng.random_range(0.0..2.0) } else { log_uniform(rng, 1.0, 1000.0) };
    let lobe = if rng.random_bool(0.5) { Lobe::BlinnPhong } else { Lobe::Phong };
    let material = Material::builder()
        .ambient(Rgb::splat(rng.random_range(0.0..0.3)))
        .diffuse(kd)
        .specular(ks)
        .shininess(n)
        .build()
        .unwrap()
        .with_lobe(lobe);
    Scene { lights, ambient: Rgb::splat(rng.random_range(0.0..0.3)), viewer, material }
}

/// An icosphere of radius 1 at the origin, `level` times subdivided, with exact normals
/// (the examples' shared mesh code).
fn icosphere(level: u32) -> Vec<Triangle> {
    let mesh = mesh::icosphere(Vec3::ZERO, 1.0, level);
    (0..mesh.triangles.len())
        .map(|t| {
            let (positions, normals) = mesh.corners(t);
            Triangle::new(positions, normals)
        })
        .collect()
}

fn main() {
    let count: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let mut rng = SmallRng::seed_from_u64(0x5ead_1975);
    println!(
        "tolerance {TOLERANCE:.6} (0.5/255) per linear channel, oracle grid {GRID} ({} samples)\n",
        (GRID + 1) * (GRID + 2) / 2
    );

    println!("## Random triangles\n\n{HEADER}");
    let mut all = Tally::default();
    let mut by_light: [Tally; 2] = Default::default();
    let mut ratio: Vec<f32> = Vec::new();
    let mut violations = 0usize;
    for _ in 0..count {
        let (t, n0) = random_triangle(&mut rng);
        let s = random_scene(&mut rng, &t, n0);
        let lighting = Lighting::new(s.ambient, &s.lights, s.viewer);
        let chosen = Scheme::cheapest(&lighting, &s.material, &t, TOLERANCE);
        let (ef, eg) = oracle(&lighting, &s.material, &t);
        let describe =
            || format!("{t:?} {:?} {:?} {:?} {:?} ef {ef} eg {eg}", s.lights, s.ambient, s.viewer, s.material);
        all.add(chosen, ef, eg, describe);
        let point = s.lights.iter().any(|l| matches!(l.source(), phong::Source::Point { .. }))
            || matches!(s.viewer, Viewer::Local(_));
        by_light[usize::from(point)].add(chosen, ef, eg, String::new);
        let b = Scheme::error_bounds(&lighting, &s.material, &t);
        if eg > 1e-4 && b.gouraud.max_channel().is_finite() {
            ratio.push(b.gouraud.max_channel() / eg);
        }
        // A bound below the sampled error is a failure of the derivation, whatever the
        // tolerance: count it (slack: the oracle's own f32 rounding).
        let slack = 1e-6 * (1.0 + b.gouraud.max_channel());
        if ef > b.flat.max_channel() + slack || eg > b.gouraud.max_channel() + slack {
            violations += 1;
            if violations <= 3 && std::env::var_os("SHOW_VIOLATIONS").is_some() {
                println!(
                    "bound violated: flat {ef} > {:?} or gouraud {eg} > {:?}: {}",
                    b.flat,
                    b.gouraud,
                    describe_again(&t, &s)
                );
            }
        }
    }
    println!("{}", all.row("all random"));
    println!("(triangles where a bound is below the sampled error: {violations})");
    println!("{}", by_light[0].row("directional lights, infinite viewer"));
    println!("{}", by_light[1].row("with point lights or a local viewer"));
    if !all.worst_case.is_empty() {
        println!("\nworst unsafe case: {}", all.worst_case);
    }
    ratio.sort_by(f32::total_cmp);
    if !ratio.is_empty() {
        let q = |f: f64| ratio[((ratio.len() - 1) as f64 * f) as usize];
        println!(
            "\nGouraud bound / sampled Gouraud error (where the error > 1e-4, {} triangles): min {:.2}, median {:.2}, 90th percentile {:.1}",
            ratio.len(),
            q(0.0),
            q(0.5),
            q(0.9)
        );
    }
    println!("\nOracle's cheapest (rows) vs chosen (columns), all random triangles:\n");
    println!("| oracle \\ chosen | Flat | Gouraud | Phong |\n|---|---|---|---|");
    for (i, name) in ["Flat", "Gouraud", "Phong"].iter().enumerate() {
        let r = all.thrift_by_pair[i];
        println!("| {name} | {} | {} | {} |", r[0], r[1], r[2]);
    }

    println!("\n## Tessellated spheres (icosphere, radius 1)\n\n{HEADER}");
    let lights_dir = [Light::directional(Vec3::new(1.0, 1.0, 2.0), Rgb::WHITE)];
    let lights_point = [Light::point(Vec3::new(2.0, 1.5, 3.0), Rgb::WHITE)];
    let mut sphere_total = Tally::default();
    for level in [1, 2, 3, 4, 5] {
        let mesh = icosphere(level);
        for n in [5.0, 20.0, 100.0, 500.0] {
            for (name, lights, viewer) in [
                ("sun, eye at ∞", &lights_dir[..], Viewer::Infinite(Vec3::Z)),
                ("point light, eye at (0,0,4)", &lights_point[..], Viewer::Local(Vec3::new(0.0, 0.0, 4.0))),
            ] {
                let lighting = Lighting::new(Rgb::splat(0.1), lights, viewer);
                let m = Material::builder()
                    .ambient(Rgb::splat(0.2))
                    .diffuse(Rgb::new(0.7, 0.3, 0.2))
                    .specular(Rgb::splat(0.5))
                    .shininess(n)
                    .build()
                    .unwrap();
                let mut tally = Tally::default();
                for t in &mesh {
                    let chosen = Scheme::cheapest(&lighting, &m, t, TOLERANCE);
                    let (ef, eg) = oracle(&lighting, &m, t);
                    if std::env::var("SHOW_THRIFT").is_ok_and(|v| v == format!("{level} {n}"))
                        && chosen > oracle_cheapest(ef, eg)
                    {
                        let b = Scheme::error_bounds(&lighting, &m, t);
                        println!(
                            "thrift: {name} chose {chosen:?}, flat {ef:.5} (bound {:.5}), gouraud {eg:.5} (bound {:.5}), normals {:?}",
                            b.flat.max_channel(),
                            b.gouraud.max_channel(),
                            t.normals
                        );
                    }
                    tally.add(chosen, ef, eg, || format!("{t:?} n {n} {name}"));
                    sphere_total.add(chosen, ef, eg, || format!("{t:?} n {n} {name}"));
                }
                println!("{}", tally.row(&format!("level {level} ({} tris), n = {n}, {name}", mesh.len())));
            }
        }
    }
    println!("{}", sphere_total.row("all spheres"));
    if !sphere_total.worst_case.is_empty() {
        println!("\nworst unsafe sphere case: {}", sphere_total.worst_case);
    }
}
