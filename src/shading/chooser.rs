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

/// A cone half-angle `α` ∈ [0, π], kept as `(cos α, sin α)`: sums of angles by the
/// addition formulas, so the chooser needs no trigonometric call at all.
#[derive(Clone, Copy, Debug)]
struct Cone {
    cos: f32,
    sin: f32,
}

impl Cone {
    const ZERO: Cone = Cone { cos: 1.0, sin: 0.0 };

    /// The angle `asin(x)`, `x` in [0, 1].
    #[inline]
    fn from_sin(x: f32) -> Cone {
        Cone { cos: math::sqrt((1.0 - x * x).max(0.0)), sin: x }
    }

    /// The angle `2·asin(h)` (`h = sin(α/2)`, half the chord), `h` in [0, 1/√2].
    #[inline]
    fn from_half_chord(h: f32) -> Cone {
        Cone { cos: 1.0 - 2.0 * h * h, sin: 2.0 * h * math::sqrt((1.0 - h * h).max(0.0)) }
    }

    /// `α + β`, capped at π.
    #[inline]
    fn plus(self, o: Cone) -> Cone {
        let sin = self.sin * o.cos + self.cos * o.sin;
        let cos = self.cos * o.cos - self.sin * o.sin;
        // Both angles are in [0, π] and their sum below 2π: it passes π exactly when the
        // sine turns negative.
        if sin < 0.0 { Cone { cos: -1.0, sin: 0.0 } } else { Cone { cos, sin } }
    }
}

/// How one direction varies over the triangle (see `docs/shading.md`, "Spreads"):
/// - `cone`: every value lies within this angle of the value at the centroid;
/// - `speed`: root-mean-square bound `Φ` of its angular speed along the segments from a
///   point to the three vertices, `√(Σ wᵢ ωᵢ²) ≤ Φ`, in rad per unit segment parameter;
/// - `accel`: the same for its tangential acceleration (`Σ wᵢ |αᵢ| ≤ A`).
#[derive(Clone, Copy, Debug)]
struct Spread {
    cone: Cone,
    speed: f32,
    accel: f32,
}

impl Spread {
    const NONE: Spread = Spread { cone: Cone::ZERO, speed: 0.0, accel: 0.0 };
}

/// `(lo, hi)`: the range of `cos∠(x, y)` when `x` and `y` are unit vectors with
/// `∠(x, a) + ∠(y, b) ≤ δ` (`cone`) for the unit vectors `a` and `b`: `cos(γ ± δ)` with
/// `γ = ∠(a, b)`, clamped to the angles [0, π]. Uses `|a × b|` for `sin γ`, accurate for
/// small angles.
fn cos_range(a: Vec3, b: Vec3, cone: Cone) -> (f32, f32) {
    let c = a.dot(b).clamp(-1.0, 1.0);
    let s = a.cross(b).length().min(1.0);
    let (cd, sd) = (cone.cos, cone.sin);
    // γ − δ ≤ 0 ⇔ cos δ ≤ cos γ; γ + δ ≥ π ⇔ cos δ ≤ −cos γ.
    let hi = if cd <= c { 1.0 } else { (c * cd + s * sd).min(1.0) };
    let lo = if cd <= -c { -1.0 } else { (c * cd - s * sd).max(-1.0) };
    (lo, hi)
}

