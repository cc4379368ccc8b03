//! The batch path equals the scalar `Lighting::shade_with` within the kernel's error.
//!
//! Scenes are drawn from a fixed-seed generator: 1 to 16 lights (directional, point,
//! attenuated, spot), both lobes, infinite and local viewers, every kernel, unnormalised
//! normals, lengths that are not multiples of the 16-lane block.

use glam::Vec3;
use phong::batch::{BatchError, Loop, Samples, Soa3, SoaRgb, SoaRgbMut, shade, shade_at, shade_on};
use phong::power::{Kernel, PowerKernel, Precision};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// xorshift64*: deterministic, good enough to spread test inputs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    }
    fn signed(&mut self) -> f32 {
        2.0 * self.next() - 1.0
    }
    fn vec(&mut self) -> Vec3 {
        Vec3::new(self.signed(), self.signed(), self.signed())
    }
}

fn light(rng: &mut Rng) -> Light {
    let color = Rgb::new(rng.next(), rng.next(), rng.next());
    let l = match (rng.next() * 5.0) as u32 {
        0 | 1 => Light::directional(rng.vec(), color),
        2 => Light::point(rng.vec() * 4.0, color).with_attenuation(1.0, 0.2 * rng.next(), 0.1 * rng.next()).unwrap(),
        3 => Light::point(rng.vec() * 4.0, color)
            .with_attenuation(1.0, 0.2 * rng.next(), 0.1 * rng.next())
            .unwrap()
            .with_spot(rng.vec(), 0.3 + rng.next(), 16.0 * rng.next())
            .unwrap(),
        _ => Light::point(rng.vec() * 4.0, color).with_spot(rng.vec(), 0.3 + rng.next(), 4.0 * rng.next()).unwrap(),
    };
    // Half of the lights with OpenGL's three colours (an ambient part among them).
    if rng.next() < 0.5 {
        l.with_ambient(Rgb::new(rng.next(), rng.next(), rng.next()) * 0.3)
            .with_diffuse(Rgb::new(rng.next(), rng.next(), rng.next()))
            .with_specular(Rgb::new(rng.next(), rng.next(), rng.next()))
    } else {
        l
    }
}

/// The part of the agreement bound that comes from the lobe's base: the two paths' bases
/// differ by at most `2⁻²⁰` (absolute), which `x^n` turns into `n·2⁻²⁰` for `n ≥ 1`
/// (`|aⁿ − bⁿ| ≤ n·|a − b|` on [0, 1]) and into `2^(−20·n)` for `n < 1`
/// (`|aⁿ − bⁿ| ≤ |a − b|ⁿ`: `xⁿ` is ill-conditioned near 0 there). As in `src/batch/mod.rs`.
fn base_term(n: f32) -> f32 {
    if n >= 1.0 { (n + 1.0) * 2f32.powi(-20) } else { 2f32.powf(-20.0 * n) + 2f32.powi(-20) }
}

struct Case {
    two_sided: bool,
    lights: Vec<Light>,
    viewer: Viewer,
    material: Material,
    normals: [Vec<f32>; 3],
    positions: [Vec<f32>; 3],
}

fn case(rng: &mut Rng, n_lights: usize, lobe: Lobe, local: bool, shininess: f32, len: usize) -> Case {
    let lights = (0..n_lights).map(|_| light(rng)).collect();
    let viewer = if local { Viewer::Local(Vec3::new(0.0, 0.0, 5.0)) } else { Viewer::Infinite(rng.vec()) };
    let material = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.5))
        .shininess(shininess)
        .build()
        .unwrap()
        .with_lobe(lobe);
    let mut normals = [vec![], vec![], vec![]];
    let mut positions = [vec![], vec![], vec![]];
    for _ in 0..len {
        // Unnormalised: length in about [0.3, 1.7].
        let n = rng.vec();
        let p = rng.vec();
        for c in 0..3 {
            normals[c].push(n[c]);
            positions[c].push(p[c]);
        }
    }
    Case { two_sided: false, lights, viewer, material, normals, positions }
}

