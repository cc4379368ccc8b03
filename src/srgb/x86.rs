//! The batch encoders on x86-64: AVX-512 (`pulp::x86::V4`, 16 pixels a step) and AVX2 + FMA
//! (`V3`, 8 pixels), from planar linear RGB straight to interleaved bytes in registers.
//!
//! # Method
//! A table lookup per value (the single-value encoder, [`super::fast`]) would need a gather,
//! so the vector code estimates the code value with float arithmetic and decides exactly
//! only where the estimate cannot:
//!
//! 1. Clamp to [0, 1) (NaN and negatives to 0; 1 and above to the float below 1, which
//!    encodes to 255 as 1 does).
//! 2. Below the knee (`x < 0.0031308`, the reference's test): the code value is the line
//!    `255 · 12.92 · x`.
//! 3. Above it, with `x = 2^e · m` (`m` in [1, 2) from the mantissa bits, `e` from −9 to −1):
//!    `255 · (1.055 · x^(5/12) − 0.055) = scale(e) · m^(5/12) − 14.025`, the scale from a
//!    16-entry in-register table indexed by the exponent's low bits (`vpermps`, one
//!    instruction; on AVX2 an 8-entry `vpermps` and one blend for e = −9). `m^(5/12)`:
//!    - AVX-512: the quadratic of `m`'s sixteenth of [1, 2] (its top four mantissa bits),
//!      `c₀ + c₁·m + c₂·m²`, the three coefficients from three more 16-entry `vpermps`
//!      ([`SEG16`], Chebyshev interpolation on each segment): two fused multiply-adds.
//!    - AVX2 (8-entry permutes would need two lookups and a blend per coefficient): a
//!      degree-6 polynomial on all of [1, 2] ([`POLY8`]), divided by its m⁶ coefficient
//!      (folded into [`SCALE8`]), so that Horner's first step is an addition.
//! 4. The estimate `a`, scaled by 2^S (exactly: the constants are scaled by a power of two),
//!    is converted to the integer `q = round(2^S · a)`; `w = q + 2^(S−1) + 2^(S−12)` has the
//!    code `⌊a + ½⌋` in its bits S.. and how close `a + ½` is to an integer in the bits below
//!    (AVX2 adds `2^(S−1) + 2^(S−12)` inside its last fused operations instead, exactly: the
//!    offsets stay representable). A lane is *sure* when `a + ½` is at least 2⁻¹² from an
//!    integer — the bits S−11 ..= S−1 of `w` not all zero — and its code is then exact as
//!    long as the estimate before its last two roundings (to f32, to an integer: together
//!    under 2⁻¹⁶ codes) is within `2⁻¹² − 2⁻¹⁶` of the true code value.
//! 5. The bytes are assembled in registers (each channel's code lands at its byte: S = 16
//!    for green, moved from byte 2 to byte 1 by a byte shift for red; blue at S = 24 with an
//!    unsigned conversion on AVX-512), shuffled to RGB or RGBA order and stored; the few
//!    unsure lanes (a band 2⁻¹¹ codes wide: one value in 2048 if code values are spread
//!    evenly, one 16-pixel step in about 40) are then rewritten by the single-value encoder.
//!
//! Measured (`cargo run --release --example srgb_speed`, shared 2-vCPU Xeon, AVX-512, load
//! 4–6): 0.65 ns a pixel on AVX-512, 1.35 ns with AVX2 forced, against 47 ns for the f64
//! curve; see `docs/performance.md` for what did and did not move the AVX-512 time.
//!
//! # Error
//! The estimates' worst errors, measured over every f32 in [0.0031308, 1) (the f32
//! arithmetic emulated with `mul_add` in [`estimate`], checked by
//! `tests/srgb_exhaustive.rs`): AVX-512 1.107e-4 codes at x = 0.500 013, AVX2 1.065e-4
//! codes at x = 0.998 996 (the top octaves, where a relative error weighs most), under the
//! 2⁻¹² − 2⁻¹⁶ = 2.29e-4 the sure test needs (the test asserts it). Exactness does not rest
//! on this argument alone: the exhaustive test checks every f32 in [0, 1] through every
//! loop, RGB and RGBA.

use core::arch::x86_64::{__m256, __m256i, __m512, __m512i, _CMP_GE_OQ, _MM_MANT_NORM_1_2, _MM_MANT_SIGN_ZERO};

