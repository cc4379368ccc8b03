//! phong's entry points cannot panic: a link-time proof.
//!
//! Each function below wraps one public function of `phong` and carries `#[no_panic]`
//! (dtolnay's `no-panic` crate). The attribute puts a guard on the wrapper whose
//! destructor — run only while unwinding out of it — calls an undefined symbol. If the
//! optimiser can prove that no call inside the wrapper can unwind, the guard and the
//! symbol disappear; otherwise the link fails and names the wrapper. Built in release with
//! fat LTO (see Cargo.toml), so the proof covers phong's code *and* everything it calls:
//! glam, the std or libm maths, slice iteration over the lights, the CPU dispatch of the
//! sRGB batch encoders, `PhongShading::interpolate`, `PhongTriangle::interpolate_many`, the
//! batch shading and the span entry points. A wrapper not
//! yet proved would be guarded only with `--features pending` (none today; see
//! `find-panics.py`).
//!
//! What it proves: for every input (all f32 bit patterns, any slice of lights), these
//! functions return; no `panic!`, bounds check, `unwrap` or arithmetic overflow check can
//! fire. What it does not prove: the values (that is the property tests' job), debug
//! builds (overflow checks there are on, but the functions use no integer arithmetic that
//! could overflow), nor functions left out below (see the list in docs/stability.md).
//!
//! `main` calls every wrapper on inputs the optimiser cannot see (`black_box`), so none of
//! them is optimised away before the link.

