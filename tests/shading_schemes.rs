//! Properties of the three schemes: vertex reproduction, constancy of flat shading,
//! agreement on a flat face, unit interpolated normals, and cancelling normals.

use glam::Vec3;
use phong::shading::{Flat, Gouraud, PhongShading, Prepared, Scheme, Triangle};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use proptest::prelude::*;

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_filter("not too short", |(x, y, z)| x * x + y * y + z * z > 0.01)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z).normalize())
}

fn point() -> impl Strategy<Value = Vec3> {
    (-2.0f32..2.0, -2.0f32..2.0, -2.0f32..2.0).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Barycentric weights inside the triangle (summing to 1, all ≥ 0).
fn bary() -> impl Strategy<Value = Vec3> {
    (0.0f32..1.0, 0.0f32..1.0).prop_map(|(a, b)| {
        let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
        Vec3::new(a, b, (1.0 - a - b).max(0.0))
    })
}

fn material() -> impl Strategy<Value = Material> {
    (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..1000.0, any::<bool>()).prop_map(|(ka, kd, ks, n, blinn)| {
        Material::builder()
            .ambient(Rgb::splat(ka))
            .diffuse(Rgb::new(kd, 0.5 * kd, 1.0 - kd))
            .specular(Rgb::splat(ks))
            .shininess(n)
            .build()
            .unwrap()
            .with_lobe(if blinn { Lobe::BlinnPhong } else { Lobe::Phong })
    })
}

/// A point or directional light, and a local or infinite viewer.
fn light_and_viewer() -> impl Strategy<Value = (Light, Viewer)> {
    (unit(), any::<bool>(), 2.0f32..10.0, unit(), any::<bool>(), 3.0f32..10.0).prop_map(
        |(l, point, dl, v, local, dv)| {
            let light = if point { Light::point(l * dl, Rgb::WHITE) } else { Light::directional(l, Rgb::WHITE) };
            let viewer = if local { Viewer::Local(v * dv) } else { Viewer::Infinite(v) };
            (light, viewer)
        },
    )
}

/// Normals within about 60° of a common direction: no cancellation.
fn coherent_normals() -> impl Strategy<Value = [Vec3; 3]> {
    (unit(), unit(), unit(), unit(), 0.0f32..0.8).prop_map(|(axis, a, b, c, k)| {
        [(axis + a * k).normalize(), (axis + b * k).normalize(), (axis + c * k).normalize()]
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// At each vertex, Gouraud and Phong shading give `shade` there up to the rounding of
    /// renormalising an already unit normal (each scheme normalises once more, and the
    /// test's `normalize` rounds differently): the normal moves by ≲ 2 ulp,
    /// so `N·L`, `N·H` move by ≲ 2ε and the lobe `c^n` by ≲ n·2ε (its slope is ≤ n), for
    /// each of the ≤ 3 terms of a white light: tolerance 32ε·(1 + n).
    #[test]
    fn gouraud_and_phong_reproduce_shade_at_the_vertices(
        p in [point(), point(), point()], n in coherent_normals(), m in material(), (l, v) in light_and_viewer(),
    ) {
        // For n < 1 the lobe's slope n·c^(n−1) is unbounded near c = 0: an ulp in N is no
        // longer an ulp-scale change of the colour.
        prop_assume!(m.shininess() >= 1.0);
        let lights = [l];
        let s = Lighting::new(Rgb::splat(0.2), &lights, v);
        let t = Triangle::new(p, n);
        let g = Gouraud::new(&s, &m, &t);
        let ph = PhongShading::new(&s, &m, &t);
        let tol = 32.0 * f32::EPSILON * (1.0 + m.shininess());
        for (i, w) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
            let expect = s.shade(&m, p[i], n[i].normalize());
            for (name, got) in [("Gouraud", g.at(w)), ("Phong", ph.at(w))] {
                prop_assert!((got - expect).abs().max_channel() <= tol,
                    "{} at vertex {}: expected {:?}, got {:?}, tol {}", name, i, expect, got, tol);
            }
            // Gouraud returns its vertex colour exactly, with no rounding at all.
            prop_assert_eq!(g.at(w), g.colors()[i]);
        }
    }

    /// Flat shading is one colour: `shade(centroid, face normal)` at every sample.
    #[test]
    fn flat_is_constant_over_the_face(
        p in [point(), point(), point()], n in coherent_normals(), m in material(), (l, v) in light_and_viewer(),
        w in bary(), w2 in bary(),
    ) {
        let lights = [l];
        let s = Lighting::new(Rgb::splat(0.2), &lights, v);
        let t = Triangle::new(p, n);
        let f = Flat::new(&s, &m, &t);
        prop_assert_eq!(f.at(w), f.at(w2));
        prop_assert_eq!(f.at(w), s.shade(&m, t.centroid(), t.face_normal()));
    }

    /// A planar face (all vertex normals equal to the face normal), a directional light and
    /// an infinite viewer: N, L, V are the same everywhere, so the three schemes agree up to
    /// rounding (Gouraud's weighted sum of three equal colours: a few ulps of the colour).
    #[test]
    fn all_three_agree_on_a_flat_face_under_distant_light(
        p in [point(), point(), point()], m in material(), l in unit(), v in unit(), w in bary(),
    ) {
        prop_assume!(m.shininess() >= 1.0); // as above: a Lipschitz lobe
        let face = Triangle::new(p, [Vec3::Z; 3]).face_normal();
        let t = Triangle::new(p, [face; 3]);
        let lights = [Light::directional(l, Rgb::WHITE)];
        let s = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Infinite(v));
        let flat = Flat::new(&s, &m, &t).at(w);
        let tol = 8.0 * f32::EPSILON * (1.0 + flat.max_channel()) * (1.0 + m.shininess());
        for scheme in [Scheme::Gouraud, Scheme::Phong] {
            let c = scheme.prepare(&s, &m, &t).at(w);
            prop_assert!((c - flat).abs().max_channel() <= tol, "{:?}: {:?} vs flat {:?}", scheme, c, flat);
        }
        // The provoking-vertex variant agrees with any equal vertex normals.
        let tilted = Triangle::new(p, [l; 3]);
        let provoking = Flat::provoking(&s, &m, &tilted, 2).at(w);
        let phong = PhongShading::new(&s, &m, &tilted).at(w);
        prop_assert!((provoking - phong).abs().max_channel() <= tol, "{:?} vs {:?}", provoking, phong);
    }

    /// The renormalised interpolated normal has unit length (f32: within 4ε).
    #[test]
    fn interpolated_normals_are_unit(p in [point(), point(), point()], n in [unit(), unit(), unit()], w in bary()) {
        let t = Triangle::new(p, n);
        let normal = t.normal_at(w);
        prop_assert!((normal.length() - 1.0).abs() <= 4.0 * f32::EPSILON, "{} has length {}", normal, normal.length());
        let ph = PhongShading::new(&Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT), &Material::OPENGL_DEFAULT, &t);
        // The prepared form re-normalises the (already unit) vertex normals, which moves each
        // by ≲ 2ε; the sum m moves by ≲ 2ε, its direction by ≲ 2ε/‖m‖ (random normals may
        // nearly cancel), plus 2ε for normalising.
        let m = (n[0] * w.x + n[1] * w.y + n[2] * w.z).length();
        let tol = 4.0 * f32::EPSILON * (1.0 + 1.0 / m);
        prop_assert!((ph.normal_at(w) - normal).length() <= tol, "{} vs {} (‖m‖ = {})", ph.normal_at(w), normal, m);
    }

    /// Opposite vertex normals cancel halfway: the colour stays finite and uses the face
    /// normal there (so it is lit like the face, not black), and is finite everywhere else.
    #[test]
    fn cancelling_normals_give_a_finite_colour(
        p in [point(), point(), point()], a in unit(), c in unit(), m in material(), (l, v) in light_and_viewer(), w in bary(),
    ) {
        let t = Triangle::new(p, [a, -a, c]);
        let lights = [l];
        let s = Lighting::new(Rgb::splat(0.2), &lights, v);
        let ph = PhongShading::new(&s, &m, &t);
        let half = Vec3::new(0.5, 0.5, 0.0);
        let at_half = ph.at(half);
        prop_assert!(at_half.is_finite(), "{:?}", at_half);
        prop_assert_eq!(at_half, s.shade(&m, t.position_at(half), t.face_normal()));
        prop_assert!(ph.at(w).is_finite(), "at {}: {:?}", w, ph.at(w));
        let prepared: Prepared<'_> = Scheme::Phong.prepare(&s, &m, &t);
        prop_assert!(prepared.at(w).is_finite());
    }
}

