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
//! - (b) the crate's path: the visibility buffer cut into runs of one triangle and the
//!   pixels each triangle covers counted ([`scan`], the `group` stage); per visible triangle
//!   [`Scheme::cheapest`] where it can pay (from [`CHOOSE_FROM`] pixels; smaller triangles
//!   are Phong-shaded) and [`Scheme::prepare`] (choose); one [`PreparedScene`] per
//!   material; each Phong run's triangle and weights gathered into its material's buffer,
//!   and per [`GATHER`] samples one pass of [`PhongTriangle::interpolate_many`] over the
//!   scene's table (prepared once, with the scene), the floor's texels looked up, one batch
//!   call (`Precision::Srgb8`; the texels as per-sample albedo), the batch sRGB encoder
//!   [`srgb::encode_rgb8`] and a copy of each sample's bytes to its pixel; flat and Gouraud
//!   runs as spans. The encoder runs inside the shade stage, per flush; its time is
//!   measured there and reported as the `encode` stage.
//!
//! Both paths keep their buffers from frame to frame ([`NaiveFrame`], [`CrateFrame`]), as a
//! renderer keeps its framebuffer.

use super::mesh::{self, Mesh};
use super::raster::Camera;
use super::visibility::{self, EMPTY, Visibility};
use glam::Vec3;
use phong::batch::{PreparedScene, Samples, Soa3, Soa3Mut, SoaRgb, SoaRgbMut};
use phong::power::Precision;
use phong::shading::{PhongTriangle, Prepared, Scheme, Span, Triangle};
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
    /// Row-major `[r, g, b, 0]` per texel: one 16-byte load per lookup, within one cache
    /// line.
    texels: Vec<[f32; 4]>,
}

