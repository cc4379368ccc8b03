//! The energy-normalised Blinn-Phong BRDF, `C(n)·max(N·H, 0)^n`, with Giesen's exact
//! normalisation and the common `(n+8)/(8π)` approximation: the physically based form of
//! the classic [`reflection::blinn_phong`](super::super::reflection::blinn_phong) lobe.

use super::super::direction::length_and_unit;
use super::super::real::{Real, Vec3, consts};
use super::hemisphere::both_above;
use super::power::lobe_pow;
use crate::math;

/// Which normalisation constant `C(n)` multiplies the Blinn-Phong lobe `max(N·H, 0)^n`.
///
/// | variant | `C(n)` | `n = 0` | albedo at `V = N` |
/// | --- | --- | --- | --- |
/// | `Exact` | `(n+2)(n+4) / (8π(2^(−n/2) + n))` | `1/π` | exactly 1 |
/// | `Approximate` | `(n+8)/(8π)` | `1/π` | `(n+8)(2^(−n/2)+n)/((n+2)(n+4))`: > 1 for `n > 0`, max 1.0752 at n ≈ 8.8 |
/// | `Microfacet` | `(n+2)/(8π)` | `1/(4π)` | `(2^(−n/2)+n)/(n+4)`: < 1, → 1 as n → ∞ |
///
/// `Exact` is Giesen, "Derivation of Phong and Blinn-Phong BRDF normalization factors"
/// (2009), as tf-graphics' `reflectance.blinn_phong`. `Approximate` is the constant of
/// Akenine-Möller, Haines & Hoffman, *Real-Time Rendering* (3rd ed., 2008): it agrees with
/// `Exact` at `n = 0` and as `n → ∞` (both grow like `n/(8π)`), and overestimates it by
/// `2/(n+6)` asymptotically (up to 7.52 % at n ≈ 8.8, 1.8 % at n = 100), so the lobe reflects up to
/// 7.52 % more energy than it receives. `Microfacet` is three.js's `BRDF_BlinnPhong` (the
/// normalised distribution `D = (n+2)/(2π)·(N·H)^n` times its implicit geometry term
/// `G/(4(N·L)(N·V)) = 1/4`) with the Fresnel term taken as 1 (white specular colour); it
/// loses energy at low `n`.
///
/// ```
/// use phong::brdf::{BlinnPhongNorm, blinn_phong_normalization as c};
/// // n = 0: 1/π for the two energy-normalised constants, 1/(4π) for three.js'.
/// assert_eq!(c(0.0, BlinnPhongNorm::Exact), c(0.0, BlinnPhongNorm::Approximate));
/// assert!((c(0.0, BlinnPhongNorm::Microfacet) - 0.0795775).abs() < 1e-7);
/// // n = 8: exact 10·12/(8π(1/16 + 8)) = 120/202.633 = 0.592204; approximate 16/(8π) = 0.636620 (+7.5 %).
/// assert!((c(8.0, BlinnPhongNorm::Exact) - 0.592204).abs() < 1e-6);
/// assert!((c(8.0, BlinnPhongNorm::Approximate) - 0.636620).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BlinnPhongNorm {
    /// Giesen's exact constant: albedo 1 at normal incidence, ≤ 1 elsewhere. The default.
    #[default]
    Exact,
    /// The real-time approximation `(n+8)/(8π)`: cheaper, up to 7.52 % too bright.
    Approximate,
    /// three.js's microfacet form `(n+2)/(8π)`: albedo < 1, `1/(4π)` at `n = 0`.
    Microfacet,
}

/// The constant `C(n)` of the Blinn-Phong lobe for the chosen normalisation (sr⁻¹).
///
/// `n`: the shininess, finite, ≥ 0 (negative read as 0). The exact constant is evaluated
/// as `(n+2)/(8π) · (n+4)/(2^(−n/2) + n)`, which cannot overflow for any finite `n`
/// (the second factor is in [1, 4]), where the written form's `(n+2)(n+4)` overflows
/// f32 above `n ≈ 1.8·10¹⁹`. See [`BlinnPhongNorm`] for the three constants.
///
/// ```
/// use phong::brdf::{BlinnPhongNorm, blinn_phong_normalization};
/// // n = 2, exact: 4·6/(8π(1/2 + 2)) = 24/(20π) = 0.381972
/// assert!((blinn_phong_normalization(2.0, BlinnPhongNorm::Exact) - 0.381972).abs() < 1e-6);
/// // n = 2, approximate: 10/(8π) = 0.397887
/// assert!((blinn_phong_normalization(2.0, BlinnPhongNorm::Approximate) - 0.397887).abs() < 1e-6);
/// // n = 2, three.js: 4/(8π) = 0.159155
/// assert!((blinn_phong_normalization(2.0, BlinnPhongNorm::Microfacet) - 0.159155).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_normalization(shininess: Real, norm: BlinnPhongNorm) -> Real {
    let n = shininess.max(0.0);
    let inv_8pi = 0.125 * consts::FRAC_1_PI;
    match norm {
        BlinnPhongNorm::Exact => (n + 2.0) * inv_8pi * ((n + 4.0) / (math::exp2(-0.5 * n) + n)),
        BlinnPhongNorm::Approximate => (n + 8.0) * inv_8pi,
        BlinnPhongNorm::Microfacet => (n + 2.0) * inv_8pi,
    }
}

