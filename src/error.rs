//! The error of the validated constructors: which field, which value, what was expected.

use super::real::Real;
use core::fmt;

/// A parameter a validated constructor refused.
///
/// Returned by [`MaterialBuilder::build`](super::MaterialBuilder::build),
/// [`Material::with_emission`](super::Material::with_emission),
/// [`Light::with_attenuation`](super::Light::with_attenuation) and
/// [`Light::with_spot`](super::Light::with_spot). It names the field (down to the colour
/// channel, e.g. `"diffuse.g"`), the value given and the rule it broke, and it
/// implements [`Display`](fmt::Display) and [`core::error::Error`].
///
/// ```
/// use phong::{Material, Rgb};
/// let err = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::new(0.5, -0.25, 0.5)).specular(Rgb::BLACK).shininess(10.0).build()
///     .unwrap_err();
/// assert_eq!(err.field(), "diffuse.g");
/// assert_eq!(err.value(), -0.25);
/// assert_eq!(err.to_string(), "invalid diffuse.g = -0.25: must be finite and >= 0");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    pub(crate) field: &'static str,
    pub(crate) value: Real,
    pub(crate) expected: &'static str,
}

/// The error of [`Material`](super::Material)'s validated constructors.
pub type MaterialError = ParameterError;

/// The error of [`Light`](super::Light)'s validated builders.
pub type LightError = ParameterError;

impl ParameterError {
    /// The refused field, e.g. `"shininess"` or `"specular.b"`.
    #[must_use]
    pub fn field(&self) -> &'static str {
        self.field
    }

    /// The refused value, as given (it may be NaN).
    #[must_use]
    pub fn value(&self) -> Real {
        self.value
    }

    /// The rule the value broke, e.g. `"must be finite and >= 0"`.
    #[must_use]
    pub fn expected(&self) -> &'static str {
        self.expected
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid {} = {}: {}", self.field, self.value, self.expected)
    }
}

impl core::error::Error for ParameterError {}

/// The rule most parameters follow.
pub(crate) const FINITE_NON_NEGATIVE: &str = "must be finite and >= 0";

/// `Ok(value)` if `value` is finite and ≥ 0, else the error naming `field`.
pub(crate) fn finite_non_negative(field: &'static str, value: Real) -> Result<Real, ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParameterError { field, value, expected: FINITE_NON_NEGATIVE })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_zero_and_positive_rejects_the_rest() {
        assert_eq!(finite_non_negative("x", 0.0), Ok(0.0));
        assert_eq!(finite_non_negative("x", 2.5), Ok(2.5));
        for bad in [-0.5, Real::INFINITY, Real::NEG_INFINITY] {
            let e = finite_non_negative("x", bad).unwrap_err();
            assert_eq!((e.field(), e.value()), ("x", bad));
        }
        assert!(finite_non_negative("x", Real::NAN).unwrap_err().value().is_nan());
    }
}
