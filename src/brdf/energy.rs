//! Energy conservation of a material: `kd + ks ≤ 1` per channel, as a check with a clear
//! error, or as a documented rescale.
//!
//! With every lobe normalised so that its directional albedo is ≤ 1 (exactly 1 at normal
//! incidence for [`lambert`](super::lambert), [`modified_phong`](super::modified_phong)
//! and the exact [`blinn_phong`](super::blinn_phong)), a material
//! `f_r = kd·lambert + ks·lobe` reflects at most `kd + ks` of the light it receives, per
//! channel, and the bound is reached at normal incidence. So `kd + ks ≤ 1` is the sharp
//! condition. (The [`Approximate`](super::BlinnPhongNorm::Approximate) Blinn-Phong
//! constant reflects up to `kd + 1.0752·ks`; the check does not account for that.)

use super::super::real::Real;
use super::super::rgb::Rgb;
use core::fmt;

/// A material whose diffuse and specular reflectances add up to more than 1 in a channel.
///
/// Returned by [`check_energy`] and [`Brdf::new`](super::Brdf::new). It names the first
/// offending channel and both values; it implements [`Display`](fmt::Display) and
/// [`core::error::Error`].
///
/// ```
/// use phong::brdf::check_energy;
/// use phong::Rgb;
/// let e = check_energy(Rgb::new(0.5, 0.75, 0.5), Rgb::splat(0.5)).unwrap_err();
/// assert_eq!((e.channel(), e.diffuse(), e.specular(), e.sum()), ("g", 0.75, 0.5, 1.25));
/// assert_eq!(
///     e.to_string(),
///     "diffuse.g + specular.g = 0.75 + 0.5 = 1.25 > 1: the surface would reflect more light than it receives"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyError {
    channel: &'static str,
    diffuse: Real,
    specular: Real,
}

impl EnergyError {
    /// The offending channel: `"r"`, `"g"` or `"b"`.
    #[must_use]
    pub fn channel(&self) -> &'static str {
        self.channel
    }

    /// The diffuse reflectance `kd` of that channel.
    #[must_use]
    pub fn diffuse(&self) -> Real {
        self.diffuse
    }

    /// The specular reflectance `ks` of that channel.
    #[must_use]
    pub fn specular(&self) -> Real {
        self.specular
    }

    /// `kd + ks` of that channel (> 1, or NaN).
    #[must_use]
    pub fn sum(&self) -> Real {
        self.diffuse + self.specular
    }
}

impl fmt::Display for EnergyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "diffuse.{c} + specular.{c} = {} + {} = {} > 1: the surface would reflect more light than it receives",
            self.diffuse,
            self.specular,
            self.sum(),
            c = self.channel
        )
    }
}

impl core::error::Error for EnergyError {}

/// Checks `kd + ks ≤ 1` in each linear-RGB channel.
///
/// - `kd`, `ks`: the diffuse and specular reflectances (meant to be finite and ≥ 0; see
///   [`Brdf::new`](super::Brdf::new), which validates that first).
/// - `Ok(())` if `kd.c + ks.c ≤ 1` for `c` = r, g, b, computed in floating point as written
///   (no tolerance: `0.75 + 0.25` passes, `0.75 + 0.2500001` fails); otherwise the
///   [`EnergyError`] of the first channel that fails. A NaN sum fails.
///
/// ```
/// use phong::brdf::check_energy;
/// use phong::Rgb;
/// assert!(check_energy(Rgb::splat(0.75), Rgb::splat(0.25)).is_ok());
/// assert_eq!(check_energy(Rgb::new(0.8, 0.1, 0.1), Rgb::splat(0.25)).unwrap_err().channel(), "r");
/// ```
pub fn check_energy(kd: Rgb, ks: Rgb) -> Result<(), EnergyError> {
    for (channel, diffuse, specular) in [("r", kd.r, ks.r), ("g", kd.g, ks.g), ("b", kd.b, ks.b)] {
        if (diffuse + specular).partial_cmp(&1.0).is_none_or(|o| o.is_gt()) {
            return Err(EnergyError { channel, diffuse, specular });
        }
    }
    Ok(())
}

