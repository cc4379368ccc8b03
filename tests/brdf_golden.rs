//! Golden values: the crate's lobes against the closed forms published by three other
//! implementations, each re-derived here in f64 from the published formula (no code is
//! shared with them or with the crate):
//!
//! - Mitsuba 0.6, `src/bsdfs/phong.cpp` (`Phong::f`, `Phong::pdfSpec`, `Phong::pdf` and the
//!   `specularSamplingWeight` default of `configure()`): in the local frame (N = +Z),
//!   `R = (−wi.x, −wi.y, wi.z)`, `α = R·wo`;
//!   `f = kd/π + ks·(n+2)/(2π)·α^n` (specular term 0 for `α ≤ 0`), 0 unless `wi.z > 0` and
//!   `wo.z > 0`; `pdf_spec = α^n·(n+1)/(2π)`; `w = mean(ks)/(mean(kd) + mean(ks))`;
//!   `pdf = w·pdf_spec + (1 − w)·wo.z/π`.
//! - three.js, `src/renderers/shaders/ShaderChunk/bsdfs.glsl.js`, `BRDF_BlinnPhong`:
//!   `F·G·D` with `D_BlinnPhong = (1/π)·(n/2 + 1)·(N·H)^n`, `G_BlinnPhong_Implicit = 1/4`
//!   and `F = F_Schlick(specularColor, 1, V·H)`, which is 1 for a white specular colour
//!   (`f0 = f90 = 1`).
//! - tf-graphics, `tensorflow_graphics/rendering/reflectance/blinn_phong.py` and
//!   `phong.py` (`brdf`, `_brdf_normalization_factor`): with `d_in = −L` (incoming,
//!   toward the surface), `d_out = V`: Blinn-Phong
//!   `albedo·max(N·normalize(d_out − d_in), 0)^n·(n+2)(n+4)/(8π(2^(−n/2) + n))`; Phong
//!   `albedo·max(reflect(d_in, N)·d_out, 0)^n·(n+2)/(2π)`, `reflect(d, N) = d − 2(d·N)N`.
//!
//! All three are compared where both directions are strictly above the surface (the
//! references differ from each other and from the crate at the horizon itself, a set of
//! measure zero). Tolerance, relative: f32 rounds each input direction by ≤ 2⁻²⁴ and
//! `x^n` amplifies the relative error of its base `n`-fold, so `(n + 16)·4e-7` (+1e-9
//! absolute for values that underflow).

mod brdf_common;

use brdf_common::{rng, sphere_dir};
use glam::{DVec3, Vec3};
use phong::Rgb;
use phong::brdf::{self as b32, BlinnPhongNorm, Brdf, SpecularLobe};
use proptest::prelude::RngExt;
use std::f64::consts::PI;

/// Random unit directions strictly above N = +Z, and a shininess in [0, 200).
fn cases(seed: u8, count: usize) -> Vec<(Vec3, Vec3, f32)> {
    let mut r = rng(seed);
    let mut out = Vec::new();
    while out.len() < count {
        let mut above = || {
            let d = sphere_dir([r.random::<f64>(), r.random::<f64>()]);
            DVec3::new(d.x, d.y, d.z.abs()).as_vec3()
        };
        let (l, v) = (above(), above());
        let n = if out.len() % 10 == 0 { 0.0 } else { r.random::<f32>() * 200.0 };
        if l.z > 1e-3 && v.z > 1e-3 {
            out.push((l, v, n));
        }
    }
    out
}

fn tol(n: f32, want: f64) -> f64 {
    (f64::from(n) + 16.0) * 4e-7 * want.abs() + 1e-9
}

