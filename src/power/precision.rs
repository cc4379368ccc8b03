//! Choosing a kernel by the output: a precision setting named after what the result is
//! written to, and the kernel enum it picks from.

use super::poly::SUBNORMAL_SAFE_N;
use super::{
    Exact, Integer, IntegerWide, LANES, PolyFast, PolyFine, PolyWide, PowerKernel, Schlick, SphericalGaussian, Table,
};

/// A kernel's stated worst error for one exponent (see the [module docs](super) for the
/// two measures). Every bound is checked by `tests/power_contracts.rs`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBound {
    /// Worst `|k − x^n| / max(x^n, 2⁻¹⁴)`.
    pub relative: f32,
    /// Worst `|k − x^n| / ulp(x^n)`; `f32::INFINITY` where the kernel has no ulp bound
    /// (its error is relative only above the `2⁻¹⁴` floor).
    pub ulps: f32,
}

/// Any of the power kernels, chosen at run time (e.g. by [`Precision::kernel`]).
///
/// The batch path matches on it once per call and then runs the chosen kernel's
/// monomorphised loop, so the choice costs nothing per sample.
///
/// ```
/// use phong::power::{Kernel, PowerKernel, Precision};
/// let k = Precision::Srgb8.kernel(50.0);
/// assert_eq!(k.name(), "integer"); // 50 is an integer: 5 squarings + 2 products
/// assert_eq!(k.pow(0.5), 0.5f32.powi(50)); // 2⁻⁵⁰: every product is exact
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(clippy::large_enum_variant, reason = "the table is built once per material and copied rarely")]
pub enum Kernel {
    /// [`Exact`]: `powf`.
    Exact(Exact),
    /// [`IntegerWide`]: f64 repeated squaring.
    IntegerWide(IntegerWide),
    /// [`Integer`]: f32 repeated squaring.
    Integer(Integer),
    /// [`PolyWide`]: f64 `exp2(n·log2 x)`.
    PolyWide(PolyWide),
    /// [`PolyFine`]: f32 `exp2(n·log2 x)`, degree 6 / 5.
    PolyFine(PolyFine),
    /// [`PolyFast`]: f32 `exp2(n·log2 x)`, degree 5 / 3.
    PolyFast(PolyFast),
    /// [`Table`]: Mesa-style interpolated table (comparison only).
    Table(Table),
    /// [`Schlick`]: rational lobe substitute (comparison only).
    Schlick(Schlick),
    /// [`SphericalGaussian`]: `exp(n(x − 1))` lobe substitute (comparison only).
    SphericalGaussian(SphericalGaussian),
}

impl Kernel {
    /// Every kernel that applies to exponent `n`, in the order of the table in the
    /// [module docs](super) (the integer kernels only for integer `n`).
    ///
    /// ```
    /// use phong::power::Kernel;
    /// assert_eq!(Kernel::every(50.0).count(), 9);
    /// assert_eq!(Kernel::every(0.5).count(), 7);
    /// ```
    pub fn every(n: f32) -> impl Iterator<Item = Kernel> {
        [
            Some(Kernel::Exact(Exact::new(n))),
            IntegerWide::new(n).map(Kernel::IntegerWide),
            Integer::new(n).map(Kernel::Integer),
            Some(Kernel::PolyWide(PolyWide::new(n))),
            Some(Kernel::PolyFine(PolyFine::new(n))),
            Some(Kernel::PolyFast(PolyFast::new(n))),
            Some(Kernel::Table(Table::new(n))),
            Some(Kernel::Schlick(Schlick::new(n))),
            Some(Kernel::SphericalGaussian(SphericalGaussian::new(n))),
        ]
        .into_iter()
        .flatten()
    }

