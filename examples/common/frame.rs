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
//! - (b) the crate's path: the pixels each triangle covers counted (group); per visible
//!   triangle [`Scheme::cheapest`] where it can pay (from [`CHOOSE_FROM`] pixels; smaller
//!   triangles are Phong-shaded) and [`Scheme::prepare`] (choose); one
//!   [`PreparedScene`] per material, the visibility buffer cut into runs of one triangle,
//!   Phong runs interpolated into their material's buffer and shaded [`GATHER`] samples
//!   per batch call (`Precision::Srgb8`; the ground's texels as per-sample albedo), flat
//!   and Gouraud runs as spans (shade); then the batch sRGB encoder [`srgb::encode_rgb8`].

use super::mesh::{self, Mesh};
use super::raster::Camera;
use super::visibility::{self, EMPTY, Visibility};
use glam::Vec3;
use phong::batch::{PreparedScene, Samples, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use phong::power::Precision;
use phong::shading::{PhongShading, Prepared, Scheme, Span, Triangle};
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
    ///
    /// Both paths use it. `size` is a power of two, so `% size` is a mask; `floor` is
    /// written out (a default x86-64 build has no rounding instruction and calls `floorf`):
    /// for `|u| < 2³¹` truncating and stepping down where that rounded up is exactly
    /// `floor`.
    pub fn index(&self, p: Vec3) -> usize {
        let n = self.size as f32;
        let (u, v) = (p.x * 0.5, p.z * 0.5);
        let mask = self.size - 1;
        let x = ((u - floor(u)) * n) as usize & mask;
        let y = ((v - floor(v)) * n) as usize & mask;
        y * self.size + x
    }

    pub fn sample(&self, p: Vec3) -> Rgb {
        let i = self.index(p);
        Rgb::new(self.texels[0][i], self.texels[1][i], self.texels[2][i])
    }
}

/// `⌊x⌋` for `|x| < 2³¹` (the floor's coordinates; NaN gives 0, as `as` does).
fn floor(x: f32) -> f32 {
    let t = x as i32 as f32;
    if t > x { t - 1.0 } else { t }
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
    /// Path (b): the pixels each triangle covers.
    pub group: Duration,
    pub choose: Duration,
    pub shade: Duration,
    pub encode: Duration,
}

impl Stages {
    /// Everything after the (shared) raster stage.
    pub fn shading(&self) -> Duration {
        self.group + self.choose + self.shade + self.encode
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

/// Triangles covering fewer pixels than this are Phong-shaded without asking
/// [`Scheme::cheapest`]: the chooser (≈ 0.4 µs) and Gouraud's three vertex evaluations cost
/// more than Phong-shading that many samples through the batch (≈ 10 ns each for this
/// six-light scene), so a cheaper scheme could not pay for the choice.
pub const CHOOSE_FROM: u32 = 64;

/// Samples gathered per material before one batch call: 1024 samples of normals,
/// positions and albedo are 36 KiB, so the six materials' buffers (216 KiB) stay in L2
/// beside the prepared triangles; on a prepared scene a call's set-up is small beside
/// 1024 samples.
pub const GATHER: usize = 1024;

/// Path (b)'s per-frame state: which triangles are visible and how each is shaded.
pub struct Choice<'a> {
    /// Per triangle: its index in `prepared`, [`LAZY`] if it is Phong-shaded without
    /// asking (prepared where the shade stage first meets it, while its data is in cache),
    /// or [`HIDDEN`] if it covers no pixel.
    pub slot: Vec<u32>,
    /// The triangles [`Scheme::cheapest`] was asked about, prepared.
    pub prepared: Vec<Prepared<'a>>,
    /// How many visible triangles are shaded by each scheme: flat, Gouraud, Phong.
    pub schemes: [usize; 3],
    /// How many of them [`Scheme::cheapest`] was asked about (the rest cover fewer
    /// pixels than the threshold, [`CHOOSE_FROM`] by default).
    pub asked: usize,
}

/// [`Choice::slot`] of a triangle covering no pixel.
pub const HIDDEN: u32 = u32::MAX;
/// [`Choice::slot`] of a triangle Phong-shaded without asking the chooser.
pub const LAZY: u32 = u32::MAX - 1;

/// The pixels each triangle covers (one pass over the visibility buffer).
pub fn count(scene: &Scene, vis: &Visibility) -> Vec<u32> {
    let mut count = vec![0u32; scene.mesh.triangles.len()];
    for &t in &vis.triangle {
        if let Some(c) = count.get_mut(t as usize) {
            *c += 1;
        }
    }
    count
}

/// [`Scheme::cheapest`] for triangle `t`, prepared.
fn choose_one<'a>(scene: &Scene, lighting: &Lighting<'a>, tolerances: &[f32], t: usize) -> Prepared<'a> {
    let k = scene.material_of[t] as usize;
    let m = &scene.materials[k];
    let tri = scene.triangle(t);
    Scheme::cheapest(lighting, m, &tri, tolerances[k]).prepare(lighting, m, &tri)
}

