//! OpenGL 2.1 parity (§2.14.1): per-light ambient, diffuse and specular colours, and
//! two-sided lighting (`GL_LIGHT_MODEL_TWO_SIDE`), against an independent naive
//! implementation of the specification's equation (`common/reference.rs`), in f32 and in
//! the f64 twin, plus hand-worked cases.

mod common;

use common::reference;
use common::*;
use glam::Vec3;
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use proptest::prelude::*;

fn rgb(max: f32) -> impl Strategy<Value = Rgb> {
    (0.0..=max, 0.0..=max, 0.0..=max).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn channels(c: Rgb) -> [f64; 3] {
    [c.r.into(), c.g.into(), c.b.into()]
}

fn channels_64(c: phong::f64::Rgb) -> [f64; 3] {
    [c.r, c.g, c.b]
}

/// A light with three independent colours (or the one-colour form, a third of the time).
fn light() -> impl Strategy<Value = Light> {
    let pos = (-10.0f32..10.0, -10.0f32..10.0, -10.0f32..10.0).prop_map(|(x, y, z)| Vec3::new(x, y, z));
    let base = prop_oneof![
        (unit(), rgb(2.0)).prop_map(|(d, c)| Light::directional(d, c)),
        (pos.clone(), rgb(2.0)).prop_map(|(p, c)| Light::point(p, c)),
        (pos, rgb(2.0), 0.5f32..2.0, 0.0f32..0.5, 0.0f32..0.1)
            .prop_map(|(p, c, kc, kl, kq)| Light::point(p, c).with_attenuation(kc, kl, kq).unwrap()),
    ];
    (base, rgb(0.5), rgb(2.0), rgb(2.0), 0..3u8).prop_map(|(l, a, d, s, kind)| match kind {
        0 => l,
        _ => l.with_ambient(a).with_diffuse(d).with_specular(s),
    })
}

fn material() -> impl Strategy<Value = Material> {
    let emission = prop_oneof![Just(Rgb::BLACK), rgb(0.5)];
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
    })
}

#[derive(Debug)]
struct Scene {
    ambient: Rgb,
    lights: Vec<Light>,
    front: Material,
    back: Material,
    /// None: one-sided; Some(false): two-sided, same material; Some(true): back material.
    sides: Option<bool>,
    viewer: Viewer,
    position: Vec3,
    normal: Vec3,
}

impl Scene {
    fn lighting(&self) -> Lighting<'_> {
        let s = Lighting::new(self.ambient, &self.lights, self.viewer);
        match self.sides {
            None => s,
            Some(false) => s.with_two_sided(true),
            Some(true) => s.with_back_material(&self.back),
        }
    }
    /// The back material the reference uses, if two-sided.
    fn reference_back(&self) -> Option<&Material> {
        self.sides.map(|own| if own { &self.back } else { &self.front })
    }
}