    /// The kernel's stated worst error at its exponent, or `None` for the lobe
    /// substitutes and the table, which have no bound worth stating (their measured
    /// errors are in `docs/accuracy.md`) and which [`Precision`] never picks.
    ///
    /// Each bound holds at every exponent the kernel accepts, for every base in `[0, 1]`
    /// (subnormals included): [`PolyFast`] and [`PolyFine`] state 4 for `0 < n < ¼`, where
    /// subnormal bases defeat their bit split (see [`PolyFast`]).
    ///
    /// ```
    /// use phong::power::{Kernel, PolyFast};
    /// let b = Kernel::PolyFast(PolyFast::new(10.0)).error_bound().unwrap();
    /// assert!(b.relative < 1e-3);
    /// // n = 0.1: 2⁻¹⁴⁹ (subnormal) comes out ≈ 2.9 times its 0.1st power.
    /// assert_eq!(Kernel::PolyFast(PolyFast::new(0.1)).error_bound().unwrap().relative, 4.0);
    /// ```
    #[must_use]
    pub fn error_bound(&self) -> Option<ErrorBound> {
        let n = self.exponent();
        match self {
            Kernel::Exact(_) | Kernel::IntegerWide(_) | Kernel::PolyWide(_) => {
                Some(ErrorBound { relative: 1.2e-7, ulps: 1.0 })
            }
            // Measured ≈ 0.5·n·2⁻²⁴ relative: stated with margin. No ulp bound: results
            // below 2⁻¹²⁶ are flushed to 0.
            Kernel::Integer(_) => Some(ErrorBound { relative: n.max(1.0) * 6.0e-8, ulps: f32::INFINITY }),
            // Subnormal bases at 0 < n < ¼: the unscaled bit split (see SUBNORMAL_SAFE_N).
            Kernel::PolyFine(_) | Kernel::PolyFast(_) if n > 0.0 && n < SUBNORMAL_SAFE_N => {
                Some(ErrorBound { relative: 4.0, ulps: f32::INFINITY })
            }
            Kernel::PolyFine(_) => Some(ErrorBound { relative: 1.0e-4, ulps: f32::INFINITY }),
            Kernel::PolyFast(_) => Some(ErrorBound { relative: 8.0e-4, ulps: f32::INFINITY }),
            Kernel::Table(_) | Kernel::Schlick(_) | Kernel::SphericalGaussian(_) => None,
        }
    }

    /// Estimated vector instructions per [`LANES`] samples on AVX-512: the cost model
    /// [`Precision::kernel`] minimises (checked against `benches/kernels.rs`).
    ///
    /// ```
    /// use phong::power::{Integer, Kernel};
    /// // n = 50 = 110010₂: 5 squarings + 2 products + 2 for the clamp.
    /// assert_eq!(Kernel::Integer(Integer::new(50.0).unwrap()).cost(), 9);
    /// ```
    #[must_use]
    pub fn cost(&self) -> u32 {
        let squarings_and_products = |n: f32| {
            let n = n as u32;
            if n == 0 { 0 } else { (31 - n.leading_zeros()) + n.count_ones() - 1 }
        };
        match self {
            Kernel::Exact(_) => 400,
            Kernel::IntegerWide(k) => 2 * squarings_and_products(k.exponent()) + 6,
            Kernel::Integer(k) => squarings_and_products(k.exponent()) + 2,
            Kernel::PolyWide(_) => 60,
            Kernel::PolyFine(_) => 29,
            Kernel::PolyFast(_) => 26,
            Kernel::Table(_) => 40,
            Kernel::Schlick(_) => 8,
            Kernel::SphericalGaussian(_) => 15,
        }
    }
}

impl PowerKernel for Kernel {
    fn exponent(&self) -> f32 {
        match self {
            Kernel::Exact(k) => k.exponent(),
            Kernel::IntegerWide(k) => k.exponent(),
            Kernel::Integer(k) => k.exponent(),
            Kernel::PolyWide(k) => k.exponent(),
            Kernel::PolyFine(k) => k.exponent(),
            Kernel::PolyFast(k) => k.exponent(),
            Kernel::Table(k) => k.exponent(),
            Kernel::Schlick(k) => k.exponent(),
            Kernel::SphericalGaussian(k) => k.exponent(),
        }
    }
    fn name(&self) -> &'static str {
        match self {
            Kernel::Exact(k) => k.name(),
            Kernel::IntegerWide(k) => k.name(),
            Kernel::Integer(k) => k.name(),
            Kernel::PolyWide(k) => k.name(),
            Kernel::PolyFine(k) => k.name(),
            Kernel::PolyFast(k) => k.name(),
            Kernel::Table(k) => k.name(),
            Kernel::Schlick(k) => k.name(),
            Kernel::SphericalGaussian(k) => k.name(),
        }
    }
    #[inline(always)]
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        match self {
            Kernel::Exact(k) => k.pow_block::<FMA>(xs),
            Kernel::IntegerWide(k) => k.pow_block::<FMA>(xs),
            Kernel::Integer(k) => k.pow_block::<FMA>(xs),
            Kernel::PolyWide(k) => k.pow_block::<FMA>(xs),
            Kernel::PolyFine(k) => k.pow_block::<FMA>(xs),
            Kernel::PolyFast(k) => k.pow_block::<FMA>(xs),
            Kernel::Table(k) => k.pow_block::<FMA>(xs),
            Kernel::Schlick(k) => k.pow_block::<FMA>(xs),
            Kernel::SphericalGaussian(k) => k.pow_block::<FMA>(xs),
        }
    }
    #[inline]
    fn shape(&self) -> super::Shape {
        match self {
            Kernel::IntegerWide(k) => k.shape(),
            Kernel::Integer(k) => k.shape(),
            Kernel::PolyFast(k) => k.shape(),
            Kernel::PolyFine(k) => k.shape(),
            _ => super::Shape::Opaque,
        }
    }
    const SHAPE_KIND: u8 = super::Shape::KIND_ANY;
    #[inline(always)]
    fn visit_concrete<V: super::KernelVisitor>(&self, visitor: V) -> V::Output {
        match self {
            Kernel::Exact(k) => visitor.visit(k),
            Kernel::IntegerWide(k) => visitor.visit(k),
            Kernel::Integer(k) => visitor.visit(k),
            Kernel::PolyWide(k) => visitor.visit(k),
            Kernel::PolyFine(k) => visitor.visit(k),
            Kernel::PolyFast(k) => visitor.visit(k),
            Kernel::Table(k) => visitor.visit(k),
            Kernel::Schlick(k) => visitor.visit(k),
            Kernel::SphericalGaussian(k) => visitor.visit(k),
        }
    }
}