use glam::Vec3;
use no_panic::no_panic;
use phong::batch::{self, BatchError, Loop, PreparedScene, Samples, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use phong::power::{Exact, Integer, Kernel, PolyFast, PolyFine, PolyWide, PowerKernel, Precision};
use phong::reflection;
use phong::shading::{Flat, Gouraud, PhongShading, PhongTriangle, Prepared, Scheme, Span, Triangle};
use phong::srgb::{self, Srgb8};
use phong::{Attenuation, Light, LightError, Lighting, Material, MaterialError, Rgb, ShadeParts, Spot, Viewer};
use std::hint::black_box;

// --- The reflection terms (f32 and the f64 twin) ---------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn ambient(ia: Rgb, ka: Rgb) -> Rgb {
    reflection::ambient(ia, ka)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn lambert(n: Vec3, l: Vec3) -> f32 {
    reflection::lambert(n, l)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn phong_lobe(n: Vec3, l: Vec3, v: Vec3, s: f32) -> f32 {
    reflection::phong(n, l, v, s)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn blinn_phong_lobe(n: Vec3, l: Vec3, v: Vec3, s: f32) -> f32 {
    reflection::blinn_phong(n, l, v, s)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn blinn_phong_f64(n: glam::DVec3, l: glam::DVec3, v: glam::DVec3, s: f64) -> f64 {
    phong::f64::reflection::blinn_phong(n, l, v, s) + phong::f64::reflection::phong(n, l, v, s)
}

// --- Lights, materials, viewer -----------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn directional(d: Vec3, c: Rgb) -> Light {
    Light::directional(d, c)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn point(p: Vec3, c: Rgb) -> Light {
    Light::point(p, c)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn with_attenuation(l: Light, kc: f32, kl: f32, kq: f32) -> Result<Light, LightError> {
    l.with_attenuation(kc, kl, kq)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn with_spot(l: Light, d: Vec3, cutoff: f32, e: f32) -> Result<Light, LightError> {
    l.with_spot(d, cutoff, e)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn incident(l: &Light, p: Vec3) -> (Vec3, f32, f32) {
    let i = l.incident(p);
    (i.to_light, i.distance, i.factor)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn spot_factor(s: &Spot, from: Vec3) -> f32 {
    s.factor(from)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn attenuation_factor(a: &Attenuation, d: f32) -> f32 {
    a.factor(d)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn material(ka: Rgb, kd: Rgb, ks: Rgb, n: f32, ke: Rgb) -> Result<Material, MaterialError> {
    Material::builder().ambient(ka).diffuse(kd).specular(ks).shininess(n).build()?.with_emission(ke)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn to_viewer(v: Viewer, p: Vec3) -> Vec3 {
    v.to_viewer(p)
}

// --- The sum over lights -------------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn shade(ia: Rgb, lights: &[Light], v: Viewer, m: &Material, p: Vec3, n: Vec3) -> Rgb {
    Lighting::new(ia, lights, v).shade(m, p, n)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn shade_parts(ia: Rgb, lights: &[Light], v: Viewer, m: &Material, p: Vec3, n: Vec3) -> ShadeParts {
    Lighting::new(ia, lights, v).shade_parts(m, p, n)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn shade_f64(lights: &[phong::f64::Light], m: &phong::f64::Material, n: glam::DVec3) -> phong::f64::Rgb {
    let s = phong::f64::Lighting::new(phong::f64::Rgb::splat(0.1), lights, phong::f64::Viewer::OPENGL_DEFAULT);
    s.shade(m, glam::DVec3::ZERO, n)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn shade_with_kernel(k: &Kernel, lights: &[Light], m: &Material, p: Vec3, n: Vec3) -> Rgb {
    Lighting::new(Rgb::splat(0.1), lights, Viewer::OPENGL_DEFAULT).shade_with(k, m, p, n)
}

// --- Colour edges --------------------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn srgb_all(x: f32, code: u8, c: Rgb) -> (f32, f32, u8, f32, Srgb8, Rgb) {
    let p = Srgb8::from_linear(c);
    (srgb::encode(x), srgb::decode(x), srgb::encode_u8(x), srgb::decode_u8(code), p, p.to_linear())
}

// --- Power kernels -------------------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn kernels(n: f32, x: f32) -> f32 {
    let mut s = Exact::new(n).pow(x) + PolyWide::new(n).pow(x) + PolyFine::new(n).pow(x) + PolyFast::new(n).pow(x);
    if let Some(k) = Integer::new(n) {
        s += k.pow(x);
    }
    s
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn chosen_kernel(p: Precision, n: f32, x: f32) -> f32 {
    p.kernel(n).pow(x)
}

// --- Shading schemes -----------------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn schemes(lights: &[Light], m: &Material, t: &Triangle, w: Vec3, vertex: usize) -> Rgb {
    let s = Lighting::new(Rgb::splat(0.1), lights, Viewer::OPENGL_DEFAULT);
    Flat::new(&s, m, t).at(w)
        + Flat::provoking(&s, m, t, vertex).at(w)
        + Gouraud::new(&s, m, t).at(w)
        + PhongShading::new(&s, m, t).at(w)
        + t.normal_at(w).into()
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn cheapest(lights: &[Light], m: &Material, t: &Triangle, tol: f32) -> Scheme {
    let s = Lighting::new(Rgb::splat(0.1), lights, Viewer::OPENGL_DEFAULT);
    Scheme::cheapest(&s, m, t, tol)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn prepared(scheme: Scheme, lights: &[Light], m: &Material, t: &Triangle, w: Vec3) -> Rgb {
    let s = Lighting::new(Rgb::splat(0.1), lights, Viewer::OPENGL_DEFAULT);
    scheme.prepare(&s, m, t).at(w)
}

// --- BRDF form (phong::brdf) ---------------------------------------------------------

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn brdf_eval(n: Vec3, l: Vec3, v: Vec3, s: f32) -> f32 {
    use phong::brdf::{self, BlinnPhongNorm};
    brdf::blinn_phong(n, l, v, s, BlinnPhongNorm::Exact)
        + brdf::modified_phong(n, l, v, s)
        + brdf::lambert(n, l, v)
        + brdf::blinn_phong_pdf(n, l, v, s)
        + brdf::modified_phong_pdf(n, l, v, s)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn brdf_sample(b: &phong::brdf::Brdf, n: Vec3, v: Vec3, u: [f32; 2]) -> Option<phong::brdf::BrdfSample> {
    b.sample(n, v, u)
}

// --- The batch entry points (SoA slices of any lengths, any bits) ----------------------
//
// The sRGB batch encoders, `PhongShading::interpolate`, `PhongTriangle::interpolate_many`,
// the batch shading entry points (every loop: AVX-512, AVX2, portable; the prepared scene)
// and the span entry
// points are proved: their slices are cut with `get` to the lengths the loops check, so no
// bounds check can panic. (A wrapper not yet proved is guarded only with `--features
// pending`, a build `.ci/no-panic-check` expects to fail naming exactly it and the control.)

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn batch_shade(
    s: &Lighting<'_>,
    m: &Material,
    k: &PolyFast,
    n: Soa3<'_>,
    p: Option<Soa3<'_>>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    batch::shade(s, m, k, Samples { positions: p, ..Samples::new(n) }, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn batch_shade_on(
    which: Loop,
    s: &Lighting<'_>,
    m: &Material,
    k: &Exact,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<bool, BatchError> {
    batch::shade_on(which, s, m, k, samples, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn batch_shade_at(
    s: &Lighting<'_>,
    m: &Material,
    q: Precision,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<Kernel, BatchError> {
    batch::shade_at(s, m, q, samples, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn batch_shade_kernel(
    s: &Lighting<'_>,
    m: &Material,
    k: &Kernel,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    batch::shade_kernel(s, m, k, samples, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn span_shade(p: &Prepared<'_>, k: &PolyFast, span: Span<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
    p.shade_span(k, span, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn span_shade_at(p: &Prepared<'_>, q: Precision, span: Span<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
    p.shade_span_at(q, span, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn prepared_scene_shade(p: &PreparedScene<'_>, samples: Samples<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
    p.shade(samples, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn interpolate(p: &PhongShading<'_>, bary: Soa3<'_>, n: Soa3Mut<'_>, q: Option<Soa3Mut<'_>>) -> Result<(), BatchError> {
    p.interpolate(bary, n, q)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn interpolate_many(
    table: &[PhongTriangle],
    ids: &[u32],
    bary: Soa3<'_>,
    n: Soa3Mut<'_>,
    q: Option<Soa3Mut<'_>>,
) -> Result<(), BatchError> {
    PhongTriangle::interpolate_many(table, ids, bary, n, q)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn srgb_encode_rgb8(r: &[f32], g: &[f32], b: &[f32], out: &mut [u8]) -> Result<(), srgb::LengthMismatch> {
    srgb::encode_rgb8(r, g, b, out)
}

#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn srgb_encode_rgba8(r: &[f32], g: &[f32], b: &[f32], a: u8, out: &mut [u8]) -> Result<(), srgb::LengthMismatch> {
    srgb::encode_rgba8(r, g, b, a, out)
}

/// The control: indexing a slice with an unchecked index can panic, so with
/// `--features must-fail` the link must fail (`.ci/no-panic-check` checks that it does).
#[cfg(feature = "must-fail")]
#[cfg_attr(not(feature = "find-panics"), no_panic)]
#[cfg_attr(feature = "find-panics", inline(never))]
fn can_panic(xs: &[f32], i: usize) -> f32 {
    xs[i]
}

fn main() {
    let v = |x: f32, y: f32, z: f32| black_box(Vec3::new(x, y, z));
    let (n, l, e) = (v(0.0, 0.0, 1.0), v(0.0, 0.6, 0.8), v(0.0, -0.6, 0.8));
    let s = black_box(32.0);
    let c = black_box(Rgb::splat(0.5));
    let mut acc = ambient(c, c).r + lambert(n, l) + phong_lobe(n, l, e, s) + blinn_phong_lobe(n, l, e, s);
    acc += blinn_phong_f64(n.as_dvec3(), l.as_dvec3(), e.as_dvec3(), f64::from(s)) as f32;

    let base = point(v(1.0, 2.0, 3.0), c);
    let lit = with_attenuation(base, 1.0, 0.1, black_box(0.01)).unwrap_or(base);
    let lit = with_spot(lit, v(-1.0, -2.0, -3.0), black_box(0.7), 2.0).unwrap_or(lit);
    let lights = black_box([directional(l, c), lit, base]);
    let (to, d, f) = incident(&lights[1], n);
    acc += to.x + d + f + attenuation_factor(&lights[1].attenuation(), black_box(2.0));
    if let Some(sp) = lights[1].spot() {
        acc += spot_factor(&sp, -to);
    }
    let m = material(c, c, c, s, black_box(Rgb::BLACK)).unwrap_or(Material::OPENGL_DEFAULT);
    let viewer = black_box(Viewer::Local(v(0.0, 0.0, 5.0)));
    acc += to_viewer(viewer, n).z;
    acc += shade(c, &lights, viewer, &m, n, n).g + shade_parts(c, &lights, viewer, &m, n, n).total().b;
    let lights64: Vec<phong::f64::Light> = lights.iter().map(|x| (*x).into()).collect();
    acc += shade_f64(&lights64, &m.into(), n.as_dvec3()).r as f32;
    let k = black_box(Precision::Srgb8.kernel(s));
    acc += shade_with_kernel(&k, &lights, &m, n, n).r;

    let (a, b, code, dd, p8, back) = srgb_all(black_box(0.25), black_box(128), c);
    acc += a + b + f32::from(code) + dd + f32::from(p8.g) + back.r;
    acc += kernels(s, black_box(0.9)) + chosen_kernel(black_box(Precision::F16), s, black_box(0.9));

    let t = black_box(Triangle::new([v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0)], [n, l, e]));
    let w = v(0.2, 0.3, 0.5);
    let sc = schemes(&lights, &m, &t, w, black_box(7));
    let chosen = cheapest(&lights, &m, &t, black_box(1.0 / 255.0));
    acc += sc.r + prepared(chosen, &lights, &m, &t, w).g;

    acc += brdf_eval(n, l, e, s);
    let b = phong::brdf::Brdf::new(c * 0.5, c * 0.5, s, phong::brdf::SpecularLobe::ModifiedPhong);
    if let Ok(b) = b {
        acc += brdf_sample(&b, n, e, black_box([0.3, 0.7])).map_or(0.0, |x| x.pdf);
    }

    // The batch entry points on slices of lengths the optimiser cannot see.
    let len = black_box(37usize);
    let col = |x: f32| black_box(vec![x; len]);
    let (nx, ny, nz) = (col(0.0), col(0.6), col(0.8));
    let (px, py, pz) = (col(0.5), col(-0.5), col(0.1));
    let alb = col(0.9);
    let (mut r, mut g, mut bl) = (col(0.0), col(0.0), col(0.0));
    let normals = Soa3 { x: &nx, y: &ny, z: &nz };
    let positions = Soa3 { x: &px, y: &py, z: &pz };
    let albedo = SoaRgb { r: &alb, g: &alb, b: &alb };
    let scene = Lighting::new(c, &lights, viewer);
    let full = Samples::new(normals).with_positions(positions).with_diffuse(albedo).with_specular(albedo);
    let fast = PolyFast::new(m.shininess());
    acc += f32::from(u8::from(
        batch_shade(&scene, &m, &fast, normals, Some(positions), SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl })
            .is_ok(),
    ));
    let exact = Exact::new(m.shininess());
    let which = black_box(Loop::Portable);
    acc += f32::from(u8::from(
        batch_shade_on(which, &scene, &m, &exact, full, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl }).is_ok(),
    ));
    let used =
        batch_shade_at(&scene, &m, black_box(Precision::Srgb8), full, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl });
    if let Ok(k) = used {
        acc += f32::from(u8::from(
            batch_shade_kernel(&scene, &m, &k, full, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl }).is_ok(),
        ));
    }
    let (w0, w1, w2) = (col(0.2), col(0.3), col(0.5));
    let span = Span::new(Soa3 { x: &w0, y: &w1, z: &w2 }).with_diffuse(albedo);
    for scheme in [Scheme::Flat, Scheme::Gouraud, black_box(Scheme::Phong)] {
        let prep = scheme.prepare(&scene, &m, &t);
        acc +=
            f32::from(u8::from(span_shade(&prep, &fast, span, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl }).is_ok()));
        acc += f32::from(u8::from(
            span_shade_at(&prep, black_box(Precision::F16), span, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl })
                .is_ok(),
        ));
    }
    let ps = black_box(PreparedScene::at(&scene, &m, black_box(Precision::Srgb8)));
    acc += f32::from(u8::from(prepared_scene_shade(&ps, full, SoaRgbMut { r: &mut r, g: &mut g, b: &mut bl }).is_ok()));
    let pt = PhongShading::new(&scene, &m, &t);
    let (mut qx, mut qy, mut qz) = (col(0.0), col(0.0), col(0.0));
    let (mut mx, mut my, mut mz) = (col(0.0), col(0.0), col(0.0));
    let q = black_box(true).then_some(Soa3Mut { x: &mut qx, y: &mut qy, z: &mut qz });
    let bary = Soa3 { x: &w0, y: &w1, z: &w2 };
    acc += f32::from(u8::from(interpolate(&pt, bary, Soa3Mut { x: &mut mx, y: &mut my, z: &mut mz }, q).is_ok()));
    acc += mx[black_box(2)] + qz[black_box(2)];
    // Ids past the table (NaN samples, not a panic) and runs of any length.
    let table = black_box(vec![PhongTriangle::new(&t); 2]);
    let ids: Vec<u32> = (0..w0.len()).map(|i| black_box((i / 3 % 3) as u32)).collect();
    let q = black_box(true).then_some(Soa3Mut { x: &mut qx, y: &mut qy, z: &mut qz });
    let n = Soa3Mut { x: &mut mx, y: &mut my, z: &mut mz };
    acc += f32::from(u8::from(interpolate_many(&table, &ids, bary, n, q).is_ok()));
    acc += my[black_box(1)] + qx[black_box(1)];
    let mut px8 = black_box(vec![0u8; 4 * len]);
    acc += f32::from(u8::from(srgb_encode_rgb8(&r, &g, &bl, &mut px8[..3 * len]).is_ok()));
    acc += f32::from(u8::from(srgb_encode_rgba8(&r, &g, &bl, black_box(255), &mut px8).is_ok()));
    acc += r[black_box(3)] + f32::from(px8[black_box(5)]);

    #[cfg(feature = "must-fail")]
    {
        acc += can_panic(&[1.0, 2.0], black_box(5));
    }
    println!("no-panic check: every wrapper linked and ran (checksum {acc})");
}
