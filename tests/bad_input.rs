//! Bad input: every public function and constructor of the f32 API run over arbitrary `f32`
//! bit patterns (NaN of any payload and sign, ±∞, ±0, subnormals, huge values) in every
//! argument. Each property states what the docs promise for that input class:
//! - nothing panics (proptest reports a panic as a failure, with the inputs);
//! - finite input gives finite output (or, where the true result exceeds `f32::MAX`, an
//!   overflow that the f64 twin confirms);
//! - NaN input gives the documented result (NaN, 0, or "unspecified but no panic").
//!
//! `docs/stability.md` ("Bad input") lists what each test pins.

use glam::Vec3;
use phong::batch::{self, BatchError, Samples, Soa3, SoaRgbMut};
use phong::power::{
    Exact, Integer, IntegerWide, Kernel, PolyFast, PolyFine, PolyWide, PowerKernel, Precision, Schlick,
    SphericalGaussian, Table,
};
use phong::reflection::{ambient, blinn_phong, lambert, phong};
use phong::shading::{Flat, Gouraud, PhongShading, Scheme, Triangle};
use phong::srgb::{self, Srgb8};
use phong::{Attenuation, Light, Lighting, Lobe, Material, ParameterError, Rgb, Source, Viewer};
use proptest::prelude::*;

/// The special values every argument must survive, each spelled as its bits where the
/// payload or sign matters.
const SPECIALS: [u32; 18] = [
    0x7fc0_0000, // quiet NaN
    0xffc0_0000, // negative quiet NaN
    0x7f80_0001, // signalling NaN, smallest payload
    0x7fff_ffff, // NaN, largest payload
    0x7f80_0000, // +∞
    0xff80_0000, // −∞
    0x0000_0000, // +0
    0x8000_0000, // −0
    0x0000_0001, // smallest subnormal
    0x8000_0001, // its negative
    0x007f_ffff, // largest subnormal
    0x0080_0000, // f32::MIN_POSITIVE
    0x7f7f_ffff, // f32::MAX
    0xff7f_ffff, // f32::MIN
    0x3f80_0000, // 1
    0xbf80_0000, // −1
    0x3f80_0001, // 1 + ε: a base slightly above 1
    0x3f7f_ffff, // 1 − ε/2
];

/// Any `f32`: uniformly random bits (mostly huge or tiny magnitudes, ~0.4% NaN), the
/// specials, and ordinary values, so every region of the float line is reached.
fn bits() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => any::<u32>().prop_map(f32::from_bits),
        2 => prop::sample::select(&SPECIALS[..]).prop_map(f32::from_bits),
        2 => -2.0f32..2.0,
    ]
}

/// Any finite `f32` (no NaN, no ∞), same mix.
fn finite() -> impl Strategy<Value = f32> {
    bits().prop_map(|x| if x.is_finite() { x } else { 0.5 })
}

