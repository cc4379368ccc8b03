//! The fuzzed areas of the public API, shared by the `api` and `batch` targets (see
//! `api.rs` for what each asserts).

use arbitrary::{Result, Unstructured};
use glam::Vec3;
use phong::batch::{self, BatchError, Loop, Samples, Soa3, SoaRgb, SoaRgbMut};
use phong::power::{Exact, Kernel, PowerKernel, Precision};
use phong::reflection::{ambient, blinn_phong, lambert, phong};
use phong::shading::{Flat, Gouraud, PhongShading, Scheme, Triangle};
use phong::srgb::{self, Srgb8};
use phong::{Light, Lighting, Lobe, Material, Rgb, Source, Viewer};

fn f(u: &mut Unstructured<'_>) -> Result<f32> {
    Ok(f32::from_bits(u.arbitrary::<u32>()?))
}

fn v3(u: &mut Unstructured<'_>) -> Result<Vec3> {
    Ok(Vec3::new(f(u)?, f(u)?, f(u)?))
}

fn rgb(u: &mut Unstructured<'_>) -> Result<Rgb> {
    Ok(Rgb::new(f(u)?, f(u)?, f(u)?))
}

/// A unit vector from raw bits (or +z if they give none).
fn unit(u: &mut Unstructured<'_>) -> Result<Vec3> {
    let v = v3(u)?;
    Ok(if v.is_finite() { v.try_normalize().unwrap_or(Vec3::Z) } else { Vec3::Z })
}

fn in_unit(x: f32) -> bool {
    (0.0..=1.0).contains(&x)
}

fn valid(c: Rgb) -> bool {
    c.is_finite() && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0
}

fn light(u: &mut Unstructured<'_>) -> Result<Light> {
    let (p, c) = (v3(u)?, rgb(u)?);
    let l = if u.arbitrary::<bool>()? { Light::point(p, c) } else { Light::directional(p, c) };
    let l = l.with_attenuation(f(u)?, f(u)?, f(u)?).unwrap_or(l);
    Ok(l.with_spot(v3(u)?, f(u)?, f(u)?).unwrap_or(l))
}

/// A material through `Material::builder` from raw bits, or a valid fallback when refused.
fn material(u: &mut Unstructured<'_>) -> Result<Material> {
    let (ka, kd, ks, n) = (rgb(u)?, rgb(u)?, rgb(u)?, f(u)?);
    let lobe = if u.arbitrary::<bool>()? { Lobe::Phong } else { Lobe::BlinnPhong };
    let m = Material::builder()
        .ambient(ka)
        .diffuse(kd)
        .specular(ks)
        .shininess(n)
        .build()
        .unwrap_or(Material::OPENGL_DEFAULT);
    Ok(m.with_emission(rgb(u)?).unwrap_or(m).with_lobe(lobe))
}

fn viewer(u: &mut Unstructured<'_>) -> Result<Viewer> {
    let v = v3(u)?;
    Ok(if u.arbitrary::<bool>()? { Viewer::Local(v) } else { Viewer::Infinite(v) })
}

fn finite_scene(ia: Rgb, lights: &[Light], view: Viewer) -> bool {
    let (Viewer::Infinite(v) | Viewer::Local(v)) = view;
    valid(ia)
        && v.is_finite()
        && lights.iter().all(|l| {
            let p = match l.source() {
                Source::Directional { to_light } => to_light,
                Source::Point { position } => position,
            };
            p.is_finite() && valid(l.color()) && l.spot().is_none_or(|s| s.direction().is_finite())
        })
}

pub fn terms(u: &mut Unstructured<'_>) -> Result<()> {
    let (n, l, v, s) = (v3(u)?, v3(u)?, v3(u)?, f(u)?);
    let nl_nan = n.is_nan() || l.is_nan();
    let lit = n.dot(l) > 0.0 || n.dot(l).is_nan();
    let d = lambert(n, l);
    assert!(if nl_nan { d.is_nan() } else { in_unit(d) }, "lambert({n}, {l}) = {d}");
    for t in [phong(n, l, v, s), blinn_phong(n, l, v, s)] {
        if nl_nan || (lit && (v.is_nan() || s.is_nan())) {
            assert!(t.is_nan(), "{n} {l} {v} {s}: {t}");
        } else if v.is_nan() || s.is_nan() {
            assert_eq!(t, 0.0, "{n} {l} {v} {s}");
        } else {
            assert!(in_unit(t), "{n} {l} {v} {s}: {t}");
        }
    }
    let (ia, ka) = (rgb(u)?, rgb(u)?);
    let _ = (ambient(ia, ka), ia.saturate(), ia.max_channel(), ia.abs(), ia * ka + ia - ka);
    Ok(())
}

