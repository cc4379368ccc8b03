//! Importance sampling of the two glossy lobes, and their pdfs: the modified Phong lobe
//! about the mirror direction, and the Blinn-Phong lobe through its half vector.

use super::super::direction::length_and_unit;
use super::super::real::{Real, Vec3, consts};
use super::hemisphere::{both_above, is_positive, not_underflowed, positive_product};
use super::modified_phong::mirror_cosine;
use super::power::lobe_pow;
use super::sampling::{Sample, power_cosine_direction};

/// `(m+1)/(2π)`: the constant that makes `cos^m α` a density over a hemisphere.
#[inline(always)]
fn power_cosine_constant(m: Real) -> Real {
    (m + 1.0) * (0.5 * consts::FRAC_1_PI)
}

/// The density of [`sample_modified_phong`] at `L` (sr⁻¹).
///
/// `pdf(L) = (n+1)/(2π)·max(R_V·L, 0)^n` with `R_V = 2(N·V)N − V`, where `N·L > 0` and
/// `N·V > 0`; 0 elsewhere. For `n = 0` the lobe is constant on the upper hemisphere, which
/// the sampler then covers uniformly: `pdf = 1/(2π)`.
///
/// - `n`: unit normal; `l`, `v`: unit directions away from the surface; `shininess`:
///   finite, ≥ 0 (negative read as 0).
/// - Output ≥ 0; > 0 wherever [`modified_phong`](super::modified_phong) is > 0 (both read
///   the same cosine through the same power, and a product that would underflow to 0 is
///   returned as the least positive float). It integrates over the upper hemisphere to
///   the probability that the sampler returns `Some`: 1 when `V = N`, less where the lobe
///   about `R_V` dips below the horizon.
///
/// ```
/// use phong::brdf::modified_phong_pdf;
/// use glam::Vec3;
/// // V = N: R_V = N. L with N·L = 0.8, n = 2: 3/(2π)·0.64 = 0.305577
/// let p = modified_phong_pdf(Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::Z, 2.0);
/// assert!((p - 0.305577).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn modified_phong_pdf(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    let Some((n_dot_l, n_dot_v)) = both_above(n, l, v) else { return 0.0 };
    let m = shininess.max(0.0);
    if m > 0.0 {
        positive_product(power_cosine_constant(m), lobe_pow(mirror_cosine(l, v, n_dot_l, n_dot_v), m))
    } else {
        0.5 * consts::FRAC_1_PI
    }
}

/// A direction `L` for the modified Phong lobe seen from `V`, from two uniforms in [0, 1).
///
/// `L` is drawn about the mirror direction `R_V = 2(N·V)N − V` with density
/// `(n+1)/(2π)·cos^n α` (`α` the angle to `R_V`), by inverting the CDF of `cos α`:
/// `cos α = (1 − u₀)^(1/(n+1))`, `φ = 2πu₁` (Lafortune & Willems 1994; Mitsuba 0.6's
/// `phong` plugin samples the same density). The frame about `R_V` is Duff et al.'s
/// (2017). For `n = 0` the lobe is `1/π` on the whole upper hemisphere and `L` is drawn
/// uniformly there instead. The sample's weight `f_r·(N·L)/pdf` is
/// `(n+2)/(n+1)·(N·L) ≤ 2`.
///
/// - `n`: unit normal; `v`: unit direction toward the viewer; `shininess`: finite, ≥ 0;
///   `u`: two independent uniforms in [0, 1) (the caller's random source).
/// - Output: `Some(Sample)` with a unit direction strictly above the surface and
///   `pdf = modified_phong_pdf(n, direction, v, shininess) > 0`; `None` when `N·V ≤ 0` or
///   the drawn direction is at or below the horizon (part of the lobe about `R_V` lies
///   there when `V` is away from `N`; such a sample carries no energy, `f_r = 0`).
///
/// ```
/// use phong::brdf::sample_modified_phong;
/// use glam::Vec3;
/// let v = Vec3::new(0.6, 0.0, 0.8);
/// // u₀ = 0 gives the lobe's axis: the mirror direction (−0.6, 0, 0.8).
/// let s = sample_modified_phong(Vec3::Z, v, 10.0, [0.0, 0.0]).unwrap();
/// assert!((s.direction - Vec3::new(-0.6, 0.0, 0.8)).length() < 1e-6);
/// // ... with density (n+1)/(2π) = 11/(2π) = 1.750704
/// assert!((s.pdf - 1.750704).abs() < 1e-4);
/// ```
#[inline]
#[must_use]
pub fn sample_modified_phong(n: Vec3, v: Vec3, shininess: Real, u: [Real; 2]) -> Option<Sample> {
    let n_dot_v = n.dot(v);
    if !is_positive(n_dot_v) {
        return None;
    }
    let m = shininess.max(0.0);
    let axis = if m > 0.0 { n * (2.0 * n_dot_v) - v } else { n };
    let direction = power_cosine_direction(axis, m, u);
    let pdf = modified_phong_pdf(n, direction, v, m);
    if pdf > 0.0 { Some(Sample { direction, pdf }) } else { None }
}

