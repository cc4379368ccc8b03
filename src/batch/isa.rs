//! The vector vocabulary of the hand-written batch loop ([`registers`](super::registers)):
//! what the loop needs from an instruction set, implemented for AVX-512
//! (`pulp::x86::V4`, 16 lanes) and AVX2 + FMA (`pulp::x86::V3`, 8 lanes) in
//! [`x86`](super::x86), and for plain lane arrays that the compiler vectorises
//! ([`Portable`], 16 lanes, any CPU).
//!
//! Each method is one or two instructions, `#[inline(always)]`, so that the loop compiles
//! inside the token's `vectorize` with the features enabled. The x86 tokens make the
//! intrinsics safe to call: one exists only on a CPU that has the features (detected at run
//! time with `std`, at compile time without).

/// A computation run with an instruction set's features enabled ([`Isa::vectorize`]).
pub(super) trait Body {
    /// What it returns.
    type Output;
    /// Runs it.
    fn call(self) -> Self::Output;
}

/// What the loop needs from an instruction set. `F` holds `W` f32 lanes, `D` half as many
/// f64 lanes, `M` a per-lane mask, `I` `W` i32 lanes (the power kernels' bit arithmetic).
pub(super) trait Isa: Copy {
    /// f32 vector.
    type F: Copy;
    /// f64 vector (`W / 2` lanes).
    type D: Copy;
    /// Lane mask.
    type M: Copy;
    /// i32 vector (`W` lanes).
    type I: Copy;
    /// Lanes per register.
    const W: usize;

    /// Runs `op` with the instruction set's features enabled.
    fn vectorize<Op: Body>(self, op: Op) -> Op::Output;

    /// Whether `fmadd` and friends are fused (the power kernels' `FMA` parameter).
    const FMA: bool;
    /// Whether the loop may keep more values live across the light loop: the lane masks of
    /// the keep-tests (else turned into bits at each test) and a local viewer's `eye − p`
    /// with `1/‖eye − p‖` (else `V` itself). True for the portable loop only (local scene
    /// 9.2 → 6.3 ns/sample); on AVX2 (16 registers) the local scene went 2.67 → 3.1 ns and
    /// on AVX-512 it measured ≈ 10% slower, so both keep the bits and `V`.
    const ROOM: bool = true;

    fn splat(self, x: f32) -> Self::F;
    fn add(self, a: Self::F, b: Self::F) -> Self::F;
    fn sub(self, a: Self::F, b: Self::F) -> Self::F;
    /// `a / b`, correctly rounded.
    fn div(self, a: Self::F, b: Self::F) -> Self::F;
    /// `|a|`.
    fn abs(self, a: Self::F) -> Self::F;
    /// `a` where `m`, else `b`.
    fn select(self, m: Self::M, a: Self::F, b: Self::F) -> Self::F;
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
    /// `a ≤ b` per lane (false for NaN).
    fn le(self, a: Self::F, b: Self::F) -> Self::M;
    fn and(self, a: Self::M, b: Self::M) -> Self::M;
    /// Bit `i` set where lane `i` of the mask is set.
    fn bits(self, m: Self::M) -> u32;
    /// `a` where `m`, else 0.
    fn keep(self, m: Self::M, a: Self::F) -> Self::F;
    /// `a·2^k` where `m`, else 0, for `k` a whole number and `p2 = 2^k`: `keep(m, mul(a, p2))`,
    /// or on AVX-512 one zero-masked `vscalefps` from `k` (the caller's `p2` is then dead
    /// code). The same bits wherever `a·2^k` is a normal number (the product is exact).
    #[inline(always)]
    fn mul_pow2_keep(self, m: Self::M, a: Self::F, k: Self::F, p2: Self::F) -> Self::F {
        let _ = k;
        self.keep(m, self.mul(a, p2))
    }
    /// The two halves widened to f64 (low lanes first).
    fn widen(self, a: Self::F) -> [Self::D; 2];
    /// The inverse of `widen`, rounding each lane to f32 once.
    fn narrow(self, d: [Self::D; 2]) -> Self::F;
    fn mul_d(self, a: Self::D, b: Self::D) -> Self::D;

