//! Light sources: directional and point lights, distance attenuation and spot cones,
//! with OpenGL's fixed-function semantics: one colour per light by default, or separate
//! ambient, diffuse and specular colours (`GL_AMBIENT`, `GL_DIFFUSE`, `GL_SPECULAR`).

use super::direction::{length_and_unit_between, unit_or_zero};
use super::error::{LightError, ParameterError, finite_non_negative};
use super::real::{Real, Vec3, consts};
use super::rgb::{Rgb, mul_limit};
use crate::math;

/// Where a [`Light`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Source {
    /// A light at infinity (the sun): the same direction everywhere. `to_light` is the
    /// unit direction from the surface toward the light, or zero (a light that
    /// contributes nothing).
    Directional {
        /// Unit direction toward the light (zero for a degenerate light).
        to_light: Vec3,
    },
    /// A light at a point: the direction toward it and its distance vary per point.
    Point {
        /// Position of the light, in the same space as the shaded points.
        position: Vec3,
    },
}

/// Distance attenuation of a point light: `1 / (kc + kl·d + kq·d²)`, OpenGL's
/// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION` and `GL_QUADRATIC_ATTENUATION`.
///
/// Directional lights ignore it (OpenGL: attenuation is 1 for a light at infinity).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Attenuation {
    /// `kc`, ≥ 0 (OpenGL default 1).
    pub constant: Real,
    /// `kl`, ≥ 0 per unit of distance (default 0).
    pub linear: Real,
    /// `kq`, ≥ 0 per unit of distance squared (default 0).
    pub quadratic: Real,
}

impl Attenuation {
    /// No attenuation: `kc = 1, kl = kq = 0`, OpenGL's default.
    pub const NONE: Attenuation = Attenuation { constant: 1.0, linear: 0.0, quadratic: 0.0 };

    /// The factor `1 / (kc + kl·d + kq·d²)` at distance `d` ≥ 0.
    ///
    /// In (0, 1/kc]; at `d = +∞` the limit (0, or `1/kc` without distance terms, never
    /// NaN); `+∞` when the denominator is 0 (`kc = 0` at `d = 0`: the point is
    /// at the light, where [`Lighting::shade`](super::Lighting::shade) gives the light no
    /// direction and so no contribution).
    ///
    /// ```
    /// use phong::Attenuation;
    /// let a = Attenuation { constant: 1.0, linear: 0.5, quadratic: 0.25 };
    /// assert_eq!(a.factor(2.0), 1.0 / (1.0 + 1.0 + 1.0));
    /// assert_eq!(Attenuation::NONE.factor(100.0), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn factor(&self, d: Real) -> Real {
        // `kl == 0 && kq == 0` as one integer test: both are ±0 exactly when the bits
        // of both, sign shifted out, are zero (NaN and every other value have bits left).
        if (self.linear.to_bits() | self.quadratic.to_bits()) << 1 == 0 {
            // No distance terms: independent of d, also at d = ∞. OpenGL's default
            // (kc = 1) needs no division: 1/1 = 1 exactly.
            return if self.constant == 1.0 { 1.0 } else { 1.0 / self.constant };
        }
        if d == Real::INFINITY {
            // Horner's form below would make 0·∞ = NaN for a zero `kl` or `kq`: the limit
            // is 0 if any distance term is on, else 1/kc.
            return if self.linear > 0.0 || self.quadratic > 0.0 { 0.0 } else { 1.0 / self.constant };
        }
        1.0 / (self.constant + d * (self.linear + d * self.quadratic))
    }
}

impl Default for Attenuation {
    fn default() -> Attenuation {
        Attenuation::NONE
    }
}

/// A spot cone, OpenGL's `GL_SPOT_DIRECTION`, `GL_SPOT_CUTOFF` and `GL_SPOT_EXPONENT`.
///
/// For a point whose direction seen from the light is `−L` (unit), with `D` the spot
/// direction and `c = (−L)·D`:
/// `spot = c^e` if `c ≥ cos(cutoff)` and `c > 0`, else `0`.
/// The cutoff is an angle in **radians** (OpenGL takes degrees), in [0, π/2].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(into = "super::serde_forms::SpotForm", try_from = "super::serde_forms::SpotForm"))]
pub struct Spot {
    pub(crate) direction: Vec3,
    pub(crate) cutoff: Real,
    pub(crate) cos_cutoff: Real,
    pub(crate) exponent: Real,
}

