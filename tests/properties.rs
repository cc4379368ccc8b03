//! Property tests of the reflection terms and of `Lighting::shade`.
//!
//! Each property states a fact of the model (range, gate, peak, monotonicity, symmetry,
//! linearity, agreement with the f64 twin) over random inputs; tolerances come from the
//! table in `common/tolerance.rs`.

mod common;

use common::tolerance::*;
use common::*;
use glam::{DVec3, Vec3};
use phong::reflection::{blinn_phong, lambert, phong};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use proptest::prelude::*;

/// The exact (f64) Phong base `R·V` of f32 inputs.
fn phong_base64(n: DVec3, l: DVec3, v: DVec3) -> f64 {
    (2.0 * n.dot(l) * n - l).dot(v)
}

/// The exact (f64) Blinn-Phong base `N·H` of f32 inputs (0 where H is undefined).
fn blinn_base64(n: DVec3, l: DVec3, v: DVec3) -> f64 {
    let s = l + v;
    if s.length_squared() == 0.0 { 0.0 } else { n.dot(s) / s.length() }
}

/// `v` rotated by `angle` about the unit `axis` (Rodrigues), in f64.
fn rotate(v: DVec3, axis: DVec3, angle: f64) -> DVec3 {
    v * angle.cos() + axis.cross(v) * angle.sin() + axis * axis.dot(v) * (1.0 - angle.cos())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn terms_lie_in_the_unit_interval(n in unit(), l in unit(), v in unit(), s in shininess()) {
        let inputs = (n, l, v, s);
        for (name, t) in [("lambert", lambert(n, l)), ("phong", phong(n, l, v, s)), ("blinn_phong", blinn_phong(n, l, v, s))] {
            check(&format!("{name} in [0, 1]"), &inputs, &t, (0.0..=1.0).contains(&t));
        }
    }

    #[test]
    fn every_term_is_exactly_zero_past_ninety_degrees(n in unit(), l in unit(), v in unit(), s in shininess()) {
        // Negation is exact, so this `l` has N·L ≤ 0 in f32 as well.
        let l = if n.dot(l) > 0.0 { -l } else { l };
        let inputs = (n, l, v, s);
        check("lambert = 0", &inputs, &lambert(n, l), lambert(n, l) == 0.0);
        check("phong = 0", &inputs, &phong(n, l, v, s), phong(n, l, v, s) == 0.0);
        check("blinn_phong = 0", &inputs, &blinn_phong(n, l, v, s), blinn_phong(n, l, v, s) == 0.0);
    }

    #[test]
    fn every_term_is_exactly_zero_at_ninety_degrees(n in unit(), v in unit(), s in shininess()) {
        // N·L = n.x·(−n.y) + n.y·n.x + 0 = 0 exactly: the two products round identically.
        let l = Vec3::new(-n.y, n.x, 0.0);
        prop_assume!(l.length() > 0.1);
        prop_assert_eq!(n.dot(l), 0.0);
        let inputs = (n, l, v, s);
        check("lambert = 0", &inputs, &lambert(n, l), lambert(n, l) == 0.0);
        check("phong = 0", &inputs, &phong(n, l, v, s), phong(n, l, v, s) == 0.0);
        check("blinn_phong = 0", &inputs, &blinn_phong(n, l, v, s), blinn_phong(n, l, v, s) == 0.0);
    }

    #[test]
    fn the_mirror_direction_gives_the_maximum(n in unit(), l in unit(), s in shininess()) {
        prop_assume!(n.dot(l) > 0.05);
        // V on the exact mirror direction, rounded once to f32: R = V and H = N up to that.
        let (n64, l64) = (wide(n), wide(l));
        let v = (2.0 * n64.dot(l64) * n64 - l64).normalize().as_vec3();
        let inputs = (n, l, v, s);
        let tol = lobe_tolerance_with(1.0, s.into(), 2.0 * BASE_ABS);
        check_close("phong at R = V", &inputs, 1.0, phong(n, l, v, s).into(), tol);
        check_close("blinn_phong at H = N", &inputs, 1.0, blinn_phong(n, l, v, s).into(), tol);
    }

    #[test]
    fn lobes_do_not_grow_with_the_exponent(n in unit(), l in unit(), v in unit(), s1 in shininess(), ds in 0.0f32..500.0) {
        let s2 = s1 + ds;
        let inputs = (n, l, v, s1, s2);
        for lobe in [phong, blinn_phong] {
            let (a, b) = (f64::from(lobe(n, l, v, s1)), f64::from(lobe(n, l, v, s2)));
            check("lobe(n2) <= lobe(n1) for n2 >= n1", &inputs, &(a, b), b <= a * (1.0 + MONOTONE_REL));
        }
    }

    #[test]
    fn the_half_maximum_width_shrinks_as_the_exponent_grows(n in unit(), l in unit(), s1 in 1.0f32..1000.0, k in 1.2f32..4.0) {
        prop_assume!(n.dot(l) > 0.1);
        let s2 = s1 * k;
        let (n64, l64) = (wide(n), wide(l));
        let r = 2.0 * n64.dot(l64) * n64 - l64;
        let axis = r.cross(l64);
        prop_assume!(axis.length() > 1e-3);
        let axis = axis.normalize();
        // Angle θ from R (rotating toward L) at which the lobe falls to 1/2, by bisection.
        let half_width = |lobe: fn(Vec3, Vec3, Vec3, f32) -> f32, s: f32, max: f64| -> Option<f64> {
            let at = |t: f64| lobe(n, l, rotate(r, axis, t).as_vec3(), s);
            if at(max) > 0.5 { return None; }
            let (mut lo, mut hi) = (0.0, max);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if at(mid) > 0.5 { lo = mid } else { hi = mid }
            }
            Some(0.5 * (lo + hi))
        };
        let to_l = r.angle_between(l64);
        for (name, lobe, max) in [("phong", phong as fn(_, _, _, _) -> _, std::f64::consts::PI / 2.0), ("blinn_phong", blinn_phong, to_l)] {
            if let (Some(w1), Some(w2)) = (half_width(lobe, s1, max), half_width(lobe, s2, max)) {
                check(&format!("{name}: width(n·{k}) < width(n)"), &(n, l, s1, s2), &(w1, w2), w2 < w1);
            }
        }
        // Phong's lobe is cos^n θ about R: the half width is exactly acos(2^(−1/n)).
        if let Some(w) = half_width(phong, s1, std::f64::consts::PI / 2.0) {
            let exact = 0.5f64.powf(1.0 / f64::from(s1)).acos();
            check_close("phong half width = acos(2^(-1/n))", &(n, l, s1), exact, w, 2.0 * BASE_ABS / exact.sin() + 1e-6);
        }
    }

    #[test]
    fn blinn_phong_is_symmetric_in_light_and_viewer(n in unit(), l in unit(), v in unit(), s in shininess()) {
        // Both on the lit side (negation is exact).
        let l = if n.dot(l) < 0.0 { -l } else { l };
        let v = if n.dot(v) < 0.0 { -v } else { v };
        prop_assume!(n.dot(l) > 0.0 && n.dot(v) > 0.0);
        // L + V = V + L exactly in floating point, so the two agree to the bit.
        let (a, b) = (blinn_phong(n, l, v, s), blinn_phong(n, v, l, s));
        check("blinn_phong(L, V) == blinn_phong(V, L)", &(n, l, v, s), &(a, b), a.to_bits() == b.to_bits());
    }

    #[test]
    fn the_mirror_vector_is_glams_reflect_of_the_incident_direction(n in unit(), l in unit(), v in unit()) {
        prop_assume!(f64::from(n.dot(l)) > GATE_BAND);
        let expected = f64::from((-l).reflect(n).dot(v)).clamp(0.0, 1.0);
        check_close("phong(n = 1) = max(reflect(-L, N)·V, 0)", &(n, l, v), expected, phong(n, l, v, 1.0).into(), BASE_ABS);
    }

    #[test]
    fn f32_terms_agree_with_the_exact_value(n in unit(), l in unit(), v in unit(), s in shininess()) {
        let (n64, l64, v64, s64) = (wide(n), wide(l), wide(v), f64::from(s));
        let inputs = (n, l, v, s);
        let n_dot_l = n64.dot(l64);
        check_close("lambert vs exact", &inputs, n_dot_l.clamp(0.0, 1.0), lambert(n, l).into(), DOT_ABS);
        prop_assume!(n_dot_l.abs() > GATE_BAND);
        for (name, base, f32_value, f64_value) in [
            ("phong", phong_base64(n64, l64, v64), phong(n, l, v, s), phong::f64::reflection::phong(n64, l64, v64, s64)),
            ("blinn_phong", blinn_base64(n64, l64, v64), blinn_phong(n, l, v, s), phong::f64::reflection::blinn_phong(n64, l64, v64, s64)),
        ] {
            let exact = if n_dot_l > 0.0 { if s64 == 0.0 { 1.0 } else { base.clamp(0.0, 1.0).powf(s64) } } else { 0.0 };
            // The f64 twin is the reference the crate ships: it must match the formula too.
            check_close(&format!("{name}: f64 twin vs exact"), &inputs, exact, f64_value, 1e-12 * (1.0 + s64) * exact + 1e-300);
            let tol = lobe_tolerance(base, s64);
            check_close(&format!("{name}: f32 vs exact"), &inputs, exact, f32_value.into(), tol);
        }
    }

    #[test]
    fn terms_are_total_for_every_finite_input(n in any_finite_vec(), l in any_finite_vec(), v in any_finite_vec(), s in any_finite()) {
        let inputs = (n, l, v, s);
        for (name, t) in [("lambert", lambert(n, l)), ("phong", phong(n, l, v, s)), ("blinn_phong", blinn_phong(n, l, v, s))] {
            check(&format!("{name} finite and in [0, 1]"), &inputs, &t, (0.0..=1.0).contains(&t));
        }
    }

    #[test]
    fn nan_inputs_give_the_documented_result(n in unit(), l in unit(), v in unit(), s in shininess(), which in 0usize..3) {
        let nan = Vec3::new(f32::NAN, 0.0, 0.0);
        let (nn, ll) = if which == 0 { (nan, l) } else { (n, nan) };
        // NaN in N or L: NaN, from every term.
        prop_assert!(lambert(nn, ll).is_nan());
        prop_assert!(phong(nn, ll, v, s).is_nan());
        prop_assert!(blinn_phong(nn, ll, v, s).is_nan());
        // NaN in V or the shininess: NaN on the lit side, 0 on the unlit side (not read).
        let lit = n.dot(l) > 0.0;
        for (name, t) in [
            ("phong, NaN V", phong(n, l, nan, s)),
            ("blinn_phong, NaN V", blinn_phong(n, l, nan, s)),
            ("phong, NaN n", phong(n, l, v, f32::NAN)),
            ("blinn_phong, NaN n", blinn_phong(n, l, v, f32::NAN)),
        ] {
            let ok = if lit { t.is_nan() } else { t == 0.0 };
            check(name, &(n, l, v, s, lit), &t, ok);
        }
    }
}

