//! A physically based material, `f_r = kd/π + ks·lobe`, and its combined sampler, which
//! picks the diffuse or the specular lobe by weight and returns the mixture's pdf.

use super::super::error::{ParameterError, finite_non_negative};
use super::super::real::{Real, Vec3, consts};
use super::super::rgb::Rgb;
use super::blinn_phong::{BlinnPhongNorm, blinn_phong};
use super::cosine::{cosine_pdf, sample_cosine};
use super::energy::{EnergyError, check_energy, conserve_energy};
use super::hemisphere::{LEAST_POSITIVE, both_above, is_positive};
use super::lobe_sampling::{blinn_phong_pdf, modified_phong_pdf, sample_blinn_phong, sample_modified_phong};
use super::modified_phong::modified_phong;
use core::fmt;

/// Which normalised specular lobe a [`Brdf`] uses.
///
/// The physically based counterpart of the crate's [`Lobe`](crate::Lobe): as there, for a
/// highlight of about the same size Blinn-Phong needs about four times Phong's exponent.
///
/// ```
/// use phong::brdf::{BlinnPhongNorm, SpecularLobe};
/// assert_eq!(SpecularLobe::default(), SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SpecularLobe {
    /// [`modified_phong`](super::modified_phong): `(n+2)/(2π)·max(R·V, 0)^n`, sampled about
    /// the mirror direction.
    ModifiedPhong,
    /// [`blinn_phong`](super::blinn_phong) with the given constant: `C(n)·max(N·H, 0)^n`,
    /// sampled through the half vector.
    BlinnPhong(BlinnPhongNorm),
}

impl Default for SpecularLobe {
    /// Blinn-Phong with Giesen's exact constant, as the classic [`Lobe`](crate::Lobe)
    /// defaults to Blinn-Phong.
    fn default() -> SpecularLobe {
        SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact)
    }
}

/// Why [`Brdf::new`] refused its parameters.
///
/// ```
/// use phong::brdf::{Brdf, BrdfError, SpecularLobe};
/// use phong::Rgb;
/// let e = Brdf::new(Rgb::splat(0.8), Rgb::splat(0.4), 10.0, SpecularLobe::ModifiedPhong).unwrap_err();
/// assert!(matches!(e, BrdfError::Energy(ref x) if x.channel() == "r"));
/// let e = Brdf::new(Rgb::splat(0.5), Rgb::splat(0.4), -1.0, SpecularLobe::ModifiedPhong).unwrap_err();
/// assert!(matches!(e, BrdfError::Parameter(ref x) if x.field() == "shininess"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BrdfError {
    /// A reflectance channel or the shininess is negative, infinite or NaN.
    Parameter(ParameterError),
    /// `kd + ks > 1` in a channel.
    Energy(EnergyError),
}

impl fmt::Display for BrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BrdfError::Parameter(e) => e.fmt(f),
            BrdfError::Energy(e) => e.fmt(f),
        }
    }
}

impl core::error::Error for BrdfError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            BrdfError::Parameter(e) => Some(e),
            BrdfError::Energy(e) => Some(e),
        }
    }
}

impl From<ParameterError> for BrdfError {
    fn from(e: ParameterError) -> BrdfError {
        BrdfError::Parameter(e)
    }
}

impl From<EnergyError> for BrdfError {
    fn from(e: EnergyError) -> BrdfError {
        BrdfError::Energy(e)
    }
}