impl Spot {
    /// The unit axis of the cone, pointing from the light outward (zero if degenerate).
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::Z, Rgb::WHITE).with_spot(Vec3::new(0.0, 0.0, -2.0), 0.5, 1.0)?;
    /// assert_eq!(l.spot().unwrap().direction(), Vec3::NEG_Z);
    /// # Ok::<(), phong::LightError>(())
    /// ```
    #[must_use]
    pub fn direction(&self) -> Vec3 {
        self.direction
    }

    /// The half-angle of the cone, in radians, in [0, π/2].
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// let l = phong::Light::point(glam::Vec3::Z, Rgb::WHITE).with_spot(glam::Vec3::NEG_Z, 0.5, 1.0)?;
    /// assert_eq!(l.spot().unwrap().cutoff(), 0.5);
    /// # Ok::<(), phong::LightError>(())
    /// ```
    #[must_use]
    pub fn cutoff(&self) -> Real {
        self.cutoff
    }

    /// The spot exponent `e` ≥ 0 (0: uniform inside the cone).
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// let l = phong::Light::point(glam::Vec3::Z, Rgb::WHITE).with_spot(glam::Vec3::NEG_Z, 0.5, 8.0)?;
    /// assert_eq!(l.spot().unwrap().exponent(), 8.0);
    /// # Ok::<(), phong::LightError>(())
    /// ```
    #[must_use]
    pub fn exponent(&self) -> Real {
        self.exponent
    }

    /// The spot factor for a point seen from the light in unit direction `from_light`.
    ///
    /// `c^e` with `c = from_light·D` when `c ≥ cos(cutoff)` and `c > 0`, else 0; in [0, 1].
    /// A degenerate (zero) spot direction gives 0 everywhere. NaN in, NaN out.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::ZERO, Rgb::WHITE).with_spot(Vec3::X, 1.0, 2.0)?;
    /// let spot = l.spot().unwrap();
    /// assert_eq!(spot.factor(Vec3::X), 1.0); // on the axis
    /// let inside = spot.factor(Vec3::new(0.6, 0.8, 0.0)); // 53° < 57°: inside, 0.6²
    /// assert!((inside - 0.36).abs() < 1e-6);
    /// assert_eq!(spot.factor(Vec3::Y), 0.0); // 90°: outside
    /// # Ok::<(), phong::LightError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn factor(&self, from_light: Vec3) -> Real {
        let c = from_light.dot(self.direction);
        if c.is_nan() {
            c
        } else if c >= self.cos_cutoff && c > 0.0 {
            // c ∈ (0, 1]: powf(c, 0) = 1 gives the uniform cone.
            math::powf(c.min(1.0), self.exponent)
        } else {
            0.0
        }
    }
}

/// What a light delivers at one point: the direction toward it, its distance and the
/// product of attenuation and spot factor.
///
/// From [`Light::incident`]. A renderer casting shadow rays uses `to_light` and
/// `distance`; the shading formula uses `to_light` and `factor`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Incident {
    /// Unit direction from the point toward the light (`L`), or zero when undefined
    /// (the point is at the light, or the light is degenerate).
    pub to_light: Vec3,
    /// Distance to the light; `+∞` for a directional light.
    pub distance: Real,
    /// `attenuation × spot`, ≥ 0 (1 for an unattenuated light outside any cone).
    pub factor: Real,
}

