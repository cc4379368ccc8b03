//! A camera and a triangle rasteriser: clip-space transform, back-face culling, a depth
//! buffer, and perspective-correct barycentric coordinates handed to a per-pixel callback.
//!
//! The maths, per triangle with clip-space corners `cᵢ = (xᵢ, yᵢ, zᵢ, wᵢ)`:
//! 1. perspective divide: NDC `(xᵢ/wᵢ, yᵢ/wᵢ, zᵢ/wᵢ)`, then the viewport maps x, y to pixels;
//! 2. edge functions `eᵢ(p)`, twice the signed area of the sub-triangle opposite corner i;
//!    `p` is inside when all three have the sign of the whole area;
//! 3. screen-space barycentrics `λᵢ = eᵢ / area` are affine in screen space, and so is
//!    `z/w`: depth is interpolated with them directly;
//! 4. attributes are affine in *world* space, not screen space: the perspective-correct
//!    weights are `bᵢ = (λᵢ / wᵢ) / Σⱼ (λⱼ / wⱼ)` (interpolate `1/w` and `a/w`, divide).
//!
//! The callback gets `bᵢ` and interpolates whatever it needs (positions, normals, colours).
//! There is no near-plane clipping: keep the meshes in front of the camera.

use super::canvas::Canvas;
use super::mesh::Mesh;
use glam::{Mat4, Vec3, Vec4, Vec4Swizzles};
use phong::Rgb;

/// A perspective camera: where it is and its view-projection matrix.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    pub eye: Vec3,
    pub view_projection: Mat4,
}

impl Camera {
    /// A camera at `eye` looking at `target` (+y up), vertical field of view `fov_y`
    /// in radians, for an image of aspect ratio `aspect` = width / height.
    pub fn look_at(eye: Vec3, target: Vec3, fov_y: f32, aspect: f32) -> Camera {
        // Right-handed, y up; NDC as in DirectX/WebGPU: y up, depth z/w in [0, 1].
        let view = glam::camera::rh::view::look_at_mat4(eye, target, Vec3::Y);
        let projection = glam::camera::rh::proj::directx::perspective(fov_y, aspect, 0.1, 100.0);
        Camera { eye, view_projection: projection * view }
    }
}

/// What the callback learns about one covered pixel.
#[derive(Clone, Copy, Debug)]
pub struct Fragment {
    /// The triangle's index in the mesh.
    pub triangle: usize,
    /// Perspective-correct barycentric weights of the triangle's three corners (sum 1).
    pub bary: Vec3,
}

/// A colour target with its depth buffer.
#[derive(Clone, Debug)]
pub struct Target {
    pub color: Canvas,
    depth: Vec<f32>,
}

impl Target {
    /// A `width × height` target cleared to `background`, depth at the far plane.
    pub fn new(width: u32, height: u32, background: Rgb) -> Target {
        Target { color: Canvas::new(width, height, background), depth: vec![f32::INFINITY; (width * height) as usize] }
    }
}

/// Twice the signed area of triangle (a, b, p): positive when counter-clockwise.
fn edge(a: Vec3, b: Vec3, p: Vec3) -> f32 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

/// Rasterises every front-facing triangle of `mesh`, calling `shade` for each pixel that
/// passes the depth test, and stores the colour it returns.
pub fn draw_mesh(target: &mut Target, camera: &Camera, mesh: &Mesh, mut shade: impl FnMut(Fragment) -> Rgb) {
    let (w, h) = (target.color.width, target.color.height);
    let clip: Vec<Vec4> = mesh.positions.iter().map(|p| camera.view_projection * p.extend(1.0)).collect();
    // Screen space with y up (so counter-clockwise stays counter-clockwise): pixel row
    // `py` has its centre at y = h − py − 0.5. z holds NDC depth z/w, in [0, 1].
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
            continue; // behind the eye: no clipping here
        }
        let (s0, s1, s2) = (screen[i0], screen[i1], screen[i2]);
        let area = edge(s0, s1, s2);
        if area <= 0.0 {
            continue; // back-facing (clockwise on screen) or degenerate
        }
        let inv_w = Vec3::new(1.0 / clip[i0].w, 1.0 / clip[i1].w, 1.0 / clip[i2].w);
        // Pixel bounding box (column range, and row range in y-up coordinates).
        let min = s0.min(s1).min(s2);
        let max = s0.max(s1).max(s2);
        let x0 = min.x.floor().max(0.0) as u32;
        let x1 = (max.x.ceil() as i64).clamp(0, w as i64) as u32;
        let y0 = min.y.floor().max(0.0) as u32;
        let y1 = (max.y.ceil() as i64).clamp(0, h as i64) as u32;
        for yu in y0..y1 {
            let py = h - 1 - yu; // the image row whose centre is at y = yu + 0.5
            for px in x0..x1 {
                let p = Vec3::new(px as f32 + 0.5, yu as f32 + 0.5, 0.0);
                let e = Vec3::new(edge(s1, s2, p), edge(s2, s0, p), edge(s0, s1, p));
                // Inside, edges included (shared edges may be drawn twice; the depth
                // test keeps the first, which is enough for these images).
                if e.x < 0.0 || e.y < 0.0 || e.z < 0.0 {
                    continue;
                }
                let lambda = e / area;
                let z = lambda.dot(Vec3::new(s0.z, s1.z, s2.z));
                let i = (py * w + px) as usize;
                if !(0.0..=1.0).contains(&z) || z >= target.depth[i] {
                    continue;
                }
                target.depth[i] = z;
                let weighted = lambda * inv_w;
                let bary = weighted / (weighted.x + weighted.y + weighted.z);
                let c = shade(Fragment { triangle: t, bary });
                target.color.set(px, py, c);
            }
        }
    }
}

/// Interpolates three per-corner values with barycentric weights.
pub fn lerp3(bary: Vec3, [a, b, c]: [Vec3; 3]) -> Vec3 {
    bary.x * a + bary.y * b + bary.z * c
}
