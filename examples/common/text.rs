//! Labels: a TrueType font from the system, registered with `plotters`' `ab_glyph`
//! backend and drawn onto sRGB bytes. Without a font, labels are skipped and the images
//! are otherwise the same (set `PHONG_GALLERY_FONT` to a `.ttf` file to choose one).

use plotters::prelude::*;
use std::sync::OnceLock;

/// Where the common fonts live on Linux, macOS and Windows.
const CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
    "/Library/Fonts/Arial.ttf",
    "C:\\Windows\\Fonts\\arial.ttf",
];

/// The family name the font is registered under.
pub const FAMILY: &str = "sans-serif";

/// Loads and registers a font once; `true` if labels can be drawn.
pub fn available() -> bool {
    static LOADED: OnceLock<bool> = OnceLock::new();
    *LOADED.get_or_init(|| {
        let env = std::env::var("PHONG_GALLERY_FONT").ok();
        for path in env.iter().map(String::as_str).chain(CANDIDATES.iter().copied()) {
            if let Ok(bytes) = std::fs::read(path) {
                // plotters keeps fonts for the whole run: leak the bytes once.
                if plotters::style::register_font(FAMILY, FontStyle::Normal, Box::leak(bytes.into_boxed_slice()))
                    .is_ok()
                {
                    return true;
                }
            }
        }
        eprintln!("note: no TrueType font found (set PHONG_GALLERY_FONT); images are written without labels");
        false
    })
}

/// Draws `label` at pixel `(x, y)` (top-left of the text) onto a `width × height` sRGB
/// RGB8 buffer, `size` pixels high, in `color`. Does nothing without a font.
pub fn draw(rgb8: &mut [u8], width: u32, height: u32, label: &str, (x, y): (i32, i32), size: u32, color: RGBColor) {
    if !available() {
        return;
    }
    let root = BitMapBackend::with_buffer(rgb8, (width, height)).into_drawing_area();
    let style = TextStyle::from((FAMILY, size).into_font()).color(&color);
    root.draw_text(label, &style, (x, y)).expect("draw label");
    root.present().expect("present label");
}