fn soa(v: &[Vec<f32>; 3]) -> Soa3<'_> {
    Soa3 { x: &v[0], y: &v[1], z: &v[2] }
}

fn soa_rgb(v: &[Vec<f32>; 3]) -> SoaRgb<'_> {
    SoaRgb { r: &v[0], g: &v[1], b: &v[2] }
}

/// `check_on` on every loop: the best one, the AVX2 one and the portable one.
fn check(c: &Case, k: &Kernel) {
    for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
        check_on(c, k, which);
    }
}

/// `check` on a chosen loop; `false` if that loop is not available here (then nothing is
/// checked beyond what `Loop::Auto` covers).
fn check_on(c: &Case, k: &Kernel, which: Loop) -> bool {
    check_albedo(c, k, which, None, None)
}

/// `check_on` with per-sample albedo: sample `i` must be
/// `parts.ambient + A_d[i] ⊙ parts.diffuse + A_s[i] ⊙ parts.specular` with `parts` from
/// `shade_parts_with` (albedo 1 where not given).
fn check_albedo(c: &Case, k: &Kernel, which: Loop, ad: Option<&[Vec<f32>; 3]>, asp: Option<&[Vec<f32>; 3]>) -> bool {
    let len = c.normals[0].len();
    let scene = Lighting::new(Rgb::splat(0.2), &c.lights, c.viewer).with_two_sided(c.two_sided);
    let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
    let samples = Samples {
        diffuse: ad.map(soa_rgb),
        specular: asp.map(soa_rgb),
        ..Samples::new(soa(&c.normals)).with_positions(soa(&c.positions))
    };
    let ran = shade_on(which, &scene, &c.material, k, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b }).unwrap();
    // Energy scale of the highlight: ks·Σ|colour| (factors ≤ 1 here).
    let scale: f32 = c.lights.iter().map(|l| (l.diffuse() + l.specular()).max_channel()).sum::<f32>() * 0.5 + 1.0;
    let n = k.exponent();
    let kernel_err = k.error_bound().map_or(0.0, |e| e.relative);
    // Kernel error (FMA or not, on either side) + the base's difference through x^n.
    let tol = scale * (2.0 * kernel_err + base_term(n)) + 1e-6;
    let at = |v: Option<&[Vec<f32>; 3]>, i: usize| v.map_or(Rgb::WHITE, |v| Rgb::new(v[0][i], v[1][i], v[2][i]));
    for i in 0..len {
        let nn = Vec3::new(c.normals[0][i], c.normals[1][i], c.normals[2][i]);
        let p = Vec3::new(c.positions[0][i], c.positions[1][i], c.positions[2][i]);
        let parts = scene.shade_parts_with(k, &c.material, p, nn.normalize());
        let want = parts.ambient + parts.diffuse * at(ad, i) + parts.specular * at(asp, i);
        let got = Rgb::new(r[i], g[i], b[i]);
        let d = (got - want).abs().max_channel();
        assert!(
            d <= tol,
            "{} n = {n}, {which:?} loop, sample {i}: normal {nn:?}, position {p:?}, lights {:?}, viewer {:?}, lobe {:?}, \
             albedo {:?} / {:?}: batch {got:?}, scalar {want:?}, |diff| {d:e} > {tol:e}",
            k.name(),
            c.lights,
            c.viewer,
            c.material.lobe(),
            at(ad, i),
            at(asp, i),
        );
    }
    ran
}

