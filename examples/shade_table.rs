//! Shades points around a unit sphere and prints a table: each term, the summed linear
//! colour and the sRGB pixel it encodes to.
//!
//! Run: `cargo run --example shade_table`
//!
//! The scene is OpenGL's default state (scene ambient 0.2, light 0 white on +z, viewer at
//! infinity on +z) with a second, warm light to the upper left and a plastic material.
//! Walking the normal from the light direction (θ = 0°) past the terminator (θ = 90°)
//! shows the cosine falling to exactly 0 and the highlight narrowing as n grows.

use glam::Vec3;
use phong::reflection::{blinn_phong, lambert, phong};
use phong::srgb::Srgb8;
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let lights = [
        Light::directional(Vec3::Z, Rgb::WHITE),
        Light::directional(Vec3::new(-1.0, 1.0, 1.0), Rgb::new(0.6, 0.4, 0.2)),
    ];
    let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
    let plastic = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.8, 0.1, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(40.0)
        .build()?;
    let v = Vec3::Z;
    let l = Vec3::new(0.0, 0.6, 0.8); // 36.87° from +z: the mirror direction of V is at 36.87° too

    println!("Terms for L = (0, 0.6, 0.8), V = +z, normal tilted by θ in the y-z plane:");
    println!(
        "{:>6} {:>8} {:>8} {:>10} {:>10} {:>10} {:>10}",
        "θ (°)", "N·L", "lambert", "phong n=10", "phong n=50", "blinn n=40", "blinn n=200"
    );
    for deg in [-60.0f32, -30.0, 0.0, 10.0, 18.43, 30.0, 60.0, 90.0, 126.87, 150.0] {
        let t = deg.to_radians();
        let n = Vec3::new(0.0, t.sin(), t.cos());
        println!(
            "{deg:>6.2} {:>8.4} {:>8.4} {:>10.4} {:>10.4} {:>10.4} {:>10.4}",
            n.dot(l),
            lambert(n, l),
            phong(n, l, v, 10.0),
            phong(n, l, v, 50.0),
            blinn_phong(n, l, v, 40.0),
            blinn_phong(n, l, v, 200.0),
        );
    }
    println!("(θ = 18.43° is the half vector: both lobes peak at 1; at 126.87° the light is at 90°: all 0.)");

    println!();
    println!("Lighting::shade, two lights, plastic (kd = (0.8, 0.1, 0.1), ks = 0.5, n = 40):");
    println!("{:>28} {:>28} {:>16} {:>16}", "normal", "linear RGB (Blinn-Phong)", "sRGB", "sRGB (Phong)");
    let phong_plastic = plastic.with_lobe(Lobe::Phong);
    for (x, y) in [(0.0f32, 0.0f32), (-0.2, 0.2), (0.5, 0.0), (0.0, -0.7), (0.9, 0.3), (-0.7, 0.7)] {
        let z = (1.0 - x * x - y * y).max(0.0).sqrt();
        let n = Vec3::new(x, y, z).normalize();
        let c = scene.shade(&plastic, n, n); // the point on the unit sphere with normal n
        let p = Srgb8::from_linear(c);
        let q = Srgb8::from_linear(scene.shade(&phong_plastic, n, n));
        println!(
            "({:>7.4}, {:>7.4}, {:>7.4})  ({:>7.4}, {:>7.4}, {:>7.4})  ({:>3}, {:>3}, {:>3})  ({:>3}, {:>3}, {:>3})",
            n.x, n.y, n.z, c.r, c.g, c.b, p.r, p.g, p.b, q.r, q.g, q.b
        );
    }
    Ok(())
}
