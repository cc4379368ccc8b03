//! Choosing the cheapest scheme a triangle needs: upper bounds on the error of flat and
//! Gouraud shading against Phong shading, from the spread of the normals, of the light
//! and viewer directions, and the curvature of the terms. The derivation is in
//! `docs/shading.md`; the comments give each step.

#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "`!(x > y)` is deliberate: it is also true for NaN, which must take the safe branch"
)]

use super::scheme::Scheme;
use super::triangle::{Triangle, unit_or};
use crate::{Light, Lighting, Lobe, Material, Rgb, Source, Viewer, math};
use glam::Vec3;

/// Upper bounds on the largest error of the cheap schemes over a triangle, against Phong
/// shading, per linear-RGB channel.
///
/// `flat ≥ max over the triangle of |Flat − PhongShading|` and likewise `gouraud`, channel
/// by channel, for unclamped colours. The bounds are conservative (see `docs/shading.md`
/// for the derivation and how tight they are in practice); `+∞` means "no bound"
/// (normals spreading more than about 75°, a light or local viewer closer than twice the
/// triangle's radius, or NaN input).
///
/// ```
/// use phong::shading::{Scheme, Triangle};
/// use phong::{Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// // No lights: ambient only, the same everywhere, so both cheap schemes are exact.
/// let s = Lighting::new(Rgb::splat(0.5), &[], Viewer::OPENGL_DEFAULT);
/// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z, Vec3::X, Vec3::Y]);
/// let b = Scheme::error_bounds(&s, &Material::OPENGL_DEFAULT, &t);
/// assert_eq!((b.flat, b.gouraud), (Rgb::BLACK, Rgb::BLACK));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBounds {
    /// Bound on `|Flat − PhongShading|` per channel.
    pub flat: Rgb,
    /// Bound on `|Gouraud − PhongShading|` per channel.
    pub gouraud: Rgb,
}

impl ErrorBounds {
    const UNBOUNDED: ErrorBounds = ErrorBounds { flat: Rgb::splat(f32::INFINITY), gouraud: Rgb::splat(f32::INFINITY) };
}

/// The largest cone half-angle of the vertex normals the bounds handle: `cos θ ≥ 1/4`
/// (θ ≤ 75.5°). Beyond it the interpolated normal may come close to cancelling (its length
/// is at least `cos θ`) and only Phong shading is safe.
const MIN_CONE_COS: f32 = 0.25;
/// A point light or local eye closer than this many triangle radii gets no bound.
const MIN_DISTANCE_IN_RADII: f32 = 2.0;
/// Below this cosine the Phong/Blinn lobe of exponent `n < 2` has a kink or unbounded
/// curvature (at the 90° cutoff of the clamp): only the range of the lobe bounds the error.
const KINK_COS: f32 = 1e-3;

/// Upper bound on `asin(x)` for `x` in [0, 1/√2]: `x + x³/4`.
///
/// `asin x = x + x³/6 + 3x⁵/40 + …`; the series tail beyond `x³/6` is below `x³/12` up
/// to `x = 1/√2` (there `asin x = 0.7854 < 0.7955`).
#[inline(always)]
fn asin_upper(x: f32) -> f32 {
    x * (1.0 + 0.25 * x * x)
}

/// How one direction varies over the triangle (see `docs/shading.md`, "Spreads"):
/// - `cone`: every value lies within this angle (rad) of the value at the centroid;
/// - `speed`: root-mean-square bound `Φ` of its angular speed along the segments from a
///   point to the three vertices, `√(Σ wᵢ ωᵢ²) ≤ Φ`, in rad per unit segment parameter;
/// - `accel`: the same for its tangential acceleration (`Σ wᵢ |αᵢ| ≤ A`).
#[derive(Clone, Copy, Debug, Default)]
struct Spread {
    cone: f32,
    speed: f32,
    accel: f32,
}

