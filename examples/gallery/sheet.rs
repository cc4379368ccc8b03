//! The contact sheet: every figure, shrunk, labelled with its title, on one PNG.
//!
//! Justified rows, as photo galleries lay out pictures of different shapes: figures keep
//! their order and aspect ratio, each row is scaled to one height so that it fills the
//! sheet's width exactly, so the sheet has no empty areas. Of all the ways to cut the
//! sequence into rows, the one whose row heights come closest to `TARGET` is used, never
//! enlarging a figure by more than `MAX_ENLARGE` (enlarged pixels look blocky).

use super::figure::{BACKGROUND, Figure};
use crate::common::canvas::Canvas;
use crate::common::text;
use plotters::style::RGBColor;

/// The sheet's width, in pixels.
const WIDTH: u32 = 1224;
/// The row height the packing aims at, in pixels (thumbnail only, without its label).
const TARGET: f32 = 230.0;
/// The largest enlargement of a figure the packing accepts.
const MAX_ENLARGE: f32 = 1.05;
const GAP: u32 = 16;
const LABEL: u32 = 26;

/// Row height that makes thumbnails of these aspect ratios (w/h) fill the sheet's width.
fn justified_height(aspects: &[f32]) -> f32 {
    let free = (WIDTH - GAP * (aspects.len() as u32 + 1)) as f32;
    free / aspects.iter().sum::<f32>()
}

/// Cuts the figures (`sizes`, in order) into rows: of the 2^(n−1) ways, the one with the
/// least squared distance of its row heights from `TARGET`, enlargements over
/// `MAX_ENLARGE` ruled out (if every way enlarges, the least enlarging wins).
fn rows(sizes: &[(u32, u32)]) -> Vec<std::ops::Range<usize>> {
    let aspects: Vec<f32> = sizes.iter().map(|&(w, h)| w as f32 / h as f32).collect();
    let n = sizes.len();
    let cut = |mask: u32| -> Vec<std::ops::Range<usize>> {
        let mut out = Vec::new();
        let mut start = 0;
        for i in 1..=n {
            if i == n || mask >> (i - 1) & 1 == 1 {
                out.push(start..i);
                start = i;
            }
        }
        out
    };
    let score = |rows: &[std::ops::Range<usize>]| -> (f32, f32) {
        let (mut enlarge, mut distance) = (0.0f32, 0.0f32);
        for r in rows {
            let h = justified_height(&aspects[r.clone()]);
            distance += (h - TARGET).powi(2);
            for i in r.clone() {
                enlarge = enlarge.max(h / sizes[i].1 as f32);
            }
        }
        ((enlarge - MAX_ENLARGE).max(0.0), distance)
    };
    (0..1u32 << n.saturating_sub(1))
        .map(cut)
        .min_by(|a, b| {
            let (sa, sb) = (score(a), score(b));
            sa.0.total_cmp(&sb.0).then(sa.1.total_cmp(&sb.1))
        })
        .unwrap_or_default()
}

pub fn contact_sheet(figures: &[Figure]) -> Figure {
    let sizes: Vec<(u32, u32)> = figures.iter().map(|f| (f.width, f.height)).collect();
    let aspects: Vec<f32> = sizes.iter().map(|&(w, h)| w as f32 / h as f32).collect();
    // (figure index, x, y, width, height) of each thumbnail.
    let mut placed = Vec::new();
    let mut y = GAP;
    for row in rows(&sizes) {
        let h = justified_height(&aspects[row.clone()]).round() as u32;
        let mut x = GAP;
        for i in row.clone() {
            // The last thumbnail takes what rounding left, so every row ends at the margin.
            let w = if i + 1 == row.end { WIDTH - GAP - x } else { (aspects[i] * h as f32).round() as u32 };
            placed.push((i, x, y, w, h));
            x += w + GAP;
        }
        y += LABEL + h + GAP;
    }
    let (width, height) = (WIDTH, y);
    // Shrink in linear light, then blit.
    let mut sheet = Canvas::new(width, height, BACKGROUND * 0.5);
    for &(i, x, y, w, h) in &placed {
        let f = &figures[i];
        let thumb = Canvas::from_srgb8(f.width, f.height, &f.rgb8).shrink_to(w, h);
        sheet.blit(&thumb, x, y + LABEL);
    }
    let mut rgb8 = sheet.to_srgb8();
    for &(i, x, y, w, _) in &placed {
        // A narrow thumbnail gets a smaller (or shortened) title, never one that runs on.
        let (title, size) = text::fit(figures[i].title, w, &[16, 14, 12]);
        text::draw(&mut rgb8, width, height, &title, (x as i32, y as i32 + 3), size, RGBColor(240, 240, 240));
    }
    Figure { file: "contact-sheet.png", title: "contact sheet", width, height, rgb8 }
}
