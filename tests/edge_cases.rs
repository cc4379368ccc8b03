//! Edge cases, generated rather than listed: the light a few ulps either side of the
//! terminator (N·L = 0), shininess 0 / 1 / 128 / 1000 / 1e6, L = −V and L ≈ −V at every
//! scale down to below f32's underflow, zero, subnormal and huge vectors, and huge light
//! colours. Every generated case is checked against the invariants of the model and,
//! where the inputs are unit and the gate is unambiguous, against the exact value.

mod common;

use common::tolerance::*;
use common::*;
use glam::{DVec3, Vec3};
use phong::reflection::{blinn_phong, lambert, phong};
use phong::{Light, Lighting, Material, Rgb, Viewer};

/// A small deterministic generator (SplitMix64), so the cases are the same every run.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.next(), self.next(), self.next()) * 2.0 - 1.0;
            if v.length_squared() > 0.01 && v.length_squared() <= 1.0 {
                return v.normalize();
            }
        }
    }
}

/// Any unit vector perpendicular to the unit `n`.
fn perpendicular(n: DVec3) -> DVec3 {
    n.any_orthonormal_vector()
}

#[derive(Debug, Clone, Copy)]
struct Case {
    n: Vec3,
    l: Vec3,
    v: Vec3,
    s: f32,
    what: &'static str,
}

const SHININESS: [f32; 7] = [0.0, 0.5, 1.0, 128.0, 1000.0, 1e6, f32::MAX];

