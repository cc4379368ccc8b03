//! A linear-RGB framebuffer and its way out: downsampling in linear light, sRGB encoding
//! with `phong::srgb`, and PNG files written by the `png` crate.

use phong::Rgb;
use phong::srgb::Srgb8;
use std::fs::File;
use std::io::{self, BufWriter};
use std::path::Path;

/// A width × height image of linear-RGB pixels, row-major, top row first.
#[derive(Clone, Debug)]
pub struct Canvas {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
}

impl Canvas {
    /// A canvas filled with one colour.
    pub fn new(width: u32, height: u32, fill: Rgb) -> Canvas {
        Canvas { width, height, pixels: vec![fill; (width * height) as usize] }
    }

    fn index(&self, x: u32, y: u32) -> usize {
        (y * self.width + x) as usize
    }

    pub fn get(&self, x: u32, y: u32) -> Rgb {
        self.pixels[self.index(x, y)]
    }

    pub fn set(&mut self, x: u32, y: u32, c: Rgb) {
        let i = self.index(x, y);
        self.pixels[i] = c;
    }

    /// Averages each `factor × factor` block into one pixel: supersampling antialiasing.
    ///
    /// The average is taken in linear light, where it is the physically right mix of the
    /// samples (averaging sRGB codes would darken edges). HDR values are clamped to
    /// [0, 1] first, as the display would, so one over-bright sample does not bleed.
    pub fn downsample(&self, factor: u32) -> Canvas {
        let (w, h) = (self.width / factor, self.height / factor);
        let mut out = Canvas::new(w, h, Rgb::BLACK);
        let weight = 1.0 / (factor * factor) as f32;
        for y in 0..h {
            for x in 0..w {
                let mut sum = Rgb::BLACK;
                for sy in 0..factor {
                    for sx in 0..factor {
                        sum += self.get(x * factor + sx, y * factor + sy).saturate();
                    }
                }
                out.set(x, y, sum * weight);
            }
        }
        out
    }

    /// Resizes to `width × height` by averaging the source pixels each target pixel
    /// covers (for thumbnails; only shrinks well).
    pub fn shrink_to(&self, width: u32, height: u32) -> Canvas {
        let mut out = Canvas::new(width, height, Rgb::BLACK);
        let (sx, sy) = (self.width as f32 / width as f32, self.height as f32 / height as f32);
        for y in 0..height {
            for x in 0..width {
                let (x0, x1) = ((x as f32 * sx) as u32, (((x + 1) as f32 * sx) as u32).max(1 + (x as f32 * sx) as u32));
                let (y0, y1) = ((y as f32 * sy) as u32, (((y + 1) as f32 * sy) as u32).max(1 + (y as f32 * sy) as u32));
                let mut sum = Rgb::BLACK;
                let mut n = 0.0;
                for yy in y0..y1.min(self.height) {
                    for xx in x0..x1.min(self.width) {
                        sum += self.get(xx, yy).saturate();
                        n += 1.0;
                    }
                }
                out.set(x, y, sum * (1.0 / n));
            }
        }
        out
    }

    /// Copies `src` with its top-left corner at `(x, y)` (clipped to this canvas).
    pub fn blit(&mut self, src: &Canvas, x: u32, y: u32) {
        for sy in 0..src.height.min(self.height.saturating_sub(y)) {
            for sx in 0..src.width.min(self.width.saturating_sub(x)) {
                self.set(x + sx, y + sy, src.get(sx, sy));
            }
        }
    }

    /// The pixels encoded to 8-bit sRGB, `[r, g, b, r, g, b, ...]`: the only place where
    /// linear light becomes display codes.
    pub fn to_srgb8(&self) -> Vec<u8> {
        self.pixels.iter().flat_map(|&c| <[u8; 3]>::from(Srgb8::from_linear(c))).collect()
    }

    /// Decodes 8-bit sRGB bytes back into a linear canvas (for drawing labels on top).
    pub fn from_srgb8(width: u32, height: u32, bytes: &[u8]) -> Canvas {
        let pixels = bytes.chunks_exact(3).map(|p| Srgb8::new(p[0], p[1], p[2]).to_linear()).collect();
        Canvas { width, height, pixels }
    }
}

/// Writes 8-bit sRGB `[r, g, b, ...]` bytes as a PNG tagged sRGB.
pub fn write_png(path: &Path, width: u32, height: u32, rgb8: &[u8]) -> io::Result<()> {
    assert_eq!(rgb8.len(), (width * height * 3) as usize, "{}: buffer is not {width}×{height} RGB", path.display());
    let file = BufWriter::new(File::create(path)?);
    let mut encoder = png::Encoder::new(file, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    // The bytes are sRGB-encoded (phong::srgb): say so, so viewers do not guess.
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let mut writer = encoder.write_header().map_err(io::Error::other)?;
    writer.write_image_data(rgb8).map_err(io::Error::other)?;
    writer.finish().map_err(io::Error::other)
}
