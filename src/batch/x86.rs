//! [`Isa`] for the two x86-64 levels the hand-written loop is written for: AVX-512
//! (`pulp::x86::V4`, 16 lanes) and AVX2 + FMA (`pulp::x86::V3`, 8 lanes).

use core::arch::x86_64::{
    __m256, __m256d, __m256i, __m512, __m512d, __m512i, __mmask16, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LE_OQ, _CMP_LT_OQ,
};

use pulp::bytemuck::cast;
use pulp::x86::{V3, V4};

use super::isa::{Body, Isa};

/// A [`Body`] as pulp's closure type.
struct Run<Op>(Op);

impl<Op: Body> pulp::NullaryFnOnce for Run<Op> {
    type Output = Op::Output;
    #[inline(always)]
    fn call(self) -> Op::Output {
        self.0.call()
    }
}

impl Isa for V4 {
    type F = __m512;
    type D = __m512d;
    type M = __mmask16;
    type I = __m512i;
    const W: usize = 16;
    const FMA: bool = true;
    const ROOM: bool = false;

    #[inline(always)]
    fn vectorize<Op: Body>(self, op: Op) -> Op::Output {
        V4::vectorize(self, Run(op))
    }
    #[inline(always)]
    fn splat(self, x: f32) -> __m512 {
        self.avx512f._mm512_set1_ps(x)
    }
    #[inline(always)]
    fn add(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_add_ps(a, b)
    }
    #[inline(always)]
    fn sub(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_sub_ps(a, b)
    }
    #[inline(always)]
    fn div(self, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_div_ps(a, b)
    }
    #[inline(always)]
    fn abs(self, a: __m512) -> __m512 {
        self.avx512f._mm512_abs_ps(a)
    }
    #[inline(always)]
    fn select(self, m: __mmask16, a: __m512, b: __m512) -> __m512 {
        self.avx512f._mm512_mask_blend_ps(m, b, a)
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
    fn le(self, a: __m512, b: __m512) -> __mmask16 {
        self.avx512f._mm512_cmp_ps_mask::<_CMP_LE_OQ>(a, b)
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
    #[inline(always)]
    fn splat_i(self, x: i32) -> __m512i {
        self.avx512f._mm512_set1_epi32(x)
    }
    #[inline(always)]
    fn to_bits(self, a: __m512) -> __m512i {
        self.avx512f._mm512_castps_si512(a)
    }
    #[inline(always)]
    fn of_bits(self, a: __m512i) -> __m512 {
        self.avx512f._mm512_castsi512_ps(a)
    }
    #[inline(always)]
    fn add_i(self, a: __m512i, b: __m512i) -> __m512i {
        self.avx512f._mm512_add_epi32(a, b)
    }
    #[inline(always)]
    fn sub_i(self, a: __m512i, b: __m512i) -> __m512i {
        self.avx512f._mm512_sub_epi32(a, b)
    }
    #[inline(always)]
    fn shr23(self, a: __m512i) -> __m512i {
        self.avx512f._mm512_srai_epi32::<23>(a)
    }
    #[inline(always)]
    fn shl23(self, a: __m512i) -> __m512i {
        self.avx512f._mm512_slli_epi32::<23>(a)
    }
    #[inline(always)]
    fn to_f32(self, a: __m512i) -> __m512 {
        self.avx512f._mm512_cvtepi32_ps(a)
    }
    #[inline(always)]
    fn max_i(self, a: __m512i, b: __m512i) -> __m512i {
        self.avx512f._mm512_max_epi32(a, b)
    }
    #[inline(always)]
    fn min_i(self, a: __m512i, b: __m512i) -> __m512i {
        self.avx512f._mm512_min_epi32(a, b)
    }
    #[inline(always)]
    fn and_i(self, a: __m512i, b: __m512i) -> __m512i {
        self.avx512f._mm512_and_si512(a, b)
    }
    /// `vscalefps` with a zeroing mask: `a·2^⌊k⌋`, exact where the result is normal.
    #[inline(always)]
    fn mul_pow2_keep(self, m: __mmask16, a: __m512, k: __m512, _p2: __m512) -> __m512 {
        self.avx512f._mm512_maskz_scalef_ps(m, a, k)
    }
}

impl Isa for V3 {
    type F = __m256;
    type D = __m256d;
    type M = __m256;
    type I = __m256i;
    const W: usize = 8;
    const FMA: bool = true;
    const ROOM: bool = false;

    #[inline(always)]
    fn vectorize<Op: Body>(self, op: Op) -> Op::Output {
        V3::vectorize(self, Run(op))
    }
    #[inline(always)]
    fn splat(self, x: f32) -> __m256 {
        self.avx._mm256_set1_ps(x)
    }
    #[inline(always)]
    fn add(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_add_ps(a, b)
    }
    #[inline(always)]
    fn sub(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_sub_ps(a, b)
    }
    #[inline(always)]
    fn div(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_div_ps(a, b)
    }
    #[inline(always)]
    fn abs(self, a: __m256) -> __m256 {
        self.avx._mm256_andnot_ps(self.avx._mm256_set1_ps(-0.0), a)
    }
    #[inline(always)]
    fn select(self, m: __m256, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_blendv_ps(b, a, m)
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
    fn le(self, a: __m256, b: __m256) -> __m256 {
        self.avx._mm256_cmp_ps::<_CMP_LE_OQ>(a, b)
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
    #[inline(always)]
    fn splat_i(self, x: i32) -> __m256i {
        self.avx._mm256_set1_epi32(x)
    }
    #[inline(always)]
    fn to_bits(self, a: __m256) -> __m256i {
        self.avx._mm256_castps_si256(a)
    }
    #[inline(always)]
    fn of_bits(self, a: __m256i) -> __m256 {
        self.avx._mm256_castsi256_ps(a)
    }
    #[inline(always)]
    fn add_i(self, a: __m256i, b: __m256i) -> __m256i {
        self.avx2._mm256_add_epi32(a, b)
    }
    #[inline(always)]
    fn sub_i(self, a: __m256i, b: __m256i) -> __m256i {
        self.avx2._mm256_sub_epi32(a, b)
    }
    #[inline(always)]
    fn shr23(self, a: __m256i) -> __m256i {
        self.avx2._mm256_srai_epi32::<23>(a)
    }
    #[inline(always)]
    fn shl23(self, a: __m256i) -> __m256i {
        self.avx2._mm256_slli_epi32::<23>(a)
    }
    #[inline(always)]
    fn to_f32(self, a: __m256i) -> __m256 {
        self.avx._mm256_cvtepi32_ps(a)
    }
    #[inline(always)]
    fn max_i(self, a: __m256i, b: __m256i) -> __m256i {
        self.avx2._mm256_max_epi32(a, b)
    }
    #[inline(always)]
    fn min_i(self, a: __m256i, b: __m256i) -> __m256i {
        self.avx2._mm256_min_epi32(a, b)
    }
    #[inline(always)]
    fn and_i(self, a: __m256i, b: __m256i) -> __m256i {
        self.avx2._mm256_and_si256(a, b)
    }
}
