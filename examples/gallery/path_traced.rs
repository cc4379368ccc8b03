//! Figure 9: the physically based form at work — a sphere under a sky, integrated by
//! Monte Carlo with the crate's BRDF importance samplers (`phong::brdf::Brdf::sample`),
//! beside the closed-form image for the Lambertian case, so the noise is seen converging
//! to the analytic answer.
//!
//! The sky radiance is `½(1 + ω·d)` (plus, in the glossy panel, a small sun
//! `8·max(ω·d, 0)^400`); for a Lambertian sphere its exact reflected radiance is
//! `kd·(½ + N·d/3)`, which the first panel shows. `examples/path_traced_sphere.rs`
//! measures the convergence in numbers.

use super::figure::{BACKGROUND, Figure, Panel};
use crate::common::canvas::Canvas;
use glam::Vec3;
use phong::Rgb;
use phong::brdf::{BlinnPhongNorm, Brdf, SpecularLobe};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};

const SIZE: u32 = 200;

fn sun() -> Vec3 {
    Vec3::new(-0.45, 0.75, 0.5).normalize()
}

fn sky(w: Vec3) -> f32 {
    0.5 * (1.0 + w.dot(sun()))
}

fn sky_with_sun(w: Vec3) -> f32 {
    sky(w) + 8.0 * w.dot(sun()).max(0.0).powf(400.0)
}

/// Renders a sphere filling the panel; `pixel` gives the colour for a visible normal.
fn sphere(mut pixel: impl FnMut(Vec3) -> Rgb) -> Canvas {
    let mut c = Canvas::new(SIZE, SIZE, BACKGROUND);
    for py in 0..SIZE {
        for px in 0..SIZE {
            let x = (2.0 * (px as f32 + 0.5) / SIZE as f32 - 1.0) / 0.9;
            let y = (1.0 - 2.0 * (py as f32 + 0.5) / SIZE as f32) / 0.9;
            let r2 = x * x + y * y;
            if r2 < 1.0 {
                c.set(px, py, pixel(Vec3::new(x, y, (1.0 - r2).sqrt())));
            }
        }
    }
    c
}

/// The mean of `spp` one-bounce estimates `f_r·cos/pdf · L_sky` (a sample below the
/// surface contributes 0, as the sampler documents).
fn estimate(m: &Brdf, n: Vec3, spp: u32, rng: &mut SmallRng, sky: fn(Vec3) -> f32) -> Rgb {
    let mut sum = Rgb::BLACK;
    for _ in 0..spp {
        if let Some(s) = m.sample(n, Vec3::Z, [rng.random::<f32>(), rng.random::<f32>()]) {
            sum += s.weight() * sky(s.direction);
        }
    }
    sum * (1.0 / spp as f32)
}

pub fn path_traced(calls: &mut u64) -> Figure {
    let matte = Brdf::new(Rgb::new(0.8, 0.5, 0.3), Rgb::BLACK, 1.0, SpecularLobe::default()).expect("valid");
    let glossy =
        Brdf::new(Rgb::new(0.5, 0.15, 0.1), Rgb::splat(0.4), 100.0, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact))
            .expect("valid");
    let mut rng = SmallRng::seed_from_u64(2026);
    let mut panels = Vec::new();
    for spp in [4u32, 64] {
        let image = sphere(|n| estimate(&matte, n, spp, &mut rng, sky));
        *calls += u64::from(SIZE * SIZE) * u64::from(spp);
        panels.push(Panel { caption: format!("Lambert, {spp} spp"), image });
    }
    panels.push(Panel {
        caption: "Lambert, exact".into(),
        image: sphere(|n| matte.diffuse() * (0.5 + n.dot(sun()) / 3.0)),
    });
    let image = sphere(|n| estimate(&glossy, n, 64, &mut rng, sky_with_sun));
    *calls += u64::from(SIZE * SIZE) * 64;
    panels.push(Panel { caption: "Blinn-Phong n=100, 64 spp".into(), image });
    Figure::from_panels("09-path-traced.png", "9  Monte Carlo with the BRDF samplers", panels, 4)
}
