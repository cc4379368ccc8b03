//! The failure modes of `docs/stability.md`, one pinned test per section: each checks the
//! behaviour the document states (the measured tables come from
//! `cargo run --release --example stability_report`; these tests check the claims at a
//! few points, cheaply, against closed forms or the f64 twin).

use glam::{DVec3, Vec3};
use phong::f64 as r64;
use phong::power::{PolyFast, PowerKernel};
use phong::reflection::{blinn_phong, lambert, phong};
use phong::shading::{Flat, Gouraud, PhongShading, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};

fn tilt(deg: f64) -> Vec3 {
    let a = deg.to_radians();
    Vec3::new(a.sin() as f32, 0.0, a.cos() as f32)
}

fn shiny(n: f32) -> Material {
    Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(n).build().unwrap()
}

/// §1: Gouraud's mid-edge error is the closed form `1 − cos^n(α/2)` (light = viewer = H
/// between two vertex normals at ±α/2), and for n = 100 it passes 1/255 at α ≈ 1.016°.
#[test]
fn s1_gouraud_mid_edge_error_is_the_closed_form() {
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let mid = Vec3::new(0.5, 0.5, 0.0);
    for (n, alpha) in [(10.0f32, 5.0f64), (50.0, 2.0), (100.0, 1.0), (100.0, 1.03), (1000.0, 10.0)] {
        let t = Triangle::new([Vec3::X, Vec3::NEG_X, Vec3::Y], [tilt(alpha / 2.0), tilt(-alpha / 2.0), Vec3::Z]);
        let m = shiny(n);
        let gouraud = Gouraud::new(&scene, &m, &t).at(mid).r as f64;
        let phong_shading = PhongShading::new(&scene, &m, &t).at(mid).r as f64;
        let bound = 1.0 - (alpha.to_radians() / 2.0).cos().powf(n as f64);
        // The f32 vertex normals carry ~1e-7 rad of rounding; x^n multiplies it by n.
        let tol = 1e-6 * n as f64;
        assert!(
            ((phong_shading - gouraud) - bound).abs() <= tol,
            "n = {n}, α = {alpha}°: error {} vs bound {bound}",
            phong_shading - gouraud
        );
        if n == 100.0 {
            // The threshold α(1/255) = 2·acos((1 − 1/255)^(1/n)) = 1.016° for n = 100.
            assert_eq!(phong_shading - gouraud > 1.0 / 255.0, alpha > 1.016, "α = {alpha}°");
        }
    }
}

