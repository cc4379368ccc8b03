//! The frame benchmark: a 1280 × 720 frame of a 107 008-triangle procedural scene (20
//! icospheres on a ground plane, six Blinn-Phong and Phong materials, a sun, four point
//! lights, a spot and a local eye; see `examples/common/frame.rs`), rendered two ways from
//! one visibility buffer:
//! (a) per pixel `Lighting::shade` on the interpolated normal, then `Srgb8::from_linear`;
//! (b) `Scheme::cheapest` per triangle where it can pay, one `PreparedScene` per material,
//!     the Phong-shaded runs of many triangles gathered per material (triangle and weights
//!     only), each 1024 samples interpolated in one pass from a `PhongTriangle` table
//!     prepared once with the scene (`PhongTriangle::interpolate_many`), shaded in one batch
//!     call, encoded with the batch encoder and copied to their pixels; flat and Gouraud runs
//!     as spans — single-threaded, and with `rayon` when built with `--features rayon`.
//!
//! Both paths keep their frame buffers from frame to frame, as a renderer keeps its
//! framebuffer, so neither pays for fresh pages each frame.
//!
//! ```text
//! cargo run --release --features rayon --example frame          # docs/img/frame.png + table
//! cargo run --example frame -- --check                          # 320 × 180, error check (CI)
//! cargo run --release --example frame -- --size 640x360 --rounds 3 --out /tmp/f.png
//! ```
//!
//! Prints the best over the rounds of each stage's milliseconds (rounds interleave the
//! paths), the speed-up of (b) over (a), and the error of (b) against (a), which is exact
//! per-pixel Phong shading: the largest difference in 8-bit codes and the share of pixels
//! that differ. `--check` fails (exit 1) if that error exceeds one code.

#![allow(unreachable_pub, reason = "example modules: `pub` marks what a renderer copying them would export")]

#[path = "common/mod.rs"]
mod common;

use common::frame::{self, Stages};
use std::error::Error;
use std::path::PathBuf;
use std::time::Duration;

struct Args {
    width: u32,
    height: u32,
    rounds: usize,
    check: bool,
    out: Option<PathBuf>,
}

fn args() -> Result<Args, Box<dyn Error>> {
    let mut a =
        Args { width: 1280, height: 720, rounds: 5, check: false, out: Some(PathBuf::from("docs/img/frame.png")) };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--check" => {
                (a.width, a.height, a.rounds, a.check, a.out) = (320, 180, 1, true, None);
            }
            "--size" => {
                let s = it.next().ok_or("--size WxH")?;
                let (w, h) = s.split_once('x').ok_or("--size WxH")?;
                (a.width, a.height) = (w.parse()?, h.parse()?);
            }
            "--rounds" => a.rounds = it.next().ok_or("--rounds N")?.parse()?,
            "--out" => a.out = Some(PathBuf::from(it.next().ok_or("--out PATH")?)),
            "--no-png" => a.out = None,
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    Ok(a)
}

/// The best (least disturbed) of the rounds: on a shared machine the other rounds measure
/// the neighbours' load as much as this code.
fn best(v: Vec<Duration>) -> f64 {
    v.into_iter().min().unwrap_or_default().as_secs_f64() * 1e3
}

/// Per-stage best times over the rounds.
fn medians(rounds: &[Stages]) -> [f64; 6] {
    let m = |f: fn(&Stages) -> Duration| best(rounds.iter().map(f).collect());
    [m(|s| s.raster), m(|s| s.group), m(|s| s.choose), m(|s| s.shade), m(|s| s.encode), m(|s| s.shading())]
}