/// A light source: where it is, its linear-RGB colours, and optionally attenuation and a
/// spot cone.
///
/// **Colours.** A light has three colours, as in OpenGL 2.1 (§2.14.1, `GL_AMBIENT`,
/// `GL_DIFFUSE`, `GL_SPECULAR`): its ambient colour `Iaᵢ` (multiplies `ka`, not gated by
/// `N·L`), its diffuse colour `Idᵢ` (multiplies `kd·max(N·L, 0)`) and its specular colour
/// `Isᵢ` (multiplies `ks·lobe`); see [`Lighting::shade`](super::Lighting::shade).
/// The constructors take **one colour** `c`, the simple form of the classic model:
/// `Idᵢ = Isᵢ = c` and `Iaᵢ = 0` (black), which is OpenGL's light 0 default (diffuse =
/// specular = white, ambient black). A one-colour light therefore adds nothing to the
/// ambient term; the scene's ambient light is [`Lighting`](super::Lighting)'s `Ia`. Set
/// the three apart with [`with_ambient`](Light::with_ambient),
/// [`with_diffuse`](Light::with_diffuse) and [`with_specular`](Light::with_specular)
/// (named, so they cannot be swapped). Colours are HDR: any value ≥ 0 is meaningful and
/// they are not validated (a NaN colour gives NaN shading).
///
/// Constructors normalise directions once, so shading never does. A zero direction (for
/// a directional light or a spot) gives a light that contributes nothing.
///
/// ```
/// use phong::{Light, Rgb};
/// use glam::Vec3;
/// let sun = Light::directional(Vec3::new(0.0, 0.0, 2.0), Rgb::WHITE);
/// let lamp = Light::point(Vec3::new(0.0, 4.0, 0.0), Rgb::new(1.0, 0.9, 0.8))
///     .with_attenuation(1.0, 0.0, 0.25)?
///     .with_spot(Vec3::NEG_Y, 0.5, 4.0)?;
/// assert_eq!(sun.incident(Vec3::ZERO).to_light, Vec3::Z);
/// assert_eq!((sun.ambient(), sun.diffuse(), sun.specular()), (Rgb::BLACK, Rgb::WHITE, Rgb::WHITE));
/// // 4 units straight below the lamp: attenuation 1 / (1 + 0.25·16) = 0.2, on the axis.
/// assert_eq!(lamp.incident(Vec3::ZERO).factor, 0.2);
/// // OpenGL-style colours: a dim blue ambient, a warm diffuse, a white highlight.
/// let gl = sun.with_ambient(Rgb::new(0.0, 0.0, 0.1)).with_diffuse(Rgb::new(1.0, 0.8, 0.6));
/// assert_eq!((gl.ambient().b, gl.diffuse().g, gl.specular()), (0.1, 0.8, Rgb::WHITE));
/// # Ok::<(), phong::LightError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(into = "super::serde_forms::LightForm", try_from = "super::serde_forms::LightForm")
)]
pub struct Light {
    pub(crate) source: Source,
    /// `Iaᵢ`, OpenGL's `GL_AMBIENT` of the light (black for a one-colour light).
    pub(crate) ambient: Rgb,
    /// `Idᵢ`, OpenGL's `GL_DIFFUSE`.
    pub(crate) diffuse: Rgb,
    /// `Isᵢ`, OpenGL's `GL_SPECULAR`.
    pub(crate) specular: Rgb,
    pub(crate) attenuation: Attenuation,
    pub(crate) spot: Option<Spot>,
}

impl Light {
    /// A light at infinity, in direction `to_light` (from the surface toward the light;
    /// any length, normalised here), of linear colour `color` (diffuse and specular;
    /// ambient black, see [`Light`]).
    ///
    /// A zero `to_light` gives a light that contributes nothing; a NaN one, or one with an
    /// infinite component (no single direction), gives NaN.
    ///
    /// ```
    /// use phong::{Light, Rgb, Source};
    /// use glam::Vec3;
    /// let l = Light::directional(Vec3::new(3.0, 0.0, 4.0), Rgb::WHITE);
    /// assert_eq!(l.source(), Source::Directional { to_light: Vec3::new(0.6, 0.0, 0.8) });
    /// ```
    #[must_use]
    pub fn directional(to_light: Vec3, color: Rgb) -> Light {
        Light {
            source: Source::Directional { to_light: unit_or_zero(to_light) },
            ambient: Rgb::BLACK,
            diffuse: color,
            specular: color,
            attenuation: Attenuation::NONE,
            spot: None,
        }
    }