/// `(lo, hi)`: the range of `cos∠(x, y)` when `x` and `y` are unit vectors within
/// `delta` of the unit vectors `a` and `b`: `cos(γ ± delta)` with `γ = ∠(a, b)`, clamped
/// to the angles [0, π]. Uses `|a × b|` for `sin γ`, accurate for small angles.
fn cos_range(a: Vec3, b: Vec3, delta: f32) -> (f32, f32) {
    let c = a.dot(b).clamp(-1.0, 1.0);
    let s = a.cross(b).length().min(1.0);
    let delta = delta.min(core::f32::consts::PI);
    let (cd, sd) = (math::cos(delta), math::sin(delta));
    // γ − δ ≤ 0 ⇔ cos δ ≤ cos γ; γ + δ ≥ π ⇔ cos δ ≤ −cos γ.
    let hi = if cd <= c { 1.0 } else { (c * cd + s * sd).min(1.0) };
    let lo = if cd <= -c { -1.0 } else { (c * cd - s * sd).max(-1.0) };
    (lo, hi)
}

/// The interpolation-error bound of `F(c)` with `c = X·Y` a cosine between two moving
/// unit vectors (see `docs/shading.md`, "Curvature"):
///
/// `½ · [ sup|F''|(1−c²)·(Φx+Φy)² + sup|F'|·|c|·(Φx²+Φy²) + sup|F'|·2ΦxΦy
///        + sup|F'|·√(1−c²)·(Ax+Ay) ]`
///
/// for `F(c) = c^n` on `c ∈ [lo, hi] ⊂ (0, 1]` (`n ≥ 2`, or `lo ≥ KINK_COS`). Each sup is
/// taken over the end points and the interior maxima of the four (unimodal or monotone)
/// factors.
fn lobe_curvature_bound(n: f32, lo: f32, hi: f32, x: Spread, y: Spread) -> f32 {
    let lo = lo.max(KINK_COS).min(hi);
    // Interior maxima: n|n−1|c^(n−2)(1−c²) peaks at c² = (n−2)/n, n·c^(n−1)·√(1−c²) at
    // c² = (n−1)/n.
    let c1 = math::sqrt(((n - 2.0) / n).max(0.0)).clamp(lo, hi);
    let c4 = math::sqrt(((n - 1.0) / n).max(0.0)).clamp(lo, hi);
    let (mut p1, mut p2, mut p3, mut p4) = (0.0_f32, 0.0_f32, 0.0_f32, 0.0_f32);
    for c in [lo, hi, c1, c4] {
        let p = math::powf(c, n); // c > 0 here
        let sin2 = (1.0 - c * c).max(0.0);
        let f1 = n * p / c; // F'(c) = n·c^(n−1)
        p1 = p1.max(n * (n - 1.0).abs() * p / (c * c) * sin2); // |F''|·(1 − c²)
        p2 = p2.max(n * p); // |F'|·c
        p3 = p3.max(f1);
        p4 = p4.max(f1 * math::sqrt(sin2));
    }
    let sum = x.speed + y.speed;
    0.5 * (p1 * sum * sum
        + p2 * (x.speed * x.speed + y.speed * y.speed)
        + p3 * 2.0 * x.speed * y.speed
        + p4 * (x.accel + y.accel))
}

/// `(lo, hi, error)` of the specular lobe `F(c) = max(c, 0)^n` over `c ∈ [c_lo, c_hi]`.
///
/// `gate_crosses`: the terminator (`N·L = 0`) crosses the triangle, where the lobe jumps
/// to 0 and only its range bounds the error.
fn lobe_bounds(n: f32, c_lo: f32, c_hi: f32, x: Spread, y: Spread, gate_crosses: bool) -> (f32, f32, f32) {
    let s_hi = math::powf(c_hi.max(0.0), n);
    if gate_crosses {
        return (0.0, s_hi, s_hi);
    }
    let s_lo = math::powf(c_lo.max(0.0), n);
    let width = s_hi - s_lo;
    if n == 0.0 {
        return (s_lo, s_hi, 0.0); // the lobe is 1 over the lit side
    }
    if c_hi <= KINK_COS || (n < 2.0 && c_lo < KINK_COS) {
        return (s_lo, s_hi, width);
    }
    (s_lo, s_hi, lobe_curvature_bound(n, c_lo, c_hi, x, y).min(width))
}

