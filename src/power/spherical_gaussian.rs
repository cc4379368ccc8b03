//! The spherical-Gaussian substitute `x^n ≈ exp(n·(x − 1))`: a lobe substitute, never chosen.

use super::poly::{EXP2_FINE, exp2_nonpositive};
use super::{LANES, PowerKernel, clamp_unit, sanitize_exponent};

/// `log2 e`: `exp(z) = 2^(z·log2 e)`.
const LOG2_E: f32 = core::f32::consts::LOG2_E;

/// The spherical Gaussian `x^n ≈ e^(n(x − 1))` (from `ln x ≈ x − 1` near 1).
///
/// Agrees with `x^n` to first order at `x = 1`, and is a common stand-in for a Phong lobe
/// (it integrates in closed form). As an approximation of `x^n` it is poor away from the
/// peak: at `x = 0` it gives `e^(−n)`, not 0. The exponential is computed with
/// [`PolyFine`](super::PolyFine)'s `exp2` (2e-7), so the error measured is the
/// substitute's: worst relative error (floor `2⁻¹⁴`) 9.9e3 at `n = ½` (x = 0, where
/// `e^(−½) = 0.61` stands for 0), 1.4 at `n = 50`, 4.8e-2 at `n = 1000`: it improves as
/// the lobe narrows; see `docs/accuracy.md`. `x ≥ 1 → 1`,
/// `n = 0 → 1`, results in `(0, 1]` (0 once they underflow); `1^n = 1` up to `n = f32::MAX`.
///
/// ```
/// use phong::power::{PowerKernel, SphericalGaussian};
/// let g = SphericalGaussian::new(2.0);
/// assert_eq!(g.pow(1.0), 1.0);
/// // x = 0.5: e^(2·(−0.5)) = e^(−1) ≈ 0.367879 (0.5² would be 0.25).
/// assert!((g.pow(0.5) - 0.367_879).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalGaussian {
    n: f32,
}

impl SphericalGaussian {
    /// The substitute for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{PowerKernel, SphericalGaussian};
    /// assert_eq!(SphericalGaussian::new(64.0).exponent(), 64.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> SphericalGaussian {
        SphericalGaussian { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for SphericalGaussian {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "spherical-gaussian"
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        // n·log2 e overflows for n > f32::MAX/log2 e ≈ 2.36e38, and ∞·(1 − 1) would be NaN
        // (and `pow(1)` 0): f32::MAX is as good as ∞ here, since every x < 1 underflows.
        let k = (self.n * LOG2_E).min(f32::MAX);
        for x in xs.iter_mut() {
            // x − 1 ∈ [−1, 0] is exact for x ∈ [½, 1]; k·(x − 1) ≤ 0.
            *x = exp2_nonpositive::<FMA, 5>(k * (clamp_unit(*x) - 1.0), &EXP2_FINE);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        // n·log2(e)·(x − 1) = −1 for n = ln 2, x = 0: 2⁻¹ = 0.5 up to exp2's error.
        let g = SphericalGaussian::new(core::f32::consts::LN_2);
        assert!((g.pow(0.0) - 0.5).abs() < 1e-6, "{}", g.pow(0.0));
        assert_eq!(SphericalGaussian::new(0.0).pow(0.2), 1.0);
        assert_eq!(SphericalGaussian::new(1e6).pow(0.5), 0.0); // underflow
        // n·log2 e overflows f32 here: still 1^n = 1, and 0 below.
        assert_eq!(SphericalGaussian::new(f32::MAX).pow(1.0), 1.0);
        assert_eq!(SphericalGaussian::new(2.4e38).pow(1.0), 1.0);
        assert_eq!(SphericalGaussian::new(f32::MAX).pow(1.0 - f32::EPSILON), 0.0);
    }
}