/// What the shaded result is written to, which fixes how accurate the power must be.
///
/// "Model no more than the scene needs": [`kernel`](Precision::kernel) picks the cheapest
/// kernel whose stated error meets the tolerance for the material's exponent. Tolerances
/// are relative with the `2⁻¹⁴` floor of the [module docs](super), except
/// `F32Reference`, in ulps:
///
/// | tier | tolerance | why |
/// |---|---|---|
/// | `Srgb8` | 4e-3 | half an 8-bit sRGB code step at white: `½·(1/255)/(1.055/2.4) = 4.5e-3` |
/// | `Hdr10` | 1e-3 | about half a 10-bit step |
/// | `F16` | 2.4e-4 | half an f16 ulp, `2⁻¹²` |
/// | `F32Reference` | 4 ulp | an f32 reference, kernel only |
///
/// ```
/// use phong::power::{PowerKernel, Precision};
/// assert_eq!(Precision::Srgb8.kernel(0.5).name(), "poly-fast");
/// assert_eq!(Precision::F16.kernel(0.5).name(), "poly-fine");
/// assert_eq!(Precision::F32Reference.kernel(0.5).name(), "poly-wide");
/// assert_eq!(Precision::F32Reference.kernel(64.0).name(), "integer-wide");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Precision {
    /// 8-bit sRGB output (`Srgb8`): ≤ 4e-3 relative.
    Srgb8,
    /// 10-bit or HDR output: ≤ 1e-3 relative.
    Hdr10,
    /// Half-float output: ≤ 2.4e-4 relative.
    F16,
    /// An f32 reference: ≤ 4 ulp in the kernel. The default, as exact as `powf`.
    #[default]
    F32Reference,
}

/// Relative error an f32 `N·H` (or `R·V`) already carries, from its few roundings; `x^n`
/// multiplies it by `n`.
const INPUT_RELATIVE_ERROR: f32 = 2.7e-7;

impl Precision {
    /// Every tier, coarsest first.
    pub const ALL: [Precision; 4] = [Precision::Srgb8, Precision::Hdr10, Precision::F16, Precision::F32Reference];

    /// The relative tolerance (for `F32Reference`, 4 ulp expressed as the worst relative
    /// size of 4 ulp, `4·2⁻²³`).
    ///
    /// ```
    /// assert_eq!(phong::power::Precision::Hdr10.tolerance(), 1e-3);
    /// ```
    #[must_use]
    pub const fn tolerance(self) -> f32 {
        match self {
            Precision::Srgb8 => 4.0e-3,
            Precision::Hdr10 => 1.0e-3,
            Precision::F16 => 2.4e-4,
            Precision::F32Reference => 4.0 * f32::EPSILON,
        }
    }

    /// Whether a kernel with error bound `b` meets this tier.
    ///
    /// ```
    /// use phong::power::{ErrorBound, Precision};
    /// let b = ErrorBound { relative: 5e-4, ulps: f32::INFINITY };
    /// assert!(Precision::Hdr10.accepts(b) && !Precision::F16.accepts(b));
    /// ```
    #[must_use]
    pub fn accepts(self, b: ErrorBound) -> bool {
        match self {
            Precision::F32Reference => b.ulps <= 4.0,
            tier => b.relative <= tier.tolerance(),
        }
    }

