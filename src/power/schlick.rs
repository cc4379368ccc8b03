//! Schlick's rational substitute for `x^n` (Schlick 1994): a lobe substitute, never chosen.

use super::{LANES, PowerKernel, clamp_unit, sanitize_exponent};

/// Schlick's `x^n ≈ x / (n − n·x + x)`: one division instead of a power.
///
/// Not an approximation of `x^n` in the numerical sense but a different lobe of about the
/// same width near `x = 1` (same value and slope at 1): the tail is much heavier. Measured
/// worst relative error (floor `2⁻¹⁴`) against `x^n`: 1.0 at `n = ½`, 5.3e2 at `n = 5`,
/// 1.4e3 at `n = 50`, 1.5e3 at `n = 1000` (x ≈ 0.990343, where `x^n` has fallen to `2⁻¹⁴`
/// but Schlick is still near 0.1);
/// see `docs/accuracy.md`. `x = 0 → 0` for `n > 0`, `x = 1 → 1`, `n = 0 → 1`; the
/// denominator `n(1 − x) + x` is positive on `(0, 1]`, so no NaN and no sign change.
///
/// ```
/// use phong::power::{PowerKernel, Schlick};
/// // n = 1: x / (1 − x + x) = x, exact.
/// assert_eq!(Schlick::new(1.0).pow(0.3), 0.3);
/// // n = 3, x = 0.5: 0.5 / (3 − 1.5 + 0.5) = 0.25 (x³ would be 0.125).
/// assert_eq!(Schlick::new(3.0).pow(0.5), 0.25);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schlick {
    n: f32,
}

impl Schlick {
    /// The substitute for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{PowerKernel, Schlick};
    /// assert_eq!(Schlick::new(10.0).exponent(), 10.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> Schlick {
        Schlick { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for Schlick {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "schlick"
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        let n = self.n;
        for x in xs.iter_mut() {
            let c = clamp_unit(*x);
            // n − n·x computed as n·(1 − x): 1 − x is exact near 1, where it matters.
            let s = c / (n * (1.0 - c) + c);
            *x = if n > 0.0 { s } else { 1.0 };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        assert_eq!(Schlick::new(4.0).pow(1.0), 1.0);
        assert_eq!(Schlick::new(4.0).pow(0.0), 0.0);
        assert_eq!(Schlick::new(0.0).pow(0.0), 1.0); // would be 0/0 without the n = 0 case
        // n = 9, x = 0.75: 0.75 / (9·0.25 + 0.75) = 0.75 / 3 = 0.25.
        assert_eq!(Schlick::new(9.0).pow(0.75), 0.25);
        assert_eq!(Schlick::new(f32::MAX).pow(0.5), 0.5 / (f32::MAX * 0.5));
    }
}
