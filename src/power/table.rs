//! A 256-interval table of `x^n` with linear interpolation, as Mesa's fixed-function
//! lighting did: a comparison point, never chosen by [`Precision`](super::Precision).

use super::{LANES, PowerKernel, clamp_unit, mad, sanitize_exponent};
use crate::math;

/// Intervals over `[0, 1]`.
const SIZE: usize = 256;
/// `1.5·2²³`: adding it rounds to an integer held in the low mantissa bits.
const MAGIC: f32 = 12_582_912.0;

/// `x^n` from a table of `x_i^n` at `x_i = i/256`, `i = 0..=256`, linearly interpolated.
///
/// Like the shininess table of Mesa's old software fixed-function path (256 entries,
/// rebuilt per exponent, interpolated between them). The table holds `x_i^n` computed by
/// f32 `powf` (no f64 at run time); between the nodes the error is the interpolation error
/// `≈ h²/8·n(n−1)·x^(n−2)` with `h = 1/256`, which explodes for sharp highlights: the
/// whole lobe of `n = 1000` lies within 4 intervals of 1.
///
/// Measured worst relative error (floor `2⁻¹⁴`), over the sweep: 0.999 at `n = ½` (x → 0,
/// the chord of `√x` over the first interval), 1.8e-3 at `n = 5`, 6.9e-3 at `n = 50`, 0.60
/// at `n = 500`, 4.0 at `n = 1000` (x ≈ 0.993103, where the chord lies far above the
/// curve); exact for `n = 1`. See
/// `docs/accuracy.md`. `x = 0 → 0^n`, `x ≥ 1 → 1`, `n = 0 → 1`. Costs a gather per lane.
///
/// ```
/// use phong::power::{PowerKernel, Table};
/// let t = Table::new(2.0);
/// assert_eq!(t.pow(0.5), 0.25); // a node: 128/256
/// // Between nodes 0 and 1/256 the chord of x² is x/256: at x = 1/512 it gives 2⁻¹⁷, not 2⁻¹⁸.
/// assert_eq!(t.pow(1.0 / 512.0), 1.0 / 131_072.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Table {
    n: f32,
    tab: [f32; SIZE + 1],
}

impl Table {
    /// The table for exponent `n` (read as `clamp(n, 0, f32::MAX)`, NaN as 0): 257 f32
    /// powers, once per material.
    ///
    /// ```
    /// use phong::power::{PowerKernel, Table};
    /// assert_eq!(Table::new(3.0).exponent(), 3.0);
    /// ```
    #[must_use]
    pub fn new(n: f32) -> Table {
        let n = sanitize_exponent(n);
        let mut tab = [0.0_f32; SIZE + 1];
        for (i, t) in tab.iter_mut().enumerate() {
            // `i/256` is exact in f32; the node is f32 `powf` (within an ulp or so of the
            // exact power, far below the interpolation error between nodes), so building
            // the table needs no f64 on an f32 target.
            #[allow(clippy::cast_precision_loss, reason = "i ≤ 256 is exact in f32")]
            let x = i as f32 / SIZE as f32;
            *t = if n > 0.0 { math::powf(x, n) } else { 1.0 };
        }
        Table { n, tab }
    }
}

impl PowerKernel for Table {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "table"
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs.iter_mut() {
            let f = clamp_unit(*x) * SIZE as f32; // ∈ [0, 256], exact (power-of-two scale)
            let t = f + MAGIC;
            let r = t - MAGIC; // round(f)
            let k = t.to_bits().wrapping_sub(MAGIC.to_bits());
            // floor(f): step back where rounding went up; the last interval also takes f = 256.
            let (k, r) = if r > f { (k.wrapping_sub(1), r - 1.0) } else { (k, r) };
            let (k, r) = if k >= SIZE as u32 { (SIZE as u32 - 1, SIZE as f32 - 1.0) } else { (k, r) };
            let k = k as usize;
            let (a, b) = (self.tab[k], self.tab[k + 1]);
            *x = mad::<FMA>(f - r, b - a, a);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodes_are_the_powers_and_ends_are_exact() {
        let t = Table::new(4.0);
        assert_eq!(t.pow(0.25), 1.0 / 256.0); // node 64: 0.25⁴
        assert_eq!(t.pow(1.0), 1.0);
        assert_eq!(t.pow(0.0), 0.0);
        assert_eq!(Table::new(0.0).pow(0.0), 1.0);
        // Halfway between nodes 255/256 and 1 for n = 1: linear is exact.
        assert_eq!(Table::new(1.0).pow(511.0 / 512.0), 511.0 / 512.0);
    }
}
