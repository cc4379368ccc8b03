//! Labels: DejaVu Sans, shipped with the examples (`examples/fonts/DejaVuSans.ttf`, free
//! licence in `examples/fonts/LICENSE-DejaVu.txt`) and compiled in, registered with
//! `plotters`' `ab_glyph` backend and drawn onto sRGB bytes. Labels never depend on the
//! fonts of the machine that runs the examples.

use plotters::prelude::*;
use std::sync::OnceLock;

/// The font, compiled into the example (about 740 KiB).
static DEJAVU_SANS: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// The family name the font is registered under (SVG files name it as their font-family,
/// so a viewer without DejaVu Sans still shows the labels in its own sans-serif).
pub const FAMILY: &str = "sans-serif";

/// Registers the shipped font once; `true` when labels can be drawn (always, unless the
/// font file in the repository is damaged, which the examples then report and stop on).
pub fn available() -> bool {
    static LOADED: OnceLock<bool> = OnceLock::new();
    *LOADED.get_or_init(|| {
        let registered = plotters::style::register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok();
        assert!(registered, "examples/fonts/DejaVuSans.ttf is not a readable TrueType font");
        true
    })
}

/// Draws `label` at pixel `(x, y)` (top-left of the text) onto a `width × height` sRGB
/// RGB8 buffer, `size` pixels high, in `color`.
pub fn draw(rgb8: &mut [u8], width: u32, height: u32, label: &str, (x, y): (i32, i32), size: u32, color: RGBColor) {
    if !available() {
        return;
    }
    let root = BitMapBackend::with_buffer(rgb8, (width, height)).into_drawing_area();
    let style = TextStyle::from((FAMILY, size).into_font()).color(&color);
    root.draw_text(label, &style, (x, y)).expect("draw label");
    root.present().expect("present label");
}

/// The width in pixels of `label` drawn `size` pixels high (0 if it cannot be measured).
pub fn width(label: &str, size: u32) -> u32 {
    if !available() {
        return 0;
    }
    (FAMILY, size).into_font().box_size(label).map_or(0, |(w, _)| w)
}

/// `label` at the largest of `sizes` (tried in order) at which it fits in `max_width`
/// pixels, shortened with "…" at the smallest size if it fits at none.
pub fn fit(label: &str, max_width: u32, sizes: &[u32]) -> (String, u32) {
    for &size in sizes {
        if width(label, size) <= max_width {
            return (label.to_owned(), size);
        }
    }
    let size = sizes.last().copied().unwrap_or(12);
    let mut chars: Vec<char> = label.chars().collect();
    while !chars.is_empty() {
        chars.pop();
        let short: String = chars.iter().collect::<String>() + "…";
        if width(&short, size) <= max_width {
            return (short, size);
        }
    }
    (String::new(), size)
}