    /// The cheapest kernel (by [`Kernel::cost`]) meeting this tier for exponent `n`.
    ///
    /// Candidates are [`Integer`], [`IntegerWide`] (integer `n` only), [`PolyFast`],
    /// [`PolyFine`], [`PolyWide`] and [`Exact`]; the table and the lobe substitutes are
    /// never chosen. Always succeeds ([`PolyWide`] meets every tier). For `0 < n < ¼`
    /// (a nearly flat lobe) the f32 polynomials do not meet any tier on subnormal bases
    /// and [`PolyWide`] is picked.
    ///
    /// ```
    /// use phong::power::{PowerKernel, Precision};
    /// // Integer n: f32 squaring is good to ≈ 0.6·n·2⁻²⁴, enough for 8-bit up to huge n...
    /// assert_eq!(Precision::Srgb8.kernel(1000.0).name(), "integer");
    /// // ...but at n = 2²⁰ its error (≈ 0.06) is not: the polynomial takes over.
    /// assert_eq!(Precision::Srgb8.kernel(1_048_576.0).name(), "poly-fast");
    /// // n = 0.1: poly-fast is off by 1.93 on subnormal bases; poly-wide is not.
    /// assert_eq!(Precision::Srgb8.kernel(0.1).name(), "poly-wide");
    /// ```
    #[must_use]
    pub fn kernel(self, n: f32) -> Kernel {
        let candidates = [
            Integer::new(n).map(Kernel::Integer),
            IntegerWide::new(n).map(Kernel::IntegerWide),
            Some(Kernel::PolyFast(PolyFast::new(n))),
            Some(Kernel::PolyFine(PolyFine::new(n))),
            Some(Kernel::PolyWide(PolyWide::new(n))),
            Some(Kernel::Exact(Exact::new(n))),
        ];
        candidates
            .into_iter()
            .flatten()
            .filter(|k| k.error_bound().is_some_and(|b| self.accepts(b)))
            .min_by_key(Kernel::cost)
            .unwrap_or(Kernel::PolyWide(PolyWide::new(n)))
    }

    /// The largest exponent at which this tier is reachable *end to end* from an f32 base:
    /// `x^n` turns the ≈ 2.7e-7 relative error of an f32 `N·H` into ≈ 2.7e-7·`n`, whatever
    /// the kernel. Up to this `n` the input's error alone stays within the tolerance (the
    /// kernel's own error comes on top); beyond it, compute `N·H` in f64 (`phong::f64`).
    ///
    /// `Srgb8`: ≈ 14 800, `Hdr10`: ≈ 3 700, `F16`: ≈ 890, `F32Reference`: ≈ 1.8 (an
    /// f32-accurate `x^n` is only meaningful for the kernel itself).
    ///
    /// ```
    /// use phong::power::Precision;
    /// assert!(Precision::F16.input_limit() < 1000.0); // n = 1000 cannot reach f16 from f32 N·H
    /// assert!(Precision::Srgb8.input_limit() > 10_000.0);
    /// ```
    #[must_use]
    pub fn input_limit(self) -> f32 {
        self.tolerance() / INPUT_RELATIVE_ERROR
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chooser_by_hand() {
        // n = 5: Integer costs 2 + 0 + 2 = 4 and is good to 3e-7: every relative tier.
        for p in [Precision::Srgb8, Precision::Hdr10, Precision::F16] {
            assert_eq!(p.kernel(5.0).name(), "integer", "{p:?}");
        }
        // F32Reference: Integer has no ulp bound (it flushes subnormal results): IntegerWide.
        assert_eq!(Precision::F32Reference.kernel(5.0).name(), "integer-wide");
        assert_eq!(Precision::F32Reference.kernel(2.0).name(), "integer-wide");
        // Non-integer: polynomial levels by tier.
        assert_eq!(Precision::Hdr10.kernel(12.5).name(), "poly-fast");
        assert_eq!(Precision::F16.kernel(12.5).name(), "poly-fine");
        // 0 < n < ¼: the f32 polynomials miss every tier on subnormal bases.
        for p in Precision::ALL {
            assert_eq!(p.kernel(0.1).name(), "poly-wide", "{p:?}");
            assert_eq!(p.kernel(0.2499).name(), "poly-wide", "{p:?}");
        }
        assert_eq!(Precision::Srgb8.kernel(0.25).name(), "poly-fast");
        assert_eq!(Precision::Srgb8.kernel(0.0).name(), "integer");
    }

    #[test]
    fn integer_kernels_only_where_cheaper() {
        // 4095 = 12 ones: 11 squarings + 11 products + 2 = 24 < 26 (poly-fast).
        assert_eq!(Precision::Srgb8.kernel(4095.0).name(), "integer");
        // 65535 = 16 ones: 15 + 15 + 2 = 32 > 26.
        assert_eq!(Precision::Srgb8.kernel(65535.0).name(), "poly-fast");
        // F16: the bound n·6e-8 passes 2.4e-4 only up to n = 4000.
        assert_eq!(Precision::F16.kernel(4000.0).name(), "integer");
        assert_eq!(Precision::F16.kernel(4001.0).name(), "poly-fine");
        // F32Reference: 8191 → 2·(12 + 12) + 6 = 54 < 60; 16383 → 2·(13 + 13) + 6 = 58;
        // 65535 → 2·(15 + 15) + 6 = 66 > 60.
        assert_eq!(Precision::F32Reference.kernel(8191.0).name(), "integer-wide");
        assert_eq!(Precision::F32Reference.kernel(65535.0).name(), "poly-wide");
    }
}