/// Per-channel minimum.
#[inline(always)]
fn min_rgb(a: Rgb, b: Rgb) -> Rgb {
    Rgb::new(a.r.min(b.r), a.g.min(b.g), a.b.min(b.b))
}

/// Where a light is and how much of it arrives, over the whole triangle.
struct LightSpread {
    /// Unit direction toward the light at the centroid.
    to_light: Vec3,
    spread: Spread,
    /// Range of `attenuation × spot` over the triangle.
    factor_lo: f32,
    factor_hi: f32,
    /// Interpolation-error bound of the factor itself.
    factor_error: f32,
}

/// How a light varies over the ball of radius `r` around `centre`; `None` when it
/// contributes nothing anywhere on it, `Some(Err(()))` when it cannot be bounded.
fn light_spread(light: &Light, centre: Vec3, r: f32) -> Option<Result<LightSpread, ()>> {
    let incident = light.incident(centre);
    match light.source() {
        Source::Directional { to_light } => {
            if to_light == Vec3::ZERO || incident.factor == 0.0 {
                return None;
            }
            let f = incident.factor;
            Some(Ok(LightSpread { to_light, spread: Spread::default(), factor_lo: f, factor_hi: f, factor_error: 0.0 }))
        }
        Source::Point { .. } => {
            let d = incident.distance;
            if !(d > MIN_DISTANCE_IN_RADII * r) {
                // Also catches d = 0 and NaN.
                return Some(Err(()));
            }
            // Directions toward the light from the ball: within asin(r/d) of the centre's;
            // along a segment of length |q| the direction turns at most |q|/(d − r), and
            // its tangential acceleration is at most 2|q|²/(d − r)².
            let near = d - r;
            let speed = r / near;
            let spread = Spread { cone: asin_upper(r / d), speed, accel: 2.0 * speed * speed };
            // Attenuation a(d) = 1/Q(d), Q = kc + kl·d + kq·d², decreasing in d.
            let att = light.attenuation();
            let (a_hi, a_lo) = (att.factor(near), att.factor(d + r));
            let q_near = att.constant + near * (att.linear + near * att.quadratic);
            let q_far = att.constant + (d + r) * (att.linear + (d + r) * att.quadratic);
            let dq = att.linear + 2.0 * att.quadratic * (d + r);
            // |∇²a| ≤ |a''| + |a'|/d with a' = −Q'/Q², a'' = (2Q'² − Q·Q'')/Q³.
            let a2 = (2.0 * dq * dq + q_far * 2.0 * att.quadratic) / (q_near * q_near * q_near)
                + dq / (q_near * q_near * near);
            let att_error = 0.5 * r * r * a2;
            // Spot: the angle γ between −L and the axis, over the ball γ_c ± cone.
            let (s_lo, s_hi, smooth) = match light.spot() {
                None => (1.0, 1.0, true),
                Some(spot) => {
                    let axis = spot.direction();
                    if axis == Vec3::ZERO {
                        return None;
                    }
                    let (c_lo, c_hi) = cos_range(-incident.to_light, axis, spread.cone);
                    if c_hi < spot.cos_cutoff || c_hi <= 0.0 {
                        return None; // outside the cone everywhere
                    }
                    let e = spot.exponent();
                    let inside = c_lo >= spot.cos_cutoff && c_lo > 0.0;
                    let lo = if inside { math::powf(c_lo, e) } else { 0.0 };
                    // Only a uniform cone (exponent 0) wholly containing the ball is
                    // smooth; otherwise the factor's range is its error bound.
                    (lo, math::powf(c_hi, e), inside && e == 0.0)
                }
            };
            let (factor_lo, factor_hi) = (a_lo * s_lo, a_hi * s_hi);
            let factor_error = if smooth { s_hi * att_error } else { factor_hi - factor_lo };
            Some(Ok(LightSpread { to_light: incident.to_light, spread, factor_lo, factor_hi, factor_error }))
        }
    }
}

