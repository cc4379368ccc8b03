//! Specular power kernels: interchangeable ways to compute the `x^n` of a specular lobe,
//! each with a measured error contract, and a [`Precision`] setting that picks the cheapest
//! kernel good enough for what you write the result to.
//!
//! The lobes of [`reflection`](crate::reflection) (the reflection *model*, Phong's `(R·V)^n`
//! and Blinn's `(N·H)^n`) end in one power `x^n` with `x = clamp(base, 0, 1)`. That power
//! is the hot spot of shading; this module only replaces *how* it is computed. Where it is
//! called from, the per-pixel *shading scheme* (flat, Gouraud or Phong shading), is a
//! different concern again. [`Lighting::shade`](crate::Lighting::shade) always uses
//! [`Exact`]; [`Lighting::shade_with`](crate::Lighting::shade_with) and the
//! [`batch`](crate::batch) entry point take a kernel.
//!
//! | kernel | computes | worst relative error ¹ | use |
//! |---|---|---|---|
//! | [`Exact`] | `powf` (std or libm) | 0.54 ulp (6.1e-8) | the default and the reference |
//! | [`IntegerWide`] | repeated squaring in f64, integer `n` | 0.50 ulp (6.0e-8) | f32 reference, integer `n` |
//! | [`Integer`] | repeated squaring in f32, integer `n` | ≈ 0.5·`n`·2⁻²⁴ (2.8e-5 at 1000) | cheapest for integer `n` |
//! | [`PolyWide`] | `exp2(n·log2 x)`, f64 polynomials | 0.63 ulp (6.0e-8) | f32 reference, any `n` |
//! | [`PolyFine`] | `exp2(n·log2 x)`, degree 6 / 5 | 5.3e-5 ² | f16, 10-bit |
//! | [`PolyFast`] | `exp2(n·log2 x)`, degree 5 / 3 | 5.5e-4 ² | 8-bit and 10-bit |
//! | [`Table`] | 256-interval table, linear interpolation (Mesa) | 1.8e-3 (n = 5) … 4.0 (n = 1000) | comparison only |
//! | [`Schlick`] | `x / (n − n·x + x)` | 5.3e2 … 1.5e3 | lobe substitute, comparison only |
//! | [`SphericalGaussian`] | `exp(n·(x − 1))` | 9.9e3 (n = ½) … 4.8e-2 (n = 1000) | lobe substitute, comparison only |
//!
//! ¹ Measured against an f64 reference over every f32 in `[1 − 2⁻¹¹, 1]` plus a dense sweep
//! of `[0, 1]`, for `n` in {0.5, 1, 5, 10, 50, 128, 500, 1000}; see each type and
//! `docs/accuracy.md` (regenerate with `cargo run --release --example tradeoff`).
//!
//! ² For `n ≥ ¼`. For `0 < n < ¼` subnormal bases give up to 3.2 (the bit split does not
//! rescale them): [`Kernel::error_bound`] states 4 there and [`Precision`] picks
//! [`PolyWide`] instead. Every stated bound holds at every exponent and base (subnormals
//! included); `tests/power_contracts.rs` checks the edge exponents down to `1e-6` and up to
//! `f32::MAX`.
//!
//! # How the error is measured
//! With `r = x^n` computed in f64 from the f32 input `x`, and `k` the kernel's result:
//! - **relative error** `|k − r| / max(r, 2⁻¹⁴)`: relative above `2⁻¹⁴ ≈ 6.1e-5` (the
//!   smallest normal f16), absolute `· 2⁻¹⁴` below, where no 8-bit, 10-bit or f16 output
//!   can tell values apart at that precision;
//! - **ulp error** `|k − r| / ulp(r)` with `ulp(r) = 2^(⌊log2 max(r, 2⁻¹²⁶)⌋ − 23)`: the f32
//!   spacing at `r` (subnormal spacing below `2⁻¹²⁶`).
//!
//! # Shared behaviour (the contract every kernel keeps)
//! - `x` is clamped to `[0, 1]` first, so `x` slightly above 1 (rounding of `N·H`) gives 1
//!   and negative `x` gives `0^n`.
//! - The exponent is read as `clamp(n, 0, f32::MAX)` (NaN as 0) by every constructor, so an
//!   infinite `n` cannot make `0·∞`. `n = 0` gives 1 for every `x`, including `0^0 = 1`.
//! - Results are in `[0, 1]`, never negative, never NaN for non-NaN `x`, for every `n`
//!   (huge `n` underflows to 0, `1^n = 1`). A NaN `x` gives an unspecified value; through
//!   [`Lighting::shade_with`](crate::Lighting::shade_with) a NaN normal still gives a NaN
//!   colour (the diffuse sum carries it).
//!
//! # The input's own error
//! `x^n` multiplies the relative error of `x` by `n`: an f32 `N·H` carries about 2.7e-7
//! relative error, so even a perfect kernel's output is off by ≈ 2.7e-7·`n`. The kernel
//! contracts above are against the exact power *of the f32 input*; which output precision is
//! reachable end to end at which `n` is [`Precision::input_limit`].

