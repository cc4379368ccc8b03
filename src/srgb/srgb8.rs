//! `Srgb8`: an encoded 8-bit colour, kept apart from linear `Rgb`.

use super::{decode_u8, encode_u8};
use crate::Rgb;

/// An 8-bit-per-channel sRGB-encoded colour, as stored in PNG files and framebuffers.
///
/// It has no arithmetic on purpose: sRGB values are not proportional to light, so they
/// must not be added or scaled. Convert to [`Rgb`] to compute, and back to write.
///
/// ```
/// use phong::{srgb::Srgb8, Rgb};
/// let picked = Srgb8::new(255, 128, 0);
/// let linear = picked.to_linear();
/// assert_eq!(linear.r, 1.0);
/// assert!((linear.g - 0.215_860_53).abs() < 1e-7);
/// assert_eq!(Srgb8::from_linear(linear), picked); // round trip
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(C)]
pub struct Srgb8 {
    /// Red, sRGB-encoded code 0–255.
    pub r: u8,
    /// Green, sRGB-encoded code 0–255.
    pub g: u8,
    /// Blue, sRGB-encoded code 0–255.
    pub b: u8,
}

impl Srgb8 {
    /// A colour from its three encoded codes.
    ///
    /// ```
    /// let c = phong::srgb::Srgb8::new(1, 2, 3);
    /// assert_eq!((c.r, c.g, c.b), (1, 2, 3));
    /// ```
    #[must_use]
    pub const fn new(r: u8, g: u8, b: u8) -> Srgb8 {
        Srgb8 { r, g, b }
    }

    /// Encodes a linear colour: each channel clamped to [0, 1] and rounded to the
    /// nearest code ([`encode_u8`]: exactly the f64 reference's byte, computed in f32);
    /// NaN channels give 0.
    ///
    /// ```
    /// use phong::{srgb::Srgb8, Rgb};
    /// assert_eq!(Srgb8::from_linear(Rgb::new(0.0, 1.0, 7.5)), Srgb8::new(0, 255, 255));
    /// ```
    #[must_use]
    pub fn from_linear(c: Rgb) -> Srgb8 {
        Srgb8::new(encode_u8(c.r), encode_u8(c.g), encode_u8(c.b))
    }

    /// Decodes to linear RGB in [0, 1] ([`decode_u8`] per channel).
    ///
    /// ```
    /// use phong::{srgb::Srgb8, Rgb};
    /// assert_eq!(Srgb8::new(0, 255, 0).to_linear(), Rgb::new(0.0, 1.0, 0.0));
    /// ```
    #[must_use]
    pub fn to_linear(self) -> Rgb {
        Rgb::new(decode_u8(self.r), decode_u8(self.g), decode_u8(self.b))
    }
}

impl From<[u8; 3]> for Srgb8 {
    /// `[r, g, b]` codes to a colour.
    fn from([r, g, b]: [u8; 3]) -> Srgb8 {
        Srgb8::new(r, g, b)
    }
}

impl From<Srgb8> for [u8; 3] {
    /// A colour to its `[r, g, b]` codes (e.g. for a PNG row).
    fn from(c: Srgb8) -> [u8; 3] {
        [c.r, c.g, c.b]
    }
}

impl From<Srgb8> for u32 {
    /// A colour to the word `0x00RRGGBB` (red in bits 16–23, as in `#RRGGBB` notation).
    ///
    /// ```
    /// use phong::srgb::Srgb8;
    /// assert_eq!(u32::from(Srgb8::new(0x12, 0x34, 0x56)), 0x0012_3456);
    /// ```
    fn from(c: Srgb8) -> u32 {
        (u32::from(c.r) << 16) | (u32::from(c.g) << 8) | u32::from(c.b)
    }
}

impl From<u32> for Srgb8 {
    /// The colour of the word `0x??RRGGBB`: bits 24–31 are ignored, so an `0xAARRGGBB`
    /// (ARGB32 framebuffer) pixel converts directly, dropping its alpha.
    ///
    /// ```
    /// use phong::srgb::Srgb8;
    /// assert_eq!(Srgb8::from(0xFF12_3456), Srgb8::new(0x12, 0x34, 0x56));
    /// assert_eq!(u32::from(Srgb8::from(0x00AB_CDEF)), 0x00AB_CDEF); // round trip
    /// ```
    fn from(word: u32) -> Srgb8 {
        let [_, r, g, b] = word.to_be_bytes();
        Srgb8::new(r, g, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_keep_channel_order() {
        let c = Srgb8::new(1, 2, 3);
        assert_eq!(<[u8; 3]>::from(c), [1, 2, 3]);
        assert_eq!(Srgb8::from([1, 2, 3]), c);
        assert_eq!(u32::from(c), 0x0001_0203);
        assert_eq!(Srgb8::from(0xFF01_0203), c);
    }

    #[test]
    fn all_256_codes_round_trip() {
        for k in 0..=255u8 {
            let c = Srgb8::new(k, 255 - k, k / 3);
            assert_eq!(Srgb8::from_linear(c.to_linear()), c, "code {k}");
        }
    }
}
