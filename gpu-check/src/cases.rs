//! The cases: random scenes and the edges the model has to get right, each with the
//! layout the shader reads and the CPU's f32 results to compare with.

use glam::Vec3;
use phong::reflection::{blinn_phong, lambert, phong};
use phong::{GpuMaterial, GpuViewer, Light, Lighting, Lobe, Material, Rgb, ShadeParts, Viewer};
use rand::rngs::SmallRng;
use rand::{RngExt, SeedableRng};

/// What a case is built to exercise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Category {
    /// Random unit vectors, lights (directional, point, spot), viewers and materials.
    Random,
    /// `N·L` at or within a few ulp of 0 (the gate).
    Grazing,
    /// `L ≈ −V`, down to `L = −V` exactly (Blinn's undefined half vector).
    Opposite,
    /// Shininess 0 (`0⁰ = 1`).
    ShininessZero,
    /// Shininess 10³ to 10⁶, viewer near the mirror direction.
    HugeShininess,
    /// Points on, just inside and just outside a spot cone's edge.
    SpotEdge,
    /// Attenuation coefficients from 1e-30 to 1e10, distances from 1e-8 to 1e8.
    Attenuation,
}

impl Category {
    /// Every category, in table order.
    pub const ALL: [Category; 7] = [
        Category::Random,
        Category::Grazing,
        Category::Opposite,
        Category::ShininessZero,
        Category::HugeShininess,
        Category::SpotEdge,
        Category::Attenuation,
    ];

    /// The row label in docs/gpu.md.
    pub fn label(self) -> &'static str {
        match self {
            Category::Random => "random",
            Category::Grazing => "N·L ≈ 0",
            Category::Opposite => "L ≈ −V",
            Category::ShininessZero => "n = 0",
            Category::HugeShininess => "n = 10³…10⁶",
            Category::SpotEdge => "spot edge",
            Category::Attenuation => "attenuation extremes",
        }
    }
}

/// A case as the shader reads it (`struct Case` in host.wgsl, std430).
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct GpuCase {
    pub n: [f32; 3],
    pub first_light: u32,
    pub l: [f32; 3],
    pub shininess: f32,
    pub v: [f32; 3],
    pub light_count: u32,
    pub p: [f32; 3],
    pub distance: f32,
    pub scene_ambient: [f32; 3],
    pub _pad: f32,
    pub viewer: GpuViewer,
    pub material: GpuMaterial,
}

/// What the shader writes per case (`struct CaseOut` in host.wgsl), read back as f32s.
pub const OUT_FLOATS: usize = 24;

/// One case: the inputs in the crate's types.
#[derive(Clone, Debug)]
pub struct Case {
    pub category: Category,
    /// Inputs of the free terms `lambert(n, l)`, `phong(n, l, v, s)`, `blinn_phong(...)`.
    pub n: Vec3,
    pub l: Vec3,
    pub v: Vec3,
    pub shininess: f32,
    /// Input of the attenuation term: the first light's factor at this distance.
    pub distance: f32,
    /// `shade` at `p` with normal `n`, of the lights `first..first + count`.
    pub p: Vec3,
    pub scene_ambient: Rgb,
    pub viewer: Viewer,
    pub material: Material,
    pub first: usize,
    pub count: usize,
}

/// The CPU's f32 results for a case, in the order of `CaseOut`.
#[derive(Clone, Copy, Debug)]
pub struct Cpu {
    pub lambert: f32,
    pub phong: f32,
    pub blinn: f32,
    pub attenuation: f32,
    pub to_light: Vec3,
    pub factor: f32,
    pub parts: ShadeParts,
    pub total: Rgb,
}

impl Case {
    /// The crate's f32 results.
    pub fn cpu(&self, lights: &[Light]) -> Cpu {
        let own = &lights[self.first..self.first + self.count];
        let scene = Lighting::new(self.scene_ambient, own, self.viewer);
        let incident = own[0].incident(self.p);
        Cpu {
            lambert: lambert(self.n, self.l),
            phong: phong(self.n, self.l, self.v, self.shininess),
            blinn: blinn_phong(self.n, self.l, self.v, self.shininess),
            attenuation: own[0].attenuation().factor(self.distance),
            to_light: incident.to_light,
            factor: incident.factor,
            parts: scene.shade_parts(&self.material, self.p, self.n),
            total: scene.shade(&self.material, self.p, self.n),
        }
    }

    /// The case as the shader reads it.
    pub fn gpu(&self) -> GpuCase {
        GpuCase {
            n: self.n.to_array(),
            first_light: self.first as u32,
            l: self.l.to_array(),
            shininess: self.shininess,
            v: self.v.to_array(),
            light_count: self.count as u32,
            p: self.p.to_array(),
            distance: self.distance,
            scene_ambient: self.scene_ambient.into(),
            _pad: 0.0,
            viewer: GpuViewer::from(self.viewer),
            material: GpuMaterial::from(self.material),
        }
    }
}

