//! The frame benchmark's scene and its two shading paths (used by `examples/frame.rs` and
//! `benches/frame.rs`).
//!
//! Scene (procedural): 20 icospheres (4 subdivisions, 5120 triangles each) in a 5 × 4 grid
//! on a ground plane of 48 × 48 quads: 107 008 triangles, six materials (Blinn-Phong and
//! Phong lobes, exponents 6 to 200; the ground's `kd` multiplied per sample by a tiled
//! texture), a sun, four coloured point lights with attenuation, a spot light, and a local
//! eye.
//!
//! Both paths start from the same [`visibility`](super::visibility) buffer:
//! - (a) the naive user path: per pixel, interpolate and normalise the normal, interpolate
//!   the position, [`Lighting::shade`] (for the textured ground `Lighting::shade_parts`,
//!   the texel multiplying the diffuse part), then [`Srgb8::from_linear`]. This is also the exact
//!   per-pixel Phong shading that (b) is measured against.
//! - (b) the crate's path: pixels bucketed by triangle; per visible triangle
//!   [`Scheme::cheapest`] and [`Scheme::prepare`]; the triangle's pixels as one span through
//!   [`Prepared::shade_span_at`] (the batch loop, `Precision::Srgb8`; the ground's texels
//!   as the span's per-sample albedo); then the batch sRGB encoder [`srgb::encode_rgb8`].

use super::mesh::{self, Mesh};
use super::raster::Camera;
use super::visibility::{self, EMPTY, Visibility};
use glam::Vec3;
use phong::batch::{Soa3, SoaRgb, SoaRgbMut};
use phong::power::Precision;
use phong::shading::{Prepared, Scheme, Span, Triangle};
use phong::srgb::{self, Srgb8};
use phong::{Light, Lighting, Lobe, Material, Rgb, Viewer};
use std::time::{Duration, Instant};

/// The background (linear RGB) of pixels no triangle covers.
pub const BACKGROUND: Rgb = Rgb::new(0.02, 0.025, 0.035);
/// The scene's ambient light.
pub const AMBIENT: Rgb = Rgb::splat(0.08);

/// A tiled floor texture (linear RGB albedo, multiplying `kd`), mapped onto the plane
/// `y = 0` by `(u, v) = (x, z)/2`, nearest texel, repeating.
pub struct Texture {
    size: usize,
    texels: [Vec<f32>; 3],
}

impl Texture {
    /// 512 × 512 texels: 4 × 4 tiles in two tones with darker grout, a little per-tile
    /// variation.
    pub fn tiles() -> Texture {
        let size = 512;
        let mut texels = [vec![0.0; size * size], vec![0.0; size * size], vec![0.0; size * size]];
        for y in 0..size {
            for x in 0..size {
                let (tx, ty) = (x / 128, y / 128);
                let (gx, gy) = (x % 128, y % 128);
                let c = if gx < 4 || gy < 4 {
                    Rgb::splat(0.25)
                } else if (tx + ty) % 2 == 0 {
                    Rgb::new(0.95, 0.9, 0.8) * (0.9 + 0.1 * ((tx * 3 + ty * 5) % 4) as f32 / 3.0)
                } else {
                    Rgb::new(0.45, 0.5, 0.6) * (0.9 + 0.1 * ((tx * 7 + ty) % 4) as f32 / 3.0)
                };
                let i = y * size + x;
                (texels[0][i], texels[1][i], texels[2][i]) = (c.r, c.g, c.b);
            }
        }
        Texture { size, texels }
    }

    /// The texel index under world position `p`.
    pub fn index(&self, p: Vec3) -> usize {
        let n = self.size as f32;
        let (u, v) = (p.x * 0.5, p.z * 0.5);
        let x = ((u - u.floor()) * n) as usize % self.size;
        let y = ((v - v.floor()) * n) as usize % self.size;
        y * self.size + x
    }

    pub fn sample(&self, p: Vec3) -> Rgb {
        let i = self.index(p);
        Rgb::new(self.texels[0][i], self.texels[1][i], self.texels[2][i])
    }
}

/// Geometry, a material per triangle, lights and camera.
pub struct Scene {
    pub mesh: Mesh,
    /// Index into `materials`, per triangle.
    pub material_of: Vec<u8>,
    pub materials: Vec<Material>,
    /// Whether a material's `kd` is multiplied by [`Scene::texture`].
    pub textured: Vec<bool>,
    pub texture: Texture,
    pub lights: Vec<Light>,
    pub eye: Vec3,
}

