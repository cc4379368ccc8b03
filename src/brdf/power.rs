//! The one gate through which every lobe power `x^n` of this module goes.
//!
//! Today it calls the crate's `powf` shim (`std` or `libm`). Keeping every `x^n` of the
//! BRDFs *and* of their pdfs behind this single private function means that `f_r` and the
//! pdf of a lobe always round the same way (so `pdf > 0` wherever `f_r > 0`, even where the
//! power underflows), and that the lobes can be routed through the crate's power kernels
//! by changing this one function.

use super::super::real::Real;
use crate::math;

/// `clamp(base, 0, 1)^n` with `0^0 = 1` and negative `n` read as 0.
///
/// The clamp makes the result a value in [0, 1] for every finite base; `x^n` for `n > 0`
/// and `x ∈ [0, 1]` never overflows and underflows smoothly to 0. NaN in `base` gives NaN
/// for `n > 0` and 1 for `n = 0` (IEEE `pow(NaN, 0) = 1`); the callers gate on their
/// dot products first, so a NaN direction never reaches here.
#[inline(always)]
pub(super) fn lobe_pow(base: Real, n: Real) -> Real {
    let x = base.clamp(0.0, 1.0);
    if n > 0.0 { math::powf(x, n) } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        assert_eq!(lobe_pow(0.5, 2.0), 0.25);
        assert_eq!(lobe_pow(0.0, 0.0), 1.0); // 0^0 = 1
        assert_eq!(lobe_pow(-0.5, 0.0), 1.0); // clamped to 0, then 0^0
        assert_eq!(lobe_pow(-0.5, 3.0), 0.0); // clamped to 0
        assert_eq!(lobe_pow(2.0, 3.0), 1.0); // clamped to 1
        assert_eq!(lobe_pow(0.3, -1.0), 1.0); // negative n read as 0
    }
}