    /// A light at `position`, of linear colour `color` (diffuse and specular; ambient
    /// black, see [`Light`]), unattenuated and uncut.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::new(0.0, 3.0, 4.0), Rgb::WHITE);
    /// let at_origin = l.incident(Vec3::ZERO);
    /// assert_eq!((at_origin.to_light, at_origin.distance), (Vec3::new(0.0, 0.6, 0.8), 5.0));
    /// ```
    #[must_use]
    pub fn point(position: Vec3, color: Rgb) -> Light {
        Light {
            source: Source::Point { position },
            ambient: Rgb::BLACK,
            diffuse: color,
            specular: color,
            attenuation: Attenuation::NONE,
            spot: None,
        }
    }

    /// The same light with distance attenuation `1 / (kc + kl·d + kq·d²)`.
    ///
    /// Each coefficient must be finite and ≥ 0, and at least one > 0; the error names
    /// `"attenuation.constant"`, `"attenuation.linear"`, `"attenuation.quadratic"` or
    /// `"attenuation"` (all zero). Pure inverse square (`kc = 0, kq = 1`) is allowed:
    /// the factor is then unbounded near the light. Directional lights keep the values
    /// but ignore them, as OpenGL does.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::new(2.0, 0.0, 0.0), Rgb::WHITE).with_attenuation(0.0, 0.0, 1.0)?;
    /// assert_eq!(l.incident(Vec3::ZERO).factor, 0.25); // 1/d² at d = 2
    /// assert_eq!(
    ///     Light::point(Vec3::ZERO, Rgb::WHITE).with_attenuation(1.0, -1.0, 0.0).unwrap_err().field(),
    ///     "attenuation.linear"
    /// );
    /// # Ok::<(), phong::LightError>(())
    /// ```
    pub fn with_attenuation(self, constant: Real, linear: Real, quadratic: Real) -> Result<Light, LightError> {
        let attenuation = Attenuation {
            constant: finite_non_negative("attenuation.constant", constant)?,
            linear: finite_non_negative("attenuation.linear", linear)?,
            quadratic: finite_non_negative("attenuation.quadratic", quadratic)?,
        };
        if constant == 0.0 && linear == 0.0 && quadratic == 0.0 {
            return Err(ParameterError {
                field: "attenuation",
                value: 0.0,
                expected: "at least one coefficient must be > 0",
            });
        }
        Ok(Light { attenuation, ..self })
    }

    /// The same light with a spot cone: axis `direction` (from the light outward, any
    /// length, normalised here), half-angle `cutoff` in **radians** in [0, π/2], and
    /// exponent ≥ 0 (see [`Spot`]).
    ///
    /// The error names `"spot.cutoff"` or `"spot.exponent"`. A zero `direction` gives a
    /// light that contributes nothing. For a directional light the cone is tested
    /// against `−to_light`, so it is either wholly on or wholly off, as in OpenGL.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::new(0.0, 0.0, 1.0), Rgb::WHITE).with_spot(Vec3::NEG_Z, 0.5, 0.0)?;
    /// assert_eq!(l.incident(Vec3::ZERO).factor, 1.0); // on the axis
    /// assert_eq!(l.incident(Vec3::new(1.0, 0.0, 0.0)).factor, 0.0); // 45° > 0.5 rad ≈ 28.6°
    /// assert!(Light::point(Vec3::ZERO, Rgb::WHITE).with_spot(Vec3::X, 2.0, 0.0).is_err());
    /// # Ok::<(), phong::LightError>(())
    /// ```
    pub fn with_spot(self, direction: Vec3, cutoff: Real, exponent: Real) -> Result<Light, LightError> {
        if !(0.0..=consts::FRAC_PI_2).contains(&cutoff) {
            return Err(ParameterError {
                field: "spot.cutoff",
                value: cutoff,
                expected: "must be an angle in radians in [0, pi/2]",
            });
        }
        let exponent = finite_non_negative("spot.exponent", exponent)?;
        let spot = Spot { direction: unit_or_zero(direction), cutoff, cos_cutoff: math::cos(cutoff), exponent };
        Ok(Light { spot: Some(spot), ..self })
    }

    /// The same light with another colour (e.g. to dim or tint it): diffuse and specular
    /// both become `color`; the ambient colour and everything else, including the stored
    /// normalised directions, are kept bit for bit.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// let l = Light::directional(glam::Vec3::Z, Rgb::WHITE).with_color(Rgb::splat(0.5));
    /// assert_eq!((l.diffuse(), l.specular(), l.ambient()), (Rgb::splat(0.5), Rgb::splat(0.5), Rgb::BLACK));
    /// ```
    #[must_use]
    pub fn with_color(self, color: Rgb) -> Light {
        Light { diffuse: color, specular: color, ..self }
    }