/// A sampled direction with everything a path tracer needs for its next bounce.
///
/// - `direction`: unit `L`, strictly above the surface; `cos_theta = N·L > 0`.
/// - `pdf`: the density of the combined sampler at `direction` (sr⁻¹, > 0), equal to
///   [`Brdf::pdf`]: the *mixture* of both lobes' densities, whichever lobe drew it, so the
///   estimate is unbiased and usable in multiple importance sampling.
/// - `value`: `f_r(L, V)` of the whole material (both lobes), per channel, sr⁻¹.
///
/// The throughput of the bounce is [`weight`](BrdfSample::weight) = `value·cos_theta/pdf`.
///
/// ```
/// use phong::brdf::{Brdf, SpecularLobe};
/// use phong::Rgb;
/// use glam::Vec3;
/// let m = Brdf::new(Rgb::splat(0.5), Rgb::BLACK, 1.0, SpecularLobe::ModifiedPhong)?;
/// // Diffuse only (p_s = 0): u = (3/4, 0) gives cos θ = 1/2, pdf = 1/(2π),
/// // f_r = 0.5/π, weight = f_r·cos θ/pdf = 0.5.
/// let s = m.sample(Vec3::Z, Vec3::Z, [0.75, 0.0]).unwrap();
/// assert!((s.cos_theta - 0.5).abs() < 1e-6 && (s.pdf - 0.159155).abs() < 1e-6);
/// assert!((s.value.r - 0.159155).abs() < 1e-6 && (s.weight().r - 0.5).abs() < 1e-6);
/// # Ok::<(), phong::brdf::BrdfError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrdfSample {
    /// The sampled unit direction, away from the surface.
    pub direction: Vec3,
    /// The combined sampler's density at `direction` (sr⁻¹), > 0.
    pub pdf: Real,
    /// The material's BRDF `f_r(direction, V)` per channel (sr⁻¹).
    pub value: Rgb,
    /// `N·direction`, > 0.
    pub cos_theta: Real,
}

impl BrdfSample {
    /// The Monte Carlo weight of the sample: `f_r·(N·L)/pdf`, per channel.
    ///
    /// For a [`Brdf`] that passes the energy check and a lobe other than the approximate
    /// Blinn-Phong, its expectation over samples is the directional albedo ≤ 1 (the
    /// weight of a single sample can exceed 1).
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// use glam::Vec3;
    /// // A pure Lambertian surface: cosine sampling makes every weight exactly kd.
    /// let matte = Brdf::new(Rgb::splat(0.5), Rgb::BLACK, 1.0, SpecularLobe::default())?;
    /// let w = matte.sample(Vec3::Z, Vec3::Z, [0.3, 0.6]).unwrap().weight();
    /// assert!((w.g - 0.5).abs() < 1e-6);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn weight(&self) -> Rgb {
        self.value * (self.cos_theta / self.pdf)
    }
}

/// A physically based material: `f_r = kd/π + ks·lobe_n`, and its sampler.
///
/// The energy-conserving counterpart of the classic [`Material`](crate::Material) (no
/// ambient term: in a ray tracer, ambient light is the indirect light the integral
/// gathers). `kd` and `ks` are linear-RGB reflectances; see [`check_energy`](super::check_energy).
///
/// The combined sampler picks the specular lobe with probability
/// `p_s = mean(ks) / (mean(kd) + mean(ks))` over the channels (0 when both are black), and
/// reuses the first uniform for the chosen lobe (`u₀/p_s` or
/// `(u₀ − p_s)/(1 − p_s)`), so two uniforms suffice; its pdf is the mixture
/// `p_s·pdf_spec + (1 − p_s)·pdf_diffuse`. (Mitsuba 0.6's `phong` plugin weights by the
/// luminance of `kd` and `ks` instead; measured over coloured materials, that lowers the
/// variance only at normal incidence and raises the summed per-channel variance in most
/// configurations: see `docs/brdf.md`, "Combined sampler".)
///
/// ```
/// use phong::brdf::{BlinnPhongNorm, Brdf, SpecularLobe};
/// use phong::Rgb;
/// use glam::Vec3;
/// let m = Brdf::new(Rgb::new(0.6, 0.3, 0.1), Rgb::splat(0.3), 50.0, SpecularLobe::BlinnPhong(BlinnPhongNorm::Exact))?;
/// // p_s = 0.3 / (0.3333 + 0.3) = 0.473684
/// assert!((m.specular_probability() - 0.473684).abs() < 1e-6);
/// # Ok::<(), phong::brdf::BrdfError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Brdf {
    diffuse: Rgb,
    specular: Rgb,
    shininess: Real,
    lobe: SpecularLobe,
    specular_probability: Real,
}

/// The largest number below 1: where a reused uniform is clamped to stay in [0, 1).
const ONE_BELOW: Real = 1.0 - Real::EPSILON / 2.0;