pub fn colour_edges(u: &mut Unstructured<'_>) -> Result<()> {
    let x = f(u)?;
    for y in [srgb::encode(x), srgb::decode(x)] {
        assert!(if x.is_nan() { y.is_nan() } else { in_unit(y) }, "{x} -> {y}");
    }
    let code = srgb::encode_u8(x);
    assert!(in_unit(srgb::decode_u8(code)));
    let p = Srgb8::from_linear(rgb(u)?);
    assert!(p.to_linear().is_finite());
    Ok(())
}

pub fn constructors(u: &mut Unstructured<'_>) -> Result<()> {
    let (ka, kd, ks, n) = (rgb(u)?, rgb(u)?, rgb(u)?, f(u)?);
    let ok = |x: f32| x.is_finite() && x >= 0.0;
    let all = [ka.r, ka.g, ka.b, kd.r, kd.g, kd.b, ks.r, ks.g, ks.b, n];
    match Material::builder().ambient(ka).diffuse(kd).specular(ks).shininess(n).build() {
        Ok(_) => assert!(all.iter().all(|x| ok(*x))),
        Err(e) => {
            let bad = all.iter().position(|x| !ok(*x)).expect("refused a valid material");
            let names = ["ambient.r", "ambient.g", "ambient.b", "diffuse.r", "diffuse.g", "diffuse.b"];
            let names = [&names[..], &["specular.r", "specular.g", "specular.b", "shininess"]].concat();
            assert_eq!(e.field(), names[bad]);
            assert!(e.value().to_bits() == all[bad].to_bits() || (e.value().is_nan() && all[bad].is_nan()));
            assert!(e.to_string().contains(e.field()));
        }
    }
    let l = light(u)?;
    let p = v3(u)?;
    let i = l.incident(p);
    let _ = (l.source(), l.color(), l.attenuation(), l.spot(), l.with_color(rgb(u)?));
    if let Some(s) = l.spot() {
        let fa = s.factor(v3(u)?);
        assert!(fa.is_nan() || in_unit(fa), "spot factor {fa}");
        let _ = (s.direction(), s.cutoff(), s.exponent());
    }
    let at = match l.source() {
        Source::Directional { to_light } => to_light,
        Source::Point { position } => position,
    };
    let spot_ok = l.spot().is_none_or(|s| s.direction().is_finite());
    if p.is_finite() && at.is_finite() && spot_ok {
        assert!(!i.to_light.is_nan() && !i.distance.is_nan() && !i.factor.is_nan(), "{l:?} at {p}: {i:?}");
    }
    let _ = l.attenuation().factor(f(u)?);
    let _ = viewer(u)?.to_viewer(v3(u)?);
    Ok(())
}

pub fn scene_shade(u: &mut Unstructured<'_>) -> Result<()> {
    let count = u.int_in_range(0..=4)?;
    let mut lights = Vec::with_capacity(count);
    for _ in 0..count {
        lights.push(light(u)?);
    }
    let (ia, view, m, p, n, un) = (rgb(u)?, viewer(u)?, material(u)?, v3(u)?, v3(u)?, unit(u)?);
    let scene = Lighting::new(ia, &lights, view);
    let a = scene.shade(&m, p, n);
    let b = scene.shade_parts(&m, p, n).total();
    assert!(a == b || (a.is_nan() && b.is_nan()), "{a:?} vs {b:?}");
    let finite = finite_scene(ia, &lights, view) && p.is_finite();
    let c = scene.shade(&m, p, un);
    assert!(!finite || !c.is_nan(), "NaN from a finite scene: {lights:?} {view:?} {m:?} p={p} n={un}");
    for k in Kernel::every(f(u)?).chain(Precision::ALL.map(|q| q.kernel(m.shininess()))) {
        let c = scene.shade_with(&k, &m, p, un);
        assert!(!finite || !c.is_nan(), "{}: NaN from a finite scene", k.name());
    }
    Ok(())
}

