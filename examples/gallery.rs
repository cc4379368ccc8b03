//! The gallery: the figures of the classic model (docs/model.md), rendered with `phong` by a small software
//! rasteriser (in `examples/common/`), written as PNG files.
//!
//! ```text
//! cargo run --release --example gallery            # into ./gallery/
//! cargo run --release --example gallery -- OUT_DIR
//! ```
//!
//! Figures 1–8 follow the course notes (docs/model.md); figure 9 integrates a sphere under a sky with
//! the `brdf` module's importance samplers (Monte Carlo against the closed form); figure 10
//! shows two-sided lighting on a back-lit open surface.
//!
//! Every pixel is shaded with the crate's public API in linear RGB and encoded to sRGB
//! once, when the PNG is written (`phong::srgb`). It prints one line per file and a
//! summary. Labels are drawn in DejaVu Sans, shipped in `examples/fonts/` (see
//! `common/text.rs`), whatever fonts the machine has.

#![allow(unreachable_pub, reason = "example modules: `pub` marks what a renderer copying them would export")]

#[path = "common/mod.rs"]
mod common;
#[path = "gallery/figure.rs"]
mod figure;
#[path = "gallery/lobes.rs"]
mod lobes;
#[path = "gallery/path_traced.rs"]
mod path_traced;
#[path = "gallery/schemes.rs"]
mod schemes;
#[path = "gallery/sheet.rs"]
mod sheet;
#[path = "gallery/spheres.rs"]
mod spheres;
#[path = "gallery/two_sided.rs"]
mod two_sided;

use std::error::Error;
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args_os().nth(1).map_or_else(|| PathBuf::from("gallery"), PathBuf::from);
    std::fs::create_dir_all(&out)?;
    let start = Instant::now();

    let sphere = spheres::smooth_sphere();
    let mut shade_calls = 0u64;
    let mut figures = vec![
        spheres::ambient(&sphere, &mut shade_calls),
        spheres::lambert(&sphere, &mut shade_calls),
        spheres::three_lights(&sphere, &mut shade_calls),
        spheres::specular(&sphere, &mut shade_calls),
    ];
    let schemes = schemes::figures(&mut shade_calls);
    figures.extend(schemes.flat_gouraud_phong);
    figures.push(spheres::phong_vs_blinn(&sphere, &mut shade_calls));
    figures.extend(schemes.chooser);
    figures.push(lobes::lobes());
    figures.push(path_traced::path_traced(&mut shade_calls));
    figures.push(two_sided::two_sided(&mut shade_calls));
    figures.sort_by_key(|f| f.file);
    let sheet = sheet::contact_sheet(&figures);
    figures.push(sheet);

    for f in &figures {
        let path = f.write(&out)?;
        println!("wrote {} ({}x{})", path.display(), f.width, f.height);
    }
    println!(
        "{} files in {:.2} s; {} per-pixel shade/at calls (sphere: {} triangles, {}x{} supersampling)",
        figures.len(),
        start.elapsed().as_secs_f64(),
        shade_calls,
        sphere.triangles.len(),
        spheres::SUPERSAMPLE,
        spheres::SUPERSAMPLE,
    );
    println!("{}", schemes.summary);
    Ok(())
}
