//! sRGB, for the edges only: decoding 8-bit inputs and encoding the shaded result.
//!
//! Shading is done in linear RGB ([`Rgb`](crate::Rgb)): light adds and scales linearly,
//! sRGB values do not (see [`Rgb`](crate::Rgb)'s module docs). sRGB-encoded bytes get their
//! own type, [`Srgb8`], which has no arithmetic at all, so an encoded colour cannot be fed
//! to a shading formula by accident: decode it first with [`Srgb8::to_linear`], encode the
//! final colour with [`Srgb8::from_linear`] (or a whole framebuffer with [`encode_rgb8`] /
//! [`encode_rgba8`]).
//!
//! The transfer function is the standard piecewise sRGB curve (IEC 61966-2-1):
//!
//! - decode: `c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4`
//! - encode: `x ≤ 0.0031308 ? 12.92·x : 1.055·x^(1/2.4) − 0.055`
//!
//! # Exactness and cost
//! The reference is the curve evaluated in f64 and rounded once ([`reference`](mod@reference)). Everything
//! here computes in f32 only (no f64, so no soft-float on a single-precision FPU):
//!
//! - [`encode_u8`], [`Srgb8::from_linear`], [`encode_rgb8`], [`encode_rgba8`]: **exactly**
//!   the reference's byte (the nearest code) for every f32 input, checked over all
//!   1 065 353 217 f32 values in [0, 1] on every loop (`tests/srgb_exhaustive.rs`).
//!   - One value at a time (`src/srgb/fast.rs`): the float's bit pattern picks one of 1664
//!     buckets of 2¹⁶ consecutive floats (6.5 KB), narrow enough to hold at most one code
//!     boundary; the entry plus the low 16 bits carries into the next code exactly at it.
//!     Integer operations and one load, no estimate and so no error.
//!   - Slices (`src/srgb/x86.rs`, AVX-512 or AVX2 + FMA): an estimate of the code value in
//!     registers (a 16-entry table of the octave's scale; on AVX-512 a quadratic in the
//!     mantissa per sixteenth of the octave from three more 16-entry tables, on AVX2 a
//!     degree-6 polynomial; measured within 1.11e-4 codes over every f32), exact wherever `a + ½` is at
//!     least 2⁻¹² from an integer; the one value in about two thousand that is not goes
//!     through the single-value encoder. Elsewhere the slices run one value at a time.
//! - [`decode_u8`], [`Srgb8::to_linear`]: a 256-entry table of the reference values (1 KB):
//!   within half an f32 ulp of the curve, and all 256 codes round-trip.
//! - [`encode`], [`decode`] (continuous f32 → f32): the formulas in f32 with the crate's
//!   `powf`; within 4 (encode) and 8 (decode) f32 ulps of the reference (measured
//!   exhaustively; see their docs).

mod batch;
mod fast;
pub mod reference;
mod srgb8;
mod tables;
#[cfg(all(target_arch = "x86_64", feature = "simd"))]
mod x86;

pub use batch::{LengthMismatch, encode_rgb8, encode_rgba8};
#[doc(hidden)]
pub use batch::{encode_rgb8_on, encode_rgba8_on};
pub use srgb8::Srgb8;
#[cfg(all(target_arch = "x86_64", feature = "simd", feature = "std"))]
#[doc(hidden)]
pub use x86::estimate as vector_estimate;

use crate::math;

/// The sRGB decode (electro-optical transfer) function: encoded value in [0, 1] to
/// linear light in [0, 1].
///
/// `c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4`, computed in f32: within
/// 8 ulps of the curve rounded once ([`reference::decode`]) over all of [0, 1]
/// (measured exhaustively in `tests/srgb_exhaustive.rs`: 6 ulps at most, near
/// `c = 0.0769`, with std's `powf`; the power 2.4 multiplies the rounding of `c + 0.055`). Inputs outside [0, 1] are
/// clamped; NaN gives NaN.
///
/// ```
/// use phong::srgb::decode;
/// assert_eq!(decode(0.0), 0.0);
/// assert_eq!(decode(1.0), 1.0);
/// assert!((decode(0.5) - 0.214_041_14).abs() < 1e-7); // mid-grey is ~21% of the light
/// ```
#[must_use]
pub fn decode(encoded: f32) -> f32 {
    let c = encoded.clamp(0.0, 1.0);
    // `c ≤ f32(0.04045)` is `c ≤ 0.04045` exactly (the literal rounds down, to 0x3d25aee6),
    // so the branch is the reference's. At c = 1 the base (1 + 0.055)/1.055 rounds to exactly 1.
    if c <= 0.040_45 { c / 12.92 } else { math::powf((c + 0.055) / 1.055, 2.4) }
}

