//! `Material::from_mtl`: the three implemented MTL models shade as the MTL spec's
//! formulas say, illum 3–10 map onto illum 2 with a report (refused in strict mode),
//! unknown values are clear errors, and every material of the real MTL files in
//! `tests/data/mtl/` (tobj's and tinyobjloader's test models, MIT) maps to a lit, finite,
//! validated material with its dropped features reported.

use glam::Vec3;
use phong::{Light, Lighting, Lobe, Material, Mtl, MtlColorSpace, MtlError, Rgb, Viewer};
use proptest::prelude::*;

const KA: Rgb = Rgb::new(0.2, 0.1, 0.05);
const KD: Rgb = Rgb::new(0.6, 0.3, 0.1);
const KS: Rgb = Rgb::splat(0.5);
const NS: f32 = 20.0;
const BLOCK: Mtl = Mtl { illum: Some(2), ka: Some(KA), kd: Some(KD), ks: Some(KS), ns: Some(NS), ..Mtl::EMPTY };
const LIN: MtlColorSpace = MtlColorSpace::Linear;

fn lit(mtl: &Mtl) -> Material {
    Material::from_mtl(mtl, LIN).unwrap().material
}

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-zero", |v| Vec3::from(*v).length() > 1e-2)
        .prop_map(|v| Vec3::from(v).normalize())
}

proptest! {
    /// illum 0 shows Kd whatever the lights and the normal: "colour on, ambient off".
    #[test]
    fn illum0_is_kd_everywhere(n in unit(), l in unit(), v in unit(), ia in 0.0f32..2.0) {
        let m = lit(&Mtl { illum: Some(0), ..BLOCK });
        let lights = [Light::directional(l, Rgb::splat(3.0))];
        let c = Lighting::new(Rgb::splat(ia), &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        prop_assert_eq!(c, KD, "n={} l={} v={} ia={}", n, l, v, ia);
    }

    /// illum 1 is Ka·Ia + Kd·(N·L): no view dependence.
    #[test]
    fn illum1_is_ambient_plus_lambert(n in unit(), l in unit(), v in unit()) {
        let m = lit(&Mtl { illum: Some(1), ..BLOCK });
        let lights = [Light::directional(l, Rgb::WHITE)];
        let ia = Rgb::splat(0.5);
        let c = Lighting::new(ia, &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        let expected = KA * ia + KD * n.dot(l).max(0.0);
        // Tolerance: a few ulps of values ≤ 1 (the model normalises L once more).
        prop_assert!((c - expected).abs().max_channel() < 1e-5, "n={} l={}: expected {:?}, got {:?}", n, l, expected, c);
    }

    /// illum 2 adds Ks·(N·H)^Ns where N·L > 0, the MTL spec's half-vector form.
    #[test]
    fn illum2_adds_the_blinn_highlight(n in unit(), l in unit(), v in unit()) {
        let m = lit(&BLOCK);
        let lights = [Light::directional(l, Rgb::WHITE)];
        let c = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(v)).shade(&m, Vec3::ZERO, n);
        let n_dot_l = n.dot(l);
        let h = (l + v).normalize_or_zero();
        let lobe = if n_dot_l > 0.0 { n.dot(h).max(0.0).powf(NS) } else { 0.0 };
        let expected = KD * n_dot_l.max(0.0) + KS * lobe;
        // Tolerance: (N·H)^20 amplifies an ulp of N·H about 20-fold; 1e-4 is far above that.
        prop_assert!((c - expected).abs().max_channel() < 1e-4, "n={} l={} v={}: expected {:?}, got {:?}", n, l, v, expected, c);
    }
}

#[test]
fn ns_zero_with_illum2_washes_the_lit_side_with_ks() {
    // (N·H)^0 = 1: Ks is added everywhere N·L > 0, and nowhere else.
    let m = lit(&Mtl { ns: Some(0.0), ..BLOCK });
    assert_eq!((m.shininess(), m.lobe()), (0.0, Lobe::BlinnPhong));
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Y));
    let grazing = Vec3::new(0.0, 0.999, 0.0447).normalize(); // N·L ≈ 0.045
    let c = scene.shade(&m, Vec3::ZERO, grazing);
    let expected = KD * grazing.z + KS;
    assert!((c - expected).abs().max_channel() < 1e-6, "expected {expected:?}, got {c:?}");
    let unlit = scene.shade(&m, Vec3::ZERO, Vec3::new(0.0, 0.999, -0.0447).normalize());
    assert_eq!(unlit, Rgb::BLACK);
}

