//! The exact f32 sRGB encoder: linear f32 to the nearest 8-bit code without f64.
//!
//! The byte to return is fixed by the f64 reference ([`super::reference::encode_u8`]):
//! `code(x) = ⌊255·encode(x) + ½⌋`, a step function of `x` that never decreases. Let
//! `T[k]` be the smallest f32 with `code ≥ k` (the table [`THRESHOLDS`], 257 entries,
//! generated from the reference). Then `code(x) ≥ k ⟺ x ≥ T[k]`, so any estimate `a` of
//! the code value `255·encode(x)` that is off by less than ½ gives the exact code with one
//! comparison: `⌊a⌋` is `code − 1` or `code`, and `code = ⌊a⌋ + [x ≥ T[⌊a⌋ + 1]]`.
//!
//! Two estimates, for the two ways the encoder is called:
//!
//! - **One value at a time** ([`encode_u8`], behind `Srgb8::from_linear`): integer
//!   arithmetic on the float's bits. Its exponent and top 3 mantissa bits pick one of 104
//!   segments of [2⁻¹³, 1) (the table [`SEGMENTS`]), each a line over the next 8 mantissa
//!   bits, within 0.065 codes of the code value. This is the layout of the table-driven
//!   encoders of Giesen's "float → sRGB8" and the `fast-srgb8` crate, which round the line
//!   itself and so are within ±0.6 codes; here the line only has to pick between two codes
//!   and the exact boundaries decide.
//! - **Slices** (the batch encoders): table lookups do not vectorise well (a gather per
//!   value, scalarised on many CPUs), so [`estimate`] computes `x^(5/12)` with float
//!   arithmetic only, off by less than 0.006 codes. Rounding it is already exact wherever
//!   `a + ½` is not within `EPS = 0.01` of an integer (98 % of inputs); the other 2 % go
//!   through [`by_table`].
//!
//! Both are exact however the arithmetic rounds (with or without fused multiply-add, on any
//! FPU): only the error bounds matter, and those have wide margins. The exhaustive test
//! (`tests/srgb_exhaustive.rs`) checks every f32 in [0, 1] through both.
//!
//! [`estimate`]: `x = 2^e · (1 + u)`, `log₂ x ≈ e + u·q(u)` (q of degree 4),
//! `2^t ≈ 2^⌊t⌋ · p(t − ⌊t⌋)` (p of degree 4), both fitted at Chebyshev nodes on [0, 1];
//! below `0.0031308` the curve is the line `12.92·x`.

use super::tables::{SEGMENTS, THRESHOLDS};

/// `log₂(1 + u) / u` on [0, 1], degree 4 (Chebyshev interpolation).
const Q: [f32; 5] = [1.442_604, -0.716_714_7, 0.440_599_03, -0.225_103_03, 0.058_664_94];
/// `2^f` on [0, 1], degree 4 (Chebyshev interpolation).
const P: [f32; 5] = [1.000_003_5, 0.692_972_9, 0.241_604_36, 0.051_745, 0.013_670_31];

/// 255 × the sRGB curve's constants: the line `255·12.92` and the power part
/// `255·1.055·y − 255·0.055`.
const LINE: f32 = 3_294.6;
const SCALE: f32 = 269.025;
const OFFSET: f32 = 14.025;
/// Where the curve switches from the line to the power (IEC 61966-2-1).
const KNEE: f32 = 0.003_130_8;
/// How close to a rounding boundary the estimate must not be to be trusted (codes).
const EPS: f32 = 0.01;

/// `x` clamped to [0, 1], NaN to 0 (`max` is IEEE maxNum: `max(NaN, 0) = 0`), as the
/// reference's byte for NaN is 0.
#[inline(always)]
pub(super) fn clamp(x: f32) -> f32 {
    #[allow(clippy::manual_clamp, reason = "clamp keeps NaN; max(NaN, 0) is 0, the reference's byte")]
    x.max(0.0).min(1.0)
}

