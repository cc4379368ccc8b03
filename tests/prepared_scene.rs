//! A scene prepared once (`batch::PreparedScene`) gives the same bits as the per-call entry
//! points: `shade` = `batch::shade`, `at` = `batch::shade_at`, `with_kernel` =
//! `batch::shade_kernel`; and the gathering path a renderer takes (the spans of several
//! triangles interpolated with `PhongShading::interpolate` into one buffer, shaded by one
//! `PreparedScene::shade` call) and `Prepared::shade_span_with` give the same bits as
//! `Prepared::shade_span` span by span, including the cancelling-normal fallback, a
//! zero-area face and a scene prepared for another material. Random scenes (directional,
//! point and spot lights; infinite and local viewers; both lobes; per-sample albedo).

use glam::Vec3;
use phong::batch::{self, BatchError, PreparedScene, Samples, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use phong::power::{Exact, Integer, Precision};
use phong::shading::{PhongShading, Prepared, Scheme, Span, Triangle};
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
    fn rgb(&mut self) -> Rgb {
        Rgb::new(self.next(), self.next(), self.next())
    }
}

fn lights(rng: &mut Rng) -> Vec<Light> {
    let count = 1 + (rng.next() * 6.0) as usize;
    (0..count)
        .map(|_| {
            let c = rng.rgb();
            match (rng.next() * 3.0) as u32 {
                0 => Light::directional(rng.vec(), c),
                1 => {
                    Light::point(rng.vec() * 4.0, c).with_attenuation(1.0, 0.2 * rng.next(), 0.1 * rng.next()).unwrap()
                }
                _ => Light::point(rng.vec() * 4.0, c).with_spot(rng.vec(), 0.3 + rng.next(), 4.0 * rng.next()).unwrap(),
            }
        })
        .collect()
}

fn material(rng: &mut Rng) -> Material {
    let lobe = if rng.next() < 0.5 { Lobe::Phong } else { Lobe::BlinnPhong };
    Material::builder()
        .ambient(rng.rgb())
        .diffuse(rng.rgb())
        .specular(rng.rgb())
        .shininess(1.0 + 100.0 * rng.next())
        .build()
        .unwrap()
        .with_lobe(lobe)
}

fn viewer(rng: &mut Rng) -> Viewer {
    if rng.next() < 0.5 { Viewer::Infinite(rng.vec()) } else { Viewer::Local(rng.vec() * 5.0) }
}

fn soa(rng: &mut Rng, n: usize, f: impl Fn(&mut Rng) -> f32) -> [Vec<f32>; 3] {
    [(0..n).map(|_| f(rng)).collect(), (0..n).map(|_| f(rng)).collect(), (0..n).map(|_| f(rng)).collect()]
}

type Planes = [Vec<f32>; 3];

fn out(n: usize) -> Planes {
    [vec![0.0; n], vec![0.0; n], vec![0.0; n]]
}

fn mut_rgb(o: &mut Planes) -> SoaRgbMut<'_> {
    let [r, g, b] = o;
    SoaRgbMut { r, g, b }
}

fn v3(v: &[Vec<f32>; 3]) -> Soa3<'_> {
    Soa3 { x: &v[0], y: &v[1], z: &v[2] }
}

/// Bit-for-bit equality of two outputs, printing the first difference.
fn same_bits(what: &str, a: &Planes, b: &Planes) {
    for c in 0..3 {
        for (i, (x, y)) in a[c].iter().zip(&b[c]).enumerate() {
            assert_eq!(x.to_bits(), y.to_bits(), "{what}: channel {c}, sample {i}: {x} vs {y}");
        }
    }
}

#[test]
fn prepared_scene_gives_the_bits_of_every_per_call_entry_point() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for case in 0..40 {
        let ls = lights(&mut rng);
        let lighting = Lighting::new(rng.rgb() * 0.2, &ls, viewer(&mut rng));
        let m = material(&mut rng);
        let n = 1 + (rng.next() * 300.0) as usize;
        let normals = soa(&mut rng, n, Rng::signed);
        let positions = soa(&mut rng, n, |r| 3.0 * r.signed());
        let albedo = soa(&mut rng, n, Rng::next);
        let mut samples = Samples::new(v3(&normals)).with_positions(v3(&positions));
        if case % 2 == 0 {
            samples = samples.with_diffuse(SoaRgb { r: &albedo[0], g: &albedo[1], b: &albedo[2] });
        }
        let what = format!("case {case}: {} lights, {:?}, {n} samples", ls.len(), lighting.viewer());

        let k = Exact::new(m.shininess());
        let (mut want, mut got) = (out(n), out(n));
        batch::shade(&lighting, &m, &k, samples, mut_rgb(&mut want)).unwrap();
        let prepared = PreparedScene::new(&lighting, &m, k).unwrap();
        prepared.shade(samples, mut_rgb(&mut got)).unwrap();
        same_bits(&format!("{what}, new"), &want, &got);
        // Reused: a second call on the same prepared scene gives the same bits again.
        let mut again = out(n);
        prepared.shade(samples, mut_rgb(&mut again)).unwrap();
        same_bits(&format!("{what}, reused"), &want, &again);

        let (mut want, mut got) = (out(n), out(n));
        let kernel = batch::shade_at(&lighting, &m, Precision::Srgb8, samples, mut_rgb(&mut want)).unwrap();
        let at = PreparedScene::at(&lighting, &m, Precision::Srgb8);
        assert_eq!(at.kernel(), &kernel, "{what}");
        at.shade(samples, mut_rgb(&mut got)).unwrap();
        same_bits(&format!("{what}, at"), &want, &got);

        let kernel = Precision::F16.kernel(m.shininess());
        let (mut want, mut got) = (out(n), out(n));
        batch::shade_kernel(&lighting, &m, &kernel, samples, mut_rgb(&mut want)).unwrap();
        PreparedScene::with_kernel(&lighting, &m, kernel).unwrap().shade(samples, mut_rgb(&mut got)).unwrap();
        same_bits(&format!("{what}, with_kernel"), &want, &got);
    }
}