pub fn schemes(u: &mut Unstructured<'_>) -> Result<()> {
    let count = u.int_in_range(0..=2)?;
    let mut lights = Vec::with_capacity(count);
    for _ in 0..count {
        lights.push(light(u)?);
    }
    let (ia, view, m) = (rgb(u)?, viewer(u)?, material(u)?);
    let scene = Lighting::new(ia, &lights, view);
    let t = Triangle::new([v3(u)?, v3(u)?, v3(u)?], [v3(u)?, v3(u)?, v3(u)?]);
    let w = v3(u)?;
    let _ = (t.centroid(), t.face_normal(), t.position_at(w), t.normal_at(w));
    let _ = Flat::new(&scene, &m, &t).at(w);
    let _ = Flat::provoking(&scene, &m, &t, u.arbitrary::<usize>()?).color();
    let _ = Gouraud::new(&scene, &m, &t).at(w);
    let _ = PhongShading::new(&scene, &m, &t).at(w);
    for s in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
        let _ = s.prepare(&scene, &m, &t).at(w);
    }
    let tol = f(u)?;
    let chosen = Scheme::cheapest(&scene, &m, &t, tol);
    if tol.is_nan() || tol < 0.0 {
        assert_eq!(
            chosen,
            Scheme::Phong,
            "tolerance {tol}: {:?} {lights:?} {ia:?} {view:?} {m:?} {t:?}",
            Scheme::error_bounds(&scene, &m, &t)
        );
    }
    let _ = Scheme::error_bounds(&scene, &m, &t);
    Ok(())
}

pub fn kernels(u: &mut Unstructured<'_>) -> Result<()> {
    let n = f(u)?;
    let x = f(u)?;
    for k in Kernel::every(n) {
        let y = k.pow(x);
        assert!(x.is_nan() || in_unit(y), "{}({n}).pow({x}) = {y}", k.name());
        let _ = (k.exponent(), k.error_bound(), k.cost());
    }
    for q in Precision::ALL {
        let _ = (q.kernel(n).pow(x), q.input_limit(), q.tolerance());
    }
    Ok(())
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
fn unit_f64(n: Vec3) -> Vec3 {
    let d = n.as_dvec3();
    let len = d.length();
    if len == 0.0 { Vec3::ZERO } else { (d / len).as_vec3() }
}

/// `β(n)`: the lobe base's difference (≤ 2⁻²⁰ absolute) through `x^n`, as `src/batch/mod.rs`.
fn base_term(n: f32) -> f32 {
    if n >= 1.0 { (n + 1.0) * 2f32.powi(-20) } else { 2f32.powf(-20.0 * n) + 2f32.powi(-20) }
}

/// Planar columns of one batch call, cut from raw bits.
struct Columns {
    n: [Vec<f32>; 3],
    p: [Vec<f32>; 3],
    diffuse: Option<[Vec<f32>; 3]>,
    specular: Option<[Vec<f32>; 3]>,
}

impl Columns {
    fn samples(&self, lo: usize, hi: usize, positions: bool) -> Samples<'_> {
        fn soa(v: &[Vec<f32>; 3], lo: usize, hi: usize) -> Soa3<'_> {
            Soa3 { x: &v[0][lo..hi], y: &v[1][lo..hi], z: &v[2][lo..hi] }
        }
        fn rgb(v: &[Vec<f32>; 3], lo: usize, hi: usize) -> SoaRgb<'_> {
            SoaRgb { r: &v[0][lo..hi], g: &v[1][lo..hi], b: &v[2][lo..hi] }
        }
        Samples {
            normals: soa(&self.n, lo, hi),
            positions: positions.then(|| soa(&self.p, lo, hi)),
            diffuse: self.diffuse.as_ref().map(|v| rgb(v, lo, hi)),
            specular: self.specular.as_ref().map(|v| rgb(v, lo, hi)),
        }
    }
}

