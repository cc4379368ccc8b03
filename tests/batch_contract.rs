//! One contract on every path: over arbitrary bit patterns (mixed with specials and
//! ordinary values) in every input of the batch entry points — normals, positions, albedo,
//! light positions, directions, colours and attenuation, the viewer, the material, two-sided
//! lighting — every batch loop the CPU has (forced through `Loop`) gives, sample by sample
//! and channel by channel, the same class (NaN, +∞, −∞, finite) as the scalar reference
//! `shade_parts_with(kernel, material, p, n/‖n‖)` (albedo multiplying its diffuse and
//! specular parts), and a finite value only within the bound stated in `src/batch/mod.rs`.
//!
//! `cargo test --test batch_contract` runs a proptest over seeds; the long run (≥ 10 M
//! samples per loop, counts printed) is
//! `PHONG_CONTRACT_SAMPLES=10000000 cargo test --release --test batch_contract -- --ignored --nocapture`.

use glam::Vec3;
use phong::batch::{Loop, Samples, Soa3, SoaRgb, SoaRgbMut, shade_on};
use phong::power::{Exact, Kernel, PowerKernel, Precision};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use proptest::prelude::*;

/// xorshift64*: deterministic, reproducible from the seed printed on failure.
struct Rng(u64);
impl Rng {
    fn u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f32 {
        (self.u64() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn below(&mut self, n: u64) -> u64 {
        self.u64() % n
    }
    /// 35 % arbitrary bits, 15 % specials, 50 % ordinary values in [−2, 2].
    fn any(&mut self) -> f32 {
        const SPECIAL: [f32; 12] = [
            0.0,
            -0.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            f32::MAX,
            -f32::MAX,
            f32::MIN_POSITIVE,
            1e-45,
            1e30,
            1e-30,
            1.0,
        ];
        match self.below(20) {
            0..7 => f32::from_bits(self.u64() as u32),
            7..10 => SPECIAL[self.below(SPECIAL.len() as u64) as usize],
            _ => 4.0 * self.unit() - 2.0,
        }
    }
    /// Mostly ordinary non-negative values, sometimes any bits.
    fn colour(&mut self) -> f32 {
        if self.below(8) == 0 { self.any() } else { self.unit() }
    }
    fn rgb(&mut self) -> Rgb {
        Rgb::new(self.colour(), self.colour(), self.colour())
    }
    fn vec(&mut self, any: bool) -> Vec3 {
        if any {
            Vec3::new(self.any(), self.any(), self.any())
        } else {
            Vec3::new(4.0 * self.unit() - 2.0, 4.0 * self.unit() - 2.0, 4.0 * self.unit() - 2.0)
        }
    }
}

fn light(rng: &mut Rng) -> Light {
    let wild = rng.below(3) == 0;
    let base = if rng.below(2) == 0 {
        Light::directional(rng.vec(wild), rng.rgb())
    } else {
        let l = Light::point(rng.vec(wild) * 2.0, rng.rgb());
        let (kc, kl, kq) = if rng.below(3) == 0 {
            (rng.any(), rng.any(), rng.any())
        } else {
            (rng.unit(), 0.3 * rng.unit(), 0.1 * rng.unit())
        };
        l.with_attenuation(kc, kl, kq).unwrap_or(l)
    };
    let spotted = if rng.below(3) == 0 {
        let cut = if wild { rng.any() } else { 1.5 * rng.unit() };
        let e = if wild { rng.any() } else { [0.0, 1.0, 8.0, 30.5, 128.0][rng.below(5) as usize] };
        base.with_spot(rng.vec(wild), cut, e).unwrap_or(base)
    } else {
        base
    };
    if rng.below(2) == 0 {
        spotted.with_ambient(rng.rgb()).with_diffuse(rng.rgb()).with_specular(rng.rgb())
    } else {
        spotted
    }
}

fn material(rng: &mut Rng, shininess: f32) -> Material {
    let fallback = Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::splat(0.8))
        .specular(Rgb::splat(0.3))
        .shininess(shininess)
        .build()
        .unwrap();
    let m = Material::builder()
        .ambient(rng.rgb())
        .diffuse(rng.rgb())
        .specular(rng.rgb())
        .shininess(shininess)
        .build()
        .unwrap_or(fallback);
    let m = m.with_emission(rng.rgb() * 0.1).unwrap_or(m);
    if rng.below(2) == 0 { m.with_lobe(Lobe::Phong) } else { m }
}

/// 0 finite, 1 +∞, 2 −∞, 3 NaN.
fn class(x: f32) -> u8 {
    if x.is_nan() {
        3
    } else if x == f32::INFINITY {
        1
    } else if x == f32::NEG_INFINITY {
        2
    } else {
        0
    }
}

/// `a·b` with `∞·0 → 0` for non-NaN factors (the scalar path's products).
fn mul_limit(a: Rgb, b: Rgb) -> Rgb {
    let m = |a: f32, b: f32| {
        let p = a * b;
        if p.is_nan() && !a.is_nan() && !b.is_nan() { 0.0 } else { p }
    };
    Rgb::new(m(a.r, b.r), m(a.g, b.g), m(a.b, b.b))
}

/// `n/‖n‖` in f64, rounded once; zero stays zero; NaN or ∞ components give NaN.
fn unit(n: Vec3) -> Vec3 {
    let d = n.as_dvec3();
    let len = d.length();
    if len == 0.0 { Vec3::ZERO } else { (d / len).as_vec3() }
}

/// `β(n)`: the lobe base's difference (≤ 2⁻²⁰ absolute) through `x^n`, as `src/batch/mod.rs`.
fn base_term(n: f32) -> f32 {
    if n >= 1.0 { (n + 1.0) * 2f32.powi(-20) } else { 2f32.powf(-20.0 * n) + 2f32.powi(-20) }
}

fn soa(v: &[Vec<f32>; 3]) -> Soa3<'_> {
    Soa3 { x: &v[0], y: &v[1], z: &v[2] }
}

