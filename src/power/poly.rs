//! `x^n = exp2(n·log2 x)` with polynomial `log2` and `exp2`: branch-free and vectorisable.
//!
//! Range reduction (shared by all three levels):
//! - `log2`: split `x = 2^e·m` with `m ∈ [1/√2, √2)` by integer arithmetic on the bits
//!   (subtracting the bits of `1/√2` before taking the exponent field centres `m` on 1), so
//!   `log2 x = e + u·P(u)` with `u = m − 1 ∈ [−0.293, 0.414]` exact (Sterbenz). Writing the
//!   result as `u·P(u)` makes its error *relative* to `log2 x` near `x = 1`, where the
//!   highlight is: `n·log2 x` then has a relative, not absolute, error, and `1^n = 1`
//!   exactly.
//! - `exp2`: `y = k + f` with `k = round(y)` (adding `1.5·2²³` rounds, and the integer lands
//!   in the low mantissa bits, so no float-to-int conversion is needed), `f ∈ [−½, ½]`,
//!   `2^y = 2^k·(1 + f·R(f))`; `2^k` is built in the exponent field.
//!
//! The coefficients are Chebyshev interpolants of `log2(1+u)/u` and `(2^f − 1)/f` on those
//! intervals (computed in f64 for this crate), close to minimax. The result's relative
//! error is about `ε_exp + ln 2·|n·log2 x|·ε_log`: it grows with `|y| = |n·log2 x|`, i.e.
//! towards small results, which is why it is stated with the `2⁻¹⁴` floor (`|y| ≤ 14`).

use super::{LANES, PowerKernel, Shape, clamp_unit, horner, horner64, mad, mad64, sanitize_exponent};

/// Bits of `1/√2` in f32: the centre of the reduction.
pub(crate) const FRAC_1_SQRT_2_BITS: u32 = 0x3f35_04f3;
/// `1.5·2²³`: `y + MAGIC` rounds `y` to an integer held in the low mantissa bits.
pub(crate) const MAGIC: f32 = 12_582_912.0;
/// `1.5·2⁵²`, the same for f64.
const MAGIC64: f64 = 6_755_399_441_055_744.0;
/// `log2 x` used for `x = 0`: far enough below that `n·log2 x` underflows for any `n > 0`,
/// and `0·(−1e30) = 0` keeps `0^0 = 1`.
pub(crate) const LOG2_ZERO: f32 = -1.0e30;

/// `P(u) ≈ log2(1+u)/u`, degree 4 (`log2` of degree 5): 5.6e-5 relative on the interval.
pub(crate) const LOG2_FAST: [f32; 5] = [1.442_640_5, -0.720_629_2, 0.485_737_85, -0.389_675_23, 0.250_287_85];
/// `R(f) ≈ (2^f − 1)/f`, degree 2 (`exp2` of degree 3): 2.0e-4 relative on `[−½, ½]`.
pub(crate) const EXP2_FAST: [f32; 3] = [core::f32::consts::LN_2, 0.242_035_33, 0.055_754_65];
/// `P(u)`, degree 5 (`log2` of degree 6): 8.3e-6 relative.
pub(crate) const LOG2_FINE: [f32; 6] =
    [1.442_700_4, -0.721_195_75, 0.479_925_57, -0.366_925_77, 0.316_898_2, -0.202_289_26];
/// `R(f)`, degree 4 (`exp2` of degree 5): 2.0e-7 relative.
pub(crate) const EXP2_FINE: [f32; 5] =
    [core::f32::consts::LN_2, 0.240_223_5, 0.055_503_81, 0.009_666_369, 0.001_338_130_3];
