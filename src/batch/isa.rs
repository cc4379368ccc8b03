//! The vector vocabulary of the hand-written [`uniform`](super::uniform) loop, for the two
//! x86-64 levels it is written for: AVX-512 (`pulp::x86::V4`, 16 lanes) and AVX2 + FMA
//! (`pulp::x86::V3`, 8 lanes).
//!
//! Each method is one or two instructions, `#[inline(always)]`, so that the loop compiles
//! inside the token's `vectorize` with the features enabled. The tokens make the intrinsics
//! safe to call: one exists only on a CPU that has the features (detected at run time with
//! `std`, at compile time without).

use core::arch::x86_64::{__m256, __m256d, __m512, __m512d, __mmask16, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LT_OQ};

use pulp::bytemuck::cast;
use pulp::x86::{V3, V4};

/// What the loop needs from an instruction set. `F` holds `W` f32 lanes, `D` half as many
/// f64 lanes, `M` a per-lane mask.
pub(super) trait Isa: Copy {
    /// f32 vector.
    type F: Copy;
    /// f64 vector (`W / 2` lanes).
    type D: Copy;
    /// Lane mask.
    type M: Copy;
    /// Lanes per register.
    const W: usize;

    /// Runs `op` with the instruction set's features enabled.
    fn vectorize<Op: pulp::NullaryFnOnce>(self, op: Op) -> Op::Output;

    fn splat(self, x: f32) -> Self::F;
    /// The first `W` values of `s` (which has at least `W`).
    fn load(self, s: &[f32]) -> Self::F;
    /// Writes the lanes to the first `W` values of `s`.
    fn store(self, s: &mut [f32], v: Self::F);
    fn mul(self, a: Self::F, b: Self::F) -> Self::F;
    /// `a·b + c`, fused.
    fn fmadd(self, a: Self::F, b: Self::F, c: Self::F) -> Self::F;
    /// `a·b − c`, fused.
    fn fmsub(self, a: Self::F, b: Self::F, c: Self::F) -> Self::F;
    /// `c − a·b`, fused.
    fn fnmadd(self, a: Self::F, b: Self::F, c: Self::F) -> Self::F;
    fn min(self, a: Self::F, b: Self::F) -> Self::F;
    fn max(self, a: Self::F, b: Self::F) -> Self::F;
    /// An approximation of `1/√x` for normal positive `x` (the loop adds one Newton step).
    fn rsqrt_approx(self, x: Self::F) -> Self::F;
    /// `a ≥ b` per lane (false for NaN).
    fn ge(self, a: Self::F, b: Self::F) -> Self::M;
    /// `a > b` per lane (false for NaN).
    fn gt(self, a: Self::F, b: Self::F) -> Self::M;
    /// `a < b` per lane (false for NaN).
    fn lt(self, a: Self::F, b: Self::F) -> Self::M;
    fn and(self, a: Self::M, b: Self::M) -> Self::M;
    /// Bit `i` set where lane `i` of the mask is set.
    fn bits(self, m: Self::M) -> u32;
    /// `a` where `m`, else 0.
    fn keep(self, m: Self::M, a: Self::F) -> Self::F;
    /// The two halves widened to f64 (low lanes first).
    fn widen(self, a: Self::F) -> [Self::D; 2];
    /// The inverse of `widen`, rounding each lane to f32 once.
    fn narrow(self, d: [Self::D; 2]) -> Self::F;
    fn mul_d(self, a: Self::D, b: Self::D) -> Self::D;
}

impl Isa for V4 {
    type F = __m512;
    type D = __m512d;
    type M = __mmask16;
    const W: usize = 16;

