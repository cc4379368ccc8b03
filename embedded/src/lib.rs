//! The fixed vector set that `phong` is checked with on a Cortex-M4F (under QEMU) and on
//! the host: the same code, the same inputs, printed as f32 bit patterns so the two runs
//! can be compared bit for bit (`compare.py`).
//!
//! Also the `micromath` anchor kernel, shared with the `size` binary.

#![no_std]

use glam::Vec3;
use phong::power::{
    Exact, Integer, IntegerWide, LANES, PolyFast, PolyFine, PolyWide, PowerKernel, Schlick, SphericalGaussian, Table,
};
use phong::reflection::{ambient, blinn_phong, lambert, phong};
use phong::shading::{Scheme, Triangle};
use phong::srgb::{self, Srgb8};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// Where the results go: one line per named group of values.
pub trait Sink {
    /// Records `values` under `name`.
    fn emit(&mut self, name: &str, values: &[f32]);
}

/// micromath's `powf` as a power kernel: `clamp(x, 0, 1)^n` with `0^n = 0` (`n > 0`) and
/// `x^0 = 1`, the result clamped to [0, 1]; the anchor row of the embedded tables, not a
/// kernel of the crate. (micromath computes `exp(n·ln x)` from bit tricks: small and fast,
/// with a large relative error.)
#[derive(Clone, Copy, Debug)]
pub struct Micromath {
    n: f32,
}

impl Micromath {
    /// The kernel for exponent `n` (read as `clamp(n, 0, f32::MAX)`).
    #[must_use]
    pub fn new(n: f32) -> Micromath {
        Micromath { n: if n > 0.0 { n.min(f32::MAX) } else { 0.0 } }
    }
}

impl PowerKernel for Micromath {
    fn exponent(&self) -> f32 {
        self.n
    }
    fn name(&self) -> &'static str {
        "micromath"
    }
    fn pow(&self, x: f32) -> f32 {
        let b = x.clamp(0.0, 1.0);
        if self.n == 0.0 {
            1.0
        } else if b > 0.0 {
            micromath::F32Ext::powf(b, self.n).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
    fn pow_block<const FMA: bool>(&self, xs: &mut [f32; LANES]) {
        for x in xs {
            *x = self.pow(*x);
        }
    }
}

/// 17 bases in [0, 1], dense near 1 where highlights live, plus the clamps.
const BASES: [f32; 17] =
    [0.0, 0.01, 0.1, 0.25, 0.5, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999, 0.9999, 1.0, -0.5, 1.5];
const EXPONENTS: [f32; 6] = [0.5, 1.0, 5.0, 32.0, 128.0, 1000.0];

fn kernel_row<K: PowerKernel>(sink: &mut dyn Sink, k: &K) {
    let mut name = [0u8; 32];
    let mut out = [0.0f32; BASES.len()];
    for (o, &x) in out.iter_mut().zip(&BASES) {
        *o = k.pow(x);
    }
    let label = label(&mut name, k.name(), k.exponent());
    sink.emit(label, &out);
}

/// `"<name> n=<n>"` into `buf` (n printed as an integer or with one decimal: the set's n).
fn label<'a>(buf: &'a mut [u8; 32], name: &str, n: f32) -> &'a str {
    let mut len = 0;
    let mut push = |b: u8, buf: &mut [u8; 32]| {
        if len < buf.len() {
            buf[len] = b;
            len += 1;
        }
    };
    for &b in name.as_bytes().iter().chain(b"/n=") {
        push(b, buf);
    }
    let tenths = (n * 10.0) as u32;
    let mut digits = [0u8; 10];
    let (mut d, mut v) = (0, tenths / 10);
    loop {
        digits[d] = b'0' + (v % 10) as u8;
        d += 1;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    for i in (0..d).rev() {
        push(digits[i], buf);
    }
    if !tenths.is_multiple_of(10) {
        push(b'.', buf);
        push(b'0' + (tenths % 10) as u8, buf);
    }
    core::str::from_utf8(&buf[..len]).unwrap_or("?")
}

