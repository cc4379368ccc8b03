//! Error contracts of the power kernels, against an f64 reference.
//!
//! Sample set (the issue's): every f32 in `[1 − 2⁻¹¹, 1]` (8 193 values: the highlight's
//! peak, where large `n` lives), plus a dense uniform sweep of `[0, 1]` (2¹⁶ + 1 points)
//! and a geometric sweep down to 2⁻⁴⁰ (the tiny bases where relative errors grow), for
//! `n` in {0.5, 1, 5, 10, 50, 128, 500, 1000}. The full-density measurement behind the
//! numbers in the docs is `cargo run --release --example tradeoff`; these tests check the
//! stated bounds on this subset quickly (debug builds included).

use phong::power::{Kernel, LANES, PowerKernel, Precision};

const EXPONENTS: [f32; 8] = [0.5, 1.0, 5.0, 10.0, 50.0, 128.0, 500.0, 1000.0];
/// The floor of the relative measure, `2⁻¹⁴`.
const FLOOR: f64 = 1.0 / 16384.0;

fn samples() -> Vec<f32> {
    let mut xs = Vec::new();
    let lo = (1.0_f32 - 1.0 / 2048.0).to_bits();
    xs.extend((lo..=1.0_f32.to_bits()).map(f32::from_bits));
    xs.extend((0..=65_536).map(|i| i as f32 / 65_536.0));
    xs.extend((0..=40 * 64).map(|k| (-(k as f32) / 64.0).exp2()));
    xs
}

/// The f32 spacing at `r`, subnormal spacing below 2⁻¹²⁶.
fn ulp(r: f64) -> f64 {
    let r = r.max(f64::from(f32::MIN_POSITIVE));
    2f64.powi(r.log2().floor() as i32 - 23)
}

#[derive(Debug, Default, Clone, Copy)]
struct Worst {
    relative: f64,
    rel_at: f32,
    ulps: f64,
    ulps_at: f32,
}

fn measure(k: &Kernel, xs: &[f32]) -> Worst {
    let n = f64::from(k.exponent());
    let mut w = Worst::default();
    for chunk in xs.chunks(LANES) {
        let mut b = [1.0_f32; LANES];
        b[..chunk.len()].copy_from_slice(chunk);
        k.pow_block::<false>(&mut b);
        for (&x, &got) in chunk.iter().zip(&b) {
            let r = f64::from(x).powf(n);
            assert!((0.0..=1.0).contains(&got), "{}: n = {n}, x = {x:e}: {got} outside [0, 1]", k.name());
            let d = (f64::from(got) - r).abs();
            let rel = d / r.max(FLOOR);
            let u = d / ulp(r);
            if rel > w.relative {
                (w.relative, w.rel_at) = (rel, x);
            }
            if u > w.ulps {
                (w.ulps, w.ulps_at) = (u, x);
            }
        }
    }
    w
}

#[test]
fn every_bounded_kernel_meets_its_stated_bound() {
    let xs = samples();
    for n in EXPONENTS {
        for k in Kernel::every(n) {
            let w = measure(&k, &xs);
            println!(
                "{:>18} n = {n:>6}: rel {:.3e} at x = {:.8}, ulps {:.3e} at x = {:.8e}",
                k.name(),
                w.relative,
                w.rel_at,
                w.ulps,
                w.ulps_at
            );
            if let Some(b) = k.error_bound() {
                assert!(
                    w.relative <= f64::from(b.relative),
                    "{} n = {n}: relative {:e} at x = {:e} exceeds the stated {:e}",
                    k.name(),
                    w.relative,
                    w.rel_at,
                    b.relative
                );
                assert!(
                    w.ulps <= f64::from(b.ulps),
                    "{} n = {n}: {} ulp at x = {:e} exceeds the stated {}",
                    k.name(),
                    w.ulps,
                    w.ulps_at,
                    b.ulps
                );
            }
        }
    }
}

#[test]
fn the_chosen_kernel_meets_each_tier() {
    // The chooser relies on the bounds; this checks the pick against measurement directly.
    let xs = samples();
    for n in EXPONENTS {
        for p in Precision::ALL {
            let k = p.kernel(n);
            let w = measure(&k, &xs);
            let ok = match p {
                Precision::F32Reference => w.ulps <= 4.0,
                _ => w.relative <= f64::from(p.tolerance()),
            };
            assert!(ok, "{p:?} n = {n}: chose {} with measured {w:?}", k.name());
        }
    }
}