impl Texture {
    /// 512 × 512 texels: 4 × 4 tiles in two tones with darker grout, a little per-tile
    /// variation.
    pub fn tiles() -> Texture {
        let size = 512;
        let mut texels = vec![[0.0; 4]; size * size];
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
                texels[y * size + x] = [c.r, c.g, c.b, 0.0];
            }
        }
        Texture { size, texels }
    }

    /// The texel index under world position `p`: texel `(⌊u·size⌋ mod size, ⌊v·size⌋ mod
    /// size)`, repeating.
    ///
    /// Both paths use it. `size` is a power of two, so `mod size` is a mask. `⌊·⌋` is
    /// written without a float-to-integer conversion (a default x86-64 build has no
    /// rounding instruction, and Rust's saturating `as` keeps a loop of lookups scalar):
    /// adding `1.5·2²³` rounds `x` (|x| < 2²²) to the nearest integer, held in the low
    /// mantissa bits of the sum (`2²² + round(x)`, which is `round(x)` mod `size`); one is
    /// taken off where that rounded up. Float adds, a compare and integer masks: the loop
    /// over a gather's samples vectorises.
    pub fn index(&self, p: Vec3) -> usize {
        let n = self.size as f32;
        let mask = self.size as u32 - 1;
        let texel = |x: f32| {
            const MAGIC: f32 = 12_582_912.0; // 1.5·2²³
            let t = x + MAGIC;
            let down = u32::from(t - MAGIC > x);
            t.to_bits().wrapping_sub(down) & mask
        };
        let (x, y) = (texel(p.x * 0.5 * n), texel(p.z * 0.5 * n));
        ((y << self.size.trailing_zeros()) | x) as usize
    }

    pub fn sample(&self, p: Vec3) -> Rgb {
        let [r, g, b, _] = self.texels[self.index(p)];
        Rgb::new(r, g, b)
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
    /// Every triangle prepared for Phong shading ([`PhongTriangle::new`]), once when the
    /// scene is built, as a renderer prepares (uploads) its mesh: path (b) reads its
    /// normals and positions from here.
    pub table: Vec<PhongTriangle>,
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
    let table = (0..mesh.triangles.len())
        .map(|t| {
            let (p, n) = mesh.corners(t);
            PhongTriangle::new(&Triangle::new(p, n))
        })
        .collect();
    let eye = Vec3::new(0.0, 6.5, 10.5);
    Scene { mesh, material_of, materials, textured, texture: Texture::tiles(), lights, eye, table }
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

/// Path (a)'s frame buffers, kept from frame to frame (a renderer reuses its framebuffer;
/// path (b) keeps its buffers too, so neither pays the page faults of fresh ones).
#[derive(Default)]
pub struct NaiveFrame {
    linear: Vec<Rgb>,
    /// The last frame's bytes, `[r, g, b, ...]`.
    pub out: Vec<u8>,
}

/// Path (a): per pixel, exact Phong shading with `Lighting::shade`, then `Srgb8::from_linear`,
/// into `frame.out`.
pub fn naive(scene: &Scene, vis: &Visibility, stages: &mut Stages, frame: &mut NaiveFrame) {
    let lighting = scene.lighting();
    let n = vis.triangle.len();
    let t0 = Instant::now();
    frame.linear.resize(n, BACKGROUND);
    for (i, c) in frame.linear.iter_mut().enumerate() {
        let t = vis.triangle[i];
        if t == EMPTY {
            *c = BACKGROUND;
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
    frame.out.resize(n * 3, 0);
    for (px, &c) in frame.out.chunks_exact_mut(3).zip(&frame.linear) {
        px.copy_from_slice(&<[u8; 3]>::from(Srgb8::from_linear(c)));
    }
    let t2 = Instant::now();
    stages.shade = t1 - t0;
    stages.encode = t2 - t1;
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

/// Samples gathered per material before one batch call: 1024 samples of weights,
/// normals, positions and albedo are 52 KiB, so the six materials' buffers stay in L2;
/// on a prepared scene a call's set-up is small beside 1024 samples.
pub const GATHER: usize = 1024;

/// The slack past [`GATHER`] in a gather buffer: a run of up to this many samples is
/// copied as one block of this many (a few vector moves, no loop), the part past the
/// run's end overwritten by the next run (see [`Gather::push`]).
const BLOCK: usize = 32;

/// A run of consecutive pixels of one triangle (or of none: [`EMPTY`]).
#[derive(Clone, Copy, Debug)]
pub struct Run {
    pub start: u32,
    pub len: u32,
    pub triangle: u32,
}

/// Which triangles are visible and how each is shaded (rebuilt every frame, in buffers
/// kept from frame to frame).
pub struct Choice<'a> {
    /// Per triangle: its index in `prepared`, [`PHONG`] if it is Phong-shaded without
    /// asking, or [`HIDDEN`] if it covers no pixel.
    pub slot: Vec<u32>,
    /// The triangles [`Scheme::cheapest`] was asked about, prepared.
    pub prepared: Vec<Prepared<'a>>,
    /// How many visible triangles are shaded by each scheme: flat, Gouraud, Phong.
    pub schemes: [usize; 3],
    /// How many of them [`Scheme::cheapest`] was asked about (the rest cover fewer
    /// pixels than the threshold, [`CHOOSE_FROM`] by default).
    pub asked: usize,
    /// The triangles asked about (scratch).
    asking: Vec<usize>,
}

/// [`Choice::slot`] of a triangle covering no pixel.
pub const HIDDEN: u32 = u32::MAX;
/// [`Choice::slot`] of a triangle Phong-shaded without asking the chooser.
pub const PHONG: u32 = u32::MAX - 1;

/// Cuts the visibility buffer into runs of one triangle (also where a band of `band`
/// pixels starts, so that each band's runs are its own) and counts the pixels each
/// triangle covers. The runs' boundaries are found 64 pixels at a time as bits (a vector
/// compare): a scan for the end of each run would mispredict a branch per run.
pub fn scan(vis: &Visibility, band: usize, runs: &mut Vec<Run>, count: &mut [u32]) {
    runs.clear();
    count.fill(0);
    let tris = &vis.triangle;
    let len = tris.len();
    let band = band.max(1);
    let mut push = |start: usize, end: usize| {
        let triangle = tris[start];
        runs.push(Run { start: start as u32, len: (end - start) as u32, triangle });
        if let Some(c) = count.get_mut(triangle as usize) {
            *c += (end - start) as u32;
        }
    };
    let mut start = 0;
    let mut base = 0;
    while base < len {
        let mut mask = 0u64;
        if let Some(before) = base.checked_sub(1).and_then(|b| tris[b..].first_chunk::<64>())
            && let Some(here) = tris[base..].first_chunk::<64>()
        {
            for j in 0..64 {
                mask |= u64::from(before[j] != here[j]) << j;
            }
        } else {
            for (j, i) in (base..len.min(base + 64)).enumerate() {
                mask |= u64::from(i > 0 && tris[i - 1] != tris[i]) << j;
            }
        }
        // Band starts (rare: a short loop).
        let mut b = base.div_ceil(band) * band;
        while b < base + 64 && b < len {
            if b > 0 {
                mask |= 1 << (b - base);
            }
            b += band;
        }
        while mask != 0 {
            let end = base + mask.trailing_zeros() as usize;
            mask &= mask - 1;
            push(start, end);
            start = end;
        }
        base += 64;
    }
    if start < len {
        push(start, len);
    }
}

/// How many runs of consecutive pixels of one triangle the visibility buffer holds
/// (empty pixels not counted).
pub fn runs(vis: &Visibility) -> usize {
    let t = &vis.triangle;
    (0..t.len()).filter(|&i| t[i] != EMPTY && (i == 0 || t[i - 1] != t[i])).count()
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
/// are [`PHONG`].
fn choose<'a>(
    count: &[u32],
    from: u32,
    choice: &mut Choice<'a>,
    prepare: impl FnOnce(&[usize], &mut Vec<Prepared<'a>>),
) {
    choice.slot.clear();
    choice.asking.clear();
    let mut lazy = 0;
    for (t, &c) in count.iter().enumerate() {
        choice.slot.push(if c >= from.max(1) {
            choice.asking.push(t);
            choice.asking.len() as u32 - 1
        } else if c > 0 {
            lazy += 1;
            PHONG
        } else {
            HIDDEN
        });
    }
    choice.prepared.clear();
    prepare(&choice.asking, &mut choice.prepared);
    choice.schemes = [0, 0, lazy];
    for p in &choice.prepared {
        choice.schemes[p.scheme() as usize] += 1;
    }
    choice.asked = choice.asking.len();
}

/// One material's gathered samples: per sample its triangle and weights (copied from the
/// visibility buffer), then the normals, positions and albedo interpolated from them, and
/// the runs of pixels the shaded samples go to.
struct Gather {
    ids: Vec<u32>,
    bary: [Vec<f32>; 3],
    normals: [Vec<f32>; 3],
    positions: [Vec<f32>; 3],
    albedo: [Vec<f32>; 3],
    /// The texel index of each sample of a textured material.
    texels: Vec<u32>,
    len: usize,
    /// The pixel (relative to the band's first) each sample goes to.
    pixels: Vec<u32>,
}

impl Gather {
    fn new() -> Gather {
        let v = || [vec![0.0; GATHER + BLOCK], vec![0.0; GATHER + BLOCK], vec![0.0; GATHER + BLOCK]];
        Gather {
            ids: vec![0; GATHER + BLOCK],
            bary: v(),
            normals: v(),
            positions: v(),
            albedo: v(),
            texels: vec![0; GATHER],
            len: 0,
            pixels: vec![0; GATHER + BLOCK],
        }
    }

    /// Appends pixels `s..s + n` (all of triangle `t`; `n ≤ GATHER − len`): their
    /// triangle, weights and pixel index. A run of up to [`BLOCK`] pixels is copied as one
    /// block of [`BLOCK`] (where the visibility buffer has that many left): the part past
    /// the run lands in the slack or is overwritten by the next run.
    fn push(&mut self, vis: &Visibility, t: u32, s: usize, n: usize, base: usize) {
        let o = self.len;
        let first = (s - base) as u32;
        if n <= BLOCK && s + BLOCK <= vis.triangle.len() {
            // Constant lengths: vector moves, no `memcpy` call.
            self.ids[o..o + BLOCK].fill(t);
            for (dst, src) in self.bary.iter_mut().zip(&vis.bary) {
                dst[o..o + BLOCK].copy_from_slice(&src[s..s + BLOCK]);
            }
            for (p, i) in self.pixels[o..o + BLOCK].iter_mut().zip(first..) {
                *p = i;
            }
        } else {
            self.ids[o..o + n].fill(t);
            for (dst, src) in self.bary.iter_mut().zip(&vis.bary) {
                dst[o..o + n].copy_from_slice(&src[s..s + n]);
            }
            for (p, i) in self.pixels[o..o + n].iter_mut().zip(first..) {
                *p = i;
            }
        }
        self.len += n;
    }

    /// Interpolates the gathered samples ([`PhongTriangle::interpolate_many`]), looks up
    /// their texels if the material is textured, shades them in one batch call, encodes
    /// them ([`srgb::encode_rgb8`]) and copies each run's bytes to its pixels.
    fn flush(&mut self, scene: &Scene, k: usize, prepared: &PreparedScene<'_>, out: &mut Out<'_>) {
        let n = self.len;
        let textured = scene.textured[k];
        {
            let [nx, ny, nz] = &mut self.normals;
            let [px, py, pz] = &mut self.positions;
            let positions = (textured || prepared.needs_positions()).then(|| Soa3Mut {
                x: &mut px[..n],
                y: &mut py[..n],
                z: &mut pz[..n],
            });
            let normals = Soa3Mut { x: &mut nx[..n], y: &mut ny[..n], z: &mut nz[..n] };
            PhongTriangle::interpolate_many(&scene.table, &self.ids[..n], soa(&self.bary, n), normals, positions)
                .unwrap();
        }
        let mut samples = Samples::new(soa(&self.normals, n));
        if prepared.needs_positions() {
            samples = samples.with_positions(soa(&self.positions, n));
        }
        if textured {
            // The texel indices first (a loop the compiler vectorises), then the lookups.
            let [px, py, pz] = &self.positions;
            let texels = &mut self.texels[..n];
            for (((i, &x), &y), &z) in texels.iter_mut().zip(&px[..n]).zip(&py[..n]).zip(&pz[..n]) {
                *i = scene.texture.index(Vec3::new(x, y, z)) as u32;
            }
            let [ar, ag, ab] = &mut self.albedo;
            let albedo = ar[..n].iter_mut().zip(&mut ag[..n]).zip(&mut ab[..n]);
            for (((r, g), b), &i) in albedo.zip(&*texels) {
                let [tr, tg, tb, _] = scene.texture.texels[i as usize];
                (*r, *g, *b) = (tr, tg, tb);
            }
            samples = samples.with_diffuse(SoaRgb { r: &ar[..n], g: &ag[..n], b: &ab[..n] });
        }
        let [r, g, b] = &mut out.rgb;
        prepared.shade(samples, SoaRgbMut { r: &mut r[..n], g: &mut g[..n], b: &mut b[..n] }).unwrap();
        let t = Instant::now();
        srgb::encode_rgb8(&r[..n], &g[..n], &b[..n], &mut out.bytes[..n * 3]).unwrap();
        out.encode += t.elapsed();
        // Pixel by pixel: runs average 6 pixels, too short for `memcpy`.
        for (&p, px) in self.pixels[..n].iter().zip(out.bytes[..n * 3].chunks_exact(3)) {
            let p = p as usize * 3;
            out.pixels[p..p + 3].copy_from_slice(px);
        }
        self.len = 0;
    }
}

/// The first `n` samples of three planes.
fn soa(v: &[Vec<f32>; 3], n: usize) -> Soa3<'_> {
    Soa3 { x: &v[0][..n], y: &v[1][..n], z: &v[2][..n] }
}

/// Where a band's shaded samples go: the batch's linear output and its bytes (one
/// gather's worth), the band's pixels, and the time spent encoding.
struct Out<'a> {
    rgb: [Vec<f32>; 3],
    bytes: Vec<u8>,
    pixels: &'a mut [u8],
    encode: Duration,
}

/// One band's (one thread's) shading state, kept from frame to frame.
pub struct Band {
    gathers: Vec<Gather>,
    rgb: [Vec<f32>; 3],
    bytes: Vec<u8>,
    /// Texels of a flat- or Gouraud-shaded run.
    albedo: [Vec<f32>; 3],
}

impl Band {
    fn new(materials: usize) -> Band {
        Band {
            gathers: (0..materials).map(|_| Gather::new()).collect(),
            rgb: [vec![0.0; GATHER], vec![0.0; GATHER], vec![0.0; GATHER]],
            bytes: vec![0; GATHER * 3],
            albedo: Default::default(),
        }
    }
}

/// Shades the pixels `base..base + pixels.len() / 3` into `pixels` (RGB8): the visibility
/// buffer is cut into runs of consecutive pixels of one triangle; an empty run gets the
/// background's bytes, a Phong-shaded run is gathered into its material's buffer (each
/// full buffer interpolated, shaded, encoded and copied out by [`Gather::flush`]), a flat
/// or Gouraud run is shaded as a span and encoded directly. Returns the time spent
/// encoding.
#[allow(clippy::too_many_arguments, reason = "the frame's read-only state and one band's buffers, passed through")]
fn shade_pixels(
    scene: &Scene,
    vis: &Visibility,
    choice: &Choice<'_>,
    scenes: &[PreparedScene<'_>],
    runs: &[Run],
    base: usize,
    pixels: &mut [u8],
    band: &mut Band,
) -> Duration {
    let background = <[u8; 3]>::from(Srgb8::from_linear(BACKGROUND));
    let mut out = Out {
        rgb: std::mem::take(&mut band.rgb),
        bytes: std::mem::take(&mut band.bytes),
        pixels,
        encode: Duration::ZERO,
    };
    for run in runs {
        let (t, s, n) = (run.triangle, run.start as usize, run.len as usize);
        let e = s + n;
        if t == EMPTY {
            for px in out.pixels[(s - base) * 3..(e - base) * 3].chunks_exact_mut(3) {
                px.copy_from_slice(&background);
            }
            continue;
        }
        let k = scene.material_of[t as usize] as usize;
        let slot = choice.slot[t as usize];
        let cheap = choice.prepared.get(slot as usize).filter(|p| !matches!(p, Prepared::Phong(_)));
        if let Some(cheap) = cheap {
            // Flat or Gouraud: a span, at most one gather's worth at a time.
            for a in (s..e).step_by(GATHER) {
                let z = (a + GATHER).min(e);
                shade_cheap(scene, vis, cheap, &scenes[k], k, t, a, z, &mut band.albedo, &mut out, base);
            }
            continue;
        }
        let mut a = s;
        while a < s + n {
            let g = &mut band.gathers[k];
            if g.len == GATHER {
                g.flush(scene, k, &scenes[k], &mut out);
            }
            let m = (s + n - a).min(GATHER - g.len);
            g.push(vis, t, a, m, base);
            a += m;
        }
    }
    for (k, g) in band.gathers.iter_mut().enumerate() {
        if g.len > 0 {
            g.flush(scene, k, &scenes[k], &mut out);
        }
    }
    (band.rgb, band.bytes) = (out.rgb, out.bytes);
    out.encode
}

/// A flat- or Gouraud-shaded run `s..e` of triangle `t` (at most [`GATHER`] pixels):
/// [`Prepared::shade_span_with`], its texels as per-sample albedo if the material is
/// textured, then encoded straight to its pixels.
#[allow(clippy::too_many_arguments, reason = "one call site, the shading loop's state passed through")]
fn shade_cheap(
    scene: &Scene,
    vis: &Visibility,
    cheap: &Prepared<'_>,
    prepared: &PreparedScene<'_>,
    k: usize,
    t: u32,
    s: usize,
    e: usize,
    albedo: &mut [Vec<f32>; 3],
    out: &mut Out<'_>,
    base: usize,
) {
    let n = e - s;
    let bary = Soa3 { x: &vis.bary[0][s..e], y: &vis.bary[1][s..e], z: &vis.bary[2][s..e] };
    let mut span = Span::new(bary);
    if scene.textured[k] {
        let tri = scene.triangle(t as usize);
        for c in albedo.iter_mut() {
            c.clear();
        }
        for j in 0..n {
            let c = scene.texture.sample(tri.position_at(Vec3::new(bary.x[j], bary.y[j], bary.z[j])));
            for (a, v) in albedo.iter_mut().zip([c.r, c.g, c.b]) {
                a.push(v);
            }
        }
        span = span.with_diffuse(SoaRgb { r: &albedo[0], g: &albedo[1], b: &albedo[2] });
    }
    let [r, g, b] = &mut out.rgb;
    cheap.shade_span_with(prepared, span, SoaRgbMut { r: &mut r[..n], g: &mut g[..n], b: &mut b[..n] }).unwrap();
    let time = Instant::now();
    let (a, z) = ((s - base) * 3, (e - base) * 3);
    srgb::encode_rgb8(&r[..n], &g[..n], &b[..n], &mut out.pixels[a..z]).unwrap();
    out.encode += time.elapsed();
}

/// One prepared scene per material (Phong shading's batch calls read it).
fn prepare_scenes<'a>(scene: &Scene, lighting: &Lighting<'a>) -> Vec<PreparedScene<'a>> {
    scene.materials.iter().map(|m| PreparedScene::at(lighting, m, Precision::Srgb8)).collect()
}

/// Path (b)'s buffers, kept from frame to frame as a renderer keeps its framebuffer (and
/// path (a) keeps its own): the pixel counts, the choice, the bands' gather buffers and
/// the output bytes.
pub struct CrateFrame<'a> {
    runs: Vec<Run>,
    count: Vec<u32>,
    choice: Choice<'a>,
    bands: Vec<Band>,
    /// The last frame's bytes, `[r, g, b, ...]`.
    pub out: Vec<u8>,
}

