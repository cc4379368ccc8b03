//! Phong's specular lobe, `(R·V)^n` (Phong 1975).

use super::super::real::{Real, Vec3};
use super::lobe::{lobe_power, nan_if_any};

/// Phong's specular term `max(R·V, 0)^n`, with `R = 2(N·L)N − L` the mirror of `L`.
///
/// This is the *reflection model* of Phong (1975); *Phong shading*, the interpolation of
/// normals across a face, is a different thing (see the [module docs](super)).
///
/// - `n`: unit normal; `l`: unit direction toward the light; `v`: unit direction toward
///   the viewer; `shininess`: the exponent `n` ≥ 0 (1 to a few hundred in practice).
///   `R` equals glam's `(-l).reflect(n)`: glam's `reflect` takes the *incident*
///   direction, which points toward the surface.
///
/// Output in [0, 1]; 1 when `V = R` (the eye on the mirror direction).
/// - 0 wherever `N·L ≤ 0` (no highlight on the unlit side).
/// - `shininess = 0` gives 1 over the whole lit side (`0^0 = 1`).
/// - `L = −V` is well defined here (`R·V = 1 − 2(N·L)²`); huge `n` underflows to 0
///   smoothly off the peak and stays exactly 1 on it.
/// - For a highlight of about the same size as [`blinn_phong`](super::blinn_phong) with
///   exponent `n_B`, use `n ≈ n_B / 4`: near the peak the angle between `R` and `V` is
///   twice the angle between `N` and `H`.
/// - Non-unit inputs are evaluated as written and clamped; overflow gives 0, never NaN.
///   NaN: see the [module docs](super).
///
/// ```
/// use phong::reflection::phong;
/// use glam::Vec3;
/// // Light 60° to one side, viewer on the mirror direction: the peak.
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// let r = Vec3::new(-0.6, 0.0, 0.8);
/// assert_eq!(phong(Vec3::Z, l, r, 10.0), 1.0);
/// // Viewer straight above: R·V = 0.8, so the term is 0.8² = 0.64 at n = 2.
/// assert!((phong(Vec3::Z, l, Vec3::Z, 2.0) - 0.64).abs() < 1e-6);
/// // Light below the horizon: nothing, whatever the viewer.
/// assert_eq!(phong(Vec3::Z, Vec3::new(0.6, 0.0, -0.8), r, 10.0), 0.0);
/// ```
#[inline]
#[must_use]
pub fn phong(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    let n_dot_l = n.dot(l);
    if n_dot_l <= 0.0 {
        return 0.0;
    }
    let s = phong_lit(n, l, v, n_dot_l, shininess);
    if s.is_nan() { nan_if_any(&[n, l, v, Vec3::splat(shininess)], 0.0) } else { s }
}

/// The Phong lobe where `N·L = n_dot_l > 0` is already known (the gate passed).
#[inline(always)]
pub(crate) fn phong_lit(n: Vec3, l: Vec3, v: Vec3, n_dot_l: Real, shininess: Real) -> Real {
    // R = 2(N·L)N − L, written out to reuse N·L (glam's reflect would recompute it).
    let r = n * (2.0 * n_dot_l) - l;
    lobe_power(r.dot(v), shininess)
}

// Hand-worked cases: exact values, or within a few ulps where `powf` rounds.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        let l = Vec3::new(0.0, 0.6, 0.8);
        // R = 2·0.8·(0,0,1) − (0,0.6,0.8) = (0, −0.6, 0.8).
        assert_eq!(phong(Vec3::Z, l, Vec3::new(0.0, -0.6, 0.8), 50.0), 1.0);
        // V = L: R·V = −0.36 + 0.64 = 0.28; n = 1 → 0.28.
        let t = phong(Vec3::Z, l, l, 1.0);
        assert!((t - 0.28).abs() <= 2.0 * Real::EPSILON, "{t}");
        // V ⟂ R: zero.
        assert_eq!(phong(Vec3::Z, l, Vec3::X, 1.0), 0.0);
        // n = 0 on the lit side: 1 even where R·V < 0.
        assert_eq!(phong(Vec3::Z, l, Vec3::new(0.0, 0.6, -0.8), 0.0), 1.0);
    }

    #[test]
    fn opposite_viewer_and_grazing_light() {
        // L = −V with N·L = 0.8: R·V = 1 − 2·0.64 < 0 → 0.
        let l = Vec3::new(0.0, 0.6, 0.8);
        assert_eq!(phong(Vec3::Z, l, -l, 8.0), 0.0);
        // Grazing light N·L = 0: gated.
        assert_eq!(phong(Vec3::Z, Vec3::X, Vec3::NEG_X, 1.0), 0.0);
    }

    #[test]
    fn matches_glam_reflect_of_the_incident_direction() {
        let n = Vec3::new(0.0, 0.6, 0.8);
        let l = Vec3::new(0.48, 0.6, 0.64);
        let r = (-l).reflect(n);
        assert!((phong(n, l, r, 1.0) - 1.0).abs() <= 4.0 * Real::EPSILON);
    }
}
