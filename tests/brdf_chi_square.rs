//! Pearson χ² tests of every sampler against its pdf.
//!
//! For each case, `N_SAMPLES` directions are drawn with the f32 sampler (fixed seed) and
//! binned in the test's own frame about the lobe's axis `A` (`N` for the cosine lobe, the
//! mirror direction `R_V` for the glossy lobes): `K_T` bins in `t = 1 − A·L` over
//! `[0, t_max)` (equal solid angle per unit `t`) times `K_P` bins in azimuth. The expected
//! count of a bin is `N_SAMPLES · ∫_bin pdf dω` in `(t, φ)` (`dω = dt dφ`) on the f64 twin's
//! pdf: 8 × 8 Gauss–Legendre nodes (2 × 2 panels of 4 × 4), or a 32 × 32 midpoint rule in
//! the bins the horizon cuts, where the pdf jumps to 0 (an 8 × 8 midpoint rule everywhere
//! was measured to be off by several standard deviations there, and at grazing viewers). Bins expected to hold fewer than 5 samples are
//! pooled with everything outside the grid and the rejected draws (`None`) into one
//! "rest" bin, whose expected count is `N_SAMPLES − Σ expected` of the kept bins.
//!
//! Statistic: `X² = Σ (O − E)²/E` over the kept bins and the rest bin, with
//! `k = (number of kept bins)` degrees of freedom (bins − 1). The null hypothesis (the
//! sampler draws from its pdf) is rejected at significance α = 0.001 per histogram, the
//! critical value from the Wilson–Hilferty approximation. With 33 histograms the chance
//! that a correct sampler fails *some* histogram for a random seed is about 3.2 %; the seeds
//! are fixed, so the test is deterministic. Each result is printed (`--nocapture`).

mod brdf_common;

use brdf_common::*;
use glam::{DVec3, Vec3};
use phong::Rgb;
use phong::brdf::{self as b32, BlinnPhongNorm, SpecularLobe};
use phong::f64::brdf as b64;
use std::f64::consts::PI;

const N_SAMPLES: usize = 30_000;
const K_T: usize = 20;
const K_P: usize = 24;
const FINE: usize = 32;

/// The normal of every case: tilted, so the crate's frame about N is exercised.
fn normal() -> DVec3 {
    DVec3::new(0.3, -0.5, 0.8).normalize()
}

/// The viewer at `deg` from the normal.
fn viewer(deg: f64) -> DVec3 {
    let n = normal();
    let (t, _) = frame(n);
    let a = deg.to_radians();
    (n * a.cos() + t * a.sin()).normalize()
}

struct Outcome {
    x2: f64,
    dof: usize,
    critical: f64,
}

/// Runs one histogram: `sample` draws a direction (or `None`), `pdf` is the f64 density.
fn chi_square(
    axis: DVec3,
    t_max: f64,
    seed: u8,
    mut sample: impl FnMut([f32; 2]) -> Option<Vec3>,
    pdf: impl Fn(DVec3) -> f64,
) -> Outcome {
    let (tx, ty) = frame(axis);
    let dt = t_max / K_T as f64;
    let dp = 2.0 * PI / K_P as f64;
    let dir = |t: f64, phi: f64| {
        let c = 1.0 - t;
        let s = (t * (2.0 - t)).max(0.0).sqrt();
        tx * (s * phi.cos()) + ty * (s * phi.sin()) + axis * c
    };
    // Expected counts: 2 × 2 panels of 4 × 4 Gauss–Legendre nodes per bin (error O(h⁸) for
    // a smooth pdf); a bin that the horizon cuts (some nodes with pdf 0, some > 0) is
    // integrated again with a FINE × FINE midpoint rule, so the jump costs O(1/FINE) of
    // that bin's count.
    let gauss = |i: usize, j: usize| {
        let (mut p, mut zero, mut positive) = (0.0, false, false);
        for pa in 0..2 {
            for (xa, wa) in GL_X.iter().zip(GL_W) {
                let t = (i as f64 + 0.25 * (2 * pa + 1) as f64 + 0.25 * xa) * dt;
                for pb in 0..2 {
                    for (xb, wb) in GL_X.iter().zip(GL_W) {
                        let phi = (j as f64 + 0.25 * (2 * pb + 1) as f64 + 0.25 * xb) * dp;
                        let q = pdf(dir(t, phi));
                        zero |= q == 0.0;
                        positive |= q > 0.0;
                        p += wa * wb * q;
                    }
                }
            }
        }
        (N_SAMPLES as f64 * p * dt * dp / 16.0, zero && positive)
    };
    let midpoint = |i: usize, j: usize| {
        let mut p = 0.0;
        for a in 0..FINE {
            for b in 0..FINE {
                let t = (i as f64 + (a as f64 + 0.5) / FINE as f64) * dt;
                let phi = (j as f64 + (b as f64 + 0.5) / FINE as f64) * dp;
                p += pdf(dir(t, phi));
            }
        }
        N_SAMPLES as f64 * p * dt * dp / (FINE * FINE) as f64
    };
    let mut expected = vec![0.0; K_T * K_P];
    for i in 0..K_T {
        for j in 0..K_P {
            let (e, cut) = gauss(i, j);
            expected[i * K_P + j] = if cut { midpoint(i, j) } else { e };
        }
    }
    // Observed counts.
    let mut observed = vec![0usize; K_T * K_P];
    let mut rng = rng(seed);
    for _ in 0..N_SAMPLES {
        if let Some(l) = sample(uniforms(&mut rng)) {
            let l = l.as_dvec3();
            let t = 1.0 - axis.dot(l);
            if (0.0..t_max).contains(&t) {
                let phi = l.dot(ty).atan2(l.dot(tx)).rem_euclid(2.0 * PI);
                let i = ((t / dt) as usize).min(K_T - 1);
                let j = ((phi / dp) as usize).min(K_P - 1);
                observed[i * K_P + j] += 1;
            }
        }
    }
    let (mut x2, mut kept, mut e_kept, mut o_kept) = (0.0, 0usize, 0.0, 0usize);
    for (e, o) in expected.iter().zip(&observed) {
        if *e >= 5.0 {
            x2 += (*o as f64 - e).powi(2) / e;
            kept += 1;
            e_kept += e;
            o_kept += o;
        }
    }
    let (e_rest, o_rest) = (N_SAMPLES as f64 - e_kept, (N_SAMPLES - o_kept) as f64);
    if e_rest > 0.0 {
        x2 += (o_rest - e_rest).powi(2) / e_rest;
    }
    Outcome { x2, dof: kept, critical: chi_square_critical(kept, Z_0_001) }
}