mod exact;
mod integer;
pub(crate) mod poly;
mod precision;
mod schlick;
pub(crate) mod shade_with;
mod spherical_gaussian;
mod table;

pub use exact::Exact;
pub use integer::{Integer, IntegerWide};
pub use poly::{PolyFast, PolyFine, PolyWide};
pub use precision::{ErrorBound, Kernel, Precision};
pub use schlick::Schlick;
pub use spherical_gaussian::SphericalGaussian;
pub use table::Table;

/// Lanes per block: the batch path evaluates kernels 16 at a time (one AVX-512 register).
pub const LANES: usize = 16;

/// A way to compute the specular power `clamp(x, 0, 1)^n` for a fixed exponent `n`.
///
/// Each kernel is built once per material (`Kernel::new(n)`-style constructors precompute
/// what they need) and then evaluated per sample. All kernels keep the shared contract of
/// the [module docs](self): clamp `x`, `n = 0 → 1`, results in `[0, 1]`.
///
/// ```
/// use phong::power::{PowerKernel, Exact, PolyFast};
/// // 0.5^2 = 0.25, by hand.
/// assert_eq!(Exact::new(2.0).pow(0.5), 0.25);
/// assert!((PolyFast::new(2.0).pow(0.5) - 0.25).abs() <= 0.25 * 1e-3);
/// ```
pub trait PowerKernel: Copy + core::fmt::Debug {
    /// The exponent `n` this kernel computes (after the constructor's clamp to `[0, f32::MAX]`).
    fn exponent(&self) -> f32;

    /// A short name for tables and charts, e.g. `"poly-fast"`.
    fn name(&self) -> &'static str;

    /// `clamp(x, 0, 1)^n` for one base, with plain multiply-adds (no FMA).
    ///
    /// The scalar entry point; [`pow_block`](PowerKernel::pow_block) is the same
    /// computation for [`LANES`] bases at once.
    #[inline]
    fn pow(&self, x: f32) -> f32 {
        let mut b = [x; LANES];
        self.pow_block::<false>(&mut b);
        b[0]
    }

    /// `clamp(x, 0, 1)^n` for each of the [`LANES`] bases in `xs`, in place.
    ///
    /// `FMA = true` lets the kernel fuse multiply-adds; it is meant for code compiled for a
    /// target with FMA (the [`batch`](crate::batch) path sets it per detected CPU). Without
    /// hardware FMA it is correct but slow. Results with and without FMA differ only by
    /// rounding, well inside the kernel's stated error.
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]);

    /// What the batch path's hand-written vector loops may compute instead of calling
    /// [`pow_block`](PowerKernel::pow_block): an implementation detail of this crate's own
    /// kernels. The default, [`Shape::Opaque`], is always correct.
    #[doc(hidden)]
    #[inline]
    fn shape(&self) -> Shape {
        Shape::Opaque
    }

    /// Which [`Shape`] variant [`shape`](PowerKernel::shape) returns, known at compile time
    /// (one of the `Shape::KIND_*` values), so that the batch path compiles its loop only for
    /// that one (and [`Shape::Opaque`]): an implementation detail, like `shape`.
    #[doc(hidden)]
    const SHAPE_KIND: u8 = Shape::KIND_OPAQUE;

    /// Calls `visitor` with the concrete kernel behind `self`: `self` itself for every kernel
    /// type but the run-time [`Kernel`] enum, which passes the kernel it holds. The batch path
    /// uses it so that a `Kernel` runs the loop compiled for its concrete type (with the
    /// common scene's own copy) instead of a copy for the enum: an implementation detail,
    /// like `shape`.
    #[doc(hidden)]
    #[inline(always)]
    fn visit_concrete<V: KernelVisitor>(&self, visitor: V) -> V::Output
    where
        Self: Sized,
    {
        visitor.visit(self)
    }
}

/// What [`PowerKernel::visit_concrete`] calls: a generic function over the kernel type, as a
/// trait (Rust has no generic closures). An implementation detail of the batch path.
#[doc(hidden)]
pub trait KernelVisitor {
    /// What the visit returns.
    type Output;
    /// Called once, with the concrete kernel.
    fn visit<K: PowerKernel>(self, kernel: &K) -> Self::Output;
}

/// A kernel's computation in a form the batch path can inline into explicit vector code
/// (not part of the stable API; see [`PowerKernel::shape`]).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// `x^n` by repeated squaring in f32, with bases below `below` flushed to 0 ([`Integer`]).
    Integer {
        /// The exponent.
        n: u32,
        /// Bases below this give results below `2⁻¹²⁶`.
        below: f32,
    },
    /// `x^n` by repeated squaring in f64, rounded once to f32 ([`IntegerWide`]).
    IntegerWide {
        /// The exponent.
        n: u32,
        /// Bases below this give results that round to 0 in f32.
        below: f32,
    },
    /// `exp2(n·log2 x)` with [`PolyFast`]'s polynomials, as its `pow_block` computes it.
    PolyFast {
        /// The exponent.
        n: f32,
    },
    /// `exp2(n·log2 x)` with [`PolyFine`]'s polynomials, as its `pow_block` computes it.
    PolyFine {
        /// The exponent.
        n: f32,
    },
    /// Only [`PowerKernel::pow_block`] knows.
    Opaque,
}

