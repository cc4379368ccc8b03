//! Shaded spans (`Prepared::shade_span`) equal `Prepared::at` sample by sample: flat and
//! Gouraud bit for bit, Phong shading within the batch path's stated bound, on random
//! triangles, lights and viewers, on the cancelling-normal fallback, on zero-area faces and
//! on spans longer than one interpolation chunk.

mod common;

use common::tolerance::batch_tolerance;
use glam::Vec3;
use phong::batch::{Soa3, SoaRgb, SoaRgbMut};
use phong::power::{Exact, PowerKernel, Precision};
use phong::shading::{Prepared, SPAN_CHUNK, Scheme, Span, Triangle};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};

/// xorshift64*: deterministic test inputs.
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
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = self.vec();
            if v.length_squared() > 0.01 {
                return v.normalize();
            }
        }
    }
}

fn light(rng: &mut Rng) -> Light {
    let color = Rgb::new(rng.next(), rng.next(), rng.next());
    match (rng.next() * 4.0) as u32 {
        0 | 1 => Light::directional(rng.vec(), color),
        2 => Light::point(rng.vec() * 4.0, color).with_attenuation(1.0, 0.2 * rng.next(), 0.1 * rng.next()).unwrap(),
        _ => Light::point(rng.vec() * 4.0, color).with_spot(rng.vec(), 0.3 + rng.next(), 4.0 * rng.next()).unwrap(),
    }
}

/// `count` barycentric weights: the three corners, edge midpoints, then random points
/// inside (each set normalised to sum 1).
fn weights(rng: &mut Rng, count: usize) -> [Vec<f32>; 3] {
    let fixed = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]];
    let mut w: [Vec<f32>; 3] = Default::default();
    for i in 0..count {
        let v = if i < fixed.len() {
            fixed[i]
        } else {
            let (a, b, c) = (rng.next(), rng.next(), rng.next());
            let s = a + b + c;
            [a / s, b / s, c / s]
        };
        for k in 0..3 {
            w[k].push(v[k]);
        }
    }
    w
}

/// The span through `shade_span` with the exact kernel for exponent `n` (what `at` uses).
fn span(p: &Prepared<'_>, n_exp: f32, w: &[Vec<f32>; 3]) -> Vec<Rgb> {
    let n = w[0].len();
    let (mut r, mut g, mut b) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let bary = Soa3 { x: &w[0], y: &w[1], z: &w[2] };
    let out = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
    p.shade_span(&Exact::new(n_exp), bary.into(), out).unwrap();
    (0..n).map(|i| Rgb::new(r[i], g[i], b[i])).collect()
}

/// Checks one triangle under one scene, every scheme: Flat and Gouraud bit for bit, Phong
/// (exact kernel) within the batch bound of `at`, and `shade_span_at` for every precision
/// within the bound plus that precision's kernel error.
fn check(scene: &Lighting<'_>, m: &Material, t: &Triangle, w: &[Vec<f32>; 3], what: &str) {
    let n = w[0].len();
    let scale = scene.lights().iter().map(|l| l.color().max_channel()).sum::<f32>() * m.specular().max_channel() + 1.0;
    for scheme in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
        let p = scheme.prepare(scene, m, t);
        let got = span(&p, m.shininess(), w);
        let tol = match scheme {
            Scheme::Phong => batch_tolerance(scale, m.shininess(), 1.2e-7),
            _ => 0.0,
        };
        for i in 0..n {
            let bary = Vec3::new(w[0][i], w[1][i], w[2][i]);
            let want = p.at(bary);
            let d = (got[i] - want).abs().max_channel();
            assert!(
                d <= tol,
                "{what}, {scheme:?}, sample {i} at {bary:?}, triangle {t:?}, lights {:?}, viewer {:?}: \
                 span {:?}, at {want:?}, |diff| {d:e} > {tol:e}",
                scene.lights(),
                scene.viewer(),
                got[i]
            );
        }
        for precision in [Precision::Srgb8, Precision::Hdr10, Precision::F16, Precision::F32Reference] {
            let (mut r, mut g, mut b) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            p.shade_span_at(
                precision,
                Soa3 { x: &w[0], y: &w[1], z: &w[2] }.into(),
                SoaRgbMut { r: &mut r, g: &mut g, b: &mut b },
            )
            .unwrap();
            let k = precision.kernel(m.shininess());
            let rel = k.error_bound().map_or(0.0, |e| e.relative);
            let tol = match scheme {
                Scheme::Phong => batch_tolerance(scale, m.shininess(), rel + 1.2e-7),
                _ => 0.0,
            };
            for i in 0..n {
                let want = p.at(Vec3::new(w[0][i], w[1][i], w[2][i]));
                let d = (Rgb::new(r[i], g[i], b[i]) - want).abs().max_channel();
                assert!(
                    d <= tol,
                    "{what}, {scheme:?} at {precision:?} ({}), sample {i}: |diff| {d:e} > {tol:e}",
                    k.name()
                );
            }
        }
    }
}