use pulp::bytemuck::cast;
use pulp::x86::{V3, V4};

use super::fast;
use super::tables::{POLY8, SCALE8, SCALE16, SEG16};

/// `255 · 0.055` and `255 · 12.92`: the power part's offset and the line below the knee.
const OFFSET: f32 = 14.025;
const LINE: f32 = 3_294.6;
/// Where the curve switches from the line to the power (IEC 61966-2-1); `x < f32(0.0031308)`
/// is `x ≤ 0.0031308` (the literal rounds up), the reference's test.
const KNEE: f32 = 0.003_130_8;
/// The float below 1, which encodes to 255 like 1 itself.
const ALMOST_ONE: f32 = 1.0 - f32::EPSILON / 2.0;
/// The unsure band is 2^−BAND codes wide: `a + ½` within 2^−(BAND+1) of an integer.
const BAND: u32 = 11;

/// For a code landing at bit `s`: `w = q + add(s)` (½ code, plus half the band so that the
/// band is `w mod 2^s < 2^(s−BAND)`), and the bits that are all zero in the band.
const fn add(s: u32) -> u32 {
    (1 << (s - 1)) + (1 << (s - BAND - 1))
}
const fn sure_bits(s: u32) -> u32 {
    (((1u64 << s) - 1) & !((1u64 << (s - BAND)) - 1)) as u32
}

/// `[1, 2, 3, 5, 6, 7, …]` per 128-bit lane: the R, G, B bytes of four `[_, R, G, B]` words.
const RGB_BYTES: [i8; 16] = [1, 2, 3, 5, 6, 7, 9, 10, 11, 13, 14, 15, -1, -1, -1, -1];
/// `[1, 2, 3, 0, …]`: `[A, R, G, B]` words to `[R, G, B, A]`.
const RGBA_BYTES: [i8; 16] = [1, 2, 3, 0, 5, 6, 7, 4, 9, 10, 11, 8, 13, 14, 15, 12];

/// One channel's constants for AVX-512, its code landing at bit `S`.
#[derive(Clone, Copy)]
struct Chan16 {
    scale: __m512,
    seg: [__m512; 3],
    offset: __m512,
    line: __m512,
    add: __m512i,
    sure: __m512i,
}

impl Chan16 {
    #[inline(always)]
    fn new<const S: u32>(simd: V4) -> Chan16 {
        let f = simd.avx512f;
        let q = (1u64 << S) as f32; // exact: a power of two
        let mut scale = [0.0f32; 16];
        for (e, &s) in (-9i32..).zip(&SCALE16) {
            // Octave e sits at the biased exponent's low 4 bits, which is what vpermps reads.
            scale[((e + 127) & 15) as usize] = s * q;
        }
        Chan16 {
            scale: cast(scale),
            seg: SEG16.map(cast),
            offset: f._mm512_set1_ps(OFFSET * q),
            line: f._mm512_set1_ps(LINE * q),
            add: f._mm512_set1_epi32(add(S) as i32),
            sure: f._mm512_set1_epi32(sure_bits(S) as i32),
        }
    }
}

/// `w` for 16 values (see the module docs, steps 1–4): five floating-point operations.
#[inline(always)]
fn estimate16<const UNSIGNED: bool>(simd: V4, c: &Chan16, x: __m512) -> __m512i {
    let f = simd.avx512f;
    // x ≥ 0 is false for NaN: NaN and negatives become +0; 1 and above the float below 1.
    let ok = f._mm512_cmp_ps_mask::<_CMP_GE_OQ>(x, f._mm512_setzero_ps());
    let bits = f._mm512_maskz_min_epi32(ok, cast(x), f._mm512_set1_epi32(ALMOST_ONE.to_bits() as i32));
    let x: __m512 = cast(bits);
    let scale = f._mm512_permutexvar_ps(f._mm512_srli_epi32::<23>(bits), c.scale);
    // m in [1, 2): the mantissa under the exponent of 1 (exact; one operation, where
    // and-or would need a copy of `bits` first).
    let m = f._mm512_getmant_ps::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_ZERO>(x);
    // m^(5/12) by the quadratic of m's segment (its top four mantissa bits, which `vpermps`
    // reads from bits >> 19): three lookups on the shuffle port, two fused multiply-adds.
    let seg = f._mm512_srli_epi32::<19>(bits);
    let [c0, c1, c2] = c.seg.map(|t| f._mm512_permutexvar_ps(seg, t));
    let p = f._mm512_fmadd_ps(f._mm512_fmadd_ps(c2, m, c1), m, c0);
    let a = f._mm512_fmsub_ps(scale, p, c.offset);
    // Below the knee the line, merged into `a` by the masked multiply (no blend).
    let below = f._mm512_cmplt_epi32_mask(bits, f._mm512_set1_epi32(KNEE.to_bits() as i32));
    let a = f._mm512_mask_mul_ps(a, below, x, c.line);
    let q = if UNSIGNED { f._mm512_cvtps_epu32(a) } else { f._mm512_cvtps_epi32(a) };
    f._mm512_add_epi32(q, c.add)
}