    /// The same light with ambient colour `Iaᵢ` (OpenGL's `GL_AMBIENT` of a light, default
    /// black): `att·spot·Iaᵢ ⊙ ka` is added wherever the light reaches the point, on the
    /// lit and the unlit side alike (it is not gated by `N·L`).
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let l = [Light::directional(Vec3::Z, Rgb::WHITE).with_ambient(Rgb::splat(0.5))];
    /// let scene = Lighting::new(Rgb::BLACK, &l, Viewer::OPENGL_DEFAULT);
    /// // Facing away from the light: no diffuse, but the light's ambient 0.5·0.2 remains.
    /// let c = scene.shade(&Material::OPENGL_DEFAULT, Vec3::ZERO, Vec3::NEG_Z);
    /// assert!((c.r - 0.1).abs() < 1e-7);
    /// ```
    #[must_use]
    pub fn with_ambient(self, ambient: Rgb) -> Light {
        Light { ambient, ..self }
    }

    /// The same light with diffuse colour `Idᵢ` (OpenGL's `GL_DIFFUSE`), the rest kept.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// let l = Light::directional(glam::Vec3::Z, Rgb::WHITE).with_diffuse(Rgb::new(1.0, 0.0, 0.0));
    /// assert_eq!((l.diffuse(), l.specular()), (Rgb::new(1.0, 0.0, 0.0), Rgb::WHITE));
    /// ```
    #[must_use]
    pub fn with_diffuse(self, diffuse: Rgb) -> Light {
        Light { diffuse, ..self }
    }

    /// The same light with specular colour `Isᵢ` (OpenGL's `GL_SPECULAR`), the rest kept.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// let l = Light::directional(glam::Vec3::Z, Rgb::WHITE).with_specular(Rgb::BLACK);
    /// assert_eq!((l.diffuse(), l.specular()), (Rgb::WHITE, Rgb::BLACK));
    /// ```
    #[must_use]
    pub fn with_specular(self, specular: Rgb) -> Light {
        Light { specular, ..self }
    }

    /// Where the light is.
    ///
    /// ```
    /// use phong::{Light, Rgb, Source};
    /// let l = Light::point(glam::Vec3::ONE, Rgb::WHITE);
    /// assert_eq!(l.source(), Source::Point { position: glam::Vec3::ONE });
    /// ```
    #[must_use]
    pub fn source(&self) -> Source {
        self.source
    }

    /// The light's colour: its diffuse colour `Idᵢ` (for a one-colour light, the colour
    /// it was built with, which is also its specular colour).
    ///
    /// ```
    /// let l = phong::Light::directional(glam::Vec3::Z, phong::Rgb::splat(2.0));
    /// assert_eq!(l.color(), phong::Rgb::splat(2.0));
    /// ```
    #[must_use]
    pub fn color(&self) -> Rgb {
        self.diffuse
    }

    /// The ambient colour `Iaᵢ` (`GL_AMBIENT`; black unless set with
    /// [`with_ambient`](Light::with_ambient)).
    ///
    /// ```
    /// let l = phong::Light::directional(glam::Vec3::Z, phong::Rgb::WHITE);
    /// assert_eq!(l.ambient(), phong::Rgb::BLACK);
    /// ```
    #[must_use]
    pub fn ambient(&self) -> Rgb {
        self.ambient
    }

    /// The diffuse colour `Idᵢ` (`GL_DIFFUSE`).
    ///
    /// ```
    /// let l = phong::Light::directional(glam::Vec3::Z, phong::Rgb::splat(0.5));
    /// assert_eq!(l.diffuse(), phong::Rgb::splat(0.5));
    /// ```
    #[must_use]
    pub fn diffuse(&self) -> Rgb {
        self.diffuse
    }

    /// The specular colour `Isᵢ` (`GL_SPECULAR`).
    ///
    /// ```
    /// let l = phong::Light::directional(glam::Vec3::Z, phong::Rgb::splat(0.5));
    /// assert_eq!(l.specular(), phong::Rgb::splat(0.5));
    /// ```
    #[must_use]
    pub fn specular(&self) -> Rgb {
        self.specular
    }

