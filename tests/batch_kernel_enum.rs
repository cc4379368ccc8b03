//! The run-time `Kernel` enum runs the loop of the concrete kernel it holds: `shade_on` with
//! `&Kernel::X(k)` writes the same bits as `shade_on` with `&k`, on every loop, for every
//! kernel, in the common scene (directional lights, infinite eye: the loop's own copy) and in
//! a general one (point and spot lights, local eye, per-sample albedo).

use glam::Vec3;
use phong::batch::{Loop, Samples, Soa3, SoaRgb, SoaRgbMut, shade_on};
use phong::power::{Kernel, PowerKernel};
use phong::{Light, Lighting, Material, Rgb, Viewer};

const COUNT: usize = 203; // not a multiple of any register width: a padded tail

struct Tile {
    n: [Vec<f32>; 3],
    p: [Vec<f32>; 3],
    a: [Vec<f32>; 3],
}

fn tile() -> Tile {
    let mut t = Tile { n: Default::default(), p: Default::default(), a: Default::default() };
    for i in 0..COUNT {
        let (u, v) = ((i % 17) as f32 / 8.0 - 1.0, (i / 17) as f32 / 6.0 - 1.0);
        for (k, x) in [u, v, 1.0 + 0.1 * u * v].into_iter().enumerate() {
            t.n[k].push(x);
        }
        for (k, x) in [u, v, 0.05 * u].into_iter().enumerate() {
            t.p[k].push(x);
        }
        for (k, x) in [0.5 + 0.4 * u, 0.7, 0.9 - 0.3 * v.abs()].into_iter().enumerate() {
            t.a[k].push(x);
        }
    }
    t
}

fn shade<K: PowerKernel>(which: Loop, scene: &Lighting<'_>, m: &Material, k: &K, t: &Tile, general: bool) -> Vec<u32> {
    let mut out = [vec![0.0f32; COUNT], vec![0.0; COUNT], vec![0.0; COUNT]];
    let normals = Soa3 { x: &t.n[0], y: &t.n[1], z: &t.n[2] };
    let mut samples = Samples::new(normals);
    if general {
        samples = samples.with_positions(Soa3 { x: &t.p[0], y: &t.p[1], z: &t.p[2] }).with_diffuse(SoaRgb {
            r: &t.a[0],
            g: &t.a[1],
            b: &t.a[2],
        });
    }
    let [r, g, b] = &mut out;
    shade_on(which, scene, m, k, samples, SoaRgbMut { r, g, b }).unwrap();
    out.iter().flatten().map(|x| x.to_bits()).collect()
}

#[test]
fn the_enum_gives_the_concrete_kernels_bits_on_every_loop() {
    let t = tile();
    let suns = [
        Light::directional(Vec3::new(1.0, 1.0, 1.0), Rgb::WHITE),
        Light::directional(Vec3::new(-0.3, 0.2, 1.0), Rgb::new(0.4, 0.5, 0.6)),
    ];
    let mixed = [
        Light::directional(Vec3::new(1.0, 1.0, 1.0), Rgb::WHITE),
        Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap(),
        Light::point(Vec3::new(0.0, 0.0, 2.0), Rgb::splat(0.8)).with_spot(Vec3::NEG_Z, 0.6, 8.0).unwrap(),
    ];
    let scenes = [
        (Lighting::new(Rgb::splat(0.1), &suns, Viewer::Infinite(Vec3::Z)), false),
        (Lighting::new(Rgb::splat(0.1), &mixed, Viewer::Local(Vec3::new(0.0, 0.0, 4.0))), true),
    ];
    let mut compared = 0;
    for n in [50.0, 37.5, 0.5] {
        let m = Material::builder()
            .ambient(Rgb::splat(0.2))
            .diffuse(Rgb::new(0.8, 0.3, 0.1))
            .specular(Rgb::splat(0.5))
            .shininess(n)
            .build()
            .unwrap();
        for kernel in Kernel::every(n) {
            for (scene, general) in &scenes {
                for which in [Loop::Auto, Loop::Avx2, Loop::Portable] {
                    let through_enum = shade(which, scene, &m, &kernel, &t, *general);
                    let concrete = match kernel {
                        Kernel::Exact(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::IntegerWide(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::Integer(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::PolyWide(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::PolyFine(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::PolyFast(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::Table(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::Schlick(k) => shade(which, scene, &m, &k, &t, *general),
                        Kernel::SphericalGaussian(k) => shade(which, scene, &m, &k, &t, *general),
                    };
                    if let Some(i) = (0..through_enum.len()).find(|&i| through_enum[i] != concrete[i]) {
                        panic!(
                            "{} (n = {n}) on {which:?}, general scene {general}: channel {i} (sample {}) \
                             through the enum {:e}, concrete {:e}",
                            kernel.name(),
                            i % COUNT,
                            f32::from_bits(through_enum[i]),
                            f32::from_bits(concrete[i]),
                        );
                    }
                    compared += 1;
                }
            }
        }
    }
    assert!(compared >= 3 * 2 * 3 * 5, "only {compared} comparisons ran");
}
