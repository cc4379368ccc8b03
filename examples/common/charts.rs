//! The tradeoff example's two charts (SVG, plotters), drawn from their CSV rows, so they
//! can be redrawn from the committed `docs/img/*.csv` without a timing run
//! (`cargo run --release --example tradeoff -- --redraw`).
//!
//! Reading aids common to both: ticks at 1, 2 and 5 of every decade (light grid lines at
//! every integer multiple), labels written with only the digits they need, tolerance lines
//! in their own colour and dash with their value written on them.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One row of `tradeoff-kernels.csv`: kernel name, exponent n, ns per sample, worst
/// relative error.
pub type KernelPoint = (String, f32, f64, f64);
/// One row of `tradeoff-shading.csv`: scheme, longitude segments, ns per pixel, maximum
/// per-pixel error.
pub type ShadingPoint = (String, usize, f64, f64);

/// Colours that stay apart on white (the Tableau 10 palette, then black).
const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Tick values over `[lo, hi]` on a log axis: (labelled ticks at 1, 2, 5 of each decade,
/// and 3 too when the axis spans under three decades; light ticks at 1…9).
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut bold, mut light) = (Vec::new(), Vec::new());
    let with_3 = (hi / lo).log10() < 3.0;
    for e in (lo.log10().floor() as i32)..=(hi.log10().ceil() as i32) {
        let decade = 10f64.powi(e);
        for m in 1..=9 {
            let v = decade * f64::from(m);
            if v >= lo && v <= hi {
                light.push(v);
                if matches!(m, 1 | 2 | 5) || (with_3 && m == 3) {
                    bold.push(v);
                }
            }
        }
    }
    (bold, light)
}

/// Decade ticks only, for axes spanning many decades: (every decade, every decade).
fn decade_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let d: Vec<f64> = ((lo.log10().ceil() as i32)..=(hi.log10().floor() as i32)).map(|e| 10f64.powi(e)).collect();
    (d.clone(), d)
}

/// A tick value with only the digits it needs: 0.05, 0.2, 1, 20, 500.
pub fn tick_label(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let digits = (-v.log10()).ceil().max(1.0) as usize;
        format!("{v:.digits$}")
    }
}

/// `10^e` as `1e-6` style text, for error axes.
fn decade_label(v: f64) -> String {
    format!("1e{}", v.log10().round() as i32)
}

/// Names in first-seen order.
fn names<T>(points: &[T], name: impl Fn(&T) -> &str) -> Vec<String> {
    let mut seen: Vec<String> = Vec::new();
    for p in points {
        if !seen.iter().any(|s| s == name(p)) {
            seen.push(name(p).to_owned());
        }
    }
    seen
}

/// Draws the marker for exponent number `shape` (0..8) at pixel `(x, y)` of `area`.
fn marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    shape: usize,
    (x, y): (i32, i32),
    color: RGBColor,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (fill, line) = (color.filled(), color.stroke_width(2));
    match shape {
        0 => area.draw(&Circle::new((x, y), 5, fill)),
        1 => area.draw(&Circle::new((x, y), 5, line)),
        2 => area.draw(&TriangleMarker::new((x, y), 7, fill)),
        3 => area.draw(&PathElement::new(vec![(x, y - 7), (x + 6, y + 4), (x - 6, y + 4), (x, y - 7)], line)),
        4 => area.draw(&Rectangle::new([(x - 4, y - 4), (x + 4, y + 4)], fill)),
        5 => area.draw(&Rectangle::new([(x - 4, y - 4), (x + 4, y + 4)], line)),
        6 => area.draw(&Cross::new((x, y), 5, line)),
        _ => {
            area.draw(&PathElement::new(vec![(x - 6, y), (x + 6, y)], line))?;
            area.draw(&PathElement::new(vec![(x, y - 6), (x, y + 6)], line))
        }
    }
}