/// A random scene: 1 to 4 lights, a material, a viewer, a point and its unit normal.
#[derive(Debug, Clone)]
struct Scene {
    ambient: Rgb,
    lights: Vec<Light>,
    material: Material,
    viewer: Viewer,
    position: Vec3,
    normal: Vec3,
}

fn rgb(max: f32) -> impl Strategy<Value = Rgb> {
    (0.0..=max, 0.0..=max, 0.0..=max).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn light() -> impl Strategy<Value = Light> {
    let pos = (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Vec3::new(x, y, z));
    prop_oneof![
        (unit(), rgb(2.0)).prop_map(|(d, c)| Light::directional(d, c)),
        (pos.clone(), rgb(2.0)).prop_map(|(p, c)| Light::point(p, c)),
        (pos, rgb(2.0), 0.5f32..2.0, 0.0f32..0.5, 0.0f32..0.1)
            .prop_map(|(p, c, kc, kl, kq)| Light::point(p, c).with_attenuation(kc, kl, kq).unwrap()),
    ]
}

fn scene() -> impl Strategy<Value = Scene> {
    let emission = prop_oneof![Just(Rgb::BLACK), rgb(0.5)];
    let material =
        (rgb(1.0), rgb(1.0), rgb(1.0), shininess(), any::<bool>(), emission).prop_map(|(ka, kd, ks, s, blinn, ke)| {
            Material::builder()
                .ambient(ka)
                .diffuse(kd)
                .specular(ks)
                .shininess(s)
                .build()
                .unwrap()
                .with_lobe(if blinn { Lobe::BlinnPhong } else { Lobe::Phong })
                .with_emission(ke)
                .unwrap()
        });
    let viewer = prop_oneof![
        unit().prop_map(Viewer::Infinite),
        (-20.0f32..20.0, -20.0f32..20.0, -20.0f32..20.0).prop_map(|(x, y, z)| Viewer::Local(Vec3::new(x, y, z))),
    ];
    let position = (-5.0f32..5.0, -5.0f32..5.0, -5.0f32..5.0).prop_map(|(x, y, z)| Vec3::new(x, y, z));
    (rgb(0.5), prop::collection::vec(light(), 1..=4), material, viewer, position, unit()).prop_map(
        |(ambient, lights, material, viewer, position, normal)| Scene {
            ambient,
            lights,
            material,
            viewer,
            position,
            normal,
        },
    )
}

impl Scene {
    fn lighting(&self) -> Lighting<'_> {
        Lighting::new(self.ambient, &self.lights, self.viewer)
    }
    fn shade(&self) -> Rgb {
        self.lighting().shade(&self.material, self.position, self.normal)
    }
    /// The diffuse + specular contribution of light `i` alone.
    fn contribution(&self, light: Light) -> Rgb {
        let one = [light];
        let p = Lighting::new(Rgb::BLACK, &one, self.viewer).shade_parts(&self.material, self.position, self.normal);
        p.diffuse + p.specular
    }
}

