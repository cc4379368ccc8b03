//! Fuzz target over the whole public f32 API of `phong`, from raw bytes.
//!
//! The first byte picks an area; the rest is read as raw `f32` bit patterns, lengths and
//! flags. Every call must not panic, and each area asserts what the docs promise (the same
//! oracles as `tests/bad_input.rs`), so a broken promise is a crash too:
//! - terms in [0, 1] for non-NaN input, NaN for NaN in N or L;
//! - validated constructors accept exactly the documented values and name the bad field;
//! - a finite scene (colours ≥ 0) with a unit normal never shades to NaN;
//! - kernels stay in [0, 1]; the chooser answers Phong shading for a NaN tolerance;
//! - batch: length mismatch is an error that writes nothing, the result of a slice
//!   equals the results of its pieces, bit for bit, however it is split, and every output
//!   channel has the scalar `shade_with`'s class (NaN, ±∞, finite).
#![no_main]

use arbitrary::{Result, Unstructured};
use glam::Vec3;
use libfuzzer_sys::fuzz_target;
use phong::batch::{self, BatchError, Samples, Soa3, SoaRgbMut};
use phong::power::{Kernel, PowerKernel, Precision};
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

fn terms(u: &mut Unstructured<'_>) -> Result<()> {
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

fn colour_edges(u: &mut Unstructured<'_>) -> Result<()> {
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

fn constructors(u: &mut Unstructured<'_>) -> Result<()> {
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

fn scene_shade(u: &mut Unstructured<'_>) -> Result<()> {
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

fn schemes(u: &mut Unstructured<'_>) -> Result<()> {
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

fn kernels(u: &mut Unstructured<'_>) -> Result<()> {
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

fn batches(u: &mut Unstructured<'_>) -> Result<()> {
    let len = u.int_in_range(0..=40)?;
    let mismatch = u.int_in_range(0..=3)?;
    let mut vals = Vec::with_capacity(6 * len + 3);
    for _ in 0..6 * len + 3 {
        vals.push(f(u)?);
    }
    let count = u.int_in_range(0..=3)?;
    let mut lights = Vec::with_capacity(count);
    for _ in 0..count {
        lights.push(light(u)?);
    }
    let (ia, view, m) = (rgb(u)?, viewer(u)?, material(u)?);
    let scene = Lighting::new(ia, &lights, view);
    let k = Precision::ALL[u.int_in_range(0..=3)?].kernel(m.shininess());
    let split = u.int_in_range(0..=len)?;
    let (nx, rest) = vals.split_at(len + usize::from(mismatch == 1));
    let (ny, rest) = rest.split_at(len);
    let (nz, rest) = rest.split_at(len);
    let (px, rest) = rest.split_at(len);
    let (py, rest) = rest.split_at(len);
    let pz = &rest[..len];
    let normals = Soa3 { x: nx, y: ny, z: nz };
    let positions = (mismatch != 2).then_some(Soa3 { x: px, y: py, z: pz });
    let out_len = len + usize::from(mismatch == 3);
    let (mut r, mut g, mut b) = (vec![-1.0; out_len], vec![-1.0; out_len], vec![-1.0; out_len]);
    let samples = Samples { positions, ..Samples::new(normals) };
    let res = batch::shade_kernel(&scene, &m, &k, samples, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    match res {
        Err(BatchError::LengthMismatch { .. }) => {
            assert!(mismatch == 1 || mismatch == 3);
            assert!(r.iter().chain(&g).chain(&b).all(|x| *x == -1.0), "written despite an error");
        }
        Err(BatchError::PositionsRequired) => assert!(positions.is_none()),
        Err(e @ BatchError::ExponentMismatch { .. }) => panic!("the kernel was built for the material: {e}"),
        Ok(()) => {
            assert!(mismatch == 0 || mismatch == 2);
            // The same samples in two pieces: the same bits.
            let piece = |lo: usize, hi: usize| {
                let n = Soa3 { x: &nx[lo..hi], y: &ny[lo..hi], z: &nz[lo..hi] };
                let p = positions.map(|p| Soa3 { x: &p.x[lo..hi], y: &p.y[lo..hi], z: &p.z[lo..hi] });
                let (mut r, mut g, mut b) = (vec![0.0; hi - lo], vec![0.0; hi - lo], vec![0.0; hi - lo]);
                batch::shade_kernel(
                    &scene,
                    &m,
                    &k,
                    Samples { positions: p, ..Samples::new(n) },
                    SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
                )
                .unwrap();
                (r, g, b)
            };
            // Sample by sample, the scalar reference's class (NaN, ±∞, finite) on every
            // channel: `shade_with` at the unit normal (f64-normalised, zero stays zero).
            for i in 0..len {
                let n = glam::Vec3::new(nx[i], ny[i], nz[i]).as_dvec3();
                let len_n = n.length();
                let unit = if len_n == 0.0 { Vec3::ZERO } else { (n / len_n).as_vec3() };
                let p = positions.map_or(Vec3::ZERO, |p| Vec3::new(p.x[i], p.y[i], p.z[i]));
                let want = scene.shade_with(&k, &m, p, unit);
                let class = |x: f32| (x.is_nan(), x.is_infinite() && x > 0.0, x.is_infinite() && x < 0.0);
                for (w, o) in [(want.r, r[i]), (want.g, g[i]), (want.b, b[i])] {
                    assert_eq!(class(w), class(o), "sample {i}: batch {o}, scalar {w}");
                }
            }
            let (a, c) = (piece(0, split), piece(split, len));
            let join = |x: &[f32], y: &[f32]| [x, y].concat().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            let bits = |x: &[f32]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&r), join(&a.0, &c.0), "split at {split} of {len}");
            assert_eq!(bits(&g), join(&a.1, &c.1));
            assert_eq!(bits(&b), join(&a.2, &c.2));
        }
    }
    Ok(())
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(area) = u.arbitrary::<u8>() else { return };
    let _ = match area % 7 {
        0 => terms(&mut u),
        1 => colour_edges(&mut u),
        2 => constructors(&mut u),
        3 => scene_shade(&mut u),
        4 => schemes(&mut u),
        5 => kernels(&mut u),
        _ => batches(&mut u),
    };
});