impl CrateFrame<'_> {
    /// Empty buffers, grown on the first frame; `_scene` only ties the frame's prepared
    /// triangles (which borrow the scene's lights) to the scene.
    pub fn new(_scene: &Scene) -> CrateFrame<'_> {
        let choice = Choice { slot: Vec::new(), prepared: Vec::new(), schemes: [0; 3], asked: 0, asking: Vec::new() };
        CrateFrame { runs: Vec::new(), count: Vec::new(), choice, bands: Vec::new(), out: Vec::new() }
    }

    /// How many visible triangles the last frame shaded with each scheme (flat, Gouraud,
    /// Phong), and how many of them the chooser was asked about.
    pub fn schemes(&self) -> ([usize; 3], usize) {
        (self.choice.schemes, self.choice.asked)
    }
}

/// Path (b), single-threaded, into `frame.out`. The chooser is asked about the triangles
/// covering at least `choose_from` pixels ([`CHOOSE_FROM`], or 0 to ask for every
/// visible triangle).
pub fn crate_path<'a>(
    scene: &'a Scene,
    vis: &Visibility,
    stages: &mut Stages,
    choose_from: u32,
    frame: &mut CrateFrame<'a>,
) {
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    let t0 = Instant::now();
    frame.count.resize(scene.mesh.triangles.len(), 0);
    scan(vis, pixels, &mut frame.runs, &mut frame.count);
    let t1 = Instant::now();
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    choose(&frame.count, choose_from, &mut frame.choice, |asked, into| {
        into.extend(asked.iter().map(|&t| choose_one(scene, &lighting, &tolerances, t)));
    });
    let t2 = Instant::now();
    let scenes = prepare_scenes(scene, &lighting);
    frame.out.resize(pixels * 3, 0);
    if frame.bands.is_empty() {
        frame.bands.push(Band::new(scene.materials.len()));
    }
    let encode = shade_pixels(scene, vis, &frame.choice, &scenes, &frame.runs, 0, &mut frame.out, &mut frame.bands[0]);
    let t3 = Instant::now();
    *stages = Stages { raster: stages.raster, group: t1 - t0, choose: t2 - t1, shade: t3 - t2 - encode, encode };
}