#[test]
fn prepared_reports_its_scheme_and_matches_the_direct_forms() {
    let lights = [Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)];
    let s = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.4))
        .shininess(30.0)
        .build()
        .unwrap();
    let t =
        Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::new(0.0, 0.6, 0.8)]);
    let w = Vec3::new(0.2, 0.3, 0.5);
    assert_eq!(Scheme::Flat.prepare(&s, &m, &t).at(w), Flat::new(&s, &m, &t).at(w));
    assert_eq!(Scheme::Gouraud.prepare(&s, &m, &t).at(w), Gouraud::new(&s, &m, &t).at(w));
    assert_eq!(Scheme::Phong.prepare(&s, &m, &t).at(w), PhongShading::new(&s, &m, &t).at(w));
    for scheme in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
        assert_eq!(scheme.prepare(&s, &m, &t).scheme(), scheme);
    }
}

// --- Geometry at the edges of f32 (regressions) --------------------------------------

#[test]
fn face_normal_is_unit_at_any_scale() {
    // Corners beyond 1e18: the cross product overflowed (∞ − ∞ = NaN) for a finite face.
    // Tiny faces (edges ≈ 1e-25): it underflowed and the mean vertex normal stood in.
    let tilted = [Vec3::new(0.0, 0.6, 0.8); 3];
    for s in [1e-30_f32, 1e-25, 1e-19, 1.0, 1e18, 1e19, 1e30, 1e38] {
        let t = Triangle::new([Vec3::ZERO, Vec3::X * s, Vec3::Y * s], tilted);
        assert_eq!(t.face_normal(), Vec3::Z, "scale {s:e}");
        let far = Triangle::new([Vec3::splat(s), Vec3::splat(s) + Vec3::X * s, Vec3::splat(s) + Vec3::Y * s], tilted);
        assert_eq!(far.face_normal(), Vec3::Z, "offset scale {s:e}");
    }
    // Corners of opposite sign whose edges overflow f32.
    let huge =
        Triangle::new([Vec3::new(-3e38, 0.0, 0.0), Vec3::new(3e38, 0.0, 0.0), Vec3::new(0.0, 3e38, 0.0)], tilted);
    assert_eq!(huge.face_normal(), Vec3::Z);
    // Corners whose sum overflows: the centroid (where Flat shades) was ∞.
    let far = Triangle::new([Vec3::splat(3e38), Vec3::splat(3e38), Vec3::new(3e38, 3e38, 0.0)], tilted);
    assert_eq!(far.centroid(), Vec3::new(3e38, 3e38, 2e38));
    assert!(Triangle::new([Vec3::ZERO, Vec3::X, Vec3::new(f32::NAN, 0.0, 0.0)], tilted).face_normal().is_nan());
}