/// The half vector `H = normalize(L + V)`, for directions both above the surface (so
/// `L + V ≠ 0`).
///
/// The crate's scaled normalisation keeps `H` exact in direction even when `‖L + V‖²`
/// would underflow (both directions grazing, on opposite sides). `L + V = V + L` bit for
/// bit, so `f_r` is exactly reciprocal, and the pdf reads the same `N·H` as `f_r`.
#[inline(always)]
pub(super) fn half_vector(l: Vec3, v: Vec3) -> Vec3 {
    length_and_unit(l + v).1
}

/// The normalised Blinn-Phong BRDF per unit specular reflectance:
/// `f_r = C(n)·max(N·H, 0)^n` (sr⁻¹), `H = normalize(L + V)`.
///
/// Multiply by `ks`. Relation to the classic term: `f_r = C(n)·blinn_phong(N, L, V, n)`
/// where both directions are above the surface (see [`BlinnPhongNorm`] for `C(n)`).
///
/// - `n`: unit normal; `l`, `v`: unit directions away from the surface; `shininess`:
///   finite, ≥ 0 (negative read as 0); `norm`: the constant.
/// - Output ≥ 0, peak `C(n)` where `H = N`. 0 unless `N·L > 0` and `N·V > 0`.
/// - Symmetric in `L` and `V` (Helmholtz reciprocity): `H` is.
/// - `n = 0`: `C(0)` over the whole upper hemisphere (`1/π` for `Exact`/`Approximate`).
/// - Sample it with [`sample_blinn_phong`](super::sample_blinn_phong).
///
/// ```
/// use phong::brdf::{BlinnPhongNorm, blinn_phong};
/// use glam::Vec3;
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// // H = N (V the mirror of L): the peak, C(0) = 1/π for n = 0.
/// let f = blinn_phong(Vec3::Z, l, Vec3::new(-0.6, 0.0, 0.8), 0.0, BlinnPhongNorm::Exact);
/// assert!((f - 0.3183099).abs() < 1e-7);
/// // V = L: H = L, N·H = 0.8; n = 2, exact: 0.381972·0.64 = 0.244462
/// let f = blinn_phong(Vec3::Z, l, l, 2.0, BlinnPhongNorm::Exact);
/// assert!((f - 0.244462).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong(n: Vec3, l: Vec3, v: Vec3, shininess: Real, norm: BlinnPhongNorm) -> Real {
    match both_above(n, l, v) {
        Some(_) => blinn_phong_normalization(shininess, norm) * lobe_pow(n.dot(half_vector(l, v)), shininess),
        None => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_by_hand() {
        // n = 0: exact 2·4/(8π·(1 + 0)) = 1/π; approximate 8/(8π) = 1/π.
        for norm in [BlinnPhongNorm::Exact, BlinnPhongNorm::Approximate] {
            let c = blinn_phong_normalization(0.0, norm);
            assert!((c - consts::FRAC_1_PI).abs() <= 2.0 * Real::EPSILON, "{norm:?}: {c}");
        }
        // n = 4, exact: 6·8/(8π(1/4 + 4)) = 48/(34π) = 0.449378
        let c = blinn_phong_normalization(4.0, BlinnPhongNorm::Exact);
        assert!((c - 0.449_378).abs() < 1e-6, "{c}");
        // Huge n: no overflow, ≈ (n+6)/(8π).
        let c = blinn_phong_normalization(1e30, BlinnPhongNorm::Exact);
        assert!(c.is_finite() && (c / (1e30 / (8.0 * consts::PI)) - 1.0).abs() < 1e-5, "{c}");
    }

    #[test]
    fn grazing_opposite_directions_keep_their_half_vector() {
        // L, V grazing on opposite sides: L + V = (0, 0, 2e-20), ‖·‖² underflows in f32,
        // but H = N exactly, so the lobe is at its peak.
        let (l, v) = (Vec3::new(1.0, 0.0, 1e-20), Vec3::new(-1.0, 0.0, 1e-20));
        let f = blinn_phong(Vec3::Z, l, v, 100.0, BlinnPhongNorm::Exact);
        assert_eq!(f, blinn_phong_normalization(100.0, BlinnPhongNorm::Exact));
    }
}