fn col3(v: &[Vec<f32>; 3]) -> SoaRgb<'_> {
    SoaRgb { r: &v[0], g: &v[1], b: &v[2] }
}

#[derive(Default, Debug, Clone, Copy)]
struct Counts {
    samples: u64,
    class_mismatch: u64,
    bound_violation: u64,
}

/// One random scene and `len` samples, checked on `which`; the first failure's description.
fn run_scene(seed: u64, which: Loop, len: usize, counts: &mut Counts) -> Option<String> {
    let mut rng = Rng(seed | 1);
    let n_lights = 1 + rng.below(5) as usize;
    let lights: Vec<Light> = (0..n_lights).map(|_| light(&mut rng)).collect();
    let wild = rng.below(3) == 0;
    let viewer = if rng.below(2) == 0 { Viewer::Infinite(rng.vec(wild)) } else { Viewer::Local(rng.vec(wild) * 3.0) };
    let shininess = [0.0, 0.25, 0.5, 1.0, 5.0, 37.5, 50.0, 128.0, 1000.0][rng.below(9) as usize];
    let m = material(&mut rng, shininess);
    let back = material(&mut rng, shininess);
    let mut scene = Lighting::new(rng.rgb(), &lights, viewer);
    match rng.below(3) {
        0 => scene = scene.with_two_sided(true),
        1 => scene = scene.with_back_material(&back),
        _ => {}
    }
    let kernel = match rng.below(5) {
        4 => Kernel::Exact(Exact::new(shininess)),
        p => Precision::ALL[p as usize].kernel(shininess),
    };
    let wild_samples = rng.below(2) == 0;
    let col =
        |rng: &mut Rng, any: bool| (0..len).map(|_| if any { rng.any() } else { 4.0 * rng.unit() - 2.0 }).collect();
    let nv: [Vec<f32>; 3] = [col(&mut rng, wild_samples), col(&mut rng, wild_samples), col(&mut rng, wild_samples)];
    let pv: [Vec<f32>; 3] = [col(&mut rng, wild_samples), col(&mut rng, wild_samples), col(&mut rng, wild_samples)];
    let albedo = |rng: &mut Rng| -> [Vec<f32>; 3] {
        [0, 1, 2].map(|_| (0..len).map(|_| if rng.below(8) == 0 { rng.any() } else { rng.unit() }).collect())
    };
    let ad = (rng.below(2) == 0).then(|| albedo(&mut rng));
    let asp = (rng.below(3) == 0).then(|| albedo(&mut rng));
    let samples = Samples {
        normals: soa(&nv),
        positions: Some(soa(&pv)),
        diffuse: ad.as_ref().map(col3),
        specular: asp.as_ref().map(col3),
    };
    let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    shade_on(which, &scene, &m, &kernel, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b }).unwrap();
    let kerr = kernel.error_bound().map_or(0.0, |e| e.relative);
    let e_spot = lights.iter().filter_map(|l| l.spot()).map(|s| s.exponent()).fold(0.0, f32::max);
    let rel = 2.0 * kerr + base_term(shininess) + e_spot * 2f32.powi(-20) + 2f32.powi(-16);
    let at =
        |v: &Option<[Vec<f32>; 3]>, i: usize| v.as_ref().map_or(Rgb::WHITE, |v| Rgb::new(v[0][i], v[1][i], v[2][i]));
    let mut first = None;
    for i in 0..len {
        counts.samples += 1;
        let n = Vec3::new(nv[0][i], nv[1][i], nv[2][i]);
        let p = Vec3::new(pv[0][i], pv[1][i], pv[2][i]);
        let parts = scene.shade_parts_with(&kernel, &m, p, unit(n));
        let (a_d, a_s) = (at(&ad, i), at(&asp, i));
        let want = if ad.is_none() && asp.is_none() {
            parts.total()
        } else {
            parts.ambient + mul_limit(parts.diffuse, a_d) + mul_limit(parts.specular, a_s)
        };
        let got = Rgb::new(r[i], g[i], b[i]);
        // The energy the error is relative to: every light's three weighted colours times
        // its factor (both sides' materials), and the ambient term.
        let mut energy = parts.ambient.abs();
        for l in &lights {
            let f = l.incident(p).factor.abs();
            for mm in [&m, &back] {
                let e = (l.ambient() * mm.ambient()).abs()
                    + (l.diffuse() * mm.diffuse() * a_d).abs()
                    + (l.specular() * mm.specular() * a_s).abs();
                energy += e * f;
            }
        }
        let mut bad_class = false;
        let mut bad_value = false;
        for (w, o, e) in [(want.r, got.r, energy.r), (want.g, got.g, energy.g), (want.b, got.b, energy.b)] {
            if class(w) != class(o) {
                bad_class = true;
            } else if class(w) == 0 && (w - o).abs() > e * rel + 1e-35 {
                bad_value = true;
            }
        }
        counts.class_mismatch += u64::from(bad_class);
        counts.bound_violation += u64::from(bad_value);
        if (bad_class || bad_value) && first.is_none() {
            first = Some(format!(
                "seed {seed:#x}, {which:?}, sample {i}: normal {n:?} (bits {:?}), position {p:?}, albedo {a_d:?} / {a_s:?}, \
                 lights {lights:?}, viewer {viewer:?}, two-sided {} (back {}), material {m:?}, kernel {}: \
                 batch {got:?}, scalar {want:?}, relative bound {rel:e} of energy {energy:?}",
                n.to_array().map(f32::to_bits),
                scene.two_sided(),
                scene.back_material().is_some(),
                kernel.name(),
            ));
        }
    }
    first
}

