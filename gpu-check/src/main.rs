//! phong's WGSL twin against the crate's f32 `shade`, on a real Vulkan device.
//!
//! ```text
//! cargo run --manifest-path gpu-check/Cargo.toml --release -- [--per-category N]
//!     [--write-docs docs/gpu.md] [--figure docs/img/gpu-vs-cpu-sphere.png]
//! ```
//!
//! Runs `phong::wgsl::MODEL` + `SHADE` in a compute shader through wgpu (Vulkan only) over
//! `7 × N` cases (default N = 16384: 114,688 cases), compares every term with the CPU, and
//! prints the adapter and the table of worst differences. Exits non-zero when no adapter is
//! found, when any term is beyond its tolerance, or when one side is NaN/∞ and the other
//! not. `--write-docs` puts the table into docs/gpu.md between its markers; `--figure`
//! writes the sphere rendered both ways and their difference.

mod cases;
mod compare;
mod gpu;
mod sphere;

use cases::{Category, GpuCase, OUT_FLOATS};
use compare::{Report, TERMS};
use std::process::ExitCode;

const HOST: &str = include_str!("host.wgsl");

/// The full shader: the crate's model, its `shade`, and the host.
pub fn shader() -> String {
    format!("{}\n{}\n{}", phong::wgsl::MODEL, phong::wgsl::SHADE, HOST)
}