/// The density of [`sample_blinn_phong`] at `L` (sr⁻¹).
///
/// `pdf(L) = (n+1)/(2π)·max(N·H, 0)^n / (4·(V·H))` with `H = normalize(L + V)`, where
/// `N·L > 0` and `N·V > 0`; 0 elsewhere. The first factor is the density of `H`, the
/// second the Jacobian `dω_H/dω_L = 1/(4 V·H)` of the reflection `L = 2(V·H)H − V`.
/// `V·H` is evaluated as `‖L + V‖/2` (equal for unit `L`, `V`), which does not cancel
/// for grazing `L ≈ −V` as the dot product does.
///
/// - `n`: unit normal; `l`, `v`: unit directions away from the surface; `shininess`:
///   finite, ≥ 0 (negative read as 0).
/// - Output ≥ 0; > 0 wherever [`blinn_phong`](super::blinn_phong) is > 0 (the same `N·H`
///   through the same power; no underflow to 0, no cancelling `V·H`). It integrates
///   over the upper hemisphere to the probability that the sampler returns `Some`
///   (`1 − 2^(−(n+1)/2)` at `V = N`: the half vectors more than 45° from `N` reflect `V`
///   below the horizon).
///
/// ```
/// use phong::brdf::blinn_phong_pdf;
/// use glam::Vec3;
/// // L = V = N: H = N, V·H = 1; n = 3: 4/(2π)/4 = 1/(2π) = 0.159155
/// assert!((blinn_phong_pdf(Vec3::Z, Vec3::Z, Vec3::Z, 3.0) - 0.159155).abs() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn blinn_phong_pdf(n: Vec3, l: Vec3, v: Vec3, shininess: Real) -> Real {
    if both_above(n, l, v).is_none() {
        return 0.0;
    }
    let m = shininess.max(0.0);
    // V·H = (1 + L·V)/‖L + V‖ = ‖L + V‖/2 for unit L, V: positive whenever H exists. The dot
    // product `v.dot(h)` cancels for grazing L ≈ −V and rounded to ≤ 0 there, which made
    // the pdf 0 where f_r (through N·H) is not.
    let (len, h) = length_and_unit(l + v);
    let v_dot_h = 0.5 * len;
    if !is_positive(v_dot_h) {
        return 0.0;
    }
    // (c·x^n)/(4 V·H) in this order: c/(4 V·H) first would be ∞ for a tiny V·H, and ∞·0 NaN
    // where x^n underflows.
    let power = lobe_pow(n.dot(h), m);
    not_underflowed(power_cosine_constant(m) * power / (4.0 * v_dot_h), power)
}

