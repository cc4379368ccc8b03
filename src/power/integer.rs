//! Integer exponents by repeated squaring: `x^n = ∏ x^(2^i)` over the set bits `i` of `n`.
//!
//! `⌊log2 n⌋` squarings and `popcount(n) − 1` multiplications (`n = 50 = 110010₂`: 5 + 2),
//! no transcendental at all. Each rounding is relative, and squaring doubles the relative
//! error already there, so in f32 the error grows to about `n·2⁻²⁴`; in f64 the same
//! growth stays below `n·2⁻⁵³`, and one final rounding to f32 gives ≤ 1 ulp. Every partial
//! product is `≥ x^n`, so nothing underflows before the result does.

use super::{LANES, PowerKernel, Shape, clamp_unit, sanitize_exponent};

/// The largest exponent accepted: f32 integers are exact up to 2²⁴.
const MAX_N: f32 = 16_777_216.0;

/// The integer exponent, if `n` (after the usual clamp) is one in `[0, 2²⁴]`.
fn integer_exponent(n: f32) -> Option<u32> {
    let n = sanitize_exponent(n);
    // `n as u32` is exact here: n is integral and ≤ 2²⁴.
    (n <= MAX_N && n == (n as u32) as f32).then_some(n as u32)
}

/// A flush threshold just below `2^(−e/n)`: bases below it have `x^n < 2^(−e)` (0 for
/// `n = 0`, where nothing is flushed).
///
/// Computed in f32 only (no f64 on an f32 target): `−e/n` rounds with an absolute error of
/// at most `2⁻²⁰` (`|e/n| ≤ 152`), which `2^x` turns into a relative error of at most
/// `2⁻²⁰·ln 2 ≈ 6.6e-7`, plus `powf`'s own few ulps. Multiplying by `1 − 2⁻¹⁷` puts the
/// result below the true `2^(−e/n)` with a margin of 8× that, so no base whose power
/// reaches `2^(−e)` is ever flushed; a few bases just below it are computed instead of
/// flushed, which keeps each kernel's contract (see `below` of [`Integer`] and
/// [`IntegerWide`]).
fn flush_below(n: u32, e: f32) -> f32 {
    #[allow(clippy::cast_precision_loss, reason = "n ≤ 2²⁴ is exact in f32")]
    let n = n as f32;
    // `powf(2, ·)` rather than `exp2`: libm's `exp2f` evaluates in f64.
    if n == 0.0 { 0.0 } else { crate::math::powf(2.0_f32, -e / n) * (1.0 - 1.0 / 131_072.0) }
}

/// `clamp(x, 0, 1)^n` by repeated squaring in f32, for integer `n ∈ [0, 2²⁴]`.
///
/// Reference: the f64 `x^n`. Measured worst error: relative ≈ 0.5·`n`·2⁻²⁴ (2.8e-5 at
/// `n = 1000`, `x ≈ 0.995948`; 2.1e-6 at `n = 50`), stated as `n`·6e-8, so below the 8-bit,
/// 10-bit and f16 tolerances up to `n ≈ 4000`; ulp error ≈ 0.54·`n` (541 at `n = 1000`)
/// for results ≥ `2⁻¹²⁶`. Results below `2⁻¹²⁶` are flushed to 0 (absolute
/// error < 1.2e-38), so it has no ulp bound and the f32 reference tier uses
/// [`IntegerWide`]. Exact for `n ≤ 2` up to one rounding. `x = 0 → 0` (`n ≥ 1`),
/// `x ≥ 1 → 1`, `n = 0 → 1`; huge `n` → 0. Cheapest kernel for integer `n`:
/// `⌊log2 n⌋ + popcount(n) − 1` multiplications, plus a compare that keeps every partial
/// product normal.
///
/// ```
/// use phong::power::{Integer, PowerKernel};
/// let k = Integer::new(5.0).unwrap();
/// assert_eq!(k.pow(0.5), 0.03125); // 2⁻⁵, every product exact
/// assert!(Integer::new(2.5).is_none()); // not an integer
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Integer {
    n: u32,
    /// Just below `2^(−126/n)` (see `flush_below`): bases below it give a result below
    /// `2⁻¹²⁶` and are flushed to 0 first, so almost no squaring produces a subnormal (which
    /// costs a microcode assist per lane on x86: measured 10–20 ns per value at n =
    /// 128…1000 without this). The few bases between it and `2^(−126/n)` are squared as
    /// usual: their results are below `2⁻¹²⁶` either way (absolute error < `2⁻¹²⁶`).
    below: f32,
}