/// §2: flat shading's error is first order in the normal spread: ≈ sin β · θ for a light
/// at β from the face normal (within 2% at θ = 1°, from the second-order term).
#[test]
fn s2_flat_error_is_first_order_in_the_spread() {
    let beta = 45.0f64;
    let lights = [Light::directional(tilt(beta), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::WHITE)
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let theta = 1.0f64;
    // Vertex normals: one tilted toward the light by θ, one away, one sideways.
    let t = Triangle::new([Vec3::X, Vec3::NEG_X, Vec3::Y], [tilt(theta), tilt(-theta), Vec3::Z]);
    let flat = Flat::new(&scene, &m, &t).color().r as f64;
    let at_vertex = PhongShading::new(&scene, &m, &t).at(Vec3::X).r as f64;
    let err = (at_vertex - flat).abs();
    let first_order = beta.to_radians().sin() * theta.to_radians();
    assert!((err / first_order - 1.0).abs() < 0.02, "error {err} vs sin β·θ = {first_order}");
}

/// §3: where R·V < 0 Phong is exactly 0 while the matched Blinn-Phong (4n) is not: light at
/// 45°, n = 1, viewer at 45° on the light's side (R·V = 0 exactly is the boundary).
#[test]
fn s3_phong_cut_where_blinn_phong_stretches() {
    let l = tilt(45.0);
    let v = tilt(60.0); // on the light's side, 105° from R = tilt(−45°)
    assert_eq!(phong(Vec3::Z, l, v, 1.0), 0.0);
    let b = blinn_phong(Vec3::Z, l, v, 4.0);
    // N·H = cos 52.5°, ^4 ≈ 0.137.
    let expect = 52.5f64.to_radians().cos().powi(4);
    assert!((b as f64 - expect).abs() < 1e-5, "{b} vs {expect}");
    assert!(b > 1.0 / 255.0);
}

/// §4: the gate drops the highlight to 0 abruptly: just lit (N·L = 1e-6) with the viewer on
/// the grazing mirror direction the lobe is ≈ 1, just unlit it is exactly 0; multiplied by
/// N·L (the smooth, BRDF form) the jump is at most N·L.
#[test]
fn s4_terminator_jump() {
    let just_lit = Vec3::new(-1.0, 0.0, 1e-6).normalize();
    let just_unlit = Vec3::new(-1.0, 0.0, -1e-6).normalize();
    let grazing_mirror = Vec3::new(1.0, 0.0, 1e-6).normalize();
    for n in [1.0f32, 50.0, 1000.0] {
        let before = blinn_phong(Vec3::Z, just_lit, grazing_mirror, n);
        assert!(before > 0.99, "n = {n}: {before}");
        assert_eq!(blinn_phong(Vec3::Z, just_unlit, grazing_mirror, n), 0.0);
        assert_eq!(phong(Vec3::Z, just_unlit, grazing_mirror, n), 0.0);
        let smooth = before * lambert(Vec3::Z, just_lit);
        assert!(smooth <= 1.01e-6, "smooth jump {smooth}");
    }
}

/// §5: near L = −V the f32 evaluation stays within 2 ulp-ish of the f64 twin on the same
/// inputs, however small ‖L + V‖ (down to underflow); exactly at L = −V: 0 (n > 0), 1 (n = 0).
#[test]
fn s5_opposite_light_and_viewer() {
    let l = Vec3::new(0.0, 0.6, 0.8);
    let n = Vec3::new(0.48, 0.6, 0.64);
    for k in [1, 3, 10, 20, 40, 60, 100, 126, 140] {
        let delta = (2.0f64).powi(-k) as f32;
        let v = -l + Vec3::new(delta, 0.0, 0.0);
        let got = blinn_phong(n, l, v, 1.0) as f64;
        let want = r64::reflection::blinn_phong(n.as_dvec3(), l.as_dvec3(), v.as_dvec3(), 1.0);
        assert!((got - want).abs() <= 4e-7, "‖L+V‖ = 2^-{k}: {got} vs {want}");
    }
    assert_eq!(blinn_phong(n, l, -l, 10.0), 0.0);
    assert_eq!(blinn_phong(n, l, -l, 0.0), 1.0);
}

/// §6: at the peak the f32 base can round above 1; the clamp keeps `x^n` at 1 for any n
/// (unclamped, `(1 + 2⁻²³)^1e9` is ∞); huge n underflows to 0, never NaN; 0^0 = 1.
#[test]
fn s6_huge_exponents_and_bases_above_one() {
    let x = 1.0f32 + f32::EPSILON;
    assert_eq!(x.powf(1e9), f32::INFINITY);
    // N = L = V: the base is exactly 1 (or rounds above it): the lobe is 1.
    let d = Vec3::new(0.48, 0.6, 0.64);
    for n in [1e3f32, 1e9, f32::MAX] {
        assert_eq!(blinn_phong(d, d, d, n), 1.0);
        assert_eq!(phong(d, d, d, n), 1.0);
        let off_peak = blinn_phong(Vec3::Z, d, d, n);
        assert!((0.0..=1.0).contains(&off_peak) && off_peak < 1e-20, "{off_peak}");
    }
    assert_eq!(blinn_phong(Vec3::Z, d, -d, 0.0), 1.0);
    // The input error times n: relative error of the f32 lobe ≤ n·4e-7 (N·H carries
    // ≈ 2.4e-7 relative error, measured in §6 of the report).
    let (l, v) = (Vec3::new(0.1, 0.2, 0.97).normalize(), Vec3::new(-0.12, -0.18, 0.97).normalize());
    for n in [10.0f32, 1000.0, 10000.0] {
        let got = blinn_phong(Vec3::Z, l, v, n) as f64;
        let want = r64::reflection::blinn_phong(DVec3::Z, l.as_dvec3(), v.as_dvec3(), n as f64);
        assert!((got - want).abs() <= 4e-7 * n as f64 * want, "n = {n}: {got} vs {want}");
    }
}

/// §7: a cancelling interpolated normal becomes the face normal below ‖m‖ = 1e-4; above, the
/// prepared `PhongShading` normal (vertex normals re-normalised first) differs from
/// `Triangle::normal_at` by about ε/‖m‖ — so comparing them with a fixed 4ε is wrong (the
/// case below is the one `tests/shading_schemes.rs` saved as a failure).
#[test]
fn s7_shrinking_normals() {
    let cancel = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    assert_eq!(cancel.normal_at(Vec3::new(0.5, 0.5, 0.0)), Vec3::Z);
    let normals = [
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.4550655, -0.015626904, 0.89032096),
        Vec3::new(-0.32377842, -0.15893467, -0.9326882),
    ];
    let w = Vec3::new(0.15197754, 0.43520886, 0.4128136);
    let t = Triangle::new([Vec3::ZERO; 3], normals);
    let m = (normals[0] * w.x + normals[1] * w.y + normals[2] * w.z).length();
    let scene = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    let d = (PhongShading::new(&scene, &Material::OPENGL_DEFAULT, &t).normal_at(w) - t.normal_at(w)).length();
    assert!(d > 4.0 * f32::EPSILON, "the case no longer shows the amplification: {d}");
    assert!(d <= 4.0 * f32::EPSILON / m, "{d} > 4ε/‖m‖ with ‖m‖ = {m}");
    // Unnormalised N (length 1 + η): Lambert's error is η·(N·L).
    let eta = 1e-3f32;
    let l = Vec3::new(0.6, 0.0, 0.8);
    assert!((lambert(Vec3::Z * (1.0 + eta), l) - 0.8 * (1.0 + eta)).abs() < 1e-6);
}

