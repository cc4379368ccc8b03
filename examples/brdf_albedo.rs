//! Directional albedo `a(V) = ∫ f_r(L, V)·(N·L) dω_L` against the shininess n, for every
//! normalised lobe of `phong::brdf`, at normal incidence and at θ_V = 60°: the chart of
//! `docs/brdf.md`.
//!
//! ```text
//! cargo run --release --example brdf_albedo [OUT_DIR]     # default: docs/img
//! ```
//!
//! Writes `OUT_DIR/brdf_albedo.csv` and `OUT_DIR/brdf_albedo.svg` and prints the maximum
//! albedo of each lobe over the sweep. The albedo is integrated on the f64 twin
//! (`phong::f64::brdf`) by a deterministic rule: 4-point Gauss–Legendre panels in θ
//! (clustered at the horizon) × the midpoint rule in φ, with about 10 nodes across the
//! lobe; its error against the closed forms at V = N is printed too.

// plotters' text layout (ab_glyph, enabled for the gallery's labels) needs a registered
// font for the SVG captions: the examples share the gallery's font loader.
#[allow(dead_code, reason = "only the font registration is used here")]
#[path = "common/text.rs"]
mod text;

use glam::DVec3;
use phong::f64::brdf::{self, BlinnPhongNorm};
use plotters::prelude::*;
use std::fmt::Write as _;

/// The quadrature rule is the test suite's own (`tests/brdf_common`), so the chart and the
/// tests integrate the same way.
#[path = "../tests/brdf_common/mod.rs"]
mod brdf_common;

/// `∫ g(L) dω` over the upper hemisphere of +Z (see the module docs for the rule).
fn hemisphere(n: f64, g: impl Fn(DVec3) -> f64) -> f64 {
    brdf_common::hemisphere_integral(brdf_common::resolution(n), g)
}

/// The five lobes, per unit reflectance.
const LOBES: [&str; 5] =
    ["Lambert", "modified Phong", "Blinn-Phong exact", "Blinn-Phong (n+8)/(8π)", "Blinn-Phong (n+2)/(8π)"];

fn lobe(i: usize, l: DVec3, v: DVec3, n: f64) -> f64 {
    let z = DVec3::Z;
    match i {
        0 => brdf::lambert(z, l, v),
        1 => brdf::modified_phong(z, l, v, n),
        2 => brdf::blinn_phong(z, l, v, n, BlinnPhongNorm::Exact),
        3 => brdf::blinn_phong(z, l, v, n, BlinnPhongNorm::Approximate),
        _ => brdf::blinn_phong(z, l, v, n, BlinnPhongNorm::Microfacet),
    }
}