/// The codes of 16 pixels into `px[..16 · CH]` (RGB: `px` must hold 64 bytes, of which the
/// last 16 are scratch), then the unsure ones rewritten exactly.
#[inline(always)]
#[allow(clippy::too_many_arguments, reason = "the loop's registers, passed so they stay in registers")]
fn step16<const CH: usize>(
    simd: V4,
    c: &[Chan16; 3],
    alpha: __m512i,
    bytes: __m512i,
    compact: __m512i,
    [r, g, b]: [&[f32; 16]; 3],
    px: &mut [u8; 64],
) {
    let f = simd.avx512f;
    let wr = estimate16::<false>(simd, &c[0], cast(*r));
    let wg = estimate16::<false>(simd, &c[1], cast(*g));
    let wb = estimate16::<true>(simd, &c[2], cast(*b));
    // [_, R, G, B] words: "b ? a : c" selects (ternary-logic table 0xE2). Red moves from
    // byte 2 to byte 1 by a byte shift of the 128-bit lane (a shuffle, off the shift port
    // the floating-point work needs; the byte it pulls in from the next word is masked off).
    let w = f._mm512_ternarylogic_epi32::<0xE2>(
        simd.avx512bw._mm512_bsrli_epi128::<1>(wr),
        f._mm512_set1_epi32(0xff00),
        wg,
    );
    let w = f._mm512_ternarylogic_epi32::<0xE2>(wb, f._mm512_set1_epi32(0xff00_0000u32 as i32), w);
    let w = if CH == 4 {
        let w = f._mm512_ternarylogic_epi32::<0xE2>(alpha, f._mm512_set1_epi32(0xff), w);
        simd.avx512bw._mm512_shuffle_epi8(w, bytes)
    } else {
        f._mm512_permutexvar_epi32(compact, simd.avx512bw._mm512_shuffle_epi8(w, bytes))
    };
    *px = cast(w);
    // One mask for the branch, lanes sure in all three channels: a chain of masked tests,
    // then one `kortestw`.
    let sure = f._mm512_test_epi32_mask(wr, c[0].sure);
    let sure = f._mm512_mask_test_epi32_mask(sure, wg, c[1].sure);
    let sure = f._mm512_mask_test_epi32_mask(sure, wb, c[2].sure);
    if sure != 0xffff {
        // The rare path: each channel's unsure lanes, `w mod 2^S < 2^(S−BAND)`, by a shift
        // and an unsigned compare (not a test of `w & sure` again, which the optimiser would
        // share with the tests above by computing `w & sure` into registers first).
        let unsure = |w: __m512i, s: u32| {
            let top = f._mm512_sllv_epi32(w, f._mm512_set1_epi32((32 - s) as i32));
            u32::from(f._mm512_cmplt_epu32_mask(top, f._mm512_set1_epi32((1u32 << (32 - BAND)) as i32)))
        };
        fix::<CH, 16>([r, g, b], [unsure(wr, 16), unsure(wg, 16), unsure(wb, 24)], px);
    }
}

/// Rewrites the bytes of the values whose bit is set in `masks[channel]`.
#[inline(always)]
fn fix<const CH: usize, const N: usize>(xs: [&[f32; N]; 3], masks: [u32; 3], px: &mut [u8]) {
    for (ch, (xs, mut m)) in xs.iter().zip(masks).enumerate() {
        while m != 0 {
            let i = m.trailing_zeros() as usize;
            if let (Some(out), Some(&x)) = (px.get_mut(CH * i + ch), xs.get(i)) {
                *out = fast::encode_u8(x);
            }
            m &= m - 1;
        }
    }
}

