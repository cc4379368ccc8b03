//! `Material::from_mtl`: the three implemented MTL models shade as the MTL spec's
//! formulas say, and everything else is refused with a clear error.

use glam::Vec3;
use phong::{Light, Lighting, Lobe, Material, Mtl, MtlError, Rgb, Viewer};
use proptest::prelude::*;

const BLOCK: Mtl =
    Mtl { illum: 2, ka: Rgb::new(0.2, 0.1, 0.05), kd: Rgb::new(0.6, 0.3, 0.1), ks: Rgb::splat(0.5), ns: 20.0 };

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-zero", |v| Vec3::from(*v).length() > 1e-2)
        .prop_map(|v| Vec3::from(v).normalize())
}

proptest! {
    /// illum 0 shows Kd whatever the lights and the normal: "colour on, ambient off".
    #[test]
    fn illum0_is_kd_everywhere(n in unit(), l in unit(), v in unit(), ia in 0.0f32..2.0) {
        let m = Material::from_mtl(&Mtl { illum: 0, ..BLOCK }).unwrap();
        let lights = [Light::directional(l, Rgb::splat(3.0))];
        let c = Lighting::new(Rgb::splat(ia), &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        prop_assert_eq!(c, BLOCK.kd, "n={} l={} v={} ia={}", n, l, v, ia);
    }

    /// illum 1 is Ka·Ia + Kd·(N·L): no view dependence.
    #[test]
    fn illum1_is_ambient_plus_lambert(n in unit(), l in unit(), v in unit()) {
        let m = Material::from_mtl(&Mtl { illum: 1, ..BLOCK }).unwrap();
        let lights = [Light::directional(l, Rgb::WHITE)];
        let ia = Rgb::splat(0.5);
        let c = Lighting::new(ia, &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        let expected = BLOCK.ka * ia + BLOCK.kd * n.dot(l).max(0.0);
        // Tolerance: a few ulps of values ≤ 1 (the model normalises L once more).
        prop_assert!((c - expected).abs().max_channel() < 1e-5, "n={} l={}: expected {:?}, got {:?}", n, l, expected, c);
    }

    /// illum 2 adds Ks·(N·H)^Ns where N·L > 0, the MTL spec's half-vector form.
    #[test]
    fn illum2_adds_the_blinn_highlight(n in unit(), l in unit(), v in unit()) {
        let m = Material::from_mtl(&BLOCK).unwrap();
        let lights = [Light::directional(l, Rgb::WHITE)];
        let c = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        let n_dot_l = n.dot(l);
        let h = (l + v).normalize_or_zero();
        let lobe = if n_dot_l > 0.0 { n.dot(h).max(0.0).powf(BLOCK.ns) } else { 0.0 };
        let expected = BLOCK.kd * n_dot_l.max(0.0) + BLOCK.ks * lobe;
        // Tolerance: (N·H)^20 amplifies an ulp of N·H about 20-fold; 1e-4 is far above that.
        prop_assert!((c - expected).abs().max_channel() < 1e-4, "n={} l={} v={}: expected {:?}, got {:?}", n, l, v, expected, c);
    }
}

#[test]
fn ns_zero_with_illum2_washes_the_lit_side_with_ks() {
    // (N·H)^0 = 1: Ks is added everywhere N·L > 0, and nowhere else.
    let m = Material::from_mtl(&Mtl { ns: 0.0, ..BLOCK }).unwrap();
    assert_eq!((m.shininess(), m.lobe()), (0.0, Lobe::BlinnPhong));
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Y));
    let grazing = Vec3::new(0.0, 0.999, 0.0447).normalize(); // N·L ≈ 0.045
    let c = scene.shade(&m, Vec3::ZERO, grazing);
    let expected = BLOCK.kd * grazing.z + BLOCK.ks;
    assert!((c - expected).abs().max_channel() < 1e-6, "expected {expected:?}, got {c:?}");
    let unlit = scene.shade(&m, Vec3::ZERO, Vec3::new(0.0, 0.999, -0.0447).normalize());
    assert_eq!(unlit, Rgb::BLACK);
}

#[test]
fn unsupported_models_are_named() {
    for illum in [3, 4, 5, 6, 7, 8, 9, 10, 11, u32::MAX] {
        let e = Material::from_mtl(&Mtl { illum, ..BLOCK }).unwrap_err();
        assert_eq!(e, MtlError::UnsupportedIllum(illum));
        let text = e.to_string();
        assert!(text.contains(&format!("illum {illum} is not supported")), "{text}");
    }
}

#[test]
fn invalid_values_are_named_as_in_mtl() {
    let cases = [
        (Mtl { ka: Rgb::new(f32::NAN, 0.0, 0.0), ..BLOCK }, "Ka.r"),
        (Mtl { kd: Rgb::new(0.0, 0.0, -0.25), ..BLOCK }, "Kd.b"),
        (Mtl { ks: Rgb::new(0.0, f32::INFINITY, 0.0), ..BLOCK }, "Ks.g"),
        (Mtl { ns: -2.0, ..BLOCK }, "Ns"),
        // Checked whatever the model, even where the value would not be used.
        (Mtl { illum: 0, ns: f32::NAN, ..BLOCK }, "Ns"),
    ];
    for (mtl, field) in cases {
        match Material::from_mtl(&mtl) {
            Err(MtlError::Invalid(e)) => assert_eq!(e.field(), field, "{mtl:?}"),
            other => panic!("{mtl:?}: expected an error naming {field}, got {other:?}"),
        }
    }
}

#[test]
fn f64_twin_maps_the_same() {
    let m = phong::f64::Material::from_mtl(&phong::f64::Mtl {
        illum: 2,
        ka: phong::f64::Rgb::splat(0.1),
        kd: phong::f64::Rgb::splat(0.5),
        ks: phong::f64::Rgb::splat(0.25),
        ns: 8.0,
    })
    .unwrap();
    assert_eq!((m.specular(), m.shininess()), (phong::f64::Rgb::splat(0.25), 8.0));
}
