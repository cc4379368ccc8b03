//! Runs the vector set and prints it, one line per group: `name: bits bits …` (f32 bit
//! patterns in hex). On the Cortex-M4F (QEMU's `mps2-an386`, semihosting) it also prints
//! `# cost` lines: instructions executed per call, counted with QEMU's `-icount` mode
//! (see `count`). On the host it prints the same value lines, for `compare.py`.

#![cfg_attr(target_os = "none", no_std)]
#![cfg_attr(target_os = "none", no_main)]

#[cfg(target_os = "none")]
mod target {
    use core::fmt::Write;
    use cortex_m::peripheral::{SYST, syst::SystClkSource};
    use cortex_m_rt::entry;
    use cortex_m_semihosting::{debug, hprintln};
    use glam::Vec3;
    use phong::power::{Exact, Integer, PolyFast, PolyFine, PowerKernel, Table};
    use phong::srgb::{Srgb8, reference};
    use phong::{Light, Lighting, Material, Rgb, Viewer};
    use phong_embedded::{Micromath, Sink, run};

    /// One output line, formatted without allocation.
    struct Line {
        buf: [u8; 4096],
        len: usize,
    }

    impl Write for Line {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            let end = self.len + s.len();
            if end > self.buf.len() {
                return Err(core::fmt::Error);
            }
            self.buf[self.len..end].copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }

    struct Semihosting;

    impl Sink for Semihosting {
        fn emit(&mut self, name: &str, values: &[f32]) {
            let mut line = Line { buf: [0; 4096], len: 0 };
            let mut ok = write!(line, "{name}:").is_ok();
            for v in values {
                ok &= write!(line, " {:08x}", v.to_bits()).is_ok();
            }
            let text = core::str::from_utf8(&line.buf[..line.len]).unwrap_or("?");
            hprintln!("{}{}", text, if ok { "" } else { " (truncated)" });
        }
    }

    /// SysTick ticks elapsed (it counts down from its 24-bit reload value).
    fn ticks_since(start: u32) -> u32 {
        start.wrapping_sub(SYST::get_current()) & 0x00ff_ffff
    }

    const CALLS: usize = 1024;

    /// The SysTick ticks of `CALLS` calls of `f` on varying normals. Under `-icount
    /// shift=0` QEMU advances virtual time by exactly 1 ns per executed instruction, and
    /// SysTick counts the 25 MHz CPU clock of the MPS2 board in virtual time: one tick per
    /// 40 instructions. The count is exact up to that quantum (±40 instructions over the
    /// 1024 calls, ±0.04 per call); `main` prints a calibration on a loop of known length.
    fn count(mut f: impl FnMut(Vec3) -> Rgb) -> u32 {
        let normals: [Vec3; 16] =
            core::array::from_fn(|i| Vec3::new(0.05 * i as f32 - 0.4, 0.3 - 0.03 * i as f32, 0.9).normalize());
        let start = SYST::get_current();
        for i in 0..CALLS {
            core::hint::black_box(f(core::hint::black_box(normals[i % 16])));
        }
        ticks_since(start)
    }

    #[inline(never)]
    fn shade_with<K: PowerKernel>(scene: &Lighting<'_>, m: &Material, k: &K, n: Vec3) -> Rgb {
        scene.shade_with(k, m, Vec3::ZERO, n)
    }

    fn cost_lines() {
        let lights = [Light::directional(Vec3::new(0.3, 0.5, 1.0), Rgb::WHITE)];
        let scene = Lighting::new(Rgb::splat(0.1), &lights, Viewer::Infinite(Vec3::Z));
        let Ok(m) = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::new(0.7, 0.2, 0.1))
            .specular(Rgb::splat(0.5))
            .shininess(32.0)
            .build()
        else {
            return;
        };
        let base = count(|n| Rgb::new(n.x, n.y, n.z));
        let per_call = |ticks: u32| (ticks.saturating_sub(base) as f32) * 40.0 / CALLS as f32;
        hprintln!(
            "# cost: instructions per call (QEMU -icount shift=0, SysTick at 25 MHz), loop overhead {} subtracted",
            base as f32 * 40.0 / CALLS as f32
        );
        macro_rules! row {
            ($name:expr, $k:expr) => {{
                let k = $k;
                let t = count(|n| shade_with(&scene, &m, &k, n));
                hprintln!("# cost shade_with 1 light, {}: {:.1}", $name, per_call(t));
            }};
        }
        row!("exact", Exact::new(32.0));
        if let Some(k) = Integer::new(32.0) {
            row!("integer", k);
        }
        row!("poly-fast", PolyFast::new(32.0));
        row!("poly-fine", PolyFine::new(32.0));
        row!("table", Table::new(32.0));
        row!("micromath", Micromath::new(32.0));
        let t = count(|n| {
            let s = Srgb8::from_linear(Rgb::new(n.x.abs(), n.y.abs(), n.z));
            Rgb::new(f32::from(s.r), f32::from(s.g), f32::from(s.b))
        });
        hprintln!("# cost Srgb8::from_linear (f32, exact): {:.1}", per_call(t));
        let t = count(|n| {
            let [r, g, b] = [n.x.abs(), n.y.abs(), n.z].map(reference::encode_u8);
            Rgb::new(f32::from(r), f32::from(g), f32::from(b))
        });
        hprintln!("# cost srgb::reference::encode_u8 x3 (f64): {:.1}", per_call(t));
    }

    #[entry]
    fn main() -> ! {
        if let Some(p) = cortex_m::Peripherals::take() {
            let mut syst = p.SYST;
            syst.set_clock_source(SystClkSource::Core);
            syst.set_reload(0x00ff_ffff);
            syst.clear_current();
            syst.enable_counter();
            // Calibration: 40 000 iterations of a loop whose body is 6 instructions at
            // opt-level "s" (nop, str, adds, ldr, cmp, blo: `black_box` keeps `i` in memory;
            // read it with llvm-objdump), so 240 000 instructions if SysTick counts one tick
            // per 40 instructions.
            let start = SYST::get_current();
            let mut i = 0u32;
            while core::hint::black_box(i) < 40_000 {
                cortex_m::asm::nop();
                i += 1;
            }
            hprintln!("# calibration: {} instructions for the 40 000-iteration nop loop", ticks_since(start) * 40);
            run(&mut Semihosting);
            cost_lines();
        }
        debug::exit(debug::EXIT_SUCCESS);
        loop {
            cortex_m::asm::wfi();
        }
    }

    #[panic_handler]
    fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
        hprintln!("panic: {}", info);
        debug::exit(debug::EXIT_FAILURE);
        loop {
            cortex_m::asm::wfi();
        }
    }
}

#[cfg(not(target_os = "none"))]
fn main() {
    struct Stdout;
    impl phong_embedded::Sink for Stdout {
        fn emit(&mut self, name: &str, values: &[f32]) {
            let bits: Vec<String> = values.iter().map(|v| format!(" {:08x}", v.to_bits())).collect();
            println!("{name}:{}", bits.concat());
        }
    }
    phong_embedded::run(&mut Stdout);
}