impl Scheme {
    /// The cheapest scheme (`Flat < Gouraud < Phong`) whose error against Phong shading
    /// stays within `tolerance` everywhere on the triangle, per linear-RGB channel.
    ///
    /// Returns [`Scheme::Flat`] if the [flat bound](Scheme::error_bounds) is ≤ `tolerance`
    /// in every channel, else [`Scheme::Gouraud`] if the Gouraud bound is, else
    /// [`Scheme::Phong`]. The bounds are upper bounds on the true error (derived in
    /// `docs/shading.md`), so the choice is safe by construction, and measured there:
    /// 0 unsafe choices out of more than 10⁵ triangles against a dense-sampling oracle.
    ///
    /// - `tolerance`: largest acceptable error per channel, in linear RGB on the unclamped
    ///   colour; e.g. `0.5 / 255.0` (half an 8-bit step in linear light; an sRGB-encoded
    ///   half step is larger in the shadows).
    /// - Cost: about one [`Lighting::shade`] for the flat colour, plus per light two
    ///   `sin`/`cos` pairs and up to five `powf`; no per-sample work.
    /// - It catches the seed's failure of Gouraud: when the mirror/half-vector direction
    ///   of a light falls inside the triangle's cone of normals, the bound sees the peak
    ///   of the lobe (`n` times the squared spread) even if no vertex does.
    /// - NaN anywhere, a negative or NaN tolerance: [`Scheme::Phong`] (the safe answer).
    ///
    /// ```
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::splat(0.1), &l, Viewer::OPENGL_DEFAULT);
    /// let shiny = Material::new(Rgb::splat(0.2), Rgb::splat(0.6), Rgb::splat(0.5), 100.0)?;
    /// let tol = 0.5 / 255.0;
    /// // Normals 20° off +z around a big face: the highlight (N = H = +z) is inside, no
    /// // vertex sees it.
    /// let (a, b) = (0.342_020_1_f32, 0.939_692_6_f32);
    /// let n = [Vec3::new(a, 0.0, b), Vec3::new(-a / 2.0, a * 0.866_025_4, b), Vec3::new(-a / 2.0, -a * 0.866_025_4, b)];
    /// let big = Triangle::new([Vec3::X, Vec3::new(-0.5, 0.866, 0.0), Vec3::new(-0.5, -0.866, 0.0)], n);
    /// assert_eq!(Scheme::cheapest(&s, &shiny, &big, tol), Scheme::Phong);
    /// // Unlit side: everything is the ambient colour, flat is exact.
    /// let back = Triangle::new(big.positions, [-n[0], -n[1], -n[2]]);
    /// assert_eq!(Scheme::cheapest(&s, &shiny, &back, tol), Scheme::Flat);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn cheapest(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle, tolerance: f32) -> Scheme {
        let b = Scheme::error_bounds(lighting, material, triangle);
        let within = |e: Rgb| e.r <= tolerance && e.g <= tolerance && e.b <= tolerance;
        if within(b.flat) {
            Scheme::Flat
        } else if within(b.gouraud) {
            Scheme::Gouraud
        } else {
            Scheme::Phong
        }
    }

    /// Upper bounds on the error of flat and Gouraud shading against Phong shading over
    /// `triangle`, per channel: what [`Scheme::cheapest`] compares with its tolerance.
    ///
    /// Per light, with `θ` the half-angle of the cone holding the vertex normals (and the
    /// spreads of the light and viewer directions for point lights and a local viewer):
    /// - the ranges of `N·L` and of the lobe's cosine (`N·H` or `R·V`) over the triangle,
    ///   from the angle at the centroid ± the spreads: the highlight is "inside" when the
    ///   range reaches 1;
    /// - flat: the distance from the flat colour to the ends of the range of the true
    ///   colour;
    /// - Gouraud: the linear-interpolation remainder `½·Σ wᵢ·g''` with the second
    ///   derivatives of `N·L` and `(N·H)^n` bounded over those ranges (≈ `½·n·tan²θ` at a
    ///   highlight: the lobe's width `1/√n` against the spread), plus the kink where the
    ///   terminator crosses the face, and never more than the range of the light's term.
    ///
    /// ```
    /// use phong::shading::{Scheme, Triangle};
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let s = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// let m = Material::new(Rgb::BLACK, Rgb::WHITE, Rgb::BLACK, 1.0)?;
    /// // All normals +z: N·L = 1 everywhere, both cheap schemes exact.
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// let b = Scheme::error_bounds(&s, &m, &t);
    /// assert!(b.flat.max_channel() < 1e-6 && b.gouraud.max_channel() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn error_bounds(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle) -> ErrorBounds {
        let (normals, face) = triangle.unit_normals();
        let axis = unit_or(normals[0] + normals[1] + normals[2], face);
        // Cone of normals around `axis`: h = max sin(θᵢ/2) = max ‖nᵢ − axis‖/2, accurate
        // for tiny angles (1 − cos θ would round to 0 below θ ≈ 3e-4).
        let h = 0.5 * normals.iter().map(|n| (*n - axis).length()).fold(0.0, f32::max);
        let cos_n = 1.0 - 2.0 * h * h;
        if !(cos_n >= MIN_CONE_COS) {
            return ErrorBounds::UNBOUNDED;
        }
        let sin_n = 2.0 * h * math::sqrt(1.0 - h * h);
        // The interpolated normal m(w) = Σ wᵢnᵢ has ‖m‖ ≥ cos θ, and Σ wᵢ‖nᵢ − m‖² =
        // 1 − ‖m‖² ≤ sin²θ: speed bound tan θ. Tangential acceleration 2|u·m̂||u⊥|/‖m‖²
        // with |u·m̂| ≤ 1 − cos θ·cos 2θ.
        let a_max = 1.0 - (1.0 - 2.0 * sin_n * sin_n) * cos_n;
        let normal =
            Spread { cone: 2.0 * asin_upper(h), speed: sin_n / cos_n, accel: 2.0 * a_max * sin_n / (cos_n * cos_n) };

        let centre = triangle.centroid();
        let r = triangle.positions.iter().map(|p| (*p - centre).length()).fold(0.0, f32::max);
        let (to_viewer, viewer) = match lighting.viewer() {
            Viewer::Infinite(d) => (d, Spread::default()),
            Viewer::Local(eye) => {
                let dv = eye - centre;
                let d = dv.length();
                if !(d > MIN_DISTANCE_IN_RADII * r) {
                    return ErrorBounds::UNBOUNDED;
                }
                let speed = r / (d - r);
                (dv / d, Spread { cone: asin_upper(r / d), speed, accel: 2.0 * speed * speed })
            }
        };
        let specular_on = material.specular != Rgb::BLACK && to_viewer != Vec3::ZERO;

        let ambient = material.emission + lighting.ambient() * material.ambient;
        let (mut lo, mut hi, mut gouraud) = (ambient, ambient, Rgb::BLACK);
        for light in lighting.lights() {
            let ls = match light_spread(light, centre, r) {
                None => continue,
                Some(Err(())) => return ErrorBounds::UNBOUNDED,
                Some(Ok(ls)) => ls,
            };
            let l = ls.spread;
            // Diffuse: c = N·L over the angle at the centroid ± (θ_N + θ_L).
            let (c_lo, c_hi) = cos_range(axis, ls.to_light, normal.cone + l.cone);
            if !(c_hi > 0.0) {
                if c_hi.is_nan() {
                    return ErrorBounds::UNBOUNDED;
                }
                continue; // unlit everywhere: no diffuse, and the lobes are gated
            }
            let crosses = c_lo <= 0.0;
            let (d_lo, d_hi) = (c_lo.max(0.0), c_hi);
            // Interpolation remainder of c itself (F = c: F' = 1, F'' = 0), then the kink
            // of max(c, 0): at most min(c_hi, −c_lo) more.
            let c_abs = c_lo.abs().max(c_hi.abs());
            let e_c = 0.5
                * (c_abs * (normal.speed * normal.speed + l.speed * l.speed)
                    + 2.0 * normal.speed * l.speed
                    + normal.accel
                    + l.accel);
            let kink = if crosses { c_hi.min(-c_lo) } else { 0.0 };
            let e_d = (e_c + kink).min(d_hi - d_lo);

            let (s_lo, s_hi, e_s) = if specular_on {
                match specular(material, axis, normal, ls.to_light, l, to_viewer, viewer, crosses) {
                    Some(s) => s,
                    None => return ErrorBounds::UNBOUNDED,
                }
            } else {
                (0.0, 0.0, 0.0)
            };

            // Per channel: g = kd·d + ks·s, the light's term is E·f·g.
            let (kd, ks, e) = (material.diffuse, material.specular, light.color());
            let g_lo = kd * d_lo + ks * s_lo;
            let g_hi = kd * d_hi + ks * s_hi;
            let e_g = kd * e_d + ks * e_s;
            let (f_lo, f_hi) = (ls.factor_lo, ls.factor_hi);
            lo += e * g_lo * f_lo;
            hi += e * g_hi * f_hi;
            // I(g·f) − g·f = f·(Ig − g) + g·(If − f) + Σ wᵢ(gᵢ − g)(fᵢ − f).
            let smooth = e * (e_g * f_hi + g_hi * ls.factor_error + (g_hi - g_lo) * (f_hi - f_lo));
            let width = e * (g_hi * f_hi - g_lo * f_lo);
            gouraud += min_rgb(smooth, width);
        }
        // The true colour lies in [lo, hi] everywhere; flat is one colour.
        let flat = lighting.shade(material, centre, face);
        let over = hi - flat;
        let under = flat - lo;
        let flat_error = Rgb::new(over.r.max(under.r), over.g.max(under.g), over.b.max(under.b));
        let nan_to_inf = |c: Rgb| if c.is_nan() { Rgb::splat(f32::INFINITY) } else { c };
        ErrorBounds { flat: nan_to_inf(flat_error), gouraud: nan_to_inf(gouraud) }
    }
}