/// Writes the power kernels' chart: worst relative error against ns per sample, colour per
/// kernel, marker shape per exponent, and the precision tiers' tolerances as lines.
pub fn kernels(
    path: &str,
    title: &str,
    points: &[KernelPoint],
    tolerances: &[(String, f64)],
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1100, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let xmax = points.iter().map(|p| p.2).fold(0.0, f64::max) * 1.4;
    let xmin = points.iter().map(|p| p.2).fold(f64::INFINITY, f64::min) / 1.4;
    let (zero_at, ymax) = (1e-9, 1e5);
    let (xb, xl) = log_ticks(xmin, xmax);
    let (yb, yl) = decade_ticks(zero_at, ymax);
    let (plot, _key) = root.split_horizontally(840);
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (xmin..xmax).log_scale().with_key_points(xb).with_light_points(xl),
            (zero_at..ymax).log_scale().with_key_points(yb).with_light_points(yl),
        )?;
    chart
        .configure_mesh()
        .x_desc("time per value, ns (x^n over 4096 values; median of interleaved rounds)")
        .y_desc("worst relative error of x^n")
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| decade_label(*v))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(BLACK.mix(0.06))
        .bold_line_style(BLACK.mix(0.18))
        .draw()?;
    // Tolerances first, so markers sit on top; each in its own dash, value written on it.
    let dash = [(12, 0), (10, 5), (3, 4), (14, 4)];
    let shades = [RGBColor(60, 60, 60), RGBColor(110, 110, 110), RGBColor(90, 90, 150), RGBColor(150, 90, 90)];
    for (i, (name, t)) in tolerances.iter().enumerate() {
        let style = shades[i % 4].stroke_width(2);
        let (size, gap) = dash[i % 4];
        if gap == 0 {
            chart.draw_series(LineSeries::new([(xmin, *t), (xmax, *t)], style))?;
        } else {
            chart.draw_series(DashedLineSeries::new([(xmin, *t), (xmax, *t)], size, gap, style))?;
        }
        // Written above the line's right end, where no kernel sits at these errors.
        let font = ("sans-serif", 13).into_font().color(&shades[i % 4]).pos(Pos::new(HPos::Right, VPos::Bottom));
        chart.draw_series(std::iter::once(Text::new(
            format!("{name} tolerance {t:.1e}"),
            (xmax / 1.05, *t * 1.08),
            font,
        )))?;
    }
    let kernels = names(points, |p| p.0.as_str());
    let mut exponents: Vec<f32> = points.iter().map(|p| p.1).collect();
    exponents.sort_by(f32::total_cmp);
    exponents.dedup();
    for (ki, name) in kernels.iter().enumerate() {
        let color = COLORS[ki % COLORS.len()];
        for (si, n) in exponents.iter().enumerate() {
            let pts: Vec<(f64, f64)> =
                points.iter().filter(|p| &p.0 == name && p.1 == *n).map(|p| (p.2, p.3.max(zero_at))).collect();
            for p in &pts {
                marker(&root, si, chart.backend_coord(p), color)?;
            }
        }
    }
    chart.draw_series(std::iter::once(Text::new(
        "relative error = |f32 − f64| / max(f64, 2^-14) over x in (0, 1]; an error of 0 is drawn at 1e-9",
        (xmin * 1.04, zero_at * 2.2),
        ("sans-serif", 12).into_font().color(&BLACK.mix(0.7)),
    )))?;
    key_box(&root, 840, "kernel (colour)", &kernels, "exponent n (shape)", &exponents)?;
    root.present()?;
    Ok(())
}

/// The legend column right of the kernels' chart: colours, then shapes.
fn key_box(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    left: i32,
    colours_title: &str,
    kernels: &[String],
    shapes_title: &str,
    exponents: &[f32],
) -> Result<(), Box<dyn std::error::Error>> {
    let font = ("sans-serif", 14).into_font();
    let bold = ("sans-serif", 14).into_font().style(FontStyle::Bold);
    let (x0, mut y) = (left + 14, 60);
    area.draw(&Text::new(colours_title.to_owned(), (x0, y), bold.clone()))?;
    y += 26;
    for (i, k) in kernels.iter().enumerate() {
        area.draw(&Circle::new((x0 + 6, y + 7), 6, COLORS[i % COLORS.len()].filled()))?;
        area.draw(&Text::new(k.clone(), (x0 + 22, y), font.clone()))?;
        y += 24;
    }
    y += 18;
    area.draw(&Text::new(shapes_title.to_owned(), (x0, y), bold))?;
    y += 26;
    for (i, n) in exponents.iter().enumerate() {
        marker(area, i, (x0 + 6, y + 7), BLACK)?;
        area.draw(&Text::new(format!("n = {n}"), (x0 + 22, y), font.clone()))?;
        y += 24;
    }
    Ok(())
}