/// What [`V4::vectorize`] runs: the whole slice, 16 pixels a step, the tail padded.
struct Encode16<'a, const CH: usize> {
    simd: V4,
    rgb: [&'a [f32]; 3],
    alpha: u8,
    out: &'a mut [u8],
}

impl<const CH: usize> pulp::NullaryFnOnce for Encode16<'_, CH> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        let Encode16 { simd, rgb: [r, g, b], alpha, out } = self;
        let f = simd.avx512f;
        let c = [Chan16::new::<16>(simd), Chan16::new::<16>(simd), Chan16::new::<24>(simd)];
        let alpha = f._mm512_set1_epi32(i32::from(alpha));
        // Hidden from the optimiser, which would otherwise turn the RGBA byte shuffle into a
        // rotate: the same result, but on the port the floating-point work needs.
        let bytes: __m512i = core::hint::black_box(cast(if CH == 4 { [RGBA_BYTES; 4] } else { [RGB_BYTES; 4] }));
        let compact = f._mm512_setr_epi32(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15);
        let mut px = [0u8; 64];
        let (rs, gs, bs) = (r.chunks_exact(16), g.chunks_exact(16), b.chunks_exact(16));
        let (rt, gt, bt) = (rs.remainder(), gs.remainder(), bs.remainder());
        for (i, ((r, g), b)) in rs.zip(gs).zip(bs).enumerate() {
            let (Ok(r), Ok(g), Ok(b)) = (r.try_into(), g.try_into(), b.try_into()) else { continue };
            let at = 16 * CH * i;
            // RGB writes 64 bytes for 48: straight into `out` while the next step overwrites
            // the extra 16, through `px` at the end.
            match out.get_mut(at..at + 64).and_then(|o| <&mut [u8; 64]>::try_from(o).ok()) {
                Some(o) => step16::<CH>(simd, &c, alpha, bytes, compact, [r, g, b], o),
                None => {
                    step16::<CH>(simd, &c, alpha, bytes, compact, [r, g, b], &mut px);
                    if let Some(o) = out.get_mut(at..at + 16 * CH) {
                        o.copy_from_slice(&px[..16 * CH]);
                    }
                }
            }
        }
        if !rt.is_empty() {
            let n = rt.len();
            let pad = |s: &[f32]| {
                let mut a = [0.0f32; 16];
                a[..n].copy_from_slice(s);
                a
            };
            let (r, g, b) = (pad(rt), pad(gt), pad(bt));
            step16::<CH>(simd, &c, alpha, bytes, compact, [&r, &g, &b], &mut px);
            let at = out.len() - CH * n;
            out[at..].copy_from_slice(&px[..CH * n]);
        }
    }
}

/// Encodes on AVX-512 (lengths checked by the caller: `out.len() == CH · r.len()`).
pub(super) fn encode16<const CH: usize>(simd: V4, rgb: [&[f32]; 3], alpha: u8, out: &mut [u8]) {
    simd.vectorize(Encode16::<CH> { simd, rgb, alpha, out });
}

/// The channel constants for AVX2 (all three channels at S = 16: AVX2 has no unsigned
/// conversion for blue's S = 24).
#[derive(Clone, Copy)]
struct Chan8 {
    scale: __m256,
    scale9: __m256,
    offset: __m256,
    line: __m256,
    add: __m256,
}

const S8: u32 = 16;

impl Chan8 {
    #[inline(always)]
    fn new(simd: V3) -> Chan8 {
        let a = simd.avx;
        let q = (1u64 << S8) as f32;
        let mut scale = [0.0f32; 8];
        for (e, &s) in (-9i32..).zip(&SCALE8).skip(1) {
            scale[((e + 127) & 7) as usize] = s * q; // e = −8 ..= −1 fill the 8 slots
        }
        Chan8 {
            scale: cast(scale),
            scale9: a._mm256_set1_ps(SCALE8[0] * q),
            offset: a._mm256_set1_ps(OFFSET * q - add(S8) as f32),
            line: a._mm256_set1_ps(LINE * q),
            add: a._mm256_set1_ps(add(S8) as f32),
        }
    }
}