    /// The distance attenuation ([`Attenuation::NONE`] unless set).
    ///
    /// ```
    /// let l = phong::Light::directional(glam::Vec3::Z, phong::Rgb::WHITE);
    /// assert_eq!(l.attenuation(), phong::Attenuation::NONE);
    /// ```
    #[must_use]
    pub fn attenuation(&self) -> Attenuation {
        self.attenuation
    }

    /// The spot cone, if any.
    ///
    /// ```
    /// assert!(phong::Light::directional(glam::Vec3::Z, phong::Rgb::WHITE).spot().is_none());
    /// ```
    #[must_use]
    pub fn spot(&self) -> Option<Spot> {
        self.spot
    }

    /// Direction, distance and `attenuation × spot` factor of this light at `position`.
    ///
    /// - Directional: `to_light` as constructed, `distance = +∞`, factor = spot factor
    ///   for `−to_light` (1 without a cone).
    /// - Point: `to_light = (p_light − p) / d` with `d = ‖p_light − p‖`, factor
    ///   `attenuation(d) × spot(−to_light)`. At `d = 0`, `to_light` is zero.
    ///
    /// NaN in, NaN out.
    ///
    /// ```
    /// use phong::{Light, Rgb};
    /// use glam::Vec3;
    /// let l = Light::point(Vec3::new(0.0, 0.0, 2.0), Rgb::WHITE).with_attenuation(0.0, 1.0, 0.0)?;
    /// let i = l.incident(Vec3::ZERO);
    /// assert_eq!((i.to_light, i.distance, i.factor), (Vec3::Z, 2.0, 0.5));
    /// # Ok::<(), phong::LightError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn incident(&self, position: Vec3) -> Incident {
        let (to_light, distance, attenuation) = match &self.source {
            Source::Directional { to_light } => (*to_light, Real::INFINITY, 1.0),
            Source::Point { position: at } => {
                // Read field by field: copying the Vec3 out of the enum whole made the
                // compiler spill it as 8 + 4 bytes and reload it as 4 + 8, a
                // store-forwarding stall that cost ~12 % of `shade` (perf, benches/terms.rs).
                let light_at = Vec3::new(at.x, at.y, at.z);
                let (d, l) = length_and_unit_between(light_at, position);
                (l, d, self.attenuation.factor(d))
            }
        };
        let factor = match &self.spot {
            // ∞·0 → 0: an attenuation that overflowed (kc ≈ 0 near the light) outside the cone.
            Some(s) => mul_limit(attenuation, s.factor(-to_light)),
            // No cone: the factor is the attenuation (× 1, exactly).
            None => attenuation,
        };
        Incident { to_light, distance, factor }
    }

    /// `L` at `position`: [`incident`](Light::incident)'s `to_light` alone (the same bits),
    /// without the distance's attenuation and the spot cone.
    #[inline(always)]
    pub(crate) fn direction_at(&self, position: Vec3) -> Vec3 {
        match &self.source {
            Source::Directional { to_light } => *to_light,
            // Field by field, as in `incident`.
            Source::Point { position: at } => length_and_unit_between(Vec3::new(at.x, at.y, at.z), position).1,
        }
    }

    /// Whether [`incident`](Light::incident)'s factor is exactly 1 at every point: no spot
    /// cone, and a directional light (attenuation ignored) or no distance terms with
    /// `kc = 1` ([`Attenuation::factor`] returns 1 then, without a division).
    pub(crate) fn has_unit_factor(&self) -> bool {
        let a = self.attenuation;
        let unattenuated = (a.linear.to_bits() | a.quadratic.to_bits()) << 1 == 0 && a.constant == 1.0;
        self.spot.is_none() && (matches!(self.source, Source::Directional { .. }) || unattenuated)
    }
}