/// The interpolation-error bound of `F(c)` with `c = X·Y` a cosine between two moving
/// unit vectors (see `docs/shading.md`, "Curvature"):
///
/// `½ · [ max(sup|F''|(1−c²), sup|F'|·c)·(Φx+Φy)² + sup|F'|·2ΦxΦy
///        + sup|F'|·√(1−c²)·(Ax+Ay) ]` (for `n ≥ 1`; the two first sups add for `n < 1`)
///
/// for `F(c) = c^n` on `c ∈ [lo, hi] ⊂ (0, 1]` (`n ≥ 2`, or `lo ≥ KINK_COS`). Each sup is
/// taken over the end points and the interior maxima of the four (unimodal or monotone)
/// factors.
///
/// `first_order`: the coefficient of `sup|F'|·√(1−c²)` from the mismatch between the
/// normalised linear mean of the vertex normals and their spherical mean (not halved).
fn lobe_curvature_bound(
    n: f32,
    (lo, p_lo): (f32, f32),
    (hi, p_hi): (f32, f32),
    x: Spread,
    y: Spread,
    first_order: f32,
) -> f32 {
    // Interior maxima: n|n−1|c^(n−2)(1−c²) peaks at c² = (n−2)/n, n·c^(n−1)·√(1−c²) at
    // c² = (n−1)/n. Clamped into [lo, hi] they often land on an end point, whose power
    // is known.
    let power = |c: f32| {
        if c == lo {
            p_lo
        } else if c == hi {
            p_hi
        } else {
            math::powf(c, n)
        }
    };
    // max/min, not clamp: `f32::clamp` panics if lo > hi or a bound is NaN, and the
    // no-panic check (no-panic/) cannot rule that out here. Same value for lo ≤ hi.
    let c1 = math::sqrt(((n - 2.0) / n).max(0.0)).max(lo).min(hi);
    let c4 = math::sqrt(((n - 1.0) / n).max(0.0)).max(lo).min(hi);
    let (mut p1, mut p2, mut p3, mut p4) = (0.0_f32, 0.0_f32, 0.0_f32, 0.0_f32);
    for c in [lo, hi, c1, c4] {
        let p = power(c); // c ≥ KINK_COS > 0 here
        let sin2 = (1.0 - c * c).max(0.0);
        let f1 = n * p / c; // F'(c) = n·c^(n−1)
        p1 = p1.max(n * (n - 1.0).abs() * p / (c * c) * sin2); // |F''|·(1 − c²)
        p2 = p2.max(n * p); // |F'|·c
        p3 = p3.max(f1);
        p4 = p4.max(f1 * math::sqrt(sin2));
    }
    let sum = x.speed + y.speed;
    // g'' = F''·c'² + F'·c'' with c'' = −c·(ωx² + ωy²) + 2X'·Y' + (tangential
    // accelerations). For n ≥ 1, F'' ≥ 0 and F' ≥ 0: the first two parts have opposite
    // signs, so their sum is at most the larger of them, and both are ≤ sup·(ωx + ωy)².
    // For n < 1 they have the same sign and add.
    let curvature =
        if n >= 1.0 { p1.max(p2) * sum * sum } else { p1 * sum * sum + p2 * (x.speed * x.speed + y.speed * y.speed) };
    0.5 * (curvature + p3 * 2.0 * x.speed * y.speed + p4 * (x.accel + y.accel)) + p4 * first_order
}

/// Rounding allowance: the f32 cosines `N·L`, `N·H`, `R·V` that Phong shading and the
/// Gouraud vertices compute are off by up to a few ulps (normalising the interpolated
/// normal, the half vector, the dot product); a term `F(c)` then moves by `|F'|·δc`. Both
/// sides of the comparison carry it, so `2 × 4ε` per unit slope. Near a highlight with
/// `n = 500` that is `500·8ε ≈ 5e-4`: f32 Phong shading itself is no more accurate there.
const ROUNDING: f32 = 8.0 * f32::EPSILON;

/// An upper bound on a lobe far from its highlight (see [`lobe_bounds`]).
const NEGLIGIBLE: f32 = 1e-12;

/// The specular lobe `F(c) = max(c, 0)^n` over `c ∈ [c_lo, c_hi]`: its range, the bound on
/// its interpolation error, and its rounding allowance `ROUNDING·sup|F'|`.
///
/// `gate_crosses`: the terminator (`N·L = 0`) crosses the triangle, where the lobe jumps
/// to 0 and only its range bounds the error.
struct LobeBounds {
    lo: f32,
    hi: f32,
    error: f32,
    rounding: f32,
}