impl Integer {
    /// The kernel for an integer exponent `n ∈ [0, 2²⁴]` (after `clamp(n, 0, f32::MAX)`,
    /// NaN as 0); `None` if `n` is not an integer or too large.
    ///
    /// ```
    /// use phong::power::{Integer, PowerKernel};
    /// assert_eq!(Integer::new(128.0).unwrap().exponent(), 128.0);
    /// assert!(Integer::new(1e9).is_none());
    /// ```
    #[must_use]
    pub fn new(n: f32) -> Option<Integer> {
        integer_exponent(n).map(|n| Integer { n, below: flush_below(n, 126.0) })
    }
}

impl PowerKernel for Integer {
    fn exponent(&self) -> f32 {
        self.n as f32
    }
    fn name(&self) -> &'static str {
        "integer"
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        // Bits outer, lanes inner: the lane loops are what gets vectorised.
        let below = self.below;
        // x < 2^(−126/n) ⇔ x^n < 2⁻¹²⁶: flush those to 0 before squaring (see `below`).
        let mut base = [0.0_f32; LANES];
        for (b, &x) in base.iter_mut().zip(xs.iter()) {
            let c = clamp_unit(x);
            *b = if c < below { 0.0 } else { c };
        }
        let mut acc = [1.0_f32; LANES];
        let mut m = self.n;
        while m != 0 {
            if m & 1 != 0 {
                for (a, b) in acc.iter_mut().zip(&base) {
                    *a *= *b;
                }
            }
            m >>= 1;
            if m != 0 {
                for b in base.iter_mut() {
                    *b *= *b;
                }
            }
        }
        *xs = acc;
    }
    #[inline]
    fn shape(&self) -> Shape {
        Shape::Integer { n: self.n, below: self.below }
    }
    const SHAPE_KIND: u8 = Shape::KIND_INTEGER;
}

/// `clamp(x, 0, 1)^n` by repeated squaring in f64, rounded once to f32, for integer
/// `n ∈ [0, 2²⁴]`: the [`Precision::F32Reference`](super::Precision) kernel for integer `n`.
///
/// Reference: the f64 `x^n`. Measured worst error: 0.50 ulp for every `n` tested
/// (relative 6.0e-8; the f64 products are good to `n·2⁻⁵³`), subnormal results included. Edge behaviour as
/// [`Integer`]. About twice [`Integer`]'s work (8 f64 lanes per AVX-512 register) and still
/// far cheaper than a `powf`.
///
/// ```
/// use phong::power::{IntegerWide, PowerKernel};
/// let k = IntegerWide::new(3.0).unwrap();
/// assert_eq!(k.pow(0.1), 0.001); // 0.1³ = 1e-3, correctly rounded to f32
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegerWide {
    n: u32,
    /// `2^(−152/n)`: bases below it give `x^n < 2⁻¹⁵²`, which rounds to 0 in f32, and are
    /// flushed to 0 first. Then every partial product `x^(2^i) ≥ x^n ≥ 2⁻¹⁵²` is a normal
    /// f64: without this, tiny bases (say 1e-30 at `n = 50`) went through subnormal f64
    /// squares, which cost a microcode assist per lane. `below` is computed in f32 just
    /// under `2^(−152/n)` (see `flush_below`), so it never flushes a result that would not
    /// round to 0, and the partial products of the few bases just under it are still far
    /// above f64's subnormals.
    below: f32,
}

