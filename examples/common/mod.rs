//! A small software rasteriser for the examples, written to be copied into a renderer.
//!
//! - [`mesh`]: triangle meshes, a UV sphere and an icosphere, with outward normals;
//! - [`raster`]: a camera and a triangle rasteriser with a depth buffer and
//!   perspective-correct barycentric coordinates, calling you back per pixel;
//! - [`canvas`]: a linear-RGB framebuffer, box-filter downsampling (antialiasing), and
//!   sRGB-encoded PNG output through the `png` crate;
//! - [`visibility`]: the same rasteriser writing a visibility buffer (front triangle and
//!   weights per pixel) for deferred shading;
//! - [`frame`]: the frame benchmark's procedural scene and its two shading paths;
//! - [`text`]: labels drawn with `plotters` in DejaVu Sans, which ships with the examples
//!   (`examples/fonts/`), so they never depend on the machine's fonts.
//!
//! Shading happens in linear RGB, in the callback you pass to [`raster::draw_mesh`], with
//! `phong`'s public API; encoding to sRGB happens once, when a canvas is written.

#![allow(dead_code, reason = "each example uses a different part of these helpers")]

pub mod canvas;
pub mod frame;
pub mod mesh;
pub mod raster;
pub mod text;
pub mod visibility;
