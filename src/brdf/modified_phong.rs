//! The modified Phong BRDF of Lafortune & Willems (1994), `(n+2)/(2π)·max(R·V, 0)^n`: the
//! energy-normalised form of the classic [`reflection::phong`](super::super::reflection::phong)
//! lobe, as in Mitsuba 0.6's `phong` plugin.

use super::super::real::{Real, Vec3, consts};
use super::hemisphere::both_above;
use super::power::lobe_pow;

/// The normalisation constant of the modified Phong lobe: `(n+2)/(2π)`.
///
/// `∫_Ω (R·V)^n (N·L) dω_L = 2π/(n+2)` when `V = N` (then `R·V = N·L = cos θ` and the
/// integral is `2π∫₀^{π/2} cosⁿ⁺¹θ sin θ dθ`), so dividing by it makes the albedo at normal
/// incidence exactly 1; elsewhere the lobe is cut by the horizon and reflects less.
///
/// `n`: the shininess, finite, ≥ 0 (negative read as 0). `n = 0` gives `1/π`.
///
/// ```
/// use phong::brdf::modified_phong_normalization;
/// // n = 0: 2/(2π) = 1/π; n = 8: 10/(2π) = 1.59155
/// assert!((modified_phong_normalization(0.0) - 0.3183099).abs() < 1e-7);
/// assert!((modified_phong_normalization(8.0) - 1.5915494).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn modified_phong_normalization(shininess: Real) -> Real {
    (shininess.max(0.0) + 2.0) * (0.5 * consts::FRAC_1_PI)
}

/// The modified Phong BRDF per unit specular reflectance:
/// `f_r = (n+2)/(2π)·max(R·V, 0)^n` (sr⁻¹), with `R = 2(N·L)N − L`
/// (so `R·V = 2(N·L)(N·V) − L·V`, the form evaluated).
///
/// Lafortune & Willems, "Using the modified Phong reflectance model for physically based
/// rendering" (1994); the formula of Mitsuba 0.6's `phong` plugin and tf-graphics'
/// `reflectance.phong`. Multiply by `ks`. Relation to the classic term: `f_r =
/// (n+2)/(2π)·phong(N, L, V, n)` where both directions are above the surface; the classic
/// term's `N·L` gate becomes a gate on both directions. Read as a BRDF, the classic
/// formula (radiance `= ks·(R·V)^n` per unit irradiance from a light) is
/// `ks·(R·V)^n/(N·L)`, which is neither reciprocal nor energy-conserving; the
/// *modified* model drops the `1/(N·L)` (the rendering integral's `N·L` now multiplies
/// the lobe) and divides by the lobe's integral.
///
/// - `n`: unit normal; `l`, `v`: unit directions away from the surface; `shininess`:
///   finite, ≥ 0 (negative read as 0).
/// - Output ≥ 0, peak `(n+2)/(2π)` at `V = R`. 0 unless `N·L > 0` and `N·V > 0`.
/// - Symmetric: `R_L·V = 2(N·L)(N·V) − L·V = R_V·L`, so `f_r(L, V) = f_r(V, L)`.
/// - `n = 0`: `1/π` over the whole upper hemisphere (`0^0 = 1`, as the classic term;
///   Mitsuba instead gives 0 where `R·V ≤ 0`, a set that has measure zero for `n > 0`).
/// - Directional albedo `≤ 1`, = 1 at `V = N`. Sample it with
///   [`sample_modified_phong`](super::sample_modified_phong).
///
/// ```
/// use phong::brdf::modified_phong;
/// use glam::Vec3;
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// // V on the mirror direction: the peak (n+2)/(2π) = 12/(2π) = 1.909859 at n = 10.
/// let peak = modified_phong(Vec3::Z, l, Vec3::new(-0.6, 0.0, 0.8), 10.0);
/// assert!((peak - 1.909859).abs() < 1e-5);
/// // V = N: R·V = 0.8, n = 2: 4/(2π)·0.64 = 0.407437
/// assert!((modified_phong(Vec3::Z, l, Vec3::Z, 2.0) - 0.407437).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn modified_phong(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    match both_above(n, l, v) {
        Some((n_dot_l, n_dot_v)) => {
            modified_phong_normalization(shininess) * lobe_pow(mirror_cosine(l, v, n_dot_l, n_dot_v), shininess)
        }
        None => 0.0,
    }
}

/// `R·V = R_V·L = 2(N·L)(N·V) − L·V`, the cosine between one direction and the mirror
/// image of the other.
///
/// Written symmetrically so that swapping `L` and `V` gives the same bits (`(N·L)(N·V)` and
/// `L·V` are commutative products): reciprocity holds exactly, not just to rounding, and
/// the BRDF and its pdf (which mirrors `V` instead of `L`) read the very same cosine, so
/// the pdf cannot be 0 where `f_r` is not.
#[inline(always)]
pub(super) fn mirror_cosine(l: Vec3, v: Vec3, n_dot_l: Real, n_dot_v: Real) -> Real {
    2.0 * (n_dot_l * n_dot_v) - l.dot(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        let l = Vec3::new(0.0, 0.6, 0.8);
        // V = L: R·V = 0.64 − 0.36 = 0.28; n = 1: 3/(2π)·0.28 = 0.13369015
        let t = modified_phong(Vec3::Z, l, l, 1.0);
        assert!((t - 0.133_690_15).abs() < 1e-6, "{t}");
        // n = 0: 1/π even where R·V < 0 (V = (0, 0.8, 0.6): R·V = −0.48 + 0.48 = 0 → use
        // V = (0, 0.96, 0.28): R·V = −0.576 + 0.224 < 0).
        assert_eq!(modified_phong(Vec3::Z, l, Vec3::new(0.0, 0.96, 0.28), 0.0), consts::FRAC_1_PI);
        assert_eq!(modified_phong(Vec3::Z, l, Vec3::new(0.0, 0.96, 0.28), 1.0), 0.0);
        // V below the surface, L on the mirror of V: still 0.
        assert_eq!(modified_phong(Vec3::Z, l, Vec3::new(0.0, -0.6, -0.8), 1.0), 0.0);
    }
}
