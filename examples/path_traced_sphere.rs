//! A Monte-Carlo-integrated sphere under a sky, rendered with `phong::brdf`'s combined
//! sampler, and the convergence of the estimate to the analytic result.
//!
//! ```text
//! cargo run --release --example path_traced_sphere [OUT_DIR]     # default: gallery/
//! ```
//!
//! Scene: two unit spheres seen by an orthographic camera along −Z (so `V = +Z` at every
//! pixel), lit by a sky of radiance `L_sky(ω) = (1 + ω·d)/2` (1 toward the sun direction
//! `d`, 0 opposite). The spheres are convex and alone, so every sampled direction above the
//! surface sees the sky and one bounce is the exact solution: each pixel estimates
//! `L_o = ∫ f_r(L, V)·L_sky(L)·(N·L) dω` by the mean of `weight·L_sky(L)` over the BRDF
//! samples. Left: Lambertian, `kd = (0.8, 0.5, 0.3)`. Right: `kd = (0.5, 0.15, 0.1)`, `ks =
//! 0.4`, Blinn-Phong (exact normalisation) with n = 100. The picture adds a small bright
//! sun to the sky so that the highlight shows; the convergence tables use the plain sky.
//!
//! Analytic results used to measure convergence (derivations in docs/brdf.md):
//! - Lambert: `∫ (1/π)·L_sky·(N·L) dω = 1/2 + (N·d)/3`, per unit kd, at every pixel.
//! - At the centre pixel (`N = V`), a normalised lobe of albedo `a = 1` and first moment
//!   `m = ∫ f_r (N·L) L dω = m_z N` gives `ks·(a + m_z (N·d))/2`, with `m_z = (n+2)/(n+3)` for
//!   the modified Phong lobe and, for Blinn-Phong, `m_z = C(n)·8π[4c^(n+6)/(n+6) −
//!   4c^(n+4)/(n+4) + c^(n+2)/(n+2)]` from `c = 1/√2` to 1.
//!
//! Writes `OUT_DIR/path_traced_sphere.png` (sRGB) and prints the convergence tables.

use glam::Vec3;
use phong::brdf::{BlinnPhongNorm, Brdf, SpecularLobe, blinn_phong_normalization};
use phong::{Rgb, srgb::Srgb8};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};
use std::io::BufWriter;

fn sun() -> Vec3 {
    Vec3::new(-0.45, 0.75, 0.5).normalize()
}

fn sky(w: Vec3) -> f32 {
    0.5 * (1.0 + w.dot(sun()))
}

/// The picture's sky: the same gradient plus a small bright sun, `8·max(ω·d, 0)^400`, so
/// that the glossy lobe shows a highlight. (No closed form: used for the image only.)
fn picture_sky(w: Vec3) -> f32 {
    sky(w) + 8.0 * w.dot(sun()).max(0.0).powf(400.0)
}

/// One pixel's estimate of `L_o` with `spp` BRDF samples (a path that falls below the
/// surface contributes 0, as the sampler documents).
fn estimate(m: &Brdf, n: Vec3, v: Vec3, spp: usize, rng: &mut SmallRng, sky: fn(Vec3) -> f32) -> Rgb {
    let mut sum = Rgb::BLACK;
    for _ in 0..spp {
        if let Some(s) = m.sample(n, v, [rng.random::<f32>(), rng.random::<f32>()]) {
            sum += s.weight() * sky(s.direction);
        }
    }
    sum * (1.0 / spp as f32)
}

/// The normal of the unit sphere seen at (x, y) ∈ [−1, 1]², if the pixel hits it.
fn normal_at(x: f32, y: f32) -> Option<Vec3> {
    let r2 = x * x + y * y;
    (r2 < 1.0).then(|| Vec3::new(x, y, (1.0 - r2).sqrt()))
}