/// Path (b) with `rayon`, into `frame.out`: choose and shade on every core, the image cut
/// into eight bands that each gather their own samples (the count is serial). The encode
/// runs inside the bands: its column is the encoder's time summed over the bands and
/// divided by the thread count, and the shade column the rest of the bands' wall time.
#[cfg(feature = "rayon")]
pub fn crate_path_par<'a>(
    scene: &'a Scene,
    vis: &Visibility,
    stages: &mut Stages,
    choose_from: u32,
    frame: &mut CrateFrame<'a>,
) {
    use rayon::prelude::*;
    let lighting = scene.lighting();
    let pixels = vis.triangle.len();
    // Eight bands: enough for rayon to balance two to four threads.
    const BANDS: usize = 8;
    let band = pixels.div_ceil(BANDS).max(1);
    let t0 = Instant::now();
    frame.count.resize(scene.mesh.triangles.len(), 0);
    scan(vis, band, &mut frame.runs, &mut frame.count);
    let t1 = Instant::now();
    let tolerances: Vec<f32> = scene.materials.iter().map(tolerance).collect();
    choose(&frame.count, choose_from, &mut frame.choice, |asked, into| {
        asked.par_iter().map(|&t| choose_one(scene, &lighting, &tolerances, t)).collect_into_vec(into);
    });
    let t2 = Instant::now();
    let scenes = prepare_scenes(scene, &lighting);
    frame.out.resize(pixels * 3, 0);
    frame.bands.resize_with(BANDS, || Band::new(scene.materials.len()));
    let (choice, runs) = (&frame.choice, &frame.runs);
    let encode: Duration = frame
        .out
        .par_chunks_mut(band * 3)
        .zip(frame.bands.par_iter_mut())
        .enumerate()
        .map(|(i, (bytes, state))| {
            // The band's runs (the scan cut runs where bands start).
            let (a, z) = (i * band, (i + 1) * band);
            let from = runs.partition_point(|r| (r.start as usize) < a);
            let to = runs.partition_point(|r| (r.start as usize) < z);
            shade_pixels(scene, vis, choice, &scenes, &runs[from..to], a, bytes, state)
        })
        .sum();
    let t3 = Instant::now();
    let encode = encode / rayon::current_num_threads() as u32;
    *stages = Stages {
        raster: stages.raster,
        group: t1 - t0,
        choose: t2 - t1,
        shade: (t3 - t2).saturating_sub(encode),
        encode,
    };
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
