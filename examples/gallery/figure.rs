//! A figure: panels side by side (or in a grid), each with a caption strip above it,
//! composed into one sRGB image.

use crate::common::canvas::{Canvas, write_png};
use crate::common::text;
use phong::Rgb;
use plotters::style::RGBColor;
use std::io;
use std::path::Path;

/// Height of the caption strip above each panel, in pixels.
pub const CAPTION: u32 = 28;
/// The background of panels and strips (linear).
pub const BACKGROUND: Rgb = Rgb::splat(0.012);

/// One captioned picture.
pub struct Panel {
    pub caption: String,
    pub image: Canvas,
}

/// A finished figure: its file name, a title for the contact sheet, and its pixels.
pub struct Figure {
    pub file: &'static str,
    pub title: &'static str,
    pub width: u32,
    pub height: u32,
    /// sRGB-encoded RGB8.
    pub rgb8: Vec<u8>,
}

impl Figure {
    /// Lays `panels` out in rows of `columns`, captions above, and encodes to sRGB.
    pub fn from_panels(file: &'static str, title: &'static str, panels: Vec<Panel>, columns: usize) -> Figure {
        let (pw, ph) = (panels[0].image.width, panels[0].image.height);
        let rows = panels.len().div_ceil(columns) as u32;
        let (width, height) = (pw * columns as u32, (ph + CAPTION) * rows);
        let mut canvas = Canvas::new(width, height, BACKGROUND);
        for (i, p) in panels.iter().enumerate() {
            let (col, row) = ((i % columns) as u32, (i / columns) as u32);
            canvas.blit(&p.image, col * pw, row * (ph + CAPTION) + CAPTION);
        }
        // Encode once, then write the captions onto the sRGB bytes.
        let mut rgb8 = canvas.to_srgb8();
        for (i, p) in panels.iter().enumerate() {
            let (col, row) = ((i % columns) as u32, (i / columns) as u32);
            let at = ((col * pw + 8) as i32, (row * (ph + CAPTION) + 5) as i32);
            text::draw(&mut rgb8, width, height, &p.caption, at, 16, RGBColor(225, 225, 225));
        }
        Figure { file, title, width, height, rgb8 }
    }

    /// Writes `dir/file` and returns its path.
    pub fn write(&self, dir: &Path) -> io::Result<std::path::PathBuf> {
        let path = dir.join(self.file);
        write_png(&path, self.width, self.height, &self.rgb8)?;
        Ok(path)
    }
}
