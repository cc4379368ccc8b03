//! A visibility buffer: the rasteriser of [`raster`](super::raster) run once for the whole
//! mesh, keeping per pixel only which triangle is in front and its perspective-correct
//! barycentric weights. Shading then happens afterwards, once per visible pixel (deferred
//! shading), by whatever path the caller chooses: per pixel, or per triangle as spans.
//!
//! Same maths as [`raster::draw_mesh`](super::raster::draw_mesh) (edge functions, depth
//! test, `bᵢ = (λᵢ/wᵢ) / Σⱼ λⱼ/wⱼ`); the weights are stored as three planes (structure
//! of arrays), which is what the batch and span paths read.

use super::mesh::Mesh;
use super::raster::Camera;
use glam::{Vec3, Vec4, Vec4Swizzles};

/// No triangle covers this pixel.
pub const EMPTY: u32 = u32::MAX;

/// Per pixel (row-major, top row first): the front triangle and its weights.
#[derive(Clone, Debug)]
pub struct Visibility {
    pub width: u32,
    pub height: u32,
    /// Triangle index, or [`EMPTY`].
    pub triangle: Vec<u32>,
    /// Perspective-correct barycentric weights `w₀`, `w₁`, `w₂` (three planes).
    pub bary: [Vec<f32>; 3],
    depth: Vec<f32>,
}

/// Twice the signed area of triangle (a, b, p): positive when counter-clockwise.
fn edge(a: Vec3, b: Vec3, p: Vec3) -> f32 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

/// Rasterises every front-facing triangle of `mesh` into a `width × height` visibility
/// buffer (no near-plane clipping: keep the mesh in front of the camera).
pub fn rasterise(camera: &Camera, mesh: &Mesh, width: u32, height: u32) -> Visibility {
    let (w, h) = (width, height);
    let count = (w * h) as usize;
    let mut v = Visibility {
        width,
        height,
        triangle: vec![EMPTY; count],
        bary: [vec![0.0; count], vec![0.0; count], vec![0.0; count]],
        depth: vec![f32::INFINITY; count],
    };
    let clip: Vec<Vec4> = mesh.positions.iter().map(|p| camera.view_projection * p.extend(1.0)).collect();
    let screen: Vec<Vec3> = clip
        .iter()
        .map(|c| {
            let ndc = c.xyz() / c.w;
            Vec3::new((ndc.x * 0.5 + 0.5) * w as f32, (ndc.y * 0.5 + 0.5) * h as f32, ndc.z)
        })
        .collect();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let [i0, i1, i2] = tri.map(|i| i as usize);
        if clip[i0].w <= 0.0 || clip[i1].w <= 0.0 || clip[i2].w <= 0.0 {
            continue;
        }
        let (s0, s1, s2) = (screen[i0], screen[i1], screen[i2]);
        let area = edge(s0, s1, s2);
        if area <= 0.0 {
            continue; // back-facing or degenerate
        }
        let inv_w = Vec3::new(1.0 / clip[i0].w, 1.0 / clip[i1].w, 1.0 / clip[i2].w);
        let min = s0.min(s1).min(s2);
        let max = s0.max(s1).max(s2);
        let x0 = min.x.floor().max(0.0) as u32;
        let x1 = (max.x.ceil() as i64).clamp(0, w as i64) as u32;
        let y0 = min.y.floor().max(0.0) as u32;
        let y1 = (max.y.ceil() as i64).clamp(0, h as i64) as u32;
        let depths = Vec3::new(s0.z, s1.z, s2.z);
        for yu in y0..y1 {
            let py = h - 1 - yu;
            for px in x0..x1 {
                let p = Vec3::new(px as f32 + 0.5, yu as f32 + 0.5, 0.0);
                let e = Vec3::new(edge(s1, s2, p), edge(s2, s0, p), edge(s0, s1, p));
                if e.x < 0.0 || e.y < 0.0 || e.z < 0.0 {
                    continue;
                }
                let lambda = e / area;
                let z = lambda.dot(depths);
                let i = (py * w + px) as usize;
                if !(0.0..=1.0).contains(&z) || z >= v.depth[i] {
                    continue;
                }
                v.depth[i] = z;
                let weighted = lambda * inv_w;
                let b = weighted / (weighted.x + weighted.y + weighted.z);
                v.triangle[i] = t as u32;
                (v.bary[0][i], v.bary[1][i], v.bary[2][i]) = (b.x, b.y, b.z);
            }
        }
    }
    v
}