/// `P(u)` in f64, degree 11 (`log2` of degree 12): 1.2e-10 relative.
const LOG2_WIDE: [f64; 12] = [
    1.442_695_040_958_230_2,
    -0.721_347_524_894_556_1,
    0.480_898_311_082_408,
    -0.360_672_845_348_517_1,
    0.288_541_455_534_765_35,
    -0.240_502_798_262_443_45,
    0.206_071_651_144_759_17,
    -0.179_051_231_912_296_52,
    0.159_313_004_599_954_93,
    -0.157_226_529_759_569_77,
    0.153_452_872_195_031_43,
    -0.084_335_213_501_818_33,
];
/// `R(f)` in f64, degree 5 (`exp2` of degree 6): 5.1e-9 relative.
const EXP2_WIDE: [f64; 6] = [
    0.693_147_188_026_228_7,
    0.240_226_507_605_680_82,
    0.055_503_571_142_191_135,
    0.009_618_082_557_286_533,
    0.001_339_086_336_465_173_6,
    0.000_154_531_629_419_609_95,
];

/// `(e, u)` with `x = 2^e·(1 + u)`, `1 + u ∈ [1/√2, √2)`, for `x ∈ (0, 1]` normal.
///
/// For subnormal `x` the split is off (`e = −127`, `u ∈ [0, 1)`): callers either prescale
/// or accept it (an absolute error below `x^n ≤ 2^(−126·n)`).
#[inline(always)]
fn split(x: f32) -> (i32, f32) {
    let (e, m) = split_bits(x.to_bits() as i32);
    (e, f32::from_bits(m as u32) - 1.0)
}

/// [`split`] on the bits: `(e, bits of 1 + u)`. With `d = bits − bits(1/√2)`, the
/// arithmetic shift `e = d >> 23` is floor division by 2²³ (so `e = −1` below `1/√2`), and
/// `bits − (e << 23) = bits(1/√2) + (d mod 2²³)`: a mask and an add, the form the vector
/// loops use (integer operations, off the floating-point ports' critical shifts).
#[inline(always)]
fn split_bits(bits: i32) -> (i32, i32) {
    let d = bits.wrapping_sub(FRAC_1_SQRT_2_BITS as i32);
    (d >> 23, (d & MANTISSA_BITS).wrapping_add(FRAC_1_SQRT_2_BITS as i32))
}

/// The mantissa field.
pub(crate) const MANTISSA_BITS: i32 = 0x007f_ffff;
/// Bits of `1.0`.
pub(crate) const ONE_BITS: i32 = 0x3f80_0000;
/// `bits(MAGIC) − 127`: `bits(t) − SCALE_BIAS = k + 127`, the exponent field of `2^k`, for
/// `t = k + MAGIC` (one integer subtraction instead of two).
pub(crate) const SCALE_BIAS: i32 = MAGIC.to_bits() as i32 - 127;

/// `log2 x` for `x ∈ [0, 1]` with the coefficients `p`; `LOG2_ZERO` at 0 (the plain form
/// of [`pow_f32`]'s first half, which the tests hold it to).
#[cfg(test)]
fn log2_unit<const FMA: bool, const N: usize>(x: f32, p: &[f32; N]) -> f32 {
    let (e, u) = split(x);
    let l = mad::<FMA>(u, horner::<FMA, N>(p, u), e as f32);
    if x > 0.0 { l } else { LOG2_ZERO }
}

/// `2^y` for `y ≤ 0` with the coefficients `r`; 0 below `−126` (absolute error < 2⁻¹²⁶).
#[inline(always)]
pub(super) fn exp2_nonpositive<const FMA: bool, const N: usize>(y: f32, r: &[f32; N]) -> f32 {
    let yc = y.clamp(-126.0, 0.0);
    let t = yc + MAGIC; // round(yc) + 1.5·2²³, exact
    let k = t - MAGIC; // round(yc), exact
    let f = yc - k; // ∈ [−½, ½], exact
    let q = mad::<FMA>(f, horner::<FMA, N>(r, f), 1.0);
    // t and MAGIC share a binade with ulp 1: their bit patterns differ by k (two's complement).
    let kb = t.to_bits().wrapping_sub(MAGIC.to_bits());
    let scale = f32::from_bits(kb.wrapping_add(127) << 23); // 2^k, k ∈ [−126, 0]
    if y >= -126.0 { q * scale } else { 0.0 }
}