#[test]
fn unknown_and_strict_models_are_named() {
    for illum in [11, 12, u32::MAX] {
        let e = Material::from_mtl(&Mtl { illum: Some(illum), ..BLOCK }, LIN).unwrap_err();
        assert_eq!(e, MtlError::UnknownIllum(illum));
        assert!(e.to_string().contains(&format!("illum {illum} is not an illumination model")), "{e}");
    }
    for illum in 3..=10 {
        let e = Material::from_mtl_strict(&Mtl { illum: Some(illum), ..BLOCK }, LIN).unwrap_err();
        assert_eq!(e, MtlError::UnsupportedIllum(illum));
        assert!(e.to_string().contains(&format!("illum {illum} is not supported in strict mode")), "{e}");
        // Lenient: illum 2's material, with something reported.
        let m = Material::from_mtl(&Mtl { illum: Some(illum), ..BLOCK }, LIN).unwrap();
        assert_eq!((m.illum, m.material), (2, lit(&BLOCK)));
        assert!(!m.dropped.is_empty(), "illum {illum}");
    }
}

#[test]
fn invalid_values_are_named_as_in_mtl() {
    let cases = [
        (Mtl { ka: Some(Rgb::new(f32::NAN, 0.0, 0.0)), ..BLOCK }, "Ka.r"),
        (Mtl { kd: Some(Rgb::new(0.0, 0.0, -0.25)), ..BLOCK }, "Kd.b"),
        (Mtl { ks: Some(Rgb::new(0.0, f32::INFINITY, 0.0)), ..BLOCK }, "Ks.g"),
        (Mtl { ke: Some(Rgb::new(0.0, -1.0, 0.0)), ..BLOCK }, "Ke.g"),
        (Mtl { ns: Some(-2.0), ..BLOCK }, "Ns"),
        // Checked whatever the model, even where the value would not be used.
        (Mtl { illum: Some(0), ns: Some(f32::NAN), ..BLOCK }, "Ns"),
    ];
    for (mtl, field) in cases {
        match Material::from_mtl(&mtl, LIN) {
            Err(MtlError::Invalid(e)) => assert_eq!(e.field(), field, "{mtl:?}"),
            other => panic!("{mtl:?}: expected an error naming {field}, got {other:?}"),
        }
    }
}

#[test]
fn f64_twin_maps_the_same() {
    use phong::f64 as d;
    let m = d::Material::from_mtl(
        &d::Mtl {
            illum: Some(2),
            ka: Some(d::Rgb::splat(0.1)),
            kd: Some(d::Rgb::splat(0.5)),
            ks: Some(d::Rgb::splat(0.25)),
            ns: Some(8.0),
            ..d::Mtl::EMPTY
        },
        LIN,
    )
    .unwrap()
    .material;
    assert_eq!((m.specular(), m.shininess()), (d::Rgb::splat(0.25), 8.0));
}

