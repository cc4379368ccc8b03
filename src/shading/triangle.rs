//! The input of every scheme: a triangle as a rasteriser has it, three positions and three
//! vertex normals, and the geometry derived from them (face normal, centroid,
//! interpolation at barycentric weights).

use crate::math;
use glam::Vec3;

/// Below this squared length (relative to the squared sum of the weights) an interpolated
/// normal is treated as cancelled and replaced by the face normal.
///
/// With unit vertex normals and weights summing to 1, `m = Σ wᵢ·nᵢ` carries an absolute
/// rounding error of a few `f32::EPSILON` (≈ 1e-7) per component, so its direction is
/// good to about `1e-7 / ‖m‖` rad. `‖m‖ ≥ 1e-4` keeps that under 1e-3 rad; below it the
/// direction is noise (and at `‖m‖ = 0`, no direction at all).
pub(super) const CANCELLED: f32 = 1e-8;

/// A triangle: three positions and three vertex normals.
///
/// - `positions`: the corners, in the same space as the lights and the viewer of the
///   [`Lighting`](crate::Lighting) it is shaded with (world or eye space). Counter-clockwise
///   winding (OpenGL's front face) is only used to orient the face normal when the vertex
///   normals cannot ([`face_normal`](Triangle::face_normal)).
/// - `normals`: the vertex normals, pointing out of the surface. They should be unit
///   length; the schemes normalise them once when they prepare the triangle, and replace a
///   zero (or too short) vertex normal by the face normal.
///
/// Barycentric weights `(w₀, w₁, w₂)` address points inside: `p = w₀·p₀ + w₁·p₁ + w₂·p₂`
/// with `w₀ + w₁ + w₂ = 1` and all `wᵢ ≥ 0` inside the triangle. A rasteriser must
/// perspective-correct them (interpolate `wᵢ/z` and `1/z` in screen space, then divide)
/// before passing them to any scheme.
///
/// ```
/// use phong::shading::Triangle;
/// use glam::Vec3;
/// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
/// assert_eq!(t.face_normal(), Vec3::Z);
/// // (0 + 1 + 0)/3, (0 + 0 + 1)/3
/// assert!((t.centroid() - Vec3::new(1.0 / 3.0, 1.0 / 3.0, 0.0)).length() < 1e-7);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// The three corners.
    pub positions: [Vec3; 3],
    /// The three vertex normals (unit, outward).
    pub normals: [Vec3; 3],
}

