//! The sRGB curve evaluated in f64: the reference the f32 conversions are tested against,
//! and the naive baseline the benchmarks compare them with.
//!
//! These are the IEC 61966-2-1 formulas computed in f64 and rounded once:
//!
//! - decode: `c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4`
//! - encode: `x ≤ 0.0031308 ? 12.92·x : 1.055·x^(1/2.4) − 0.055`
//!
//! [`encode_u8`] here defines the byte every 8-bit encoder of this crate returns
//! ([`super::encode_u8`], [`super::Srgb8::from_linear`] and the batch encoders are tested
//! to return exactly this byte for every f32 input). They compute in f64: on a target with
//! a single-precision FPU (Cortex-M4F) or none, that is software floating point
//! (`__adddf3`, `__muldf3`, `__divdf3`, `pow`), so use the f32 functions in [`super`] there.

use crate::math;

/// The encode curve in f64, before the final rounding.
fn encode_f64(linear: f32) -> f64 {
    let x = f64::from(linear.clamp(0.0, 1.0));
    if x <= 0.003_130_8 { 12.92 * x } else { 1.055 * math::powf(x, 1.0 / 2.4) - 0.055 }
}

/// The decode curve in f64 for an f64 input (no double rounding of `code / 255`).
fn decode_f64(c: f64) -> f64 {
    if c <= 0.040_45 { c / 12.92 } else { math::powf((c + 0.055) / 1.055, 2.4) }
}

/// Linear light to the nearest 8-bit sRGB code, in f64: `⌊255·encode(x) + ½⌋`.
///
/// Input clamped to [0, 1]; NaN gives 0. A half-code tie rounds up (none occurs for an
/// f32 input: the exhaustive tests find no f32 whose f64 code is within 1e-9 of a tie).
///
/// ```
/// use phong::srgb::reference::encode_u8;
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

/// The encode curve in f64, rounded once to f32: within half an f32 ulp of the curve.
///
/// Input clamped to [0, 1]; NaN gives NaN.
///
/// ```
/// use phong::srgb::reference::encode;
/// assert_eq!(encode(1.0), 1.0);
/// assert!((encode(0.001) - 0.012_92).abs() < 1e-9); // linear segment: 12.92 · 0.001
/// ```
#[must_use]
pub fn encode(linear: f32) -> f32 {
    encode_f64(linear) as f32
}

/// The decode curve in f64, rounded once to f32: within half an f32 ulp of the curve.
///
/// Input clamped to [0, 1]; NaN gives NaN.
///
/// ```
/// use phong::srgb::reference::decode;
/// assert_eq!(decode(1.0), 1.0);
/// assert!((decode(0.5) - 0.214_041_14).abs() < 1e-7);
/// ```
#[must_use]
pub fn decode(encoded: f32) -> f32 {
    decode_f64(f64::from(encoded.clamp(0.0, 1.0))) as f32
}

/// An 8-bit code to linear light in f64, rounded once: `decode(code / 255)`.
///
/// ```
/// use phong::srgb::reference::decode_u8;
/// assert_eq!(decode_u8(255), 1.0);
/// assert_eq!(decode_u8(10), (10.0 / 255.0 / 12.92) as f32); // linear segment
/// ```
#[must_use]
pub fn decode_u8(code: u8) -> f32 {
    decode_f64(f64::from(code) / 255.0) as f32
}