/// Below this exponent the stated bounds of [`PolyFast`] and [`PolyFine`] do not hold for
/// subnormal bases.
///
/// The bit split reads a subnormal `x` as `2⁻¹²⁷·(1 + u)` (see [`split`]), so its `log2` is
/// off by up to 22 (`−127` for `2⁻¹⁴⁹`). That error is multiplied by `n` and the result is
/// `≤ 2^(−126·n)` instead of `x^n`: invisible under the `2⁻¹⁴` floor once
/// `2^(−126·n) ≤ ε·2⁻¹⁴`, i.e. for `n ≥ (14 + log2(1/ε))/126` = 0.193 (fast, `ε` = 8e-4)
/// and 0.217 (fine, `ε` = 1e-4). Below, the worst relative error is `2^(22·n) − 1` up to
/// `n = 14/149`, at most ≈ 3.2 (measured: 1.93 at `n = 0.1`, 3.18 at `n = 0.094`). The
/// kernels keep their arithmetic there (the batch loops copy it bit for bit); their
/// [`error_bound`](super::Kernel::error_bound) says 4 instead, so
/// [`Precision::kernel`](super::Precision::kernel) never picks them for such `n`.
pub(crate) const SUBNORMAL_SAFE_N: f32 = 0.25;

/// `x^n` through f32 polynomials: `log2` then `exp2`, the steps of [`log2_unit`] and
/// [`exp2_nonpositive`] with the same bits for every `x` that is not NaN, in fewer
/// operations (the batch loop's register form, `src/batch/registers.rs`, does the same ones):
/// - `clamp(x, 0, 1)` on the bits as signed integers: negatives (`−0` included) become
///   `+0`, everything above 1 becomes 1 (for floats of one sign the integer order is the
///   float order);
/// - for `n ≥ 1` no test for `x = 0`: `+0` splits as `2⁻¹²⁷·1`, `log2 = −127` exactly,
///   and `y = −127·n < −126` is flushed to 0 like every result below `2⁻¹²⁶` (for
///   `n < 1`, where `−127·n` would not be, `x = 0` still takes `LOG2_ZERO`);
/// - no upper clamp of `y`: `log2 x ≤ 0` on `[0, 1]` (`u·P(u) < 0` for `u < 0`, and
///   `−1 + u·P(u) ≤ −½` below `1/√2`), so `y = n·log2 x ≤ 0`;
/// - `2^k`'s exponent field in one subtraction ([`SCALE_BIAS`]).
#[inline(always)]
fn pow_f32<const FMA: bool, const L: usize, const E: usize>(x: f32, n: f32, lp: &[f32; L], ep: &[f32; E]) -> f32 {
    let b = (x.to_bits() as i32).clamp(0, ONE_BITS);
    let (e, m) = split_bits(b);
    let u = f32::from_bits(m as u32) - 1.0;
    let l = mad::<FMA>(u, horner::<FMA, L>(lp, u), e as f32);
    let l = if n < 1.0 && b == 0 { LOG2_ZERO } else { l };
    let y = n * l;
    let yc = y.max(-126.0);
    let t = yc + MAGIC; // round(yc) + 1.5·2²³, exact
    let k = t - MAGIC; // round(yc), exact
    let f = yc - k; // ∈ [−½, ½], exact
    let q = mad::<FMA>(f, horner::<FMA, E>(ep, f), 1.0);
    // 2^k, k ∈ [−126, 0]: t and MAGIC share a binade with ulp 1, so their bits differ by k.
    let scale = f32::from_bits(((t.to_bits() as i32).wrapping_sub(SCALE_BIAS) << 23) as u32);
    if y >= -126.0 { q * scale } else { 0.0 }
}