/// §8: the worst input of the fast polynomial kernel is inside its stated 7.6e-4 (the full
/// contracts are in `tests/power_contracts.rs`).
#[test]
fn s8_poly_fast_at_its_worst_input() {
    let k = PolyFast::new(128.0);
    let x = 0.930_440_9f32; // the worst x the report finds for n = 128
    let want = (x as f64).powf(128.0);
    let err = (k.pow(x) as f64 - want).abs() / want.max(2f64.powi(-14));
    assert!(err <= 7.6e-4, "{err}");
}

/// §9: an f32::MAX light stays finite where the exact result fits; three lights of 2e38 and
/// kd = 0.25 overflow (the documented limitation: the per-light sum Σ I·N·L = 4.8e38 is
/// formed before kd scales it); subnormal directions normalise exactly.
#[test]
fn s9_overflow_and_subnormals() {
    let l = Vec3::new(0.6, 0.0, 0.8);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.5))
        .shininess(10.0)
        .build()
        .unwrap();
    let max = [Light::directional(l, Rgb::splat(f32::MAX))];
    let c = Lighting::new(Rgb::BLACK, &max, Viewer::Infinite(Vec3::new(-0.6, 0.0, 0.8))).shade(&m, Vec3::ZERO, Vec3::Z);
    assert!(c.is_finite() && (c.r as f64 / (0.9 * f32::MAX as f64) - 1.0).abs() < 1e-6, "{c:?}");
    let three = [Light::directional(l, Rgb::splat(2e38)); 3];
    let kd = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(0.25))
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let c = Lighting::new(Rgb::BLACK, &three, Viewer::OPENGL_DEFAULT).shade(&kd, Vec3::ZERO, Vec3::Z);
    assert_eq!(c.r, f32::INFINITY, "if this is finite now, update docs/stability.md §9");
    let s = f32::from_bits(1); // the smallest subnormal
    let phong::Source::Directional { to_light } =
        Light::directional(Vec3::new(3.0 * s, 0.0, 4.0 * s), Rgb::WHITE).source()
    else {
        unreachable!()
    };
    assert_eq!(to_light, Vec3::new(0.6, 0.0, 0.8));
}
