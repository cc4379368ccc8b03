//! Figure 10: two-sided lighting (`GL_LIGHT_MODEL_TWO_SIDE`) on an open surface, a bowl
//! whose normals point outward, seen from above and lit by a lamp over its opening (and
//! its outside by a dim light from the front): the inside is the surface's back. One-sided, the back sees only the ambient light;
//! two-sided, it is lit with the normal flipped; with a back material, in its own colour.

use super::figure::{BACKGROUND, Figure, Panel};
use super::spheres::{PANEL, SUPERSAMPLE};
use crate::common::mesh::{Mesh, icosphere};
use crate::common::raster::{Camera, Target, draw_mesh, lerp3};
use glam::Vec3;
use phong::{Light, Lighting, Material, Rgb, Viewer};

/// The lower part of a unit sphere (below y = 0.3): an open bowl, normals outward, each
/// triangle in both windings so the rasteriser draws its inside too.
fn bowl() -> Mesh {
    let sphere = icosphere(Vec3::ZERO, 1.0, 4);
    let mut m = Mesh { positions: sphere.positions.clone(), normals: sphere.normals.clone(), triangles: Vec::new() };
    for t in &sphere.triangles {
        let c = t.iter().map(|&i| sphere.positions[i as usize]).sum::<Vec3>() / 3.0;
        if c.y < 0.3 {
            m.triangles.push(*t);
            m.triangles.push([t[0], t[2], t[1]]);
        }
    }
    m
}

pub fn two_sided(calls: &mut u64) -> Figure {
    let mesh = bowl();
    let camera = Camera::look_at(Vec3::new(0.0, 2.6, 3.0), Vec3::new(0.0, -0.2, 0.0), 36f32.to_radians(), 1.0);
    let lamp =
        Light::point(Vec3::new(-0.4, 1.2, -0.3), Rgb::splat(1.6)).with_attenuation(1.0, 0.0, 0.3).expect("valid");
    // And a dim light from the front, low: it reaches the outside (the front faces) only.
    let lights = [lamp, Light::directional(Vec3::new(-0.6, -0.3, 1.0), Rgb::splat(0.5))];
    let clay = Material::builder()
        .ambient(Rgb::new(0.75, 0.28, 0.16))
        .diffuse(Rgb::new(0.75, 0.28, 0.16))
        .specular(Rgb::splat(0.3))
        .shininess(40.0)
        .build()
        .expect("valid material");
    let glaze = Material::builder()
        .ambient(Rgb::new(0.2, 0.45, 0.7))
        .diffuse(Rgb::new(0.2, 0.45, 0.7))
        .specular(Rgb::splat(0.5))
        .shininess(80.0)
        .build()
        .expect("valid material");
    let one = Lighting::new(Rgb::splat(0.06), &lights, Viewer::Local(camera.eye));
    let scenes = [
        ("one-sided: the inside is a back face", one),
        ("two-sided: lit with N flipped", one.with_two_sided(true)),
        ("two-sided, blue back material", one.with_back_material(&glaze)),
    ];
    let panels = scenes
        .iter()
        .map(|(caption, lighting)| {
            let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
            draw_mesh(&mut target, &camera, &mesh, |f| {
                let (p, n) = mesh.corners(f.triangle);
                *calls += 1;
                lighting.shade(&clay, lerp3(f.bary, p), lerp3(f.bary, n).normalize())
            });
            Panel { caption: (*caption).into(), image: target.color.downsample(SUPERSAMPLE) }
        })
        .collect();
    Figure::from_panels("10-two-sided.png", "10  two-sided lighting", panels, 3)
}
