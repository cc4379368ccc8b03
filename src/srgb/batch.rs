//! Batch encoders: planar (SoA) linear RGB to interleaved 8-bit sRGB pixels.

use super::fast;
use crate::batch::Loop;

/// The slices given to a batch encoder do not fit together.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// Which slice is off: `"g"`, `"b"` (against `r`) or `"out"` (against `channels · r.len()`).
    pub slice: &'static str,
    /// The length it should have.
    pub expected: usize,
    /// The length it has.
    pub actual: usize,
}

impl core::fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "sRGB batch: slice `{}` has length {}, expected {}", self.slice, self.actual, self.expected)
    }
}

impl core::error::Error for LengthMismatch {}

/// Checks that `g`, `b` have `r`'s length and `out` has `channels` bytes per pixel.
fn check(r: &[f32], g: &[f32], b: &[f32], out: &[u8], channels: usize) -> Result<(), LengthMismatch> {
    let n = r.len();
    for (slice, actual, expected) in [("g", g.len(), n), ("b", b.len(), n), ("out", out.len(), channels * n)] {
        if actual != expected {
            return Err(LengthMismatch { slice, expected, actual });
        }
    }
    Ok(())
}

/// Encodes planar linear RGB into interleaved 8-bit sRGB, `out = [r₀, g₀, b₀, r₁, …]`.
///
/// Each byte is [`encode_u8`](super::encode_u8) of its channel, exactly (the nearest code
/// of the IEC 61966-2-1 curve; clamped to [0, 1], NaN gives 0). `g` and `b` must have
/// `r.len()` values and `out` `3 · r.len()` bytes; nothing is written otherwise. On x86-64
/// (with the default `simd` feature) the pixels are encoded 16 at a time in AVX-512
/// registers, or 8 at a time with AVX2 + FMA, chosen at run time (see `src/srgb/x86.rs`);
/// elsewhere one value at a time.
///
/// ```
/// use phong::srgb::encode_rgb8;
/// let (r, g, b) = ([0.0, 1.0], [0.214_041_2, 0.5], [2.0, f32::NAN]);
/// let mut px = [0u8; 6];
/// encode_rgb8(&r, &g, &b, &mut px)?;
/// // 0.214 041 2 is just past code 127.5; 0.5 encodes to 255 · 0.735 36 = 187.5 → 188.
/// assert_eq!(px, [0, 128, 255, 255, 188, 0]);
/// # Ok::<(), phong::srgb::LengthMismatch>(())
/// ```
pub fn encode_rgb8(r: &[f32], g: &[f32], b: &[f32], out: &mut [u8]) -> Result<(), LengthMismatch> {
    encode_rgb8_on(Loop::Auto, r, g, b, out).map(|_| ())
}

/// Encodes planar linear RGB into interleaved 8-bit sRGB with a fixed alpha byte,
/// `out = [r₀, g₀, b₀, alpha, r₁, …]`.
///
/// As [`encode_rgb8`], with `out` of `4 · r.len()` bytes; `alpha` is written as given (it is
/// coverage, not light, so it is not sRGB-encoded).
///
/// ```
/// use phong::srgb::encode_rgba8;
/// let mut px = [0u8; 4];
/// encode_rgba8(&[1.0], &[0.0], &[0.001], 255, &mut px)?;
/// assert_eq!(px, [255, 0, 3, 255]); // 255 · 12.92 · 0.001 = 3.29 → 3
/// # Ok::<(), phong::srgb::LengthMismatch>(())
/// ```
pub fn encode_rgba8(r: &[f32], g: &[f32], b: &[f32], alpha: u8, out: &mut [u8]) -> Result<(), LengthMismatch> {
    encode_rgba8_on(Loop::Auto, r, g, b, alpha, out).map(|_| ())
}

/// [`encode_rgb8`] on a chosen [`Loop`] (for tests and benchmarks that compare the loops on
/// one machine; not part of the stable API): `Ok(false)` if that loop is not available here
/// and [`Loop::Auto`]'s ran instead.
#[doc(hidden)]
pub fn encode_rgb8_on(which: Loop, r: &[f32], g: &[f32], b: &[f32], out: &mut [u8]) -> Result<bool, LengthMismatch> {
    check(r, g, b, out, 3)?;
    Ok(run::<3>(which, [r, g, b], 0, out))
}

/// [`encode_rgba8`] on a chosen [`Loop`], as [`encode_rgb8_on`].
#[doc(hidden)]
pub fn encode_rgba8_on(
    which: Loop,
    r: &[f32],
    g: &[f32],
    b: &[f32],
    alpha: u8,
    out: &mut [u8],
) -> Result<bool, LengthMismatch> {
    check(r, g, b, out, 4)?;
    Ok(run::<4>(which, [r, g, b], alpha, out))
}

/// Runs the loop `which` asks for, or the best one there is; `false` if `which` was not
/// available. `out` holds `CH` bytes per pixel (checked by the caller).
fn run<const CH: usize>(which: Loop, rgb: [&[f32]; 3], alpha: u8, out: &mut [u8]) -> bool {
    #[cfg(all(target_arch = "x86_64", feature = "simd"))]
    if which != Loop::Portable {
        if which == Loop::Auto
            && let Some(v4) = pulp::x86::V4::try_new()
        {
            super::x86::encode16::<CH>(v4, rgb, alpha, out);
            return true;
        }
        if let Some(v3) = pulp::x86::V3::try_new() {
            super::x86::encode8::<CH>(v3, rgb, alpha, out);
            return true;
        }
    }
    portable::<CH>(rgb, alpha, out);
    which != Loop::Avx2
}

/// One value at a time through the exact single-value encoder (about 0.8 ns a value: a
/// table lookup, no float arithmetic), for targets without the x86-64 vector loops.
fn portable<const CH: usize>([r, g, b]: [&[f32]; 3], alpha: u8, out: &mut [u8]) {
    for (((px, &r), &g), &b) in out.chunks_exact_mut(CH).zip(r).zip(g).zip(b) {
        px[0] = fast::encode_u8(r);
        px[1] = fast::encode_u8(g);
        px[2] = fast::encode_u8(b);
        if let Some(a) = px.get_mut(3) {
            *a = alpha;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_are_checked_and_named() {
        let mut out = [0u8; 6];
        assert_eq!(
            encode_rgb8(&[0.0; 2], &[0.0; 1], &[0.0; 2], &mut out),
            Err(LengthMismatch { slice: "g", expected: 2, actual: 1 })
        );
        assert_eq!(
            encode_rgba8(&[0.0; 2], &[0.0; 2], &[0.0; 2], 0, &mut out),
            Err(LengthMismatch { slice: "out", expected: 8, actual: 6 })
        );
        assert_eq!(out, [0; 6], "nothing written on error");
    }

    #[test]
    fn hand_worked_pixels() {
        let mut out = [0u8; 8];
        encode_rgba8(&[0.0, 1.0], &[0.5, -3.0], &[0.001, f32::INFINITY], 7, &mut out).unwrap();
        // 0.5 → 187.5 rounds up (nearest code 188); 12.92 · 255 · 0.001 = 3.29 → 3.
        assert_eq!(out, [0, 188, 3, 7, 255, 0, 255, 7]);
    }
}