impl Scene {
    pub fn lighting(&self) -> Lighting<'_> {
        Lighting::new(AMBIENT, &self.lights, Viewer::Local(self.eye))
    }

    pub fn camera(&self, width: u32, height: u32) -> Camera {
        Camera::look_at(self.eye, Vec3::new(0.0, 0.4, -1.5), 40f32.to_radians(), width as f32 / height as f32)
    }

    pub fn triangle(&self, t: usize) -> Triangle {
        let (p, n) = self.mesh.corners(t);
        Triangle::new(p, n)
    }
}

/// A ground plane `y = 0`, `[x0, x1] × [z0, z1]`, `cells × cells` quads, normals +y.
fn ground(x0: f32, x1: f32, z0: f32, z1: f32, cells: u32) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=cells {
        for j in 0..=cells {
            let (u, v) = (i as f32 / cells as f32, j as f32 / cells as f32);
            m.positions.push(Vec3::new(x0 + (x1 - x0) * u, 0.0, z0 + (z1 - z0) * v));
            m.normals.push(Vec3::Y);
        }
    }
    let row = cells + 1;
    for i in 0..cells {
        for j in 0..cells {
            let (a, b, c, d) = (i * row + j, (i + 1) * row + j, (i + 1) * row + j + 1, i * row + j + 1);
            // Counter-clockwise seen from +y.
            m.triangles.push([a, d, b]);
            m.triangles.push([b, d, c]);
        }
    }
    m
}

fn append(into: &mut Mesh, material_of: &mut Vec<u8>, m: &Mesh, material: u8) {
    let base = into.positions.len() as u32;
    into.positions.extend_from_slice(&m.positions);
    into.normals.extend_from_slice(&m.normals);
    into.triangles.extend(m.triangles.iter().map(|t| t.map(|i| i + base)));
    material_of.extend(std::iter::repeat_n(material, m.triangles.len()));
}

/// The benchmark scene.
pub fn scene() -> Scene {
    let mat = |a: Rgb, d: Rgb, s: Rgb, n: f32, lobe: Lobe| {
        Material::builder().ambient(a).diffuse(d).specular(s).shininess(n).build().unwrap().with_lobe(lobe)
    };
    let materials = vec![
        // The ground: tiles (the texture multiplies kd), a broad dull highlight.
        mat(Rgb::splat(0.4), Rgb::splat(0.8), Rgb::splat(0.08), 6.0, Lobe::BlinnPhong),
        // Red plastic.
        mat(Rgb::new(0.6, 0.1, 0.1), Rgb::new(0.6, 0.08, 0.06), Rgb::splat(0.4), 32.0, Lobe::BlinnPhong),
        // Gold, Phong's lobe.
        mat(Rgb::new(0.35, 0.25, 0.1), Rgb::new(0.5, 0.35, 0.1), Rgb::new(0.6, 0.5, 0.3), 80.0, Lobe::Phong),
        // Blue rubber.
        mat(Rgb::new(0.1, 0.15, 0.5), Rgb::new(0.1, 0.15, 0.5), Rgb::splat(0.1), 8.0, Lobe::BlinnPhong),
        // Glossy white, Phong's lobe.
        mat(Rgb::splat(0.6), Rgb::splat(0.6), Rgb::splat(0.5), 200.0, Lobe::Phong),
        // Green plastic.
        mat(Rgb::new(0.1, 0.5, 0.15), Rgb::new(0.1, 0.45, 0.12), Rgb::splat(0.35), 50.0, Lobe::BlinnPhong),
    ];
    let mut mesh = Mesh::default();
    let mut material_of = Vec::new();
    append(&mut mesh, &mut material_of, &ground(-16.0, 16.0, -30.0, 8.0, 48), 0);
    for row in 0..4 {
        for col in 0..5 {
            let centre = Vec3::new(-4.6 + 2.3 * col as f32, 0.9, -6.5 + 2.3 * row as f32);
            let m = (1 + (row + col) % 5) as u8;
            append(&mut mesh, &mut material_of, &mesh::icosphere(centre, 0.9, 4), m);
        }
    }
    let point = |p: Vec3, c: Rgb| Light::point(p, c).with_attenuation(1.0, 0.09, 0.032).unwrap();
    let lights = vec![
        Light::directional(Vec3::new(-0.5, 1.0, 0.4), Rgb::new(0.55, 0.5, 0.42)),
        point(Vec3::new(-5.0, 2.0, 1.0), Rgb::new(1.0, 0.35, 0.25)),
        point(Vec3::new(5.0, 2.0, 1.0), Rgb::new(0.3, 0.45, 1.0)),
        point(Vec3::new(-3.0, 2.5, -8.0), Rgb::new(0.35, 1.0, 0.45)),
        point(Vec3::new(3.0, 2.5, -8.0), Rgb::new(1.0, 0.85, 0.5)),
        Light::point(Vec3::new(0.0, 7.0, 2.0), Rgb::splat(1.2))
            .with_spot(Vec3::new(0.0, -1.0, -0.6), 18f32.to_radians(), 12.0)
            .unwrap(),
    ];
    let textured = (0..materials.len()).map(|k| k == 0).collect();
    Scene { mesh, material_of, materials, textured, texture: Texture::tiles(), lights, eye: Vec3::new(0.0, 6.5, 10.5) }
}