    fn splat_i(self, x: i32) -> Self::I;
    /// The lanes' bits (`f32::to_bits`).
    fn to_bits(self, a: Self::F) -> Self::I;
    /// The inverse of `to_bits`.
    fn of_bits(self, a: Self::I) -> Self::F;
    /// Wrapping `a + b`.
    fn add_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Wrapping `a − b`.
    fn sub_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// `a >> 23`, arithmetic (the exponent field, sign-extended).
    fn shr23(self, a: Self::I) -> Self::I;
    /// `a << 23` (into the exponent field).
    fn shl23(self, a: Self::I) -> Self::I;
    /// `a as f32` (exact for `|a| ≤ 2²⁴`).
    fn to_f32(self, a: Self::I) -> Self::F;
    /// Signed `max(a, b)`.
    fn max_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Signed `min(a, b)`.
    fn min_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// `a & b`.
    fn and_i(self, a: Self::I, b: Self::I) -> Self::I;
}

/// Lanes of the portable "instruction set".
const PW: usize = 16;

/// Plain arrays of 16 lanes, every operation a loop the compiler vectorises for whatever
/// target the caller is compiled for (`multiversion` compiles it for AVX-512, AVX2 + FMA,
/// NEON and the baseline). `FMA` says whether multiply-adds are fused (`mul_add`, fast only
/// where the target has FMA). `1/√x` is the classic bit-level first guess (≤ 3.4e-2
/// relative) and two Newton steps (1.8e-3, then 4.6e-6); the loop adds the third.
#[derive(Clone, Copy, Debug)]
pub(super) struct Portable<const FMA: bool>;

impl<const FMA: bool> Portable<FMA> {
    #[inline(always)]
    fn map(a: [f32; PW], f: impl Fn(f32) -> f32) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = f(a[i]);
        }
        r
    }
    #[inline(always)]
    fn zip(a: [f32; PW], b: [f32; PW], f: impl Fn(f32, f32) -> f32) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = f(a[i], b[i]);
        }
        r
    }
    #[inline(always)]
    fn zip3(a: [f32; PW], b: [f32; PW], c: [f32; PW], f: impl Fn(f32, f32, f32) -> f32) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = f(a[i], b[i], c[i]);
        }
        r
    }
    #[inline(always)]
    fn cmp(a: [f32; PW], b: [f32; PW], f: impl Fn(f32, f32) -> bool) -> [bool; PW] {
        let mut r = [false; PW];
        for i in 0..PW {
            r[i] = f(a[i], b[i]);
        }
        r
    }
}

#[allow(clippy::needless_range_loop, reason = "lane loops index several arrays in step; that is what vectorises")]
impl<const FMA: bool> Isa for Portable<FMA> {
    type F = [f32; PW];
    type D = [f64; PW / 2];
    type M = [bool; PW];
    type I = [i32; PW];
    const W: usize = PW;
    const FMA: bool = FMA;

