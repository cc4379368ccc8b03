//! The contact sheet: every figure, shrunk, labelled with its title, on one PNG.

use super::figure::{BACKGROUND, Figure};
use crate::common::canvas::Canvas;
use crate::common::text;
use plotters::style::RGBColor;

const SCALE: f32 = 0.6;
const MAX_WIDTH: u32 = 1400;
const GAP: u32 = 16;
const LABEL: u32 = 26;

pub fn contact_sheet(figures: &[Figure]) -> Figure {
    // Shrink in linear light, then pack left to right into rows no wider than MAX_WIDTH.
    let thumbs: Vec<Canvas> = figures
        .iter()
        .map(|f| {
            let c = Canvas::from_srgb8(f.width, f.height, &f.rgb8);
            c.shrink_to((f.width as f32 * SCALE).round() as u32, (f.height as f32 * SCALE).round() as u32)
        })
        .collect();
    let mut placed = Vec::new(); // (figure index, x, y)
    let (mut x, mut y, mut row_h, mut width) = (GAP, GAP, 0, 0);
    for (i, t) in thumbs.iter().enumerate() {
        if x > GAP && x + t.width + GAP > MAX_WIDTH {
            (x, y) = (GAP, y + row_h + GAP);
            row_h = 0;
        }
        placed.push((i, x, y));
        x += t.width + GAP;
        width = width.max(x);
        row_h = row_h.max(t.height + LABEL);
    }
    let height = y + row_h + GAP;
    let mut sheet = Canvas::new(width, height, BACKGROUND * 0.5);
    for &(i, x, y) in &placed {
        sheet.blit(&thumbs[i], x, y + LABEL);
    }
    let mut rgb8 = sheet.to_srgb8();
    for &(i, x, y) in &placed {
        text::draw(&mut rgb8, width, height, figures[i].title, (x as i32, y as i32 + 3), 16, RGBColor(240, 240, 240));
    }
    Figure { file: "contact-sheet.png", title: "contact sheet", width, height, rgb8 }
}
