//! The no-f64 probes, all in one bare-metal program (`.ci/embedded-check`): each probe is its
//! own out-of-line function, so `no_f64.py` can follow the linked program's call graph from
//! each one and name the probe (and the function on the path) that reaches an f64
//! soft-float routine. One link instead of one per probe; what each probe calls is what the
//! matching `size` program's `shade` calls (`size.rs`, `--cfg kernel="…"`). The control
//! `probe_control_exact_srgb8_f64` uses the f64 reference encoder and must reach them.
//! On a hosted target it does nothing.

#![cfg_attr(target_os = "none", no_std)]
#![cfg_attr(target_os = "none", no_main)]

#[cfg(target_os = "none")]
mod bare {
    use core::hint::black_box;
    use glam::Vec3;
    use phong::power::{Exact, Integer, PolyFast, PolyFine, Table};
    use phong::{Light, Lighting, Material, Rgb, Viewer};

    /// The exponent every probe's kernel is built for, unknown to the optimiser.
    fn n() -> f32 {
        black_box(32.0f32)
    }

    fn bits(c: Rgb) -> [u8; 3] {
        black_box([c.r, c.g, c.b]).map(|v| v.to_bits() as u8)
    }

    /// `shade_with` and `Exact` (libm's `powf`).
    #[inline(never)]
    fn probe_exact(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(s.shade_with(&Exact::new(n()), m, Vec3::ZERO, normal))
    }

    /// `Integer::new` (its flush threshold) and its kernel.
    #[inline(never)]
    fn probe_integer(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(Integer::new(n()).map_or(Rgb::BLACK, |k| s.shade_with(&k, m, Vec3::ZERO, normal)))
    }

    /// `Table::new` (its nodes) and its kernel.
    #[inline(never)]
    fn probe_table(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(s.shade_with(&Table::new(n()), m, Vec3::ZERO, normal))
    }

    /// `PolyFast`.
    #[inline(never)]
    fn probe_poly_fast(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(s.shade_with(&PolyFast::new(n()), m, Vec3::ZERO, normal))
    }

    /// `PolyFine`.
    #[inline(never)]
    fn probe_poly_fine(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(s.shade_with(&PolyFine::new(n()), m, Vec3::ZERO, normal))
    }

    /// micromath's `powf` (the anchor row).
    #[inline(never)]
    fn probe_micromath(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        bits(s.shade_with(&phong_embedded::Micromath::new(n()), m, Vec3::ZERO, normal))
    }

    /// The recommended 8-bit path: `PolyFast` and `Srgb8::from_linear`.
    #[inline(never)]
    fn probe_poly_fast_srgb8(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        let c = s.shade_with(&PolyFast::new(n()), m, Vec3::ZERO, normal);
        <[u8; 3]>::from(phong::srgb::Srgb8::from_linear(c))
    }

    /// The control: `Exact` and the f64 reference encoder; it must reach f64 soft-float.
    #[inline(never)]
    fn probe_control_exact_srgb8_f64(s: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        let c = s.shade_with(&Exact::new(n()), m, Vec3::ZERO, normal);
        [c.r, c.g, c.b].map(phong::srgb::reference::encode_u8)
    }

    /// The f32 API a renderer uses: every light kind, every reflection term, every shading
    /// scheme and the chooser, the f32 kernels and the sRGB conversions. Left out: what
    /// computes in f64 by design (the `*Wide` kernels, `srgb::reference`).
    #[inline(never)]
    fn probe_f32_api(scene: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        use phong::reflection::{ambient, blinn_phong, lambert, phong};
        use phong::shading::{Scheme, Triangle};
        use phong::srgb;
        let p = black_box(Vec3::new(1.0, 2.0, 3.0));
        let lights = [
            Light::directional(black_box(Vec3::X), Rgb::WHITE),
            Light::point(p, Rgb::WHITE).with_attenuation(1.0, 0.1, 0.01).unwrap_or(Light::point(p, Rgb::WHITE)),
            Light::point(p, Rgb::WHITE).with_spot(-p, 0.5, 4.0).unwrap_or(Light::point(p, Rgb::WHITE)),
        ];
        let local = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Local(black_box(Vec3::Z * 5.0)));
        let n = n();
        let mut c = local.shade(m, Vec3::ZERO, normal) + scene.shade(m, Vec3::ZERO, normal);
        c += local.shade_with(&PolyFast::new(n), m, p, normal);
        c += scene.shade_with(&PolyFine::new(n), m, p, normal);
        let t = Triangle::new(black_box([Vec3::ZERO, Vec3::X, Vec3::Y]), black_box([Vec3::Z; 3]));
        for scheme in [Scheme::cheapest(&local, m, &t, 0.01), Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
            c += scheme.prepare(&local, m, &t).at(black_box(Vec3::splat(1.0 / 3.0)));
        }
        let l = black_box(Vec3::Y);
        let s = lambert(normal, l) + phong(normal, l, Vec3::Z, n) + blinn_phong(normal, l, Vec3::Z, n);
        c += ambient(Rgb::splat(s), Rgb::WHITE);
        let e = srgb::decode(srgb::encode(c.g)) + srgb::decode_u8(black_box(7));
        let mut px = [0u8; 3];
        let ok = srgb::encode_rgb8(&[c.r], &[e], &[c.b], &mut px).is_ok();
        let s8 = srgb::Srgb8::from_linear(c).to_linear();
        [px[0] ^ u8::from(ok), srgb::encode_u8(s8.g), px[2]]
    }

    /// The program's entry point (the linker's default, `_start`): every probe, each
    /// called directly (so the call graph reaches it), in a loop it never leaves.
    #[unsafe(no_mangle)]
    #[allow(clippy::empty_loop, reason = "the probes are never run, only linked and read")]
    pub extern "C" fn _start() -> ! {
        let lights = [Light::directional(black_box(Vec3::new(0.3, 0.5, 1.0)), black_box(Rgb::WHITE))];
        let scene = Lighting::new(black_box(Rgb::splat(0.1)), &lights, Viewer::Infinite(black_box(Vec3::Z)));
        let m = Material::builder()
            .ambient(black_box(Rgb::splat(0.1)))
            .diffuse(black_box(Rgb::new(0.7, 0.2, 0.1)))
            .specular(black_box(Rgb::splat(0.5)))
            .shininess(32.0)
            .build();
        if let Ok(m) = m {
            loop {
                let normal = black_box(Vec3::Z);
                black_box(probe_f32_api(&scene, &m, normal));
                black_box(probe_poly_fast_srgb8(&scene, &m, normal));
                black_box(probe_exact(&scene, &m, normal));
                black_box(probe_integer(&scene, &m, normal));
                black_box(probe_table(&scene, &m, normal));
                black_box(probe_poly_fast(&scene, &m, normal));
                black_box(probe_poly_fine(&scene, &m, normal));
                black_box(probe_micromath(&scene, &m, normal));
                black_box(probe_control_exact_srgb8_f64(&scene, &m, normal));
            }
        }
        loop {}
    }

    #[panic_handler]
    #[allow(clippy::empty_loop, reason = "the probes are never run, only linked and read")]
    fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
        loop {}
    }
}

#[cfg(not(target_os = "none"))]
fn main() {}
