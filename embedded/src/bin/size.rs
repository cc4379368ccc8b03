//! The code-size probe: a bare-metal program whose only root is one `shade` call with one
//! directional light and the power kernel chosen by `--cfg kernel="…"` (see
//! `embedded/make_docs.py`). Everything it links is what that call needs: `.text` of the
//! linked program (LTO, `--gc-sections`) minus the `kernel="none"` program is the cost of
//! `shade` with that kernel. Inputs pass through `black_box`, so nothing is folded away.
//! On a hosted target it does nothing.

#![cfg_attr(target_os = "none", no_std)]
#![cfg_attr(target_os = "none", no_main)]

#[cfg(target_os = "none")]
mod bare {
    use core::hint::black_box;
    use glam::Vec3;
    use phong::{Light, Lighting, Material, Rgb, Viewer};

    /// The call being measured (`kernel = "none"` or no `kernel`: no call, the baseline).
    #[inline(never)]
    fn shade(scene: &Lighting<'_>, m: &Material, normal: Vec3) -> [u8; 3] {
        let n = black_box(32.0f32);
        #[cfg(not(any(
            kernel = "exact",
            kernel = "exact+srgb8-f64",
            kernel = "integer",
            kernel = "integer+srgb8",
            kernel = "poly-fast",
            kernel = "poly-fast+srgb8",
            kernel = "poly-fine",
            kernel = "table",
            kernel = "micromath"
        )))]
        let c = {
            let _ = (scene, m, n);
            Rgb::new(normal.x, normal.y, normal.z)
        };
        #[cfg(any(kernel = "exact", kernel = "exact+srgb8-f64"))]
        let c = scene.shade_with(&phong::power::Exact::new(n), m, Vec3::ZERO, normal);
        #[cfg(any(kernel = "integer", kernel = "integer+srgb8"))]
        let c = match phong::power::Integer::new(n) {
            Some(k) => scene.shade_with(&k, m, Vec3::ZERO, normal),
            None => Rgb::BLACK,
        };
        #[cfg(any(kernel = "poly-fast", kernel = "poly-fast+srgb8"))]
        let c = scene.shade_with(&phong::power::PolyFast::new(n), m, Vec3::ZERO, normal);
        #[cfg(kernel = "poly-fine")]
        let c = scene.shade_with(&phong::power::PolyFine::new(n), m, Vec3::ZERO, normal);
        #[cfg(kernel = "table")]
        let c = scene.shade_with(&phong::power::Table::new(n), m, Vec3::ZERO, normal);
        #[cfg(kernel = "micromath")]
        let c = scene.shade_with(&phong_embedded::Micromath::new(n), m, Vec3::ZERO, normal);
        // The 8-bit output: the crate's exact f32 encoder, or the f64 reference curve.
        #[cfg(any(kernel = "poly-fast+srgb8", kernel = "integer+srgb8"))]
        return <[u8; 3]>::from(phong::srgb::Srgb8::from_linear(c));
        #[cfg(kernel = "exact+srgb8-f64")]
        return [c.r, c.g, c.b].map(phong::srgb::reference::encode_u8);
        #[allow(unreachable_code, reason = "the encoding variants return above")]
        black_box([c.r, c.g, c.b]).map(|v| v.to_bits() as u8)
    }

    /// The program's entry point (the linker's default, `_start`).
    #[unsafe(no_mangle)]
    #[allow(clippy::empty_loop, reason = "the probe is never run, only linked and measured")]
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
                black_box(shade(&scene, &m, black_box(Vec3::Z)));
            }
        }
        loop {}
    }

    #[panic_handler]
    #[allow(clippy::empty_loop, reason = "the probe is never run, only linked and measured")]
    fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
        loop {}
    }
}

#[cfg(not(target_os = "none"))]
fn main() {}