/// Per-sample diffuse and specular albedo (either, both), on every loop, uniform and local
/// scenes: the albedo multiplies each sample's diffuse and specular parts.
#[test]
fn per_sample_albedo_multiplies_the_parts() {
    let mut rng = Rng(0x00a1_bed0);
    for (n_lights, len, local) in [(1, 37, false), (3, 64, false), (2, 45, true), (5, 100, true)] {
        for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
            let mut c = case(&mut rng, n_lights, lobe, local, 50.0, len);
            if !local {
                c.lights = (0..n_lights)
                    .map(|_| Light::directional(rng.vec(), Rgb::new(rng.next(), rng.next(), 1.0)))
                    .collect();
            }
            let mut map = || [0, 1, 2].map(|_| (0..len).map(|_| rng.next()).collect::<Vec<f32>>());
            let (ad, asp) = (map(), map());
            for k in Kernel::every(50.0) {
                for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
                    check_albedo(&c, &k, which, Some(&ad), None);
                    check_albedo(&c, &k, which, None, Some(&asp));
                    check_albedo(&c, &k, which, Some(&ad), Some(&asp));
                }
            }
        }
    }
}

/// A NaN or infinite albedo gives the scalar path's class per channel (NaN where the scalar
/// `A ⊙ part` is NaN, also where the part is 0), including where no light multiplies the
/// albedo in the loop: no light, a light culled (a sun outside its own spot cone), the
/// specular lobe off (`ks = 0`). Finite channels agree within the bound of `check_albedo`.
#[test]
fn non_finite_albedo_keeps_the_scalar_class() {
    let mut rng = Rng(0x0a1b_ed0f);
    let len = 45;
    let specials = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.0, 1.0, 0.5, 3e38];
    let map = |rng: &mut Rng| {
        [0, 1, 2].map(|_| {
            (0..len).map(|i| if i % 3 == 0 { specials[(rng.next() * 7.0) as usize % 7] } else { rng.next() }).collect()
        })
    };
    let culled = Light::directional(Vec3::Z, Rgb::WHITE).with_spot(Vec3::Z, 0.2, 1.0).unwrap();
    let plain = Material::builder().ambient(Rgb::splat(0.1)).diffuse(Rgb::splat(0.6));
    let scenes: [(&str, Vec<Light>, Material); 4] = [
        ("no light", vec![], plain.specular(Rgb::splat(0.5)).shininess(50.0).build().unwrap()),
        ("culled sun", vec![culled], plain.specular(Rgb::splat(0.5)).shininess(50.0).build().unwrap()),
        (
            "ks = 0",
            vec![Light::directional(Vec3::ONE, Rgb::WHITE)],
            plain.specular(Rgb::BLACK).shininess(50.0).build().unwrap(),
        ),
        (
            "lit",
            vec![Light::directional(Vec3::ONE, Rgb::WHITE)],
            plain.specular(Rgb::splat(0.5)).shininess(50.0).build().unwrap(),
        ),
    ];
    let mut checked = 0;
    for (name, lights, material) in &scenes {
        let mut c = case(&mut rng, 0, Lobe::BlinnPhong, false, 50.0, len);
        c.lights = lights.clone();
        c.material = *material;
        let (ad, asp) = (map(&mut rng), map(&mut rng));
        let scene = Lighting::new(Rgb::splat(0.2), &c.lights, c.viewer);
        let k = Precision::F32Reference.kernel(50.0);
        for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
            for (d, s) in [(Some(&ad), None), (None, Some(&asp)), (Some(&ad), Some(&asp))] {
                let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
                let samples = Samples {
                    diffuse: d.map(soa_rgb),
                    specular: s.map(soa_rgb),
                    ..Samples::new(soa(&c.normals)).with_positions(soa(&c.positions))
                };
                shade_on(which, &scene, &c.material, &k, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })
                    .unwrap();
                let at =
                    |v: Option<&[Vec<f32>; 3]>, i: usize| v.map_or(Rgb::WHITE, |v| Rgb::new(v[0][i], v[1][i], v[2][i]));
                for i in 0..len {
                    let n = Vec3::new(c.normals[0][i], c.normals[1][i], c.normals[2][i]);
                    let p = Vec3::new(c.positions[0][i], c.positions[1][i], c.positions[2][i]);
                    let parts = scene.shade_parts_with(&k, &c.material, p, n.normalize());
                    // The contract's product: `∞·0` of non-NaN factors is 0 (as the scalar
                    // path's `mul_limit`), a NaN factor gives NaN.
                    let lim = |p: Rgb, a: Rgb| {
                        let m =
                            |x: f32, y: f32| if (x * y).is_nan() && !x.is_nan() && !y.is_nan() { 0.0 } else { x * y };
                        Rgb::new(m(p.r, a.r), m(p.g, a.g), m(p.b, a.b))
                    };
                    let want = parts.ambient + lim(parts.diffuse, at(d, i)) + lim(parts.specular, at(s, i));
                    let got = [r[i], g[i], b[i]];
                    for (ch, (&x, y)) in got.iter().zip([want.r, want.g, want.b]).enumerate() {
                        let same = if y.is_nan() {
                            x.is_nan()
                        } else if y.is_infinite() {
                            x == y
                        } else {
                            x.is_finite() && (x - y).abs() <= 1e-5 * y.abs().max(1.0)
                        };
                        assert!(
                            same,
                            "{name}, {which:?} loop, sample {i} channel {ch}: albedo {:?} / {:?}, normal {n:?}: batch {x}, scalar {y}",
                            at(d, i),
                            at(s, i)
                        );
                        checked += usize::from(!y.is_finite());
                    }
                }
            }
        }
    }
    // The specials did reach the output (NaN and ∞ channels were compared).
    assert!(checked > 100, "{checked} non-finite channels compared");
}

