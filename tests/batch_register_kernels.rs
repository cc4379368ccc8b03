//! `PolyFast` and `PolyFine` run as register code in the batch loop
//! (`src/batch/registers.rs`, `poly`): the same operations in the same order as their own
//! `pow_block`, so the same bits, on every loop the CPU has (AVX-512, AVX2 + FMA, portable)
//! and in every feature set (with `std` the multiply-adds are fused on both forms where the
//! loop fuses them; without `std` on neither).
//!
//! The `pow_block` form is reached by wrapping the kernel in a type that keeps the trait's
//! default `shape` (opaque): the loop then stores the bases and calls `pow_block`, as it did
//! before the register form existed. The scene makes the output the power itself: one
//! directional light `L = (1, 0, 1)/√2` and an infinite viewer `V = (−1, 0, 1)/√2`, so
//! `H = +z`, with a black ambient and diffuse and a white specular: each sample's red channel
//! is `1·pow(N̂·H) + 0`, exact. Normals `(a, 0, b)` with `a ≥ 0` keep `N̂·L ≥ 1/√2` (far from
//! the gate, so no sample leaves the loop for the scalar path) while `N̂·H ≈ b/‖N‖` sweeps the
//! bases: 0, subnormals, the smallest normals, values up to 1 and just below it, 1 itself,
//! just above 1 and negative (clamped).

use glam::Vec3;
use phong::batch::{Loop, Samples, Soa3, SoaRgbMut, shade_on};
use phong::power::{LANES, PolyFast, PolyFine, PowerKernel};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// `K` with the default (opaque) shape: the loop runs `K::pow_block` on stored bases.
#[derive(Clone, Copy, Debug)]
struct ViaPowBlock<K>(K);

impl<K: PowerKernel> PowerKernel for ViaPowBlock<K> {
    fn exponent(&self) -> f32 {
        self.0.exponent()
    }
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        self.0.pow_block::<FMA>(xs);
    }
}

/// The normals: `(a, 0, b)` for the bases `b` listed, `a = √(1 − b²)` where `|b| ≤ 1`
/// (else 0.25), so `‖N‖ ≈ 1` and `N̂·H ≈ b`.
fn normals() -> [Vec<f32>; 3] {
    let mut b: Vec<f32> = vec![0.0, -0.0, 1.0, 1.0 + f32::EPSILON, 1.5, -0.25, -1.0, f32::MIN_POSITIVE];
    // Subnormals: the smallest, one per binade, the largest.
    b.extend((0..23).map(|k| f32::from_bits(1 << k)));
    b.push(f32::from_bits(0x007f_ffff));
    // Small normals, one per binade down to 2⁻¹²⁶.
    b.extend((1..=126).map(|k| 2f32.powi(-k)));
    // Just below 1: the last 2¹² f32 below it (where the highlight is).
    b.extend((1..=4096).map(|k| f32::from_bits(1.0f32.to_bits() - k)));
    // A dense sweep of [0, 1], and odd bit patterns in it.
    b.extend((0..8192).map(|k| k as f32 / 8191.0));
    let mut s = 0x9e37_79b9_7f4a_7c15_u64;
    b.extend((0..8192).map(|_| {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        f32::from_bits((s.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as u32 % 0x3f80_0000)
    }));
    // Not a multiple of any register's width: the padded tail runs too.
    b.extend([0.5, 0.25, 0.125]);
    let a = b.iter().map(|&b| if b.abs() <= 1.0 { (1.0 - b * b).sqrt() } else { 0.25 }).collect();
    [a, vec![0.0; b.len()], b]
}

/// Every exponent's range: `n = 0`, below ¼ (where the subnormal split shows), around 1,
/// the integers' neighbours, large and the largest.
const EXPONENTS: [f32; 16] =
    [0.0, 1e-6, 0.093, 0.1, 0.25, 0.5, 1.0, 1.5, 2.5, 37.5, 50.0, 127.3, 1000.0, 65_536.5, 1e30, f32::MAX];

/// The red channel through `loop_` for kernel `k`, lobe `lobe`.
fn shade_red<K: PowerKernel>(which: Loop, lobe: Lobe, k: &K, n: &[Vec<f32>; 3]) -> Vec<f32> {
    let lights = [Light::directional(Vec3::new(1.0, 0.0, 1.0), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::new(-1.0, 0.0, 1.0)));
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::BLACK)
        .specular(Rgb::WHITE)
        .shininess(k.exponent())
        .lobe(lobe)
        .build()
        .unwrap();
    let len = n[0].len();
    let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    shade_on(
        which,
        &scene,
        &m,
        k,
        Samples::new(Soa3 { x: &n[0], y: &n[1], z: &n[2] }),
        SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
    )
    .unwrap();
    r
}

fn check<K: PowerKernel>(make: impl Fn(f32) -> K) {
    let n = normals();
    for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
        for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
            for e in EXPONENTS {
                let k = make(e);
                let registers = shade_red(which, lobe, &k, &n);
                let blocks = shade_red(which, lobe, &ViaPowBlock(k), &n);
                let mut differ = 0;
                for (i, (r, p)) in registers.iter().zip(&blocks).enumerate() {
                    if r.to_bits() != p.to_bits() {
                        if differ < 5 {
                            eprintln!(
                                "{} n = {e} {which:?} {lobe:?}: N = ({}, 0, {}): registers {r:e}, pow_block {p:e}",
                                k.name(),
                                n[0][i],
                                n[2][i]
                            );
                        }
                        differ += 1;
                    }
                }
                assert_eq!(differ, 0, "{} n = {e} on {which:?} ({lobe:?}): {differ} samples differ", k.name());
            }
        }
    }
}

#[test]
fn poly_fast_in_registers_equals_its_pow_block_bit_for_bit() {
    check(PolyFast::new);
}

#[test]
fn poly_fine_in_registers_equals_its_pow_block_bit_for_bit() {
    check(PolyFine::new);
}

/// The sweep does reach the bases it claims (so the comparison above covers them): the power
/// of the base 1 is 1, of 0 is 0, and subnormal bases give results, not all flushed to 0,
/// at small `n`.
#[test]
fn the_sweep_reaches_zero_one_and_subnormal_bases() {
    let n = normals();
    let k = PolyFast::new(0.5);
    let r = shade_red(Loop::Auto, Lobe::BlinnPhong, &k, &n);
    assert_eq!(r[0], 0.0, "base 0");
    assert!((r[2] - 1.0).abs() <= 1e-6, "base 1: {}", r[2]);
    // 2⁻¹⁴⁹^0.5 ≈ 2⁻⁷⁴·⁵; the split reads it as ≈ 2⁻¹²⁷ (see `PolyFast`), giving ≈ 7.7e-20, not 0.
    assert!(r[8] > 0.0 && r[8] < 1e-18, "smallest subnormal base: {:e}", r[8]);
}
