//! The benchmark scenario shared by `benches/batch.rs`, `benches/kernels.rs` and
//! `examples/tradeoff.rs`, and the driver of the C peer (`benches/c/peer.c`).
//!
//! Scenario (the issue's): one directional light toward (1, 1, 1), infinite viewer on +z,
//! Blinn-Phong, unnormalised normals `N = (u, v, 1)` on a 64 × 64 grid of `u, v ∈ [−1, 1]`,
//! a 4096-sample tile.
//!
//! The "local" scene (issue 11's): the same tile and material, one point light at (1, 2, 3)
//! with attenuation (1, 0.1, 0.01), a local eye at (0, 0, 4), positions `(u, v, 0)` on the
//! z = 0 plane.

#![allow(dead_code, reason = "each bench or example uses part of the shared scenario")]

use glam::Vec3;
use phong::{Light, Material, Rgb, Viewer};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Duration;

/// Samples in one tile.
pub(crate) const TILE: usize = 4096;

/// Normals `(u, v, 1)` for `count` samples, the tile repeated (same formula as the C peer).
pub(crate) fn normals(count: usize) -> [Vec<f32>; 3] {
    let mut n = [Vec::with_capacity(count), Vec::with_capacity(count), Vec::with_capacity(count)];
    for i in 0..count {
        let t = i % TILE;
        n[0].push((t % 64) as f32 / 63.0 * 2.0 - 1.0);
        n[1].push((t / 64 % 64) as f32 / 63.0 * 2.0 - 1.0);
        n[2].push(1.0);
    }
    n
}

/// `count` lights: the first toward (1, 1, 1), the others spread around it.
pub(crate) fn lights(count: usize) -> Vec<Light> {
    (0..count)
        .map(|i| {
            let a = i as f32 * 0.7;
            Light::directional(
                Vec3::new(1.0 + a.cos() * 0.3 * i as f32, 1.0 + a.sin() * 0.3 * i as f32, 1.0),
                Rgb::WHITE,
            )
        })
        .collect()
}

/// The viewer: infinite, on +z.
pub(crate) const VIEWER: Viewer = Viewer::Infinite(Vec3::Z);
/// Scene ambient light.
pub(crate) const AMBIENT: Rgb = Rgb::splat(0.1);

/// The material, with exponent `n`.
pub(crate) fn material(n: f32) -> Material {
    Material::builder()
        .ambient(Rgb::splat(0.2))
        .diffuse(Rgb::new(0.8, 0.1, 0.1))
        .specular(Rgb::splat(0.5))
        .shininess(n)
        .build()
        .unwrap()
}

/// What a user would write without this crate: a scalar Rust loop with `f32::powf`.
pub(crate) fn naive_scalar(n: &[Vec<f32>; 3], out: &mut [Vec<f32>; 3], shininess: f32) {
    let l = Vec3::ONE.normalize();
    let h = (l + Vec3::Z).normalize();
    let (amb, kd, ks) = (0.02_f32, [0.8_f32, 0.1, 0.1], 0.5_f32);
    let [r, g, b] = out;
    for i in 0..n[0].len() {
        let nn = Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
        let ndl = nn.dot(l);
        let (d, s) = if ndl > 0.0 { (ndl, nn.dot(h).clamp(0.0, 1.0).powf(shininess)) } else { (0.0, 0.0) };
        r[i] = amb + kd[0] * d + ks * s;
        g[i] = amb + kd[1] * d + ks * s;
        b[i] = amb + kd[2] * d + ks * s;
    }
}

/// The local scene's point light position.
pub(crate) const LOCAL_LIGHT: Vec3 = Vec3::new(1.0, 2.0, 3.0);
/// The local scene's attenuation `(kc, kl, kq)`: `1/(kc + kl·d + kq·d²)`.
pub(crate) const LOCAL_ATTENUATION: [f32; 3] = [1.0, 0.1, 0.01];
/// The local scene's eye.
pub(crate) const LOCAL_EYE: Vec3 = Vec3::new(0.0, 0.0, 4.0);

/// The local scene's light (white, attenuated).
pub(crate) fn local_lights() -> Vec<Light> {
    let [c, l, q] = LOCAL_ATTENUATION;
    vec![Light::point(LOCAL_LIGHT, Rgb::WHITE).with_attenuation(c, l, q).unwrap()]
}

/// The local scene's viewer.
pub(crate) const LOCAL_VIEWER: Viewer = Viewer::Local(LOCAL_EYE);

/// Positions `(u, v, 0)` for `count` samples, the tile repeated (same formula as the C peer).
pub(crate) fn positions(count: usize) -> [Vec<f32>; 3] {
    let [x, y, mut z] = normals(count);
    z.fill(0.0);
    [x, y, z]
}

