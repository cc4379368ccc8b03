//! The tolerance table: every tolerance the tests use, each with the reason for its size.
//!
//! `U = 2⁻²⁴` is f32's unit roundoff: one correctly rounded operation has relative error
//! at most `U`. The f64 reference evaluates the same formula on the same (exactly widened)
//! f32 inputs, so its own error (~1e-16) is negligible next to these.

/// f32 unit roundoff, 2⁻²⁴.
pub const U: f64 = f32::EPSILON as f64 / 2.0;

/// A dot product of two vectors of norm ≤ 1: three products and two sums, each rounded,
/// give `|Δ| ≤ γ₃·Σ|aᵢbᵢ| ≤ 3U/(1−3U)`; 4U leaves room for a clamp at 1.
pub const DOT_ABS: f64 = 4.0 * U;

/// Absolute error of the specular base (`R·V` or `N·H`) in f32, for unit inputs.
/// Phong: `N·L` (3U), `R = 2(N·L)N − L` cancels when `2(N·L)Nᵢ ≈ Lᵢ`, leaving ≤ 3U per
/// component on magnitudes ≤ 2, then `R·V` adds 3U·‖R‖: ≤ 12U. Blinn-Phong: `L + V` (U per
/// component, exact relative to ‖L + V‖), `N·s` (3U), `‖s‖²` and the square root (2U),
/// the division (U): ≤ 7U relative to a value ≤ 1. 16U covers both.
pub const BASE_ABS: f64 = 16.0 * U;

/// `powf` in std (glibc) and libm is within 1 ulp; 4U (2 ulp) plus the base error below.
pub const POWF_REL: f64 = 4.0 * U;

/// Where `|N·L| < GATE_BAND` the f32 and f64 gates may disagree (the f32 dot's error is
/// ≤ DOT_ABS), and the lobe jumps there by design: comparisons skip that band.
pub const GATE_BAND: f64 = DOT_ABS;

/// The f32 lobe against the exact lobe `bⁿ` when the f32 base is off by at most `δ`:
/// `x ↦ xⁿ` is monotone on [0, 1], so the lobe lies between `max(b − δ, 0)ⁿ` and
/// `min(b + δ, 1)ⁿ`; the power itself adds `POWF_REL`; the absolute floor `1e-38` covers
/// results that underflow to subnormals, where relative error means nothing.
pub fn lobe_tolerance_with(base: f64, n: f64, delta: f64) -> f64 {
    if n == 0.0 {
        return 0.0; // 0^0 = 1 and x^0 = 1: exact
    }
    let b = base.clamp(0.0, 1.0);
    let (lo, mid, hi) = ((b - delta).max(0.0).powf(n), b.powf(n), (b + delta).min(1.0).powf(n));
    (hi - mid).max(mid - lo) + POWF_REL * hi + 1e-38
}

/// [`lobe_tolerance_with`] for a base error of [`BASE_ABS`].
pub fn lobe_tolerance(base: f64, n: f64) -> f64 {
    lobe_tolerance_with(base, n, BASE_ABS)
}

/// A colour channel of `shade` against the f64 twin, relative to the largest possible
/// channel value `scale = Σ |terms|`: each light adds at most (a few U for the diffuse
/// product and sum) + (its lobe's error × ks × colour), so the per-light error is bounded
/// by `8U·scale` plus the lobe term, which `shade_tolerance` adds per light.
pub const SHADE_REL: f64 = 8.0 * U;

/// Sums of several lights in a different order (superposition tests): each addition
/// rounds by U relative to the running sum; 16 lights at most → 16U·Σ|terms|.
pub const SUPERPOSITION_REL: f64 = 16.0 * U;

/// A property that holds up to one rounding of the same inputs in both directions (e.g.
/// monotonicity of `x^n` in `n` under `powf`'s ≤ 1 ulp error): 2 ulp.
pub const MONOTONE_REL: f64 = 4.0 * U;

/// Inside [`phong::Lighting::shade`], `L` (point lights) and `V` (local viewer) are
/// themselves normalised in f32 per point, adding ≤ 3U to each component's direction, so
/// the lobe base can be off by twice [`BASE_ABS`].
pub const SHADE_BASE_ABS: f64 = 2.0 * BASE_ABS;

/// `N·L` inside `shade`: the dot product's [`DOT_ABS`] plus the f32 normalisation of a
/// point light's `L = (p_light − p)/d` (≤ 3U per component, so ≤ 3U·‖N‖ on the dot).
/// It is an *absolute* error: relative to a small `N·L` near the terminator it is large,
/// so the diffuse bound is `kd·I·f·SHADE_DOT_ABS`, not a multiple of the diffuse value.
pub const SHADE_DOT_ABS: f64 = DOT_ABS + 4.0 * U;

/// The batch path against the scalar `shade_with` for one sample, the bound stated in
/// `src/batch/mod.rs` (and checked by `tests/batch_matches_scalar.rs`), relative to the
/// highlight's energy `scale` (`ks · Σ` light colour, plus 1 for the rest): twice the
/// kernel's stated relative error (FMA or not, on either side), plus `(n + 1)·2⁻²⁰` for the
/// few-ulp difference of the batch's `1/‖N‖` carried into a base that `xⁿ` amplifies by
/// `n`, plus `10⁻⁶` absolute for the sum over lights. Shaded spans (`tests/span.rs`) hand
/// their interpolated normals to the batch, so they inherit exactly this bound.
pub fn batch_tolerance(scale: f32, n: f32, kernel_relative: f32) -> f32 {
    scale * (2.0 * kernel_relative + (n + 1.0) * 2f32.powi(-20)) + 1e-6
}