/// A direction `L` for the Blinn-Phong lobe seen from `V`, from two uniforms in [0, 1).
///
/// The half vector `H` is drawn about `N` with density `(n+1)/(2π)·(N·H)^n`
/// (`cos θ_H = (1 − u₀)^(1/(n+1))`, `φ = 2πu₁`, frame of Duff et al. 2017) and `V` is
/// reflected about it, `L = 2(V·H)H − V`; the density of `L` is that of `H` times
/// `1/(4 V·H)` (Walter et al. 2007, eq. 14; Ashikhmin & Shirley 2000). Valid for every
/// normalisation of [`BlinnPhongNorm`](super::BlinnPhongNorm): they only scale `f_r`.
///
/// - `n`: unit normal; `v`: unit direction toward the viewer; `shininess`: finite, ≥ 0;
///   `u`: two independent uniforms in [0, 1).
/// - Output: `Some(Sample)` with a unit direction strictly above the surface and
///   `pdf = blinn_phong_pdf(n, direction, v, shininess) > 0`; `None` when `N·V ≤ 0`, or
///   when `H` reflects `V` to or below the horizon (or `V·H ≤ 0`): those directions carry
///   no energy.
///
/// ```
/// use phong::brdf::sample_blinn_phong;
/// use glam::Vec3;
/// let v = Vec3::new(0.6, 0.0, 0.8);
/// // u₀ = 0 gives H = N, so L is the mirror of V.
/// let s = sample_blinn_phong(Vec3::Z, v, 20.0, [0.0, 0.5]).unwrap();
/// assert!((s.direction - Vec3::new(-0.6, 0.0, 0.8)).length() < 1e-6);
/// // pdf = (n+1)/(2π)/(4·V·H) = 21/(2π)/3.2 = 1.044454
/// assert!((s.pdf - 1.044454).abs() < 1e-4);
/// ```
#[inline]
#[must_use]
pub fn sample_blinn_phong(n: Vec3, v: Vec3, shininess: Real, u: [Real; 2]) -> Option<Sample> {
    if !is_positive(n.dot(v)) {
        return None;
    }
    let m = shininess.max(0.0);
    let h = power_cosine_direction(n, m, u);
    let v_dot_h = v.dot(h);
    if !is_positive(v_dot_h) {
        return None;
    }
    let direction = h * (2.0 * v_dot_h) - v;
    let pdf = blinn_phong_pdf(n, direction, v, m);
    if pdf > 0.0 { Some(Sample { direction, pdf }) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_worked() {
        // Phong at n = 0: uniform about N, pdf 1/(2π), even for a tilted viewer.
        let v = Vec3::new(0.0, 0.96, 0.28);
        let s = sample_modified_phong(Vec3::Z, v, 0.0, [0.5, 0.0]).unwrap();
        assert!((s.direction.z - 0.5).abs() < 1e-6, "{s:?}"); // cos θ = 1 − u₀
        assert!((s.pdf - 0.5 * consts::FRAC_1_PI).abs() < 1e-7);
        // Viewer below: no sample.
        assert_eq!(sample_modified_phong(Vec3::Z, -v, 5.0, [0.1, 0.1]), None);
        assert_eq!(sample_blinn_phong(Vec3::Z, -v, 5.0, [0.1, 0.1]), None);
        // Blinn at V = N, θ_H = 60° (n = 1, u₀ = 3/4: cos θ_H = 1/2): L at 120° from N,
        // below the horizon → None.
        assert_eq!(sample_blinn_phong(Vec3::Z, Vec3::Z, 1.0, [0.75, 0.0]), None);
        // θ_H with cos = 0.9 (n = 0, u₀ = 0.1): N·L = 2·0.81 − 1 = 0.62, pdf = 1/(2π)/(4·0.9)
        let s = sample_blinn_phong(Vec3::Z, Vec3::Z, 0.0, [0.1, 0.0]).unwrap();
        assert!((s.direction.z - 0.62).abs() < 1e-6, "{s:?}");
        assert!((s.pdf - 0.5 * consts::FRAC_1_PI / 3.6).abs() < 1e-6, "{s:?}");
    }
}