#[test]
fn prepared_scene_refuses_what_shade_refuses_and_writes_nothing() {
    let ls = [Light::point(Vec3::Z, Rgb::WHITE)];
    let lighting = Lighting::new(Rgb::BLACK, &ls, Viewer::OPENGL_DEFAULT);
    let m = Material::builder().shininess(8.0).build().unwrap();
    assert_eq!(
        PreparedScene::new(&lighting, &m, Integer::new(4.0).unwrap()).unwrap_err(),
        BatchError::ExponentMismatch { kernel: 4.0, shininess: 8.0 }
    );
    let scene = PreparedScene::at(&lighting, &m, Precision::Srgb8);
    assert!(scene.needs_positions());
    let z = [vec![0.0; 2], vec![0.0; 2], vec![1.0; 2]];
    let short = [vec![0.0; 2], vec![0.0; 1], vec![0.0; 2]];
    let mut o = [vec![7.0; 2], vec![7.0; 2], vec![7.0; 2]];
    assert_eq!(scene.shade(Samples::new(v3(&z)), mut_rgb(&mut o)), Err(BatchError::PositionsRequired));
    let e = scene.shade(Samples::new(v3(&z)).with_positions(v3(&short)), mut_rgb(&mut o));
    assert_eq!(e, Err(BatchError::LengthMismatch { slice: "positions.y", expected: 2, found: 1 }));
    assert_eq!(o, [vec![7.0; 2], vec![7.0; 2], vec![7.0; 2]], "nothing written");
}

/// `count` weights summing to 1 (corners and an edge midpoint first).
fn weights(rng: &mut Rng, count: usize) -> [Vec<f32>; 3] {
    let fixed = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.5, 0.5, 0.0]];
    let mut w: [Vec<f32>; 3] = Default::default();
    for i in 0..count {
        let v = fixed.get(i).copied().unwrap_or_else(|| {
            let (a, b, c) = (rng.next(), rng.next(), rng.next());
            let s = a + b + c;
            [a / s, b / s, c / s]
        });
        for k in 0..3 {
            w[k].push(v[k]);
        }
    }
    w
}

/// Random triangles, then the two that take the cold paths: normals cancelling at the
/// middle of an edge (the face normal is used there) and a zero-area face.
fn triangles(rng: &mut Rng) -> Vec<Triangle> {
    let mut t: Vec<Triangle> = (0..6)
        .map(|_| {
            let p = [rng.vec() * 2.0, rng.vec() * 2.0, rng.vec() * 2.0];
            let n = [rng.vec().normalize_or(Vec3::Z), rng.vec().normalize_or(Vec3::Z), rng.vec().normalize_or(Vec3::Z)];
            Triangle::new(p, n)
        })
        .collect();
    t.push(Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]));
    t.push(Triangle::new([Vec3::ONE; 3], [Vec3::Z, Vec3::Y, Vec3::X]));
    t
}