fn lobe_bounds(
    n: f32,
    c_lo: f32,
    c_hi: f32,
    (x, y): (Spread, Spread),
    first_order: f32,
    gate_crosses: bool,
) -> LobeBounds {
    // Far from the highlight: ln c ≤ c − 1 gives c^n ≤ e^(−n(1−c)) < e^(−28) < 1e-12 over
    // the whole range: a valid (and, next to any useful tolerance, zero) bound on the
    // lobe, its range and its error, with no powf (whose subnormal results, e.g.
    // 0.13^50 ≈ 5e-45, are several times slower on common CPUs).
    if n * (1.0 - c_hi) > 28.0 {
        return LobeBounds { lo: 0.0, hi: NEGLIGIBLE, error: NEGLIGIBLE, rounding: 0.0 };
    }
    let s_hi = math::powf(c_hi.max(0.0), n);
    let s_lo = math::powf(c_lo.max(0.0), n);
    // sup F' = n·c^(n−1): at c_hi for n ≥ 1, toward c_lo for n < 1.
    let slope = n * (s_hi / c_hi.max(KINK_COS)).max(s_lo / c_lo.max(KINK_COS));
    let rounding = ROUNDING * slope;
    if gate_crosses {
        return LobeBounds { lo: 0.0, hi: s_hi, error: s_hi, rounding };
    }
    let width = s_hi - s_lo;
    let error = if n == 0.0 {
        0.0 // the lobe is 1 over the lit side
    } else if c_hi <= KINK_COS || (n < 2.0 && c_lo < KINK_COS) {
        width
    } else {
        // For n ≥ 2 the curvature terms are continuous down to c = 0: evaluating them
        // from KINK_COS on changes them by a negligible amount.
        let lo = if c_lo >= KINK_COS { (c_lo, s_lo) } else { (KINK_COS, math::powf(KINK_COS, n)) };
        lobe_curvature_bound(n, lo, (c_hi, s_hi), x, y, first_order).min(width)
    };
    LobeBounds { lo: s_lo, hi: s_hi, error, rounding }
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

/// What a light does over the ball of radius `r` around `centre`.
enum LightReach {
    /// Contributes nothing anywhere on it.
    Nothing,
    /// Too close to bound anything.
    Unbounded,
    /// Varies this much.
    Spread(LightSpread),
}

/// How a light varies over the ball of radius `r` around `centre`.
fn light_spread(light: &Light, centre: Vec3, r: f32) -> LightReach {
    let incident = light.incident(centre);
    match light.source() {
        Source::Directional { to_light } => {
            if to_light == Vec3::ZERO || incident.factor == 0.0 {
                return LightReach::Nothing;
            }
            let f = incident.factor;
            LightReach::Spread(LightSpread {
                to_light,
                spread: Spread::NONE,
                factor_lo: f,
                factor_hi: f,
                factor_error: 0.0,
            })
        }
        Source::Point { .. } => {
            let d = incident.distance;
            if !(d > MIN_DISTANCE_IN_RADII * r) {
                // Also catches d = 0 and NaN.
                return LightReach::Unbounded;
            }
            // Directions toward the light from the ball: within asin(r/d) of the centre's;
            // along a segment of length |q| the direction turns at most |q|/(d − r), and
            // its tangential acceleration is at most 2|q|²/(d − r)².
            let near = d - r;
            let speed = r / near;
            let spread = Spread { cone: Cone::from_sin(r / d), speed, accel: 2.0 * speed * speed };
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
                        return LightReach::Nothing;
                    }
                    let (c_lo, c_hi) = cos_range(-incident.to_light, axis, spread.cone);
                    if c_hi < spot.cos_cutoff || c_hi <= 0.0 {
                        return LightReach::Nothing; // outside the cone everywhere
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
            LightReach::Spread(LightSpread { to_light: incident.to_light, spread, factor_lo, factor_hi, factor_error })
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
    /// `docs/shading.md`, and checked there against a dense-sampling oracle), so the
    /// choice errs on the side of the more expensive scheme.
    ///
    /// - `tolerance`: largest acceptable error per channel, in linear RGB on the unclamped
    ///   colour; e.g. `0.5 / 255.0` (half an 8-bit step in linear light; an sRGB-encoded
    ///   half step is larger in the shadows).
    /// - Cost: a few square roots and, per light, two to five `powf` (two for a triangle
    ///   away from the highlight), plus one [`Lighting::shade`] when flat shading is still
    ///   in question; no trigonometry and no per-sample work. It stops at the first light
    ///   that rules out both cheap schemes.
    /// - It catches Gouraud's classic failure: when the mirror/half-vector direction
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
    /// let shiny = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.6)).specular(Rgb::splat(0.5)).shininess(100.0).build()?;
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
        // Stated, not left to the comparisons below: with (invalid) negative light colours
        // the bounds can be negative, and `bound <= tolerance < 0` would pick flat.
        if !(tolerance >= 0.0) {
            return Scheme::Phong;
        }
        let b = bounds(lighting, material, triangle, tolerance);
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
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// // All normals +z: N·L = 1 everywhere, both cheap schemes exact.
    /// let t = Triangle::new([Vec3::ZERO, Vec3::X, Vec3::Y], [Vec3::Z; 3]);
    /// let b = Scheme::error_bounds(&s, &m, &t);
    /// assert!(b.flat.max_channel() < 1e-6 && b.gouraud.max_channel() < 1e-6);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn error_bounds(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle) -> ErrorBounds {
        bounds(lighting, material, triangle, f32::INFINITY)
    }
}

/// The bounds; as soon as both exceed `stop` (per the tests below), gives up and returns
/// [`ErrorBounds::UNBOUNDED`], which selects Phong shading all the same.
fn bounds(lighting: &Lighting<'_>, material: &Material, triangle: &Triangle, stop: f32) -> ErrorBounds {
    let (normals, face) = triangle.unit_normals();
    let axis = unit_or(normals[0] + normals[1] + normals[2], face);
    // Cone of normals around `axis`: h = max sin(θᵢ/2) = max ‖nᵢ − axis‖/2, accurate for
    // tiny angles (1 − cos θ would round to 0 below θ ≈ 3e-4).
    let h = 0.5 * normals.iter().map(|n| (*n - axis).length()).fold(0.0, f32::max);
    let cone = Cone::from_half_chord(h.min(1.0));
    if !(cone.cos >= MIN_CONE_COS) {
        return ErrorBounds::UNBOUNDED;
    }
    // Along the great-circle arcs from N(w) to the vertex normals, at constant speed φᵢ =
    // ∠(N, nᵢ) ≤ 2θ: Σ wᵢ·4sin²(φᵢ/2) = 2(1 − ‖m‖) ≤ 4 sin²(θ/2) = 4h², and
    // φ/(2 sin(φ/2)) ≤ θ/sin θ, so √(Σ wᵢφᵢ²) ≤ Φ_N = (θ/sin θ)·2h. No tangential
    // acceleration on those arcs; instead the first-order terms leave
    // ∂g/∂N · Σ wᵢ log_N(nᵢ), of length ≤ Σ wᵢ(φᵢ − sin φᵢ) ≤ (2θ/6)·Φ_N².
    let theta = 2.0 * asin_upper(h); // h ≤ 0.62 here
    let speed_n = if cone.sin > 0.0 { theta / cone.sin * 2.0 * h } else { 0.0 };
    let normal = Spread { cone, speed: speed_n, accel: 0.0 };
    let mismatch = theta * speed_n * speed_n / 3.0;

    let centre = triangle.centroid();
    let r = triangle.positions.iter().map(|p| (*p - centre).length()).fold(0.0, f32::max);
    let (to_viewer, viewer) = match lighting.viewer() {
        Viewer::Infinite(d) => (d, Spread::NONE),
        Viewer::Local(eye) => {
            let dv = eye - centre;
            let d = dv.length();
            if !(d > MIN_DISTANCE_IN_RADII * r) {
                return ErrorBounds::UNBOUNDED;
            }
            let speed = r / (d - r);
            (dv / d, Spread { cone: Cone::from_sin(r / d), speed, accel: 2.0 * speed * speed })
        }
    };
    let specular_on = material.specular != Rgb::BLACK && to_viewer != Vec3::ZERO;

    let ambient = material.emission + lighting.ambient() * material.ambient;
    let (mut lo, mut hi, mut gouraud, mut rounding) = (ambient, ambient, Rgb::BLACK, Rgb::BLACK);
    for light in lighting.lights() {
        let ls = match light_spread(light, centre, r) {
            LightReach::Nothing => continue,
            LightReach::Unbounded => return ErrorBounds::UNBOUNDED,
            LightReach::Spread(ls) => ls,
        };
        let l = ls.spread;
        // Diffuse: c = N·L over the angle at the centroid ± (θ_N + θ_L).
        let (c_lo, c_hi) = cos_range(axis, ls.to_light, normal.cone.plus(l.cone));
        if !(c_hi > 0.0) {
            if c_hi.is_nan() {
                return ErrorBounds::UNBOUNDED;
            }
            continue; // unlit everywhere: no diffuse, and the lobes are gated
        }
        let crosses = c_lo <= 0.0;
        let (d_lo, d_hi) = (c_lo.max(0.0), c_hi);
        // Interpolation remainder of c itself (F = c: F' = 1, F'' = 0), then the kink of
        // max(c, 0): at most min(c_hi, −c_lo) more.
        let c_abs = c_lo.abs().max(c_hi.abs());
        let e_c = 0.5
            * (c_abs * (normal.speed * normal.speed + l.speed * l.speed) + 2.0 * normal.speed * l.speed + l.accel)
            + mismatch;
        let kink = if crosses { c_hi.min(-c_lo) } else { 0.0 };
        let e_d = (e_c + kink).min(d_hi - d_lo);

        let lobe = if specular_on {
            match specular(material, axis, (normal, mismatch), ls.to_light, l, to_viewer, viewer, crosses) {
                Some(s) => s,
                None => return ErrorBounds::UNBOUNDED,
            }
        } else {
            LobeBounds { lo: 0.0, hi: 0.0, error: 0.0, rounding: 0.0 }
        };
        let (s_lo, s_hi, e_s) = (lobe.lo, lobe.hi, lobe.error);

        // Per channel, with the light's three colours (OpenGL 2.1 §2.14.1):
        // g = ka⊙Ia + kd⊙Id·d + ks⊙Is·s, and the light's term is f·g.
        let kd = material.diffuse * light.diffuse();
        let ks = material.specular * light.specular();
        let ka = material.ambient * light.ambient();
        let g_lo = ka + kd * d_lo + ks * s_lo;
        let g_hi = ka + kd * d_hi + ks * s_hi;
        let e_g = kd * e_d + ks * e_s;
        let (f_lo, f_hi) = (ls.factor_lo, ls.factor_hi);
        lo += g_lo * f_lo;
        hi += g_hi * f_hi;
        // I(g·f) − g·f = f·(Ig − g) + g·(If − f) + Σ wᵢ(gᵢ − g)(fᵢ − f).
        let smooth = e_g * f_hi + g_hi * ls.factor_error + (g_hi - g_lo) * (f_hi - f_lo);
        let width = g_hi * f_hi - g_lo * f_lo;
        gouraud += min_rgb(smooth, width);
        // N·L has slope 1 in its cosine: ROUNDING, like the lobe's.
        rounding += (kd * ROUNDING + ks * lobe.rounding) * f_hi;
        // Further lights only add: once both cheap schemes are out, stop.
        if gouraud.max_channel() > stop && (hi - lo).max_channel() > 2.0 * stop {
            return ErrorBounds::UNBOUNDED;
        }
    }
    // The true colour lies in [lo, hi] everywhere; flat is one colour, so its error is at
    // least half the width: only shade the flat colour when that leaves room.
    let flat_error = if (hi - lo).max_channel() > 2.0 * stop {
        Rgb::splat(f32::INFINITY)
    } else {
        let flat = lighting.shade(material, centre, face);
        let (over, under) = (hi - flat, flat - lo);
        Rgb::new(over.r.max(under.r), over.g.max(under.g), over.b.max(under.b))
    };
    let nan_to_inf = |c: Rgb| if c.is_nan() { Rgb::splat(f32::INFINITY) } else { c };
    ErrorBounds { flat: nan_to_inf(flat_error + rounding), gouraud: nan_to_inf(gouraud + rounding) }
}

/// The bounds of the material's specular lobe for one light, or `None` when the
/// half vector cannot be bounded (light and viewer nearly opposite while moving).
#[allow(clippy::too_many_arguments, reason = "a private step of `bounds`; the arguments are its local state")]
fn specular(
    material: &Material,
    axis: Vec3,
    (normal, mismatch): (Spread, f32),
    to_light: Vec3,
    light: Spread,
    to_viewer: Vec3,
    viewer: Spread,
    gate_crosses: bool,
) -> Option<LobeBounds> {
    let n = material.shininess();
    match material.lobe() {
        Lobe::BlinnPhong => {
            // c = N·H, H = normalize(L + V). With s = L + V: ‖Δs‖ ≤ ‖ΔL‖ + ‖ΔV‖, each at
            // most the chord 2·sin(θ/2) of its cone. H then stays within asin(‖Δs‖/‖s_c‖)
            // of H_c (the distance from s_c to the line of s is ‖s_c‖·sin∠ ≤ ‖Δs‖), and
            // turns at most ‖s'‖/‖s‖ ≤ (ω_L + ω_V)/(‖s_c‖ − ‖Δs‖).
            let s = to_light + to_viewer;
            let len = s.length();
            let moving = chord(light.cone) + chord(viewer.cone);
            if moving == 0.0 {
                if !(len > 0.0) {
                    // L = −V everywhere: the lobe is 0 (n > 0) or 1 (n = 0) over the lit
                    // side; its range bounds it.
                    return Some(LobeBounds { lo: 0.0, hi: 1.0, error: 1.0, rounding: 0.0 });
                }
                let (c_lo, c_hi) = cos_range(axis, s / len, normal.cone);
                return Some(lobe_bounds(n, c_lo, c_hi, (normal, Spread::NONE), mismatch, gate_crosses));
            }
            let x = moving / len;
            let sigma = len - moving;
            if !(x <= core::f32::consts::FRAC_1_SQRT_2) || !(sigma > 0.0) {
                return None;
            }
            let speed = (light.speed + viewer.speed) / sigma;
            let half = Spread {
                cone: Cone::from_sin(x),
                speed,
                // ŝ'' tangential: s''⊥/‖s‖ − 2(s'·ŝ)s'⊥/‖s‖², with ‖s''‖ ≤ ω² + α per vector.
                accel: (light.speed * light.speed + light.accel + viewer.speed * viewer.speed + viewer.accel) / sigma
                    + 2.0 * speed * speed,
            };
            let (c_lo, c_hi) = cos_range(axis, s / len, normal.cone.plus(half.cone));
            Some(lobe_bounds(n, c_lo, c_hi, (normal, half), mismatch, gate_crosses))
        }
        Lobe::Phong => {
            // c = R·V with R = 2(N·L)N − L: turning N by φ turns R by 2φ, turning L by φ
            // turns R by φ. R's path is not a great circle even when N's is, so its
            // tangential acceleration is bounded by all of
            // R'' = 2(N·L)''N + 4(N·L)'N' + 2(N·L)N'' − L'':
            // ‖R''‖ ≤ 4‖N''‖ + 3‖L''‖ + 4ω_N² + 8ω_Nω_L, with ‖X''‖ ≤ ω_X² + α_X.
            let r = axis * (2.0 * axis.dot(to_light)) - to_light;
            let mirror = Spread {
                cone: normal.cone.plus(normal.cone).plus(light.cone),
                speed: 2.0 * normal.speed + light.speed,
                accel: 8.0 * normal.speed * normal.speed
                    + 4.0 * normal.accel
                    + 3.0 * (light.speed * light.speed + light.accel)
                    + 8.0 * normal.speed * light.speed,
            };
            let (c_lo, c_hi) = cos_range(r, to_viewer, mirror.cone.plus(viewer.cone));
            // R turns twice as fast as N: twice the mean mismatch.
            Some(lobe_bounds(n, c_lo, c_hi, (mirror, viewer), 2.0 * mismatch, gate_crosses))
        }
    }
}

/// The chord `2·sin(α/2) = √(2(1 − cos α))` of a cone's angle: the largest distance
/// between two unit vectors that far apart.
#[inline]
fn chord(c: Cone) -> f32 {
    // 2 sin(α/2) = sin α / cos(α/2), cos(α/2) = √((1 + cos α)/2): stable for small α.
    if c.sin == 0.0 { if c.cos < 0.0 { 2.0 } else { 0.0 } } else { c.sin / math::sqrt(0.5 * (1.0 + c.cos)) }
}

// Hand-worked cases of the private steps.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cos_range_by_hand() {
        // γ = 60° between X and (1/2, √3/2, 0); ± 30°: cos 30° and cos 90°.
        let b = Vec3::new(0.5, 0.866_025_4, 0.0);
        let (lo, hi) = cos_range(Vec3::X, b, Cone::from_sin(0.5));
        assert!((hi - 0.866_025_4).abs() < 1e-6 && lo.abs() < 1e-6, "{lo} {hi}");
        // δ ≥ γ: the peak is reachable (sin 63° ≈ 0.891).
        assert_eq!(cos_range(Vec3::X, b, Cone::from_sin(0.891)).1, 1.0);
        // δ ≥ π − γ: the opposite direction is reachable (δ = 60° + 90° = 150°).
        let wide = Cone::from_sin(0.866_025_4).plus(Cone::from_sin(1.0));
        assert!((wide.cos + 0.866_025_4).abs() < 1e-6 && (wide.sin - 0.5).abs() < 1e-6);
        assert_eq!(cos_range(Vec3::X, b, wide).0, -1.0);
    }

    #[test]
    fn far_from_the_highlight_the_lobe_is_negligible_without_powf() {
        // n = 100, c ≤ 0.7: n(1 − c) = 30 > 28, and 0.7^100 ≈ 3.2e-16 < 1e-12.
        let none = (Spread::NONE, Spread::NONE);
        let b = lobe_bounds(100.0, 0.1, 0.7, none, 0.0, false);
        assert_eq!((b.lo, b.hi, b.error), (0.0, NEGLIGIBLE, NEGLIGIBLE));
        assert!(math::powf(0.7_f32, 100.0) <= NEGLIGIBLE);
        // Inside the threshold the power is computed: n(1 − c) = 25, 0.75^100 ≈ 3.2e-13.
        let b = lobe_bounds(100.0, 0.1, 0.75, none, 0.0, false);
        assert!((b.hi - math::powf(0.75_f32, 100.0)).abs() <= 1e-18, "{}", b.hi);
    }

    #[test]
    fn asin_upper_bounds_asin() {
        for i in 0..=100 {
            let x = i as f32 / 100.0 * core::f32::consts::FRAC_1_SQRT_2;
            assert!(asin_upper(x) >= (x as f64).asin() as f32, "x = {x}");
        }
    }

    #[test]
    fn cones_add_and_cap_at_pi() {
        // 2·asin(0.5) = 60°; + 60° = 120°; + 90° = 210° → capped at 180°.
        let c60 = Cone::from_half_chord(0.5);
        assert!((c60.cos - 0.5).abs() < 1e-6 && (c60.sin - 0.866_025_4).abs() < 1e-6);
        let c120 = c60.plus(c60);
        assert!((c120.cos + 0.5).abs() < 1e-6, "{c120:?}");
        let capped = c120.plus(Cone::from_sin(1.0));
        assert_eq!((capped.cos, capped.sin), (-1.0, 0.0));
        // The chord of 60° is 1 (an equilateral triangle with two unit sides).
        assert!((chord(c60) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn lobe_bound_at_the_peak_is_half_n_theta_squared() {
        // Only N moves, at speed Φ, and the range contains the peak: n·c^n·Φ² at c = 1 is
        // the largest curvature term (n(n−1)c^(n−2)(1 − c²) peaks at about 0.74·n), so the
        // bound is exactly ½·n·Φ².
        let phi = 0.01;
        let x = Spread { cone: Cone::from_sin(phi), speed: phi, accel: 0.0 };
        let lo = (0.99, math::powf(0.99_f32, 100.0));
        let e = lobe_curvature_bound(100.0, lo, (1.0, 1.0), x, Spread::NONE, 0.0);
        let expect = 0.5 * 100.0 * phi * phi;
        assert!((e - expect).abs() <= 1e-6 * expect, "{e} vs {expect}");
    }
}
