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
        for (area, n) in plots.split_evenly((2, 2)).iter().zip([1.0f32, 10.0, 50.0, 200.0]) {
            let mut builder = ChartBuilder::on(area);
            builder.margin(12);
            if labels {
                builder.caption(format!("n = {n}"), (text::FAMILY, 22)).x_label_area_size(22).y_label_area_size(34);
            }
            let mut chart = builder.build_cartesian_2d(-1.05f32..1.05, 0f32..1.12).expect("chart");
            if labels {
                chart.configure_mesh().x_labels(5).y_labels(4).light_line_style(WHITE.mix(0.0)).draw().expect("mesh");
            }
            // The surface, the normal, the light and its mirror direction.
            let grey = BLACK.mix(0.45);
            chart.draw_series(LineSeries::new([(-1.05, 0.0), (1.05, 0.0)], grey.stroke_width(2))).expect("surface");
            chart.draw_series(LineSeries::new([(0.0, 0.0), (0.0, 1.0)], grey)).expect("N");
            let r = (-l).reflect(n_axis);
            chart
                .draw_series(LineSeries::new(
                    [(0.0, 0.0), (0.6 * l.x, 0.6 * l.z)],
                    RGBColor(230, 160, 0).stroke_width(2),
                ))
                .expect("L")
                .label("L (light)")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], RGBColor(230, 160, 0).stroke_width(2)));
            chart.draw_series(DashedLineSeries::new([(0.0, 0.0), (r.x, r.z)], 4, 4, grey.into())).expect("R");
            chart
                .draw_series(LineSeries::new(polar(|v| phong(n_axis, l, v, n)), blue.stroke_width(2)))
                .expect("phong")
                .label(format!("Phong (R.V)^{n}"))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], blue.stroke_width(2)));
            chart
                .draw_series(LineSeries::new(polar(|v| blinn_phong(n_axis, l, v, n)), red.stroke_width(2)))
                .expect("blinn")
                .label(format!("Blinn-Phong (N.H)^{n}"))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], red.stroke_width(2)));
            chart
                .draw_series(DashedLineSeries::new(
                    polar(|v| blinn_phong(n_axis, l, v, 4.0 * n)),
                    6,
                    4,
                    red.stroke_width(2),
                ))
                .expect("blinn 4n")
                .label(format!("Blinn-Phong (N.H)^{} (4n)", 4.0 * n))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], red.stroke_width(1)));
            if labels {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperLeft)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK.mix(0.3))
                    .label_font((text::FAMILY, 14))
                    .draw()
                    .expect("legend");
            }
        }
        root.present().expect("present");
    }
    Figure { file: "08-lobes.png", title: "8  specular lobes, light at 45 deg", width: WIDTH, height: HEIGHT, rgb8 }
}