/// Checks the three channels of a reflectance; `fields` names them.
fn valid_rgb(fields: [&'static str; 3], c: Rgb) -> Result<Rgb, ParameterError> {
    Ok(Rgb::new(
        finite_non_negative(fields[0], c.r)?,
        finite_non_negative(fields[1], c.g)?,
        finite_non_negative(fields[2], c.b)?,
    ))
}

impl Brdf {
    /// A material from `kd`, `ks`, the shininess `n` and the specular lobe, checked.
    ///
    /// Every channel and `n` must be finite and ≥ 0 ([`BrdfError::Parameter`], naming
    /// `"diffuse.r"`, ..., `"specular.b"` or `"shininess"`), and `kd + ks ≤ 1` per channel
    /// ([`BrdfError::Energy`]). Use [`Brdf::new_rescaled`] to scale instead of failing.
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// assert!(Brdf::new(Rgb::splat(0.7), Rgb::splat(0.3), 8.0, SpecularLobe::ModifiedPhong).is_ok());
    /// assert!(Brdf::new(Rgb::splat(0.7), Rgb::splat(0.4), 8.0, SpecularLobe::ModifiedPhong).is_err());
    /// ```
    pub fn new(diffuse: Rgb, specular: Rgb, shininess: Real, lobe: SpecularLobe) -> Result<Brdf, BrdfError> {
        let (diffuse, specular, shininess) = Self::validate(diffuse, specular, shininess)?;
        check_energy(diffuse, specular)?;
        Ok(Self::from_parts(diffuse, specular, shininess, lobe))
    }

    /// Like [`Brdf::new`], but a material with `kd + ks > 1` is scaled down by
    /// [`conserve_energy`](super::conserve_energy) instead of refused.
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// let m = Brdf::new_rescaled(Rgb::splat(0.9), Rgb::splat(0.6), 8.0, SpecularLobe::ModifiedPhong)?;
    /// // s = 1.5: kd = 0.9/1.5 = 0.6, ks = 0.6/1.5 = 0.4
    /// assert!((m.diffuse().r - 0.6).abs() < 1e-6 && (m.specular().r - 0.4).abs() < 1e-6);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    pub fn new_rescaled(diffuse: Rgb, specular: Rgb, shininess: Real, lobe: SpecularLobe) -> Result<Brdf, BrdfError> {
        let (diffuse, specular, shininess) = Self::validate(diffuse, specular, shininess)?;
        let (diffuse, specular) = conserve_energy(diffuse, specular);
        Ok(Self::from_parts(diffuse, specular, shininess, lobe))
    }

    fn validate(diffuse: Rgb, specular: Rgb, shininess: Real) -> Result<(Rgb, Rgb, Real), ParameterError> {
        Ok((
            valid_rgb(["diffuse.r", "diffuse.g", "diffuse.b"], diffuse)?,
            valid_rgb(["specular.r", "specular.g", "specular.b"], specular)?,
            finite_non_negative("shininess", shininess)?,
        ))
    }

    fn from_parts(diffuse: Rgb, specular: Rgb, shininess: Real, lobe: SpecularLobe) -> Brdf {
        let (d, s) = (mean(diffuse), mean(specular));
        let specular_probability = if d + s > 0.0 { s / (d + s) } else { 0.0 };
        Brdf { diffuse, specular, shininess, lobe, specular_probability }
    }

    /// The diffuse reflectance `kd`.
    ///
    /// ```
    /// # use phong::{brdf::{Brdf, SpecularLobe}, Rgb};
    /// let m = Brdf::new(Rgb::splat(0.5), Rgb::BLACK, 1.0, SpecularLobe::ModifiedPhong)?;
    /// assert_eq!(m.diffuse(), Rgb::splat(0.5));
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn diffuse(&self) -> Rgb {
        self.diffuse
    }

    /// The specular reflectance `ks`.
    ///
    /// ```
    /// # use phong::{brdf::{Brdf, SpecularLobe}, Rgb};
    /// let m = Brdf::new(Rgb::BLACK, Rgb::splat(0.25), 1.0, SpecularLobe::ModifiedPhong)?;
    /// assert_eq!(m.specular(), Rgb::splat(0.25));
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn specular(&self) -> Rgb {
        self.specular
    }

    /// The shininess `n`.
    ///
    /// ```
    /// # use phong::{brdf::{Brdf, SpecularLobe}, Rgb};
    /// let m = Brdf::new(Rgb::BLACK, Rgb::splat(0.25), 64.0, SpecularLobe::ModifiedPhong)?;
    /// assert_eq!(m.shininess(), 64.0);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn shininess(&self) -> Real {
        self.shininess
    }

    /// The specular lobe.
    ///
    /// ```
    /// # use phong::{brdf::{Brdf, SpecularLobe}, Rgb};
    /// let m = Brdf::new(Rgb::BLACK, Rgb::splat(0.25), 64.0, SpecularLobe::ModifiedPhong)?;
    /// assert_eq!(m.lobe(), SpecularLobe::ModifiedPhong);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn lobe(&self) -> SpecularLobe {
        self.lobe
    }

    /// The probability `p_s` that [`Brdf::sample`] draws from the specular lobe:
    /// `mean(ks)/(mean(kd) + mean(ks))`, or 0 for a black material.
    ///
    /// ```
    /// # use phong::{brdf::{Brdf, SpecularLobe}, Rgb};
    /// let m = Brdf::new(Rgb::splat(0.6), Rgb::splat(0.2), 64.0, SpecularLobe::ModifiedPhong)?;
    /// assert!((m.specular_probability() - 0.25).abs() < 1e-7); // 0.2 / 0.8
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn specular_probability(&self) -> Real {
        self.specular_probability
    }

    /// The BRDF `f_r(L, V) = kd/π + ks·lobe_n(L, V)` per channel (sr⁻¹).
    ///
    /// `n`: unit normal; `l`, `v`: unit directions away from the surface. Black unless
    /// `N·L > 0` and `N·V > 0`. Symmetric in `L` and `V`.
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// use glam::Vec3;
    /// let m = Brdf::new(Rgb::splat(0.5), Rgb::splat(0.5), 0.0, SpecularLobe::ModifiedPhong)?;
    /// // n = 0: both lobes are 1/π, so f_r = (0.5 + 0.5)/π = 0.318310
    /// let f = m.eval(Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::Z);
    /// assert!((f.r - 0.318310).abs() < 1e-6);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn eval(&self, n: Vec3, l: Vec3, v: Vec3) -> Rgb {
        if both_above(n, l, v).is_none() {
            return Rgb::BLACK;
        }
        let lobe = match self.lobe {
            SpecularLobe::ModifiedPhong => modified_phong(n, l, v, self.shininess),
            SpecularLobe::BlinnPhong(norm) => blinn_phong(n, l, v, self.shininess, norm),
        };
        self.diffuse * consts::FRAC_1_PI + self.specular * lobe
    }

    /// The density of [`Brdf::sample`] at `L`: `p_s·pdf_spec(L) + (1 − p_s)·N·L/π` (sr⁻¹).
    ///
    /// 0 unless `N·L > 0` and `N·V > 0`; > 0 wherever [`Brdf::eval`] is non-black.
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// use glam::Vec3;
    /// let m = Brdf::new(Rgb::splat(0.6), Rgb::splat(0.2), 1.0, SpecularLobe::ModifiedPhong)?;
    /// // L = V = N: spec pdf (n+1)/(2π) = 1/π, diffuse 1/π: mixture 1/π = 0.318310
    /// assert!((m.pdf(Vec3::Z, Vec3::Z, Vec3::Z) - 0.318310).abs() < 1e-6);
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn pdf(&self, n: Vec3, l: Vec3, v: Vec3) -> Real {
        if both_above(n, l, v).is_none() {
            return 0.0;
        }
        let p = self.specular_probability;
        let spec = if p > 0.0 {
            match self.lobe {
                SpecularLobe::ModifiedPhong => modified_phong_pdf(n, l, v, self.shininess),
                SpecularLobe::BlinnPhong(_) => blinn_phong_pdf(n, l, v, self.shininess),
            }
        } else {
            0.0
        };
        let mix = p * spec + (1.0 - p) * cosine_pdf(n, l);
        // A weight times a tiny density can underflow: the mixture stays > 0 wherever its
        // diffuse part is (every L above the surface, when p < 1).
        if mix == 0.0 && p < 1.0 { LEAST_POSITIVE } else { mix }
    }

    /// Draws `L` from the material for the viewer `V`, from two uniforms in [0, 1).
    ///
    /// `u₀ < p_s` picks the specular lobe, then `u₀/p_s` is its first uniform; otherwise
    /// the diffuse lobe with `(u₀ − p_s)/(1 − p_s)` (clamped below 1). The sample carries
    /// the mixture pdf and the full `f_r` (see [`BrdfSample`]).
    ///
    /// - `n`: unit normal; `v`: unit direction toward the viewer; `u`: two independent
    ///   uniforms in [0, 1) (the caller's random source).
    /// - `None` when `N·V ≤ 0`, or the chosen lobe's direction falls at or below the
    ///   horizon: such a path carries no energy (count it with weight 0).
    ///
    /// ```
    /// use phong::brdf::{Brdf, SpecularLobe};
    /// use phong::Rgb;
    /// use glam::Vec3;
    /// let m = Brdf::new(Rgb::splat(0.5), Rgb::splat(0.5), 100.0, SpecularLobe::ModifiedPhong)?;
    /// let v = Vec3::new(0.6, 0.0, 0.8);
    /// // p_s = 1/2; u₀ = 0 picks the specular lobe with u₀' = 0: its axis, the mirror of V.
    /// let s = m.sample(Vec3::Z, v, [0.0, 0.0]).unwrap();
    /// assert!((s.direction - Vec3::new(-0.6, 0.0, 0.8)).length() < 1e-5);
    /// assert_eq!(s.pdf, m.pdf(Vec3::Z, s.direction, v));
    /// # Ok::<(), phong::brdf::BrdfError>(())
    /// ```
    #[must_use]
    pub fn sample(&self, n: Vec3, v: Vec3, u: [Real; 2]) -> Option<BrdfSample> {
        if !is_positive(n.dot(v)) {
            return None;
        }
        let p = self.specular_probability;
        let sampled = if u[0] < p {
            let u0 = (u[0] / p).min(ONE_BELOW);
            match self.lobe {
                SpecularLobe::ModifiedPhong => sample_modified_phong(n, v, self.shininess, [u0, u[1]]),
                SpecularLobe::BlinnPhong(_) => sample_blinn_phong(n, v, self.shininess, [u0, u[1]]),
            }
        } else {
            let u0 = ((u[0] - p) / (1.0 - p)).min(ONE_BELOW);
            sample_cosine(n, [u0, u[1]])
        }?;
        let l = sampled.direction;
        let pdf = self.pdf(n, l, v);
        let cos_theta = n.dot(l);
        if pdf > 0.0 && cos_theta > 0.0 {
            Some(BrdfSample { direction: l, pdf, value: self.eval(n, l, v), cos_theta })
        } else {
            None
        }
    }
}

