//! Figures 1–4 and 6: a smooth sphere lit by the crate's illumination model, shaded per
//! pixel (normals interpolated and renormalised: Phong shading, written out by hand here
//! because a finely tessellated sphere needs nothing more).

use super::figure::{BACKGROUND, Figure, Panel};
use crate::common::canvas::Canvas;
use crate::common::mesh::{Mesh, icosphere};
use crate::common::raster::{Camera, Target, draw_mesh, lerp3};
use glam::Vec3;
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// Panel size in pixels, and the supersampling factor per axis.
pub const PANEL: u32 = 320;
pub const SUPERSAMPLE: u32 = 3;

/// The camera every sphere figure uses: 4 units in front of a unit sphere at the origin.
pub fn camera() -> Camera {
    Camera::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 36f32.to_radians(), 1.0)
}

/// A scene as a renderer has it: ambient light, lights, and the eye (a local viewer).
pub struct Scene {
    pub ambient: Rgb,
    pub lights: Vec<Light>,
}

/// Renders `mesh` with `material`, per-pixel lighting, `SUPERSAMPLE`² samples per pixel.
/// Returns the image and the number of `shade` calls.
pub fn render_smooth(scene: &Scene, material: &Material, mesh: &Mesh) -> (Canvas, u64) {
    let cam = camera();
    let lighting = Lighting::new(scene.ambient, &scene.lights, Viewer::Local(cam.eye));
    let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
    let mut calls = 0u64;
    draw_mesh(&mut target, &cam, mesh, |f| {
        let (p, n) = mesh.corners(f.triangle);
        let position = lerp3(f.bary, p);
        // Interpolated normals are shorter than 1 inside a triangle: renormalise.
        let normal = lerp3(f.bary, n).normalize();
        calls += 1;
        lighting.shade(material, position, normal)
    });
    (target.color.downsample(SUPERSAMPLE), calls)
}

/// The smooth sphere of figures 1–4 and 6.
pub fn smooth_sphere() -> Mesh {
    icosphere(Vec3::ZERO, 1.0, 5)
}

fn material(ka: Rgb, kd: Rgb, ks: f32, n: f32, lobe: Lobe) -> Material {
    Material::builder()
        .ambient(ka)
        .diffuse(kd)
        .specular(Rgb::splat(ks))
        .shininess(n)
        .build()
        .expect("valid material")
        .with_lobe(lobe)
}

/// Terracotta, the classic kind of matte object.
const CLAY: Rgb = Rgb::new(0.75, 0.28, 0.16);

/// Figure 1: ambient only, `I = Ia·ka`: every point the same colour, a flat disc.
pub fn ambient(mesh: &Mesh, calls: &mut u64) -> Figure {
    let scene = Scene { ambient: Rgb::splat(0.5), lights: vec![] };
    let (image, n) = render_smooth(&scene, &material(CLAY, CLAY, 0.0, 1.0, Lobe::BlinnPhong), mesh);
    *calls += n;
    let panels = vec![Panel { caption: "ambient only: I = Ia ka".into(), image }];
    Figure::from_panels("01-ambient.png", "1  ambient only", panels, 1)
}

/// Figure 2: Lambert, one light from the upper left, side-on enough that the terminator
/// (N·L = 0) crosses the visible disc; no ambient, so past 90° it is black.
pub fn lambert(mesh: &Mesh, calls: &mut u64) -> Figure {
    let scene = Scene { ambient: Rgb::BLACK, lights: vec![Light::directional(Vec3::new(-1.0, 0.6, 0.35), Rgb::WHITE)] };
    let (image, n) = render_smooth(&scene, &material(Rgb::BLACK, CLAY, 0.0, 1.0, Lobe::BlinnPhong), mesh);
    *calls += n;
    let panels = vec![Panel { caption: "Lambert: I = Il kd max(N.L, 0)".into(), image }];
    Figure::from_panels("02-lambert.png", "2  Lambert, one light", panels, 1)
}

/// Figure 3: a white sphere, a little ambient, and a red, a green and a blue light from
/// three directions: where two overlap their colours add (yellow, cyan, magenta).
pub fn three_lights(mesh: &Mesh, calls: &mut u64) -> Figure {
    let scene = Scene {
        ambient: Rgb::splat(0.05),
        lights: vec![
            Light::directional(Vec3::new(-1.0, -0.5, 0.5), Rgb::new(1.0, 0.0, 0.0)),
            Light::directional(Vec3::new(1.0, -0.5, 0.5), Rgb::new(0.0, 1.0, 0.0)),
            Light::directional(Vec3::new(0.0, 1.0, 0.45), Rgb::new(0.0, 0.0, 1.0)),
        ],
    };
    let white = Rgb::splat(0.8);
    let (image, n) = render_smooth(&scene, &material(white, white, 0.0, 1.0, Lobe::BlinnPhong), mesh);
    *calls += n;
    let panels = vec![Panel { caption: "Ia ka + sum of Ii kd (N.Li), RGB lights".into(), image }];
    Figure::from_panels("03-three-lights.png", "3  three coloured lights", panels, 1)
}

/// Figure 4: Phong's specular lobe `(R·V)^n` at n = 10 and n = 50, same light, same
/// viewer: the highlight (white, the light's colour) shrinks as n grows.
pub fn specular(mesh: &Mesh, calls: &mut u64) -> Figure {
    let scene =
        Scene { ambient: Rgb::splat(0.1), lights: vec![Light::directional(Vec3::new(-0.8, 0.9, 1.0), Rgb::WHITE)] };
    let panels = [10.0, 50.0]
        .into_iter()
        .map(|n| {
            let m = material(CLAY * 0.5, CLAY * 0.8, 0.6, n, Lobe::Phong);
            let (image, c) = render_smooth(&scene, &m, mesh);
            *calls += c;
            Panel { caption: format!("Phong specular, n = {n}"), image }
        })
        .collect();
    Figure::from_panels("04-specular-n10-n50.png", "4  Phong n = 10 | n = 50", panels, 2)
}

/// Figure 6: Phong `(R·V)^n` against Blinn-Phong `(N·H)^4n`, with the light near the
/// viewer (normal incidence: the two highlights nearly match, which is what the rule
/// n_Blinn ≈ 4·n_Phong is for) and with the light behind the sphere, toward its rim
/// (grazing incidence: the rule no longer holds; the two highlights differ in size and
/// shape, Phong's smeared along the rim, Blinn-Phong's a compact spot).
pub fn phong_vs_blinn(mesh: &Mesh, calls: &mut u64) -> Figure {
    let n_phong = 20.0;
    let cases = [("normal", Vec3::new(-0.25, 0.25, 1.0)), ("grazing", Vec3::new(-1.0, 0.55, -0.55))];
    let mut panels = Vec::new();
    for (incidence, to_light) in cases {
        let scene = Scene { ambient: Rgb::splat(0.06), lights: vec![Light::directional(to_light, Rgb::WHITE)] };
        for (lobe, n, name) in
            [(Lobe::Phong, n_phong, "Phong (R.V)^"), (Lobe::BlinnPhong, 4.0 * n_phong, "Blinn (N.H)^")]
        {
            let m = material(Rgb::new(0.1, 0.2, 0.35), Rgb::new(0.12, 0.25, 0.5), 0.7, n, lobe);
            let (image, c) = render_smooth(&scene, &m, mesh);
            *calls += c;
            panels.push(Panel { caption: format!("{incidence}: {name}{n}"), image });
        }
    }
    Figure::from_panels("06-phong-vs-blinn.png", "6  Phong vs Blinn-Phong, n_B = 4 n_P", panels, 2)
}