fn vec3() -> impl Strategy<Value = Vec3> {
    (bits(), bits(), bits()).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn finite_vec3() -> impl Strategy<Value = Vec3> {
    (finite(), finite(), finite()).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn rgb() -> impl Strategy<Value = Rgb> {
    (bits(), bits(), bits()).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn unit_vec3() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("long enough to normalise", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

fn in_unit(x: f32) -> bool {
    (0.0..=1.0).contains(&x)
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn same_rgb(a: Rgb, b: Rgb) -> bool {
    same(a.r, b.r) && same(a.g, b.g) && same(a.b, b.b)
}

/// A direction as the constructors store it: unit (to rounding), exactly zero, or NaN.
fn is_unit_zero_or_nan(v: Vec3) -> bool {
    v.is_nan() || v == Vec3::ZERO || (v.length() - 1.0).abs() <= 4.0 * f32::EPSILON
}

/// Checks a [`ParameterError`]: the field, the value (bit for bit), and the message.
fn check_error(e: ParameterError, field: &str, value: f32) -> Result<(), TestCaseError> {
    prop_assert_eq!(e.field(), field);
    prop_assert!(same(e.value(), value), "value {} != {}", e.value(), value);
    let msg = e.to_string();
    prop_assert!(msg.contains(field) && msg.contains(&format!("{value}")), "message {msg:?}");
    // The type is a `core::error::Error` (and so `std::error::Error`).
    let as_error: &dyn core::error::Error = &e;
    prop_assert!(as_error.source().is_none());
    Ok(())
}

/// What a validated reflectance / exponent accepts.
fn ok_param(x: f32) -> bool {
    x.is_finite() && x >= 0.0
}

// --- The reflection terms -------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    /// NaN in N or L → NaN; NaN in V or n → NaN on the lit side (`N·L > 0` or NaN), 0
    /// on the unlit side; otherwise (finite or infinite) in [0, 1].
    #[test]
    fn lobes_and_lambert_over_any_bits(n in vec3(), l in vec3(), v in vec3(), s in bits()) {
        let nl_nan = n.is_nan() || l.is_nan();
        // The gate passes where `N·L > 0` or `N·L` is NaN (∞ − ∞ from infinite input).
        let lit = n.dot(l) > 0.0 || n.dot(l).is_nan();
        let d = lambert(n, l);
        if nl_nan { prop_assert!(d.is_nan(), "lambert {d}"); } else { prop_assert!(in_unit(d), "lambert {d}"); }
        for (name, t) in [("phong", phong(n, l, v, s)), ("blinn_phong", blinn_phong(n, l, v, s))] {
            if nl_nan || (lit && (v.is_nan() || s.is_nan())) {
                prop_assert!(t.is_nan(), "{name} = {t}, expected NaN");
            } else if v.is_nan() || s.is_nan() {
                prop_assert_eq!(t, 0.0, "{} on the unlit side", name);
            } else {
                prop_assert!(in_unit(t), "{name} = {t}, expected [0, 1]");
            }
        }
    }

    /// The ambient term is the plain product, channel by channel, NaN and ∞ included.
    #[test]
    fn ambient_is_the_product(ia in rgb(), ka in rgb()) {
        let c = ambient(ia, ka);
        prop_assert!(same(c.r, ia.r * ka.r) && same(c.g, ia.g * ka.g) && same(c.b, ia.b * ka.b));
    }

    /// `Rgb`'s helpers: `saturate` lands in [0, 1] or keeps NaN; predicates agree with
    /// the channels.
    #[test]
    fn rgb_helpers_over_any_bits(c in rgb(), k in bits()) {
        let s = c.saturate();
        for (x, y) in [(c.r, s.r), (c.g, s.g), (c.b, s.b)] {
            prop_assert!(if x.is_nan() { y.is_nan() } else { in_unit(y) }, "saturate({x}) = {y}");
        }
        prop_assert_eq!(c.is_nan(), c.r.is_nan() || c.g.is_nan() || c.b.is_nan());
        prop_assert_eq!(c.is_finite(), c.r.is_finite() && c.g.is_finite() && c.b.is_finite());
        let a = c.abs();
        prop_assert!(same(a.r, c.r.abs()) && same(a.g, c.g.abs()) && same(a.b, c.b.abs()));
        let m = c.max_channel();
        prop_assert!(c.is_nan() || m == c.r.max(c.g).max(c.b), "max_channel {m}");
        let _ = (c + c, c - c, c * c, c * k, k * c, <[f32; 3]>::from(c), Vec3::from(c));
    }

    /// sRGB: encode/decode give [0, 1] or NaN for NaN; the 8-bit forms never panic and
    /// map NaN to code 0.
    #[test]
    fn srgb_over_any_bits(x in bits(), c in rgb(), code in any::<u8>()) {
        for (name, y) in [("encode", srgb::encode(x)), ("decode", srgb::decode(x))] {
            prop_assert!(if x.is_nan() { y.is_nan() } else { in_unit(y) }, "{name}({x}) = {y}");
        }
        let e = srgb::encode_u8(x);
        if x.is_nan() || x <= 0.0 { prop_assert_eq!(e, 0); }
        if x >= 1.0 { prop_assert_eq!(e, 255); }
        let d = srgb::decode_u8(code);
        prop_assert!(in_unit(d));
        let p = Srgb8::from_linear(c);
        prop_assert_eq!(p, Srgb8::new(srgb::encode_u8(c.r), srgb::encode_u8(c.g), srgb::encode_u8(c.b)));
        prop_assert!(p.to_linear().is_finite());
    }
}

// --- Lights, materials, viewer --------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    /// Directions are stored unit, zero (for a zero vector) or NaN (NaN, or an infinite
    /// component: no single direction). Finite non-zero input always gets a unit vector.
    #[test]
    fn directional_light_and_viewer_directions(d in vec3(), p in vec3(), c in rgb()) {
        let Source::Directional { to_light } = Light::directional(d, c).source() else {
            return Err(TestCaseError::fail("not directional"));
        };
        prop_assert!(is_unit_zero_or_nan(to_light), "{d:?} -> {to_light:?}");
        if d.is_finite() {
            prop_assert!(!to_light.is_nan(), "finite {d:?} -> {to_light:?}");
            prop_assert_eq!(to_light == Vec3::ZERO, d == Vec3::ZERO);
        } else {
            prop_assert!(to_light.is_nan(), "non-finite {:?} -> {:?}", d, to_light);
        }
        for viewer in [Viewer::Infinite(d), Viewer::Local(d)] {
            let v = viewer.to_viewer(p);
            prop_assert!(is_unit_zero_or_nan(v), "{viewer:?} at {p:?} -> {v:?}");
            if matches!(viewer, Viewer::Infinite(_)) && d.is_finite() {
                prop_assert!(!v.is_nan());
            }
        }
    }

    /// `with_attenuation`: accepted exactly when each coefficient is finite and ≥ 0 and
    /// one is > 0; otherwise the error names the first bad field and its value.
    #[test]
    fn attenuation_validation(kc in bits(), kl in bits(), kq in bits(), pos in vec3()) {
        let r = Light::point(pos, Rgb::WHITE).with_attenuation(kc, kl, kq);
        let first_bad = [("attenuation.constant", kc), ("attenuation.linear", kl), ("attenuation.quadratic", kq)]
            .into_iter()
            .find(|(_, x)| !ok_param(*x));
        match (r, first_bad) {
            (Err(e), Some((field, value))) => check_error(e, field, value)?,
            (Err(e), None) => {
                prop_assert!(kc == 0.0 && kl == 0.0 && kq == 0.0);
                prop_assert_eq!(e.field(), "attenuation");
            }
            (Ok(l), None) => {
                prop_assert!(kc > 0.0 || kl > 0.0 || kq > 0.0);
                prop_assert_eq!(l.attenuation(), Attenuation { constant: kc, linear: kl, quadratic: kq });
            }
            (Ok(_), Some(bad)) => return Err(TestCaseError::fail(format!("accepted {bad:?}"))),
        }
    }

    /// `with_spot`: cutoff in [0, π/2] and a finite exponent ≥ 0; the spot factor is in
    /// [0, 1] for any non-NaN direction, NaN for a NaN one.
    #[test]
    fn spot_validation_and_factor(dir in vec3(), cutoff in bits(), e in bits(), from in vec3()) {
        let r = Light::point(Vec3::ZERO, Rgb::WHITE).with_spot(dir, cutoff, e);
        let cut_ok = (0.0..=core::f32::consts::FRAC_PI_2).contains(&cutoff);
        match r {
            Err(err) if !cut_ok => check_error(err, "spot.cutoff", cutoff)?,
            Err(err) => { prop_assert!(!ok_param(e)); check_error(err, "spot.exponent", e)?; }
            Ok(light) => {
                prop_assert!(cut_ok && ok_param(e));
                let spot = light.spot().unwrap();
                prop_assert!(is_unit_zero_or_nan(spot.direction()));
                let f = spot.factor(from);
                let nan_in = from.is_nan() || spot.direction().is_nan();
                // A NaN dot product (∞·0, ∞ − ∞) also counts: factor() returns it.
                let c = from.dot(spot.direction());
                prop_assert!(if nan_in || c.is_nan() { f.is_nan() } else { in_unit(f) }, "factor({from:?}) = {f}");
            }
        }
    }

    /// `Material::builder` and `with_emission`: accepted exactly when every channel and the
    /// shininess are finite and ≥ 0; the error names the first bad one, in argument order.
    #[test]
    fn material_validation(ka in rgb(), kd in rgb(), ks in rgb(), ke in rgb(), n in bits()) {
        let fields = [
            ("ambient.r", ka.r), ("ambient.g", ka.g), ("ambient.b", ka.b),
            ("diffuse.r", kd.r), ("diffuse.g", kd.g), ("diffuse.b", kd.b),
            ("specular.r", ks.r), ("specular.g", ks.g), ("specular.b", ks.b),
            ("shininess", n),
        ];
        match (Material::builder().ambient(ka).diffuse(kd).specular(ks).shininess(n).build(), fields.into_iter().find(|(_, x)| !ok_param(*x))) {
            (Err(e), Some((field, value))) => check_error(e, field, value)?,
            (Ok(m), None) => {
                prop_assert_eq!((m.ambient(), m.diffuse(), m.specular(), m.shininess()), (ka, kd, ks, n));
                let em = [("emission.r", ke.r), ("emission.g", ke.g), ("emission.b", ke.b)];
                match (m.with_emission(ke), em.into_iter().find(|(_, x)| !ok_param(*x))) {
                    (Err(e), Some((field, value))) => check_error(e, field, value)?,
                    (Ok(m), None) => prop_assert_eq!(m.emission(), ke),
                    (r, bad) => return Err(TestCaseError::fail(format!("{r:?} for {bad:?}"))),
                }
            }
            (r, bad) => return Err(TestCaseError::fail(format!("{r:?} for {bad:?}"))),
        }
    }

    /// `Light::incident` for validated lights at any position: direction unit, zero or
    /// NaN; distance and factor ≥ 0 or NaN; all finite-or-∞ (never NaN) when the light and
    /// the point are finite, however far apart (the difference may overflow f32).
    #[test]
    fn incident_over_any_position(pos in vec3(), at in vec3(), kq in 0.0f32..4.0, cutoff in 0.0f32..1.5, spot_dir in finite_vec3()) {
        let base = Light::point(at, Rgb::WHITE);
        let lights = [
            base,
            base.with_attenuation(1.0, 0.0, kq).unwrap(),
            base.with_attenuation(0.0, 0.0, 1.0).unwrap(),
            base.with_spot(spot_dir, cutoff, 2.0).unwrap(),
            Light::directional(at, Rgb::WHITE).with_spot(spot_dir, cutoff, 0.0).unwrap(),
        ];
        for light in lights {
            let i = light.incident(pos);
            prop_assert!(is_unit_zero_or_nan(i.to_light), "{light:?} at {pos:?}: {i:?}");
            prop_assert!(i.distance.is_nan() || i.distance >= 0.0, "{i:?}");
            prop_assert!(i.factor.is_nan() || i.factor >= 0.0, "{i:?}");
            if pos.is_finite() && at.is_finite() {
                prop_assert!(!i.to_light.is_nan() && !i.distance.is_nan() && !i.factor.is_nan(), "{light:?} at {pos:?}: {i:?}");
            }
        }
    }

    /// `Attenuation::factor` over any coefficients and distance (the fields are public and
    /// unvalidated): no panic, and ≥ 0 or NaN for non-negative coefficients.
    #[test]
    fn attenuation_factor_over_any_bits(kc in bits(), kl in bits(), kq in bits(), d in bits()) {
        let f = Attenuation { constant: kc, linear: kl, quadratic: kq }.factor(d);
        // −0 coefficients are excluded: 1/(−0) = −∞ is IEEE's answer for a raw all-(−0)
        // struct (the validated builder refuses all-zero coefficients).
        if [kc, kl, kq, d].iter().all(|x| *x >= 0.0 && x.is_sign_positive()) {
            prop_assert!(f.is_nan() || f >= 0.0, "{f}");
        }
    }
}

// --- The sum over lights --------------------------------------------------------------

/// A light built from raw bits through the public constructors (which may refuse them).
fn any_light() -> impl Strategy<Value = Light> {
    (vec3(), rgb(), any::<bool>(), (bits(), bits(), bits()), (vec3(), bits(), bits())).prop_map(
        |(p, c, point, (kc, kl, kq), (sd, cut, se))| {
            let l = if point { Light::point(p, c) } else { Light::directional(p, c) };
            let l = l.with_attenuation(kc, kl, kq).unwrap_or(l);
            l.with_spot(sd, cut, se).unwrap_or(l)
        },
    )
}

fn any_material() -> impl Strategy<Value = Material> {
    (rgb(), rgb(), rgb(), bits(), any::<bool>()).prop_map(|(ka, kd, ks, n, phong_lobe)| {
        let ok = |c: Rgb| if c.is_finite() { c.abs() } else { Rgb::splat(0.5) };
        let n = if n.is_finite() { n.abs() } else { 8.0 };
        let lobe = if phong_lobe { Lobe::Phong } else { Lobe::BlinnPhong };
        Material::builder()
            .ambient(ok(ka))
            .diffuse(ok(kd))
            .specular(ok(ks))
            .shininess(n)
            .build()
            .unwrap()
            .with_lobe(lobe)
    })
}

fn any_viewer() -> impl Strategy<Value = Viewer> {
    (vec3(), any::<bool>()).prop_map(|(v, local)| if local { Viewer::Local(v) } else { Viewer::Infinite(v) })
}

/// A colour in the documented range of light colours: finite and ≥ 0 (not validated by
/// the API; a negative light can make `−∞ + ∞`).
fn valid_light_rgb(c: Rgb) -> bool {
    c.is_finite() && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0
}

/// Whether every number a scene holds is finite and every light colour ≥ 0 (lights,
/// viewer, ambient).
fn finite_scene(ia: Rgb, lights: &[Light], viewer: Viewer) -> bool {
    let v = match viewer {
        Viewer::Infinite(v) | Viewer::Local(v) => v,
    };
    valid_light_rgb(ia)
        && v.is_finite()
        && lights.iter().all(|l| {
            let p = match l.source() {
                Source::Directional { to_light } => to_light,
                Source::Point { position } => position,
            };
            let spot_ok = l.spot().is_none_or(|s| s.direction().is_finite());
            p.is_finite() && valid_light_rgb(l.color()) && spot_ok
        })
}

fn widen(lights: &[Light]) -> Vec<phong::f64::Light> {
    lights.iter().map(|l| phong::f64::Light::from(*l)).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    /// `Lighting::shade` over any scene: no panic, `shade == shade_parts().total()` bit
    /// for bit, and a finite scene with a unit normal gives a colour that is not NaN, and
    /// finite wherever the f64 twin's exact-range result fits in f32.
    #[test]
    fn shade_over_any_scene(
        ia in rgb(), lights in prop::collection::vec(any_light(), 0..4), viewer in any_viewer(),
        m in any_material(), p in vec3(), n in vec3(), unit_n in unit_vec3(),
    ) {
        let scene = Lighting::new(ia, &lights, viewer);
        for normal in [n, unit_n] {
            let c = scene.shade(&m, p, normal);
            prop_assert!(same_rgb(c, scene.shade_parts(&m, p, normal).total()));
        }
        if finite_scene(ia, &lights, viewer) && p.is_finite() {
            let c = scene.shade(&m, p, unit_n);
            prop_assert!(!c.is_nan(), "NaN from a finite scene: {c:?}\n{lights:?}\n{viewer:?}\n{m:?}\np = {p:?}, n = {unit_n:?}");
            let l64 = widen(&lights);
            let s64 = phong::f64::Lighting::new(ia.into(), &l64, viewer.into());
            let c64 = s64.shade(&m.into(), p.as_dvec3(), unit_n.as_dvec3());
            let fits = |x: f64| x.abs() < f64::from(f32::MAX) / 4.0;
            for (x, x64) in [(c.r, c64.r), (c.g, c64.g), (c.b, c64.b)] {
                if fits(x64) {
                    prop_assert!(x.is_finite(), "overflow in f32 ({x}) where f64 gives {x64}\n{lights:?}\n{viewer:?}\n{m:?}\np = {p:?}");
                }
            }
        }
    }

    /// A NaN normal gives NaN as soon as one light reaches the point (factor ≠ 0): the
    /// gate lets a NaN `N·L` through so it shows.
    #[test]
    fn nan_normal_shows(m in any_material(), l in unit_vec3(), which in 0usize..3) {
        let lights = [Light::directional(l, Rgb::WHITE)];
        let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
        let mut n = Vec3::Z.to_array();
        n[which] = f32::NAN;
        prop_assert!(scene.shade(&m, Vec3::ZERO, Vec3::from_array(n)).is_nan());
    }

    /// With only directional lights and an infinite viewer the position is never read:
    /// any bits there, NaN included, give the same colour bit for bit.
    #[test]
    fn position_is_not_read_without_point_lights(m in any_material(), l in unit_vec3(), n in unit_vec3(), p in vec3()) {
        let lights = [Light::directional(l, Rgb::WHITE)];
        let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Infinite(Vec3::new(0.0, 0.6, 0.8)));
        prop_assert!(same_rgb(scene.shade(&m, p, n), scene.shade(&m, Vec3::ZERO, n)));
    }
}

/// Regressions found by the properties above (see docs/stability.md, "Findings").
#[test]
fn overflow_regressions_give_no_nan() {
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.0, 0.8, 0.8))
        .specular(Rgb::new(0.0, 0.0, 0.5))
        .shininess(10.0)
        .build()
        .unwrap();
    // 1. A point light 2.4e38 away: the distance overflows to ∞ and Horner's attenuation
    //    made 0·∞ = NaN; now the limit 1/kc.
    let far = [Light::point(Vec3::new(0.0, 0.0, 1.2e38), Rgb::WHITE)];
    let c = Lighting::new(Rgb::BLACK, &far, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::new(0.0, 0.0, -1.2e38), Vec3::Z);
    assert!(!c.is_nan(), "{c:?}");
    // 2. Finite points whose difference overflows f32 (3e38 − (−3e38)): the direction was NaN.
    let l = Light::point(Vec3::new(0.0, 0.0, 3e38), Rgb::WHITE);
    let i = l.incident(Vec3::new(0.0, 0.0, -3e38));
    assert_eq!((i.to_light, i.distance, i.factor), (Vec3::Z, f32::INFINITY, 1.0));
    assert_eq!(Viewer::Local(Vec3::new(3e38, 0.0, 0.0)).to_viewer(Vec3::new(-3e38, 0.0, 0.0)), Vec3::X);
    // 3. An inverse-square light 1e-30 away: the factor overflows to ∞, and ∞ · (kd = 0)
    //    was NaN in the red channel; the exact value there is 0.
    let near = [Light::point(Vec3::new(0.0, 0.0, 1e-30), Rgb::WHITE).with_attenuation(0.0, 0.0, 1.0).unwrap()];
    let c = Lighting::new(Rgb::BLACK, &near, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, Vec3::Z);
    assert_eq!(c.r, 0.0, "{c:?}");
    assert!(c.g.is_infinite() && c.b.is_infinite(), "{c:?}"); // 1e60 really overflows f32
    let k = Exact::new(10.0);
    let c = Lighting::new(Rgb::BLACK, &near, Viewer::OPENGL_DEFAULT).shade_with(&k, &m, Vec3::ZERO, Vec3::Z);
    assert_eq!(c.r, 0.0, "{c:?}");
    // 4. (Found by the fuzzer.) kc = 3.6e-43 overflows the attenuation to ∞, and a zero
    //    spot direction gives spot factor 0: ∞·0 was a NaN factor; now 0, no light.
    let spot = Light::point(Vec3::new(0.015, 0.0, 0.0), Rgb::WHITE)
        .with_attenuation(3.57e-43, 0.0, 0.0)
        .unwrap()
        .with_spot(Vec3::ZERO, 0.0, 0.0)
        .unwrap();
    assert_eq!(spot.incident(Vec3::ZERO).factor, 0.0);
    let c = Lighting::new(Rgb::BLACK, &[spot], Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, Vec3::X);
    assert_eq!(c, Rgb::BLACK);
}

