//! The gallery figure: one lit sphere shaded by the GPU (through phong::wgsl) and by the
//! crate, and their difference, side by side in one PNG.

use crate::cases::{GpuCase, OUT_FLOATS};
use crate::gpu::Gpu;
use glam::Vec3;
use phong::srgb::Srgb8;
use phong::{GpuLight, GpuMaterial, GpuViewer, Light, Lighting, Material, Rgb, Viewer};

/// Side of each panel, pixels.
const SIZE: usize = 256;
/// Pixels between panels.
const GAP: usize = 8;
/// The difference panel shows |Δ| × this, in 8-bit codes.
const GAIN: u32 = 32;

/// Renders the three panels (GPU | CPU | |GPU − CPU| × 32, on white) into `path`; returns
/// the largest difference between the two renderings in sRGB 8-bit codes over all
/// channels, and the largest in ulps of the linear (unclamped) colours.
pub fn render(gpu: &Gpu, path: &str) -> Result<(u8, u64), String> {
    let lights = [
        Light::directional(Vec3::new(-1.0, 1.0, 1.0), Rgb::new(0.8, 0.8, 0.75)),
        Light::point(Vec3::new(2.0, -1.0, 2.0), Rgb::new(1.2, 0.7, 0.3))
            .with_attenuation(1.0, 0.1, 0.05)
            .map_err(|e| e.to_string())?,
        Light::point(Vec3::new(0.0, 3.0, 1.0), Rgb::new(0.3, 0.5, 1.5))
            .with_spot(Vec3::new(0.0, -2.4, -0.2), 0.5, 8.0)
            .map_err(|e| e.to_string())?,
    ];
    let viewer = Viewer::Local(Vec3::new(0.0, 0.0, 5.0));
    let ambient = Rgb::splat(0.1);
    let material = Material::builder()
        .ambient(Rgb::new(0.6, 0.1, 0.1))
        .diffuse(Rgb::new(0.7, 0.12, 0.1))
        .specular(Rgb::splat(0.6))
        .shininess(60.0)
        .build()
        .map_err(|e| e.to_string())?;
    let scene = Lighting::new(ambient, &lights, viewer);

    // The visible points of a unit sphere at the origin, seen along −z.
    let mut pixels = Vec::new();
    let mut cases = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let sx = (x as f32 + 0.5) / SIZE as f32 * 2.2 - 1.1;
            let sy = 1.1 - (y as f32 + 0.5) / SIZE as f32 * 2.2;
            let r2 = sx * sx + sy * sy;
            if r2 > 1.0 {
                continue;
            }
            let p = Vec3::new(sx, sy, (1.0 - r2).sqrt());
            let n = p.normalize();
            pixels.push((x, y, p, n));
            cases.push(GpuCase {
                n: n.to_array(),
                first_light: 0,
                l: n.to_array(),
                shininess: 0.0,
                v: n.to_array(),
                light_count: lights.len() as u32,
                p: p.to_array(),
                distance: 1.0,
                scene_ambient: ambient.into(),
                _pad: 0.0,
                viewer: GpuViewer::from(viewer),
                material: GpuMaterial::from(material),
            });
        }
    }
    let gpu_lights: Vec<GpuLight> = lights.iter().map(|&l| l.into()).collect();
    let out = gpu.run(
        &crate::shader(),
        bytemuck::cast_slice(&cases),
        cases.len(),
        bytemuck::cast_slice(&gpu_lights),
        OUT_FLOATS * 4,
    );
    let out: &[f32] = bytemuck::cast_slice(&out);

    let width = 3 * SIZE + 2 * GAP;
    let mut image = vec![255u8; width * SIZE * 3]; // white background
    let mut max = 0u8;
    let mut max_ulps = 0u64;
    for (i, &(x, y, p, n)) in pixels.iter().enumerate() {
        let t = &out[i * OUT_FLOATS + 20..i * OUT_FLOATS + 23];
        let linear_cpu = scene.shade(&material, p, n);
        for (a, b) in [(t[0], linear_cpu.r), (t[1], linear_cpu.g), (t[2], linear_cpu.b)] {
            max_ulps = max_ulps.max(crate::compare::ulps(a, b));
        }
        let on_gpu = Srgb8::from_linear(Rgb::new(t[0], t[1], t[2]).saturate());
        let on_cpu = Srgb8::from_linear(linear_cpu.saturate());
        let g = [on_gpu.r, on_gpu.g, on_gpu.b];
        let c = [on_cpu.r, on_cpu.g, on_cpu.b];
        let diff = [0, 1, 2].map(|k| g[k].abs_diff(c[k]));
        max = max.max(diff[0]).max(diff[1]).max(diff[2]);
        for (panel, rgb) in [g, c, diff.map(|d| (u32::from(d) * GAIN).min(255) as u8)].iter().enumerate() {
            let at = (y * width + panel * (SIZE + GAP) + x) * 3;
            image[at..at + 3].copy_from_slice(rgb);
        }
    }
    let file = std::fs::File::create(path).map_err(|e| format!("{path}: {e}"))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width as u32, SIZE as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&image).map_err(|e| e.to_string())?;
    Ok((max, max_ulps))
}