#[test]
fn gathered_spans_and_shade_span_with_give_the_bits_of_shade_span() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for case in 0..30 {
        let ls = lights(&mut rng);
        let lighting = Lighting::new(rng.rgb() * 0.2, &ls, viewer(&mut rng));
        let m = material(&mut rng);
        let scene = PreparedScene::at(&lighting, &m, Precision::Srgb8);
        // Another material with the same exponent (so the same kernel applies).
        let m2 = Material::builder().diffuse(rng.rgb()).shininess(m.shininess()).build().unwrap();
        let other = PreparedScene::at(&lighting, &m2, Precision::Srgb8);
        let tris = triangles(&mut rng);
        let spans: Vec<[Vec<f32>; 3]> = tris
            .iter()
            .map(|_| {
                let n = 1 + (rng.next() * 40.0) as usize;
                weights(&mut rng, n)
            })
            .collect();
        let total: usize = spans.iter().map(|w| w[0].len()).sum();
        let albedo = soa(&mut rng, total, Rng::next);
        let textured = case % 2 == 1;
        let what = format!("case {case}: {} lights, {:?}", ls.len(), lighting.viewer());

        // One span at a time through `shade_span` (the reference) and `shade_span_with`.
        let (mut want, mut with) = (out(total), out(total));
        let mut at = 0;
        for (t, w) in tris.iter().zip(&spans) {
            let n = w[0].len();
            let a = SoaRgb { r: &albedo[0][at..at + n], g: &albedo[1][at..at + n], b: &albedo[2][at..at + n] };
            let span = if textured { Span::new(v3(w)).with_diffuse(a) } else { Span::new(v3(w)) };
            let p = Scheme::Phong.prepare(&lighting, &m, t);
            let (mut piece, mut piece2, mut piece3) = (out(n), out(n), out(n));
            p.shade_span(scene.kernel(), span, mut_rgb(&mut piece)).unwrap();
            p.shade_span_with(&scene, span, mut_rgb(&mut piece2)).unwrap();
            // A scene prepared for another material: the triangle's own material is used.
            p.shade_span_with(&other, span, mut_rgb(&mut piece3)).unwrap();
            same_bits(&format!("{what}, another material's scene"), &piece, &piece3);
            for c in 0..3 {
                want[c][at..at + n].copy_from_slice(&piece[c]);
                with[c][at..at + n].copy_from_slice(&piece2[c]);
            }
            at += n;
        }
        same_bits(&format!("{what}, shade_span_with"), &want, &with);

        // All spans gathered into one buffer, one batch call.
        let (mut normals, mut positions) = (out(total), out(total));
        let mut at = 0;
        for (t, w) in tris.iter().zip(&spans) {
            let n = w[0].len();
            let Prepared::Phong(p) = Scheme::Phong.prepare(&lighting, &m, t) else { unreachable!() };
            let [nx, ny, nz] = &mut normals;
            let [px, py, pz] = &mut positions;
            p.interpolate(
                v3(w),
                Soa3Mut { x: &mut nx[at..at + n], y: &mut ny[at..at + n], z: &mut nz[at..at + n] },
                Some(Soa3Mut { x: &mut px[at..at + n], y: &mut py[at..at + n], z: &mut pz[at..at + n] }),
            )
            .unwrap();
            at += n;
        }
        let mut samples = Samples::new(v3(&normals)).with_positions(v3(&positions));
        if textured {
            samples = samples.with_diffuse(SoaRgb { r: &albedo[0], g: &albedo[1], b: &albedo[2] });
        }
        let mut gathered = out(total);
        scene.shade(samples, mut_rgb(&mut gathered)).unwrap();
        same_bits(&format!("{what}, gathered"), &want, &gathered);
    }
}

#[test]
fn interpolate_matches_normal_at_and_position_at_and_checks_lengths() {
    let lighting = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    let mut rng = Rng(7);
    for t in triangles(&mut rng) {
        let p = PhongShading::new(&lighting, &Material::OPENGL_DEFAULT, &t);
        let w = weights(&mut rng, 20);
        let (mut n, mut q) = (out(20), out(20));
        let [nx, ny, nz] = &mut n;
        let [qx, qy, qz] = &mut q;
        p.interpolate(v3(&w), Soa3Mut { x: nx, y: ny, z: nz }, Some(Soa3Mut { x: qx, y: qy, z: qz })).unwrap();
        for i in 0..20 {
            let bary = Vec3::new(w[0][i], w[1][i], w[2][i]);
            let got = Vec3::new(n[0][i], n[1][i], n[2][i]);
            // `normal_at` normalises; `interpolate` leaves that to the batch loop.
            let unit = p.normal_at(bary);
            assert!((got.normalize() - unit).length() < 1e-6, "{t:?} at {bary}: {got} vs {unit}");
            let pos = Vec3::new(q[0][i], q[1][i], q[2][i]);
            assert_eq!(pos, t.position_at(bary), "{t:?} at {bary}");
        }
    }
    let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    let p = PhongShading::new(&lighting, &Material::OPENGL_DEFAULT, &t);
    let w = [vec![1.0; 2], vec![0.0; 2], vec![0.0; 2]];
    let mut n = [vec![5.0; 2], vec![5.0; 2], vec![5.0; 1]];
    let [nx, ny, nz] = &mut n;
    let e = p.interpolate(v3(&w), Soa3Mut { x: nx, y: ny, z: nz }, None);
    assert_eq!(e, Err(BatchError::LengthMismatch { slice: "normals.z", expected: 2, found: 1 }));
    assert_eq!(n[0], [5.0; 2], "nothing written");
}