impl IntegerWide {
    /// The kernel for an integer exponent `n ∈ [0, 2²⁴]`; `None` otherwise (see
    /// [`Integer::new`]).
    ///
    /// ```
    /// use phong::power::IntegerWide;
    /// assert!(IntegerWide::new(50.0).is_some());
    /// assert!(IntegerWide::new(0.5).is_none());
    /// ```
    #[must_use]
    pub fn new(n: f32) -> Option<IntegerWide> {
        integer_exponent(n).map(|n| IntegerWide { n, below: flush_below(n, 152.0) })
    }
}

impl PowerKernel for IntegerWide {
    fn exponent(&self) -> f32 {
        self.n as f32
    }
    fn name(&self) -> &'static str {
        "integer-wide"
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        let below = self.below;
        let mut base = xs.map(|x| {
            let c = clamp_unit(x);
            f64::from(if c < below { 0.0 } else { c })
        });
        let mut acc = [1.0_f64; LANES];
        let mut m = self.n;
        while m != 0 {
            if m & 1 != 0 {
                for (a, b) in acc.iter_mut().zip(&base) {
                    *a *= *b;
                }
            }
            m >>= 1;
            if m != 0 {
                for b in base.iter_mut() {
                    *b *= *b;
                }
            }
        }
        *xs = acc.map(|a| a as f32);
    }
    #[inline]
    fn shape(&self) -> Shape {
        Shape::IntegerWide { n: self.n, below: self.below }
    }
    const SHAPE_KIND: u8 = Shape::KIND_INTEGER_WIDE;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flush_thresholds_sit_just_below_two_to_the_minus_e_over_n() {
        // `below^n < 2^(−e)` (nothing whose power reaches 2^(−e) is flushed), and not by
        // much: `(below·(1 + 2⁻¹⁵))^n ≥ 2^(−e)`. Checked in f64 here, in the test only.
        for n in [1_u32, 2, 3, 5, 7, 10, 37, 50, 128, 1000, 65_537, 1 << 20, 1 << 24] {
            for e in [126.0_f32, 152.0] {
                if e / n as f32 > 149.0 {
                    // 2^(−e/n) is below f32's least subnormal: `below` is 0, nothing to flush.
                    assert_eq!(flush_below(n, e), 0.0);
                    continue;
                }
                let b = f64::from(flush_below(n, e));
                let log2 = |x: f64| x.log2() * f64::from(n);
                assert!(log2(b) < -f64::from(e), "n = {n}, e = {e}: below = {b:e} flushes a power ≥ 2^-e");
                assert!(log2(b * (1.0 + 2f64.powi(-15))) >= -f64::from(e), "n = {n}, e = {e}: below = {b:e} too low");
            }
        }
    }

    #[test]
    fn hand_worked() {
        let k = Integer::new(10.0).unwrap();
        assert_eq!(k.pow(0.5), 1.0 / 1024.0); // 2⁻¹⁰: exact
        assert_eq!(k.pow(1.5), 1.0); // clamped
        assert_eq!(k.pow(0.0), 0.0);
        assert_eq!(Integer::new(0.0).unwrap().pow(0.0), 1.0); // 0^0
        assert_eq!(IntegerWide::new(2.0).unwrap().pow(0.75), 0.5625);
        // 0.5^200 = 2⁻²⁰⁰ underflows f32 to 0 (below half the smallest subnormal).
        assert_eq!(IntegerWide::new(200.0).unwrap().pow(0.5), 0.0);
        // 0.5^140 = 2⁻¹⁴⁰: a subnormal f32, exactly representable.
        assert_eq!(IntegerWide::new(140.0).unwrap().pow(0.5), f32::from_bits(1 << 9));
    }

    #[test]
    fn exponent_validation() {
        assert_eq!(Integer::new(-4.0).unwrap().exponent(), 0.0); // negative reads as 0
        assert!(Integer::new(16_777_216.0).is_some());
        assert!(Integer::new(16_777_218.0).is_none());
        assert!(IntegerWide::new(f32::INFINITY).is_none());
    }
}