/// Writes the shading schemes' chart: maximum per-pixel error against ns per pixel, one
/// line per scheme through its five tessellations, and the chooser's tolerance.
pub fn shading(
    path: &str,
    title: &str,
    points: &[ShadingPoint],
    tolerance: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let xmax = points.iter().map(|p| p.2).fold(0.0, f64::max) * 1.4;
    let xmin = points.iter().map(|p| p.2).fold(f64::INFINITY, f64::min) / 1.4;
    let ymax = points.iter().map(|p| p.3).fold(0.0, f64::max) * 3.0;
    let ymin = points.iter().map(|p| p.3).fold(f64::INFINITY, f64::min).max(1e-9) / 3.0;
    let (ymin, ymax) = (10f64.powf(ymin.log10().floor()), 10f64.powf(ymax.log10().ceil()));
    let (xb, xl) = log_ticks(xmin, xmax);
    let (yb, yl) = log_ticks(ymin, ymax);
    let yb: Vec<f64> = yb.into_iter().filter(|v| (v.log10() - v.log10().round()).abs() < 1e-9).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(15)
        .x_label_area_size(48)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (xmin..xmax).log_scale().with_key_points(xb).with_light_points(xl),
            (ymin..ymax).log_scale().with_key_points(yb).with_light_points(yl),
        )?;
    chart
        .configure_mesh()
        .x_desc("time per pixel, ns (prepare + evaluate; best of repeats)")
        .y_desc("largest per-pixel error (linear, worst channel)")
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| decade_label(*v))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(BLACK.mix(0.06))
        .bold_line_style(BLACK.mix(0.18))
        .draw()?;
    let tol_color = RGBColor(90, 90, 90);
    chart
        .draw_series(DashedLineSeries::new([(xmin, tolerance), (xmax, tolerance)], 10, 5, tol_color.stroke_width(2)))?
        .label(format!("chooser's bound: 0.5/255 = {tolerance:.2e}"))
        .legend(move |(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], tol_color.stroke_width(2)));
    let font = ("sans-serif", 13).into_font().color(&tol_color).pos(Pos::new(HPos::Left, VPos::Bottom));
    chart.draw_series(std::iter::once(Text::new(
        format!("chooser's bound 0.5/255 = {tolerance:.2e}"),
        (xmin * 1.05, tolerance * 1.1),
        font,
    )))?;
    let schemes = ["flat", "gouraud", "phong", "chooser"];
    let colors = [COLORS[3], COLORS[2], COLORS[0], COLORS[1]];
    for (i, name) in schemes.iter().enumerate() {
        let color = colors[i];
        let mut pts: Vec<(f64, f64, usize)> =
            points.iter().filter(|p| p.0 == *name).map(|p| (p.2, p.3.max(1e-9), p.1)).collect();
        pts.sort_by_key(|p| p.2);
        // Phong and the chooser share their worst pixels: draw the chooser dashed, on top.
        let width = if *name == "chooser" { 2 } else { 3 };
        let line: Vec<(f64, f64)> = pts.iter().map(|&(x, y, _)| (x, y)).collect();
        if *name == "chooser" {
            chart.draw_series(DashedLineSeries::new(line, 8, 4, color.stroke_width(width)))?
        } else {
            chart.draw_series(LineSeries::new(line, color.stroke_width(width)))?
        }
        .label(match *name {
            "gouraud" => "Gouraud".to_owned(),
            "phong" => "Phong shading".to_owned(),
            other => other.to_owned(),
        })
        .legend(move |(x, y)| PathElement::new([(x - 10, y), (x + 10, y)], color.stroke_width(width)));
        chart.draw_series(pts.iter().map(|&(x, y, _)| Circle::new((x, y), 4, color.filled())))?;
        // Segment counts beside the first and last points only (the line shows the order);
        // Phong shading's to the left, the chooser's to the right, as the two lie close.
        let ends = [pts.first(), pts.last()];
        // The chooser's go under its points, clear of its own horizontal segment.
        let leftmost = pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        chart.draw_series(ends.into_iter().flatten().map(|&(x, y, k)| {
            let (h, v, at) = match *name {
                "phong" => (HPos::Right, VPos::Center, (x / 1.03, y)),
                "chooser" => (HPos::Center, VPos::Top, (x, y / 1.18)),
                _ if x == leftmost => (HPos::Right, VPos::Center, (x / 1.03, y)),
                _ => (HPos::Left, VPos::Center, (x * 1.03, y)),
            };
            let font = ("sans-serif", 12).into_font().color(&color).pos(Pos::new(h, v));
            Text::new(format!("{k} seg."), at, font)
        }))?;
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Reads `tradeoff-kernels.csv` (header
/// `kernel,n,ns_per_sample,worst_relative,...`).
pub fn read_kernels(path: &str) -> std::io::Result<Vec<KernelPoint>> {
    let text = std::fs::read_to_string(path)?;
    let bad = |l: &str| std::io::Error::other(format!("{path}: bad row {l:?}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            match (
                f.first(),
                f.get(1).and_then(|s| s.parse().ok()),
                f.get(2).and_then(|s| s.parse().ok()),
                f.get(3).and_then(|s| s.parse().ok()),
            ) {
                (Some(k), Some(n), Some(ns), Some(rel)) => Ok(((*k).to_owned(), n, ns, rel)),
                _ => Err(bad(l)),
            }
        })
        .collect()
}

/// Reads `tradeoff-shading.csv` (header
/// `scheme,segments,triangles,pixels,ns_per_pixel,mean_error,max_error`).
pub fn read_shading(path: &str) -> std::io::Result<Vec<ShadingPoint>> {
    let text = std::fs::read_to_string(path)?;
    let bad = |l: &str| std::io::Error::other(format!("{path}: bad row {l:?}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            match (
                f.first(),
                f.get(1).and_then(|s| s.parse().ok()),
                f.get(4).and_then(|s| s.parse().ok()),
                f.get(6).and_then(|s| s.parse().ok()),
            ) {
                (Some(s), Some(k), Some(ns), Some(max)) => Ok(((*s).to_owned(), k, ns, max)),
                _ => Err(bad(l)),
            }
        })
        .collect()
}

