//! Loads Wavefront OBJ files and their MTL files with `tobj`, maps each MTL material to a
//! `phong::Material` in one call (`Material::from_tobj`, feature `tobj`), prints what each
//! mapping dropped, and renders: the sphere once per material, and a real Cornell box.
//!
//! ```text
//! cargo run --release --features tobj --example mtl_obj            # writes gallery/mtl_obj.png
//! cargo run --release --features tobj --example mtl_obj -- OUT_DIR
//! ```
//!
//! The data: `examples/data/sphere.obj` with `materials.mtl`, a 528-triangle sphere and
//! five materials: `illum 0`, `1` and `2`, `illum 2` with `Ns 0` as exporters often write
//! it (the lobe `(N·H)^0` is 1 over the whole lit side: a flat specular wash ending at the
//! terminator), and `illum 3`, mapped onto illum 2 with its ray-traced reflection reported
//! as dropped. And `examples/data/cornell_box.obj` with `cornell_box.mtl` (tinyobjloader's
//! copy of the Cornell box), whose materials have no `illum` line: they map to lit
//! materials (illum 1), so the box is lit by a point light under its ceiling lamp, not flat
//! colour. The OBJ has no normals; the face normals follow the file's winding, and
//! two-sided lighting lights whichever side the camera sees.

#![allow(unreachable_pub, reason = "example modules: `pub` marks what a renderer copying them would export")]

#[path = "common/mod.rs"]
mod common;

use common::canvas::{Canvas, write_png};
use common::mesh::Mesh;
use common::raster::{Camera, Target, draw_mesh, lerp3};
use common::text;
use glam::Vec3;
use phong::{Light, Lighting, Material, MtlColorSpace, MtlMapping, Rgb, Viewer};
use plotters::style::RGBColor;
use std::error::Error;
use std::path::PathBuf;

const PANEL: u32 = 300;
const SUPERSAMPLE: u32 = 3;
const CAPTION: u32 = 44;
const BACKGROUND: Rgb = Rgb::splat(0.012);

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

/// The Cornell box: every model's triangles with face normals from the file's winding,
/// each in both windings (the rasteriser culls one), and the material of each triangle.
fn cornell_mesh(models: &[tobj::Model]) -> (Mesh, Vec<usize>) {
    let mut mesh = Mesh::default();
    let mut material_of = Vec::new();
    for model in models {
        let m = &model.mesh;
        let p = |i: u32| Vec3::from_slice(&m.positions[3 * i as usize..3 * i as usize + 3]) / 100.0;
        for t in m.indices.chunks_exact(3) {
            let [a, b, c] = [p(t[0]), p(t[1]), p(t[2])];
            let n = (b - a).cross(c - a).normalize_or_zero();
            let base = mesh.positions.len() as u32;
            mesh.positions.extend([a, b, c]);
            mesh.normals.extend([n; 3]);
            mesh.triangles.extend([[base, base + 1, base + 2], [base, base + 2, base + 1]]);
            material_of.extend([m.material_id.unwrap_or(0); 2]);
        }
    }
    (mesh, material_of)
}

/// The box seen through its open front, lit by a point light just under the ceiling lamp.
fn render_cornell(mesh: &Mesh, material_of: &[usize], materials: &[Material]) -> Canvas {
    let camera = Camera::look_at(Vec3::new(2.78, 2.73, -8.0), Vec3::new(2.78, 2.73, 0.0), 39f32.to_radians(), 1.0);
    let lamp =
        Light::point(Vec3::new(2.78, 5.4, 2.795), Rgb::splat(1.2)).with_attenuation(1.0, 0.0, 0.02).expect("valid");
    let lights = [lamp];
    let lighting = Lighting::new(Rgb::splat(0.04), &lights, Viewer::Local(camera.eye)).with_two_sided(true);
    let mut target = Target::new(PANEL * SUPERSAMPLE, PANEL * SUPERSAMPLE, BACKGROUND);
    draw_mesh(&mut target, &camera, mesh, |f| {
        let (p, n) = mesh.corners(f.triangle);
        lighting.shade(&materials[material_of[f.triangle]], lerp3(f.bary, p), n[0])
    });
    target.color.downsample(SUPERSAMPLE)
}

/// Prints one mapping: the model used, the material, and what was dropped.
fn report(name: &str, file_illum: Option<u8>, m: &MtlMapping) {
    let file = file_illum.map_or("none".to_string(), |i| i.to_string());
    let mat = &m.material;
    println!(
        "  {name:<9} illum {file:>4} -> illum {}: ka {:?} kd {:?} ks {:?} ke {:?} n {}; dropped: {}",
        m.illum,
        <[f32; 3]>::from(mat.ambient()),
        <[f32; 3]>::from(mat.diffuse()),
        <[f32; 3]>::from(mat.specular()),
        <[f32; 3]>::from(mat.emission()),
        mat.shininess(),
        m.dropped
    );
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
        match Material::from_tobj(m, MtlColorSpace::Linear) {
            Ok(mapped) => {
                report(&m.name, m.illumination_model, &mapped);
                let file = m.illumination_model.map_or("no illum".to_string(), |i| format!("illum {i}"));
                let caption = format!("{}: {file}, Ns {}", m.name, m.shininess.unwrap_or(0.0));
                let note =
                    if mapped.dropped.is_empty() { String::new() } else { format!("dropped: {}", mapped.dropped) };
                panels.push((caption, note, render(&mesh, &mapped.material)));
            }
            Err(e) => {
                println!("  {:<9} -> error: {e}", m.name);
                panels.push((m.name.clone(), format!("refused: {e}"), Canvas::new(PANEL, PANEL, BACKGROUND)));
            }
        }
    }

    let obj = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/cornell_box.obj");
    let (models, box_materials) = tobj::load_obj(obj, &tobj::GPU_LOAD_OPTIONS)?;
    let box_materials = box_materials?;
    println!("{obj}: {} objects, {} materials", models.len(), box_materials.len());
    let mut mapped = Vec::new();
    for m in &box_materials {
        let mtl = Material::from_tobj(m, MtlColorSpace::Linear)?;
        report(&m.name, m.illumination_model, &mtl);
        mapped.push(mtl.material);
    }
    let (cornell, material_of) = cornell_mesh(&models);
    let note = "no illum: lit (illum 1), two-sided".to_string();
    panels.push(("cornell_box.mtl".to_string(), note, render_cornell(&cornell, &material_of, &mapped)));

    let (width, height) = (PANEL * panels.len() as u32, PANEL + CAPTION);
    let mut canvas = Canvas::new(width, height, BACKGROUND);
    for (i, (_, _, image)) in panels.iter().enumerate() {
        canvas.blit(image, i as u32 * PANEL, CAPTION);
    }
    let mut rgb8 = canvas.to_srgb8();
    for (i, (caption, note, _)) in panels.iter().enumerate() {
        let x = (i as u32 * PANEL + 8) as i32;
        text::draw(&mut rgb8, width, height, caption, (x, 4), 16, RGBColor(225, 225, 225));
        text::draw(&mut rgb8, width, height, note, (x, 24), 12, RGBColor(240, 120, 100));
    }
    let path = out.join("mtl_obj.png");
    write_png(&path, width, height, &rgb8)?;
    println!("wrote {} ({width}x{height})", path.display());
    Ok(())
}