fn rgb(c: Rgb) -> [f32; 3] {
    [c.r, c.g, c.b]
}

/// Evaluates the whole vector set into `sink`.
pub fn run(sink: &mut dyn Sink) {
    // Reflection terms: a few normal / light / viewer configurations, including grazing,
    // back-facing and the mirror direction.
    let n = Vec3::new(0.1, 0.2, 0.97).normalize();
    let dirs = [
        (Vec3::new(0.3, 0.4, 0.866).normalize(), Vec3::new(-0.2, 0.1, 0.97).normalize()),
        (Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 1.0)),
        (Vec3::new(1.0, 0.0, 0.01).normalize(), Vec3::new(-1.0, 0.0, 0.02).normalize()),
        (Vec3::new(0.0, -1.0, -0.2).normalize(), Vec3::Z),
        (Vec3::new(-0.5, 0.5, 0.707).normalize(), Vec3::new(0.5, -0.5, 0.707).normalize()),
    ];
    let mut terms = [0.0f32; 5 * 5];
    for (i, &(l, v)) in dirs.iter().enumerate() {
        terms[5 * i] = lambert(n, l);
        terms[5 * i + 1] = phong(n, l, v, 10.0);
        terms[5 * i + 2] = phong(n, l, v, 77.5);
        terms[5 * i + 3] = blinn_phong(n, l, v, 10.0);
        terms[5 * i + 4] = blinn_phong(n, l, v, 300.0);
    }
    sink.emit("terms lambert,phong10,phong77.5,blinn10,blinn300", &terms);
    sink.emit("ambient", &rgb(ambient(Rgb::new(0.2, 0.3, 0.4), Rgb::new(0.5, 0.25, 0.125))));

    // `shade` with a directional, a point (attenuated) and a spot light, Phong and
    // Blinn-Phong materials, infinite and local viewers.
    let plastic = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::new(0.7, 0.2, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(40.0)
        .build()
        .ok();
    let metal = Material::builder()
        .ambient(Rgb::splat(0.05))
        .diffuse(Rgb::new(0.3, 0.3, 0.35))
        .specular(Rgb::new(0.9, 0.8, 0.6))
        .shininess(120.0)
        .build()
        .ok()
        .map(|m| m.with_lobe(Lobe::Phong));
    let point = Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::new(1.0, 0.9, 0.8)).with_attenuation(1.0, 0.1, 0.02).ok();
    let spot = Light::point(Vec3::new(0.0, 0.0, 4.0), Rgb::WHITE).with_spot(Vec3::new(0.1, 0.0, -1.0), 0.5, 8.0).ok();
    let lights = [Some(Light::directional(Vec3::new(1.0, 1.0, 1.0), Rgb::WHITE)), point, spot];
    let samples = [
        (Vec3::ZERO, Vec3::Z),
        (Vec3::new(0.3, -0.2, 0.0), Vec3::new(0.2, 0.1, 0.97).normalize()),
        (Vec3::new(-0.5, 0.5, 0.1), Vec3::new(-0.6, 0.0, 0.8).normalize()),
        (Vec3::new(0.1, 0.1, 0.0), Vec3::new(0.0, 0.0, -1.0)),
    ];
    let names = ["shade directional", "shade point", "shade spot"];
    for (light, name) in lights.iter().zip(names) {
        let Some(light) = light else { continue };
        let one = [*light];
        for (viewer, m) in [(Viewer::Infinite(Vec3::Z), plastic), (Viewer::Local(Vec3::new(0.0, 0.0, 5.0)), metal)] {
            let Some(m) = m else { continue };
            let scene = Lighting::new(Rgb::splat(0.2), &one, viewer);
            let mut out = [0.0f32; 12];
            for (o, &(p, nn)) in out.chunks_exact_mut(3).zip(&samples) {
                o.copy_from_slice(&rgb(scene.shade(&m, p, nn)));
            }
            sink.emit(name, &out);
        }
    }

    // Every power kernel over the bases, for each exponent.
    for &e in &EXPONENTS {
        kernel_row(sink, &Exact::new(e));
        if let Some(k) = Integer::new(e) {
            kernel_row(sink, &k);
        }
        if let Some(k) = IntegerWide::new(e) {
            kernel_row(sink, &k);
        }
        kernel_row(sink, &PolyFast::new(e));
        kernel_row(sink, &PolyFine::new(e));
        kernel_row(sink, &PolyWide::new(e));
        kernel_row(sink, &Table::new(e));
        kernel_row(sink, &Schlick::new(e));
        kernel_row(sink, &SphericalGaussian::new(e));
        kernel_row(sink, &Micromath::new(e));
    }

    // sRGB: every code decoded, a sweep encoded (8-bit and continuous), a batch row.
    let mut decoded = [0.0f32; 256];
    for (k, d) in decoded.iter_mut().enumerate() {
        *d = srgb::decode_u8(k as u8);
    }
    sink.emit("srgb decode_u8 0..=255", &decoded);
    let mut xs = [0.0f32; 65];
    for (i, x) in xs.iter_mut().enumerate() {
        let t = i as f32 / 64.0;
        *x = t * t * t; // dense in the dark end, where the curve is steep
    }
    let mut codes = [0.0f32; 65];
    let mut enc = [0.0f32; 65];
    let mut dec = [0.0f32; 65];
    for i in 0..xs.len() {
        codes[i] = f32::from(srgb::encode_u8(xs[i]));
        enc[i] = srgb::encode(xs[i]);
        dec[i] = srgb::decode(xs[i]);
    }
    sink.emit("srgb encode_u8", &codes);
    sink.emit("srgb encode", &enc);
    sink.emit("srgb decode", &dec);
    let mut px = [0u8; 3 * 65];
    let rev: [f32; 65] = core::array::from_fn(|i| xs[64 - i]);
    let mid: [f32; 65] = core::array::from_fn(|i| xs[(i + 32) % 65]);
    let batch_ok = srgb::encode_rgb8(&xs, &rev, &mid, &mut px).is_ok();
    let mut batch = [0.0f32; 3 * 65];
    for (b, &p) in batch.iter_mut().zip(&px) {
        *b = f32::from(p);
    }
    sink.emit("srgb encode_rgb8", if batch_ok { &batch } else { &[] });
    let s = Srgb8::from_linear(Rgb::new(0.5, 0.214_041_2, 0.001));
    sink.emit("srgb Srgb8 from_linear", &[f32::from(s.r), f32::from(s.g), f32::from(s.b)]);

    // A triangle through each shading scheme, at the corners, the centroid and an edge.
    let tri = Triangle::new(
        [Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, -0.8, 0.2), Vec3::new(0.0, 1.0, -0.1)],
        [
            Vec3::new(-0.3, -0.2, 0.93).normalize(),
            Vec3::new(0.4, -0.1, 0.91).normalize(),
            Vec3::new(0.0, 0.5, 0.87).normalize(),
        ],
    );
    let bary = [Vec3::X, Vec3::Y, Vec3::Z, Vec3::splat(1.0 / 3.0), Vec3::new(0.5, 0.5, 0.0), Vec3::new(0.2, 0.3, 0.5)];
    if let (Some(point), Some(m)) = (point, plastic) {
        let two = [Light::directional(Vec3::new(0.2, 0.5, 1.0), Rgb::new(0.8, 0.8, 1.0)), point];
        let scene = Lighting::new(Rgb::splat(0.1), &two, Viewer::Local(Vec3::new(0.0, 0.0, 3.0)));
        for (scheme, name) in
            [(Scheme::Flat, "triangle flat"), (Scheme::Gouraud, "triangle gouraud"), (Scheme::Phong, "triangle phong")]
        {
            let prepared = scheme.prepare(&scene, &m, &tri);
            let mut out = [0.0f32; 18];
            for (o, &b) in out.chunks_exact_mut(3).zip(&bary) {
                o.copy_from_slice(&rgb(prepared.at(b)));
            }
            sink.emit(name, &out);
        }
    }
}