/// One row of `batch-*-tile.csv` / `batch-*-local.csv`: case, ns per sample, speed-up over
/// the naive Rust loop, speed-up over the C peer (NaN without a C compiler).
pub type BatchPoint = (String, f64, f64, f64);
/// One panel of the batch chart: caption, rows, targets (name, speed-up over the C peer).
pub type BatchPanel = (String, Vec<BatchPoint>, Vec<(String, f64)>);

/// Reads a batch table's CSV (header `case,ns_per_sample,speedup_vs_naive_rust,speedup_vs_c_peer`;
/// case names may hold commas, so the three numbers are read from the right).
pub fn read_batch(path: &str) -> std::io::Result<Vec<BatchPoint>> {
    let text = std::fs::read_to_string(path)?;
    let bad = |l: &str| std::io::Error::other(format!("{path}: bad row {l:?}"));
    text.lines()
        .skip(1)
        .filter(|l| !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.rsplitn(4, ',').collect();
            match (
                f.get(3),
                f.get(2).and_then(|s| s.parse().ok()),
                f.get(1).and_then(|s| s.parse().ok()),
                f.first().and_then(|s| s.parse().ok()),
            ) {
                (Some(c), Some(ns), Some(naive), Some(peer)) => Ok(((*c).to_owned(), ns, naive, peer)),
                _ => Err(bad(l)),
            }
        })
        .collect()
}