#[test]
fn spans_equal_at_on_random_triangles_lights_and_viewers() {
    let mut rng = Rng(0x853c_49e6_748f_ea9b);
    for case in 0..48 {
        let lights: Vec<Light> = (0..1 + case % 6).map(|_| light(&mut rng)).collect();
        let viewer = if case % 2 == 0 { Viewer::Local(Vec3::new(0.0, 0.0, 5.0)) } else { Viewer::Infinite(rng.unit()) };
        let lobe = if case % 4 < 2 { Lobe::BlinnPhong } else { Lobe::Phong };
        let shininess = [1.0, 8.0, 37.5, 120.0][case % 4];
        let m = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::new(0.6, 0.5, 0.4))
            .specular(Rgb::splat(0.5))
            .shininess(shininess)
            .build()
            .unwrap()
            .with_lobe(lobe);
        let scene = Lighting::new(Rgb::splat(0.2), &lights, viewer);
        // Normals within a cone around a common direction, as on a smooth mesh.
        let up = rng.unit();
        let normals = [0, 1, 2].map(|_| (up + 0.6 * rng.vec()).normalize());
        let t = Triangle::new([rng.vec(), rng.vec(), rng.vec()], normals);
        // Lengths around one chunk and not multiples of the 16-lane block.
        let len = [1, 17, SPAN_CHUNK, SPAN_CHUNK + 5, 2 * SPAN_CHUNK + 33][case % 5];
        let w = weights(&mut rng, len);
        check(&scene, &m, &t, &w, &format!("case {case}"));
    }
}

#[test]
fn cancelling_normals_fall_back_to_the_face_normal_as_at_does() {
    // +x and −x meet halfway along the first edge; the face normal is +z.
    let lights = [
        Light::directional(Vec3::new(0.3, 0.2, 1.0), Rgb::WHITE),
        Light::point(Vec3::new(0.2, 0.3, 2.0), Rgb::splat(0.7)),
    ];
    let m = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.4))
        .shininess(20.0)
        .build()
        .unwrap();
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    // Along the edge, ever closer to the cancelling midpoint, then exactly on it.
    let mut w: [Vec<f32>; 3] = Default::default();
    for k in 0..40 {
        let e = 0.5 * 2f32.powi(-k);
        for t0 in [0.5 - e, 0.5 + e, 0.5] {
            w[0].push(t0);
            w[1].push(1.0 - t0);
            w[2].push(0.0);
        }
    }
    for viewer in [Viewer::OPENGL_DEFAULT, Viewer::Local(Vec3::new(0.0, 0.0, 3.0))] {
        let scene = Lighting::new(Rgb::splat(0.2), &lights, viewer);
        check(&scene, &m, &t, &w, "cancelling normals");
        // At the midpoint itself the face normal lights the sample: not the unlit black
        // of a zero normal (the ambient 0.02 alone).
        let c = span(&Scheme::Phong.prepare(&scene, &m, &t), m.shininess(), &w);
        assert!(c[2].r > 0.3, "midpoint shaded {:?}: the face normal was not used", c[2]);
    }
}

#[test]
fn zero_area_faces_match_at() {
    let lights = [
        Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE),
        Light::point(Vec3::new(1.0, 1.0, 1.0), Rgb::splat(0.5)),
    ];
    let m = Material::builder()
        .ambient(Rgb::splat(0.1))
        .diffuse(Rgb::splat(0.6))
        .specular(Rgb::splat(0.4))
        .shininess(30.0)
        .build()
        .unwrap();
    let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Local(Vec3::new(0.0, 0.0, 4.0)));
    let mut rng = Rng(7);
    let collinear = [Vec3::ZERO, Vec3::X, Vec3::X * 2.0];
    let point = [Vec3::ONE; 3];
    for (positions, normals) in [
        (collinear, [Vec3::new(0.0, 0.6, 0.8); 3]),
        (collinear, [Vec3::Z, Vec3::NEG_Z, Vec3::Y]),
        (point, [Vec3::X, Vec3::NEG_X, Vec3::ZERO]),
        (point, [Vec3::ZERO; 3]),
    ] {
        let t = Triangle::new(positions, normals);
        check(&scene, &m, &t, &weights(&mut rng, 70), "zero-area face");
    }
}