fn wide(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

#[test]
fn modified_phong_matches_mitsuba_phong_plugin() {
    let (kd, ks) = (Rgb::new(0.5, 0.3, 0.1), Rgb::new(0.2, 0.3, 0.4));
    let (kd_mean, ks_mean) = ((0.5 + 0.3 + 0.1) / 3.0, (0.2 + 0.3 + 0.4) / 3.0);
    for (l, v, n) in cases(1, 3000) {
        let m = Brdf::new(kd, ks, n, SpecularLobe::ModifiedPhong).unwrap();
        let (wi, wo, e) = (wide(v), wide(l), f64::from(n));
        let r = DVec3::new(-wi.x, -wi.y, wi.z);
        let alpha = r.dot(wo);
        // Mitsuba: specular term 0 for α ≤ 0 — also at n = 0, where the crate (0^0 = 1, as
        // tf-graphics) gives 1/π: compare the specular term only where α > 0.
        if alpha <= 1e-4 {
            continue;
        }
        let spec = (e + 2.0) / (2.0 * PI) * alpha.powf(e);
        let got = m.eval(Vec3::Z, l, v);
        for (ch, kdc, ksc, gotc) in [("r", 0.5, 0.2, got.r), ("g", 0.3, 0.3, got.g), ("b", 0.1, 0.4, got.b)] {
            let want = kdc / PI + ksc * spec;
            let err = (f64::from(gotc) - want).abs();
            assert!(err < tol(n, want), "f_r.{ch}: L = {l}, V = {v}, n = {n}: {gotc}, Mitsuba {want}");
        }
        let w = ks_mean / (kd_mean + ks_mean);
        let want = w * (alpha.powf(e) * (e + 1.0) / (2.0 * PI)) + (1.0 - w) * wo.z / PI;
        let got = f64::from(m.pdf(Vec3::Z, l, v));
        assert!((got - want).abs() < tol(n, want), "pdf: L = {l}, V = {v}, n = {n}: {got}, Mitsuba {want}");
        let p = f64::from(m.specular_probability());
        assert!((p - w).abs() < 1e-6, "sampling weight {p}, Mitsuba {w}");
    }
}

#[test]
fn microfacet_blinn_phong_matches_three_js_with_white_specular() {
    for (l, v, n) in cases(2, 3000) {
        let (ld, vd, e) = (wide(l), wide(v), f64::from(n));
        let h = (ld + vd).normalize();
        let dot_nh = h.z.clamp(0.0, 1.0);
        let d = (1.0 / PI) * (e * 0.5 + 1.0) * dot_nh.powf(e);
        let (f, g) = (1.0, 0.25); // F_Schlick(1, 1, ·) = 1; G_BlinnPhong_Implicit
        let want = f * g * d;
        let got = f64::from(b32::blinn_phong(Vec3::Z, l, v, n, BlinnPhongNorm::Microfacet));
        assert!((got - want).abs() < tol(n, want), "L = {l}, V = {v}, n = {n}: {got}, three.js {want}");
    }
}

#[test]
fn exact_blinn_phong_and_modified_phong_match_tf_graphics() {
    let albedo = 0.7_f64;
    for (l, v, n) in cases(3, 3000) {
        let (d_in, d_out, e) = (-wide(l), wide(v), f64::from(n));
        let nrm = DVec3::Z;
        // blinn_phong.py
        let cos_alpha = nrm.dot((d_out - d_in).normalize()).max(0.0);
        let factor = (e + 2.0) * (e + 4.0) / (8.0 * PI * (2f64.powf(-e / 2.0) + e));
        let want = albedo * cos_alpha.powf(e) * factor;
        let got = 0.7 * f64::from(b32::blinn_phong(Vec3::Z, l, v, n, BlinnPhongNorm::Exact));
        assert!((got - want).abs() < tol(n, want), "Blinn-Phong: L = {l}, V = {v}, n = {n}: {got}, tf-graphics {want}");
        // phong.py
        let reflected = d_in - nrm * (2.0 * d_in.dot(nrm));
        let cos_alpha = reflected.normalize().dot(d_out).max(0.0);
        let want = albedo * cos_alpha.powf(e) * (e + 2.0) / (2.0 * PI);
        let got = 0.7 * f64::from(b32::modified_phong(Vec3::Z, l, v, n));
        // Near R·V = 0 the f32 cosine has an absolute error ~1e-7 that x^n turns into a
        // large relative one: compare those with an absolute tolerance.
        let slack = if cos_alpha < 1e-2 { 1e-6 } else { 0.0 };
        assert!(
            (got - want).abs() < tol(n, want) + slack,
            "Phong: L = {l}, V = {v}, n = {n}: {got}, tf-graphics {want}"
        );
    }
}

/// tf-graphics' `phong_test.py::test_brdf_random` preset: normal (0, 1, 1)/√2, incoming
/// light with y = z = −1, outgoing with y = z = 1, shininess 0: the ratio to the albedo is
/// 1/π; with the roles swapped below the surface, 0.
#[test]
fn tf_graphics_shininess_zero_preset() {
    let nrm = Vec3::new(0.0, 1.0, 1.0).normalize();
    let mut r = rng(4);
    for _ in 0..200 {
        let x_in = r.random::<f32>() * 2.0 - 1.0;
        let x_out = r.random::<f32>() * 2.0 - 1.0;
        let d_in = Vec3::new(x_in, -1.0, -1.0).normalize();
        let d_out = Vec3::new(x_out, 1.0, 1.0).normalize();
        let (l, v) = (-d_in, d_out);
        let got = b32::modified_phong(nrm, l, v, 0.0);
        assert!((got - std::f32::consts::FRAC_1_PI).abs() < 1e-7, "L = {l}, V = {v}: {got}");
        // (1, 1) incoming: light from below → 0, as the preset's second row.
        let below = b32::modified_phong(nrm, -Vec3::new(x_in, 1.0, 1.0).normalize(), v, 0.0);
        assert_eq!(below, 0.0);
    }
}