fn main() -> ExitCode {
    let mut per_category = 16_384;
    let mut docs = None;
    let mut figure = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--per-category" => per_category = args.next().and_then(|s| s.parse().ok()).expect("--per-category N"),
            "--write-docs" => docs = Some(args.next().expect("--write-docs PATH")),
            "--figure" => figure = Some(args.next().expect("--figure PATH")),
            other => panic!("unknown argument {other}"),
        }
    }

    let gpu = match gpu::Gpu::new() {
        Ok(g) => g,
        Err(e) => {
            eprintln!("\n!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!");
            eprintln!("!!! phong gpu-check: NO GPU ADAPTER — nothing was checked: {e}");
            eprintln!("!!! Install a Vulkan driver (CI: apt-get install mesa-vulkan-drivers");
            eprintln!("!!! libvulkan1 for lavapipe) and run again. This is a failure.");
            eprintln!("!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!!\n");
            return ExitCode::FAILURE;
        }
    };
    let info = &gpu.info;
    let adapter = format!(
        "{} ({:?}, {:?}), driver {} — {}",
        info.name, info.device_type, info.backend, info.driver, info.driver_info
    );
    println!("adapter: {adapter}");

    let (cases, lights) = cases::generate(per_category, 17);
    let gpu_cases: Vec<GpuCase> = cases.iter().map(|c| c.gpu()).collect();
    let gpu_lights: Vec<phong::GpuLight> = lights.iter().map(|&l| l.into()).collect();
    let out = gpu.run(
        &shader(),
        bytemuck::cast_slice(&gpu_cases),
        gpu_cases.len(),
        bytemuck::cast_slice(&gpu_lights),
        OUT_FLOATS * 4,
    );
    let out: &[f32] = bytemuck::cast_slice(&out);

    let mut report = Report::default();
    for (i, case) in cases.iter().enumerate() {
        let cpu = case.cpu(&lights);
        report.compare(i, case, &lights, &cpu, &out[i * OUT_FLOATS..(i + 1) * OUT_FLOATS]);
    }
    let mut figure_line = String::new();
    if let Some(path) = figure {
        match sphere::render(&gpu, &path) {
            Ok((max, ulps)) => {
                figure_line = format!(
                    "\nThe figure: largest difference {max} sRGB 8-bit code(s), {ulps} ulp(s) in linear RGB.\n"
                );
                println!("figure: {path} (GPU | CPU | difference ×32)");
            }
            Err(e) => {
                eprintln!("figure: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    let table = markdown(&report, &adapter, cases.len()) + &figure_line;
    println!("{table}");
    if std::env::var_os("GPU_CHECK_WORST").is_some() {
        for ((c, t), w) in &report.worst {
            if w.ratio > 0.5 {
                let i = w.worst_case;
                let cpu = cases[i].cpu(&lights);
                println!(
                    "worst {c:?} {t}: ratio {:.3}, case {i}: {:?}\n  cpu {cpu:?}\n  gpu {:?}\n  lights {:?}",
                    w.ratio,
                    cases[i],
                    &out[i * OUT_FLOATS..(i + 1) * OUT_FLOATS],
                    &lights[cases[i].first..cases[i].first + cases[i].count]
                );
            }
        }
    }
    for f in &report.failures {
        eprintln!("FAIL {f}");
    }

    if let Some(path) = docs {
        write_docs(&path, &table).expect("write the docs table");
        println!("wrote the table into {path}");
    }

    let failures = report.failure_count();
    if failures > 0 || report.finiteness_mismatches > 0 {
        eprintln!(
            "gpu-check FAILED: {failures} term(s) beyond tolerance, {} NaN/∞ on one side only",
            report.finiteness_mismatches
        );
        return ExitCode::FAILURE;
    }
    println!("gpu-check passed: {} cases, every term within tolerance, 0 NaN/∞ on one side only", cases.len());
    ExitCode::SUCCESS
}

/// The tables of docs/gpu.md.
fn markdown(r: &Report, adapter: &str, total: usize) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "Adapter: {adapter}. {total} cases.\n");
    let header = |s: &mut String, first: &str| {
        let _ = writeln!(s, "| {first} | {} |", TERMS.join(" | "));
        let _ = writeln!(s, "|---|{}", "---:|".repeat(TERMS.len()));
    };
    let _ = writeln!(s, "Worst difference in ulps (subnormals flushed; ±0 equal):\n");
    header(&mut s, "category (cases)");
    for c in Category::ALL {
        let row: Vec<String> =
            TERMS.iter().map(|t| r.worst.get(&(c, *t)).map_or("–".into(), |w| w.ulps.to_string())).collect();
        let _ = writeln!(s, "| {} ({}) | {} |", c.label(), r.cases.get(&c).copied().unwrap_or(0), row.join(" | "));
    }
    let _ = writeln!(s, "\nWorst |GPU − CPU| / tolerance (≤ 1 passes), and decision flips at a threshold:\n");
    header(&mut s, "category");
    for c in Category::ALL {
        let row: Vec<String> = TERMS
            .iter()
            .map(|t| {
                r.worst.get(&(c, *t)).map_or("–".into(), |w| {
                    let mut cell = format!("{:.3}", w.ratio);
                    if w.flips > 0 {
                        let _ = write!(cell, " ({} flip{})", w.flips, if w.flips == 1 { "" } else { "s" });
                    }
                    if w.failures > 0 {
                        let _ = write!(cell, " **{} FAIL**", w.failures);
                    }
                    cell
                })
            })
            .collect();
        let _ = writeln!(s, "| {} | {} |", c.label(), row.join(" | "));
    }
    let count = |term: &str| -> usize {
        Category::ALL.iter().filter_map(|c| r.worst.get(&(*c, term))).map(|w| w.beyond_4_ulp).sum()
    };
    let pow_free: usize =
        Category::ALL.iter().filter_map(|c| r.worst.get(&(*c, "diffuse"))).map(|w| w.beyond_4_ulp_pow_free).sum();
    let _ = writeln!(
        s,
        "\nChannels beyond 4 ulp: ambient {} of {}; diffuse {} of {}, of which {} in the {} cases whose \
         lights have no spot exponent (no `pow` in the diffuse term). NaN/∞ on one side only: {}.",
        count("ambient"),
        3 * total,
        count("diffuse"),
        3 * total,
        pow_free,
        r.pow_free_cases,
        r.finiteness_mismatches
    );
    s
}

/// Replaces the text between `<!-- gpu-check:begin -->` and `<!-- gpu-check:end -->`.
fn write_docs(path: &str, table: &str) -> std::io::Result<()> {
    let (begin, end) = ("<!-- gpu-check:begin -->", "<!-- gpu-check:end -->");
    let text = std::fs::read_to_string(path)?;
    let (Some(a), Some(b)) = (text.find(begin), text.find(end)) else {
        return Err(std::io::Error::other(format!("{path} has no {begin} … {end} markers")));
    };
    let new = format!("{}{begin}\n{table}{}", &text[..a], &text[b..]);
    std::fs::write(path, new)
}
