//! The reference kernel: the maths backend's `powf`.

use super::{LANES, PowerKernel, clamp_unit, sanitize_exponent};
use crate::math;

/// `clamp(x, 0, 1)^n` by the backend's `powf` (std or libm): the default and the reference.
///
/// Formula: `x^n = powf(x, n)`, with `0^0 = 1` (IEEE `pow`). Error: ≤ 1 ulp (measured
/// worst over the sweep of the [module docs](super): 0.54 ulp at `n = 1000`, `x ≈ 0.94472`,
/// with std on x86-64 glibc; libm's `powf` may differ from std's by an ulp). Behaviour: `x` clamped, `n = 0 → 1`,
/// huge `n` → 0 below 1 and 1 at 1. Not vectorised: the batch path calls `powf` per lane.
///
/// ```
/// use phong::power::{Exact, PowerKernel};
/// assert_eq!(Exact::new(3.0).pow(0.5), 0.125); // 0.5³, exact in binary
/// assert_eq!(Exact::new(0.0).pow(0.0), 1.0); // 0^0 = 1
/// assert_eq!(Exact::new(10.0).pow(1.0001), 1.0); // clamped to 1 first
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exact {
    n: f32,
}

impl Exact {
    /// The kernel for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0).
    ///
    /// ```
    /// use phong::power::{Exact, PowerKernel};
    /// assert_eq!(Exact::new(-3.0).exponent(), 0.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> Exact {
        Exact { n: sanitize_exponent(n) }
    }
}

impl PowerKernel for Exact {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "exact"
    }
    #[inline]
    fn pow(&self, x: f32) -> f32 {
        math::powf(clamp_unit(x), self.n)
    }
    #[inline]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs.iter_mut() {
            *x = math::powf(clamp_unit(*x), self.n);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        assert_eq!(Exact::new(2.0).pow(0.75), 0.5625); // 0.75² = 9/16
        assert_eq!(Exact::new(0.5).pow(0.25), 0.5); // √0.25
        assert_eq!(Exact::new(5.0).pow(-1.0), 0.0); // clamped to 0
        assert_eq!(Exact::new(f32::INFINITY).pow(1.0), 1.0);
        assert_eq!(Exact::new(f32::INFINITY).pow(0.999), 0.0);
    }
}