/// Per stage wall time of one frame (zero where the path has no such stage).
#[derive(Clone, Copy, Debug, Default)]
pub struct Stages {
    pub raster: Duration,
    pub sort: Duration,
    pub choose: Duration,
    pub shade: Duration,
    pub encode: Duration,
}

impl Stages {
    /// Everything after the (shared) raster stage.
    pub fn shading(&self) -> Duration {
        self.sort + self.choose + self.shade + self.encode
    }
    pub fn total(&self) -> Duration {
        self.raster + self.shading()
    }
}

pub fn raster(scene: &Scene, width: u32, height: u32) -> Visibility {
    visibility::rasterise(&scene.camera(width, height), &scene.mesh, width, height)
}

/// Encodes linear planes to `[r, g, b, ...]` bytes with the batch encoder
/// ([`srgb::encode_rgb8`]: the same bytes as [`Srgb8::from_linear`]).
fn encode_planes(planes: [&[f32]; 3], out: &mut [u8]) {
    srgb::encode_rgb8(planes[0], planes[1], planes[2], out).unwrap();
}

/// Path (a): per pixel, exact Phong shading with `Lighting::shade`, then `Srgb8::from_linear`.
pub fn naive(scene: &Scene, vis: &Visibility, stages: &mut Stages) -> Vec<u8> {
    let lighting = scene.lighting();
    let n = vis.triangle.len();
    let t0 = Instant::now();
    let mut linear = vec![BACKGROUND; n];
    for (i, c) in linear.iter_mut().enumerate() {
        let t = vis.triangle[i];
        if t == EMPTY {
            continue;
        }
        let (p, nn) = scene.mesh.corners(t as usize);
        let w = Vec3::new(vis.bary[0][i], vis.bary[1][i], vis.bary[2][i]);
        let normal = (nn[0] * w.x + nn[1] * w.y + nn[2] * w.z).normalize();
        let position = p[0] * w.x + p[1] * w.y + p[2] * w.z;
        let k = scene.material_of[t as usize] as usize;
        *c = if scene.textured[k] {
            // A texture on kd: the lit diffuse part times the texel.
            let parts = lighting.shade_parts(&scene.materials[k], position, normal);
            parts.ambient + scene.texture.sample(position) * parts.diffuse + parts.specular
        } else {
            lighting.shade(&scene.materials[k], position, normal)
        };
    }
    let t1 = Instant::now();
    let mut out = vec![0; n * 3];
    for (px, &c) in out.chunks_exact_mut(3).zip(&linear) {
        px.copy_from_slice(&<[u8; 3]>::from(Srgb8::from_linear(c)));
    }
    let t2 = Instant::now();
    stages.shade = t1 - t0;
    stages.encode = t2 - t1;
    out
}

/// The linear tolerance `Scheme::cheapest` gets for a material: 0.75 of one 8-bit sRGB
/// step at the darkest value the material can show (its ambient term `ke + Ia ⊙ ka`,
/// since the lights only add). An error smaller than one step moves the code by at most
/// one, so the cheap schemes stay within one code of Phong shading; the step is
/// `1/(255·s'(v))` with the sRGB curve's slope `s'(v) = 12.92` below 0.0031308 and
/// `(1.055/2.4)·v^(−1.4/2.4)` above.
pub fn tolerance(m: &Material) -> f32 {
    let a = m.emission() + AMBIENT * m.ambient();
    let v = a.r.min(a.g).min(a.b);
    let slope = if v <= 0.003_130_8 { 12.92 } else { 1.055 / 2.4 * v.powf(-1.4 / 2.4) };
    0.75 / (255.0 * slope)
}

