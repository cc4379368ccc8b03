//! Two-sided lighting (`GL_LIGHT_MODEL_TWO_SIDE`) through the shading schemes: flat
//! decides per face, Gouraud per vertex, Phong shading per sample, each from the viewer.

use glam::Vec3;
use phong::shading::{Flat, Gouraud, PhongShading, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};

/// A +z-facing triangle, light and eye both on −z: its back is what is seen and lit.
fn back_lit() -> ([Light; 1], Triangle, Material) {
    let lights = [Light::directional(Vec3::new(0.0, 0.6, -0.8), Rgb::WHITE)];
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    let m = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.25))
        .shininess(8.0)
        .build()
        .unwrap();
    (lights, t, m)
}

#[test]
fn every_scheme_lights_the_back_with_the_flipped_normal() {
    let (lights, t, m) = back_lit();
    let eye = Viewer::Infinite(Vec3::NEG_Z);
    let one = Lighting::new(Rgb::splat(0.1), &lights, eye);
    let two = one.with_two_sided(true);
    // What the back should be: the model with N = −z (by hand: 0.1·0.2 + 0.5·0.8 + 0.25·lobe).
    let expect = one.shade(&m, Vec3::ZERO, Vec3::NEG_Z);
    let ambient_only = Rgb::splat(0.1 * 0.2);
    let w = Vec3::new(0.2, 0.3, 0.5);
    // One-sided: the back gets ambient only, in every scheme.
    assert!((Flat::new(&one, &m, &t).at(w) - ambient_only).abs().max_channel() < 1e-7);
    assert!((Gouraud::new(&one, &m, &t).at(w) - ambient_only).abs().max_channel() < 1e-7);
    assert!((PhongShading::new(&one, &m, &t).at(w) - ambient_only).abs().max_channel() < 1e-7);
    // Two-sided: lit as the flipped front.
    for (name, c) in [
        ("flat", Flat::new(&two, &m, &t).at(w)),
        ("gouraud", Gouraud::new(&two, &m, &t).at(w)),
        ("phong shading", PhongShading::new(&two, &m, &t).at(w)),
    ] {
        assert!((c - expect).abs().max_channel() < 1e-6, "{name}: expected {expect:?}, got {c:?}");
        assert!(c.r > 0.4, "{name}: lit ({c:?})");
    }
}

#[test]
fn back_material_shows_on_the_back_only() {
    let (lights, t, front) = back_lit();
    let back = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::new(0.0, 0.5, 0.0))
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let s = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::NEG_Z)).with_back_material(&back);
    // Back seen: green only, 0.5·0.8.
    let c = PhongShading::new(&s, &front, &t).at(Vec3::splat(1.0 / 3.0));
    assert!((c - Rgb::new(0.0, 0.4, 0.0)).abs().max_channel() < 1e-6, "{c:?}");
    // Seen from the front (eye on +z, light on +z too): the front material.
    let lights_front = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    let f = Lighting::new(Rgb::BLACK, &lights_front, Viewer::Infinite(Vec3::Z)).with_back_material(&back);
    let c = Flat::new(&f, &front, &t).color();
    assert!(c.r > 0.3 && (c.r - c.g).abs() < 1e-6, "front material (grey): {c:?}");
}

#[test]
fn phong_shading_decides_per_sample_and_gouraud_per_vertex() {
    // Vertex normals tilted ±x, a local eye on +x: the sample near the −x-tilted vertex
    // faces away from the eye (back), the one near the +x vertex faces it (front).
    // Light from +x: the front is lit, the back, flipped, is lit from −x: dark.
    let lights = [Light::directional(Vec3::X, Rgb::WHITE)];
    let n = [Vec3::new(0.8, 0.0, 0.6), Vec3::new(-0.8, 0.0, 0.6), Vec3::new(-0.8, 0.0, 0.6)];
    let t = Triangle::new([Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)], n);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::WHITE)
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let eye = Viewer::Infinite(Vec3::new(1.0, 0.0, -0.2));
    let one = Lighting::new(Rgb::BLACK, &lights, eye);
    let two = one.with_two_sided(true);
    let p = PhongShading::new(&two, &m, &t);
    // Near vertex 0 (N·V > 0): front, lit with N·L = 0.8.
    let near0 = p.at(Vec3::new(0.98, 0.01, 0.01));
    assert!(near0.r > 0.7, "{near0:?}");
    // Near vertex 1 (N ≈ (−0.8, 0, 0.6), N·V < 0): flipped to (0.8, 0, −0.6), lit 0.8.
    let near1 = p.at(Vec3::new(0.01, 0.98, 0.01));
    assert!(near1.r > 0.7, "{near1:?}");
    // One-sided, the same sample is unlit (N·L < 0).
    assert_eq!(PhongShading::new(&one, &m, &t).at(Vec3::new(0.01, 0.98, 0.01)), Rgb::BLACK);
    // Gouraud: each vertex decided on its own, then blended: at vertex 1 the flipped colour.
    let g = Gouraud::new(&two, &m, &t);
    assert!((g.colors()[1].r - 0.8).abs() < 1e-6, "{:?}", g.colors());
    assert!((g.colors()[0].r - 0.8).abs() < 1e-6, "{:?}", g.colors());
}