/// `x^n ≈ exp2(n·log2 x)`, `log2` of degree 5 and `exp2` of degree 3: the cheap level.
///
/// Reference: the f64 `x^n`. Measured worst relative error (floor `2⁻¹⁴`, see the
/// [module docs](super)): 5.5e-4, at `n = 128`, `x ≈ 0.930433` (where `x^n ≈ 10⁻⁴`, near
/// the floor, `|n·log2 x|` largest); at the peak (`x` near 1) about 2e-4 for every `n`
/// (the degree-3 `exp2`); 2.0e-4 at `n = ½`. Meets [`Precision::Srgb8`](super::Precision)
/// and [`Precision::Hdr10`](super::Precision) for `n ≥ ¼`. For `0 < n < ¼` subnormal
/// bases give up to ≈ 3.2 relative error (1.93 at `n = 0.1`): the bit split does not
/// rescale them, and `x^n` of a subnormal is still above the `2⁻¹⁴` floor there; the
/// stated bound is then 4 and [`Precision`](super::Precision) picks [`PolyWide`] instead.
/// Normal bases stay within the stated 8e-4 at every `n` (6.5e-4 measured at `n = 32` by
/// `embedded/examples/errors.rs`). `x = 0 → 0` (`n > 0`), `x ≥ 1 → 1`,
/// `n = 0 → 1`; results below `2⁻¹²⁶` are flushed to 0. About 26 vector operations per 16
/// lanes.
///
/// ```
/// use phong::power::{PolyFast, PowerKernel};
/// let k = PolyFast::new(50.0);
/// assert_eq!(k.pow(1.0), 1.0); // log2 1 = 0 exactly
/// assert_eq!(k.pow(0.0), 0.0);
/// // 0.5^50 = 2^-50 ≈ 8.8818e-16: log2 0.5 = −1 exactly, so only exp2's error is left.
/// assert!((k.pow(0.5) / 8.8818e-16 - 1.0).abs() < 2e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolyFast {
    n: f32,
}