/// The reflectances scaled down, both by the same factor, just enough that
/// `kd + ks ≤ 1` in every channel; unchanged if they already conserve energy.
///
/// `s = max over channels of (kd + ks)`; for `s > 1` both are divided by `s` (and, if
/// rounding leaves a sum a hair above 1, multiplied by one ulp less than 1), so the
/// brightest channel reflects exactly up to 1 and the hue and the diffuse/specular ratio
/// are kept. `s` is formed as `2·max(kd/2 + ks/2)`, so reflectances whose sum overflows
/// f32 (`kd = ks = 2e38`) are rescaled too. Mitsuba 0.6 (`BSDF::ensureEnergyConservation`,
/// used by its `phong` plugin) divides by the same `s` for constant colours (for textures,
/// by the largest channel of the sum of their per-channel maxima) and then multiplies by
/// 0.99 as a safety margin; this function scales exactly to 1 instead. The result always
/// passes [`check_energy`].
///
/// `kd`, `ks`: finite and ≥ 0 (not checked; NaN or infinite channels are returned as they
/// are).
///
/// ```
/// use phong::brdf::{check_energy, conserve_energy};
/// use phong::Rgb;
/// // kd + ks = (1.0, 0.5, 2.0): the blue channel sets s = 2, everything is halved.
/// let (kd, ks) = conserve_energy(Rgb::new(0.5, 0.25, 1.5), Rgb::new(0.5, 0.25, 0.5));
/// assert_eq!(kd, Rgb::new(0.25, 0.125, 0.75));
/// assert_eq!(ks, Rgb::new(0.25, 0.125, 0.25));
/// assert!(check_energy(kd, ks).is_ok());
/// ```
#[must_use]
pub fn conserve_energy(kd: Rgb, ks: Rgb) -> (Rgb, Rgb) {
    // Halved, the sum cannot overflow for finite channels (kd + ks = 2e38 + 2e38 was ∞
    // and the material came back unchanged); halving is exact above the subnormals.
    let (hd, hs) = (kd * 0.5, ks * 0.5);
    let half = (hd + hs).max_channel();
    if half <= 0.5 || !half.is_finite() {
        return (kd, ks);
    }
    // Divide rather than multiply by 1/s: 1/s is subnormal (and inexact) for s > 2¹²⁶.
    let div = |c: Rgb| Rgb::new(c.r / half, c.g / half, c.b / half);
    let (mut d, mut p) = (div(hd), div(hs));
    for _ in 0..4 {
        if check_energy(d, p).is_ok() {
            break;
        }
        (d, p) = (d * (1.0 - Real::EPSILON), p * (1.0 - Real::EPSILON));
    }
    (d, p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_by_hand() {
        assert!(check_energy(Rgb::BLACK, Rgb::WHITE).is_ok());
        assert!(check_energy(Rgb::WHITE, Rgb::BLACK).is_ok());
        let e = check_energy(Rgb::new(0.25, 0.25, 0.5), Rgb::new(0.5, 0.5, 0.625)).unwrap_err();
        assert_eq!((e.channel(), e.sum()), ("b", 1.125));
        assert!(check_energy(Rgb::new(0.0, Real::NAN, 0.0), Rgb::BLACK).is_err());
    }

    #[test]
    fn rescale_by_hand() {
        // Already fine: unchanged, bit for bit.
        let (kd, ks) = (Rgb::new(0.3, 0.2, 0.1), Rgb::splat(0.7));
        assert_eq!(conserve_energy(kd, ks), (kd, ks));
        // Awkward ratios: sums hit 1 within rounding and pass the check.
        for s in [1.1, 1.3, 3.0, 7.0, 1.000_001] {
            let (kd, ks) = conserve_energy(Rgb::new(0.7 * s, 0.1, 0.2), Rgb::new(0.3 * s, 0.2, 0.1));
            assert!(check_energy(kd, ks).is_ok(), "s = {s}: {kd:?} {ks:?}");
            assert!((kd.r + ks.r - 1.0).abs() < 4.0 * Real::EPSILON, "s = {s}");
        }
        // kd + ks overflows: 2e38 + 2e38 = ∞ was returned unchanged. Now halved: ½ each.
        let (kd, ks) = conserve_energy(Rgb::splat(2e38), Rgb::splat(2e38));
        assert_eq!((kd, ks), (Rgb::splat(0.5), Rgb::splat(0.5)));
        let (kd, ks) = conserve_energy(Rgb::new(Real::MAX, 1.0, 0.0), Rgb::new(Real::MAX, 0.0, 3.0));
        assert!(check_energy(kd, ks).is_ok(), "{kd:?} {ks:?}");
        assert_eq!((kd.r, ks.r), (0.5, 0.5));
    }
}