/// Asks the chooser about every triangle covering at least `from` pixels (`prepare` maps
/// them to their prepared schemes, serially or in parallel); the other visible triangles
/// are [`LAZY`].
fn choose<'a>(count: &[u32], from: u32, prepare: impl FnOnce(&[usize]) -> Vec<Prepared<'a>>) -> Choice<'a> {
    let mut slot = vec![HIDDEN; count.len()];
    let mut asked = Vec::new();
    let mut lazy = 0;
    for (t, &c) in count.iter().enumerate() {
        if c >= from.max(1) {
            slot[t] = asked.len() as u32;
            asked.push(t);
        } else if c > 0 {
            slot[t] = LAZY;
            lazy += 1;
        }
    }
    let prepared = prepare(&asked);
    let mut schemes = [0, 0, lazy];
    for p in &prepared {
        schemes[p.scheme() as usize] += 1;
    }
    Choice { slot, prepared, schemes, asked: asked.len() }
}

/// One material's gathered samples: interpolated normals and positions, albedo, and where
/// the shaded samples go (runs of consecutive pixels).
struct Gather {
    normals: [Vec<f32>; 3],
    positions: [Vec<f32>; 3],
    albedo: [Vec<f32>; 3],
    len: usize,
    /// The pixel of each gathered sample (relative to the band's first pixel).
    pixels: Vec<u32>,
}

impl Gather {
    fn new() -> Gather {
        let v = || [vec![0.0; GATHER], vec![0.0; GATHER], vec![0.0; GATHER]];
        Gather { normals: v(), positions: v(), albedo: v(), len: 0, pixels: Vec::with_capacity(GATHER) }
    }

    /// Shades the gathered samples in one batch call and copies them to their pixels
    /// (`planes` start at pixel `base`).
    fn flush(
        &mut self,
        scene: &PreparedScene<'_>,
        textured: bool,
        tmp: &mut [Vec<f32>; 3],
        planes: &mut [&mut [f32]; 3],
    ) {
        let n = self.len;
        let (v, q) = (&self.normals, &self.positions);
        let normals = Soa3 { x: &v[0][..n], y: &v[1][..n], z: &v[2][..n] };
        let mut samples = Samples::new(normals).with_positions(Soa3 { x: &q[0][..n], y: &q[1][..n], z: &q[2][..n] });
        if textured {
            let a = &self.albedo;
            samples = samples.with_diffuse(SoaRgb { r: &a[0][..n], g: &a[1][..n], b: &a[2][..n] });
        }
        let [r, g, b] = tmp;
        scene.shade(samples, SoaRgbMut { r: &mut r[..n], g: &mut g[..n], b: &mut b[..n] }).unwrap();
        // Per sample, not per run: runs are a few pixels, too short for `memcpy`.
        for (plane, from) in planes.iter_mut().zip(tmp.iter()) {
            for (&p, &v) in self.pixels.iter().zip(&from[..n]) {
                plane[p as usize] = v;
            }
        }
        self.pixels.clear();
        self.len = 0;
    }
}