/// The estimate `a ≈ 255·encode(x)` for `x` in [0, 1] (also finite and harmless for
/// `x = 0` and subnormals, which take the line).
#[inline(always)]
pub(super) fn estimate(x: f32) -> f32 {
    let bits = x.to_bits();
    // x = 2^e · (1 + u), u in [0, 1): exponent and mantissa straight from the bits.
    let e = (bits >> 23) as i32 - 127;
    let u = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000) - 1.0;
    let q = Q[0] + u * (Q[1] + u * (Q[2] + u * (Q[3] + u * Q[4])));
    let log2 = e as f32 + u * q;
    // t = 5/12 · log₂ x in [−53, 0], split into ⌊t⌋ and t − ⌊t⌋ in [0, 1).
    let t = log2 * (5.0 / 12.0);
    let whole = floor(t);
    let f = t - whole;
    let p = P[0] + f * (P[1] + f * (P[2] + f * (P[3] + f * P[4])));
    // Multiply by 2^⌊t⌋ by adding to the exponent field: p in [1, 2), ⌊t⌋ ≥ −53, so the
    // result stays a normal float.
    let y = f32::from_bits(p.to_bits().wrapping_add_signed(int(whole) << 23));
    // `x < f32(0.0031308)` is `x ≤ 0.0031308` (the literal rounds up), the reference's test.
    if x < KNEE { LINE * x } else { SCALE * y - OFFSET }
}

/// 1.5·2²³: adding it rounds an f32 of magnitude < 2²² to an integer (the spacing there
/// is 1), and that integer is then the low bits of the sum's bit pattern.
const MAGIC: f32 = 12_582_912.0;

/// `⌊t⌋` for `|t| < 2²²`, with float operations only. (`f32::floor` is not in `core`, and
/// a saturating `as i32` does not vectorise well on x86: it becomes scalar code.)
#[inline(always)]
fn floor(t: f32) -> f32 {
    let nearest = (t + MAGIC) - MAGIC; // round to nearest, exact
    if nearest > t { nearest - 1.0 } else { nearest }
}

/// The integer value of an integral f32 `w` with `|w| < 2²²`, from its bits after adding
/// [`MAGIC`].
#[inline(always)]
fn int(w: f32) -> i32 {
    (w + MAGIC).to_bits() as i32 - MAGIC.to_bits() as i32
}

/// The code `a` rounds to, and whether it is too close to a rounding boundary to trust.
#[inline(always)]
pub(super) fn round(a: f32) -> (u8, bool) {
    let h = a + 0.5; // in [0.49, 255.51] for an estimate of a clamped input
    let k = floor(h);
    let frac = h - k; // exact in f32
    (int(k).clamp(0, 255) as u8, !(EPS..=1.0 - EPS).contains(&frac))
}

/// The exact code of a clamped `x` by the table: `⌊a⌋` is `code − 1` or `code`.
#[inline(never)]
#[cold]
pub(super) fn by_table(x: f32) -> u8 {
    let c = estimate(x) as u8; // truncates (a > −0.5) and saturates
    c + u8::from(x >= THRESHOLDS[usize::from(c) + 1])
}

/// 2⁻¹³, below which every input encodes to 0 (code value < 0.41), and the float below 1,
/// which encodes to 255 like 1 itself: the range of the segment table.
const SEGMENT_MIN: f32 = 1.0 / 8192.0;
const ALMOST_ONE: f32 = 1.0 - f32::EPSILON / 2.0;

