//! Figures 5 and 7: the shading schemes (flat, Gouraud, Phong shading) and the chooser.
//!
//! TODO(lead): these need `phong::shading` (branch `issue-shading`), not merged yet.

use super::figure::Figure;

/// What this module adds to the gallery.
pub struct SchemeFigures {
    pub flat_gouraud_phong: Option<Figure>,
    pub chooser: Option<Figure>,
    pub summary: String,
}

pub fn figures(_shade_calls: &mut u64) -> SchemeFigures {
    SchemeFigures {
        flat_gouraud_phong: None,
        chooser: None,
        summary: "figures 5 and 7 skipped: phong::shading is not merged yet".into(),
    }
}