/// Path (b)'s per-frame state: pixels bucketed by triangle, and the prepared triangles.
pub struct Spans<'a> {
    /// Visible triangles, in index order.
    pub visible: Vec<u32>,
    /// `start[k]..start[k + 1]`: the sorted samples of `visible[k]`.
    pub start: Vec<usize>,
    /// The pixel index of each sorted sample.
    pub pixel: Vec<u32>,
    /// The sorted samples' weights.
    pub bary: [Vec<f32>; 3],
    pub prepared: Vec<Prepared<'a>>,
    /// How many visible triangles chose each scheme: flat, Gouraud, Phong.
    pub schemes: [usize; 3],
}

/// Counting sort of the covered pixels by triangle.
pub fn sort(scene: &Scene, vis: &Visibility) -> Spans<'static> {
    let tris = scene.mesh.triangles.len();
    let mut count = vec![0u32; tris + 1];
    for &t in &vis.triangle {
        if t != EMPTY {
            count[t as usize] += 1;
        }
    }
    let mut visible = Vec::new();
    let mut start = Vec::new();
    let mut offset = vec![0u32; tris];
    let mut at = 0usize;
    for t in 0..tris {
        if count[t] > 0 {
            visible.push(t as u32);
            start.push(at);
            offset[t] = at as u32;
            at += count[t] as usize;
        }
    }
    start.push(at);
    let mut pixel = vec![0u32; at];
    let mut bary = [vec![0.0; at], vec![0.0; at], vec![0.0; at]];
    for (i, &t) in vis.triangle.iter().enumerate() {
        if t != EMPTY {
            let k = offset[t as usize] as usize;
            offset[t as usize] += 1;
            pixel[k] = i as u32;
            for (to, from) in bary.iter_mut().zip(&vis.bary) {
                to[k] = from[i];
            }
        }
    }
    Spans { visible, start, pixel, bary, prepared: Vec::new(), schemes: [0; 3] }
}

/// `Scheme::cheapest` and `prepare` for one triangle.
fn choose_one<'a>(scene: &Scene, lighting: &Lighting<'a>, tolerances: &[f32], t: u32) -> Prepared<'a> {
    let k = scene.material_of[t as usize] as usize;
    let m = &scene.materials[k];
    let tri = scene.triangle(t as usize);
    Scheme::cheapest(lighting, m, &tri, tolerances[k]).prepare(lighting, m, &tri)
}

