//! Figures 5 and 7: the shading schemes of `phong::shading` on a low-poly sphere.
//!
//! Each triangle is prepared once (`Scheme::prepare`: the per-face or per-vertex
//! lighting), then the rasteriser asks the prepared scheme for a colour at each pixel's
//! perspective-correct barycentric coordinates (`Prepared::at`).

use super::figure::{BACKGROUND, Figure, Panel};
use super::spheres::{PANEL, SUPERSAMPLE, camera};
use crate::common::canvas::Canvas;
use crate::common::mesh::{Mesh, icosphere};
use crate::common::raster::{Target, draw_mesh};
use crate::common::text;
use glam::Vec3;
use phong::shading::{Prepared, Scheme, Triangle};
use phong::srgb::Srgb8;
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use plotters::style::RGBColor;

/// What this module adds to the gallery.
pub struct SchemeFigures {
    pub flat_gouraud_phong: Option<Figure>,
    pub chooser: Option<Figure>,
    pub summary: String,
}

/// The triangle `t` of `mesh` as the shading module takes it.
fn triangle(mesh: &Mesh, t: usize) -> Triangle {
    let (positions, normals) = mesh.corners(t);
    Triangle::new(positions, normals)
}

/// Renders `mesh` with one prepared scheme per triangle, supersampled; returns the
/// full-resolution target (for exact differences) and the number of `at` calls.
fn render(mesh: &Mesh, prepared: &[Prepared<'_>]) -> (Canvas, u64) {
    let cam = camera();
    let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
    let mut calls = 0u64;
    draw_mesh(&mut target, &cam, mesh, |f| {
        calls += 1;
        prepared[f.triangle].at(f.bary)
    });
    (target.color, calls)
}

/// Figure 5: flat | Gouraud | Phong shading of an 80-triangle icosphere, same material,
/// same light. The light is placed so that the highlight's centre falls exactly on the
/// centre of one face (the mirror direction of the light about the interpolated normal
/// there points at the eye): no vertex of that face is near the highlight, so Gouraud,
/// which only lights the vertices, loses it; flat shading lights the face once at its
/// centre and paints the whole facet with the highlight; Phong shading shows it round.
fn flat_gouraud_phong(calls: &mut u64) -> Figure {
    let mesh = icosphere(Vec3::ZERO, 1.0, 1);
    let eye = camera().eye;
    // The face looking most toward the upper left of the view.
    let aim = Vec3::new(-0.35, 0.4, 1.0).normalize();
    let face = (0..mesh.triangles.len())
        .max_by(|&a, &b| mesh.face_normal(a).dot(aim).total_cmp(&mesh.face_normal(b).dot(aim)))
        .expect("mesh has faces");
    let tri = triangle(&mesh, face);
    let centre = Vec3::splat(1.0 / 3.0);
    let (p, n) = (tri.position_at(centre), tri.normal_at(centre));
    let v = (eye - p).normalize();
    // L = 2(N·V)N − V: then H = (L + V)/‖L + V‖ = N and R = V, the peak of either lobe.
    let to_light = 2.0 * n.dot(v) * n - v;
    let lights = [Light::directional(to_light, Rgb::WHITE)];
    let lighting = Lighting::new(Rgb::splat(0.08), &lights, Viewer::Local(eye));
    let material = Material::builder()
        .ambient(Rgb::new(0.1, 0.35, 0.2))
        .diffuse(Rgb::new(0.1, 0.45, 0.25))
        .specular(Rgb::splat(0.8))
        .shininess(120.0)
        .build()
        .expect("valid material")
        .with_lobe(Lobe::BlinnPhong);
    let names = [
        (Scheme::Flat, "flat: lit once per face"),
        (Scheme::Gouraud, "Gouraud: the highlight is lost"),
        (Scheme::Phong, "Phong shading: lit per pixel"),
    ];
    let panels = names
        .into_iter()
        .map(|(scheme, name)| {
            let prepared: Vec<_> =
                (0..mesh.triangles.len()).map(|t| scheme.prepare(&lighting, &material, &triangle(&mesh, t))).collect();
            let (image, c) = render(&mesh, &prepared);
            *calls += c;
            Panel { caption: name.to_string(), image: image.downsample(SUPERSAMPLE) }
        })
        .collect();
    Figure::from_panels("05-flat-gouraud-phong.png", "5  flat | Gouraud | Phong shading (80 triangles)", panels, 3)
}

/// The tint of each scheme in figure 7.
fn tint(scheme: Scheme) -> Rgb {
    match scheme {
        Scheme::Flat => Rgb::new(0.05, 0.25, 1.0),
        Scheme::Gouraud => Rgb::new(0.1, 0.8, 0.1),
        Scheme::Phong => Rgb::new(1.0, 0.1, 0.05),
    }
}

/// Figure 7: `Scheme::cheapest` on a 1280-triangle icosphere. Left: each triangle tinted
/// by the scheme chosen for it (blue flat, green Gouraud, red Phong), shaded by its
/// brightness, with a colour key; middle: the image the chosen schemes give; right: its
/// difference from Phong shading everywhere, in the PNG's 8-bit sRGB codes, with a key.
fn chooser(calls: &mut u64) -> (Figure, String) {
    let mesh = icosphere(Vec3::ZERO, 1.0, 3);
    let lights = [
        Light::directional(Vec3::new(-0.6, 0.7, 1.0), Rgb::WHITE),
        Light::directional(Vec3::new(1.0, -0.3, 0.2), Rgb::new(0.25, 0.2, 0.5)),
    ];
    let lighting = Lighting::new(Rgb::splat(0.06), &lights, Viewer::Local(camera().eye));
    let material = Material::builder()
        .ambient(Rgb::new(0.6, 0.3, 0.15))
        .diffuse(Rgb::new(0.6, 0.3, 0.15))
        .specular(Rgb::splat(0.6))
        .shininess(60.0)
        .build()
        .expect("valid material")
        .with_lobe(Lobe::BlinnPhong);
    let tolerance = 2.0 / 255.0; // linear RGB, per channel
    let tris: Vec<Triangle> = (0..mesh.triangles.len()).map(|t| triangle(&mesh, t)).collect();
    let chosen: Vec<Scheme> = tris.iter().map(|t| Scheme::cheapest(&lighting, &material, t, tolerance)).collect();
    let prepared: Vec<_> = tris.iter().zip(&chosen).map(|(t, s)| s.prepare(&lighting, &material, t)).collect();
    let reference: Vec<_> = tris.iter().map(|t| Scheme::Phong.prepare(&lighting, &material, t)).collect();

    let (image, c1) = render(&mesh, &prepared);
    let (full, c2) = render(&mesh, &reference);
    // The tinted view: the chosen scheme's colour, modulated by the image's brightness.
    let tinted_prepared: Vec<_> = prepared.clone();
    let cam = camera();
    let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
    draw_mesh(&mut target, &cam, &mesh, |f| {
        let c = tinted_prepared[f.triangle].at(f.bary).saturate();
        tint(chosen[f.triangle]) * (0.15 + 0.85 * c.luminance().sqrt())
    });
    *calls += c1 + c2 + c1;

    // The chooser's bound is in linear light, per sample: check it before any averaging.
    let max_diff =
        image.pixels.iter().zip(&full.pixels).map(|(a, b)| (*a - *b).abs().max_channel()).fold(0.0f32, f32::max);
    // What a reader sees is the PNG: the difference in its 8-bit sRGB codes, per pixel,
    // the largest over the three channels, drawn as a grey ramp from 0 (black) to the
    // largest difference found (white), with a key under the panel.
    let (chosen8, phong8) = (image.downsample(SUPERSAMPLE).to_srgb8(), full.downsample(SUPERSAMPLE).to_srgb8());
    let codes: Vec<u8> = chosen8
        .chunks_exact(3)
        .zip(phong8.chunks_exact(3))
        .map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0))
        .collect();
    let max_codes = codes.iter().copied().max().unwrap_or(0);
    let white = max_codes.max(1);
    let grey: Vec<u8> = codes.iter().flat_map(|&d| [ramp(d, white); 3]).collect();
    let diff = Canvas::from_srgb8(PANEL, PANEL, &grey);
    let count = |s: Scheme| chosen.iter().filter(|&&c| c == s).count();
    let (nf, ng, np) = (count(Scheme::Flat), count(Scheme::Gouraud), count(Scheme::Phong));
    let panels = vec![
        Panel { caption: "the scheme chosen per triangle".into(), image: target.color.downsample(SUPERSAMPLE) },
        Panel { caption: "the chosen schemes' image".into(), image: image.downsample(SUPERSAMPLE) },
        Panel { caption: format!("|chosen − Phong|, 8-bit codes: max {max_codes}"), image: diff },
    ];
    let summary = format!(
        "chooser (tolerance {tolerance:.5} linear): {nf} flat, {ng} Gouraud, {np} Phong of {} triangles; \
         max |chosen - Phong| = {max_diff:.5} linear, {max_codes} in 8-bit sRGB codes",
        chosen.len()
    );
    let mut figure = Figure::from_panels("07-chooser.png", "7  the chooser at work", panels, 3);
    // Keys along the bottom of the first and third panels.
    let y = (figure.height - 24) as i32;
    let mut x = 8;
    for (scheme, name, n) in
        [(Scheme::Flat, "flat", nf), (Scheme::Gouraud, "Gouraud", ng), (Scheme::Phong, "Phong", np)]
    {
        let c = <[u8; 3]>::from(Srgb8::from_linear(tint(scheme)));
        fill_rect(&mut figure, (x, y + 2), (14, 14), c);
        let label = format!("{name} {n}");
        text::draw(&mut figure.rgb8, figure.width, figure.height, &label, (x + 18, y), 15, RGBColor(235, 235, 235));
        x += 26 + 9 * label.len() as i32;
    }
    // The difference key: one outlined swatch per code value (a ramp when there are many).
    let x0 = (2 * PANEL + 8) as i32;
    let steps: Vec<u8> =
        if white <= 6 { (0..=white).collect() } else { (0..=4).map(|k| (u32::from(white) * k / 4) as u8).collect() };
    let mut x = x0;
    for (k, &d) in steps.iter().enumerate() {
        fill_rect(&mut figure, (x - 1, y + 1), (16, 16), [150; 3]);
        fill_rect(&mut figure, (x, y + 2), (14, 14), [ramp(d, white); 3]);
        let label =
            if k + 1 == steps.len() { format!("{d} code{}", if d == 1 { "" } else { "s" }) } else { d.to_string() };
        text::draw(&mut figure.rgb8, figure.width, figure.height, &label, (x + 19, y), 15, RGBColor(235, 235, 235));
        x += 30 + 9 * label.len() as i32;
    }
    (figure, summary)
}

/// The grey code showing a difference of `d` codes on a ramp whose white is `white` codes
/// (a ramp even in sRGB codes, so equal steps of difference look equally spaced).
fn ramp(d: u8, white: u8) -> u8 {
    (u32::from(d.min(white)) * 255 / u32::from(white)) as u8
}

/// Fills a `w × h` rectangle at `(x, y)` of a figure's sRGB bytes with `color`.
fn fill_rect(figure: &mut Figure, (x, y): (i32, i32), (w, h): (i32, i32), color: [u8; 3]) {
    for py in y.max(0)..(y + h).min(figure.height as i32) {
        for px in x.max(0)..(x + w).min(figure.width as i32) {
            let i = 3 * (py as usize * figure.width as usize + px as usize);
            figure.rgb8[i..i + 3].copy_from_slice(&color);
        }
    }
}

pub fn figures(calls: &mut u64) -> SchemeFigures {
    let fgp = flat_gouraud_phong(calls);
    let (ch, summary) = chooser(calls);
    SchemeFigures { flat_gouraud_phong: Some(fgp), chooser: Some(ch), summary }
}
