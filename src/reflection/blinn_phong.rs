//! Blinn's half-vector lobe, `(N·H)^n` (Blinn 1977): the form most course notes write.

use super::super::real::{Real, Vec3};
use super::lobe::{lobe_power, nan_if_any};
use crate::math;

/// Below this, `‖L + V‖²` may have lost bits to underflow: take the scaled path.
const TINY: Real = Real::MIN_POSITIVE / Real::EPSILON;

/// The Blinn-Phong specular term `max(N·H, 0)^n`, with `H = normalize(L + V)`.
///
/// This is the formula many course notes write under Phong's name; strictly it is
/// Blinn's 1977 variant of [`phong`](super::phong). It is also what OpenGL's fixed
/// function computes. For a highlight of about the same size, its exponent must be about
/// four times Phong's.
///
/// - `n`: unit normal; `l`: unit direction toward the light; `v`: unit direction toward
///   the viewer; `shininess`: the exponent `n` ≥ 0.
///
/// Output in [0, 1]; 1 when `H = N` (the eye exactly on the mirror direction).
/// - 0 wherever `N·L ≤ 0` (no highlight on the unlit side).
/// - `shininess = 0` gives 1 over the whole lit side (`0^0 = 1`).
/// - `L = −V`: `H` is undefined, the result is 0 for `n > 0` (1 for `n = 0`), never NaN.
///   Near it, `N·H = (N·L + N·V) / ‖L + V‖` is computed from `L + V` directly, scaled
///   when `‖L + V‖` is too small to square, so any `L ≠ −V` gets its true half vector.
/// - Symmetric in `L` and `V` on the lit side.
/// - Non-unit inputs are evaluated as written and clamped; overflow gives 0, never NaN.
///   NaN: see the [module docs](super).
///
/// ```
/// use phong::reflection::blinn_phong;
/// use glam::Vec3;
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// // Viewer on the mirror direction: H = N, the peak.
/// assert_eq!(blinn_phong(Vec3::Z, l, Vec3::new(-0.6, 0.0, 0.8), 50.0), 1.0);
/// // Viewer = light: H = L, so N·H = 0.8 and n = 2 gives 0.64.
/// assert!((blinn_phong(Vec3::Z, l, l, 2.0) - 0.64).abs() < 1e-6);
/// // Light exactly opposite the viewer: H undefined → 0.
/// assert_eq!(blinn_phong(Vec3::Z, l, -l, 10.0), 0.0);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    if n.dot(l) <= 0.0 {
        return 0.0;
    }
    let s = blinn_phong_lit(n, l, v, shininess);
    if s.is_nan() { nan_if_any(&[n, l, v, Vec3::splat(shininess)], 0.0) } else { s }
}

/// The Blinn-Phong lobe where `N·L > 0` is already known (the gate passed).
#[inline(always)]
pub(crate) fn blinn_phong_lit(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    // N·H = N·(L + V) / ‖L + V‖: one division, no normalised H needed.
    let s = l + v;
    let len2 = s.length_squared();
    let cos = if (TINY..Real::INFINITY).contains(&len2) {
        n.dot(s) / math::sqrt(len2)
    } else {
        n_dot_h_scaled(n.x, n.y, n.z, s.x, s.y, s.z)
    };
    lobe_power(cos, shininess)
}

/// `N·normalize(s)` for `s = L + V` whose squared length under- or overflows, is zero
/// (`L = −V`: returns 0, so the lobe is `0^n`) or is NaN (NaN in `s` or `N`: NaN).
///
/// Takes components, not `Vec3`s, so that the inlined hot path keeps its vectors in
/// registers (see `direction.rs`).
#[cold]
#[inline(never)]
fn n_dot_h_scaled(nx: Real, ny: Real, nz: Real, sx: Real, sy: Real, sz: Real) -> Real {
    let (n, s) = (Vec3::new(nx, ny, nz), Vec3::new(sx, sy, sz));
    // A NaN normal must show even where H is undefined (L = −V gives 0 below).
    if s.is_nan() || n.is_nan() {
        return Real::NAN;
    }
    let m = s.abs().max_element();
    if m == 0.0 {
        return 0.0;
    }
    let t = s / m; // largest component exactly ±1: ‖t‖² in [1, 3]
    n.dot(t) / math::sqrt(t.length_squared())
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        // L = (0, 0.6, 0.8), V = (0, 0, 1): L + V = (0, 0.6, 1.8), ‖·‖² = 3.6,
        // N·H = 1.8 / √3.6 = 3/√10 ≈ 0.948683; n = 2 → 0.9 exactly in real arithmetic.
        let t = blinn_phong(Vec3::Z, Vec3::new(0.0, 0.6, 0.8), Vec3::Z, 2.0);
        assert!((t - 0.9).abs() <= 4.0 * Real::EPSILON, "{t}");
        // n = 0: 1 everywhere lit, including L = −V.
        let l = Vec3::new(0.0, 0.6, 0.8);
        assert_eq!(blinn_phong(Vec3::Z, l, -l, 0.0), 1.0);
        assert_eq!(blinn_phong(Vec3::Z, l, -l, 1.0), 0.0);
    }

    #[test]
    fn nearly_opposite_light_and_viewer_get_their_true_half_vector() {
        // L + V = (ε, 0, 0) with ε = 2^-100: ‖L + V‖² underflows in f32, but H = X.
        let eps = 1.0 / (1u128 << 100) as Real; // exact: a power of two
        let l = Vec3::new(0.0, 0.6, 0.8);
        let v = Vec3::new(eps, -0.6, -0.8);
        assert_eq!(blinn_phong(Vec3::new(0.6, 0.0, 0.8), l, v, 1.0), 0.6);
    }

    #[test]
    fn gate_at_grazing_light() {
        assert_eq!(blinn_phong(Vec3::Z, Vec3::X, Vec3::Z, 1.0), 0.0);
        assert!(blinn_phong(Vec3::Z, Vec3::new(1.0, 0.0, 1e-6), Vec3::Z, 1.0) > 0.0);
    }
}
