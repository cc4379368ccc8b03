//! sRGB, for the edges only: decoding 8-bit inputs and encoding the shaded result.
//!
//! Shading is done in linear RGB ([`Rgb`]): light adds and scales linearly, sRGB values
//! do not (see [`Rgb`]'s module docs). sRGB-encoded bytes get their own type, [`Srgb8`],
//! which has no arithmetic at all, so an encoded colour cannot be fed to a shading
//! formula by accident: decode it first with [`Srgb8::to_linear`], encode the final colour
//! with [`Srgb8::from_linear`].
//!
//! The transfer function is the standard piecewise sRGB curve (IEC 61966-2-1):
//!
//! - decode: `c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4`
//! - encode: `x ≤ 0.0031308 ? 12.92·x : 1.055·x^(1/2.4) − 0.055`
//!
//! Both are evaluated in f64 and rounded once, so [`decode`] is within half an f32 ulp of
//! the true curve, [`encode_u8`] returns the nearest code, and all 256 codes round-trip
//! (`encode_u8(decode_u8(k)) == k`, tested). These conversions are for the edges, not
//! for a hot inner loop.

use crate::Rgb;
use crate::math;

/// The sRGB decode (electro-optical transfer) function: encoded value in [0, 1] to
/// linear light in [0, 1].
///
/// `c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4`, computed in f64. Inputs outside
/// [0, 1] are clamped; NaN gives NaN.
///
/// ```
/// use phong::srgb::decode;
/// assert_eq!(decode(0.0), 0.0);
/// assert_eq!(decode(1.0), 1.0);
/// assert!((decode(0.5) - 0.214_041_14).abs() < 1e-7); // mid-grey is ~21% of the light
/// ```
#[must_use]
pub fn decode(encoded: f32) -> f32 {
    let c = f64::from(encoded.clamp(0.0, 1.0));
    let linear = if c <= 0.040_45 { c / 12.92 } else { math::powf((c + 0.055) / 1.055, 2.4) };
    linear as f32
}

/// The sRGB encode (opto-electronic transfer) function: linear light in [0, 1] to the
/// encoded value in [0, 1].
///
/// `x ≤ 0.0031308 ? 12.92·x : 1.055·x^(1/2.4) − 0.055`, computed in f64. Inputs outside
/// [0, 1] are clamped (HDR values saturate to 1); NaN gives NaN.
///
/// ```
/// use phong::srgb::encode;
/// assert_eq!(encode(0.0), 0.0);
/// assert_eq!(encode(1.0), 1.0);
/// assert!((encode(0.214_041_14) - 0.5).abs() < 1e-6);
/// assert_eq!(encode(4.0), 1.0); // clamped
/// ```
#[must_use]
pub fn encode(linear: f32) -> f32 {
    encode_f64(linear) as f32
}

/// `encode` in f64, before the final rounding.
fn encode_f64(linear: f32) -> f64 {
    let x = f64::from(linear.clamp(0.0, 1.0));
    if x <= 0.003_130_8 { 12.92 * x } else { 1.055 * math::powf(x, 1.0 / 2.4) - 0.055 }
}

/// Linear light to the nearest 8-bit sRGB code: `round(255 · encode(x))`.
///
/// Input clamped to [0, 1]; NaN gives 0.
///
/// ```
/// use phong::srgb::encode_u8;
/// assert_eq!(encode_u8(0.0), 0);
/// assert_eq!(encode_u8(1.0), 255);
/// assert_eq!(encode_u8(0.214_041_14), 128); // 0.5 encoded is 127.5 → rounds up
/// assert_eq!(encode_u8(f32::NAN), 0);
/// ```
#[must_use]
pub fn encode_u8(linear: f32) -> u8 {
    // `as u8` saturates and maps NaN to 0; the value is in [0.5, 255.5] here.
    (encode_f64(linear) * 255.0 + 0.5) as u8
}

/// An 8-bit sRGB code to linear light: `decode(code / 255)`.
///
/// ```
/// use phong::srgb::decode_u8;
/// assert_eq!(decode_u8(0), 0.0);
/// assert_eq!(decode_u8(255), 1.0);
/// assert!((decode_u8(10) - 10.0 / 255.0 / 12.92).abs() < 1e-9); // linear segment
/// ```
#[must_use]
pub fn decode_u8(code: u8) -> f32 {
    decode_exact(f64::from(code) / 255.0)
}

/// `decode` for an f64 input (no double rounding of `code / 255`).
fn decode_exact(c: f64) -> f32 {
    let linear = if c <= 0.040_45 { c / 12.92 } else { math::powf((c + 0.055) / 1.055, 2.4) };
    linear as f32
}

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
    /// nearest code ([`encode_u8`]); NaN channels give 0.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_pieces_meet_and_endpoints_are_exact() {
        assert_eq!(decode(0.0), 0.0);
        assert_eq!(decode(1.0), 1.0);
        assert_eq!(encode(1.0), 1.0);
        // Linear segment: 12.92 · 0.001 = 0.01292.
        assert!((encode(0.001) - 0.012_92).abs() < 1e-9);
        // The two pieces nearly meet at the threshold (the standard's constants leave a
        // gap of about 1e-8).
        let below = 0.040_45_f64 / 12.92;
        let above = math::powf((0.040_45_f64 + 0.055) / 1.055, 2.4);
        assert!((below - above).abs() < 1e-7);
    }

    #[test]
    fn all_256_codes_round_trip() {
        for k in 0..=255u8 {
            assert_eq!(encode_u8(decode_u8(k)), k, "code {k}");
        }
    }
}