/// The nearest 8-bit sRGB code of linear `x` (the reference's byte, exactly), for one value
/// at a time: clamps to [0, 1], NaN gives 0.
///
/// Integer arithmetic on the bits and two small tables: the segment of `x` (exponent and
/// top 3 mantissa bits) gives a line over the next 8 bits, `a = bias·2⁻⁸ + scale·t·2⁻¹⁶`,
/// within 0.065 codes of the code value (generated and bounded by `examples/srgb_tables.rs`),
/// so `⌊a⌋` is `code − 1` or `code` and [`THRESHOLDS`] decides. About 15 operations and
/// no dependency chain of float latency; the batch encoder uses the arithmetic [`estimate`]
/// instead, which vectorises.
#[inline(always)]
pub(super) fn encode_u8(x: f32) -> u8 {
    // `max` is IEEE maxNum: NaN gives SEGMENT_MIN, hence code 0, the reference's byte.
    #[allow(clippy::manual_clamp, reason = "clamp keeps NaN; max(NaN, m) is m, the reference's byte")]
    let x = x.max(SEGMENT_MIN).min(ALMOST_ONE);
    let bits = x.to_bits();
    let entry = SEGMENTS[(((bits - SEGMENT_MIN.to_bits()) >> 20) as usize).min(103)];
    let t = (bits >> 12) & 0xff;
    let a = ((entry >> 16) << 8) + (entry & 0xffff) * t;
    let c = ((a >> 16) as usize).min(255);
    c as u8 + u8::from(x >= THRESHOLDS[c + 1])
}

#[cfg(test)]
mod tests {
    use super::super::reference;
    use super::*;

    #[test]
    fn every_threshold_is_the_first_float_of_its_code() {
        assert_eq!(THRESHOLDS[0], 0.0);
        assert_eq!(THRESHOLDS[256], f32::INFINITY);
        for k in 1..=255u8 {
            let t = THRESHOLDS[usize::from(k)];
            let below = f32::from_bits(t.to_bits() - 1);
            assert!(reference::encode_u8(t) >= k, "T[{k}] = {t:e} encodes below {k}");
            assert!(reference::encode_u8(below) < k, "T[{k}] = {t:e}: {below:e} already encodes to {k}");
        }
    }

    #[test]
    fn hand_worked_codes() {
        // Segment 0 starts at 2⁻¹³: code value 3294.6 · 2⁻¹³ = 0.40 → 0.
        assert_eq!(encode_u8(SEGMENT_MIN), 0);
        assert_eq!(encode_u8(ALMOST_ONE), 255);
        // 0.5 is code 127.5 at 0.214 041 14 (decode(0.5)); just above rounds up.
        assert_eq!(encode_u8(0.214_041_2), 128);
        assert_eq!(by_table(0.214_041_2), 128);
        assert_eq!(encode_u8(0.0), 0);
        assert_eq!(encode_u8(1.0), 255);
        assert_eq!(by_table(1.0), 255);
        // Line: 255 · 12.92 · 0.001 = 3.2946 → 3.
        assert_eq!(encode_u8(0.001), 3);
        assert_eq!(encode_u8(f32::NAN), 0);
        assert_eq!(encode_u8(-1.0), 0);
        assert_eq!(encode_u8(f32::INFINITY), 255);
    }

    #[test]
    fn estimate_is_within_0_006_codes() {
        // At both sides of every code boundary (where the margin matters) and on a stride
        // through all of [0, 1] (every exponent and mantissa region).
        let boundaries = THRESHOLDS[1..=255].iter().flat_map(|t| [t.to_bits(), t.to_bits() - 1]);
        let mut worst = (0.0f64, 0.0f32);
        for bits in boundaries.chain((0..=1.0f32.to_bits()).step_by(1021)) {
            let x = f32::from_bits(bits);
            let exact = f64::from(reference::encode(x)) * 255.0;
            let err = (f64::from(estimate(x)) - exact).abs();
            if err > worst.0 {
                worst = (err, x);
            }
        }
        assert!(worst.0 < 0.006, "estimate off by {} codes at x = {:e}", worst.0, worst.1);
    }

    #[test]
    fn the_table_path_alone_is_exact_at_every_boundary() {
        // `by_table` is exact wherever the estimate is within ½ code: check it on its own
        // at both sides of every boundary, where `encode_u8` sends it.
        for &t in &THRESHOLDS[1..=255] {
            for x in [t, f32::from_bits(t.to_bits() - 1), f32::from_bits(t.to_bits() + 1)] {
                assert_eq!(by_table(x), reference::encode_u8(x), "x = {x:e}");
            }
        }
    }
}