impl Shape {
    /// [`PowerKernel::SHAPE_KIND`]: always [`Shape::Opaque`].
    pub const KIND_OPAQUE: u8 = 0;
    /// Always [`Shape::Integer`].
    pub const KIND_INTEGER: u8 = 1;
    /// Always [`Shape::IntegerWide`].
    pub const KIND_INTEGER_WIDE: u8 = 2;
    /// Always [`Shape::PolyFast`].
    pub const KIND_POLY_FAST: u8 = 3;
    /// Always [`Shape::PolyFine`].
    pub const KIND_POLY_FINE: u8 = 4;
    /// Any variant, decided per value (the [`Kernel`] enum).
    pub const KIND_ANY: u8 = 5;
}

/// `a·b + c`, fused when `FMA` (and `std`, which provides `mul_add`) is on.
#[inline(always)]
pub(crate) fn mad<const FMA: bool>(a: f32, b: f32, c: f32) -> f32 {
    #[cfg(feature = "std")]
    if FMA {
        return a.mul_add(b, c);
    }
    a * b + c
}

/// `a·b + c` in f64, fused when `FMA` (and `std`) is on.
#[inline(always)]
pub(crate) fn mad64<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(feature = "std")]
    if FMA {
        return a.mul_add(b, c);
    }
    a * b + c
}

/// Horner's scheme `c₀ + t·(c₁ + t·(c₂ + …))`: one multiply-add per coefficient.
#[inline(always)]
pub(crate) fn horner<const FMA: bool, const N: usize>(c: &[f32; N], t: f32) -> f32 {
    let mut r = c[N - 1];
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        r = mad::<FMA>(r, t, c[i]);
    }
    r
}

/// Horner's scheme in f64.
#[inline(always)]
pub(crate) fn horner64<const FMA: bool, const N: usize>(c: &[f64; N], t: f64) -> f64 {
    let mut r = c[N - 1];
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        r = mad64::<FMA>(r, t, c[i]);
    }
    r
}

/// `x` clamped to `[0, 1]`; NaN stays NaN (two compares, branch-free when vectorised).
#[inline(always)]
pub(crate) fn clamp_unit(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

/// The exponent every constructor stores: `clamp(n, 0, f32::MAX)`, NaN read as 0.
#[inline]
pub(crate) fn sanitize_exponent(n: f32) -> f32 {
    if n > 0.0 { n.min(f32::MAX) } else { 0.0 }
}

/// `clamp(x, 0, 1)^n` for every element of `xs`, in place, with `kernel`: the kernel's
/// block code run over a slice, vectorised and dispatched on the CPU like
/// [`batch`](crate::batch) (AVX-512, AVX2+FMA or baseline).
///
/// ```
/// use phong::power::{pow_slice, Integer};
/// let mut xs = [0.5, 1.0, 0.0, 2.0, 0.25];
/// pow_slice(&Integer::new(2.0).unwrap(), &mut xs);
/// assert_eq!(xs, [0.25, 1.0, 0.0, 1.0, 0.0625]);
/// ```
pub fn pow_slice<K: PowerKernel>(kernel: &K, xs: &mut [f32]) {
    pow_slice_dispatch(kernel, xs);
}

#[cfg(feature = "simd")]
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "aarch64+neon",
))]
fn pow_slice_dispatch<K: PowerKernel>(kernel: &K, xs: &mut [f32]) {
    if multiversion::target::target_cfg_f!(target_feature = "fma") {
        pow_slice_blocks::<K, true>(kernel, xs);
    } else {
        pow_slice_blocks::<K, false>(kernel, xs);
    }
}

/// Without the `simd` feature: the build's own target features.
#[cfg(not(feature = "simd"))]
fn pow_slice_dispatch<K: PowerKernel>(kernel: &K, xs: &mut [f32]) {
    pow_slice_blocks::<K, { cfg!(target_feature = "fma") }>(kernel, xs);
}

#[inline(always)]
fn pow_slice_blocks<K: PowerKernel, const FMA: bool>(kernel: &K, xs: &mut [f32]) {
    let mut chunks = xs.chunks_exact_mut(LANES);
    for c in &mut chunks {
        let mut b = [0.0; LANES];
        b.copy_from_slice(c);
        kernel.pow_block::<FMA>(&mut b);
        c.copy_from_slice(&b);
    }
    let rest = chunks.into_remainder();
    if !rest.is_empty() {
        let mut b = [0.0; LANES];
        b[..rest.len()].copy_from_slice(rest);
        kernel.pow_block::<FMA>(&mut b);
        rest.copy_from_slice(&b[..rest.len()]);
    }
}
