//! Helmholtz reciprocity, `f_r(L, V) = f_r(V, L)`, of the modified Phong and Blinn-Phong
//! lobes and of a whole material, for random unit vectors (fixed seed).
//!
//! Both lobes are written so that swapping L and V gives the same floating-point
//! operations (`2(N·L)(N·V) − L·V` and `L + V`), so the property is checked bit for bit;
//! the pdfs are *not* symmetric (a pdf is a density in L only) and are not tested here.

mod brdf_common;

use brdf_common::sphere_dir;
use glam::Vec3;
use phong::Rgb;
use phong::brdf::{self as b32, BlinnPhongNorm, Brdf, SpecularLobe};
use proptest::prelude::*;

fn unit_dir() -> impl Strategy<Value = Vec3> {
    (0.0f64..1.0, 0.0f64..1.0).prop_map(|(a, b)| sphere_dir([a, b]).as_vec3())
}

fn norm() -> impl Strategy<Value = BlinnPhongNorm> {
    prop_oneof![Just(BlinnPhongNorm::Exact), Just(BlinnPhongNorm::Approximate), Just(BlinnPhongNorm::Microfacet)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2048, rng_seed: proptest::test_runner::RngSeed::Fixed(0x7265_6369), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn lobes_are_reciprocal(nrm in unit_dir(), l in unit_dir(), v in unit_dir(), n in 0.0f32..500.0, norm in norm()) {
        // Fold both directions into the upper hemisphere half of the time, so that most
        // cases are non-zero.
        let (l, v) = if n > 250.0 { (l, v) } else { (if nrm.dot(l) < 0.0 { -l } else { l }, if nrm.dot(v) < 0.0 { -v } else { v }) };
        let (a, b) = (b32::modified_phong(nrm, l, v, n), b32::modified_phong(nrm, v, l, n));
        prop_assert_eq!(a.to_bits(), b.to_bits(), "modified Phong: N = {}, L = {}, V = {}, n = {}: {} vs {}", nrm, l, v, n, a, b);
        let (a, b) = (b32::blinn_phong(nrm, l, v, n, norm), b32::blinn_phong(nrm, v, l, n, norm));
        prop_assert_eq!(a.to_bits(), b.to_bits(), "Blinn-Phong {:?}: N = {}, L = {}, V = {}, n = {}: {} vs {}", norm, nrm, l, v, n, a, b);
        prop_assert_eq!(b32::lambert(nrm, l, v), b32::lambert(nrm, v, l));
    }

    #[test]
    fn materials_are_reciprocal(nrm in unit_dir(), l in unit_dir(), v in unit_dir(), n in 0.0f32..200.0, kd in 0.0f32..0.5, ks in 0.0f32..0.5) {
        let (l, v) = (if nrm.dot(l) < 0.0 { -l } else { l }, if nrm.dot(v) < 0.0 { -v } else { v });
        for lobe in [SpecularLobe::ModifiedPhong, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact)] {
            let m = Brdf::new(Rgb::new(kd, 0.5 * kd, 0.25), Rgb::splat(ks), n, lobe).unwrap();
            prop_assert_eq!(m.eval(nrm, l, v), m.eval(nrm, v, l), "{:?}: N = {}, L = {}, V = {}", lobe, nrm, l, v);
        }
    }
}

/// A hand-picked asymmetric case, so that a lobe that mirrors only one of the directions
/// (the classic `R_L·V` with `R_L` rounded differently from `R_V`) could show up as a
/// different value, not just a different bit.
#[test]
fn reciprocity_by_hand() {
    let n = Vec3::Z;
    let l = Vec3::new(0.48, 0.0, 0.8).normalize();
    let v = Vec3::new(-0.3, 0.4, 0.866).normalize();
    // R_L·V = 2(N·L)(N·V) − L·V, the same expression both ways.
    let cos = 2.0 * l.z * v.z - l.dot(v);
    let want = 12.0 / (2.0 * std::f32::consts::PI) * cos.powf(10.0);
    for (a, b) in [(l, v), (v, l)] {
        let got = b32::modified_phong(n, a, b, 10.0);
        assert!((got - want).abs() < 1e-5 * want, "L = {a}, V = {b}: {got}, expected {want}");
    }
}