/// Found by the fuzzer (`fuzz/`, area 0): a NaN normal with `L = −V` (here both zero)
/// reached the "H undefined" branch, which returned 0 and so gave `0^0 = 1` (or 0),
/// hiding the NaN the docs promise for NaN in N.
#[test]
fn nan_normal_with_opposite_light_and_viewer_is_nan() {
    let n = Vec3::new(f32::NAN, 2.7e-43, 0.0);
    for (l, v) in
        [(Vec3::ZERO, Vec3::ZERO), (Vec3::Z, Vec3::NEG_Z), (Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, -0.6, -0.8))]
    {
        for s in [0.0, 1.0, 50.0] {
            let t = blinn_phong(n, l, v, s);
            assert!(t.is_nan(), "blinn_phong({n}, {l}, {v}, {s}) = {t}, expected NaN");
        }
    }
}

// --- Shading schemes ------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Every scheme and the chooser over triangles, barycentrics and tolerances of any
    /// bits: no panic; a finite triangle with finite (any-length) vertex normals in a
    /// finite, moderate scene gives no NaN, and the chooser returns Phong shading for a
    /// NaN or negative tolerance.
    #[test]
    fn schemes_over_any_bits(
        pos in [vec3(), vec3(), vec3()], nor in [vec3(), vec3(), vec3()], bary in vec3(), tol in bits(),
        vertex in any::<usize>(), m in any_material(), l in unit_vec3(), point in any::<bool>(),
    ) {
        let light = if point { Light::point(l * 3.0, Rgb::WHITE) } else { Light::directional(l, Rgb::WHITE) };
        let lights = [light];
        let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
        let t = Triangle::new(pos, nor);
        let _ = (t.centroid(), t.face_normal(), t.position_at(bary), t.normal_at(bary));
        let flat = Flat::new(&scene, &m, &t);
        let prov = Flat::provoking(&scene, &m, &t, vertex);
        let gouraud = Gouraud::new(&scene, &m, &t);
        let ps = PhongShading::new(&scene, &m, &t);
        let _ = (flat.color(), prov.color(), gouraud.colors(), ps.normal_at(bary));
        let mut colors = vec![flat.at(bary), prov.at(bary), gouraud.at(bary), ps.at(bary)];
        for s in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
            let p = s.prepare(&scene, &m, &t);
            prop_assert_eq!(p.scheme(), s);
            colors.push(p.at(bary));
        }
        let chosen = Scheme::cheapest(&scene, &m, &t, tol);
        if tol.is_nan() || tol < 0.0 {
            prop_assert_eq!(chosen, Scheme::Phong);
        }
        let b = Scheme::error_bounds(&scene, &m, &t);
        prop_assert!(!b.flat.is_nan() && !b.gouraud.is_nan(), "{b:?}");
        // "Finite and moderate": a scene in a box of ±1e6 and barycentrics in [−2, 2] (a
        // rasteriser's, slightly outside the face), so no product can overflow.
        let moderate = |v: Vec3| v.is_finite() && v.abs().max_element() < 1e6;
        let bary_ok = bary.is_finite() && bary.abs().max_element() <= 2.0;
        if pos.iter().all(|p| moderate(*p)) && nor.iter().all(|n| moderate(*n)) && bary_ok {
            for c in colors {
                prop_assert!(!c.is_nan(), "NaN colour {c:?} for {t:?} at {bary:?}");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    /// The triangle's geometry at every finite scale (issue 12: NaN face normals beyond
    /// 1e18, non-unit interpolated normals for weights below 1e-18): for finite corners and
    /// unit vertex normals, the face normal is unit; for finite weights with a non-zero,
    /// finite sum of magnitudes, so is the interpolated normal; for finite corners and
    /// weights in [0, 1] summing to 1 the position is finite, and so is the centroid.
    #[test]
    fn geometry_is_unit_at_any_finite_scale(
        pos in [finite_vec3(), finite_vec3(), finite_vec3()], nor in [unit_vec3(), unit_vec3(), unit_vec3()],
        bary in finite_vec3(), a in 0.0f32..=1.0, b in 0.0f32..=1.0,
    ) {
        let t = Triangle::new(pos, nor);
        let f = t.face_normal();
        prop_assert!((f.length() - 1.0).abs() <= 4.0 * f32::EPSILON, "face normal {f} of {t:?}");
        let scale = bary.abs().element_sum();
        if scale > 0.0 && scale.is_finite() {
            let n = t.normal_at(bary);
            prop_assert!((n.length() - 1.0).abs() <= 4.0 * f32::EPSILON, "normal {n} at {bary:?} of {t:?}");
        }
        let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
        let p = t.position_at(Vec3::new(1.0 - a - b, a, b));
        prop_assert!(p.is_finite(), "position {p} of {t:?}");
        prop_assert!(t.centroid().is_finite(), "centroid {} of {t:?}", t.centroid());
    }
}

/// Found by the fuzzer (area 4): a light of colour −2e18 (light colours are documented
/// ≥ 0 but not validated) made the error bounds negative, and `Scheme::cheapest` with a
/// negative tolerance answered `Flat`, against its docs ("a negative or NaN tolerance:
/// Phong"). Now the tolerance is checked first.
#[test]
fn negative_tolerance_always_chooses_phong_shading() {
    let lights = [Light::point(Vec3::splat(-2e18), Rgb::splat(-2e18))];
    let scene = Lighting::new(Rgb::splat(-0.0014), &lights, Viewer::Infinite(Vec3::splat(-0.0014)));
    let t = Triangle::new(
        [Vec3::splat(-0.0014), Vec3::new(-0.0014, 3.5e9, -0.0014), Vec3::splat(-0.0014)],
        [Vec3::new(-0.0014, -0.0014, -1.7e18), Vec3::new(-2e18, -2e18, 2e-38), Vec3::ZERO],
    );
    // The case really has negative bounds (else this test would not exercise the guard).
    let b = Scheme::error_bounds(&scene, &Material::OPENGL_DEFAULT, &t);
    assert!(b.flat.r < -1.0, "{b:?}");
    for tol in [-0.0014, -1.0, f32::NEG_INFINITY, f32::NAN] {
        let s = Scheme::cheapest(&scene, &Material::OPENGL_DEFAULT, &t, tol);
        assert_eq!(
            s,
            Scheme::Phong,
            "tolerance {tol}: {:?}",
            Scheme::error_bounds(&scene, &Material::OPENGL_DEFAULT, &t)
        );
    }
}

// --- Power kernels and the kernel entry points ----------------------------------------

/// Every kernel, built for exponent `n` through its public constructor.
fn kernels(n: f32) -> Vec<Kernel> {
    let mut k = vec![
        Kernel::Exact(Exact::new(n)),
        Kernel::PolyWide(PolyWide::new(n)),
        Kernel::PolyFine(PolyFine::new(n)),
        Kernel::PolyFast(PolyFast::new(n)),
        Kernel::Table(Table::new(n)),
        Kernel::Schlick(Schlick::new(n)),
        Kernel::SphericalGaussian(SphericalGaussian::new(n)),
    ];
    k.extend(Integer::new(n).map(Kernel::Integer));
    k.extend(IntegerWide::new(n).map(Kernel::IntegerWide));
    k.extend(Kernel::every(n));
    k.extend(Precision::ALL.iter().map(|p| p.kernel(n)));
    k
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    /// Every kernel for every exponent bit pattern: the stored exponent is in
    /// [0, f32::MAX]; `pow` of a non-NaN base is in [0, 1] (the shared contract), `n = 0`
    /// gives 1; a NaN base is unspecified but must not panic.
    #[test]
    fn kernels_over_any_bits(n in bits(), x in bits(), xs in prop::array::uniform16(bits())) {
        for k in kernels(n) {
            let e = k.exponent();
            prop_assert!((0.0..=f32::MAX).contains(&e), "{}: exponent {e} for n = {n}", k.name());
            let y = k.pow(x);
            if !x.is_nan() {
                prop_assert!(in_unit(y), "{}(n = {n}).pow({x}) = {y}", k.name());
                if e == 0.0 {
                    prop_assert_eq!(y, 1.0, "{}: x^0", k.name());
                }
            }
            let mut b = xs;
            k.pow_block::<false>(&mut b);
            let mut bf = xs;
            k.pow_block::<true>(&mut bf);
            for i in 0..16 {
                if !xs[i].is_nan() {
                    prop_assert!(in_unit(b[i]) && in_unit(bf[i]), "{} block lane {i}: {} -> {} / {}", k.name(), xs[i], b[i], bf[i]);
                }
            }
            let _ = (k.error_bound(), k.cost());
        }
        for p in Precision::ALL {
            let _ = (p.tolerance(), p.input_limit());
            if let Some(b) = p.kernel(n).error_bound() {
                prop_assert!(p.accepts(b), "{p:?} chose a kernel it does not accept for n = {n}");
            }
        }
    }

    /// `shade_with` agrees with `shade` in what it promises for bad input: no panic, a
    /// finite scene with a unit normal gives no NaN for every kernel.
    #[test]
    fn shade_with_over_any_bits(
        ia in rgb(), lights in prop::collection::vec(any_light(), 0..3), viewer in any_viewer(),
        m in any_material(), p in vec3(), n in vec3(), unit_n in unit_vec3(), kn in bits(),
    ) {
        let scene = Lighting::new(ia, &lights, viewer);
        let finite = finite_scene(ia, &lights, viewer) && p.is_finite();
        // With `Exact` at the material's exponent, `shade_with` is `shade`, bit for bit.
        let exact = Exact::new(m.shininess());
        prop_assert!(same_rgb(scene.shade_with(&exact, &m, p, n), scene.shade(&m, p, n)));
        for k in kernels(kn) {
            let _ = scene.shade_with(&k, &m, p, n);
            let c = scene.shade_with(&k, &m, p, unit_n);
            prop_assert!(same_rgb(c, scene.shade_parts_with(&k, &m, p, unit_n).total()));
            // The NaN contract is `shade`'s, whatever the kernel does with a NaN base (a
            // NaN viewer makes every lobe base NaN). Other NaNs (∞ − ∞ of the sums) depend on
            // the kernel's exponent and value, which may differ from `shade`'s powf.
            let nan_viewer = match viewer {
                Viewer::Infinite(d) | Viewer::Local(d) => d.is_nan(),
            };
            if nan_viewer && scene.shade(&m, p, n).is_nan() {
                prop_assert!(scene.shade_with(&k, &m, p, n).is_nan(), "{}: shade is NaN, shade_with not", k.name());
            }
            if finite {
                prop_assert!(!c.is_nan(), "{}: NaN from a finite scene {c:?}", k.name());
            }
        }
    }
}

// --- Batch ----------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The batch entry points over any bits and any lengths: no panic; a length mismatch
    /// anywhere is `LengthMismatch` and nothing is written; missing positions where they
    /// are needed is `PositionsRequired`.
    #[test]
    fn batch_over_any_bits(
        lens in [0usize..40, 0usize..40, 0usize..40],
        vals in prop::collection::vec(bits(), 120), point in any::<bool>(), local in any::<bool>(),
        give_positions in any::<bool>(), m in any_material(), l in unit_vec3(),
    ) {
        let light = if point { Light::point(l * 3.0, Rgb::WHITE) } else { Light::directional(l, Rgb::WHITE) };
        let lights = [light];
        let viewer = if local { Viewer::Local(Vec3::new(0.0, 0.0, 5.0)) } else { Viewer::OPENGL_DEFAULT };
        let scene = Lighting::new(Rgb::splat(0.1), &lights, viewer);
        let [a, b, c] = lens;
        let (x, y, z) = (&vals[..a], &vals[40..40 + b], &vals[80..80 + c]);
        let normals = Soa3 { x, y, z };
        let positions = give_positions.then_some(Soa3 { x: z, y: x, z: y });
        let sentinel = -7.0f32;
        let (mut r, mut g, mut bl) = (vec![sentinel; a], vec![sentinel; a], vec![sentinel; a]);
        let k = Exact::new(m.shininess());
        let samples = Samples { positions, ..Samples::new(normals) };
        let res = batch::shade(&scene, &m, &k, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl });
        let needs = point || local;
        if a != b || a != c {
            prop_assert!(matches!(res, Err(BatchError::LengthMismatch { .. })), "{res:?}");
        } else if needs && !give_positions {
            prop_assert_eq!(res, Err(BatchError::PositionsRequired));
        } else {
            prop_assert_eq!(res, Ok(()));
        }
        if res.is_err() {
            prop_assert!(r.iter().chain(&g).chain(&bl).all(|v| *v == sentinel), "written despite {res:?}");
            prop_assert!(!res.unwrap_err().to_string().is_empty());
        }
        // The other two entry points, on the same inputs.
        let (mut r, mut g, mut bl) = (vec![0.0; a], vec![0.0; a], vec![0.0; a]);
        let r2 = batch::shade_at(&scene, &m, Precision::Srgb8, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl });
        prop_assert_eq!(r2.is_ok(), res.is_ok());
        for kernel in kernels(m.shininess()) {
            let r3 = batch::shade_kernel(&scene, &m, &kernel, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl });
            prop_assert_eq!(r3.is_ok(), res.is_ok());
        }
    }

    /// Mismatched output slices are refused too.
    #[test]
    fn batch_refuses_mismatched_output(n in 0usize..33, dr in 0usize..3, dg in 0usize..3) {
        prop_assume!(dr != 0 || dg != 0);
        let scene = Lighting::new(Rgb::splat(0.1), &[], Viewer::OPENGL_DEFAULT);
        let z = vec![1.0f32; n];
        let (mut r, mut g, mut b) = (vec![0.0; n + dr], vec![0.0; n + dg], vec![0.0; n]);
        let res = batch::shade(&scene, &Material::OPENGL_DEFAULT, &Exact::new(1.0), Soa3 { x: &z, y: &z, z: &z }.into(),
            SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
        let slice = if dr != 0 { "out.r" } else { "out.g" };
        let found = if dr != 0 { n + dr } else { n + dg };
        prop_assert_eq!(res, Err(BatchError::LengthMismatch { slice, expected: n, found }));
    }
}