#[test]
fn batch_equals_scalar_for_every_kernel_lobe_and_viewer() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for (n_lights, len) in [(1, 37), (2, 16), (5, 33), (16, 21)] {
        for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
            for local in [false, true] {
                for shininess in [0.25, 0.5, 5.0, 37.5, 50.0, 1000.0] {
                    let mut c = case(&mut rng, n_lights, lobe, local, shininess, len);
                    for two_sided in [false, true] {
                        c.two_sided = two_sided;
                        for k in Kernel::every(shininess) {
                            check(&c, &k);
                        }
                    }
                }
            }
        }
    }
}

/// Only directional lights and an infinite viewer: the scenes the hand-written AVX-512 loop
/// takes (32 samples per iteration), with slices long enough to run it several times and
/// tails of every kind; spot cones on directional lights scale their energy.
#[test]
fn uniform_scenes_every_kernel_lobe_and_light_count() {
    let mut rng = Rng(0x0005_eed0_fa11);
    let mut ran_avx2 = false;
    for (n_lights, len) in [(1, 32), (1, 100), (2, 64), (3, 95), (8, 161), (16, 70)] {
        for lobe in [Lobe::BlinnPhong, Lobe::Phong] {
            for shininess in [0.0, 1.0, 5.0, 50.0, 128.0, 1000.0, 37.5] {
                let mut c = case(&mut rng, n_lights, lobe, false, shininess, len);
                c.lights = (0..n_lights)
                    .map(|i| {
                        let l = Light::directional(rng.vec(), Rgb::new(rng.next(), rng.next(), rng.next()));
                        if i % 3 == 2 { l.with_spot(rng.vec(), 1.2, 2.0).unwrap() } else { l }
                    })
                    .collect();
                // Normals near the mirror direction of the first light, so the highlight's
                // peak (where x^n is most sensitive to the base) is in the data.
                let (l, v) = match (c.lights[0].source(), c.viewer) {
                    (phong::Source::Directional { to_light }, Viewer::Infinite(v)) => (to_light, v),
                    _ => unreachable!(),
                };
                let h = (l + v).normalize_or_zero();
                for i in (0..len).step_by(7) {
                    let jitter = rng.vec() * 0.01;
                    for k in 0..3 {
                        c.normals[k][i] = (h + jitter)[k] * (0.5 + rng.next());
                    }
                }
                for k in Kernel::every(shininess) {
                    // The best loop here (AVX-512 on the development machine), the AVX2 one
                    // (run wherever the CPU has AVX2, which AVX-512 CPUs do) and the portable one.
                    for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
                        ran_avx2 |= check_on(&c, &k, which) && which == Loop::Avx2;
                    }
                }
            }
        }
    }
    if !ran_avx2 {
        eprintln!("note: this CPU has no AVX2 + FMA; the AVX2 loop was not checked");
    }
}