    #[inline(always)]
    fn vectorize<Op: pulp::NullaryFnOnce>(self, op: Op) -> Op::Output {
        V4::vectorize(self, op)
    }
    #[inline(always)]
    fn splat(self, x: f32) -> __m512 {
        self.avx512f._mm512_set1_ps(x)
    }
    #[inline(always)]
    fn load(self, s: &[f32]) -> __m512 {
        let a: [f32; 16] = s[..16].try_into().unwrap_or([0.0; 16]);
        cast(a)
    }
    #[inline(always)]
    fn store(self, s: &mut [f32], v: __m512) {
        s[..16].copy_from_slice(&cast::<__m512, [f32; 16]>(v));
    }
    #[inline(always)]
    fn mul(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_mul_ps(a, b)
    }
    #[inline(always)]
    fn fmadd(self, a: __m512, b: __m512, c: __m512) -> __m512 {
        self.avx512f._mm512_fmadd_ps(a, b, c)
    }
    #[inline(always)]
    fn fmsub(self, a: __m512, b: __m512, c: __m512) -> __m512 {
        self.avx512f._mm512_fmsub_ps(a, b, c)
    }
    #[inline(always)]
    fn fnmadd(self, a: __m512, b: __m512, c: __m512) -> __m512 {
        self.avx512f._mm512_fnmadd_ps(a, b, c)
    }
    #[inline(always)]
    fn min(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_min_ps(a, b)
    }
    #[inline(always)]
    fn max(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_max_ps(a, b)
    }
    /// `vrsqrt14ps`: relative error ≤ 2⁻¹⁴.
    #[inline(always)]
    fn rsqrt_approx(self, x: __m512) -> __m512 {
        self.avx512f._mm512_rsqrt14_ps(x)
    }
    #[inline(always)]
    fn ge(self, a: __m512, b: __m512) -> __mmask16 {
        self.avx512f._mm512_cmp_ps_mask::<_CMP_GE_OQ>(a, b)
    }
    #[inline(always)]
    fn gt(self, a: __m512, b: __m512) -> __mmask16 {
        self.avx512f._mm512_cmp_ps_mask::<_CMP_GT_OQ>(a, b)
    }
    #[inline(always)]
    fn lt(self, a: __m512, b: __m512) -> __mmask16 {
        self.avx512f._mm512_cmp_ps_mask::<_CMP_LT_OQ>(a, b)
    }
    #[inline(always)]
    fn and(self, a: __mmask16, b: __mmask16) -> __mmask16 {
        a & b
    }
    #[inline(always)]
    fn bits(self, m: __mmask16) -> u32 {
        u32::from(m)
    }
    #[inline(always)]
    fn keep(self, m: __mmask16, a: __m512) -> __m512 {
        self.avx512f._mm512_maskz_mov_ps(m, a)
    }
    #[inline(always)]
    fn widen(self, a: __m512) -> [__m512d; 2] {
        [
            self.avx512f._mm512_cvtps_pd(self.avx512f._mm512_castps512_ps256(a)),
            self.avx512f._mm512_cvtps_pd(self.avx512dq._mm512_extractf32x8_ps::<1>(a)),
        ]
    }
    #[inline(always)]
    fn narrow(self, [lo, hi]: [__m512d; 2]) -> __m512 {
        self.avx512dq._mm512_insertf32x8::<1>(
            self.avx512f._mm512_castps256_ps512(self.avx512f._mm512_cvtpd_ps(lo)),
            self.avx512f._mm512_cvtpd_ps(hi),
        )
    }
    #[inline(always)]
    fn mul_d(self, a: __m512d, b: __m512d) -> __m512d {
        self.avx512f._mm512_mul_pd(a, b)
    }
}

impl Isa for V3 {
    type F = __m256;
    type D = __m256d;
    type M = __m256;
    const W: usize = 8;

    #[inline(always)]
    fn vectorize<Op: pulp::NullaryFnOnce>(self, op: Op) -> Op::Output {
        V3::vectorize(self, op)
    }
    #[inline(always)]
    fn splat(self, x: f32) -> __m256 {
        self.avx._mm256_set1_ps(x)
    }
    #[inline(always)]
    fn load(self, s: &[f32]) -> __m256 {
        let a: [f32; 8] = s[..8].try_into().unwrap_or([0.0; 8]);
        cast(a)
    }
    #[inline(always)]
    fn store(self, s: &mut [f32], v: __m256) {
        s[..8].copy_from_slice(&cast::<__m256, [f32; 8]>(v));
    }
    #[inline(always)]
    fn mul(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_mul_ps(a, b)
    }
    #[inline(always)]
    fn fmadd(self, a: __m256, b: __m256, c: __m256) -> __m256 {
        self.fma._mm256_fmadd_ps(a, b, c)
    }
    #[inline(always)]
    fn fmsub(self, a: __m256, b: __m256, c: __m256) -> __m256 {
        self.fma._mm256_fmsub_ps(a, b, c)
    }
    #[inline(always)]
    fn fnmadd(self, a: __m256, b: __m256, c: __m256) -> __m256 {
        self.fma._mm256_fnmadd_ps(a, b, c)
    }
    #[inline(always)]
    fn min(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_min_ps(a, b)
    }
    #[inline(always)]
    fn max(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_max_ps(a, b)
    }
    /// `vrsqrtps`: relative error ≤ 1.5·2⁻¹² (Intel's bound), so one Newton step leaves
    /// ≈ 3.4·2⁻²⁴ (about 2 ulp) — the loop does one.
    #[inline(always)]
    fn rsqrt_approx(self, x: __m256) -> __m256 {
        self.avx._mm256_rsqrt_ps(x)
    }
    #[inline(always)]
    fn ge(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_cmp_ps::<_CMP_GE_OQ>(a, b)
    }
    #[inline(always)]
    fn gt(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_cmp_ps::<_CMP_GT_OQ>(a, b)
    }
    #[inline(always)]
    fn lt(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_cmp_ps::<_CMP_LT_OQ>(a, b)
    }
    #[inline(always)]
    fn and(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_and_ps(a, b)
    }
    #[inline(always)]
    fn bits(self, m: __m256) -> u32 {
        self.avx._mm256_movemask_ps(m) as u32
    }
    #[inline(always)]
    fn keep(self, m: __m256, a: __m256) -> __m256 {
        self.avx._mm256_and_ps(m, a)
    }
    #[inline(always)]
    fn widen(self, a: __m256) -> [__m256d; 2] {
        [
            self.avx._mm256_cvtps_pd(self.avx._mm256_castps256_ps128(a)),
            self.avx._mm256_cvtps_pd(self.avx._mm256_extractf128_ps::<1>(a)),
        ]
    }
    #[inline(always)]
    fn narrow(self, [lo, hi]: [__m256d; 2]) -> __m256 {
        self.avx._mm256_set_m128(self.avx._mm256_cvtpd_ps(hi), self.avx._mm256_cvtpd_ps(lo))
    }
    #[inline(always)]
    fn mul_d(self, a: __m256d, b: __m256d) -> __m256d {
        self.avx._mm256_mul_pd(a, b)
    }
}
