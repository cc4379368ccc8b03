//! `serde` round trips (feature `serde`): Rgb, Material, Light and their parts come back
//! exactly, in both precisions, and deserialising re-validates.
#![cfg(feature = "serde")]

use glam::Vec3;
use phong::{Light, Lobe, Material, Rgb, Source, Viewer};
use proptest::prelude::*;

/// Serialises to JSON and back, printing the JSON on failure.
fn round_trip<T>(value: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    let json = serde_json::to_string(value).expect("serialise");
    serde_json::from_str(&json).unwrap_or_else(|e| panic!("deserialise {json}: {e}"))
}

fn rgb() -> impl Strategy<Value = Rgb> {
    (0.0f32..4.0, 0.0f32..4.0, 0.0f32..4.0).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn direction() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("non-zero", |v| Vec3::from(*v).length() > 1e-3)
        .prop_map(Vec3::from)
}

proptest! {
    #[test]
    fn rgb_round_trips(c in rgb()) {
        prop_assert_eq!(round_trip(&c), c);
    }

    #[test]
    fn material_round_trips(ka in rgb(), kd in rgb(), ks in rgb(), ke in rgb(), n in 0.0f32..1000.0, phong in any::<bool>()) {
        let lobe = if phong { Lobe::Phong } else { Lobe::BlinnPhong };
        let m = Material::builder().ambient(ka).diffuse(kd).specular(ks).shininess(n).build().unwrap().with_emission(ke).unwrap().with_lobe(lobe);
        prop_assert_eq!(round_trip(&m), m);
    }

    #[test]
    fn lights_round_trip(to_light in direction(), at in direction(), c in rgb(), axis in direction(), cutoff in 0.0f32..1.5, e in 0.0f32..64.0) {
        // Directional lights store a normalised direction, which must come back bit for bit.
        let sun = Light::directional(to_light, c);
        prop_assert_eq!(round_trip(&sun), sun);
        let lamp = Light::point(at * 10.0, c).with_attenuation(1.0, 0.25, 0.125).unwrap().with_spot(axis, cutoff, e).unwrap();
        prop_assert_eq!(round_trip(&lamp), lamp);
    }
}

#[test]
fn f64_twin_round_trips() {
    let m = phong::f64::Material::builder()
        .ambient(phong::f64::Rgb::splat(0.1))
        .diffuse(phong::f64::Rgb::new(0.7, 0.2, 0.1))
        .specular(phong::f64::Rgb::splat(0.3))
        .shininess(0.1 + 0.2) // not a short decimal: the JSON must carry all 17 digits
        .build()
        .unwrap();
    assert_eq!(round_trip(&m), m);
    let l = phong::f64::Light::directional(glam::DVec3::new(1.0, 2.0, 3.0), phong::f64::Rgb::WHITE);
    assert_eq!(round_trip(&l), l);
}

#[test]
fn viewer_and_lobe_round_trip() {
    for v in [Viewer::OPENGL_DEFAULT, Viewer::Local(Vec3::new(1.0, -2.0, 3.5))] {
        assert_eq!(round_trip(&v), v);
    }
    assert_eq!(round_trip(&Lobe::Phong), Lobe::Phong);
}

#[test]
fn the_json_is_readable() {
    // The form a person would write: names, optional fields left out.
    let m: Material = serde_json::from_str(
        r#"{"ambient": {"r": 0.1, "g": 0.1, "b": 0.1}, "diffuse": {"r": 0.8, "g": 0.2, "b": 0.2},
            "specular": {"r": 0.5, "g": 0.5, "b": 0.5}, "shininess": 32}"#,
    )
    .unwrap();
    let expected = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::new(0.8, 0.2, 0.2))
        .specular(Rgb::splat(0.5))
        .shininess(32.0)
        .build()
        .unwrap();
    assert_eq!(m, expected);
    // A hand-written direction is normalised as the constructor would: (3, 0, 4) → (0.6, 0, 0.8).
    let l: Light = serde_json::from_str(
        r#"{"source": {"Directional": {"to_light": [3, 0, 4]}}, "color": {"r": 1, "g": 1, "b": 1}}"#,
    )
    .unwrap();
    assert_eq!(l, Light::directional(Vec3::new(3.0, 0.0, 4.0), Rgb::WHITE));
    assert!(matches!(l.source(), Source::Directional { .. }));
}