/// `w` for 8 values, as [`estimate16`].
#[inline(always)]
fn estimate8(simd: V3, c: &Chan8, x: __m256) -> __m256i {
    let (a, v2, fm) = (simd.avx, simd.avx2, simd.fma);
    // maxps returns its second operand for NaN: NaN and negatives become +0.
    let x = a._mm256_max_ps(x, a._mm256_setzero_ps());
    let bits = v2._mm256_min_epi32(cast(x), a._mm256_set1_epi32(ALMOST_ONE.to_bits() as i32));
    let x: __m256 = cast(bits);
    let scale = v2._mm256_permutevar8x32_ps(c.scale, v2._mm256_srli_epi32::<23>(bits));
    // The sign of bits − bits(2⁻⁸) marks octave −9, which shares a slot with −1.
    let low = v2._mm256_sub_epi32(bits, a._mm256_set1_epi32((1.0f32 / 256.0).to_bits() as i32));
    let scale = a._mm256_blendv_ps(scale, c.scale9, cast(low));
    let m: __m256 = cast(v2._mm256_or_si256(
        v2._mm256_and_si256(bits, a._mm256_set1_epi32(0x007f_ffff)),
        a._mm256_set1_epi32(0x3f80_0000),
    ));
    let mut p = a._mm256_add_ps(m, a._mm256_set1_ps(POLY8[5]));
    p = fm._mm256_fmadd_ps(p, m, a._mm256_set1_ps(POLY8[4]));
    p = fm._mm256_fmadd_ps(p, m, a._mm256_set1_ps(POLY8[3]));
    p = fm._mm256_fmadd_ps(p, m, a._mm256_set1_ps(POLY8[2]));
    p = fm._mm256_fmadd_ps(p, m, a._mm256_set1_ps(POLY8[1]));
    p = fm._mm256_fmadd_ps(p, m, a._mm256_set1_ps(POLY8[0]));
    let power = fm._mm256_fmsub_ps(scale, p, c.offset);
    let line = fm._mm256_fmadd_ps(x, c.line, c.add);
    let below = v2._mm256_sub_epi32(bits, a._mm256_set1_epi32(KNEE.to_bits() as i32));
    a._mm256_cvtps_epi32(a._mm256_blendv_ps(power, line, cast(below)))
}

/// The codes of 8 pixels into `px[..8 · CH]` (RGB: 32 bytes, the last 8 scratch).
#[inline(always)]
fn step8<const CH: usize>(
    simd: V3,
    c: &Chan8,
    alpha: __m256i,
    bytes: __m256i,
    [r, g, b]: [&[f32; 8]; 3],
    px: &mut [u8; 32],
) {
    let (a, v2) = (simd.avx, simd.avx2);
    let wr = estimate8(simd, c, cast(*r));
    let wg = estimate8(simd, c, cast(*g));
    let wb = estimate8(simd, c, cast(*b));
    // [0, R, G, B] words (no closures over intrinsics here: they would not be inlined).
    let w = v2._mm256_or_si256(
        v2._mm256_or_si256(
            v2._mm256_and_si256(v2._mm256_srli_epi32::<8>(wr), a._mm256_set1_epi32(0xff00)),
            v2._mm256_and_si256(wg, a._mm256_set1_epi32(0xff_0000)),
        ),
        v2._mm256_and_si256(v2._mm256_slli_epi32::<8>(wb), a._mm256_set1_epi32(0xff00_0000u32 as i32)),
    );
    let w = if CH == 4 {
        v2._mm256_shuffle_epi8(v2._mm256_or_si256(w, alpha), bytes)
    } else {
        v2._mm256_permutevar8x32_epi32(v2._mm256_shuffle_epi8(w, bytes), a._mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7))
    };
    *px = cast(w);
    let sure = a._mm256_set1_epi32(sure_bits(S8) as i32);
    let (sr, sg, sb) = (v2._mm256_and_si256(wr, sure), v2._mm256_and_si256(wg, sure), v2._mm256_and_si256(wb, sure));
    let zero = a._mm256_setzero_si256();
    let low = v2._mm256_min_epu32(v2._mm256_min_epu32(sr, sg), sb);
    if a._mm256_movemask_ps(cast(v2._mm256_cmpeq_epi32(low, zero))) != 0 {
        let masks = [
            a._mm256_movemask_ps(cast(v2._mm256_cmpeq_epi32(sr, zero))) as u32,
            a._mm256_movemask_ps(cast(v2._mm256_cmpeq_epi32(sg, zero))) as u32,
            a._mm256_movemask_ps(cast(v2._mm256_cmpeq_epi32(sb, zero))) as u32,
        ];
        fix::<CH, 8>([r, g, b], masks, px);
    }
}