/// The real files, with what each material must map to: (file, material, illum used,
/// dropped features as logged).
#[cfg(feature = "tobj")]
const REAL: [(&str, &str, u32, &str); 22] = [
    ("tobj/cornell_box.mtl", "white", 1, "nothing"),
    ("tobj/cornell_box.mtl", "red", 2, "texture maps"),
    ("tobj/cornell_box2.mtl", "blue", 2, "nothing"),
    ("tobj/cornell_box2.mtl", "light", 1, "transparency (d/Tr), index of refraction (Ni)"),
    ("tobj/cornell_box2.mtl", "green", 1, "texture maps"),
    ("tinyobjloader/cornell_box.mtl", "white", 1, "nothing"),
    ("tinyobjloader/cornell_box.mtl", "red", 1, "nothing"),
    ("tinyobjloader/cornell_box.mtl", "green", 1, "nothing"),
    ("tinyobjloader/cornell_box.mtl", "blue", 1, "nothing"),
    ("tinyobjloader/cornell_box.mtl", "light", 1, "nothing"),
    ("tinyobjloader/pbr-mat-ext.mtl", "pbr", 1, "texture maps, PBR extensions"),
    ("tinyobjloader/refl.mtl", "white", 1, "texture maps"),
    ("tinyobjloader/refl.mtl", "red", 1, "nothing"),
    ("tinyobjloader/refl.mtl", "green", 1, "nothing"),
    ("tinyobjloader/refl.mtl", "blue", 1, "nothing"),
    ("tinyobjloader/refl.mtl", "light", 1, "nothing"),
    ("tinyobjloader/tr-and-d-issue-43.mtl", "Material.001", 1, "transparency (d/Tr)"),
    ("tinyobjloader/tr-and-d-issue-43.mtl", "Material.002", 1, "transparency (d/Tr)"),
    ("tinyobjloader/texture-options-issue-85.mtl", "default", 1, "texture maps"),
    ("tinyobjloader/texture-options-issue-85.mtl", "bm2", 1, "texture maps"),
    ("tinyobjloader/texture-options-issue-85.mtl", "bm3", 1, "texture maps"),
    ("tinyobjloader/issue-92.mtl", "default", 1, "texture maps"),
];

/// Every material of every real file maps (lenient mode, linear and sRGB) to a lit
/// (illum 1 or 2), finite material that `Material::builder` accepts, with the drops listed in
/// [`REAL`]; nothing is left untested.
#[cfg(feature = "tobj")]
#[test]
fn real_mtl_files_map_to_lit_validated_materials() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mtl/");
    let mut files: Vec<&str> = REAL.iter().map(|r| r.0).collect();
    files.dedup();
    let mut seen = 0;
    for file in files {
        let (materials, _) = tobj::load_mtl(format!("{dir}{file}")).unwrap_or_else(|e| panic!("{file}: {e}"));
        for t in &materials {
            let &(_, _, illum, dropped) = REAL
                .iter()
                .find(|r| r.0 == file && r.1 == t.name)
                .unwrap_or_else(|| panic!("{file}: material {} is not in the table", t.name));
            seen += 1;
            for space in [MtlColorSpace::Linear, MtlColorSpace::Srgb] {
                let m = Material::from_tobj(t, space).unwrap_or_else(|e| panic!("{file} {}: {e}", t.name));
                let got = (m.illum, m.dropped.to_string());
                assert_eq!(got, (illum, dropped.to_string()), "{file} {} ({space:?}): {t:?}", t.name);
                let mat = m.material;
                let again = Material::builder()
                    .ambient(mat.ambient())
                    .diffuse(mat.diffuse())
                    .specular(mat.specular())
                    .shininess(mat.shininess())
                    .build()
                    .and_then(|x| x.with_emission(mat.emission()));
                assert!(again.is_ok(), "{file} {}: not a valid material: {mat:?}", t.name);
                // Lit: the diffuse (or specular) term responds to a light.
                let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
                let on = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT).shade(&mat, Vec3::ZERO, Vec3::Z);
                let off = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT).shade(&mat, Vec3::ZERO, Vec3::Z);
                assert!(on.is_finite() && off.is_finite(), "{file} {}", t.name);
                assert_eq!(on - off, mat.diffuse() + mat.specular(), "{file} {}: lit", t.name);
            }
        }
    }
    assert_eq!(seen, REAL.len(), "every table entry was found in its file");
}

#[cfg(feature = "tobj")]
#[test]
fn ke_is_emission_in_a_real_file() {
    // tobj's cornell_box.mtl: `white` has Kd 1 1 1 and Ke 1 1 1, no illum: a lit, glowing
    // material (before issue 14 it became an unlit Kd emitter and Ke was lost).
    let (materials, _) =
        tobj::load_mtl(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mtl/tobj/cornell_box.mtl")).unwrap();
    let white = materials.iter().find(|m| m.name == "white").unwrap();
    let m = Material::from_tobj(white, MtlColorSpace::Linear).unwrap().material;
    assert_eq!((m.emission(), m.diffuse()), (Rgb::WHITE, Rgb::WHITE));
}
