//! The chooser `Scheme::cheapest`: the seed's regression case (a highlight inside a face
//! that no vertex sees), easy cases, and its safety against a dense-sampling oracle.

use glam::Vec3;
use phong::shading::{Flat, Gouraud, PhongShading, Scheme, Triangle};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use proptest::prelude::*;

const TOL: f32 = 0.5 / 255.0;

/// Largest sampled errors of flat and Gouraud against Phong shading over a barycentric grid
/// of `k` subdivisions, max over channels.
fn sampled_errors(s: &Lighting<'_>, m: &Material, t: &Triangle, k: u32) -> (f32, f32) {
    let (f, g, p) = (Flat::new(s, m, t), Gouraud::new(s, m, t), PhongShading::new(s, m, t));
    let (mut ef, mut eg) = (0.0_f32, 0.0_f32);
    for i in 0..=k {
        for j in 0..=k - i {
            let (a, b) = (i as f32 / k as f32, j as f32 / k as f32);
            let w = Vec3::new(a, b, (1.0 - a - b).max(0.0));
            let truth = p.at(w);
            ef = ef.max((f.at(w) - truth).abs().max_channel());
            eg = eg.max((g.at(w) - truth).abs().max_channel());
        }
    }
    (ef, eg)
}

/// Three vertex normals at angle `tilt` from +z, 120° apart, on a big equilateral face
/// (circumradius `radius`) centred at the origin: the interpolated normal at the centroid
/// is +z.
fn tilted_face(tilt: f32, radius: f32) -> Triangle {
    let mut positions = [Vec3::ZERO; 3];
    let mut normals = [Vec3::ZERO; 3];
    for i in 0..3 {
        let a = std::f32::consts::TAU * i as f32 / 3.0;
        positions[i] = Vec3::new(a.cos(), a.sin(), 0.0) * radius;
        normals[i] = Vec3::new(tilt.sin() * a.cos(), tilt.sin() * a.sin(), tilt.cos());
    }
    Triangle::new(positions, normals)
}

#[test]
fn seed_regression_gouraud_erases_a_highlight_inside_the_face() {
    // Light and eye straight above: H = +z, the highlight peak is where N = +z, the
    // centroid. Each vertex normal is 15° off, so a vertex sees N·H = cos 15° ≈ 0.9659 and
    // (N·H)^200 ≈ 0.9659^200 ≈ 9.6e-4: Gouraud's specular is that everywhere, ~0.
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let s = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
    let specular_only = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::BLACK)
        .specular(Rgb::WHITE)
        .shininess(200.0)
        .build()
        .unwrap();
    let t = tilted_face(15f32.to_radians(), 2.0);
    let centre = Vec3::splat(1.0 / 3.0);
    let gouraud = Gouraud::new(&s, &specular_only, &t).at(centre).r;
    let phong = PhongShading::new(&s, &specular_only, &t).at(centre).r;
    assert!(gouraud < 2e-3, "Gouraud's specular at the highlight should be near 0, got {gouraud}");
    assert!(phong > 0.999, "Phong shading's specular at the highlight should be near its peak 1, got {phong}");
    assert_eq!(Scheme::cheapest(&s, &specular_only, &t, TOL), Scheme::Phong);
    // Also with a diffuse part and the Phong lobe (n/4 for the same highlight).
    let plastic = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.4))
        .shininess(50.0)
        .build()
        .unwrap()
        .with_lobe(Lobe::Phong);
    assert_eq!(Scheme::cheapest(&s, &plastic, &t, TOL), Scheme::Phong);
}

#[test]
fn small_nearly_flat_triangle_far_from_the_highlight_is_cheap() {
    // Normals within 0.01° of (0.6, 0, 0.8); the light on +z, the eye on +z: H = +z is
    // 36.9° away, where (N·H)^50 = 0.8^50 ≈ 1.4e-5. Everything is almost constant.
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let s = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Infinite(Vec3::Z));
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.7))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let base = Vec3::new(0.6, 0.0, 0.8);
    let (t1, t2) = base.any_orthonormal_pair();
    let d = 1e-4;
    let n = [base, (base + t1 * d).normalize(), (base + t2 * d).normalize()];
    let p = [Vec3::ZERO, t1 * 1e-3, t2 * 1e-3];
    let t = Triangle::new(p, n);
    let chosen = Scheme::cheapest(&s, &m, &t, TOL);
    assert!(chosen <= Scheme::Gouraud, "expected Flat or Gouraud, got {chosen:?}");
    let (ef, eg) = sampled_errors(&s, &m, &t, 16);
    let err = if chosen == Scheme::Flat { ef } else { eg };
    assert!(err <= TOL, "{chosen:?} has sampled error {err}");
}

