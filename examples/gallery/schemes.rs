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
use glam::Vec3;
use phong::shading::{Prepared, Scheme, Triangle};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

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
/// brightness; middle: the image the chosen schemes give; right: its difference from
/// Phong shading everywhere, scaled so that the tolerance is white.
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
        let luminance = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        tint(chosen[f.triangle]) * (0.15 + 0.85 * luminance.sqrt())
    });
    *calls += c1 + c2 + c1;

    // Difference per sample, before any averaging: max over channels of |chosen − Phong|.
    let mut max_diff = 0.0f32;
    let mut diff = Canvas::new(image.width, image.height, Rgb::BLACK);
    for (i, (a, b)) in image.pixels.iter().zip(&full.pixels).enumerate() {
        let d = (*a - *b).abs().max_channel();
        max_diff = max_diff.max(d);
        diff.pixels[i] = Rgb::splat((d / tolerance).min(1.0));
    }
    let count = |s: Scheme| chosen.iter().filter(|&&c| c == s).count();
    let (nf, ng, np) = (count(Scheme::Flat), count(Scheme::Gouraud), count(Scheme::Phong));
    let panels = vec![
        Panel {
            caption: format!("flat {nf} | Gouraud {ng} | Phong {np}"),
            image: target.color.downsample(SUPERSAMPLE),
        },
        Panel { caption: "the chosen schemes' image".into(), image: image.downsample(SUPERSAMPLE) },
        Panel {
            caption: format!("|diff| (white = 2/255): max {:.2}/255", max_diff * 255.0),
            image: diff.downsample(SUPERSAMPLE),
        },
    ];
    let summary = format!(
        "chooser (tolerance {tolerance:.5} linear): {nf} flat, {ng} Gouraud, {np} Phong of {} triangles; \
         max |chosen - Phong| = {max_diff:.5}",
        chosen.len()
    );
    (Figure::from_panels("07-chooser.png", "7  the chooser at work", panels, 3), summary)
}

pub fn figures(calls: &mut u64) -> SchemeFigures {
    let fgp = flat_gouraud_phong(calls);
    let (ch, summary) = chooser(calls);
    SchemeFigures { flat_gouraud_phong: Some(fgp), chooser: Some(ch), summary }
}