#[test]
fn normal_at_is_unit_for_tiny_and_huge_weights() {
    // Weights summing to 1e-20 (or 1e30): ‖Σ wᵢnᵢ‖² underflowed (overflowed) and the
    // normalised result was not unit (or the face normal).
    let n = [Vec3::X, Vec3::Y, Vec3::Z];
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], n);
    let want = Vec3::new(0.5, 0.25, 0.25).normalize();
    for s in [1e-40_f32, 1e-30, 1e-20, 1e-18, 1.0, 1e20, 1e30] {
        let got = t.normal_at(Vec3::new(0.5, 0.25, 0.25) * s);
        assert!((got.length() - 1.0).abs() < 4.0 * f32::EPSILON, "scale {s:e}: {got} not unit");
        // Subnormal weights (1e-40) carry only ≈ 5 digits themselves: unit, but not `want`.
        if s > 1e-37 {
            assert!((got - want).length() < 1e-6, "scale {s:e}: {got}, want {want}");
        }
    }
    // Cancelling normals still fall back to the face normal at any scale.
    let c = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    assert_eq!(c.normal_at(Vec3::new(0.5, 0.5, 0.0) * 1e-30), Vec3::Z);
}

#[test]
fn gouraud_is_not_nan_where_a_vertex_colour_overflowed() {
    // Valid but huge light and material: C₁ = 3e38·3e38 = ∞, C₀ = 0 (facing away). The
    // colour at vertex 0 was ∞·0 = NaN; it is C₀ = 0.
    let lights = [Light::directional(Vec3::Z, Rgb::splat(3e38))];
    let s = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(3e38))
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::NEG_Z, Vec3::Z, Vec3::Z]);
    let g = Gouraud::new(&s, &m, &t);
    assert_eq!(g.colors()[0], Rgb::BLACK);
    assert!(g.colors()[1].r.is_infinite());
    assert_eq!(g.at(Vec3::X), Rgb::BLACK);
    let mid = g.at(Vec3::new(0.5, 0.25, 0.25));
    assert!(mid.r.is_infinite() && !mid.is_nan(), "{mid:?}");
    assert!(Gouraud::new(&s, &m, &t).at(Vec3::new(f32::NAN, 0.0, 0.0)).is_nan());
}