/// What [`V3::vectorize`] runs: the whole slice, 8 pixels a step, the tail padded.
struct Encode8<'a, const CH: usize> {
    simd: V3,
    rgb: [&'a [f32]; 3],
    alpha: u8,
    out: &'a mut [u8],
}

impl<const CH: usize> pulp::NullaryFnOnce for Encode8<'_, CH> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        let Encode8 { simd, rgb: [r, g, b], alpha, out } = self;
        let a = simd.avx;
        let c = Chan8::new(simd);
        let alpha = a._mm256_set1_epi32(i32::from(alpha));
        let bytes: __m256i = cast(if CH == 4 { [RGBA_BYTES; 2] } else { [RGB_BYTES; 2] });
        let mut px = [0u8; 32];
        let (rs, gs, bs) = (r.chunks_exact(8), g.chunks_exact(8), b.chunks_exact(8));
        let (rt, gt, bt) = (rs.remainder(), gs.remainder(), bs.remainder());
        for (i, ((r, g), b)) in rs.zip(gs).zip(bs).enumerate() {
            let (Ok(r), Ok(g), Ok(b)) = (r.try_into(), g.try_into(), b.try_into()) else { continue };
            let at = 8 * CH * i;
            match out.get_mut(at..at + 32).and_then(|o| <&mut [u8; 32]>::try_from(o).ok()) {
                Some(o) => step8::<CH>(simd, &c, alpha, bytes, [r, g, b], o),
                None => {
                    step8::<CH>(simd, &c, alpha, bytes, [r, g, b], &mut px);
                    if let Some(o) = out.get_mut(at..at + 8 * CH) {
                        o.copy_from_slice(&px[..8 * CH]);
                    }
                }
            }
        }
        if !rt.is_empty() {
            let n = rt.len();
            let pad = |s: &[f32]| {
                let mut a = [0.0f32; 8];
                a[..n].copy_from_slice(s);
                a
            };
            let (r, g, b) = (pad(rt), pad(gt), pad(bt));
            step8::<CH>(simd, &c, alpha, bytes, [&r, &g, &b], &mut px);
            let at = out.len() - CH * n;
            out[at..].copy_from_slice(&px[..CH * n]);
        }
    }
}

/// Encodes on AVX2 + FMA (lengths checked by the caller: `out.len() == CH · r.len()`).
pub(super) fn encode8<const CH: usize>(simd: V3, rgb: [&[f32]; 3], alpha: u8, out: &mut [u8]) {
    simd.vectorize(Encode8::<CH> { simd, rgb, alpha, out });
}

/// The AVX-512 and the AVX2 estimates of the code value of one value, in codes, before
/// their last rounding: the same f32 operations up to the polynomial (one `mul_add` per
/// fused multiply-add), then `scale · p − 14.025` (or the line) exactly, in f64. The vector
/// code computes `2^S` times this (the constants scaled by a power of two, exactly), rounded
/// once to f32 and once to an integer: together less than 2⁻¹⁶ codes. For
/// `tests/srgb_exhaustive.rs`, which bounds their error over every f32.
#[cfg(feature = "std")]
#[must_use]
pub fn estimate(x: f32) -> [f64; 2] {
    let x = if x >= 0.0 { x.min(ALMOST_ONE) } else { 0.0 };
    if x < KNEE {
        return [f64::from(x) * f64::from(LINE); 2];
    }
    let bits = x.to_bits();
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let octave = (bits >> 23) as usize - (127 - 9); // x ≥ KNEE > 2⁻⁹: 0 ..= 8
    let seg = ((bits >> 19) & 15) as usize;
    let p16 = SEG16[2][seg].mul_add(m, SEG16[1][seg]).mul_add(m, SEG16[0][seg]);
    let p8 = POLY8[..5].iter().rev().fold(m + POLY8[5], |p, &c| p.mul_add(m, c));
    [
        f64::from(SCALE16[octave]) * f64::from(p16) - f64::from(OFFSET),
        f64::from(SCALE8[octave]) * f64::from(p8) - f64::from(OFFSET),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offset_with_the_rounding_add_folded_in_is_exact_in_f32() {
        // The AVX2 loop folds `add` into its offset; the AVX-512 one adds it as an integer.
        let q = (1u64 << S8) as f32;
        let folded = OFFSET * q - add(S8) as f32;
        assert_eq!(f64::from(folded), f64::from(OFFSET) * f64::from(q) - f64::from(add(S8)));
    }
}