/// Zero, NaN, huge and tiny normals inside otherwise ordinary 32-sample blocks: the
/// hand-written loop hands those blocks to the portable one, whose results must still be
/// the scalar path's (zero → unlit, NaN → NaN, any finite length → the unit normal's shade).
#[test]
fn uniform_scenes_odd_normals_inside_blocks() {
    let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::splat(0.5), &lights, Viewer::Infinite(Vec3::new(0.0, -0.6, 0.8)));
    let m = Material::builder()
        .ambient(Rgb::splat(0.5))
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    let len = 96;
    let mut x = vec![0.1_f32; len];
    let y = vec![0.0_f32; len];
    let mut z = vec![1.0_f32; len];
    (x[3], z[3]) = (0.0, 0.0); // zero
    x[40] = f32::NAN;
    (x[41], z[41]) = (1e30, 3e30); // ‖N‖² overflows
    (x[70], z[70]) = (1e-30, 3e-30); // ‖N‖² underflows
    let every_loop = Precision::ALL.into_iter().flat_map(|p| [Loop::Auto, Loop::Avx2, Loop::Portable].map(|w| (p, w)));
    for (p, which) in every_loop {
        let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        let k = p.kernel(m.shininess());
        let out = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
        shade_on(which, &scene, &m, &k, Soa3 { x: &x, y: &y, z: &z }.into(), out).unwrap();
        assert_eq!(r[3], 0.25, "{p:?} {which:?}: zero normal gave {}", r[3]);
        assert!(r[40].is_nan() && g[40].is_nan() && b[40].is_nan(), "{p:?} {which:?}: NaN normal gave {}", r[40]);
        let want = scene.shade_with(&k, &m, Vec3::ZERO, Vec3::new(1.0, 0.0, 3.0).normalize());
        for i in [41, 70] {
            let d = (Rgb::new(r[i], g[i], b[i]) - want).abs().max_channel();
            assert!(d <= 2e-5, "{p:?} {which:?}: sample {i} gave {:?}, scalar {want:?}", Rgb::new(r[i], g[i], b[i]));
        }
        let want = scene.shade_with(&k, &m, Vec3::ZERO, Vec3::new(0.1, 0.0, 1.0).normalize());
        for i in (0..len).filter(|i| ![3, 40, 41, 70].contains(i)) {
            let d = (Rgb::new(r[i], g[i], b[i]) - want).abs().max_channel();
            assert!(d <= 2e-5, "{p:?} {which:?}: sample {i} gave {:?}, scalar {want:?}", Rgb::new(r[i], g[i], b[i]));
        }
    }
}