/// All cases: normals × lights around and away from the terminator × viewers × exponents.
fn cases() -> Vec<Case> {
    let mut rng = SplitMix(0x5EED);
    let mut normals: Vec<DVec3> = vec![DVec3::Z, DVec3::X, DVec3::new(0.0, 0.6, 0.8)];
    normals.extend((0..5).map(|_| rng.unit()));
    let mut out = Vec::new();
    for &n in &normals {
        let t = perpendicular(n);
        // Lights: k ulps (of 1) above and below the horizon, then ordinary angles.
        let mut lights: Vec<(DVec3, &'static str)> = (-4..=4)
            .map(|k| ((t + n * (f64::from(k) * U * 2.0)).normalize(), "light within 4 ulps of the terminator"))
            .collect();
        lights.push(((t + n).normalize(), "light at 45°"));
        lights.push(((t * 0.1 + n).normalize(), "light near the normal"));
        lights.push((n, "light on the normal"));
        lights.push((rng.unit(), "random light"));
        for (l, lwhat) in lights {
            let r = 2.0 * n.dot(l) * n - l;
            let u = perpendicular(l);
            let mut viewers: Vec<(DVec3, &'static str)> = vec![
                (r, "viewer on the mirror direction"),
                (l, "viewer at the light"),
                (n, "viewer on the normal"),
                (-l, "viewer exactly opposite the light (L = -V)"),
                (rng.unit(), "random viewer"),
            ];
            for k in [2, 8, 12, 16, 20, 23, 24, 30, 60, 100, 130] {
                viewers.push(((-l + u * 2f64.powi(-k)).normalize(), "viewer near L = -V"));
            }
            for (v, vwhat) in viewers {
                for s in SHININESS {
                    let what = if lwhat == "light within 4 ulps of the terminator" { lwhat } else { vwhat };
                    out.push(Case { n: n.as_vec3(), l: l.as_vec3(), v: v.as_vec3(), s, what });
                }
            }
        }
    }
    // L = −V built in f32 (exact negation), the undefined half vector.
    for &n in &normals {
        let l = (n + perpendicular(n)).normalize().as_vec3();
        for s in SHININESS {
            out.push(Case { n: n.as_vec3(), l, v: -l, s, what: "exact L = -V in f32" });
        }
    }
    out
}

#[test]
fn generated_cases_hold_the_invariants_and_match_the_exact_value() {
    let all = cases();
    assert!(all.len() > 5000, "the generator should cover thousands of cases, made {}", all.len());
    let mut compared = 0;
    for c in &all {
        let Case { n, l, v, s, what } = *c;
        let terms =
            [("lambert", lambert(n, l)), ("phong", phong(n, l, v, s)), ("blinn_phong", blinn_phong(n, l, v, s))];
        for (name, t) in terms {
            check(&format!("{name} in [0, 1] ({what})"), c, &t, (0.0..=1.0).contains(&t));
        }
        let lit = n.dot(l) > 0.0;
        if !lit {
            for (name, t) in terms {
                check(&format!("{name} gated to 0 ({what})"), c, &t, t == 0.0);
            }
            continue;
        }
        if s == 0.0 {
            check("phong = 1 at n = 0", c, &terms[1].1, terms[1].1 == 1.0);
            check("blinn_phong = 1 at n = 0", c, &terms[2].1, terms[2].1 == 1.0);
        }
        if v == -l && s > 0.0 {
            check("blinn_phong = 0 at L = -V", c, &terms[2].1, terms[2].1 == 0.0);
        }
        // Against the exact value of the same f32 inputs, outside the gate's band.
        let (n64, l64, v64, s64) = (wide(n), wide(l), wide(v), f64::from(s));
        if n64.dot(l64) <= GATE_BAND {
            continue;
        }
        let sum = l64 + v64;
        let bases = [
            (2.0 * n64.dot(l64) * n64 - l64).dot(v64),
            if sum == DVec3::ZERO { 0.0 } else { n64.dot(sum) / sum.length() },
        ];
        for ((name, t), base) in terms[1..].iter().zip(bases) {
            let exact = if s64 == 0.0 { 1.0 } else { base.clamp(0.0, 1.0).powf(s64) };
            check_close(&format!("{name} vs exact ({what})"), c, exact, f64::from(*t), lobe_tolerance(base, s64));
        }
        compared += 1;
    }
    assert!(compared > 1000, "too few cases compared against the exact value: {compared}");
}

#[test]
fn zero_subnormal_and_huge_vectors_are_total() {
    let tiny = f32::from_bits(1); // the smallest subnormal
    let scales = [0.0, tiny, 1e-40, 1e-20, 1.0, 1e20, 1e38, f32::MAX];
    let dirs = [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::new(-0.48, 0.6, 0.64)];
    for &a in &scales {
        for &b in &scales {
            for &c in &scales {
                for (&dn, (&dl, &dv)) in dirs.iter().zip(dirs.iter().cycle().skip(1).zip(dirs.iter().cycle().skip(2))) {
                    let (n, l, v) = (dn * a, dl * b, dv * c);
                    for s in SHININESS {
                        let inputs = (n, l, v, s);
                        for (name, t) in [
                            ("lambert", lambert(n, l)),
                            ("phong", phong(n, l, v, s)),
                            ("blinn_phong", blinn_phong(n, l, v, s)),
                        ] {
                            check(
                                &format!("{name} in [0, 1] for scaled vectors"),
                                &inputs,
                                &t,
                                (0.0..=1.0).contains(&t),
                            );
                        }
                    }
                }
            }
        }
    }
    // A zero normal or zero light direction receives nothing.
    assert_eq!(lambert(Vec3::ZERO, Vec3::Z), 0.0);
    assert_eq!(phong(Vec3::Z, Vec3::ZERO, Vec3::Z, 0.0), 0.0);
    assert_eq!(blinn_phong(Vec3::ZERO, Vec3::Z, Vec3::Z, 10.0), 0.0);
}

#[test]
fn huge_light_colours_overflow_only_when_the_true_result_does() {
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(1.0))
        .specular(Rgb::splat(1.0))
        .shininess(10.0)
        .build()
        .unwrap();
    let n = Vec3::Z;
    for exp in [0, 10, 20, 30, 36, 37, 38] {
        for count in [1usize, 2, 4] {
            let i = 3.0f32 * 10f32.powi(exp);
            let lights = vec![Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::splat(i)); count];
            let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::new(0.0, -0.6, 0.8)));
            let c = scene.shade(&m, Vec3::ZERO, n);
            // Exact: count·I·(0.8 + 1) with the viewer on the mirror direction.
            let exact = count as f64 * f64::from(i) * 1.8;
            let inputs = (exp, count);
            if exact < f64::from(f32::MAX) * (1.0 - 1e-6) {
                check_close("shade of huge lights", &inputs, exact, c.r.into(), exact * SUPERPOSITION_REL * 4.0);
            } else {
                check("overflow to +inf only past f32::MAX", &inputs, &c, c.r == f32::INFINITY);
            }
        }
    }
}

#[test]
fn directions_of_any_finite_scale_normalise_to_the_same_unit_vector() {
    let mut rng = SplitMix(0xD1CE);
    for _ in 0..200 {
        let d = rng.unit();
        let expected = d.as_vec3().as_dvec3().normalize();
        for scale in [f32::from_bits(1) * 8.0, 1e-40, 1e-30, 1e-20, 1e-3, 1.0, 1e20, 1e30, f32::MAX / 2.0] {
            let raw = d.as_vec3() * scale;
            if raw == Vec3::ZERO {
                continue;
            }
            // Subnormal components carry fewer bits: the exact direction is that of `raw`.
            let expected = if scale < 1e-30 { raw.as_dvec3().normalize() } else { expected };
            let got = [
                ("Light::directional", Light::directional(raw, Rgb::WHITE).incident(Vec3::ZERO).to_light),
                ("Viewer::Infinite", Viewer::Infinite(raw).to_viewer(Vec3::ZERO)),
                (
                    "Light::with_spot",
                    Light::point(Vec3::ZERO, Rgb::WHITE).with_spot(raw, 1.0, 1.0).unwrap().spot().unwrap().direction(),
                ),
            ];
            for (what, g) in got {
                let err = (g.as_dvec3() - expected).length();
                check(&format!("{what} normalises a vector of scale {scale:e}"), &(raw, expected), &g, err <= 4.0 * U);
            }
        }
    }
}