#[test]
fn phong_shading_on_a_point_face_is_shade_at_that_point() {
    // A zero-area face (all corners at p) with a point light 4e-5 away: w₀p + w₁p + w₂p
    // rounded an ulp off p, which moved L by ≈ 1.5e-3 rad and a sharp highlight by 2.9e-2.
    // p₀ + w₁(p₁ − p₀) + w₂(p₂ − p₀) is p exactly.
    let p = Vec3::new(0.3, 0.7, 0.1);
    let lights = [Light::point(p + Vec3::new(1e-5, 2e-5, 3e-5), Rgb::WHITE)];
    let s = Lighting::new(Rgb::BLACK, &lights, Viewer::Local(p + Vec3::new(-1.0, 2.0, 3.0)));
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::WHITE)
        .shininess(500.0)
        .build()
        .unwrap();
    let n = Vec3::new(0.0, 0.6, 0.8);
    let t = Triangle::new([p; 3], [n; 3]);
    let ph = PhongShading::new(&s, &m, &t);
    for i in 0..=20 {
        for j in 0..=(20 - i) {
            let (a, b) = (i as f32 / 20.0, j as f32 / 20.0);
            let w = Vec3::new(1.0 - a - b, a, b);
            assert_eq!(t.position_at(w), p, "at {w}");
            assert_eq!(ph.at(w), s.shade(&m, p, ph.normal_at(w)), "at {w}");
        }
    }
    // The interpolated position is still right on a real face, and exact at vertex 0.
    let t = Triangle::new([Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 2.0, 3.0), Vec3::new(1.0, 8.0, 3.0)], [n; 3]);
    assert_eq!(t.position_at(Vec3::X), Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(t.position_at(Vec3::new(0.5, 0.25, 0.25)), Vec3::new(1.75, 3.5, 3.0));
    // Edges that overflow f32 fall back to the weighted sum.
    let wide = Triangle::new([Vec3::splat(-3e38), Vec3::splat(3e38), Vec3::splat(3e38)], [n; 3]);
    assert_eq!(wide.position_at(Vec3::new(0.5, 0.5, 0.0)), Vec3::ZERO);
}