fn main() -> Result<(), Box<dyn Error>> {
    let a = args()?;
    let t = std::time::Instant::now();
    let scene = frame::scene();
    let built = t.elapsed();
    println!(
        "scene: {} triangles, {} materials, {} lights, {}×{} pixels, {} rounds",
        scene.mesh.triangles.len(),
        scene.materials.len(),
        scene.lights.len(),
        a.width,
        a.height,
        a.rounds
    );
    println!(
        "scene built in {:.0} ms, including path (b)'s `PhongTriangle` table (once, as a renderer uploads its mesh)",
        built.as_secs_f64() * 1e3
    );
    if cfg!(debug_assertions) {
        println!("(debug build: the timings below mean nothing; use --release to measure)");
    }
    let mut naive_rounds = Vec::new();
    let mut crate_rounds = Vec::new();
    // Each path keeps its frame buffers from round to round, as a renderer does.
    let mut naive = frame::NaiveFrame::default();
    let mut ours = frame::CrateFrame::new(&scene);
    #[cfg(feature = "rayon")]
    let mut par_rounds = Vec::new();
    #[cfg(feature = "rayon")]
    let mut ours_par = frame::CrateFrame::new(&scene);
    let (mut covered, mut runs) = (0, 0);
    for _ in 0..a.rounds.max(1) {
        let t = std::time::Instant::now();
        let vis = frame::raster(&scene, a.width, a.height);
        let raster = t.elapsed();
        covered = vis.triangle.iter().filter(|&&t| t != common::visibility::EMPTY).count();
        runs = frame::runs(&vis);
        let mut s = Stages { raster, ..Stages::default() };
        frame::naive(&scene, &vis, &mut s, &mut naive);
        naive_rounds.push(s);
        let mut s = Stages { raster, ..Stages::default() };
        frame::crate_path(&scene, &vis, &mut s, frame::CHOOSE_FROM, &mut ours);
        crate_rounds.push(s);
        #[cfg(feature = "rayon")]
        {
            let mut s = Stages { raster, ..Stages::default() };
            frame::crate_path_par(&scene, &vis, &mut s, frame::CHOOSE_FROM, &mut ours_par);
            par_rounds.push(s);
        }
    }
    let (schemes, asked) = ours.schemes();
    let (reference, ours) = (&naive.out, &ours.out);
    let pixels = (a.width * a.height) as usize;
    let visible: usize = schemes.iter().sum();
    println!(
        "covered pixels: {covered} ({:.1} %) in {runs} runs of one triangle; visible triangles: {visible} (flat {}, Gouraud {}, Phong {}); \
         Scheme::cheapest asked for the {asked} covering ≥ {} pixels",
        100.0 * covered as f64 / pixels as f64,
        schemes[0],
        schemes[1],
        schemes[2],
        frame::CHOOSE_FROM
    );
    println!("\nms per frame (each stage: best of {} rounds)", a.rounds.max(1));
    println!("| path | raster | group | choose | shade | encode | after raster | total |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    let row = |name: &str, m: [f64; 6]| {
        println!(
            "| {name} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
            m[0],
            m[1],
            m[2],
            m[3],
            m[4],
            m[5],
            m[0] + m[5]
        );
    };
    let na = medians(&naive_rounds);
    let cr = medians(&crate_rounds);
    row("(a) naive: per-pixel `Lighting::shade` + `Srgb8::from_linear`", na);
    row("(b) crate: `Scheme::cheapest` + spans, 1 thread", cr);
    println!(
        "\nspeed-up of (b) over (a): {:.1}× after raster (shading and encoding), {:.1}× with raster; \
         shade stage alone {:.1}×",
        na[5] / cr[5],
        (na[0] + na[5]) / (cr[0] + cr[5]),
        na[3] / (cr[1] + cr[2] + cr[3])
    );
    #[cfg(feature = "rayon")]
    {
        let pr = medians(&par_rounds);
        row(&format!("(b) crate, rayon ({} threads)", rayon::current_num_threads()), pr);
        println!("speed-up of (b, rayon) over (a): {:.1}× after raster", na[5] / pr[5]);
        let (max, share) = frame::compare(reference, &ours_par.out);
        println!("(b, rayon) against (a): max {max} code(s), {share:.3} % of pixels differ");
        if ours_par.out != *ours {
            return Err("the rayon path's bytes differ from the single-threaded path's".into());
        }
    }
    let (max, share) = frame::compare(reference, ours);
    println!(
        "error of (b) against exact per-pixel Phong shading (a): max {max} code(s), {share:.3} % of pixels differ"
    );
    if let Some(path) = &a.out {
        common::canvas::write_png(path, a.width, a.height, ours)?;
        println!("wrote {}", path.display());
    }
    if a.check {
        if max > 1 {
            return Err(format!("frame check: (b) is {max} codes from exact Phong shading (limit 1)").into());
        }
        if scene.mesh.triangles.len() < 100_000 {
            return Err("frame check: scene too small".into());
        }
        // The chooser asked about every visible triangle: every scheme must be chosen
        // somewhere, and stay within one code too.
        let vis = frame::raster(&scene, a.width, a.height);
        let mut all = frame::CrateFrame::new(&scene);
        frame::crate_path(&scene, &vis, &mut Stages::default(), 0, &mut all);
        let (schemes, _) = all.schemes();
        let (max, share) = frame::compare(reference, &all.out);
        println!(
            "Scheme::cheapest for every visible triangle (flat {}, Gouraud {}, Phong {}): max {max} code(s), \
             {share:.3} % of pixels differ",
            schemes[0], schemes[1], schemes[2]
        );
        if max > 1 || schemes.contains(&0) {
            return Err(format!(
                "frame check: {max} codes with every triangle chosen, or a scheme never chosen ({schemes:?})"
            )
            .into());
        }
        println!("frame check passed");
    }
    Ok(())
}