impl PolyFast {
    /// The kernel for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{PolyFast, PowerKernel};
    /// assert_eq!(PolyFast::new(8.0).exponent(), 8.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> PolyFast {
        PolyFast { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for PolyFast {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "poly-fast"
    }
    #[inline]
    fn pow(&self, x: f32) -> f32 {
        pow_f32::<false, 5, 3>(x, self.n, &LOG2_FAST, &EXP2_FAST)
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs.iter_mut() {
            *x = pow_f32::<FMA, 5, 3>(*x, self.n, &LOG2_FAST, &EXP2_FAST);
        }
    }
    #[inline]
    fn shape(&self) -> Shape {
        Shape::PolyFast { n: self.n }
    }
    const SHAPE_KIND: u8 = Shape::KIND_POLY_FAST;
}

/// `x^n ≈ exp2(n·log2 x)`, `log2` of degree 6 and `exp2` of degree 5: the fine level.
///
/// Reference: the f64 `x^n`. Measured worst relative error (floor `2⁻¹⁴`): 5.3e-5, at
/// `n = 50`, `x ≈ 0.865292`; 1.5e-6 at `n = ½`; near the peak about 3e-7. Meets
/// [`Precision::F16`](super::Precision) and everything coarser for `n ≥ ¼`; for
/// `0 < n < ¼` subnormal bases break it as for [`PolyFast`] (stated bound 4, never picked
/// by [`Precision`](super::Precision)). Edge behaviour as [`PolyFast`]. About 29 vector
/// operations per 16 lanes.
///
/// ```
/// use phong::power::{PolyFine, PowerKernel};
/// let k = PolyFine::new(2.0);
/// assert!((k.pow(0.75) - 0.5625).abs() < 0.5625 * 1e-5); // 0.75² = 9/16
/// assert_eq!(k.pow(2.0), 1.0); // clamped
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolyFine {
    n: f32,
}

impl PolyFine {
    /// The kernel for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{PolyFine, PowerKernel};
    /// assert_eq!(PolyFine::new(f32::NAN).exponent(), 0.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> PolyFine {
        PolyFine { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for PolyFine {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "poly-fine"
    }
    #[inline]
    fn pow(&self, x: f32) -> f32 {
        pow_f32::<false, 6, 5>(x, self.n, &LOG2_FINE, &EXP2_FINE)
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs.iter_mut() {
            *x = pow_f32::<FMA, 6, 5>(*x, self.n, &LOG2_FINE, &EXP2_FINE);
        }
    }
    #[inline]
    fn shape(&self) -> Shape {
        Shape::PolyFine { n: self.n }
    }
    const SHAPE_KIND: u8 = Shape::KIND_POLY_FINE;
}

/// `x^n` via f64 `exp2(n·log2 x)`: the f32-reference level for any exponent.
#[inline(always)]
fn pow_wide<const FMA: bool>(x: f32, n: f32) -> f32 {
    let x = clamp_unit(x);
    // Subnormal x: scale by 2²⁴ (exact) so the bit split sees a normal number.
    let sub = x < f32::MIN_POSITIVE;
    let xs = if sub { x * 16_777_216.0 } else { x };
    let (e, u) = split(xs);
    let e = if sub { e - 24 } else { e };
    let u = f64::from(u);
    let l = mad64::<FMA>(u, horner64::<FMA, 12>(&LOG2_WIDE, u), f64::from(e));
    let l = if x > 0.0 { l } else { -1.0e300 };
    let y = (f64::from(n) * l).clamp(-200.0, 0.0); // below 2⁻¹⁵⁰ the f32 result is 0 anyway
    let t = y + MAGIC64;
    let k = t - MAGIC64;
    let f = y - k;
    let q = mad64::<FMA>(f, horner64::<FMA, 6>(&EXP2_WIDE, f), 1.0);
    let kb = t.to_bits().wrapping_sub(MAGIC64.to_bits());
    let scale = f64::from_bits(kb.wrapping_add(1023) << 52);
    // One rounding to f32 (subnormal results rounded correctly by the conversion).
    (q * scale) as f32
}

/// `x^n ≈ exp2(n·log2 x)` evaluated in f64 (`log2` of degree 12, `exp2` of degree 6), rounded
/// once to f32: the [`Precision::F32Reference`](super::Precision) kernel for non-integer `n`.
///
/// Reference: the f64 `x^n`. Measured worst error: 0.63 ulp (at `n = 500`,
/// `x ≈ 0.877217`), relative 6.0e-8; the f64 core is good to ~1e-10·`|n·log2 x|`, so the
/// final rounding dominates. Subnormal results included. Edge behaviour as [`PolyFast`] but subnormal inputs and results are
/// exact to within the ulp bound. About twice the work of [`PolyFine`] (8 f64 lanes per
/// AVX-512 register).
///
/// ```
/// use phong::power::{PolyWide, PowerKernel};
/// let k = PolyWide::new(0.5);
/// assert_eq!(k.pow(0.25), 0.5); // √0.25, correctly rounded
/// assert_eq!(k.pow(0.0), 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolyWide {
    n: f32,
}

impl PolyWide {
    /// The kernel for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{PolyWide, PowerKernel};
    /// assert_eq!(PolyWide::new(1e40_f64 as f32).exponent(), f32::MAX);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> PolyWide {
        PolyWide { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for PolyWide {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "poly-wide"
    }
    #[inline]
    fn pow(&self, x: f32) -> f32 {
        pow_wide::<false>(x, self.n)
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs.iter_mut() {
            *x = pow_wide::<FMA>(*x, self.n);
        }
    }
}

// Hand-worked cases: inputs whose log2 is exact, so only one polynomial is exercised.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_is_exact_and_centred() {
        assert_eq!(split(1.0), (0, 0.0));
        assert_eq!(split(0.5), (-1, 0.0));
        assert_eq!(split(0.75), (0, -0.25)); // 0.75 ≥ 1/√2
        assert_eq!(split(0.625), (-1, 0.25)); // 0.625 < 1/√2: 2⁻¹·1.25
    }