/// All cases and the lights they use, `per_category` of each category, from a fixed seed.
pub fn generate(per_category: usize, seed: u64) -> (Vec<Case>, Vec<Light>) {
    let mut g = Gen { rng: SmallRng::seed_from_u64(seed), lights: Vec::new() };
    let mut cases = Vec::with_capacity(per_category * Category::ALL.len());
    for category in Category::ALL {
        for _ in 0..per_category {
            cases.push(g.case(category));
        }
    }
    (cases, g.lights)
}

struct Gen {
    rng: SmallRng,
    lights: Vec<Light>,
}

impl Gen {
    fn uniform(&mut self, lo: f32, hi: f32) -> f32 {
        self.rng.random_range(lo..hi)
    }

    fn log_uniform(&mut self, lo: f32, hi: f32) -> f32 {
        self.rng.random_range(lo.ln()..hi.ln()).exp()
    }

    fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    /// A uniformly distributed unit vector (rejection from the cube).
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0), self.uniform(-1.0, 1.0));
            let l2 = v.length_squared();
            if (1e-4..=1.0).contains(&l2) {
                return v.normalize();
            }
        }
    }

    /// A unit vector within about `max_angle` radians of `axis` (unit).
    fn near(&mut self, axis: Vec3, max_angle: f32) -> Vec3 {
        let t = self.unit().reject_from_normalized(axis).normalize_or_zero();
        let a = if max_angle > 0.0 { self.uniform(0.0, max_angle) } else { 0.0 };
        (axis * a.cos() + t * a.sin()).normalize()
    }

    fn point(&mut self, half: f32) -> Vec3 {
        Vec3::new(self.uniform(-half, half), self.uniform(-half, half), self.uniform(-half, half))
    }

    fn color(&mut self, hi: f32) -> Rgb {
        Rgb::new(self.uniform(0.0, hi), self.uniform(0.0, hi), self.uniform(0.0, hi))
    }

    fn material(&mut self, shininess: f32) -> Material {
        let lobe = if self.chance(0.5) { Lobe::Phong } else { Lobe::BlinnPhong };
        let ks = if self.chance(0.1) { Rgb::BLACK } else { self.color(1.0) };
        let m = Material::builder()
            .ambient(self.color(1.0))
            .diffuse(self.color(1.0))
            .specular(ks)
            .shininess(shininess)
            .build()
            .expect("valid material")
            .with_lobe(lobe);
        if self.chance(0.2) { m.with_emission(self.color(1.0)).expect("valid emission") } else { m }
    }

    fn viewer(&mut self) -> Viewer {
        if self.chance(0.5) {
            Viewer::Infinite(self.unit() * self.log_uniform(1e-3, 1e3))
        } else {
            Viewer::Local(self.point(10.0))
        }
    }

    /// A random light: directional or point, maybe attenuated, maybe a spot aimed near `p`.
    fn light(&mut self, p: Vec3) -> Light {
        let color = self.color(2.0);
        let mut light = if self.chance(0.4) {
            Light::directional(self.unit(), color)
        } else {
            let (kc, kl, kq) = (self.uniform(0.1, 1.0), self.uniform(0.0, 0.5), self.uniform(0.0, 0.5));
            Light::point(self.point(10.0), color).with_attenuation(kc, kl, kq).expect("valid attenuation")
        };
        if self.chance(0.3) {
            let at = match light.source() {
                phong::Source::Point { position } => (p - position).normalize_or(Vec3::NEG_Z),
                phong::Source::Directional { to_light } => -to_light,
            };
            let axis = self.near(at, 0.8);
            let (cutoff, e) = (self.uniform(0.05, 1.5), self.uniform(0.0, 20.0));
            light = light.with_spot(axis, cutoff, e).expect("valid spot");
        }
        light
    }

    fn push(&mut self, lights: impl IntoIterator<Item = Light>) -> (usize, usize) {
        let first = self.lights.len();
        self.lights.extend(lights);
        (first, self.lights.len() - first)
    }

    fn case(&mut self, category: Category) -> Case {
        let p = self.point(2.0);
        let n = self.unit();
        let shininess = if self.chance(0.5) { self.uniform(0.0, 100.0) } else { self.log_uniform(1.0, 500.0) };
        let mut c = Case {
            category,
            n,
            l: self.unit(),
            v: self.unit(),
            shininess,
            distance: self.log_uniform(1e-3, 1e3),
            p,
            scene_ambient: self.color(0.5),
            viewer: Viewer::OPENGL_DEFAULT,
            material: self.material(shininess),
            first: 0,
            count: 0,
        };
        match category {
            Category::Random | Category::ShininessZero => {
                if category == Category::ShininessZero {
                    c.shininess = 0.0;
                    c.material = self.material(0.0);
                }
                c.viewer = self.viewer();
                let k = self.rng.random_range(1..=3);
                let lights: Vec<Light> = (0..k).map(|_| self.light(p)).collect();
                (c.first, c.count) = self.push(lights);
            }
            Category::Grazing => {
                // L = T + ε·N with T ⟂ N: N·L = ε/‖T + εN‖, ε from ±2^-30 to ±2^-10 or 0.
                let t = self.unit().reject_from_normalized(n).normalize();
                let eps = if self.chance(0.2) {
                    0.0
                } else {
                    let k = self.rng.random_range(10..=30);
                    let s = if self.chance(0.5) { 1.0 } else { -1.0 };
                    s * (2.0f32).powi(-k)
                };
                c.l = (t + n * eps).normalize();
                c.viewer = self.viewer();
                let color = self.color(2.0);
                (c.first, c.count) = self.push([Light::directional(c.l, color)]);
            }
            Category::Opposite => {
                // L on the lit side, V = normalize(−L + ε·R), ε from 2^-40 to 2^-5 or 0.
                c.l = self.near(n, 1.4);
                let eps = if self.chance(0.2) { 0.0 } else { (2.0f32).powi(-self.rng.random_range(5..=40)) };
                // ε = 0: V = −L exactly (not renormalised), the undefined half vector itself.
                c.v = if eps == 0.0 { -c.l } else { (-c.l + self.unit() * eps).normalize() };
                c.viewer = Viewer::Infinite(c.v);
                let color = self.color(2.0);
                (c.first, c.count) = self.push([Light::directional(c.l, color)]);
            }
            Category::HugeShininess => {
                c.shininess = self.log_uniform(1e3, 1e6);
                c.material = self.material(c.shininess);
                c.l = self.near(n, 1.4);
                // V near the mirror direction R = 2(N·L)N − L, within 10^-4.5 … 10^-1.5 rad
                // (or exactly on it), where the lobe is neither 0 nor 1.
                let r = (n * (2.0 * n.dot(c.l)) - c.l).normalize();
                let spread = if self.chance(0.1) { 0.0 } else { self.log_uniform(3e-5, 3e-2) };
                c.v = self.near(r, spread);
                c.viewer = Viewer::Infinite(c.v);
                let color = self.color(2.0);
                (c.first, c.count) = self.push([Light::directional(c.l, color)]);
            }
            Category::SpotEdge => {
                // A spot light at q with axis D and cutoff θ; p at angle θ + δ from D seen
                // from q, δ from ±1e-7 to ±1e-3 rad, or 0; the normal faces the light.
                let q = p + self.unit() * self.log_uniform(0.1, 100.0);
                let axis = (p - q).normalize();
                let cutoff = self.uniform(0.02, 1.5);
                let delta = if self.chance(0.2) {
                    0.0
                } else {
                    let s = if self.chance(0.5) { 1.0 } else { -1.0 };
                    s * self.log_uniform(1e-7, 1e-3)
                };
                let t = self.unit().reject_from_normalized(axis).normalize();
                let a = cutoff + delta;
                let dir = axis * a.cos() + t * a.sin(); // from q toward the new p
                let d = (p - q).length();
                let new_p = q + dir * d;
                c.p = new_p;
                c.n = self.near(-dir, 1.2);
                let e = if self.chance(0.3) { 0.0 } else { self.uniform(0.0, 50.0) };
                let light = Light::point(q, self.color(2.0))
                    .with_attenuation(1.0, self.uniform(0.0, 0.1), self.uniform(0.0, 0.01))
                    .expect("valid attenuation")
                    .with_spot(axis, cutoff, e)
                    .expect("valid spot");
                c.viewer = self.viewer();
                (c.first, c.count) = self.push([light]);
            }
            Category::Attenuation => {
                // Coefficients from 1e-30 to 1e10 (or 0), distances from 1e-8 to 1e8, so the
                // denominator spans 1e-30 … 1e26 (inside WGSL's division range, 2^±126).
                let pick = |g: &mut Gen| -> f32 {
                    match g.rng.random_range(0..5) {
                        0 => 0.0,
                        1 => g.log_uniform(1e-30, 1e-10),
                        2 => g.log_uniform(1e-10, 1.0),
                        3 => g.log_uniform(1.0, 1e4),
                        _ => g.log_uniform(1e4, 1e10),
                    }
                };
                let (mut kc, kl, kq) = (pick(self), pick(self), pick(self));
                if kc == 0.0 && kl == 0.0 && kq == 0.0 {
                    kc = 1.0;
                }
                // Pure inverse-distance/-square light (kc = 0) only at distances that keep the
                // denominator ≥ 1e-30.
                if kc == 0.0 {
                    kc = 1e-30;
                }
                let d = self.log_uniform(1e-8, 1e8);
                c.distance = d;
                // The point within d/10 of the origin, so that f32 positions resolve d.
                c.p = self.point(0.1) * d;
                let q = c.p + self.unit() * d;
                c.n = self.near((q - c.p).normalize(), 1.4);
                c.viewer = self.viewer();
                let light = Light::point(q, self.color(2.0)).with_attenuation(kc, kl, kq).expect("valid attenuation");
                (c.first, c.count) = self.push([light]);
            }
        }
        c
    }
}