/// Shades the pixels `base..base + planes[0].len()` into `planes` (pre-filled with the
/// background): the visibility buffer is cut into runs of consecutive pixels of one
/// triangle; a Phong-shaded run is interpolated into its material's gather buffer
/// ([`PhongShading::interpolate`]), and each full buffer is shaded by one
/// [`PreparedScene::shade`] call; flat and Gouraud runs are shaded as spans directly.
fn shade_pixels(
    scene: &Scene,
    vis: &Visibility,
    choice: &Choice<'_>,
    scenes: &[PreparedScene<'_>],
    base: usize,
    mut planes: [&mut [f32]; 3],
) {
    let end = base + planes[0].len();
    let mut gathers: Vec<Gather> = scenes.iter().map(|_| Gather::new()).collect();
    let mut tmp = [vec![0.0; GATHER], vec![0.0; GATHER], vec![0.0; GATHER]];
    let mut albedo: [Vec<f32>; 3] = Default::default();
    // The lazily prepared Phong triangles of this range, and where each is.
    let lighting = scene.lighting();
    let mut cache = vec![HIDDEN; scene.mesh.triangles.len()];
    let mut phongs = Vec::new();
    let tris = &vis.triangle[..end];
    let mut i = base;
    while i < end {
        let t = tris[i];
        let mut e = i + 1;
        while e < end && e - i < GATHER && tris[e] == t {
            e += 1;
        }
        let (s, n) = (i, e - i);
        i = e;
        if t == EMPTY {
            continue;
        }
        let k = scene.material_of[t as usize] as usize;
        let textured = scene.textured[k];
        let bary = Soa3 { x: &vis.bary[0][s..e], y: &vis.bary[1][s..e], z: &vis.bary[2][s..e] };
        let slot = choice.slot[t as usize];
        let prepared = if slot == LAZY {
            let c = &mut cache[t as usize];
            if *c == HIDDEN {
                *c = phongs.len() as u32;
                phongs.push(Prepared::Phong(PhongShading::new(
                    &lighting,
                    &scene.materials[k],
                    &scene.triangle(t as usize),
                )));
            }
            &phongs[*c as usize]
        } else {
            &choice.prepared[slot as usize]
        };
        match prepared {
            Prepared::Phong(p) => {
                let g = &mut gathers[k];
                if g.len + n > GATHER {
                    g.flush(&scenes[k], textured, &mut tmp, &mut planes);
                }
                let o = g.len;
                let [nx, ny, nz] = &mut g.normals;
                let [px, py, pz] = &mut g.positions;
                let normals = Soa3Mut { x: &mut nx[o..o + n], y: &mut ny[o..o + n], z: &mut nz[o..o + n] };
                let positions = Soa3Mut { x: &mut px[o..o + n], y: &mut py[o..o + n], z: &mut pz[o..o + n] };
                p.interpolate(bary, normals, Some(positions)).unwrap();
                if textured {
                    for j in o..o + n {
                        let texel = scene.texture.index(Vec3::new(px[j], py[j], pz[j]));
                        for (a, tex) in g.albedo.iter_mut().zip(&scene.texture.texels) {
                            a[j] = tex[texel];
                        }
                    }
                }
                g.pixels.extend((s - base) as u32..(e - base) as u32);
                g.len += n;
            }
            cheap => {
                let mut span = Span::new(bary);
                if textured {
                    let tri = scene.triangle(t as usize);
                    for c in &mut albedo {
                        c.clear();
                    }
                    for j in 0..n {
                        let texel = scene.texture.index(tri.position_at(Vec3::new(bary.x[j], bary.y[j], bary.z[j])));
                        for (a, tex) in albedo.iter_mut().zip(&scene.texture.texels) {
                            a.push(tex[texel]);
                        }
                    }
                    span = span.with_diffuse(SoaRgb { r: &albedo[0], g: &albedo[1], b: &albedo[2] });
                }
                let [r, g, b] = &mut planes;
                let (a, z) = (s - base, e - base);
                cheap
                    .shade_span_with(&scenes[k], span, SoaRgbMut { r: &mut r[a..z], g: &mut g[a..z], b: &mut b[a..z] })
                    .unwrap();
            }
        }
    }
    for (k, g) in gathers.iter_mut().enumerate() {
        if g.len > 0 {
            g.flush(&scenes[k], scene.textured[k], &mut tmp, &mut planes);
        }
    }
}

/// One prepared scene per material (Phong shading's batch calls read it).
fn prepare_scenes<'a>(scene: &Scene, lighting: &Lighting<'a>) -> Vec<PreparedScene<'a>> {
    scene.materials.iter().map(|m| PreparedScene::at(lighting, m, Precision::Srgb8)).collect()
}