impl Triangle {
    /// A triangle from its corners and vertex normals, stored as given.
    ///
    /// ```
    /// use phong::shading::Triangle;
    /// use glam::Vec3;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::Z, Vec3::X]);
    /// assert_eq!(t.normals[2], Vec3::X);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(positions: [Vec3; 3], normals: [Vec3; 3]) -> Triangle {
        Triangle { positions, normals }
    }

    /// The centroid `(p₀ + p₁ + p₂) / 3`, where flat shading evaluates the model.
    ///
    /// Finite for finite corners: where the sum overflows f32 (corners beyond ≈ 1.1e38) it
    /// is formed as `p₀/3 + p₁/3 + p₂/3`.
    ///
    /// ```
    /// use phong::shading::Triangle;
    /// use glam::Vec3;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::new(3.0, 0.0, 0.0), Vec3::new(0.0, 6.0, 0.0)], [Vec3::Z; 3]);
    /// assert_eq!(t.centroid(), Vec3::new(1.0, 2.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn centroid(&self) -> Vec3 {
        let [a, b, c] = self.positions;
        let g = (a + b + c) / 3.0;
        if g.is_finite() { g } else { centroid_scaled(a, b, c) }
    }

    /// The unit geometric normal of the face, `normalize((p₁ − p₀) × (p₂ − p₀))`, turned
    /// to agree with the vertex normals.
    ///
    /// - It is flipped when it points against `n₀ + n₁ + n₂` (so a clockwise triangle with
    ///   outward vertex normals still gets the outward face normal); when the vertex
    ///   normals sum to zero, the counter-clockwise winding decides.
    /// - A degenerate triangle (zero area: collinear or coincident corners) has no
    ///   geometric normal: then `normalize(n₀ + n₁ + n₂)`, else the first non-zero vertex
    ///   normal, else `+z`. So the result is always a unit vector for finite input, at any
    ///   scale (where the cross product would over- or underflow f32, the edges are scaled
    ///   to `[−1, 1]` first). NaN in the positions gives NaN; NaN vertex normals give NaN
    ///   where they are needed (a degenerate face), and elsewhere leave the winding to
    ///   decide.
    ///
    /// ```
    /// use phong::shading::Triangle;
    /// use glam::Vec3;
    /// // Clockwise seen from +z, but the vertex normals say "up": the face normal is +z.
    /// let cw = Triangle::new([Vec3::ZERO, Vec3::Y, Vec3::X], [Vec3::Z; 3]);
    /// assert_eq!(cw.face_normal(), Vec3::Z);
    /// // Collinear corners: the mean vertex normal, (0, 3, 4)/5.
    /// let flat = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::X * 2.0], [Vec3::new(0.0, 0.6, 0.8); 3]);
    /// assert!((flat.face_normal() - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
    /// ```
    #[must_use]
    pub fn face_normal(&self) -> Vec3 {
        let [a, b, c] = self.positions;
        let [n0, n1, n2] = self.normals;
        let sum = n0 + n1 + n2;
        let mut g = (b - a).cross(c - a);
        let len2 = g.length_squared();
        // Overflowed (corners beyond ≈ 1e18: ∞ or ∞ − ∞ in the cross product) or underflowed
        // (edges below ≈ 1e-19): the same cross product of edges scaled to [−1, 1].
        if !(TINY..f32::INFINITY).contains(&len2) {
            g = scaled_cross(a, b, c);
        }
        // `<` rather than `<=`: a zero sum keeps the winding's choice.
        if g.dot(sum) < 0.0 {
            g = -g;
        }
        let len2 = g.length_squared();
        if len2 > f32::MIN_POSITIVE && len2.is_finite() {
            g / math::sqrt(len2)
        } else if g.is_nan() {
            g
        } else {
            degenerate_face_normal(sum, self.normals)
        }
    }

    /// The position at barycentric weights `bary = (w₀, w₁, w₂)`: `w₀·p₀ + w₁·p₁ + w₂·p₂`.
    ///
    /// The weights must sum to 1 (perspective-corrected, see [`Triangle`]); the sum is
    /// evaluated as `p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)` (so `w₀` is not read), which is
    /// exactly `p₀` at `(1, 0, 0)` and on a face whose corners coincide, where the weighted
    /// sum rounds off the corner by an ulp. Where an edge overflows f32 (corners of opposite
    /// sign beyond ≈ 1.7e38) the weighted sum is used instead.
    ///
    /// ```
    /// use phong::shading::Triangle;
    /// use glam::Vec3;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// assert_eq!(t.position_at(Vec3::new(0.5, 0.25, 0.25)), Vec3::new(0.25, 0.25, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn position_at(&self, bary: Vec3) -> Vec3 {
        interpolate_position(&self.positions, bary)
    }

    /// The Phong-shading normal at `bary`: `normalize(w₀·n₀ + w₁·n₁ + w₂·n₂)`, or the
    /// [face normal](Triangle::face_normal) where that sum cancels.
    ///
    /// The vertex normals are used as stored (unit, see [`Triangle`]). The sum `m` is
    /// treated as cancelled when `‖m‖ < 10⁻⁴·(|w₀| + |w₁| + |w₂|)`: opposite vertex normals
    /// meeting halfway, where no direction can be trusted. Output: a unit vector for every
    /// finite input, never zero, whatever the scale of the weights (where `‖m‖²` would
    /// under- or overflow f32, `m` is divided by `|w₀| + |w₁| + |w₂|` first); NaN in, NaN out.
    ///
    /// ```
    /// use phong::shading::Triangle;
    /// use glam::Vec3;
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::Y, Vec3::Z]);
    /// // Halfway between +x and +y: (1, 1, 0)/√2.
    /// let n = t.normal_at(Vec3::new(0.5, 0.5, 0.0));
    /// assert!((n - Vec3::new(0.707_106_8, 0.707_106_8, 0.0)).length() < 1e-6);
    /// // +x and −x cancel: the face normal (+z) instead of a zero vector.
    /// let u = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::Z]);
    /// assert_eq!(u.normal_at(Vec3::new(0.5, 0.5, 0.0)), Vec3::Z);
    /// ```
    #[must_use]
    pub fn normal_at(&self, bary: Vec3) -> Vec3 {
        interpolate_normal(&self.normals, bary, self.face_normal())
    }

    /// The vertex normals made unit, a zero one replaced by `face`; and `face`.
    pub(crate) fn unit_normals(&self) -> ([Vec3; 3], Vec3) {
        let face = self.face_normal();
        let [n0, n1, n2] = self.normals;
        ([unit_or(n0, face), unit_or(n1, face), unit_or(n2, face)], face)
    }
}

/// The face normal of a zero-area triangle: the mean vertex normal, else the first
/// usable vertex normal, else `+z`.
#[cold]
fn degenerate_face_normal(sum: Vec3, normals: [Vec3; 3]) -> Vec3 {
    let [n0, n1, n2] = normals;
    unit_or(sum, unit_or(n0, unit_or(n1, unit_or(n2, Vec3::Z))))
}

/// `p₀/3 + p₁/3 + p₂/3`: the centroid where the sum of the corners overflowed (or the
/// input is not finite).
#[cold]
fn centroid_scaled(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    a / 3.0 + b / 3.0 + c / 3.0
}

/// `(p₁ − p₀) × (p₂ − p₀)` with the edges scaled to `[−1, 1]` (the cold path of
/// [`Triangle::face_normal`]): a finite, normal-sized vector along the face normal for any
/// finite corners, zero for a degenerate face, NaN for NaN corners.
#[cold]
fn scaled_cross(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    let (mut e1, mut e2) = (b - a, c - a);
    if !(e1.is_finite() && e2.is_finite()) {
        // Corners of opposite sign beyond f32::MAX/2: halve first (exact but for subnormals,
        // which do not matter at this scale).
        (e1, e2) = (b * 0.5 - a * 0.5, c * 0.5 - a * 0.5);
    }
    let m = e1.abs().max_element().max(e2.abs().max_element());
    if m > 0.0 && m.is_finite() { (e1 / m).cross(e2 / m) } else { e1.cross(e2) }
}