/// `BatchError` and `ParameterError` are errors in the `std`/`core` sense.
#[test]
fn error_types_implement_error() {
    fn is_error<E: core::error::Error + Send + Sync + 'static>() {}
    is_error::<ParameterError>();
    is_error::<BatchError>(); // in every feature set (it was `std`-only, failing libm doctests)
}

// --- BRDF, MTL mapping, GPU layout ----------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1024))]

    /// The `brdf` module (issue-brdf) over any bits: no panic anywhere; with unit N, L, V,
    /// a finite exponent ≥ 0 and `u` in [0, 1)², every value, pdf and sample is non-NaN
    /// and non-negative (pdfs and BRDF values), and sampled directions are unit.
    #[test]
    fn brdf_over_any_bits(
        n in vec3(), l in vec3(), v in vec3(), s in bits(), u in [bits(), bits()], kd in rgb(), ks in rgb(),
        un in unit_vec3(), ul in unit_vec3(), uv in unit_vec3(), us in 0.0f32..2000.0, uu in [0.0f32..1.0, 0.0f32..1.0],
    ) {
        use phong::brdf::{self, BlinnPhongNorm, Brdf, SpecularLobe};
        let norms = [BlinnPhongNorm::Exact, BlinnPhongNorm::Approximate, BlinnPhongNorm::Microfacet];
        let lobes = [SpecularLobe::ModifiedPhong, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact)];
        // Anything goes: no panic.
        for norm in norms {
            let _ = (brdf::blinn_phong(n, l, v, s, norm), brdf::blinn_phong_normalization(s, norm));
        }
        let _ = (brdf::lambert(n, l, v), brdf::modified_phong(n, l, v, s), brdf::modified_phong_normalization(s));
        let _ = (brdf::cosine_pdf(n, l), brdf::sample_cosine(n, u), brdf::modified_phong_pdf(n, l, v, s));
        let _ = (brdf::sample_modified_phong(n, v, s, u), brdf::blinn_phong_pdf(n, l, v, s), brdf::sample_blinn_phong(n, v, s, u));
        let _ = (brdf::check_energy(kd, ks), brdf::conserve_energy(kd, ks));
        for lobe in lobes {
            for b in [Brdf::new(kd, ks, s, lobe), Brdf::new_rescaled(kd, ks, s, lobe)].into_iter().flatten() {
                let _ = (b.eval(n, l, v), b.pdf(n, l, v), b.sample(n, v, u), b.specular_probability());
                let _ = (b.diffuse(), b.specular(), b.shininess(), b.lobe());
            }
        }
        // Valid input: non-NaN, non-negative.
        let ok = |x: f32| !x.is_nan() && x >= 0.0;
        for norm in norms {
            let f = brdf::blinn_phong(un, ul, uv, us, norm);
            prop_assert!(ok(f), "blinn_phong brdf {f} ({norm:?}, n = {us})");
        }
        for (name, x) in [
            ("lambert", brdf::lambert(un, ul, uv)),
            ("modified_phong", brdf::modified_phong(un, ul, uv, us)),
            ("cosine_pdf", brdf::cosine_pdf(un, ul)),
            ("modified_phong_pdf", brdf::modified_phong_pdf(un, ul, uv, us)),
            ("blinn_phong_pdf", brdf::blinn_phong_pdf(un, ul, uv, us)),
        ] {
            prop_assert!(ok(x), "{name} = {x} for n = {us}");
        }
        for smp in [brdf::sample_cosine(un, uu), brdf::sample_modified_phong(un, uv, us, uu), brdf::sample_blinn_phong(un, uv, us, uu)]
            .into_iter()
            .flatten()
        {
            prop_assert!(ok(smp.pdf) && (smp.direction.length() - 1.0).abs() < 1e-5, "{smp:?}");
        }
        let half = Rgb::splat(0.4);
        let b = Brdf::new(half, half, us, SpecularLobe::ModifiedPhong).unwrap();
        prop_assert!(!b.eval(un, ul, uv).is_nan() && ok(b.pdf(un, ul, uv)));
        if let Some(smp) = b.sample(un, uv, uu) {
            prop_assert!(ok(smp.pdf) && !smp.value.is_nan(), "{smp:?}");
        }
    }

    /// `Material::from_mtl` and `GpuMaterial::from` over any bits: no panic; an accepted
    /// MTL gives a material whose fields pass `Material::builder`'s rules.
    #[test]
    fn mtl_and_gpu_over_any_bits(illum in any::<u32>(), ka in rgb(), kd in rgb(), ks in rgb(), ns in bits(), m in any_material()) {
        let mtl = phong::Mtl { illum: Some(illum), ka: Some(ka), kd: Some(kd), ks: Some(ks), ke: Some(ka), ns: Some(ns), ..phong::Mtl::EMPTY };
        if let Ok(mat) = Material::from_mtl(&mtl, phong::MtlColorSpace::Srgb).map(|m| m.material) {
            let again = Material::builder().ambient(mat.ambient()).diffuse(mat.diffuse()).specular(mat.specular()).shininess(mat.shininess()).build()
                .and_then(|x| x.with_emission(mat.emission()));
            prop_assert!(again.is_ok(), "from_mtl accepted {mtl:?} as {mat:?}");
        }
        let g = phong::GpuMaterial::from(m);
        prop_assert_eq!(g.shininess, m.shininess());
    }
}

#[test]
fn shade_with_keeps_the_nan_of_a_nan_viewer() {
    // Regression: a NaN viewer direction makes the lobe base NaN; `Exact::new(0)` computed
    // powf(NaN, 0) = 1 and `shade_with` came out finite where `shade` is NaN.
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::new(f32::NAN, 0.0, 1.0)));
    for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::splat(0.5))
            .specular(Rgb::WHITE)
            .shininess(0.0)
            .build()
            .unwrap()
            .with_lobe(lobe);
        assert!(scene.shade(&m, Vec3::ZERO, Vec3::Z).is_nan());
        for k in kernels(0.0) {
            let c = scene.shade_with(&k, &m, Vec3::ZERO, Vec3::Z);
            assert!(c.is_nan(), "{lobe:?} {}: {c:?}", k.name());
        }
    }
}