/// `m_z` of the Blinn-Phong lobe with the given constant at V = N (see the module docs).
fn blinn_first_moment(n: f64, c_n: f64) -> f64 {
    let f =
        |c: f64| 4.0 * c.powf(n + 6.0) / (n + 6.0) - 4.0 * c.powf(n + 4.0) / (n + 4.0) + c.powf(n + 2.0) / (n + 2.0);
    c_n * 8.0 * std::f64::consts::PI * (f(1.0) - f(std::f64::consts::FRAC_1_SQRT_2))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "gallery".to_owned());
    std::fs::create_dir_all(&out)?;
    let v = Vec3::Z;
    let matte = Brdf::new(Rgb::new(0.8, 0.5, 0.3), Rgb::BLACK, 1.0, SpecularLobe::default())?;
    let glossy =
        Brdf::new(Rgb::new(0.5, 0.15, 0.1), Rgb::splat(0.4), 100.0, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact))?;

    // 1. Convergence of the whole Lambertian sphere to the analytic image.
    println!("Lambertian sphere, kd = (0.8, 0.5, 0.3), 96 × 96 pixels, against kd·(1/2 + N·d/3):");
    println!("{:>6} {:>12} {:>14}", "spp", "RMS error", "RMS·√spp");
    let size = 96;
    for spp in [1, 4, 16, 64, 256, 1024] {
        let mut rng = SmallRng::seed_from_u64(spp as u64);
        let (mut se, mut count) = (0.0f64, 0usize);
        for py in 0..size {
            for px in 0..size {
                let (x, y) = (2.0 * (px as f32 + 0.5) / size as f32 - 1.0, 1.0 - 2.0 * (py as f32 + 0.5) / size as f32);
                let Some(n) = normal_at(x, y) else { continue };
                let got = estimate(&matte, n, v, spp, &mut rng, sky);
                let want = matte.diffuse() * (0.5 + n.dot(sun()) / 3.0);
                se += f64::from((got.r - want.r).powi(2) + (got.g - want.g).powi(2) + (got.b - want.b).powi(2)) / 3.0;
                count += 1;
            }
        }
        let rms = (se / count as f64).sqrt();
        println!("{spp:>6} {rms:>12.6} {:>14.5}", rms * (spp as f64).sqrt());
    }

    // 2. The centre pixel of glossy materials against the closed form.
    let d_z = f64::from(sun().z);
    let cases = [
        ("modified Phong n = 50", SpecularLobe::ModifiedPhong, 50.0_f32, (50.0 + 2.0) / (50.0 + 3.0)),
        (
            "Blinn-Phong exact n = 200",
            SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact),
            200.0,
            blinn_first_moment(200.0, f64::from(blinn_phong_normalization(200.0, BlinnPhongNorm::Exact))),
        ),
    ];
    for (case, (name, lobe, n, m_z)) in cases.into_iter().enumerate() {
        let m = Brdf::new(Rgb::splat(0.5), Rgb::splat(0.4), n, lobe)?;
        let want = 0.5 * (0.5 + d_z / 3.0) + 0.4 * 0.5 * (1.0 + m_z * d_z);
        println!("\ncentre pixel (N = V), kd = 0.5, ks = 0.4, {name}: analytic L_o = {want:.6}");
        println!("{:>9} {:>10} {:>11} {:>11} {:>8}", "samples", "estimate", "|error|", "std. error", "err/se");
        for samples in [100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000] {
            let mut rng = SmallRng::seed_from_u64(1000 * case as u64 + samples as u64);
            let (mut sum, mut sum2) = (0.0f64, 0.0f64);
            for _ in 0..samples {
                let w = m
                    .sample(Vec3::Z, v, [rng.random::<f32>(), rng.random::<f32>()])
                    .map_or(0.0, |s| f64::from(s.weight().r * sky(s.direction)));
                sum += w;
                sum2 += w * w;
            }
            let mean = sum / samples as f64;
            let se = ((sum2 / samples as f64 - mean * mean) / samples as f64).sqrt();
            let err = (mean - want).abs();
            println!("{samples:>9} {mean:>10.6} {err:>11.2e} {se:>11.2e} {:>8.2}", err / se);
        }
    }

    // 3. The picture: 512 × 256, 256 samples per pixel.
    let (w, h, spp) = (512usize, 256usize, 256);
    let background = Rgb::splat(0.1);
    let mut rgb = Vec::with_capacity(w * h * 3);
    let mut rng = SmallRng::seed_from_u64(2026);
    for py in 0..h {
        for px in 0..w {
            // Two 256 × 256 halves, a sphere of radius 0.9 in each.
            let half = px / h;
            let x = (2.0 * ((px % h) as f32 + 0.5) / h as f32 - 1.0) / 0.9;
            let y = (1.0 - 2.0 * (py as f32 + 0.5) / h as f32) / 0.9;
            let c = match normal_at(x, y) {
                Some(n) => estimate(if half == 0 { &matte } else { &glossy }, n, v, spp, &mut rng, picture_sky),
                None => background,
            };
            let p = Srgb8::from_linear(c);
            rgb.extend_from_slice(&[p.r, p.g, p.b]);
        }
    }
    let path = format!("{out}/path_traced_sphere.png");
    let mut encoder = png::Encoder::new(BufWriter::new(std::fs::File::create(&path)?), w as u32, h as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    encoder.write_header()?.write_image_data(&rgb)?;
    println!("\nwrote {path} ({w} × {h}, {spp} samples per pixel)");
    Ok(())
}