const LOOPS: [Loop; 3] = [Loop::Auto, Loop::Avx2, Loop::Portable];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Arbitrary scenes and samples: no class mismatch, no bound violation, on every loop.
    #[test]
    fn batch_keeps_the_scalar_contract_on_arbitrary_bits(seed in any::<u64>(), len in 1usize..80) {
        for which in LOOPS {
            let mut counts = Counts::default();
            let failure = run_scene(seed, which, len, &mut counts);
            prop_assert!(failure.is_none(), "{}", failure.unwrap());
        }
    }
}

/// The long run: `PHONG_CONTRACT_SAMPLES` (default 10 M) samples per loop, counts printed.
#[test]
#[ignore = "long: run with --release --ignored --nocapture (see the module docs)"]
fn ten_million_arbitrary_samples_per_loop() {
    let want: u64 = std::env::var("PHONG_CONTRACT_SAMPLES").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000_000);
    let mut failures = Vec::new();
    for which in LOOPS {
        let mut counts = Counts::default();
        let mut seed = 0x5eed_0000_u64;
        while counts.samples < want {
            seed = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
            if let Some(f) = run_scene(seed, which, 256, &mut counts)
                && failures.len() < 5
            {
                failures.push(f);
            }
        }
        println!(
            "{which:?}: {} samples, {} class mismatches, {} bound violations",
            counts.samples, counts.class_mismatch, counts.bound_violation
        );
    }
    assert!(failures.is_empty(), "first failures:\n{}", failures.join("\n"));
}