fn scene() -> impl Strategy<Value = Scene> {
    let viewer = prop_oneof![
        unit().prop_map(Viewer::Infinite),
        (-20.0f32..20.0, -20.0f32..20.0, -20.0f32..20.0).prop_map(|(x, y, z)| Viewer::Local(Vec3::new(x, y, z))),
    ];
    let sides = prop_oneof![Just(None), Just(Some(false)), Just(Some(true))];
    let position = (-5.0f32..5.0, -5.0f32..5.0, -5.0f32..5.0).prop_map(|(x, y, z)| Vec3::new(x, y, z));
    (rgb(0.5), prop::collection::vec(light(), 1..=4), material(), material(), sides, viewer, position, unit()).prop_map(
        |(ambient, lights, front, back, sides, viewer, position, normal)| Scene {
            ambient,
            lights,
            front,
            back,
            sides,
            viewer,
            position,
            normal,
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn shade_follows_opengls_equation_in_f32_and_f64(sc in scene()) {
        use phong::f64 as d;
        let r = reference::shade_sided(sc.ambient, &sc.lights, sc.viewer, sc.reference_back(), &sc.front, sc.position, sc.normal);
        prop_assume!(!r.near_gate); // the gate (or the side) may flip inside the band
        let got = sc.lighting().shade(&sc.front, sc.position, sc.normal);
        for ((e, a), t) in r.color.into_iter().zip(channels(got)).zip(r.bound) {
            check_close("shade (f32) vs OpenGL's equation", &sc, e, a, t + 1e-30);
        }
        let lights64: Vec<d::Light> = sc.lights.iter().map(|&l| l.into()).collect();
        let (front64, back64): (d::Material, d::Material) = (sc.front.into(), sc.back.into());
        let base64 = d::Lighting::new(sc.ambient.into(), &lights64, sc.viewer.into());
        let scene64 = match sc.sides {
            None => base64,
            Some(false) => base64.with_two_sided(true),
            Some(true) => base64.with_back_material(&back64),
        };
        let twin = scene64.shade(&front64, wide(sc.position), wide(sc.normal));
        for ((e, a), t) in r.color.into_iter().zip(channels_64(twin)).zip(r.bound) {
            check_close("shade (f64 twin) vs OpenGL's equation", &sc, e, a, t * 1e-6 + 1e-300);
        }
    }

    #[test]
    fn parts_sum_to_shade_and_two_sided_is_the_flipped_front(sc in scene()) {
        let s = sc.lighting();
        let p = s.shade_parts(&sc.front, sc.position, sc.normal);
        prop_assert_eq!(p.total(), s.shade(&sc.front, sc.position, sc.normal));
        // Two-sided = one-sided with the side `facing` picks, bit for bit.
        let (m, n) = s.facing(&sc.front, sc.position, sc.normal);
        let one = Lighting::new(sc.ambient, &sc.lights, sc.viewer);
        prop_assert_eq!(s.shade(&sc.front, sc.position, sc.normal), one.shade(m, sc.position, n));
    }
}

#[test]
fn two_opengl_lights_by_hand() {
    // Light 0: directional +z, ambient 0.1 grey, diffuse white, specular 0.5 grey.
    // Light 1: point at (0, 3, 4) (d = 5 from the origin), kc = 1, kq = 0.04: att = 1/2;
    //          ambient (0, 0, 0.2), diffuse (1, 0, 0), specular black.
    // Scene ambient 0.2, material ka 0.5, kd 0.6, ks 1, Blinn n = 1, eye at +z infinity.
    // N = +z. Light 0: N·L = 1, H = N → lobe 1.
    //   r = 0.2·0.5 + [0.1·0.5 + 0.6 + 0.5] + ½·[0 + 0.8·1·0.6 + 0] = 0.1 + 1.15 + 0.24 = 1.49
    //   g = 0.1 + 1.15 + 0 = 1.25
    //   b = 0.1 + 1.15 + ½·(0.2·0.5) = 1.30
    let lights = [
        Light::directional(Vec3::Z, Rgb::WHITE).with_ambient(Rgb::splat(0.1)).with_specular(Rgb::splat(0.5)),
        Light::point(Vec3::new(0.0, 3.0, 4.0), Rgb::new(1.0, 0.0, 0.0))
            .with_attenuation(1.0, 0.0, 0.04)
            .unwrap()
            .with_ambient(Rgb::new(0.0, 0.0, 0.2))
            .with_specular(Rgb::BLACK),
    ];
    let m = Material::builder()
        .ambient(Rgb::splat(0.5))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(1.0))
        .shininess(1.0)
        .build()
        .unwrap();
    let c = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, Vec3::Z);
    let expect = Rgb::new(1.49, 1.25, 1.30);
    assert!((c - expect).abs().max_channel() < 1e-6, "expected {expect:?}, got {c:?}");
}

#[test]
fn one_colour_lights_keep_todays_results() {
    // The default light is OpenGL's light 0: ambient black. A scene of one-colour lights
    // gives the classic formula: Ia·ka + Σ I·(kd·N·L + ks·lobe), here by hand.
    // Light (0, 0.6, 0.8) colour 0.5, eye +z, N = +z, Blinn n = 2: N·L = 0.8,
    // N·H = 1.8/√3.6, lobe = 3.24/3.6 = 0.9. 0.1·0.2 + 0.5·(0.7·0.8 + 0.4·0.9) = 0.48.
    let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::splat(0.5))];
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.7))
        .specular(Rgb::splat(0.4))
        .shininess(2.0)
        .build()
        .unwrap();
    let c = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, Vec3::Z);
    assert!((c.r - 0.48).abs() < 1e-6, "{c:?}");
    assert_eq!(lights[0].ambient(), Rgb::BLACK);
}

proptest! {
    /// One normal policy: `shade` normalises its normal, as the batch path does, so any
    /// length gives the unit normal's colour (to rounding), and a zero normal is unlit.
    #[test]
    fn shade_normalises_the_normal(sc in scene(), k in prop_oneof![1e-3f32..0.5, 2.0f32..1e3]) {
        let s = sc.lighting();
        let unit = s.shade(&sc.front, sc.position, sc.normal);
        let scaled = s.shade(&sc.front, sc.position, sc.normal * k);
        // Normalising n·k rounds differently from n by a few ulps of each component.
        let tol = 1e-4 * (1.0 + unit.max_channel());
        prop_assert!((scaled - unit).abs().max_channel() <= tol, "k={} unit={:?} scaled={:?} {:?}", k, unit, scaled, sc);
    }
}

#[test]
fn a_long_normal_is_not_a_brighter_one() {
    // Issue 15's case: a normal of length 3 at 66.4° from the light (N·L ≈ 0.40 for the
    // unit normal) gave 1.0 when the unnormalised N·L = 1.2 was clamped; now ≈ 0.40.
    let lights = [Light::directional(Vec3::new(0.0, 0.9165, 0.4), Rgb::WHITE)];
    let s = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::WHITE)
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let c = s.shade(&m, Vec3::ZERO, Vec3::new(0.0, 0.0, 3.0));
    assert!((c.r - 0.4).abs() < 1e-3, "{c:?}");
    // A zero normal has no direction: ambient and emission only (here black).
    assert_eq!(s.shade(&m, Vec3::ZERO, Vec3::ZERO), Rgb::BLACK);
}