/// The batch entry points against the scalar reference, sample by sample, on arbitrary bits
/// in every input (as `tests/batch_contract.rs`): length errors write nothing; every loop
/// (`shade_on` with `Loop::{Auto, Avx2, Portable}`), `shade`, `shade_kernel` and `shade_at`
/// give each channel the class (NaN, +∞, −∞, finite) of `shade_parts_with(kernel, material,
/// p, n/‖n‖)` (albedo multiplying its diffuse and specular parts) and a finite value within
/// the bound stated in `src/batch/mod.rs`; `shade_at` is `shade_kernel` with the kernel it
/// returns, bit for bit; and a slice shades to the bits of its two pieces.
pub fn batches(u: &mut Unstructured<'_>) -> Result<()> {
    let len = u.int_in_range(0..=40)?;
    let mismatch = u.int_in_range(0..=3)?;
    let col = |u: &mut Unstructured<'_>| -> Result<Vec<f32>> { (0..len).map(|_| f(u)).collect() };
    let mut cols =
        Columns { n: [col(u)?, col(u)?, col(u)?], p: [col(u)?, col(u)?, col(u)?], diffuse: None, specular: None };
    if u.arbitrary::<bool>()? {
        cols.diffuse = Some([col(u)?, col(u)?, col(u)?]);
    }
    if u.arbitrary::<bool>()? {
        cols.specular = Some([col(u)?, col(u)?, col(u)?]);
    }
    let count = u.int_in_range(0..=3)?;
    let mut lights = Vec::with_capacity(count);
    for _ in 0..count {
        let l = light(u)?;
        lights.push(if u.arbitrary::<bool>()? {
            l.with_ambient(rgb(u)?).with_diffuse(rgb(u)?).with_specular(rgb(u)?)
        } else {
            l
        });
    }
    let (ia, view, m) = (rgb(u)?, viewer(u)?, material(u)?);
    let back = material(u)?;
    let back = back.to_builder().shininess(m.shininess()).build().unwrap_or(m);
    let mut scene = Lighting::new(ia, &lights, view);
    match u.int_in_range(0..=2)? {
        0 => scene = scene.with_two_sided(true),
        1 => scene = scene.with_back_material(&back),
        _ => {}
    }
    let precision = Precision::ALL[u.int_in_range(0..=3)?];
    let k =
        if u.arbitrary::<bool>()? { Kernel::Exact(Exact::new(m.shininess())) } else { precision.kernel(m.shininess()) };
    let split = u.int_in_range(0..=len)?;
    let positions = mismatch != 2;

    // Length mismatches: an error naming a slice, nothing written.
    if mismatch == 1 || mismatch == 3 {
        let mut longer = cols.n[0].clone();
        longer.push(0.0);
        let mut samples = cols.samples(0, len, positions);
        let out_len = len + usize::from(mismatch == 3);
        if mismatch == 1 {
            samples.normals.x = &longer;
        }
        let (mut r, mut g, mut b) = (vec![-1.0; out_len], vec![-1.0; out_len], vec![-1.0; out_len]);
        let res = batch::shade_kernel(&scene, &m, &k, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
        assert!(matches!(res, Err(BatchError::LengthMismatch { .. })), "{res:?}");
        assert!(r.iter().chain(&g).chain(&b).all(|x| *x == -1.0), "written despite an error");
        return Ok(());
    }

    type Out = (Vec<f32>, Vec<f32>, Vec<f32>);
    let call = |name: &'static str, lo: usize, hi: usize| -> (&'static str, std::result::Result<Out, BatchError>) {
        let (mut r, mut g, mut b) = (vec![0.0; hi - lo], vec![0.0; hi - lo], vec![0.0; hi - lo]);
        let s = cols.samples(lo, hi, positions);
        let o = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
        let res = match name {
            "shade_kernel" => batch::shade_kernel(&scene, &m, &k, s, o),
            "shade" => batch::shade(&scene, &m, &k, s, o),
            "shade_at" => batch::shade_at(&scene, &m, precision, s, o).map(|_| ()),
            "Auto" => batch::shade_on(Loop::Auto, &scene, &m, &k, s, o).map(|_| ()),
            "Avx2" => batch::shade_on(Loop::Avx2, &scene, &m, &k, s, o).map(|_| ()),
            _ => batch::shade_on(Loop::Portable, &scene, &m, &k, s, o).map(|_| ()),
        };
        (name, res.map(|()| (r, g, b)))
    };
    let runs = ["shade_kernel", "shade", "shade_at", "Auto", "Avx2", "Portable"].map(|name| call(name, 0, len));
    for (name, res) in &runs {
        match res {
            Err(BatchError::PositionsRequired) => assert!(!positions, "{name}: positions were given"),
            Err(e) => panic!("{name}: {e}"),
            Ok(_) => {}
        }
    }
    let Ok(whole) = &runs[0].1 else { return Ok(()) };

    // Sample by sample against the scalar reference: class, then the stated bound.
    let kerr = k.error_bound().map_or(0.0, |e| e.relative);
    let e_spot = lights.iter().filter_map(|l| l.spot()).map(|s| s.exponent()).fold(0.0, f32::max);
    let rel = 2.0 * kerr + base_term(m.shininess()) + e_spot * 2f32.powi(-20) + 2f32.powi(-16);
    let at =
        |v: &Option<[Vec<f32>; 3]>, i: usize| v.as_ref().map_or(Rgb::WHITE, |v| Rgb::new(v[0][i], v[1][i], v[2][i]));
    for i in 0..len {
        let n = Vec3::new(cols.n[0][i], cols.n[1][i], cols.n[2][i]);
        let p = if positions { Vec3::new(cols.p[0][i], cols.p[1][i], cols.p[2][i]) } else { Vec3::ZERO };
        let parts = scene.shade_parts_with(&k, &m, p, unit_f64(n));
        let (a_d, a_s) = (at(&cols.diffuse, i), at(&cols.specular, i));
        let want = if cols.diffuse.is_none() && cols.specular.is_none() {
            parts.total()
        } else {
            parts.ambient + mul_limit(parts.diffuse, a_d) + mul_limit(parts.specular, a_s)
        };
        let mut energy = parts.ambient.abs();
        for l in &lights {
            let fa = l.incident(p).factor.abs();
            for mm in [&m, &back] {
                let e = (l.ambient() * mm.ambient()).abs()
                    + (l.diffuse() * mm.diffuse() * a_d).abs()
                    + (l.specular() * mm.specular() * a_s).abs();
                energy += e * fa;
            }
        }
        for (name, res) in &runs {
            let Ok((r, g, b)) = res else { continue };
            for (w, o, e) in [(want.r, r[i], energy.r), (want.g, g[i], energy.g), (want.b, b[i], energy.b)] {
                // As tests/batch_contract.rs: a violation is a difference above the bound (a NaN
                // energy, from a NaN light colour, bounds nothing).
                let over = class(w) == 0 && (w - o).abs() > e * rel + 1e-35;
                let ok = class(w) == class(o) && !over;
                assert!(
                    ok,
                    "{name}, sample {i}: batch {o}, scalar {w} (bound {rel:e} of {e}); normal {n:?} bits {:?}, position {p:?}, \
                     albedo {a_d:?} / {a_s:?}, lights {lights:?}, viewer {view:?}, two-sided {} (back {}), material {m:?}, kernel {}",
                    n.to_array().map(f32::to_bits),
                    scene.two_sided(),
                    scene.back_material().is_some(),
                    k.name(),
                );
            }
        }
    }

    // `shade_at` is `shade_kernel` with the kernel it chose: the same bits.
    let bits = |x: &[f32]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    if precision.kernel(m.shininess()) == k
        && let Ok(at) = &runs[2].1
    {
        assert_eq!((bits(&at.0), bits(&at.1), bits(&at.2)), (bits(&whole.0), bits(&whole.1), bits(&whole.2)));
    }
    // The same samples in two pieces: the same bits.
    let (Ok(a), Ok(c)) = (call("shade_kernel", 0, split).1, call("shade_kernel", split, len).1) else {
        panic!("a piece failed where the whole succeeded")
    };
    let join = |x: &[f32], y: &[f32]| [x, y].concat().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&whole.0), join(&a.0, &c.0), "split at {split} of {len}");
    assert_eq!(bits(&whole.1), join(&a.1, &c.1));
    assert_eq!(bits(&whole.2), join(&a.2, &c.2));
    Ok(())
}