fn count_schemes(prepared: &[Prepared<'_>]) -> [usize; 3] {
    let mut s = [0; 3];
    for p in prepared {
        s[p.scheme() as usize] += 1;
    }
    s
}

/// Chooses and prepares every visible triangle.
pub fn choose<'a>(scene: &Scene, lighting: &Lighting<'a>, spans: Spans<'_>) -> Spans<'a> {
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    let prepared: Vec<Prepared<'a>> =
        spans.visible.iter().map(|&t| choose_one(scene, lighting, &tolerances, t)).collect();
    let schemes = count_schemes(&prepared);
    Spans { visible: spans.visible, start: spans.start, pixel: spans.pixel, bary: spans.bary, prepared, schemes }
}

/// Shades the spans `k0..k1` of `spans` into `out` (the sorted samples from
/// `spans.start[k0]`); textured triangles look their albedo up per sample first.
fn shade_spans(scene: &Scene, spans: &Spans<'_>, k0: usize, k1: usize, out: [&mut [f32]; 3]) {
    let base = spans.start[k0];
    let [r, g, b] = out;
    let mut albedo: [Vec<f32>; 3] = Default::default();
    for k in k0..k1 {
        let (s, e) = (spans.start[k], spans.start[k + 1]);
        let bary = Soa3 { x: &spans.bary[0][s..e], y: &spans.bary[1][s..e], z: &spans.bary[2][s..e] };
        let t = spans.visible[k] as usize;
        let mut span = Span::new(bary);
        if scene.textured[scene.material_of[t] as usize] {
            let tri = scene.triangle(t);
            for c in &mut albedo {
                c.clear();
            }
            for i in 0..e - s {
                let texel = scene.texture.index(tri.position_at(Vec3::new(bary.x[i], bary.y[i], bary.z[i])));
                for (a, tex) in albedo.iter_mut().zip(&scene.texture.texels) {
                    a.push(tex[texel]);
                }
            }
            span = span.with_diffuse(SoaRgb { r: &albedo[0], g: &albedo[1], b: &albedo[2] });
        }
        let (s, e) = (s - base, e - base);
        let out = SoaRgbMut { r: &mut r[s..e], g: &mut g[s..e], b: &mut b[s..e] };
        spans.prepared[k].shade_span_at(Precision::Srgb8, span, out).unwrap();
    }
}

/// Scatters the sorted shaded samples to the image's planes (background elsewhere).
fn scatter(spans: &Spans<'_>, sorted: &[Vec<f32>; 3], pixels: usize) -> [Vec<f32>; 3] {
    let mut planes = [vec![BACKGROUND.r; pixels], vec![BACKGROUND.g; pixels], vec![BACKGROUND.b; pixels]];
    for (k, &p) in spans.pixel.iter().enumerate() {
        for (to, from) in planes.iter_mut().zip(sorted) {
            to[p as usize] = from[k];
        }
    }
    planes
}

/// Path (b), single-threaded.
pub fn crate_path(scene: &Scene, vis: &Visibility, stages: &mut Stages) -> (Vec<u8>, [usize; 3]) {
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    let t0 = Instant::now();
    let spans = sort(scene, vis);
    let t1 = Instant::now();
    let spans = choose(scene, &lighting, spans);
    let t2 = Instant::now();
    let total = spans.pixel.len();
    let mut sorted = [vec![0.0; total], vec![0.0; total], vec![0.0; total]];
    {
        let [r, g, b] = &mut sorted;
        shade_spans(scene, &spans, 0, spans.visible.len(), [r, g, b]);
    }
    let planes = scatter(&spans, &sorted, pixels);
    let t3 = Instant::now();
    let mut out = vec![0; pixels * 3];
    encode_planes([&planes[0], &planes[1], &planes[2]], &mut out);
    let t4 = Instant::now();
    *stages = Stages { raster: stages.raster, sort: t1 - t0, choose: t2 - t1, shade: t3 - t2, encode: t4 - t3 };
    (out, spans.schemes)
}

/// Path (b) with `rayon`: choose, shade and encode on every core (sort and scatter serial).
#[cfg(feature = "rayon")]
pub fn crate_path_par(scene: &Scene, vis: &Visibility, stages: &mut Stages) -> (Vec<u8>, [usize; 3]) {
    use rayon::prelude::*;
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    let t0 = Instant::now();
    let spans = sort(scene, vis);
    let t1 = Instant::now();
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    let prepared: Vec<Prepared<'_>> =
        spans.visible.par_iter().map(|&t| choose_one(scene, &lighting, &tolerances, t)).collect();
    let schemes = count_schemes(&prepared);
    let spans = Spans { prepared, schemes, ..spans };
    let t2 = Instant::now();
    let total = spans.pixel.len();
    let mut sorted = [vec![0.0; total], vec![0.0; total], vec![0.0; total]];
    {
        // Groups of whole triangles of about 4096 samples, each writing its own range.
        let mut groups = Vec::new();
        let [r, g, b] = &mut sorted;
        let (mut r, mut g, mut b) = (Some(&mut r[..]), Some(&mut g[..]), Some(&mut b[..]));
        let mut k0 = 0;
        while k0 < spans.visible.len() {
            let mut k1 = k0 + 1;
            while k1 < spans.visible.len() && spans.start[k1] - spans.start[k0] < 4096 {
                k1 += 1;
            }
            let len = spans.start[k1] - spans.start[k0];
            let (r0, r1) = r.take().unwrap().split_at_mut(len);
            let (g0, g1) = g.take().unwrap().split_at_mut(len);
            let (b0, b1) = b.take().unwrap().split_at_mut(len);
            (r, g, b) = (Some(r1), Some(g1), Some(b1));
            groups.push((k0, k1, [r0, g0, b0]));
            k0 = k1;
        }
        groups.into_par_iter().for_each(|(k0, k1, out)| shade_spans(scene, &spans, k0, k1, out));
    }
    let planes = scatter(&spans, &sorted, pixels);
    let t3 = Instant::now();
    let mut out = vec![0; pixels * 3];
    let row = vis.width as usize;
    out.par_chunks_mut(row * 3 * 16).enumerate().for_each(|(i, bytes)| {
        let s = i * row * 16;
        let e = s + bytes.len() / 3;
        encode_planes([&planes[0][s..e], &planes[1][s..e], &planes[2][s..e]], bytes);
    });
    let t4 = Instant::now();
    *stages = Stages { raster: stages.raster, sort: t1 - t0, choose: t2 - t1, shade: t3 - t2, encode: t4 - t3 };
    (out, spans.schemes)
}

/// Largest per-channel difference in codes, and the share of pixels that differ at all.
pub fn compare(a: &[u8], b: &[u8]) -> (u8, f64) {
    let mut max = 0;
    let mut differ = 0usize;
    for (pa, pb) in a.chunks_exact(3).zip(b.chunks_exact(3)) {
        let d = pa.iter().zip(pb).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        max = max.max(d);
        differ += usize::from(d > 0);
    }
    (max, 100.0 * differ as f64 / (a.len() / 3) as f64)
}
