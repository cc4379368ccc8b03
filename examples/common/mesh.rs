//! Triangle meshes: positions, per-vertex normals and index triples, wound
//! counter-clockwise seen from outside; a UV sphere and an icosphere.

use glam::Vec3;
use std::collections::HashMap;

/// An indexed triangle mesh with one normal per vertex.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// The three corner positions and normals of triangle `t`.
    pub fn corners(&self, t: usize) -> ([Vec3; 3], [Vec3; 3]) {
        let [a, b, c] = self.triangles[t].map(|i| i as usize);
        ([self.positions[a], self.positions[b], self.positions[c]], [self.normals[a], self.normals[b], self.normals[c]])
    }

    /// The unit geometric normal of triangle `t` (from its winding).
    pub fn face_normal(&self, t: usize) -> Vec3 {
        let ([a, b, c], _) = self.corners(t);
        (b - a).cross(c - a).normalize_or_zero()
    }

    /// Flips every triangle whose winding does not agree with its vertex normals, so that
    /// back-face culling and the geometric normal are right whatever order built it.
    fn orient_by_normals(mut self) -> Mesh {
        for t in 0..self.triangles.len() {
            let (_, [na, nb, nc]) = self.corners(t);
            if self.face_normal(t).dot(na + nb + nc) < 0.0 {
                self.triangles[t].swap(1, 2);
            }
        }
        self
    }
}

/// A UV sphere: `stacks` rings from pole to pole, `slices` segments around; normals are
/// the exact sphere normals `(p − centre) / r`.
pub fn uv_sphere(centre: Vec3, radius: f32, stacks: u32, slices: u32) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=stacks {
        let theta = std::f32::consts::PI * i as f32 / stacks as f32; // from +y
        for j in 0..=slices {
            let phi = std::f32::consts::TAU * j as f32 / slices as f32;
            let n = Vec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            m.positions.push(centre + radius * n);
            m.normals.push(n);
        }
    }
    let row = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (i * row + j, (i + 1) * row + j, (i + 1) * row + j + 1, i * row + j + 1);
            if i != 0 {
                m.triangles.push([a, b, d]); // the top ring's first triangle is degenerate
            }
            if i != stacks - 1 {
                m.triangles.push([d, b, c]); // and so is the bottom ring's second
            }
        }
    }
    m.orient_by_normals()
}

/// An icosphere: the regular icosahedron, each face split into 4 `subdivisions` times,
/// new vertices pushed out to the sphere. 20·4^s triangles of nearly equal size, which
/// makes it the low-poly sphere of choice for comparing shading schemes.
pub fn icosphere(centre: Vec3, radius: f32, subdivisions: u32) -> Mesh {
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut dirs: Vec<Vec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Vec3::new(x, y, z).normalize())
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..subdivisions {
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, dirs: &mut Vec<Vec3>| -> u32 {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                dirs.push((dirs[a as usize] + dirs[b as usize]).normalize());
                dirs.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (midpoint(a, b, &mut dirs), midpoint(b, c, &mut dirs), midpoint(c, a, &mut dirs));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    let m = Mesh { positions: dirs.iter().map(|&d| centre + radius * d).collect(), normals: dirs, triangles: faces };
    m.orient_by_normals()
}