/// The local scene as a user would write it without this crate: a scalar glam loop that
/// normalises `N`, `L`, `V` and `H` per sample, attenuates and calls `f32::powf`.
pub(crate) fn naive_local(n: &[Vec<f32>; 3], p: &[Vec<f32>; 3], out: &mut [Vec<f32>; 3], shininess: f32) {
    let (amb, kd, ks) = (0.02_f32, [0.8_f32, 0.1, 0.1], 0.5_f32);
    let [kc, kl, kq] = LOCAL_ATTENUATION;
    let [r, g, b] = out;
    for i in 0..n[0].len() {
        let nn = Vec3::new(n[0][i], n[1][i], n[2][i]).normalize();
        let pp = Vec3::new(p[0][i], p[1][i], p[2][i]);
        let to_light = LOCAL_LIGHT - pp;
        let dist = to_light.length();
        let l = to_light / dist;
        let f = 1.0 / (kc + kl * dist + kq * dist * dist);
        let v = (LOCAL_EYE - pp).normalize();
        let h = (l + v).normalize();
        let ndl = nn.dot(l);
        let (d, s) = if ndl > 0.0 { (ndl, nn.dot(h).clamp(0.0, 1.0).powf(shininess)) } else { (0.0, 0.0) };
        r[i] = amb + f * (kd[0] * d + ks * s);
        g[i] = amb + f * (kd[1] * d + ks * s);
        b[i] = amb + f * (kd[2] * d + ks * s);
    }
}

/// The memory floor: read three floats and write three per sample, no arithmetic.
pub(crate) fn stream_floor(n: &[Vec<f32>; 3], out: &mut [Vec<f32>; 3]) {
    for c in 0..3 {
        for (o, x) in out[c].iter_mut().zip(&n[c]) {
            *o = *x;
        }
    }
}

/// How the C peer is compiled.
pub(crate) const PEER_FLAGS: [&str; 3] = ["-O3", "-ffast-math", "-march=native"];

/// The C peer, running as a child process that times its own loop.
pub(crate) struct Peer {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
}

impl Peer {
    /// Compiles `benches/c/peer.c` with `$CC` (default `cc`) and [`PEER_FLAGS`], and starts it
    /// for `samples` samples of exponent `n` in the uniform scene. `None` (with a message) if
    /// no C compiler works.
    pub(crate) fn start(samples: usize, n: f32) -> Option<Peer> {
        Peer::start_scene(samples, n, "uniform")
    }

    /// As [`Peer::start`], for `scene` `"uniform"` or `"local"` (the local scene above).
    pub(crate) fn start_scene(samples: usize, n: f32, scene: &str) -> Option<Peer> {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
        let exe = target.join("phong-c-peer");
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let status = Command::new(&cc)
            .args(PEER_FLAGS)
            .arg("-o")
            .arg(&exe)
            .arg(root.join("benches/c/peer.c"))
            .arg("-lm")
            .status();
        if !matches!(status, Ok(s) if s.success()) {
            eprintln!("C peer: could not compile with `{cc}` ({status:?}); skipping it");
            return None;
        }
        let mut child = Command::new(&exe)
            .args([samples.to_string(), n.to_string(), TILE.to_string(), scene.to_owned()])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .ok()?;
        let stdin = child.stdin.take()?;
        let stdout = BufReader::new(child.stdout.take()?);
        Some(Peer { child, stdin, stdout })
    }

    /// The peer's own timing of `reps` passes over all its samples.
    pub(crate) fn time(&mut self, reps: u64) -> Duration {
        writeln!(self.stdin, "{reps}").unwrap();
        self.stdin.flush().unwrap();
        let mut line = String::new();
        self.stdout.read_line(&mut line).unwrap();
        Duration::from_nanos(line.trim().parse().unwrap())
    }

    /// One pass of the peer over its `samples` samples, and every sample's RGB (to compare
    /// the peer with the crate's reference before timing it).
    pub(crate) fn outputs(&mut self, samples: usize) -> Vec<[f32; 3]> {
        writeln!(self.stdin, "check").unwrap();
        self.stdin.flush().unwrap();
        (0..samples)
            .map(|_| {
                let mut line = String::new();
                self.stdout.read_line(&mut line).unwrap();
                let v: Vec<f32> = line.split_whitespace().map(|x| x.parse().unwrap()).collect();
                [v[0], v[1], v[2]]
            })
            .collect()
    }

    /// The compiler's version line, for tables.
    pub(crate) fn compiler() -> String {
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        Command::new(&cc)
            .arg("--version")
            .output()
            .ok()
            .and_then(|o| String::from_utf8(o.stdout).ok())
            .and_then(|s| s.lines().next().map(str::to_owned))
            .unwrap_or_else(|| cc.clone())
    }
}

impl Drop for Peer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