fn background(pixels: usize) -> [Vec<f32>; 3] {
    [vec![BACKGROUND.r; pixels], vec![BACKGROUND.g; pixels], vec![BACKGROUND.b; pixels]]
}

/// Path (b), single-threaded: returns the bytes, the scheme counts and how many triangles
/// the chooser was asked about (those covering at least `choose_from` pixels:
/// [`CHOOSE_FROM`], or 0 to ask for every visible triangle).
pub fn crate_path(
    scene: &Scene,
    vis: &Visibility,
    stages: &mut Stages,
    choose_from: u32,
) -> (Vec<u8>, [usize; 3], usize) {
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    let t0 = Instant::now();
    let count = count(scene, vis);
    let t1 = Instant::now();
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    let choice = choose(&count, choose_from, |asked| {
        asked.iter().map(|&t| choose_one(scene, &lighting, &tolerances, t)).collect()
    });
    let t2 = Instant::now();
    let scenes = prepare_scenes(scene, &lighting);
    let mut planes = background(pixels);
    {
        let [r, g, b] = &mut planes;
        shade_pixels(scene, vis, &choice, &scenes, 0, [r, g, b]);
    }
    let t3 = Instant::now();
    let mut out = vec![0; pixels * 3];
    encode_planes([&planes[0], &planes[1], &planes[2]], &mut out);
    let t4 = Instant::now();
    *stages = Stages { raster: stages.raster, group: t1 - t0, choose: t2 - t1, shade: t3 - t2, encode: t4 - t3 };
    (out, choice.schemes, choice.asked)
}

/// Path (b) with `rayon`: choose, shade and encode on every core, the image cut into eight
/// bands that each gather their own samples (the count is serial).
#[cfg(feature = "rayon")]
pub fn crate_path_par(
    scene: &Scene,
    vis: &Visibility,
    stages: &mut Stages,
    choose_from: u32,
) -> (Vec<u8>, [usize; 3], usize) {
    use rayon::prelude::*;
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    let t0 = Instant::now();
    let count = count(scene, vis);
    let t1 = Instant::now();
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    let choice = choose(&count, choose_from, |asked| {
        asked.par_iter().map(|&t| choose_one(scene, &lighting, &tolerances, t)).collect()
    });
    let t2 = Instant::now();
    let scenes = prepare_scenes(scene, &lighting);
    let mut planes = background(pixels);
    // Eight bands: enough for rayon to balance two to four threads, few enough that each
    // band's lazily prepared triangles (a cache per band) are rarely prepared twice.
    let band = pixels.div_ceil(8).max(1);
    {
        let [r, g, b] = &mut planes;
        let bands = r.par_chunks_mut(band).zip(g.par_chunks_mut(band)).zip(b.par_chunks_mut(band));
        bands.enumerate().for_each(|(i, ((r, g), b))| shade_pixels(scene, vis, &choice, &scenes, i * band, [r, g, b]));
    }
    let t3 = Instant::now();
    let mut out = vec![0; pixels * 3];
    out.par_chunks_mut(band * 3).enumerate().for_each(|(i, bytes)| {
        let s = i * band;
        let e = s + bytes.len() / 3;
        encode_planes([&planes[0][s..e], &planes[1][s..e], &planes[2][s..e]], bytes);
    });
    let t4 = Instant::now();
    *stages = Stages { raster: stages.raster, group: t1 - t0, choose: t2 - t1, shade: t3 - t2, encode: t4 - t3 };
    (out, choice.schemes, choice.asked)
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