#[test]
fn invalid_values_are_refused() {
    let bad_n = r#"{"ambient": {"r": 0, "g": 0, "b": 0}, "diffuse": {"r": 0, "g": 0, "b": 0},
                   "specular": {"r": 0, "g": 0, "b": 0}, "shininess": -1}"#;
    let e = serde_json::from_str::<Material>(bad_n).unwrap_err().to_string();
    assert!(e.contains("invalid shininess = -1"), "{e}");
    let bad_kd = bad_n.replace(r#""diffuse": {"r": 0,"#, r#""diffuse": {"r": -0.5,"#).replace("-1}", "1}");
    let e = serde_json::from_str::<Material>(&bad_kd).unwrap_err().to_string();
    assert!(e.contains("invalid diffuse.r = -0.5"), "{e}");
    let wide_spot = r#"{"source": {"Point": {"position": [0, 0, 1]}}, "color": {"r": 1, "g": 1, "b": 1},
                       "spot": {"direction": [0, 0, -1], "cutoff": 2.0, "exponent": 0}}"#;
    let e = serde_json::from_str::<Light>(wide_spot).unwrap_err().to_string();
    assert!(e.contains("spot.cutoff"), "{e}");
    let no_attenuation = r#"{"source": {"Point": {"position": [0, 0, 1]}}, "color": {"r": 1, "g": 1, "b": 1},
                       "attenuation": {"constant": 0, "linear": 0, "quadratic": 0}}"#;
    let e = serde_json::from_str::<Light>(no_attenuation).unwrap_err().to_string();
    assert!(e.contains("attenuation"), "{e}");
}

proptest! {
    /// Regression: an f32 light widened to f64 (`From<phong::Light>`) keeps its f32 unit
    /// direction, which is unit only to f32 precision; deserialising renormalised it in f64,
    /// so the round trip moved the direction.
    #[test]
    fn widened_f32_lights_round_trip_in_f64(to_light in direction(), c in rgb(), axis in direction(), cutoff in 0.0f32..1.5, e in 0.0f32..64.0) {
        let sun: phong::f64::Light = Light::directional(to_light, c).into();
        prop_assert_eq!(round_trip(&sun), sun);
        let lamp: phong::f64::Light = Light::point(to_light * 10.0, c).with_attenuation(1.0, 0.25, 0.125).unwrap().into();
        prop_assert_eq!(round_trip(&lamp), lamp);
        // A spot keeps its axis, cutoff and exponent exactly; its cached cos(cutoff) is
        // recomputed in f64 on the way in (the widened one is the f32 cosine).
        let spot: phong::f64::Light = Light::point(to_light * 10.0, c).with_spot(axis, cutoff, e).unwrap().into();
        let back = round_trip(&spot);
        prop_assert_eq!((back.source(), back.color(), back.attenuation()), (spot.source(), spot.color(), spot.attenuation()));
        let (a, b) = (back.spot().unwrap(), spot.spot().unwrap());
        prop_assert_eq!((a.direction(), a.cutoff(), a.exponent()), (b.direction(), b.cutoff(), b.exponent()));
    }

    #[test]
    fn per_light_colours_round_trip(to_light in direction(), a in rgb(), d in rgb(), s in rgb()) {
        let l = Light::directional(to_light, Rgb::WHITE).with_ambient(a).with_diffuse(d).with_specular(s);
        prop_assert_eq!(round_trip(&l), l);
    }
}

#[test]
fn f64_directions_that_are_not_unit_are_still_normalised() {
    // The widened-f32 allowance is for f32 values only: an f64 direction off unit by 1e-7
    // (not an f32 value) is normalised on the way in, as `Light::directional` would.
    let json = r#"{"source":{"Directional":{"to_light":[0.6,0.0,0.80000004]}},"color":{"r":1.0,"g":1.0,"b":1.0}}"#;
    let l: phong::f64::Light = serde_json::from_str(json).unwrap();
    let phong::f64::Source::Directional { to_light } = l.source() else { panic!("{l:?}") };
    assert!((to_light.length() - 1.0).abs() < 1e-15, "{to_light}");
}

#[test]
fn light_colour_forms() {
    // A one-colour light is written as `color`; three colours by name.
    let one = Light::directional(Vec3::Z, Rgb::splat(0.5));
    let json = serde_json::to_string(&one).unwrap();
    assert!(json.contains("\"color\"") && !json.contains("\"diffuse\""), "{json}");
    let three = one.with_ambient(Rgb::splat(0.25));
    let json = serde_json::to_string(&three).unwrap();
    assert!(json.contains("\"ambient\"") && json.contains("\"specular\"") && !json.contains("\"color\""), "{json}");
    // `color` with an extra `ambient` reads as the one-colour light plus that ambient.
    let l: Light = serde_json::from_str(
        r#"{"source": {"Directional": {"to_light": [0, 0, 1]}}, "color": {"r": 0.5, "g": 0.5, "b": 0.5},
            "ambient": {"r": 0.25, "g": 0.25, "b": 0.25}}"#,
    )
    .unwrap();
    assert_eq!(l, three);
    // No colour at all is an error naming `color`.
    let e = serde_json::from_str::<Light>(r#"{"source": {"Directional": {"to_light": [0, 0, 1]}}}"#).unwrap_err();
    assert!(e.to_string().contains("color"), "{e}");
}