fn check(name: &str, o: &Outcome) {
    println!("{name}: X² = {:.1}, k = {}, critical (α = 0.001) = {:.1}", o.x2, o.dof, o.critical);
    assert!(o.dof >= 30, "{name}: only {} bins kept", o.dof);
    assert!(
        o.x2 < o.critical,
        "{name}: X² = {:.1} ≥ {:.1} (k = {}): the sampler does not follow its pdf",
        o.x2,
        o.critical,
        o.dof
    );
}

const SWEEP: [f64; 5] = [0.0, 1.0, 10.0, 100.0, 1000.0];
const VIEWS: [f64; 3] = [0.0, 45.0, 80.0];

#[test]
fn cosine_sampler_matches_its_pdf() {
    let n = normal();
    let o =
        chi_square(n, 1.0, 1, |u| b32::sample_cosine(n.as_vec3(), u).map(|s| s.direction), |l| b64::cosine_pdf(n, l));
    check("cosine", &o);
}

#[test]
fn modified_phong_sampler_matches_its_pdf() {
    let nrm = normal();
    for (k, n) in SWEEP.into_iter().enumerate() {
        for (j, deg) in VIEWS.into_iter().enumerate() {
            let v = viewer(deg);
            let axis = if n > 0.0 { nrm * (2.0 * nrm.dot(v)) - v } else { nrm };
            let t_max = (8.0 / (n + 1.0)).min(1.0 + axis.dot(nrm).abs().min(1.0));
            let o = chi_square(
                axis.normalize(),
                t_max,
                (10 + 3 * k + j) as u8,
                |u| b32::sample_modified_phong(nrm.as_vec3(), v.as_vec3(), n as f32, u).map(|s| s.direction),
                |l| b64::modified_phong_pdf(nrm, l, v, n),
            );
            check(&format!("modified Phong n = {n}, θ_V = {deg}°"), &o);
        }
    }
}

#[test]
fn blinn_phong_sampler_matches_its_pdf() {
    let nrm = normal();
    for (k, n) in SWEEP.into_iter().enumerate() {
        for (j, deg) in VIEWS.into_iter().enumerate() {
            let v = viewer(deg);
            // The L lobe is about the mirror direction, about twice as wide as the H lobe.
            let axis = (nrm * (2.0 * nrm.dot(v)) - v).normalize();
            let t_max = (32.0 / (n + 1.0)).min(2.0);
            let o = chi_square(
                axis,
                t_max,
                (40 + 3 * k + j) as u8,
                |u| b32::sample_blinn_phong(nrm.as_vec3(), v.as_vec3(), n as f32, u).map(|s| s.direction),
                |l| b64::blinn_phong_pdf(nrm, l, v, n),
            );
            check(&format!("Blinn-Phong n = {n}, θ_V = {deg}°"), &o);
        }
    }
}

#[test]
fn combined_sampler_matches_its_mixture_pdf() {
    let nrm = normal();
    let v = viewer(45.0);
    for (seed, lobe) in [(70, SpecularLobe::ModifiedPhong), (71, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact))] {
        let m32 = b32::Brdf::new(Rgb::new(0.5, 0.3, 0.2), Rgb::splat(0.4), 30.0, lobe).unwrap();
        let lobe64 = match lobe {
            SpecularLobe::ModifiedPhong => b64::SpecularLobe::ModifiedPhong,
            SpecularLobe::BlinnPhong(_) => b64::SpecularLobe::BlinnPhong(b64::BlinnPhongNorm::Exact),
        };
        let m64 =
            b64::Brdf::new(phong::f64::Rgb::new(0.5, 0.3, 0.2), phong::f64::Rgb::splat(0.4), 30.0, lobe64).unwrap();
        let o = chi_square(
            nrm,
            1.0,
            seed,
            |u| m32.sample(nrm.as_vec3(), v.as_vec3(), u).map(|s| s.direction),
            |l| m64.pdf(nrm, l, v),
        );
        check(&format!("Brdf {lobe:?}"), &o);
    }
}
