//! Private maths shim: the one place that chooses the floating-point backend.
//!
//! Call sites write `math::sqrt(x)` or `math::powf(x, n)` for either precision and never
//! care which backend runs. With the `libm` feature the `libm` crate is used (also when
//! `std` is on, exactly as glam decides, so glam and this crate always agree); otherwise
//! the `std` methods are used. Results of the two backends may differ by an ulp in
//! `powf`, so tests never compare them bit for bit.

/// Transcendental functions of one precision, backed by std or libm.
pub(crate) trait Float: Copy {
    /// Square root, correctly rounded in both backends.
    fn sqrt(self) -> Self;
    /// `self^e`, IEEE 754 `pow` semantics (`x^0 = 1` for every `x`).
    fn powf(self, e: Self) -> Self;
    /// Cosine of an angle in radians.
    fn cos(self) -> Self;
    /// Sine of an angle in radians.
    fn sin(self) -> Self;
    /// `2^self`.
    fn exp2(self) -> Self;
    /// `e^self − 1`, accurate for `self` near 0 (where `exp(self) − 1` cancels).
    fn exp_m1(self) -> Self;
    /// `ln(1 + self)`, accurate for `self` near 0 (where `ln(1 + self)` rounds `1 + self`).
    fn ln_1p(self) -> Self;
}

#[cfg(feature = "libm")]
impl Float for f32 {
    #[inline(always)]
    fn sqrt(self) -> f32 {
        libm::sqrtf(self)
    }
    #[inline(always)]
    fn powf(self, e: f32) -> f32 {
        libm::powf(self, e)
    }
    #[inline(always)]
    fn cos(self) -> f32 {
        libm::cosf(self)
    }
    #[inline(always)]
    fn sin(self) -> f32 {
        libm::sinf(self)
    }
    #[inline(always)]
    fn exp2(self) -> f32 {
        libm::exp2f(self)
    }
    #[inline(always)]
    fn exp_m1(self) -> f32 {
        libm::expm1f(self)
    }
    #[inline(always)]
    fn ln_1p(self) -> f32 {
        libm::log1pf(self)
    }
}

#[cfg(feature = "libm")]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn powf(self, e: f64) -> f64 {
        libm::pow(self, e)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        libm::cos(self)
    }
    #[inline(always)]
    fn sin(self) -> f64 {
        libm::sin(self)
    }
    #[inline(always)]
    fn exp2(self) -> f64 {
        libm::exp2(self)
    }
    #[inline(always)]
    fn exp_m1(self) -> f64 {
        libm::expm1(self)
    }
    #[inline(always)]
    fn ln_1p(self) -> f64 {
        libm::log1p(self)
    }
}

#[cfg(all(feature = "std", not(feature = "libm")))]
impl Float for f32 {
    #[inline(always)]
    fn sqrt(self) -> f32 {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn powf(self, e: f32) -> f32 {
        f32::powf(self, e)
    }
    #[inline(always)]
    fn cos(self) -> f32 {
        f32::cos(self)
    }
    #[inline(always)]
    fn sin(self) -> f32 {
        f32::sin(self)
    }
    #[inline(always)]
    fn exp2(self) -> f32 {
        f32::exp2(self)
    }
    #[inline(always)]
    fn exp_m1(self) -> f32 {
        f32::exp_m1(self)
    }
    #[inline(always)]
    fn ln_1p(self) -> f32 {
        f32::ln_1p(self)
    }
}

#[cfg(all(feature = "std", not(feature = "libm")))]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn powf(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        f64::cos(self)
    }
    #[inline(always)]
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    #[inline(always)]
    fn exp2(self) -> f64 {
        f64::exp2(self)
    }
    #[inline(always)]
    fn exp_m1(self) -> f64 {
        f64::exp_m1(self)
    }
    #[inline(always)]
    fn ln_1p(self) -> f64 {
        f64::ln_1p(self)
    }
}

/// Square root through the selected backend.
#[inline(always)]
pub(crate) fn sqrt<T: Float>(x: T) -> T {
    x.sqrt()
}

/// `x^e` through the selected backend.
#[inline(always)]
pub(crate) fn powf<T: Float>(x: T, e: T) -> T {
    x.powf(e)
}

/// Cosine (radians) through the selected backend.
#[inline(always)]
pub(crate) fn cos<T: Float>(x: T) -> T {
    x.cos()
}

/// Sine (radians) through the selected backend.
#[inline(always)]
pub(crate) fn sin<T: Float>(x: T) -> T {
    x.sin()
}

/// `2^x` through the selected backend.
#[inline(always)]
pub(crate) fn exp2<T: Float>(x: T) -> T {
    x.exp2()
}

/// `e^x − 1` through the selected backend (no cancellation near 0).
#[inline(always)]
pub(crate) fn exp_m1<T: Float>(x: T) -> T {
    x.exp_m1()
}

/// `ln(1 + x)` through the selected backend (no rounding of `1 + x` near 0).
#[inline(always)]
pub(crate) fn ln_1p<T: Float>(x: T) -> T {
    x.ln_1p()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_cases_are_exact_in_either_backend() {
        assert_eq!(sqrt(4.0_f32), 2.0);
        assert_eq!(sqrt(2.25_f64), 1.5);
        assert_eq!(powf(0.5_f32, 2.0), 0.25);
        assert_eq!(powf(0.0_f32, 0.0), 1.0); // IEEE 754: pow(x, 0) = 1, even 0^0
        assert_eq!(powf(f32::NAN, 0.0), 1.0); // ...and even NaN^0: callers must guard
        assert_eq!(cos(0.0_f64), 1.0);
        assert_eq!(sin(0.0_f32), 0.0);
        assert_eq!(exp2(-3.0_f32), 0.125);
        assert_eq!(exp2(10.0_f64), 1024.0);
        assert_eq!(exp_m1(0.0_f32), 0.0);
        assert_eq!(ln_1p(0.0_f64), 0.0);
        // The point of exp_m1 / ln_1p: no cancellation for tiny arguments
        // (e^x − 1 = x + x²/2 + …: 1e-10 + 5e-21; exp(x) − 1 would give 1.00000008e-10).
        assert!((exp_m1(1e-10_f64) - (1e-10 + 5e-21)).abs() < 1e-25);
        assert!((ln_1p(-1e-10_f32) + 1e-10).abs() < 1e-16);
    }
}