#[test]
fn substitutes_are_really_different_lobes() {
    // The lobe substitutes must not pass as approximations: their error at n = 50 is large.
    let xs = samples();
    for k in Kernel::every(50.0).filter(|k| k.error_bound().is_none()) {
        let w = measure(&k, &xs);
        println!("{}: {w:?}", k.name());
        if k.name() != "table" {
            assert!(w.relative > 0.05, "{} unexpectedly accurate: {w:?}", k.name());
        }
    }
}

/// Exponents at the edges of what the constructors accept: tiny `n` (where subnormal bases
/// still give results above the `2⁻¹⁴` floor), and huge `n` up to `f32::MAX`.
/// (0.094 ≈ 14/149 is where the poly kernels' subnormal error peaks; 2.4e38 is where
/// `n·log2 e` overflows f32.)
const EDGE_EXPONENTS: [f32; 17] =
    [1e-6, 1e-3, 0.01, 0.05, 0.094, 0.1, 0.15, 0.2, 0.25, 0.3, 1e4, 1e6, 1e10, 1e20, 2.3e38, 2.4e38, f32::MAX];

/// Bases for the edge exponents: every binade from the smallest subnormal to 1 (four
/// points per binade), plus the top of `[1 − 2⁻¹¹, 1]` in steps of 8 ulp.
fn edge_samples() -> Vec<f32> {
    let mut xs: Vec<f32> = (0..=32).map(|b| f32::from_bits(1 << (b % 23)) * (1u32 << (b / 23)) as f32).collect();
    let mut b = 1u32;
    while b <= 1.0_f32.to_bits() {
        xs.push(f32::from_bits(b));
        b += 1 << 21; // 4 points per binade of normals
    }
    for k in 0..1024 {
        xs.push(1.0 - k as f32 * 8.0 * f32::EPSILON / 2.0);
    }
    xs.extend([0.0, 1.0, f32::MIN_POSITIVE, f32::from_bits(0x007f_ffff)]);
    xs
}

#[test]
fn every_bound_holds_at_the_edge_exponents() {
    let xs = edge_samples();
    let mut bad = Vec::new();
    for n in EDGE_EXPONENTS {
        for k in Kernel::every(n) {
            let w = measure(&k, &xs);
            println!(
                "{:>18} n = {n:>8e}: rel {:.3e} at x = {:.3e}, ulps {:.3e} at x = {:.3e}",
                k.name(),
                w.relative,
                w.rel_at,
                w.ulps,
                w.ulps_at
            );
            if let Some(b) = k.error_bound()
                && !(w.relative <= f64::from(b.relative) && w.ulps <= f64::from(b.ulps))
            {
                bad.push(format!("{} n = {n:e}: measured {w:?} exceeds the stated {b:?}", k.name()));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn every_tier_is_met_at_the_edge_exponents() {
    let xs = edge_samples();
    let mut bad = Vec::new();
    for n in EDGE_EXPONENTS {
        for p in Precision::ALL {
            let k = p.kernel(n);
            let w = measure(&k, &xs);
            let ok = match p {
                Precision::F32Reference => w.ulps <= 4.0,
                _ => w.relative <= f64::from(p.tolerance()),
            };
            if !ok {
                bad.push(format!("{p:?} n = {n:e}: chose {} with measured {w:?}", k.name()));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn one_to_any_power_is_one() {
    // 1^n = 1 for every kernel and every accepted n, the lobe substitutes included.
    for n in EDGE_EXPONENTS.into_iter().chain(EXPONENTS) {
        for k in Kernel::every(n) {
            assert_eq!(k.pow(1.0), 1.0, "{} n = {n:e}", k.name());
        }
    }
}

#[test]
fn small_exponents_meet_their_bounds_densely() {
    // The poly kernels' weaker bound below n = ¼ (subnormal bases), checked on a dense
    // grid of n, with every subnormal binade and the normals near them.
    let mut xs: Vec<f32> = (0..23).flat_map(|b| [1u32 << b, (1u32 << b) * 3 / 2]).map(f32::from_bits).collect();
    xs.extend((0..64).map(|k| f32::MIN_POSITIVE * (1 << (k % 24)) as f32));
    let mut bad = Vec::new();
    for i in 1..=300 {
        let n = i as f32 / 1024.0;
        for k in Kernel::every(n) {
            let w = measure(&k, &xs);
            if let Some(b) = k.error_bound()
                && !(w.relative <= f64::from(b.relative) && w.ulps <= f64::from(b.ulps))
            {
                bad.push(format!("{} n = {n:e}: measured {w:?} exceeds the stated {b:?}", k.name()));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