fn channels(c: Rgb) -> [f64; 3] {
    [c.r.into(), c.g.into(), c.b.into()]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn shade_parts_sum_to_shade(sc in scene()) {
        let parts = sc.lighting().shade_parts(&sc.material, sc.position, sc.normal);
        prop_assert_eq!(parts.total(), sc.shade());
    }

    #[test]
    fn shade_is_linear_in_each_light_colour(sc in scene(), k in 0.1f32..10.0, pick in any::<prop::sample::Index>()) {
        let i = pick.index(sc.lights.len());
        let base = sc.contribution(sc.lights[i]);
        let scaled = sc.lights[i].with_color(sc.lights[i].color() * k);
        let got = sc.contribution(scaled);
        for (e, a) in channels(base * k).into_iter().zip(channels(got)) {
            // (k·I) rounds once per channel and the product once more: 4U relative.
            check_close("contribution(k·I) = k·contribution(I)", &(&sc, i, k), e, a, SUPERPOSITION_REL * e.abs() + 1e-30);
        }
    }

    #[test]
    fn adding_a_light_adds_its_contribution(sc in scene()) {
        let parts = sc.lighting().shade_parts(&sc.material, sc.position, sc.normal);
        let mut sum = parts.ambient;
        let mut scale = channels(parts.ambient);
        for l in &sc.lights {
            let c = sc.contribution(*l);
            sum += c;
            for (s, x) in scale.iter_mut().zip(channels(c)) { *s += x.abs(); }
        }
        for ((e, a), s) in channels(sum).into_iter().zip(channels(sc.shade())).zip(scale) {
            check_close("shade = ambient + Σ contributions", &sc, e, a, SUPERPOSITION_REL * s + 1e-30);
        }
    }

    #[test]
    fn shade_agrees_with_an_independent_reference_and_so_does_the_f64_twin(sc in scene()) {
        use phong::f64 as d;
        let r = reference::shade(sc.ambient, &sc.lights, sc.viewer, &sc.material, sc.position, sc.normal);
        prop_assume!(!r.near_gate); // the gate may flip inside the band
        let got = sc.shade();
        for ((e, a), t) in r.color.into_iter().zip(channels(got)).zip(r.bound) {
            check_close("shade (f32) vs the reference", &sc, e, a, t + 1e-30);
        }
        // The f64 twin evaluates the same scene (widened exactly): only f64 rounding apart.
        let lights64: Vec<d::Light> = sc.lights.iter().map(|&l| l.into()).collect();
        let scene64 = d::Lighting::new(sc.ambient.into(), &lights64, sc.viewer.into());
        let twin = scene64.shade(&sc.material.into(), wide(sc.position), wide(sc.normal));
        for ((e, a), t) in r.color.into_iter().zip(channels_64(twin)).zip(r.bound) {
            // f64 is ~2^29 times finer than f32: the f32 bound scaled down, with margin.
            check_close("shade (f64 twin) vs the reference", &sc, e, a, t * 1e-6 + 1e-300);
        }
    }

    #[test]
    fn shade_is_finite_and_non_negative(sc in scene()) {
        let c = sc.shade();
        check("shade finite and >= 0", &sc, &c, c.is_finite() && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0);
    }
}

fn channels_64(c: phong::f64::Rgb) -> [f64; 3] {
    [c.r, c.g, c.b]
}