// Hand-worked cases.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opengl_light0_default_is_white_on_plus_z() {
        // OpenGL's light 0: position (0, 0, 1, 0), i.e. directional toward +z, white.
        let l = Light::directional(Vec3::Z, Rgb::WHITE);
        let i = l.incident(Vec3::new(5.0, -3.0, 2.0));
        assert_eq!((i.to_light, i.distance, i.factor), (Vec3::Z, Real::INFINITY, 1.0));
    }

    #[test]
    fn attenuation_polynomial() {
        let l = Light::point(Vec3::new(0.0, 4.0, 0.0), Rgb::WHITE).with_attenuation(1.0, 0.5, 0.25).unwrap();
        // d = 4: 1 / (1 + 2 + 4) = 1/7
        assert_eq!(l.incident(Vec3::ZERO).factor, 1.0 / 7.0);
        // Directional lights ignore attenuation.
        let d = Light::directional(Vec3::Y, Rgb::WHITE).with_attenuation(1.0, 0.5, 0.25).unwrap();
        assert_eq!(d.incident(Vec3::ZERO).factor, 1.0);
    }

    #[test]
    fn attenuation_at_infinite_distance_is_the_limit() {
        // Found by tests/bad_input.rs: 0·∞ in Horner's form gave NaN here.
        assert_eq!(Attenuation::NONE.factor(Real::INFINITY), 1.0);
        let a = Attenuation { constant: 2.0, linear: 0.0, quadratic: 0.0 };
        assert_eq!(a.factor(Real::INFINITY), 0.5);
        let q = Attenuation { constant: 1.0, linear: 0.0, quadratic: 1.0 };
        assert_eq!(q.factor(Real::INFINITY), 0.0);
        // A light 1.5·MAX away (finite points, overflowing difference): still no NaN.
        let far = Light::point(Vec3::new(0.75 * Real::MAX, 0.0, 0.0), Rgb::WHITE);
        let i = far.incident(Vec3::new(-0.75 * Real::MAX, 0.0, 0.0));
        assert_eq!((i.to_light, i.distance, i.factor), (Vec3::X, Real::INFINITY, 1.0));
    }

    #[test]
    fn attenuation_rejects_all_zero() {
        let e = Light::point(Vec3::ZERO, Rgb::WHITE).with_attenuation(0.0, 0.0, 0.0).unwrap_err();
        assert_eq!(e.field(), "attenuation");
    }

    #[test]
    fn spot_cone_and_exponent() {
        // Light at (0, 0, 4) pointing down, cutoff 45° exactly.
        let l =
            Light::point(Vec3::new(0.0, 0.0, 4.0), Rgb::WHITE).with_spot(Vec3::NEG_Z, consts::FRAC_PI_4, 2.0).unwrap();
        assert_eq!(l.incident(Vec3::ZERO).factor, 1.0);
        // (3, 0, 0): from the light the point is at (3, 0, -4)/5, c = 0.8 → 0.64.
        let f = l.incident(Vec3::new(3.0, 0.0, 0.0)).factor;
        assert!((f - 0.64).abs() <= 2.0 * Real::EPSILON, "{f}");
        // (5, 0, 0): c = 4/√41 ≈ 0.625 < cos 45° ≈ 0.707: outside.
        assert_eq!(l.incident(Vec3::new(5.0, 0.0, 0.0)).factor, 0.0);
    }

    #[test]
    fn degenerate_directions_contribute_nothing() {
        let l = Light::directional(Vec3::ZERO, Rgb::WHITE);
        assert_eq!(l.incident(Vec3::ONE).to_light, Vec3::ZERO);
        let s = Light::point(Vec3::Z, Rgb::WHITE).with_spot(Vec3::ZERO, 1.0, 0.0).unwrap();
        assert_eq!(s.incident(Vec3::ZERO).factor, 0.0);
        // At the light itself there is no direction.
        assert_eq!(Light::point(Vec3::ONE, Rgb::WHITE).incident(Vec3::ONE).to_light, Vec3::ZERO);
    }

    #[test]
    fn spot_validation_names_fields() {
        let p = Light::point(Vec3::ZERO, Rgb::WHITE);
        assert_eq!(p.with_spot(Vec3::X, -0.1, 1.0).unwrap_err().field(), "spot.cutoff");
        assert_eq!(p.with_spot(Vec3::X, Real::NAN, 1.0).unwrap_err().field(), "spot.cutoff");
        assert_eq!(p.with_spot(Vec3::X, 0.5, -1.0).unwrap_err().field(), "spot.exponent");
    }
}