/// Long slices (≥ 2¹⁶ samples: the hand-written loop peels samples until the output is
/// 64-byte aligned) written at every offset within a cache line: the same bits at every
/// offset, on every loop, and the scalar path's values within the kernel's error.
#[test]
fn long_slices_at_every_output_alignment() {
    let mut rng = Rng(7);
    let len = (1 << 16) + 37;
    let mut c = case(&mut rng, 3, Lobe::BlinnPhong, false, 50.0, len);
    c.lights = (0..3).map(|_| Light::directional(rng.vec(), Rgb::new(rng.next(), rng.next(), rng.next()))).collect();
    let k = Precision::Srgb8.kernel(50.0);
    check(&c, &k);
    let scene = Lighting::new(Rgb::splat(0.2), &c.lights, c.viewer);
    for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
        let mut first: Option<Vec<[u32; 3]>> = None;
        for off in 0..16 {
            let (mut r, mut g, mut b) = (vec![0.0; len + 16], vec![0.0; len + 16], vec![0.0; len + 16]);
            let out = SoaRgbMut { r: &mut r[off..off + len], g: &mut g[off..off + len], b: &mut b[off..off + len] };
            shade_on(which, &scene, &c.material, &k, soa(&c.normals).into(), out).unwrap();
            let bits: Vec<[u32; 3]> =
                (off..off + len).map(|i| [r[i].to_bits(), g[i].to_bits(), b[i].to_bits()]).collect();
            match &first {
                None => first = Some(bits),
                Some(f) => {
                    let i = f.iter().zip(&bits).position(|(a, b)| a != b);
                    assert!(i.is_none(), "{which:?}: output offset {off}: sample {i:?} differs from offset 0");
                }
            }
        }
    }
}

#[test]
fn many_lights_beyond_the_prepared_sixteen() {
    let mut rng = Rng(42);
    let c = case(&mut rng, 20, Lobe::BlinnPhong, false, 10.0, 19);
    check(&c, &Precision::F32Reference.kernel(10.0));
}

#[test]
fn edge_samples_zero_nan_and_mirror() {
    let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    let scene = Lighting::new(Rgb::splat(0.5), &lights, Viewer::Infinite(Vec3::new(0.0, -0.6, 0.8)));
    let m = Material::builder()
        .ambient(Rgb::splat(0.5))
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.5))
        .shininess(50.0)
        .build()
        .unwrap();
    // Zero normal: unlit (ambient 0.25); NaN normal: NaN; N = +z: mirror, lobe 1:
    // 0.25 + 0.5·0.8 + 0.5·1 = 1.15; N = −2z: facing away (0.25).
    let x = [0.0, f32::NAN, 0.0, 0.0];
    let y = [0.0, 0.0, 0.0, 0.0];
    let z = [0.0, 1.0, 1.0, -2.0];
    let (mut r, mut g, mut b) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    let k = shade_at(
        &scene,
        &m,
        Precision::F16,
        Soa3 { x: &x, y: &y, z: &z }.into(),
        SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
    )
    .unwrap();
    assert_eq!(k.name(), "integer");
    assert_eq!(r[0], 0.25, "zero normal");
    assert!(r[1].is_nan(), "NaN normal gave {}", r[1]);
    // The batch's 1/‖N‖ is good to a few ulp, which x^50 turns into ≈ 50·4·6e-8 = 1.2e-5
    // relative on the 0.5 highlight.
    assert!((r[2] - 1.15).abs() < 1e-5, "mirror: {}", r[2]);
    assert_eq!(r[3], 0.25, "facing away");
}

#[test]
fn refusals_write_nothing() {
    let lights = [Light::point(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::OPENGL_DEFAULT;
    let k = Kernel::every(m.shininess()).next().unwrap();
    let one = [1.0];
    let (mut r, mut g, mut b) = ([7.0], [7.0], [7.0]);
    let n = Soa3 { x: &one, y: &one, z: &one };
    let e = shade(&scene, &m, &k, n.into(), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    assert_eq!(e, Err(BatchError::PositionsRequired));
    let short = Soa3 { x: &one, y: &[], z: &one };
    let e = shade(&scene, &m, &k, Samples::new(short).with_positions(n), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    assert_eq!(e, Err(BatchError::LengthMismatch { slice: "normals.y", expected: 1, found: 0 }));
    // A kernel built for another exponent than the material's is refused, not used.
    let e = shade(
        &scene,
        &m,
        &phong::power::Exact::new(7.0),
        Samples::new(n).with_positions(n),
        SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
    );
    assert_eq!(e, Err(BatchError::ExponentMismatch { kernel: 7.0, shininess: m.shininess() }));
    assert_eq!(r, [7.0]);
}
