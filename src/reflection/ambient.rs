//! The ambient term.

use super::super::rgb::Rgb;

/// The ambient term `Ia ⊙ ka`: light that reaches every point from everywhere.
///
/// - `ia`: the scene's ambient light colour (linear RGB, ≥ 0, the same for every object);
/// - `ka`: the material's ambient reflectance per channel, in [0, 1].
///
/// Output: the product per channel, in [0, max(Ia)] for reflectances in [0, 1]. It does
/// not depend on position, normal or viewer, so a sphere lit only this way is a flat
/// disc (the gallery's first figure). NaN in, NaN out; no clamping.
///
/// ```
/// use phong::{reflection::ambient, Rgb};
/// // OpenGL defaults: scene ambient 0.2, material ambient 0.2 → 0.04.
/// let c = ambient(Rgb::splat(0.2), Rgb::splat(0.2));
/// assert_eq!(c, Rgb::splat(0.2 * 0.2));
/// assert_eq!(ambient(Rgb::new(1.0, 0.5, 0.0), Rgb::splat(0.5)), Rgb::new(0.5, 0.25, 0.0));
/// ```
#[inline]
#[must_use]
pub fn ambient(ia: Rgb, ka: Rgb) -> Rgb {
    ia * ka
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        assert_eq!(ambient(Rgb::splat(0.5), Rgb::new(1.0, 0.5, 0.25)), Rgb::new(0.5, 0.25, 0.125));
        assert_eq!(ambient(Rgb::WHITE, Rgb::BLACK), Rgb::BLACK);
        assert_eq!(ambient(Rgb::splat(4.0), Rgb::splat(0.25)), Rgb::WHITE); // HDR light
    }
}
