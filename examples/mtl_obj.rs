//! Loads a Wavefront OBJ and its MTL file with `tobj`, maps each MTL material to a
//! `phong::Material` with `Material::from_mtl`, and renders the mesh once per material.
//!
//! ```text
//! cargo run --release --example mtl_obj            # writes gallery/mtl_obj.png
//! cargo run --release --example mtl_obj -- OUT_DIR
//! ```
//!
//! The data (`examples/data/sphere.obj`, `materials.mtl`) is a 528-triangle sphere and five
//! materials: `illum 0`, `1` and `2`, `illum 2` with `Ns 0` as exporters often write it
//! (the lobe `(N·H)^0` is 1 over the whole lit side: a flat specular wash ending at the
//! terminator), and `illum 3`, which the mapping refuses with an error.

#![allow(unreachable_pub, reason = "example modules: `pub` marks what a renderer copying them would export")]

#[path = "common/mod.rs"]
mod common;

use common::canvas::{Canvas, write_png};
use common::mesh::Mesh;
use common::raster::{Camera, Target, draw_mesh, lerp3};
use common::text;
use glam::Vec3;
use phong::{Light, Lighting, Material, Mtl, Rgb, Viewer};
use plotters::style::RGBColor;
use std::error::Error;
use std::path::PathBuf;

const PANEL: u32 = 300;
const SUPERSAMPLE: u32 = 3;
const CAPTION: u32 = 44;
const BACKGROUND: Rgb = Rgb::splat(0.012);

/// The MTL statements of a `tobj` material, with the loaders' defaults for missing ones.
fn mtl_of(m: &tobj::Material) -> Mtl {
    let rgb = |c: Option<[f32; 3]>| Rgb::from(c.unwrap_or([0.0; 3]));
    Mtl {
        illum: m.illumination_model.map_or(0, u32::from),
        ka: rgb(m.ambient),
        kd: rgb(m.diffuse),
        ks: rgb(m.specular),
        ns: m.shininess.unwrap_or(0.0),
    }
}

/// The first model of the OBJ as a mesh (tobj gives flat arrays with one index list).
fn mesh_of(model: &tobj::Model) -> Mesh {
    let m = &model.mesh;
    let vec3s = |a: &[f32]| a.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect::<Vec<_>>();
    Mesh {
        positions: vec3s(&m.positions),
        // Normals as stored in the file, renormalised (5 decimals are not unit length).
        normals: vec3s(&m.normals).into_iter().map(Vec3::normalize).collect(),
        triangles: m.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
    }
}

fn render(mesh: &Mesh, material: &Material) -> Canvas {
    let camera = Camera::look_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 36f32.to_radians(), 1.0);
    let lights = [Light::directional(Vec3::new(-0.8, 0.9, 1.0), Rgb::WHITE)];
    let lighting = Lighting::new(Rgb::splat(0.15), &lights, Viewer::Local(camera.eye));
    let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
    draw_mesh(&mut target, &camera, mesh, |f| {
        let (p, n) = mesh.corners(f.triangle);
        lighting.shade(material, lerp3(f.bary, p), lerp3(f.bary, n).normalize())
    });
    target.color.downsample(SUPERSAMPLE)
}

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args_os().nth(1).map_or_else(|| PathBuf::from("gallery"), PathBuf::from);
    std::fs::create_dir_all(&out)?;
    let obj = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/sphere.obj");
    let (models, materials) = tobj::load_obj(obj, &tobj::GPU_LOAD_OPTIONS)?;
    let materials = materials?;
    let mesh = mesh_of(&models[0]);
    println!("{obj}: {} triangles, {} materials", mesh.triangles.len(), materials.len());

    let mut panels = Vec::new(); // (caption lines, image)
    for m in &materials {
        let mtl = mtl_of(m);
        match Material::from_mtl(&mtl) {
            Ok(material) => {
                println!(
                    "  {:<9} illum {} -> ka {:?} kd {:?} ks {:?} ke {:?} n {}",
                    m.name,
                    mtl.illum,
                    <[f32; 3]>::from(material.ambient()),
                    <[f32; 3]>::from(material.diffuse()),
                    <[f32; 3]>::from(material.specular()),
                    <[f32; 3]>::from(material.emission()),
                    material.shininess()
                );
                let caption = format!("{}: illum {}, Ns {}", m.name, mtl.illum, mtl.ns);
                panels.push((caption, "".to_string(), render(&mesh, &material)));
            }
            Err(e) => {
                println!("  {:<9} illum {} -> error: {e}", m.name, mtl.illum);
                let caption = format!("{}: illum {}", m.name, mtl.illum);
                panels.push((caption, "refused: not implemented".to_string(), Canvas::new(PANEL, PANEL, BACKGROUND)));
            }
        }
    }

    let (width, height) = (PANEL * panels.len() as u32, PANEL + CAPTION);
    let mut canvas = Canvas::new(width, height, BACKGROUND);
    for (i, (_, _, image)) in panels.iter().enumerate() {
        canvas.blit(image, i as u32 * PANEL, CAPTION);
    }
    let mut rgb8 = canvas.to_srgb8();
    for (i, (caption, note, _)) in panels.iter().enumerate() {
        let x = (i as u32 * PANEL + 8) as i32;
        text::draw(&mut rgb8, width, height, caption, (x, 4), 16, RGBColor(225, 225, 225));
        text::draw(&mut rgb8, width, height, note, (x, 24), 14, RGBColor(240, 120, 100));
    }
    let path = out.join("mtl_obj.png");
    write_png(&path, width, height, &rgb8)?;
    println!("wrote {} ({width}x{height})", path.display());
    Ok(())
}