#[test]
fn easy_and_degenerate_cases() {
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let s = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Infinite(Vec3::Z));
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.7))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let t = tilted_face(0.3, 1.0);
    // Facing away from the light: ambient only everywhere, flat is exact.
    let back = Triangle::new(t.positions, t.normals.map(|n| -n));
    assert_eq!(Scheme::cheapest(&s, &m, &back, TOL), Scheme::Flat);
    // Without lights: flat.
    let dark = Lighting::new(Rgb::splat(0.3), &[], Viewer::OPENGL_DEFAULT);
    assert_eq!(Scheme::cheapest(&dark, &m, &t, TOL), Scheme::Flat);
    // A negative or NaN tolerance, NaN input, normals spanning 180°: Phong.
    assert_eq!(Scheme::cheapest(&s, &m, &t, -1.0), Scheme::Phong);
    assert_eq!(Scheme::cheapest(&s, &m, &t, f32::NAN), Scheme::Phong);
    let nan = Triangle::new(t.positions, [Vec3::new(f32::NAN, 0.0, 1.0), Vec3::Z, Vec3::Z]);
    assert_eq!(Scheme::cheapest(&s, &m, &nan, TOL), Scheme::Phong);
    let opposite = Triangle::new(t.positions, [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    assert_eq!(Scheme::cheapest(&s, &m, &opposite, TOL), Scheme::Phong);
    // A point light inside the triangle's ball: no bound, Phong.
    let close = [Light::point(Vec3::new(0.0, 0.0, 0.1), Rgb::WHITE)];
    let near = Lighting::new(Rgb::BLACK, &close, Viewer::Infinite(Vec3::Z));
    assert_eq!(Scheme::cheapest(&near, &m, &t, TOL), Scheme::Phong);
}

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("not too short", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

/// A surface patch: centre normal `n0`, size `10^size_exp`, normal spread `10^spread_exp`
/// rad (curvature times size), vertices 120° ± 20° apart around the centre.
fn patch() -> impl Strategy<Value = Triangle> {
    (
        unit(),
        -2.5f32..0.0,
        -3.0f32..-0.2,
        proptest::array::uniform3(-0.35f32..0.35),
        proptest::array::uniform3(0.3f32..1.0),
    )
        .prop_map(|(n0, size_exp, spread_exp, jitter, radii)| {
            let size = 10f32.powf(size_exp);
            let curvature = 10f32.powf(spread_exp) / size;
            let (t1, t2) = n0.any_orthonormal_pair();
            let mut p = [Vec3::ZERO; 3];
            let mut n = [Vec3::ZERO; 3];
            for i in 0..3 {
                let a = std::f32::consts::TAU * i as f32 / 3.0 + jitter[i];
                let offset = (t1 * a.cos() + t2 * a.sin()) * (size * radii[i]);
                p[i] = offset;
                n[i] = (n0 + offset * curvature).normalize();
            }
            Triangle::new(p, n)
        })
}

/// A light that is often near the mirror direction of the viewer about the patch normal.
fn scene() -> impl Strategy<Value = (Light, Viewer, Material)> {
    (
        unit(),
        unit(),
        0.0f32..0.6,
        any::<bool>(),
        any::<bool>(),
        2.5f32..20.0,
        (0.0f32..1.0, 0.0f32..1.0, 0.0f32..3.0, any::<bool>()),
    )
        .prop_map(|(v, jitter, jitter_size, point, local, distance, (kd, ks, n_exp, blinn))| {
            // The patches' centre normals are random, so aim at +z-ish here and let the
            // random patch orientation do the rest; the mirror of V about +z keeps a
            // highlight within reach of patches facing up.
            let to_viewer = (v + Vec3::Z).normalize();
            let mirror = (-to_viewer).reflect(Vec3::Z);
            let l = (mirror + jitter * jitter_size).normalize();
            let light = if point { Light::point(l * distance, Rgb::WHITE) } else { Light::directional(l, Rgb::WHITE) };
            let viewer = if local { Viewer::Local(to_viewer * distance) } else { Viewer::Infinite(to_viewer) };
            let m = Material::builder()
                .ambient(Rgb::splat(0.1))
                .diffuse(Rgb::new(kd, kd * 0.5, 1.0 - kd))
                .specular(Rgb::splat(ks))
                .shininess(10f32.powf(n_exp))
                .build()
                .unwrap()
                .with_lobe(if blinn { Lobe::BlinnPhong } else { Lobe::Phong });
            (light, viewer, m)
        })
}

proptest! {
    // 96 cases × 153 samples × 3 schemes: well under a second in debug mode.
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Safety: the bounds dominate the sampled errors, so the chosen scheme's error is within
    /// the tolerance. Slack 1e-6: the oracle's own f32 rounding (a few ulps of colours ≤ ~3).
    #[test]
    fn chooser_is_safe_against_dense_sampling(t in patch(), (light, viewer, m) in scene(), up in any::<bool>()) {
        // Half the patches face +z (where the highlight is), half keep their random normal.
        let t = if up {
            let axis = (t.normals[0] + t.normals[1] + t.normals[2]).normalize();
            let q = glam::Quat::from_rotation_arc(axis, Vec3::Z);
            Triangle::new(t.positions.map(|p| q * p), t.normals.map(|n| (q * n).normalize()))
        } else {
            t
        };
        let lights = [light];
        let s = Lighting::new(Rgb::splat(0.1), &lights, viewer);
        let (ef, eg) = sampled_errors(&s, &m, &t, 16);
        let b = Scheme::error_bounds(&s, &m, &t);
        let slack = 1e-6;
        prop_assert!(ef <= b.flat.max_channel() + slack, "flat: sampled {} > bound {:?}", ef, b.flat);
        prop_assert!(eg <= b.gouraud.max_channel() + slack, "gouraud: sampled {} > bound {:?}", eg, b.gouraud);
        let chosen = Scheme::cheapest(&s, &m, &t, TOL);
        let err = match chosen { Scheme::Flat => ef, Scheme::Gouraud => eg, Scheme::Phong => 0.0 };
        prop_assert!(err <= TOL + slack, "chose {:?} with sampled error {} > {}", chosen, err, TOL);
    }
}