/// The sRGB encode (opto-electronic transfer) function: linear light in [0, 1] to the
/// encoded value in [0, 1].
///
/// `x ≤ 0.0031308 ? 12.92·x : 1.055·x^(1/2.4) − 0.055`, computed in f32: within 4 ulps
/// of the curve rounded once ([`reference::encode`]) over all of [0, 1] (measured
/// exhaustively in `tests/srgb_exhaustive.rs`: 4 ulps at most, just above the knee, where
/// `1.055·y − 0.055` loses a bit to cancellation). Inputs outside [0, 1] are clamped (HDR
/// values saturate to 1); NaN gives NaN. For 8-bit output use [`encode_u8`], which is
/// exact, not `encode` followed by rounding.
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
    let x = linear.clamp(0.0, 1.0);
    // `x < f32(0.0031308)` is `x ≤ 0.0031308` exactly (the literal rounds up to
    // 0x3b4d2e1c), so the branch is the reference's.
    if x < 0.003_130_8 {
        12.92 * x
    } else {
        // 1.055·y − 0.055 written as y + 0.055·(y − 1): exactly 1 at y = 1 (the direct
        // form rounds to 1 − 2⁻²⁴ in f32), and the small correction rounds on its own.
        let y = math::powf(x, 1.0 / 2.4);
        y + 0.055 * (y - 1.0)
    }
}

/// Linear light to the nearest 8-bit sRGB code: `⌊255 · encode(x) + ½⌋`, exactly the byte
/// of the f64 reference ([`reference::encode_u8`]) for every f32 input, computed in f32.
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
#[inline]
#[must_use]
pub fn encode_u8(linear: f32) -> u8 {
    fast::encode_u8(linear)
}

/// An 8-bit sRGB code to linear light: `decode(code / 255)`, from a table of the f64
/// reference values ([`reference::decode_u8`]), so within half an f32 ulp of the curve.
///
/// ```
/// use phong::srgb::decode_u8;
/// assert_eq!(decode_u8(0), 0.0);
/// assert_eq!(decode_u8(255), 1.0);
/// assert!((decode_u8(10) - 10.0 / 255.0 / 12.92).abs() < 1e-9); // linear segment
/// ```
#[must_use]
pub fn decode_u8(code: u8) -> f32 {
    tables::DECODED[usize::from(code)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_pieces_meet_and_endpoints_are_exact() {
        assert_eq!(decode(0.0), 0.0);
        assert_eq!(decode(1.0), 1.0);
        assert_eq!(encode(1.0), 1.0);
        // Linear segment: 12.92 · 0.001 = 0.01292, within two f32 ulps (9.3e-10 each there).
        assert!((encode(0.001) - 0.012_92).abs() < 2e-9);
        // The two pieces nearly meet at the threshold (the standard's constants leave a
        // gap of about 1e-8).
        let below = 0.040_45_f64 / 12.92;
        let above = math::powf((0.040_45_f64 + 0.055) / 1.055, 2.4);
        assert!((below - above).abs() < 1e-7);
    }

    #[test]
    fn the_decode_table_is_the_reference() {
        for k in 0..=255u8 {
            assert_eq!(decode_u8(k).to_bits(), reference::decode_u8(k).to_bits(), "code {k}");
        }
    }

    #[test]
    fn all_256_codes_round_trip() {
        for k in 0..=255u8 {
            assert_eq!(encode_u8(decode_u8(k)), k, "code {k}");
        }
    }
}