    #[inline(always)]
    fn vectorize<Op: Body>(self, op: Op) -> Op::Output {
        op.call()
    }
    #[inline(always)]
    fn splat(self, x: f32) -> [f32; PW] {
        [x; PW]
    }
    #[inline(always)]
    fn add(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        Self::zip(a, b, |a, b| a + b)
    }
    #[inline(always)]
    fn sub(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        Self::zip(a, b, |a, b| a - b)
    }
    #[inline(always)]
    fn div(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        Self::zip(a, b, |a, b| a / b)
    }
    #[inline(always)]
    fn abs(self, a: [f32; PW]) -> [f32; PW] {
        Self::map(a, |a| f32::from_bits(a.to_bits() & 0x7fff_ffff))
    }
    #[inline(always)]
    fn select(self, m: [bool; PW], a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = if m[i] { a[i] } else { b[i] };
        }
        r
    }
    #[inline(always)]
    fn load(self, s: &[f32]) -> [f32; PW] {
        let mut a = [0.0; PW];
        a.copy_from_slice(&s[..PW]);
        a
    }
    #[inline(always)]
    fn store(self, s: &mut [f32], v: [f32; PW]) {
        s[..PW].copy_from_slice(&v);
    }
    #[inline(always)]
    fn mul(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        Self::zip(a, b, |a, b| a * b)
    }
    #[inline(always)]
    fn fmadd(self, a: [f32; PW], b: [f32; PW], c: [f32; PW]) -> [f32; PW] {
        Self::zip3(a, b, c, crate::power::mad::<FMA>)
    }
    #[inline(always)]
    fn fmsub(self, a: [f32; PW], b: [f32; PW], c: [f32; PW]) -> [f32; PW] {
        Self::zip3(a, b, c, |a, b, c| crate::power::mad::<FMA>(a, b, -c))
    }
    #[inline(always)]
    fn fnmadd(self, a: [f32; PW], b: [f32; PW], c: [f32; PW]) -> [f32; PW] {
        Self::zip3(a, b, c, |a, b, c| crate::power::mad::<FMA>(-a, b, c))
    }
    #[inline(always)]
    fn min(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        // As `minps`: the second operand where either is NaN.
        Self::zip(a, b, |a, b| if a < b { a } else { b })
    }
    #[inline(always)]
    fn max(self, a: [f32; PW], b: [f32; PW]) -> [f32; PW] {
        Self::zip(a, b, |a, b| if a > b { a } else { b })
    }
    #[inline(always)]
    fn rsqrt_approx(self, x: [f32; PW]) -> [f32; PW] {
        Self::map(x, |x| {
            let h = 0.5 * x;
            let mut y = f32::from_bits(0x5f37_5a86_u32.wrapping_sub(x.to_bits() >> 1));
            y *= crate::power::mad::<FMA>(-h * y, y, 1.5);
            y *= crate::power::mad::<FMA>(-h * y, y, 1.5);
            y
        })
    }
    #[inline(always)]
    fn ge(self, a: [f32; PW], b: [f32; PW]) -> [bool; PW] {
        Self::cmp(a, b, |a, b| a >= b)
    }
    #[inline(always)]
    fn gt(self, a: [f32; PW], b: [f32; PW]) -> [bool; PW] {
        Self::cmp(a, b, |a, b| a > b)
    }
    #[inline(always)]
    fn lt(self, a: [f32; PW], b: [f32; PW]) -> [bool; PW] {
        Self::cmp(a, b, |a, b| a < b)
    }
    #[inline(always)]
    fn le(self, a: [f32; PW], b: [f32; PW]) -> [bool; PW] {
        Self::cmp(a, b, |a, b| a <= b)
    }
    #[inline(always)]
    fn and(self, a: [bool; PW], b: [bool; PW]) -> [bool; PW] {
        let mut r = [false; PW];
        for i in 0..PW {
            r[i] = a[i] & b[i];
        }
        r
    }
    #[inline(always)]
    fn bits(self, m: [bool; PW]) -> u32 {
        let mut r = 0;
        for i in 0..PW {
            r |= u32::from(m[i]) << i;
        }
        r
    }
    #[inline(always)]
    fn keep(self, m: [bool; PW], a: [f32; PW]) -> [f32; PW] {
        self.select(m, a, [0.0; PW])
    }
    #[inline(always)]
    fn widen(self, a: [f32; PW]) -> [[f64; PW / 2]; 2] {
        let mut r = [[0.0; PW / 2]; 2];
        for i in 0..PW {
            r[i / (PW / 2)][i % (PW / 2)] = f64::from(a[i]);
        }
        r
    }
    #[inline(always)]
    fn narrow(self, d: [[f64; PW / 2]; 2]) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = d[i / (PW / 2)][i % (PW / 2)] as f32;
        }
        r
    }
    #[inline(always)]
    fn mul_d(self, a: [f64; PW / 2], b: [f64; PW / 2]) -> [f64; PW / 2] {
        let mut r = [0.0; PW / 2];
        for i in 0..PW / 2 {
            r[i] = a[i] * b[i];
        }
        r
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> [i32; PW] {
        [x; PW]
    }
    #[inline(always)]
    fn to_bits(self, a: [f32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i].to_bits() as i32;
        }
        r
    }
    #[inline(always)]
    fn of_bits(self, a: [i32; PW]) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = f32::from_bits(a[i] as u32);
        }
        r
    }
    #[inline(always)]
    fn add_i(self, a: [i32; PW], b: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i].wrapping_add(b[i]);
        }
        r
    }
    #[inline(always)]
    fn sub_i(self, a: [i32; PW], b: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i].wrapping_sub(b[i]);
        }
        r
    }
    #[inline(always)]
    fn shr23(self, a: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i] >> 23;
        }
        r
    }
    #[inline(always)]
    fn shl23(self, a: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i] << 23;
        }
        r
    }
    #[inline(always)]
    fn to_f32(self, a: [i32; PW]) -> [f32; PW] {
        let mut r = [0.0; PW];
        for i in 0..PW {
            r[i] = a[i] as f32;
        }
        r
    }
    #[inline(always)]
    fn max_i(self, a: [i32; PW], b: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i].max(b[i]);
        }
        r
    }
    #[inline(always)]
    fn min_i(self, a: [i32; PW], b: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i].min(b[i]);
        }
        r
    }
    #[inline(always)]
    fn and_i(self, a: [i32; PW], b: [i32; PW]) -> [i32; PW] {
        let mut r = [0; PW];
        for i in 0..PW {
            r[i] = a[i] & b[i];
        }
        r
    }
}