/// `(lo, hi, error)` of the material's specular lobe for one light, or `None` when the
/// half vector cannot be bounded (light and viewer nearly opposite while moving).
#[allow(clippy::too_many_arguments, reason = "a private step of error_bounds; the arguments are its local state")]
fn specular(
    material: &Material,
    axis: Vec3,
    normal: Spread,
    to_light: Vec3,
    light: Spread,
    to_viewer: Vec3,
    viewer: Spread,
    gate_crosses: bool,
) -> Option<(f32, f32, f32)> {
    let n = material.shininess();
    match material.lobe() {
        Lobe::BlinnPhong => {
            // c = N·H, H = normalize(L + V). With s = L + V: ‖Δs‖ ≤ θ_L + θ_V, so H stays
            // within asin((θ_L + θ_V)/‖s_c‖) of H_c and turns at most ‖s'‖/‖s‖ ≤
            // (ω_L + ω_V)/(‖s_c‖ − θ_L − θ_V).
            let s = to_light + to_viewer;
            let len = s.length();
            let moving = light.cone + viewer.cone;
            if moving == 0.0 {
                if !(len > 0.0) {
                    // L = −V everywhere: the lobe is 0 (n > 0) or 1 (n = 0) over the lit
                    // side; its range bounds it.
                    return Some(if gate_crosses { (0.0, 1.0, 1.0) } else { (1.0, 1.0, 0.0) });
                }
                let (c_lo, c_hi) = cos_range(axis, s / len, normal.cone);
                return Some(lobe_bounds(n, c_lo, c_hi, normal, Spread::default(), gate_crosses));
            }
            let x = moving / len;
            let sigma = len - moving;
            if !(x <= core::f32::consts::FRAC_1_SQRT_2) || !(sigma > 0.0) {
                return None;
            }
            let speed = (light.speed + viewer.speed) / sigma;
            let half = Spread {
                cone: asin_upper(x),
                speed,
                // ŝ'' tangential: s''⊥/‖s‖ − 2(s'·ŝ)s'⊥/‖s‖², with ‖s''‖ ≤ ω² + α per vector.
                accel: (light.speed * light.speed + light.accel + viewer.speed * viewer.speed + viewer.accel) / sigma
                    + 2.0 * speed * speed,
            };
            let (c_lo, c_hi) = cos_range(axis, s / len, normal.cone + half.cone);
            Some(lobe_bounds(n, c_lo, c_hi, normal, half, gate_crosses))
        }
        Lobe::Phong => {
            // c = R·V with R = 2(N·L)N − L: turning N by φ turns R by 2φ, turning L by φ
            // turns R by φ.
            let r = axis * (2.0 * axis.dot(to_light)) - to_light;
            let mirror = Spread {
                cone: 2.0 * normal.cone + light.cone,
                speed: 2.0 * normal.speed + light.speed,
                accel: 2.0 * normal.accel + light.accel + 4.0 * normal.speed * light.speed,
            };
            let (c_lo, c_hi) = cos_range(r, to_viewer, mirror.cone + viewer.cone);
            Some(lobe_bounds(n, c_lo, c_hi, mirror, viewer, gate_crosses))
        }
    }
}