/// The mean of the three channels.
fn mean(c: Rgb) -> Real {
    (c.r + c.g + c.b) * (1.0 / 3.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lobe_choice_reuses_the_uniform() {
        // p_s = 0.25 (kd = 0.6, ks = 0.2). u₀ = 0.125 → specular with u₀' = 0.5;
        // u₀ = 0.625 → diffuse with u₀' = (0.625 − 0.25)/0.75 = 0.5.
        let m = Brdf::new(Rgb::splat(0.6), Rgb::splat(0.2), 3.0, SpecularLobe::ModifiedPhong).unwrap();
        let v = Vec3::Z;
        let spec = m.sample(Vec3::Z, v, [0.125, 0.0]).unwrap();
        let direct = sample_modified_phong(Vec3::Z, v, 3.0, [0.5, 0.0]).unwrap();
        assert!((spec.direction - direct.direction).length() < 1e-6, "{spec:?} vs {direct:?}");
        let diff = m.sample(Vec3::Z, v, [0.625, 0.0]).unwrap();
        let direct = sample_cosine(Vec3::Z, [0.5, 0.0]).unwrap();
        assert!((diff.direction - direct.direction).length() < 1e-6, "{diff:?} vs {direct:?}");
        // Both carry the mixture pdf, not the lobe's.
        let mixture = 0.25 * modified_phong_pdf(Vec3::Z, diff.direction, v, 3.0) + 0.75 * direct.pdf;
        assert!((diff.pdf - mixture).abs() < 1e-6, "{} vs {mixture}", diff.pdf);
    }

    #[test]
    fn black_material_samples_the_diffuse_lobe() {
        let m = Brdf::new(Rgb::BLACK, Rgb::BLACK, 3.0, SpecularLobe::default()).unwrap();
        assert_eq!(m.specular_probability(), 0.0);
        let s = m.sample(Vec3::Z, Vec3::Z, [0.5, 0.5]).unwrap();
        assert_eq!(s.weight(), Rgb::BLACK);
    }
}