    #[test]
    fn powers_of_two_are_exp2_only() {
        // x = 2⁻ᵏ: log2 x = −k exactly, y = −k·n.
        for (k, tol) in [(PolyFast::new(3.0).pow(0.25), 2e-4), (PolyFine::new(3.0).pow(0.25), 3e-7)] {
            assert!((k / (1.0 / 64.0) - 1.0).abs() <= tol, "0.25³ = 1/64, got {k}");
        }
        assert_eq!(PolyWide::new(3.0).pow(0.25), 1.0 / 64.0);
        assert_eq!(PolyFast::new(1.0).pow(0.5), 0.5); // 2⁻¹: f = 0, q = 1
    }

    /// The plain composition `pow_f32` was cut down from: clamp, `log2` with the zero test,
    /// `exp2` with both clamps and the flush.
    fn plain<const FMA: bool, const L: usize, const E: usize>(x: f32, n: f32, lp: &[f32; L], ep: &[f32; E]) -> f32 {
        exp2_nonpositive::<FMA, E>(n * log2_unit::<FMA, L>(clamp_unit(x), lp), ep)
    }

    fn same_bits_as_plain<const FMA: bool>() {
        for n in [0.0, 1e-6, 0.1, 0.5, 0.99, 1.0, 1.5, 37.5, 50.0, 127.3, 1e6, 1e30, f32::MAX] {
            let check = |x: f32| {
                let fast = (
                    pow_f32::<FMA, 5, 3>(x, n, &LOG2_FAST, &EXP2_FAST),
                    plain::<FMA, 5, 3>(x, n, &LOG2_FAST, &EXP2_FAST),
                );
                assert_eq!(
                    fast.0.to_bits(),
                    fast.1.to_bits(),
                    "fast, n = {n}, x = {x:e}: {} against {}",
                    fast.0,
                    fast.1
                );
                let fine = (
                    pow_f32::<FMA, 6, 5>(x, n, &LOG2_FINE, &EXP2_FINE),
                    plain::<FMA, 6, 5>(x, n, &LOG2_FINE, &EXP2_FINE),
                );
                assert_eq!(
                    fine.0.to_bits(),
                    fine.1.to_bits(),
                    "fine, n = {n}, x = {x:e}: {} against {}",
                    fine.0,
                    fine.1
                );
            };
            for x in [0.0, -0.0, 1.0, 1.5, -0.5, f32::INFINITY, f32::NEG_INFINITY, f32::MIN_POSITIVE] {
                check(x);
            }
            (0..23).for_each(|k| check(f32::from_bits(1 << k)));
            (1..=2048).for_each(|k| check(f32::from_bits(1.0f32.to_bits() - k)));
            (0..=4096).for_each(|k| check(k as f32 / 4096.0));
            let mut s = 0x2545_f491_4f6c_dd1d_u64;
            for _ in 0..4096 {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                check(f32::from_bits((s >> 32) as u32 & 0x7fff_ffff).min(1.0));
            }
        }
    }

    #[test]
    fn the_short_form_has_the_plain_forms_bits() {
        same_bits_as_plain::<false>();
        same_bits_as_plain::<true>();
    }

    #[test]
    fn edges() {
        for k in [PolyFast::new(0.0).pow(0.0), PolyFine::new(0.0).pow(0.3), PolyWide::new(0.0).pow(0.0)] {
            assert_eq!(k, 1.0);
        }
        assert_eq!(PolyFast::new(1e38).pow(0.9999), 0.0);
        assert_eq!(PolyWide::new(f32::MAX).pow(1.0), 1.0);
        assert_eq!(PolyFine::new(5.0).pow(-0.5), 0.0);
        // 2⁻¹⁴⁹ (the smallest subnormal)^0.5 = 2⁻⁷⁴·⁵: wide gets the subnormal input right.
        let r = PolyWide::new(0.5).pow(f32::from_bits(1));
        assert!((f64::from(r) / 2f64.powf(-74.5) - 1.0).abs() < 1e-7, "{r}");
    }
}