/// The interpolated position `p₀ + w₁·(p₁ − p₀) + w₂·(p₂ − p₀)` (see
/// [`Triangle::position_at`]).
#[inline(always)]
pub(crate) fn interpolate_position(positions: &[Vec3; 3], bary: Vec3) -> Vec3 {
    let [a, b, c] = *positions;
    let p = a + (b - a) * bary.y + (c - a) * bary.z;
    if p.is_finite() { p } else { weighted_position(positions, bary) }
}

/// `w₀·p₀ + w₁·p₁ + w₂·p₂`: where an edge of [`interpolate_position`] overflowed (or
/// the input is not finite).
#[cold]
fn weighted_position(positions: &[Vec3; 3], bary: Vec3) -> Vec3 {
    let [a, b, c] = *positions;
    a * bary.x + b * bary.y + c * bary.z
}

/// Below this `‖m‖²` the square root and division of a normalisation lose bits to
/// subnormals; above it, `m/√‖m‖²` is unit to a few ulp.
const TINY: f32 = f32::MIN_POSITIVE / f32::EPSILON;

/// `normalize(Σ wᵢ·nᵢ)`, or `face` where the sum cancels (see [`Triangle::normal_at`]).
#[inline(always)]
pub(crate) fn interpolate_normal(normals: &[Vec3; 3], bary: Vec3, face: Vec3) -> Vec3 {
    let m = normals[0] * bary.x + normals[1] * bary.y + normals[2] * bary.z;
    let len2 = m.length_squared();
    let scale = bary.abs().element_sum();
    // Written so that a NaN `len2` fails the test and reaches the cold path.
    if len2 > CANCELLED * scale * scale && (TINY..f32::INFINITY).contains(&len2) {
        m / math::sqrt(len2)
    } else {
        interpolate_normal_scaled(normals, bary, face, m, scale)
    }
}

/// The cold path of [`interpolate_normal`]: NaN, cancelled, or weights so small or large
/// that `‖m‖²` under- or overflows; then `m` is recomputed with the weights divided by
/// their sum of magnitudes.
#[cold]
fn interpolate_normal_scaled(normals: &[Vec3; 3], bary: Vec3, face: Vec3, m: Vec3, scale: f32) -> Vec3 {
    if m.is_nan() {
        return m;
    }
    if !(scale > 0.0 && scale.is_finite()) {
        return face;
    }
    let w = bary / scale;
    let m = normals[0] * w.x + normals[1] * w.y + normals[2] * w.z;
    let len2 = m.length_squared();
    if len2 > CANCELLED && (TINY..f32::INFINITY).contains(&len2) { m / math::sqrt(len2) } else { face }
}

/// `v / ‖v‖`, or `fallback` when `v` is zero or too short (or too long) to normalise in
/// f32; NaN in, NaN out.
#[inline]
pub(crate) fn unit_or(v: Vec3, fallback: Vec3) -> Vec3 {
    let len2 = v.length_squared();
    if len2 > f32::MIN_POSITIVE && len2.is_finite() {
        v / math::sqrt(len2)
    } else if v.is_nan() {
        v
    } else {
        fallback
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_normal_follows_the_vertex_normals() {
        let ccw = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::NEG_Z; 3]);
        assert_eq!(ccw.face_normal(), Vec3::NEG_Z);
        // Vertex normals cancel: winding decides (+z for counter-clockwise).
        let cancel = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::NEG_X, Vec3::ZERO]);
        assert_eq!(cancel.face_normal(), Vec3::Z);
        // Degenerate and no usable normal at all: +z, never zero.
        let nothing = Triangle::new([Vec3::ONE; 3], [Vec3::ZERO; 3]);
        assert_eq!(nothing.face_normal(), Vec3::Z);
        // NaN stays visible.
        let nan = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::new(0.0, f32::NAN, 0.0)], [Vec3::Z; 3]);
        assert!(nan.face_normal().is_nan());
    }

    #[test]
    fn zero_vertex_normal_is_replaced_by_the_face_normal() {
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO, Vec3::Z]);
        let (n, face) = t.unit_normals();
        assert_eq!(face, Vec3::Z);
        assert_eq!(n, [Vec3::Z; 3]);
    }

    #[test]
    fn interpolated_normal_at_vertices_and_midpoints() {
        let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::X, Vec3::Y, Vec3::Z]);
        assert_eq!(t.normal_at(Vec3::X), Vec3::X);
        assert_eq!(t.normal_at(Vec3::Z), Vec3::Z);
        // (1/3)(1, 1, 1), normalised: each component 1/√3.
        let n = t.normal_at(Vec3::splat(1.0 / 3.0));
        assert!((n - Vec3::splat(1.0 / 3.0_f32.sqrt())).length() < 1e-6, "{n}");
    }
}
