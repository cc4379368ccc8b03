//! Figure 8: polar plots of the specular lobes in the plane of incidence, drawn with
//! `plotters`, values from `phong::reflection`.
//!
//! N is up, the light comes in at 45° from the left, and the viewer sweeps the upper half
//! plane: for each view angle θ (from N, positive toward the mirror side), the curve is
//! at distance `lobe(θ)` from the origin in direction θ. Phong peaks on the mirror
//! direction R; Blinn-Phong at the same n is much wider; at 4n it nearly matches Phong
//! near the peak.

use super::figure::Figure;
use crate::common::text;
use glam::Vec3;
use phong::reflection::{blinn_phong, phong};
use plotters::prelude::*;

pub const WIDTH: u32 = 1000;
pub const HEIGHT: u32 = 680;

/// `(x, y)` points of `r(θ)·(sin θ, cos θ)` for θ from −90° to 90°.
fn polar(lobe: impl Fn(Vec3) -> f32) -> Vec<(f32, f32)> {
    (0..=720)
        .map(|i| {
            let theta = (-90.0 + i as f32 * 0.25).to_radians();
            let v = Vec3::new(theta.sin(), 0.0, theta.cos());
            let r = lobe(v);
            (r * theta.sin(), r * theta.cos())
        })
        .collect()
}

/// Axis extents `(x_half, y_top)` for a `plot_w × plot_h` pixel area with the same scale
/// on both axes, showing at least `−x_min…x_min` across and `0…y_min` up.
fn equal_axes(plot_w: f32, plot_h: f32, x_min: f32, y_min: f32) -> (f32, f32) {
    let y_for_x = 2.0 * x_min * plot_h / plot_w;
    if y_for_x >= y_min { (x_min, y_for_x) } else { (y_min * plot_w / plot_h / 2.0, y_min) }
}

pub fn lobes() -> Figure {
    let mut rgb8 = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
    let labels = text::available();
    {
        let root = BitMapBackend::with_buffer(&mut rgb8, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).expect("fill");
        let plots = if labels {
            let title = "Specular lobes in the plane of incidence: N up, light at 45 deg from the left; \
                         distance from the origin = lobe value toward that view direction";
            root.titled(title, (text::FAMILY, 15)).expect("title")
        } else {
            root.clone()
        };
        let n_axis = Vec3::Z;
        let incidence = 45f32.to_radians();
        let l = Vec3::new(-incidence.sin(), 0.0, incidence.cos());
        let blue = RGBColor(30, 90, 200);
        let red = RGBColor(210, 50, 40);
        // One key for the four plots, in a strip under the title (a key inside a plot would
        // cover the wide n = 1 lobes).
        let (strip, plots) = if labels { plots.split_vertically(30) } else { (plots.clone(), plots.clone()) };
        if labels {
            let orange = RGBColor(230, 160, 0);
            let font = (text::FAMILY, 15).into_font();
            let mut x = 24;
            for (name, color, dashed) in [
                ("L (toward the light)", orange, false),
                ("Phong (R·V)^n", blue, false),
                ("Blinn-Phong (N·H)^n", red, false),
                ("Blinn-Phong (N·H)^(4n)", red, true),
                ("R (mirror direction)", RGBColor(140, 140, 140), true),
            ] {
                let y = 15;
                if dashed {
                    for k in 0..3 {
                        strip
                            .draw(&PathElement::new(vec![(x + 10 * k, y), (x + 10 * k + 6, y)], color.stroke_width(2)))
                            .expect("key");
                    }
                } else {
                    strip.draw(&PathElement::new(vec![(x, y), (x + 26, y)], color.stroke_width(2))).expect("key");
                }
                strip.draw(&Text::new(name, (x + 34, y - 8), font.clone())).expect("key");
                let (text_w, _) = strip.estimate_text_size(name, &TextStyle::from(font.clone())).expect("text size");
                x += 34 + text_w as i32 + 28;
            }
        }
        for (area, n) in plots.split_evenly((2, 2)).iter().zip([1.0f32, 10.0, 50.0, 200.0]) {
            // Equal axes: one unit is as many pixels up as across, so the lobes keep their
            // true shape. The caption is drawn first (`titled`), so the plotting area is
            // exactly the area less the margins and label strips, and the y range is chosen
            // from its aspect ratio (at least −1.05…1.05 across and 0…1.12 up).
            let area = if labels {
                area.titled(&format!("n = {n} (dashed red: 4n = {})", 4.0 * n), (text::FAMILY, 20)).expect("caption")
            } else {
                area.clone()
            };
            let (margin, y_strip, x_strip) = (12, if labels { 34 } else { 0 }, if labels { 22 } else { 0 });
            let (w, h) = area.dim_in_pixel();
            let (plot_w, plot_h) = ((w - 2 * margin - y_strip) as f32, (h - 2 * margin - x_strip) as f32);
            let (x_half, y_top) = equal_axes(plot_w, plot_h, 1.05, 1.12);
            let mut builder = ChartBuilder::on(&area);
            builder.margin(margin).x_label_area_size(x_strip).y_label_area_size(y_strip);
            let mut chart = builder.build_cartesian_2d(-x_half..x_half, 0f32..y_top).expect("chart");
            let (pw, ph) = chart.plotting_area().dim_in_pixel();
            let (ux, uy) = (pw as f32 / (2.0 * x_half), ph as f32 / y_top);
            assert!((ux / uy - 1.0).abs() < 0.01, "lobe plot axes differ: {ux} px/unit across, {uy} up");
            if labels {
                chart.configure_mesh().x_labels(5).y_labels(4).light_line_style(WHITE.mix(0.0)).draw().expect("mesh");
            }
            // The surface, the normal, the light and its mirror direction.
            let grey = BLACK.mix(0.45);
            chart.draw_series(LineSeries::new([(-x_half, 0.0), (x_half, 0.0)], grey.stroke_width(2))).expect("surface");
            chart.draw_series(LineSeries::new([(0.0, 0.0), (0.0, 1.0)], grey)).expect("N");
            let r = (-l).reflect(n_axis);
            chart
                .draw_series(LineSeries::new(
                    [(0.0, 0.0), (0.6 * l.x, 0.6 * l.z)],
                    RGBColor(230, 160, 0).stroke_width(2),
                ))
                .expect("L");
            chart.draw_series(DashedLineSeries::new([(0.0, 0.0), (r.x, r.z)], 4, 4, grey.into())).expect("R");
            chart.draw_series(LineSeries::new(polar(|v| phong(n_axis, l, v, n)), blue.stroke_width(2))).expect("phong");
            chart
                .draw_series(LineSeries::new(polar(|v| blinn_phong(n_axis, l, v, n)), red.stroke_width(2)))
                .expect("blinn");
            chart
                .draw_series(DashedLineSeries::new(
                    polar(|v| blinn_phong(n_axis, l, v, 4.0 * n)),
                    6,
                    4,
                    red.stroke_width(2),
                ))
                .expect("blinn 4n");
        }
        root.present().expect("present");
    }
    Figure { file: "08-lobes.png", title: "8  specular lobes, light at 45 deg", width: WIDTH, height: HEIGHT, rgb8 }
}