/// The colour of a batch case: baselines grey, the run-time loop blue, the forced AVX2 loop
/// orange, the portable loop green, several lights purple, the kernels outside the tiers
/// light blue.
fn batch_color(case: &str) -> RGBColor {
    if !case.starts_with("batch") {
        COLORS[7]
    } else if case.contains("AVX2") {
        COLORS[1]
    } else if case.contains("portable") {
        COLORS[2]
    } else if case.contains("lights") {
        COLORS[4]
    } else if case.starts_with("batch kernel") {
        COLORS[9]
    } else {
        COLORS[0]
    }
}

/// Writes the batch chart: one panel per scene, a horizontal bar per case of its speed-up
/// over the C peer (log axis; 1 is the C peer), labelled with ns per sample and the ratio,
/// and each panel's targets (name, speed-up) as dashed lines named in its caption.
pub fn batch(path: &str, title: &str, panels: &[BatchPanel]) -> Result<(), Box<dyn std::error::Error>> {
    let rows = panels.iter().map(|p| p.1.len()).max().unwrap_or(1).max(1);
    let height = 110 + 26 * rows as u32;
    let root = SVGBackend::new(path, (1400, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 16))?;
    let areas = root.split_evenly((1, panels.len().max(1)));
    for ((caption, points, targets), area) in panels.iter().zip(&areas) {
        let caption = if targets.is_empty() {
            caption.clone()
        } else {
            let t: Vec<String> = targets.iter().map(|(name, x)| format!("{name} {x}×")).collect();
            format!("{caption}; dashed: targets, {}", t.join(", "))
        };
        let ratios: Vec<f64> = points.iter().map(|p| p.3).filter(|r| r.is_finite() && *r > 0.0).collect();
        if ratios.is_empty() {
            continue;
        }
        let xmin = ratios.iter().copied().fold(f64::INFINITY, f64::min).min(0.5) / 1.3;
        let xmax = ratios.iter().copied().fold(0.0, f64::max).max(4.0) * 6.0;
        let (xb, xl) = log_ticks(xmin, xmax);
        let n = points.len();
        let names: Vec<String> = points.iter().map(|p| p.0.trim_start_matches("batch ").to_owned()).collect();
        let mut chart = ChartBuilder::on(area)
            .caption(&caption, ("sans-serif", 14))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(250)
            .build_cartesian_2d(
                (xmin..xmax).log_scale().with_key_points(xb).with_light_points(xl),
                -0.5f64..(n as f64 - 0.5),
            )?;
        chart
            .configure_mesh()
            .x_desc("speed-up over the C peer (median of per-round ratios; 1 = the C peer)")
            .x_label_formatter(&|v| tick_label(*v))
            .y_labels(n)
            .y_label_formatter(&|v| {
                let i = v.round();
                if (v - i).abs() > 1e-6 || i < 0.0 || i as usize >= n {
                    String::new()
                } else {
                    names[n - 1 - i as usize].clone()
                }
            })
            .disable_y_mesh()
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .light_line_style(BLACK.mix(0.06))
            .bold_line_style(BLACK.mix(0.18))
            .draw()?;
        for (i, p) in points.iter().enumerate() {
            if !(p.3.is_finite() && p.3 > 0.0) {
                continue;
            }
            let y = (n - 1 - i) as f64;
            let color = batch_color(&p.0);
            chart.draw_series(std::iter::once(Rectangle::new([(xmin, y - 0.36), (p.3, y + 0.36)], color.filled())))?;
            let font = ("sans-serif", 11).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
            chart.draw_series(std::iter::once(Text::new(
                format!("{:.2}× ({:.2} ns; {:.1}× naive)", p.3, p.1, p.2),
                (p.3 * 1.04, y),
                font,
            )))?;
        }
        let tcol = RGBColor(90, 90, 90);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(1.0, -0.5), (1.0, n as f64 - 0.5)],
            BLACK.stroke_width(1),
        )))?;
        for (_, x) in targets {
            chart.draw_series(DashedLineSeries::new([(*x, -0.5), (*x, n as f64 - 0.5)], 6, 4, tcol.stroke_width(2)))?;
        }
    }
    root.present()?;
    Ok(())
}