/// The albedo at V = N in closed form (docs/brdf.md): the bare Blinn lobe integrates to
/// `8π(2^(−n/2) + n)/((n+2)(n+4))`.
fn closed_form_at_normal(i: usize, n: f64) -> f64 {
    let bare = (2f64.powf(-n / 2.0) + n) / ((n + 2.0) * (n + 4.0));
    match i {
        0..=2 => 1.0,
        3 => (n + 8.0) * bare,
        _ => (n + 2.0) * bare,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    text::available();
    let out = std::env::args().nth(1).unwrap_or_else(|| "docs/img".to_owned());
    std::fs::create_dir_all(&out)?;
    // n from 0 and then 0.1 … 1000, 12 points per decade.
    let ns: Vec<f64> = std::iter::once(0.0).chain((0..=48).map(|k| 10f64.powf(-1.0 + k as f64 / 12.0))).collect();
    let views = [0.0_f64, 60.0];
    let mut csv =
        String::from("n,view_deg,lambert,modified_phong,blinn_phong_exact,blinn_phong_approx,blinn_phong_microfacet\n");
    // albedo[view][lobe] = [(n, a)]
    let mut albedo = vec![vec![Vec::new(); LOBES.len()]; views.len()];
    let mut worst_closed: f64 = 0.0;
    for (vi, deg) in views.iter().enumerate() {
        let v = DVec3::new(deg.to_radians().sin(), 0.0, deg.to_radians().cos());
        for &n in &ns {
            write!(csv, "{n},{deg}")?;
            for (li, series) in albedo[vi].iter_mut().enumerate() {
                let a = hemisphere(n, |l| lobe(li, l, v, n) * l.z);
                if *deg == 0.0 {
                    worst_closed = worst_closed.max((a - closed_form_at_normal(li, n)).abs());
                }
                series.push((n, a));
                write!(csv, ",{a:.9}")?;
            }
            csv.push('\n');
        }
    }
    std::fs::write(format!("{out}/brdf_albedo.csv"), &csv)?;

    println!("directional albedo over n ∈ {{0}} ∪ [0.1, 1000] (49 log-spaced values), θ_V ∈ {{0°, 60°}}:");
    println!("{:<26} {:>12} {:>8} {:>8}", "lobe", "max albedo", "at n", "θ_V");
    for (li, name) in LOBES.iter().enumerate() {
        let (mut best, mut at) = (f64::MIN, (0.0, 0.0));
        for (vi, deg) in views.iter().enumerate() {
            for &(n, a) in &albedo[vi][li] {
                if a > best {
                    (best, at) = (a, (n, *deg));
                }
            }
        }
        println!("{name:<26} {best:>12.9} {:>8.3} {:>7}°", at.0, at.1);
    }
    println!("quadrature vs closed form at V = N: max |error| = {worst_closed:.1e}");

    // The chart: one panel per view direction, log n on x (n = 0 is the first CSV row, not
    // drawn), albedo on y. At V = N, Lambert, modified Phong and exact Blinn-Phong are all
    // exactly 1 (and Lambert is 1 at every view): coincident curves are drawn widest first
    // and thinner on top, so each stays visible as a stripe of its own colour.
    let svg = format!("{out}/brdf_albedo.svg");
    let root = SVGBackend::new(&svg, (1100, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled("Directional albedo of the normalised lobes (per unit reflectance)", ("sans-serif", 20))?;
    let (body, key) = root.split_vertically(515);
    let colors = [
        RGBColor(150, 150, 150),
        RGBColor(214, 39, 40),
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
    ];
    // Widths: Lambert widest, then modified Phong, then exact Blinn-Phong (the three that
    // coincide at 1), the two approximate normalisations thin and dashed.
    let widths = [9, 5, 2, 2, 2];
    let (ticks, light) = (vec![0.1, 1.0, 10.0, 100.0, 1000.0], vec![0.2, 0.5, 2.0, 5.0, 20.0, 50.0, 200.0, 500.0]);
    for (vi, (area, deg)) in body.split_evenly((1, 2)).iter().zip(views).enumerate() {
        let mut chart = ChartBuilder::on(area)
            .caption(
                if deg == 0.0 {
                    "view along the normal, V = N".to_owned()
                } else {
                    format!("grazing view, θ_V = {deg}°")
                },
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(52)
            .build_cartesian_2d(
                (0.1f64..1000f64).log_scale().with_key_points(ticks.clone()).with_light_points(light.clone()),
                0.0f64..1.2f64,
            )?;
        chart
            .configure_mesh()
            .x_desc("shininess n")
            .y_desc("albedo ∫ f_r cos θ dω")
            .x_label_formatter(&|x| format!("{x}"))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .light_line_style(BLACK.mix(0.06))
            .bold_line_style(BLACK.mix(0.18))
            .draw()?;
        for li in 0..LOBES.len() {
            let c = colors[li];
            let pts: Vec<(f64, f64)> = albedo[vi][li].iter().copied().filter(|p| p.0 > 0.0).collect();
            if li >= 3 {
                chart.draw_series(DashedLineSeries::new(pts, 8, 4, c.stroke_width(widths[li])))?;
            } else {
                chart.draw_series(LineSeries::new(pts, c.stroke_width(widths[li])))?;
            }
        }
        if deg == 0.0 {
            chart.draw_series(std::iter::once(Text::new(
                "Lambert, modified Phong and exact Blinn-Phong: all exactly 1",
                (0.13, 1.13),
                ("sans-serif", 12).into_font().color(&BLACK.mix(0.75)),
            )))?;
        }
    }
    // One key for both panels, in a row under them.
    let font = ("sans-serif", 14).into_font();
    let mut x = 70;
    for (li, name) in LOBES.iter().enumerate() {
        let c = colors[li];
        let y = 22;
        if li >= 3 {
            for k in 0..3 {
                key.draw(&PathElement::new(vec![(x + 12 * k, y), (x + 12 * k + 8, y)], c.stroke_width(2)))?;
            }
        } else {
            key.draw(&PathElement::new(vec![(x, y), (x + 32, y)], c.stroke_width(widths[li].min(6))))?;
        }
        key.draw(&Text::new(name.to_string(), (x + 40, y - 8), font.clone()))?;
        let (text_w, _) = key.estimate_text_size(name, &TextStyle::from(font.clone()))?;
        x += 40 + text_w as i32 + 40;
    }
    root.present()?;
    println!("wrote {out}/brdf_albedo.csv and {svg}");
    Ok(())
}