// Hand-worked cases of the private steps.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cos_range_by_hand() {
        // γ = 60° between X and (1/2, √3/2, 0); ± 30°: cos 30° and cos 90°.
        let b = Vec3::new(0.5, 0.866_025_4, 0.0);
        let (lo, hi) = cos_range(Vec3::X, b, core::f32::consts::FRAC_PI_6);
        assert!((hi - 0.866_025_4).abs() < 1e-6 && lo.abs() < 1e-6, "{lo} {hi}");
        // δ ≥ γ: the peak is reachable.
        assert_eq!(cos_range(Vec3::X, b, 1.1).1, 1.0);
        // δ ≥ π − γ: the opposite direction is reachable.
        assert_eq!(cos_range(Vec3::X, b, 2.2).0, -1.0);
    }

    #[test]
    fn asin_upper_bounds_asin() {
        for i in 0..=100 {
            let x = i as f32 / 100.0 * core::f32::consts::FRAC_1_SQRT_2;
            assert!(asin_upper(x) >= (x as f64).asin() as f32, "x = {x}");
        }
    }

    #[test]
    fn lobe_bound_at_the_peak_is_half_n_theta_squared() {
        // Only N moves, at speed Φ, and the range contains the peak: the c^n term n·c^n·Φ²
        // dominates at c = 1 (the others vanish there), so the bound is at least ½·n·Φ²
        // (and the (1 − c²) term adds at most 0.74·n·Φ²).
        let phi = 0.01;
        let x = Spread { cone: phi, speed: phi, accel: 0.0 };
        let e = lobe_curvature_bound(100.0, 0.99, 1.0, x, Spread::default());
        assert!(e >= 0.5 * 100.0 * phi * phi && e <= 0.5 * 1.74 * 100.0 * phi * phi, "{e}");
    }
}
