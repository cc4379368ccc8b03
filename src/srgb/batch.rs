//! Batch encoders: planar (SoA) linear RGB to interleaved 8-bit sRGB pixels.

use super::fast;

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
/// `r.len()` values and `out` `3 · r.len()` bytes; nothing is written otherwise. The loop
/// is vectorised and dispatched on the CPU (AVX-512, AVX2 or the baseline).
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
    check(r, g, b, out, 3)?;
    rgb8_dispatch(r, g, b, out);
    Ok(())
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
    check(r, g, b, out, 4)?;
    rgba8_dispatch(r, g, b, alpha, out);
    Ok(())
}

/// Pixels per block: the arithmetic pass runs over a block of each channel, then the few
/// codes too close to a rounding boundary are settled by the table.
const BLOCK: usize = 64;

/// The codes of up to [`BLOCK`] values of one channel into `codes[..xs.len()]`.
#[inline(always)]
fn encode_block(xs: &[f32], codes: &mut [u8; BLOCK]) {
    let mut unsure = [false; BLOCK];
    // Arithmetic only: this loop vectorises (no table lookups, no branches).
    for ((x, c), u) in xs.iter().zip(codes.iter_mut()).zip(unsure.iter_mut()) {
        (*c, *u) = fast::round(fast::estimate(fast::clamp(*x)));
    }
    // About 2 % of values, one table comparison each.
    if unsure.iter().any(|&u| u) {
        for ((x, c), u) in xs.iter().zip(codes.iter_mut()).zip(unsure) {
            if u {
                *c = fast::by_table(fast::clamp(*x));
            }
        }
    }
}

/// The blocks of `r`, `g`, `b` (equal lengths) interleaved into `out`, `channels` bytes
/// per pixel (the fourth, if any, is `alpha`).
#[inline(always)]
fn blocks<const CHANNELS: usize>(r: &[f32], g: &[f32], b: &[f32], alpha: u8, out: &mut [u8]) {
    let mut codes = [[0u8; BLOCK]; 3];
    for (((r, g), b), out) in
        r.chunks(BLOCK).zip(g.chunks(BLOCK)).zip(b.chunks(BLOCK)).zip(out.chunks_mut(BLOCK * CHANNELS))
    {
        encode_block(r, &mut codes[0]);
        encode_block(g, &mut codes[1]);
        encode_block(b, &mut codes[2]);
        for (i, px) in out.chunks_exact_mut(CHANNELS).enumerate() {
            px[0] = codes[0][i];
            px[1] = codes[1][i];
            px[2] = codes[2][i];
            if CHANNELS == 4 {
                px[3] = alpha;
            }
        }
    }
}

#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "aarch64+neon",
))]
fn rgb8_dispatch(r: &[f32], g: &[f32], b: &[f32], out: &mut [u8]) {
    blocks::<3>(r, g, b, 0, out);
}

#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "aarch64+neon",
))]
fn rgba8_dispatch(r: &[f32], g: &[f32], b: &[f32], alpha: u8, out: &mut [u8]) {
    blocks::<4>(r, g, b, alpha, out);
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