#[test]
fn nan_weights_give_nan_as_at_does() {
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::WHITE)
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Y]);
    let p = Scheme::Phong.prepare(&scene, &m, &t);
    let w = [vec![f32::NAN, 1.0], vec![0.0, 0.0], vec![0.0, 0.0]];
    let c = span(&p, 1.0, &w);
    assert!(p.at(Vec3::new(f32::NAN, 0.0, 0.0)).r.is_nan());
    assert!(c[0].r.is_nan(), "{:?}", c[0]);
    assert!((c[1].r - 1.0).abs() < 1e-6, "{:?}", c[1]);
}

/// The textured colour by hand: `ambient + A_d ⊙ diffuse + A_s ⊙ specular`.
fn textured(parts: phong::ShadeParts, a_d: Rgb, a_s: Rgb) -> Rgb {
    parts.ambient + a_d * parts.diffuse + a_s * parts.specular
}

#[test]
fn per_sample_albedo_multiplies_the_lit_parts_in_every_scheme() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for case in 0..24 {
        let lights: Vec<Light> = (0..1 + case % 4).map(|_| light(&mut rng)).collect();
        let viewer = if case % 2 == 0 { Viewer::Local(Vec3::new(0.0, 0.0, 5.0)) } else { Viewer::Infinite(rng.unit()) };
        let lobe = if case % 4 < 2 { Lobe::BlinnPhong } else { Lobe::Phong };
        let m = Material::builder()
            .ambient(Rgb::splat(0.1))
            .diffuse(Rgb::new(0.6, 0.5, 0.4))
            .specular(Rgb::splat(0.5))
            .shininess([4.0, 30.0, 90.0][case % 3])
            .build()
            .unwrap()
            .with_lobe(lobe);
        let scene = Lighting::new(Rgb::splat(0.2), &lights, viewer);
        let up = rng.unit();
        let normals = [0, 1, 2].map(|_| (up + 0.6 * rng.vec()).normalize());
        let t = Triangle::new([rng.vec(), rng.vec(), rng.vec()], normals);
        let len = [5, 70, SPAN_CHUNK + 9][case % 3];
        let w = weights(&mut rng, len);
        let colour = |rng: &mut Rng| -> [Vec<f32>; 3] { [0, 1, 2].map(|_| (0..len).map(|_| rng.next()).collect()) };
        let (ad, spec) = (colour(&mut rng), colour(&mut rng));
        let at = |c: &[Vec<f32>; 3], i: usize| Rgb::new(c[0][i], c[1][i], c[2][i]);
        let scale = lights.iter().map(|l| l.color().max_channel()).sum::<f32>() + 1.0;
        for scheme in [Scheme::Flat, Scheme::Gouraud, Scheme::Phong] {
            let p = scheme.prepare(&scene, &m, &t);
            let (mut r, mut g, mut b) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
            let span = Span::new(Soa3 { x: &w[0], y: &w[1], z: &w[2] })
                .with_diffuse(SoaRgb { r: &ad[0], g: &ad[1], b: &ad[2] })
                .with_specular(SoaRgb { r: &spec[0], g: &spec[1], b: &spec[2] });
            p.shade_span(&Exact::new(m.shininess()), span, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b }).unwrap();
            let vparts = [0, 1, 2].map(|k| scene.shade_parts(&m, t.positions[k], t.normals[k]));
            let fparts = scene.shade_parts(&m, t.centroid(), t.face_normal());
            let tol = match scheme {
                Scheme::Phong => batch_tolerance(scale, m.shininess(), 1.2e-7),
                _ => 1e-6 * scale,
            };
            for i in 0..len {
                let wi = Vec3::new(w[0][i], w[1][i], w[2][i]);
                let (a_d, a_s) = (at(&ad, i), at(&spec, i));
                let want = match (scheme, &p) {
                    (Scheme::Flat, _) => textured(fparts, a_d, a_s),
                    (Scheme::Gouraud, _) => {
                        let l = |f: fn(&phong::ShadeParts) -> Rgb| {
                            f(&vparts[0]) * wi.x + f(&vparts[1]) * wi.y + f(&vparts[2]) * wi.z
                        };
                        let parts = phong::ShadeParts {
                            ambient: l(|q| q.ambient),
                            diffuse: l(|q| q.diffuse),
                            specular: l(|q| q.specular),
                        };
                        textured(parts, a_d, a_s)
                    }
                    (_, Prepared::Phong(ph)) => {
                        textured(scene.shade_parts(&m, t.position_at(wi), ph.normal_at(wi)), a_d, a_s)
                    }
                    _ => unreachable!(),
                };
                let got = Rgb::new(r[i], g[i], b[i]);
                let d = (got - want).abs().max_channel();
                assert!(
                    d <= tol,
                    "case {case}, {scheme:?}, sample {i} at {wi:?}, albedo {a_d:?} / {a_s:?}: span {got:?}, by hand {want:?}, \
                     |diff| {d:e} > {tol:e}"
                );
            }
        }
    }
}
