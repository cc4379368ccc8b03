//! The specular-lobe probability of the combined BRDF sampler, channel mean against
//! luminance: the variance of the one-sample albedo estimate for coloured materials.
//!
//! For each material, lobe, exponent and view, draws `N` samples from the mixture
//! `p·pdf_spec + (1 − p)·pdf_diffuse` twice, with `p` from the channel means (what
//! [`Brdf`] uses) and from Rec. 709 luminance (Mitsuba 0.6's `getLuminance`), and prints
//! the variance of the luminance of the weight `f_r·(N·L)/pdf` and the sum of the
//! per-channel variances, with the same uniforms for both, then a summary by view angle.
//! `cargo run --release --example specular_weight`; the result is in `docs/brdf.md`.

use glam::Vec3;
use phong::Rgb;
use phong::brdf::{
    BlinnPhongNorm, Brdf, SpecularLobe, blinn_phong_pdf, cosine_pdf, modified_phong_pdf, sample_blinn_phong,
    sample_cosine, sample_modified_phong,
};

/// SplitMix64, seeded: reproducible uniforms in [0, 1).
struct Mix(u64);
impl Mix {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }
}

fn luminance(c: Rgb) -> f64 {
    0.212_671 * f64::from(c.r) + 0.715_160 * f64::from(c.g) + 0.072_169 * f64::from(c.b)
}

fn mean(c: Rgb) -> f32 {
    (c.r + c.g + c.b) / 3.0
}

/// (variance of the luminance of the weight, Σ per-channel variances) over `count` samples.
fn variance(m: &Brdf, v: Vec3, p: f32, count: usize, seed: u64) -> (f64, f64) {
    let n = Vec3::Z;
    let mut r = Mix(seed);
    let (mut s1, mut s2) = (0.0_f64, 0.0_f64);
    let (mut c1, mut c2) = ([0.0_f64; 3], [0.0_f64; 3]);
    for _ in 0..count {
        let (u0, u1) = (r.next(), r.next());
        let dir = if u0 < p {
            let u = [(u0 / p).min(1.0 - f32::EPSILON / 2.0), u1];
            match m.lobe() {
                SpecularLobe::ModifiedPhong => sample_modified_phong(n, v, m.shininess(), u),
                SpecularLobe::BlinnPhong(_) => sample_blinn_phong(n, v, m.shininess(), u),
            }
        } else {
            sample_cosine(n, [((u0 - p) / (1.0 - p)).min(1.0 - f32::EPSILON / 2.0), u1])
        }
        .map(|s| s.direction);
        let w = dir.map_or(Rgb::BLACK, |l| {
            let spec = match m.lobe() {
                SpecularLobe::ModifiedPhong => modified_phong_pdf(n, l, v, m.shininess()),
                SpecularLobe::BlinnPhong(_) => blinn_phong_pdf(n, l, v, m.shininess()),
            };
            let pdf = p * spec + (1.0 - p) * cosine_pdf(n, l);
            let cos = n.dot(l);
            if pdf > 0.0 && cos > 0.0 { m.eval(n, l, v) * (cos / pdf) } else { Rgb::BLACK }
        });
        let y = luminance(w);
        s1 += y;
        s2 += y * y;
        for (i, c) in [w.r, w.g, w.b].into_iter().enumerate() {
            c1[i] += f64::from(c);
            c2[i] += f64::from(c) * f64::from(c);
        }
    }
    let k = count as f64;
    let var = |a: f64, b: f64| b / k - (a / k) * (a / k);
    (var(s1, s2), (0..3).map(|i| var(c1[i], c2[i])).sum())
}

fn main() {
    let count = 400_000;
    let materials = [
        ("issue's (0.5,0.3,0.1)/(0.2,0.3,0.4)", Rgb::new(0.5, 0.3, 0.1), Rgb::new(0.2, 0.3, 0.4)),
        ("red plastic", Rgb::new(0.8, 0.05, 0.05), Rgb::splat(0.04)),
        ("blue plastic", Rgb::new(0.05, 0.1, 0.7), Rgb::splat(0.2)),
        ("gold-like", Rgb::splat(0.02), Rgb::new(0.9, 0.64, 0.26)),
        ("green/magenta", Rgb::new(0.1, 0.6, 0.1), Rgb::new(0.4, 0.05, 0.4)),
        ("grey (p equal)", Rgb::splat(0.5), Rgb::splat(0.3)),
    ];
    println!("{count} samples per row; var(Y) = variance of the luminance of the weight, Σvar = sum over channels");
    println!(
        "| material | lobe | n | θ_V | p mean | p lum | var(Y) mean | var(Y) lum | ratio | Σvar mean | Σvar lum | ratio |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    // Per view angle: rows, luminance wins on var(Y), on Σvar, Σ ln ratio var(Y), Σ ln ratio Σvar.
    let mut by_view = [(0usize, 0usize, 0usize, 0.0_f64, 0.0_f64); 3];
    let mut rows = 0u64;
    for (name, kd, ks) in materials {
        for lobe in [SpecularLobe::ModifiedPhong, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact)] {
            for n in [10.0_f32, 100.0, 1000.0] {
                for (vi, theta) in [0.0_f32, 45.0, 75.0].into_iter().enumerate() {
                    let m = Brdf::new(kd, ks, n, lobe).unwrap();
                    let t = theta.to_radians();
                    let v = Vec3::new(t.sin(), 0.0, t.cos());
                    let p_mean = mean(ks) / (mean(kd) + mean(ks));
                    let (lk, ls) = (luminance(kd) as f32, luminance(ks) as f32);
                    let p_lum = ls / (lk + ls);
                    let seed = 0x5eed + rows;
                    let (ym, cm) = variance(&m, v, p_mean, count, seed);
                    let (yl, cl) = variance(&m, v, p_lum, count, seed);
                    rows += 1;
                    let b = &mut by_view[vi];
                    *b = (
                        b.0 + 1,
                        b.1 + usize::from(yl < ym),
                        b.2 + usize::from(cl < cm),
                        b.3 + (yl / ym).ln(),
                        b.4 + (cl / cm).ln(),
                    );
                    let lobe_name = if lobe == SpecularLobe::ModifiedPhong { "phong" } else { "blinn" };
                    println!(
                        "| {name} | {lobe_name} | {n} | {theta} | {p_mean:.4} | {p_lum:.4} | {ym:.4e} | {yl:.4e} | {:.3} | {cm:.4e} | {cl:.4e} | {:.3} |",
                        yl / ym,
                        cl / cm
                    );
                }
            }
        }
    }
    for (theta, (k, wy, wc, ly, lc)) in [0, 45, 75].into_iter().zip(by_view) {
        println!(
            "θ_V = {theta}°: luminance lower var(Y) in {wy}/{k} rows (geometric-mean ratio {:.3}), lower Σvar in {wc}/{k} ({:.3})",
            (ly / k as f64).exp(),
            (lc / k as f64).exp()
        );
    }
}
