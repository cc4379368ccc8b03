//! The model: ambient light, the lights and the viewer, and the sum over lights.

use super::direction::{length_and_unit_between, unit_or_zero};
use super::light::Light;
use super::material::Material;
use super::real::{Lanes, Real, Vec3};
use super::reflection::{blinn_phong_lit, phong_lit};
use super::rgb::Rgb;
use super::viewer::Viewer;
use crate::lobe::Lobe;

/// The three sums of the illumination equation, kept apart.
///
/// What OpenGL's separate specular colour (`GL_SEPARATE_SPECULAR_COLOR`) and texturing
/// need: a texture modulates `ambient + diffuse`, and the highlight is added after.
/// [`total`](ShadeParts::total) is exactly what [`Lighting::shade`] returns.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadeParts {
    /// `ke + Ia ⊙ ka`: emission plus the ambient term.
    pub ambient: Rgb,
    /// `kd ⊙ Σᵢ fᵢ·Iᵢ·(N·Lᵢ)`, over the lights with `N·Lᵢ > 0`.
    pub diffuse: Rgb,
    /// `ks ⊙ Σᵢ fᵢ·Iᵢ·lobeᵢ`, over the lights with `N·Lᵢ > 0`.
    pub specular: Rgb,
}

impl ShadeParts {
    /// `ambient + diffuse + specular`, in that order (so it equals [`Lighting::shade`]
    /// bit for bit).
    ///
    /// ```
    /// use phong::{Rgb, ShadeParts};
    /// let p = ShadeParts { ambient: Rgb::splat(0.25), diffuse: Rgb::splat(0.5), specular: Rgb::splat(0.125) };
    /// assert_eq!(p.total(), Rgb::splat(0.875));
    /// ```
    #[inline]
    #[must_use]
    pub fn total(&self) -> Rgb {
        self.ambient + self.diffuse + self.specular
    }
}

/// A lit scene as the shading formula sees it: the ambient light `Ia`, a slice of lights,
/// the viewer, and whether back faces are lit (two-sided lighting).
///
/// Borrows the lights, so it needs no allocator (`no_std`); build it once per frame (or
/// per object) and call [`shade`](Lighting::shade) per point.
///
/// ```
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// // OpenGL's default state: scene ambient 0.2, light 0 white on +z, default material.
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
/// let c = scene.shade(&Material::OPENGL_DEFAULT, Vec3::ZERO, Vec3::Z);
/// // 0.2·0.2 + 0.8·1 = 0.84
/// assert!((c.r - 0.84).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Lighting<'a> {
    ambient: Rgb,
    lights: &'a [Light],
    viewer: Viewer,
    two_sided: bool,
    back: Option<&'a Material>,
    /// Some light has a non-black ambient colour (NaN counts): only then does the loop
    /// sum `att·spot·Iaᵢ`. Computed once in [`Lighting::new`].
    light_ambient: bool,
    /// Every light's factor (attenuation × spot) is exactly 1 everywhere: no spot cone,
    /// and directional or `kl = kq = 0`, `kc = 1` ([`Light::has_unit_factor`]). Then the
    /// loop skips the factor. Computed once in [`Lighting::new`].
    unit_factors: bool,
    /// An `Infinite` viewer's (normalised) direction is not zero (NaN counts): `V` is
    /// defined everywhere. Computed once in [`Lighting::new`]; unused for a local viewer.
    infinite_v_defined: bool,
}

impl<'a> Lighting<'a> {
    /// The scene: ambient light colour `ambient` (`Ia`, linear RGB ≥ 0), the `lights`,
    /// and the `viewer` (an `Infinite` direction is normalised here, once). One-sided
    /// (OpenGL's default, `GL_LIGHT_MODEL_TWO_SIDE = false`); see
    /// [`with_two_sided`](Lighting::with_two_sided).
    ///
    /// ```
    /// use phong::{Lighting, Rgb, Viewer};
    /// let scene = Lighting::new(Rgb::splat(0.1), &[], Viewer::Infinite(glam::Vec3::new(0.0, 0.0, 3.0)));
    /// assert_eq!(scene.viewer(), Viewer::Infinite(glam::Vec3::Z));
    /// assert!(scene.lights().is_empty() && !scene.two_sided());
    /// ```
    #[must_use]
    pub fn new(ambient: Rgb, lights: &'a [Light], viewer: Viewer) -> Lighting<'a> {
        let light_ambient = lights.iter().any(|l| l.ambient != Rgb::BLACK);
        let unit_factors = lights.iter().all(Light::has_unit_factor);
        let viewer = viewer.normalized();
        let infinite_v_defined = matches!(viewer, Viewer::Infinite(d) if d != Vec3::ZERO);
        Lighting {
            ambient,
            lights,
            viewer,
            two_sided: false,
            back: None,
            light_ambient,
            unit_factors,
            infinite_v_defined,
        }
    }

    /// The same scene with two-sided lighting on or off (OpenGL's
    /// `GL_LIGHT_MODEL_TWO_SIDE`).
    ///
    /// Two-sided: where the normal faces away from the viewer (`N·V < 0`, with `V` the
    /// direction toward the viewer at the shaded point), the point is lit as the back
    /// face: with the normal flipped (`−N`) and the [back material](Lighting::with_back_material)
    /// if one is set (else the same material). Decided per shaded point, see
    /// [`shade`](Lighting::shade). One-sided (the default): the normal is used as given,
    /// so a back face gets ambient and emission, plus only the lights on the front side
    /// of the surface (light that reaches the side the viewer does not see). Turning it
    /// off keeps a back material set, unused.
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// // Light and eye behind a surface whose normal is +z.
    /// let lights = [Light::directional(Vec3::NEG_Z, Rgb::WHITE)];
    /// let one = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::NEG_Z));
    /// let m = Material::OPENGL_DEFAULT;
    /// assert_eq!(one.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::BLACK);
    /// let two = one.with_two_sided(true);
    /// assert_eq!(two.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::splat(0.8)); // lit with N = −z
    /// ```
    #[must_use]
    pub fn with_two_sided(self, two_sided: bool) -> Lighting<'a> {
        Lighting { two_sided, ..self }
    }

    /// The same scene, two-sided, with `back` as the material of back faces (OpenGL's
    /// `GL_BACK` material): where the normal faces away from the viewer, `back` is used
    /// with the normal flipped, in place of the material passed to
    /// [`shade`](Lighting::shade).
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::NEG_Z, Rgb::WHITE)];
    /// let inside = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::new(0.0, 0.5, 0.0)).specular(Rgb::BLACK).shininess(0.0).build()?;
    /// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::NEG_Z)).with_back_material(&inside);
    /// assert!(scene.two_sided());
    /// // Seen from behind: the back material, lit with N = −z.
    /// assert_eq!(scene.shade(&Material::OPENGL_DEFAULT, Vec3::ZERO, Vec3::Z), Rgb::new(0.0, 0.5, 0.0));
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn with_back_material(self, back: &'a Material) -> Lighting<'a> {
        Lighting { two_sided: true, back: Some(back), ..self }
    }

    /// The ambient light colour `Ia`.
    ///
    /// ```
    /// let s = phong::Lighting::new(phong::Rgb::splat(0.2), &[], phong::Viewer::OPENGL_DEFAULT);
    /// assert_eq!(s.ambient(), phong::Rgb::splat(0.2));
    /// ```
    #[must_use]
    pub fn ambient(&self) -> Rgb {
        self.ambient
    }

    /// The lights.
    ///
    /// ```
    /// let l = [phong::Light::directional(glam::Vec3::Z, phong::Rgb::WHITE)];
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &l, phong::Viewer::OPENGL_DEFAULT);
    /// assert_eq!(s.lights().len(), 1);
    /// ```
    #[must_use]
    pub fn lights(&self) -> &'a [Light] {
        self.lights
    }

    /// The viewer (an `Infinite` direction normalised).
    ///
    /// ```
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &[], phong::Viewer::Local(glam::Vec3::ONE));
    /// assert_eq!(s.viewer(), phong::Viewer::Local(glam::Vec3::ONE));
    /// ```
    #[must_use]
    pub fn viewer(&self) -> Viewer {
        self.viewer
    }

    /// Whether back faces are lit (two-sided lighting, `GL_LIGHT_MODEL_TWO_SIDE`).
    ///
    /// ```
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &[], phong::Viewer::OPENGL_DEFAULT);
    /// assert!(!s.two_sided() && s.with_two_sided(true).two_sided());
    /// ```
    #[must_use]
    pub fn two_sided(&self) -> bool {
        self.two_sided
    }

    /// The back-face material, if one was set with
    /// [`with_back_material`](Lighting::with_back_material) (used only when two-sided).
    ///
    /// ```
    /// let m = phong::Material::OPENGL_DEFAULT;
    /// let s = phong::Lighting::new(phong::Rgb::BLACK, &[], phong::Viewer::OPENGL_DEFAULT);
    /// assert!(s.back_material().is_none());
    /// assert_eq!(s.with_back_material(&m).back_material(), Some(&m));
    /// ```
    #[must_use]
    pub fn back_material(&self) -> Option<&'a Material> {
        self.back
    }

    /// The material and normal a point is lit with: `(material, normal)` unless the
    /// scene is two-sided and the normal faces away from the viewer there, then
    /// `(back material or material, −normal)`.
    ///
    /// "Faces away" is `N·V < 0` with `V` the unit direction toward the viewer at
    /// `position` ([`Viewer::to_viewer`]); where `V` is undefined (`N·V = 0`) or NaN the
    /// front is used. This is the decision [`shade`](Lighting::shade) makes at each
    /// point, exposed for renderers (and the batch path) that need it.
    ///
    /// ```
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let front = Material::OPENGL_DEFAULT;
    /// let scene = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT).with_two_sided(true);
    /// assert_eq!(scene.facing(&front, Vec3::ZERO, Vec3::Z).1, Vec3::Z);
    /// assert_eq!(scene.facing(&front, Vec3::ZERO, Vec3::NEG_Z).1, Vec3::Z); // flipped
    /// ```
    #[inline]
    #[must_use]
    pub fn facing<'m>(&self, material: &'m Material, position: Vec3, normal: Vec3) -> (&'m Material, Vec3)
    where
        'a: 'm,
    {
        if self.two_sided && normal.dot(self.viewer.direction_if_normalized(position)) < 0.0 {
            (self.back.unwrap_or(material), -normal)
        } else {
            (material, normal)
        }
    }

    /// The colour of a surface point: the illumination equation of OpenGL 2.1 (§2.14.1),
    /// summed over the lights, in linear RGB.
    ///
    /// `I = ke + Ia ⊙ ka + Σᵢ fᵢ·(Iaᵢ ⊙ ka + max(N·Lᵢ, 0)·Idᵢ ⊙ kd + gᵢ·Isᵢ ⊙ ks·lobe(N, Lᵢ, V))`
    ///
    /// where `fᵢ` is light `i`'s attenuation × spot factor ([`Light::incident`]), `Iaᵢ`,
    /// `Idᵢ`, `Isᵢ` are its ambient, diffuse and specular colours (a one-colour light has
    /// `Iaᵢ = 0`, `Idᵢ = Isᵢ`: the classic `Σ fᵢ·Iᵢ ⊙ (kd·(N·Lᵢ) + ks·lobe)`), the lobe is
    /// the material's ([`phong`](super::reflection::phong) or
    /// [`blinn_phong`](super::reflection::blinn_phong)), and `gᵢ = 1` where `N·Lᵢ > 0`, else
    /// 0 (no highlight from behind). A light whose direction is undefined at the point
    /// (at a point light's position, or a zero direction) contributes nothing.
    ///
    /// Two-sided scenes ([`with_two_sided`](Lighting::with_two_sided)) first choose the
    /// side per point ([`facing`](Lighting::facing)): where `N·V < 0`, `N` becomes `−N`
    /// and the material the back material.
    ///
    /// - `position`: the point, in the same space as the lights and viewer;
    /// - `normal`: the surface normal there, pointing out of the surface, of any length:
    ///   it is normalised here, as the batch path does (one normal policy; its cost is
    ///   the `naive+N` column of `benches/terms.rs`). A zero normal has no direction:
    ///   the point gets ambient and emission only.
    ///
    /// Output: unclamped (HDR) linear RGB, ≥ 0 for valid lights; call
    /// [`Rgb::saturate`] for OpenGL's clamp, then encode to sRGB for display. No
    /// highlight where `V` is undefined (see [`Viewer`]) or where `ks = 0` (the lobe is
    /// then not evaluated at all). A NaN normal gives NaN wherever a light reaches the
    /// point; a NaN position gives NaN where it is read (point lights, a local viewer).
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.5), &lights, Viewer::Infinite(Vec3::Z));
    /// let m = Material::builder().ambient(Rgb::splat(0.5)).diffuse(Rgb::splat(0.5)).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// // 0.5·0.5 + 0.5·0.8 = 0.65
    /// let c = scene.shade(&m, Vec3::ZERO, Vec3::Z);
    /// assert!((c.g - 0.65).abs() < 1e-6);
    /// // An interpolated normal of any length gives the same colour (it is normalised).
    /// assert_eq!(scene.shade(&m, Vec3::ZERO, Vec3::new(0.0, 0.0, 3.0)), c);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    // Always inlined: called out of line, its `Vec3` arguments and `Rgb` result go through
    // memory (the caller stores the normal as 8 + 4 bytes, `shade` loads it as 4 + 8: a
    // store-forwarding stall at the head of every sample's chain) and the per-scene tests
    // are not hoisted out of the caller's loop. Left as a hint, the compiler inlined it in
    // one caller (`benches/terms.rs`) and not in another (`examples/tradeoff.rs`'s scalar
    // loop, 1.5× slower there: issue 11).
    #[inline(always)]
    #[must_use]
    pub fn shade(&self, material: &Material, position: Vec3, normal: Vec3) -> Rgb {
        let sums = self.sums(material, position, normal, own_lobe);
        // `shade_parts(..).total()`, with one NaN test on the total in place of the nine
        // products': a NaN product makes its channel of the total NaN, so a total without
        // a NaN channel had none, and the plain products are the limit products
        // (`sum_lights`). A NaN from elsewhere (∞ − ∞ within a channel, a NaN emission)
        // only takes the cold path, which gives the same bits. One lane-wise compare and
        // mask (`Vec3A::is_nan`), not a sum of the channels.
        let total = sums.plain_total(self.ambient);
        if total.is_nan() { sums.limit_parts(self.ambient).total() } else { rgb(total) }
    }

    /// [`shade`](Lighting::shade), with the emission+ambient, diffuse and specular sums
    /// returned separately; `shade_parts(..).total() == shade(..)` exactly.
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.8)).specular(Rgb::splat(0.5)).shininess(10.0).build()?;
    /// let p = scene.shade_parts(&m, Vec3::ZERO, Vec3::Z);
    /// assert!((p.ambient.r - 0.04).abs() < 1e-7);
    /// assert_eq!(p.diffuse, Rgb::splat(0.8));
    /// assert_eq!(p.specular, Rgb::splat(0.5)); // H = N: the lobe is 1
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn shade_parts(&self, material: &Material, position: Vec3, normal: Vec3) -> ShadeParts {
        self.sum_lights(material, position, normal, own_lobe)
    }

    /// The sum over lights of [`shade_parts`](Lighting::shade_parts), with the specular
    /// lobe given by `lobe(material, N, L, V, N·L)` (called only where `N·L > 0`, the
    /// factor is non-zero, `ks ≠ 0` and `V` is defined). `shade_parts` passes the
    /// material's lobe; [`shade_parts_with`](Lighting::shade_parts_with) a power kernel.
    /// The material and normal passed on are the side's (two-sided lighting).
    #[inline(always)]
    pub(crate) fn sum_lights<F>(&self, material: &Material, position: Vec3, normal: Vec3, lobe: F) -> ShadeParts
    where
        F: Fn(&Material, Vec3, Vec3, Vec3, Real) -> Real,
    {
        let sums = self.sums(material, position, normal, lobe);
        // `sum.mul_limit(k)` (∞·0 → 0) for the three sums: the plain products, unless one
        // of them is NaN (then their sum is NaN too, one test for all nine, summed as a
        // tree so that the test is resolved soon after the products), where the
        // products are taken again with the limit. Bit for bit `mul_limit`, which differs
        // from the plain product only where that product is NaN.
        let plain = sums.plain_parts(self.ambient);
        let (a, d, s) = (rgb(sums.products[0]), plain.diffuse, plain.specular);
        if (((a.r + a.g) + (a.b + d.r)) + ((d.g + d.b) + (s.r + s.g)) + s.b).is_nan() {
            sums.limit_parts(self.ambient)
        } else {
            plain
        }
    }

    /// The sums over lights before the material's colours are applied: what
    /// [`sum_lights`](Lighting::sum_lights) and [`shade`](Lighting::shade) finish, each with
    /// its own NaN test. The material and normal are the side's (two-sided lighting).
    #[inline(always)]
    fn sums<'m, F>(&self, material: &'m Material, position: Vec3, normal: Vec3, lobe: F) -> Sums<'m>
    where
        F: Fn(&Material, Vec3, Vec3, Vec3, Real) -> Real,
        'a: 'm,
    {
        // One normal policy with the batch path: the normal is normalised here (any
        // length; zero stays zero, so a zero normal is unlit; NaN stays NaN). What it
        // costs: the naive+N column of benches/terms.rs.
        let normal = unit_or_zero(normal);
        // `V` (`Viewer::direction_if_normalized`) and whether it is defined, `V ≠ 0` (also
        // true for a NaN `V`, so NaN still reaches the result), without a three-lane
        // test per sample: an infinite viewer's was tested once in `new`; for a local one
        // `‖eye − p‖ ≠ 0` exactly when `V ≠ 0` (the common path gives a unit `V` and a
        // length ≥ √TINY, the rare one `(0, 0)` for equal points and NaN in both for NaN
        // or infinite inputs).
        let (v, v_defined) = match self.viewer {
            Viewer::Infinite(d) => (d, self.infinite_v_defined),
            Viewer::Local(eye) => {
                let (len, v) = length_and_unit_between(eye, position);
                (v, len != 0.0)
            }
        };
        let (material, normal) = if self.two_sided && normal.dot(v) < 0.0 {
            (self.back.unwrap_or(material), -normal)
        } else {
            (material, normal)
        };
        // `ks ≠ 0` as one integer test: a channel is ±0 exactly when its bits, sign
        // shifted out, are zero (NaN has bits left, and `NaN ≠ 0` too).
        let specular_on = not_black(material.specular) && v_defined;
        let (diffuse, specular) = if self.unit_factors {
            self.sum_unit_factors(material, position, normal, v, specular_on, &lobe)
        } else {
            let (d, s) = self.sum_any_factors(material, position, normal, v, specular_on, &lobe);
            (lanes(d), lanes(s))
        };
        // The lights' own ambient terms, in a loop of their own so that the common scene
        // (one-colour lights, ambient black) carries no extra sum through the loop above.
        let light_ambient = if self.light_ambient {
            lanes(self.light_ambient_sum(position.x, position.y, position.z))
        } else {
            Lanes::ZERO
        };
        let products = [
            light_ambient * lanes(material.ambient),
            diffuse * lanes(material.diffuse),
            specular * lanes(material.specular),
        ];
        Sums { material, light_ambient, diffuse, specular, products }
    }

    /// The diffuse and specular sums of [`sum_lights`](Lighting::sum_lights) when every
    /// light's factor is exactly 1 (no spot cone, and directional or unattenuated:
    /// `kl = kq = 0`, `kc = 1`), OpenGL's default and the common scene: no attenuation,
    /// no `f = 0` or `f = ∞` test per light, and `1·x = x` exactly, so the bits are those
    /// of [`sum_any_factors`](Lighting::sum_any_factors).
    #[inline(always)]
    fn sum_unit_factors<F>(
        &self,
        material: &Material,
        position: Vec3,
        normal: Vec3,
        v: Vec3,
        specular_on: bool,
        lobe: &F,
    ) -> (Lanes, Lanes)
    where
        F: Fn(&Material, Vec3, Vec3, Vec3, Real) -> Real,
    {
        let mut diffuse = Lanes::ZERO;
        let mut specular = Lanes::ZERO;
        for light in self.lights {
            let l = light.direction_at(position);
            let n_dot_l = normal.dot(l);
            // The gate, as in `sum_any_factors` (f = 1 is never 0).
            if n_dot_l <= 0.0 {
                continue;
            }
            let lobe = if specular_on { lobe(material, normal, l, v, n_dot_l) } else { 0.0 };
            diffuse += lanes(light.diffuse) * n_dot_l.clamp(0.0, 1.0);
            specular += lanes(light.specular) * lobe;
        }
        (diffuse, specular)
    }

    /// The diffuse and specular sums of [`sum_lights`](Lighting::sum_lights), any factor
    /// (attenuation × spot, `0`, `∞` or NaN included).
    #[inline(always)]
    fn sum_any_factors<F>(
        &self,
        material: &Material,
        position: Vec3,
        normal: Vec3,
        v: Vec3,
        specular_on: bool,
        lobe: &F,
    ) -> (Rgb, Rgb)
    where
        F: Fn(&Material, Vec3, Vec3, Vec3, Real) -> Real,
    {
        let mut diffuse = Rgb::BLACK;
        let mut specular = Rgb::BLACK;
        for light in self.lights {
            let incident = light.incident(position);
            let l = incident.to_light;
            let f = incident.factor;
            let n_dot_l = normal.dot(l);
            // The gate: no light from behind. A NaN N·L is let through, to show in the
            // result.
            if n_dot_l <= 0.0 || f == 0.0 {
                continue;
            }
            let lobe = if specular_on { lobe(material, normal, l, v, n_dot_l) } else { 0.0 };
            if f < Real::INFINITY {
                // The common case: f finite, N·L in (0, 1] and the lobe in [0, 1], so
                // f·(N·L) and f·lobe are finite and the colour products plain.
                diffuse += light.diffuse * (f * n_dot_l.clamp(0.0, 1.0));
                specular += light.specular * (f * lobe);
            } else {
                let (d, s) = infinite_factor(light, f, n_dot_l, lobe);
                diffuse += d;
                specular += s;
            }
        }
        (diffuse, specular)
    }

    /// `Σᵢ fᵢ·Iaᵢ` over the lights that reach `position` (factor ≠ 0, direction defined):
    /// not gated by `N·L` (OpenGL: the light's ambient term has no `N·L` factor).
    #[cold]
    #[inline(never)]
    /// Takes the position's components: a `Vec3` argument would be passed through a stack
    /// copy that the inlined hot path reads back (see `direction.rs`).
    fn light_ambient_sum(&self, x: Real, y: Real, z: Real) -> Rgb {
        let position = Vec3::new(x, y, z);
        let mut sum = Rgb::BLACK;
        for light in self.lights {
            let incident = light.incident(position);
            if incident.factor != 0.0 && incident.to_light != Vec3::ZERO {
                sum += light.ambient.mul_limit(Rgb::splat(incident.factor));
            }
        }
        sum
    }
}

/// A colour as three lanes of a vector: glam's `Vec3A` is one SIMD register (for `f32`
/// on SSE2 and NEON), so the sums and products below are one instruction each, where
/// `Rgb`'s three fields compiled to a pair, a single and shuffles between them (perf,
/// `benches/terms.rs`). Lane-wise IEEE arithmetic: the same bits as `Rgb`'s.
#[inline(always)]
fn lanes(c: Rgb) -> Lanes {
    Lanes::new(c.r, c.g, c.b)
}

/// The colour in the lanes of [`lanes`].
#[inline(always)]
fn rgb(v: Lanes) -> Rgb {
    Rgb::new(v.x, v.y, v.z)
}

/// `c != Rgb::BLACK`, by the bits: `(r | g | b) << 1 != 0` (a channel is ±0 exactly when
/// its bits without the sign are zero; NaN and every other value have bits left).
#[inline(always)]
fn not_black(c: Rgb) -> bool {
    (c.r.to_bits() | c.g.to_bits() | c.b.to_bits()) << 1 != 0
}

/// The material's own lobe, `lobe(N, L, V)` ([`Lobe`]), for [`Lighting::sum_lights`].
#[inline(always)]
fn own_lobe(m: &Material, n: Vec3, l: Vec3, v: Vec3, n_dot_l: Real) -> Real {
    match m.lobe {
        Lobe::BlinnPhong => blinn_phong_lit(n, l, v, m.shininess),
        Lobe::Phong => phong_lit(n, l, v, n_dot_l, m.shininess),
    }
}

/// The sums over lights at a point, with the material of the side lit and the plain
/// products `Σ fᵢ·Iaᵢ ⊙ ka`, `Σ … ⊙ kd`, `Σ … ⊙ ks`.
#[derive(Clone, Copy)]
struct Sums<'m> {
    material: &'m Material,
    light_ambient: Lanes,
    diffuse: Lanes,
    specular: Lanes,
    /// The three sums times `ka`, `kd`, `ks`, plain (`∞·0` is NaN here).
    products: [Lanes; 3],
}

impl Sums<'_> {
    /// The parts from the plain products: right unless a product is NaN.
    #[inline(always)]
    fn plain_parts(&self, ambient: Rgb) -> ShadeParts {
        let m = self.material;
        let [a, d, s] = self.products;
        ShadeParts {
            ambient: rgb(lanes(m.emission) + (lanes(ambient) * lanes(m.ambient) + a)),
            diffuse: rgb(d),
            specular: rgb(s),
        }
    }

    /// `plain_parts(ambient).total()`, the same operations in the same order.
    #[inline(always)]
    fn plain_total(&self, ambient: Rgb) -> Lanes {
        let m = self.material;
        let [a, d, s] = self.products;
        lanes(m.emission) + (lanes(ambient) * lanes(m.ambient) + a) + d + s
    }

    /// The parts with `∞·0 → 0` in the products ([`Rgb::mul_limit`]): the rare case.
    #[inline(always)]
    fn limit_parts(&self, ambient: Rgb) -> ShadeParts {
        let m = self.material;
        let (l, d, s) = (self.light_ambient, self.diffuse, self.specular);
        let (a, d, s) = limit_products(m, l.x, l.y, l.z, d.x, d.y, d.z, s.x, s.y, s.z);
        ShadeParts { ambient: m.emission + (ambient * m.ambient + a), diffuse: d, specular: s }
    }
}

/// The three sums times the material's `ka`, `kd`, `ks` with ∞·0 → 0 ([`Rgb::mul_limit`]):
/// the rare case of [`Lighting::sum_lights`], where a plain product came out NaN.
///
/// Takes the nine components: `Rgb` arguments were passed through memory, so the hot
/// path stored all nine sums on every call, also where this is never called.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments, reason = "components, not Rgb values: see the doc comment")]
fn limit_products(
    material: &Material,
    ar: Real,
    ag: Real,
    ab: Real,
    dr: Real,
    dg: Real,
    db: Real,
    sr: Real,
    sg: Real,
    sb: Real,
) -> (Rgb, Rgb, Rgb) {
    let (ambient, diffuse, specular) = (Rgb::new(ar, ag, ab), Rgb::new(dr, dg, db), Rgb::new(sr, sg, sb));
    (ambient.mul_limit(material.ambient), diffuse.mul_limit(material.diffuse), specular.mul_limit(material.specular))
}

/// A light's diffuse and specular contributions when its factor is `+∞` or NaN (an
/// inverse-square light very close, or a NaN position): ∞·0 → 0, so a zero colour
/// channel or a zero lobe adds nothing instead of NaN; NaN is kept.
#[cold]
#[inline(never)]
fn infinite_factor(light: &Light, f: Real, n_dot_l: Real, lobe: Real) -> (Rgb, Rgb) {
    let diffuse = light.diffuse.mul_limit(Rgb::splat(f * n_dot_l.clamp(0.0, 1.0)));
    // A zero lobe adds exactly nothing (and skipping it avoids ∞·0); NaN is added.
    let specular = if lobe != 0.0 { light.specular.mul_limit(Rgb::splat(f)) * lobe } else { Rgb::BLACK };
    (diffuse, specular)
}

// Hand-worked cases, including the course notes' examples (docs/model.md) and OpenGL's default state.
#[cfg(test)]
mod tests {
    // `prop_oneof!` expands to `vec!`, which a `no_std` build (the libm feature set)
    // does not have in scope.
    #[cfg(not(feature = "std"))]
    extern crate std;
    use super::super::light::{Attenuation, Source, Spot};
    use super::super::real::Real;
    use super::*;
    use crate::math;
    use std::vec;

    fn close(a: Rgb, b: Rgb, tol: Real) -> bool {
        (a - b).abs().max_channel() <= tol
    }

    /// The sum over lights as it was before the fast path (every guard inline, `mul_limit`
    /// on every final product), kept verbatim as the reference: `sum_lights` must give its
    /// bits on every input, the rare cases included (the batch's scalar path relies on it).
    fn guarded_sum_lights<F>(
        scene: &Lighting<'_>,
        material: &Material,
        position: Vec3,
        normal: Vec3,
        lobe: F,
    ) -> ShadeParts
    where
        F: Fn(&Material, Vec3, Vec3, Vec3, Real) -> Real,
    {
        let normal = unit_or_zero(normal);
        let v = scene.viewer.direction_if_normalized(position);
        let (material, normal) = if scene.two_sided && normal.dot(v) < 0.0 {
            (scene.back.unwrap_or(material), -normal)
        } else {
            (material, normal)
        };
        let specular_on = material.specular != Rgb::BLACK && v != Vec3::ZERO;
        let mut diffuse = Rgb::BLACK;
        let mut specular = Rgb::BLACK;
        for light in scene.lights {
            let incident = light.incident(position);
            let l = incident.to_light;
            let f = incident.factor;
            let n_dot_l = normal.dot(l);
            if n_dot_l <= 0.0 || f == 0.0 {
                continue;
            }
            let lobe = if specular_on { lobe(material, normal, l, v, n_dot_l) } else { 0.0 };
            if f < Real::INFINITY {
                diffuse += light.diffuse * (f * n_dot_l.clamp(0.0, 1.0));
                specular += light.specular * (f * lobe);
            } else {
                let (d, s) = infinite_factor(light, f, n_dot_l, lobe);
                diffuse += d;
                specular += s;
            }
        }
        let light_ambient =
            if scene.light_ambient { scene.light_ambient_sum(position.x, position.y, position.z) } else { Rgb::BLACK };
        ShadeParts {
            ambient: material.emission + (scene.ambient * material.ambient + light_ambient.mul_limit(material.ambient)),
            diffuse: diffuse.mul_limit(material.diffuse),
            specular: specular.mul_limit(material.specular),
        }
    }

    /// Equal bits, or both NaN.
    fn same(a: Rgb, b: Rgb) -> bool {
        let eq = |x: Real, y: Real| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan());
        eq(a.r, b.r) && eq(a.g, b.g) && eq(a.b, b.b)
    }

    /// A number from the edges: ordinary values, ±0, tiny, huge, ±∞, NaN, or any bits.
    fn edge_real() -> impl proptest::strategy::Strategy<Value = Real> {
        use proptest::prelude::*;
        prop_oneof![
            4 => (-4.0 as Real)..4.0,
            1 => Just(0.0 as Real),
            1 => Just(-0.0 as Real),
            1 => Just(1.0 as Real),
            1 => Just(Real::MIN_POSITIVE),
            1 => Just(1e-30 as Real),
            1 => Just(Real::MAX / 2.0),
            1 => Just(Real::INFINITY),
            1 => Just(Real::NEG_INFINITY),
            1 => Just(Real::NAN),
            1 => any::<Real>(),
        ]
    }

    fn edge_vec() -> impl proptest::strategy::Strategy<Value = Vec3> {
        use proptest::prelude::*;
        prop_oneof![
            3 => ((-4.0 as Real)..4.0, (-4.0 as Real)..4.0, (-4.0 as Real)..4.0).prop_map(|(x, y, z)| Vec3::new(x, y, z)),
            1 => (edge_real(), edge_real(), edge_real()).prop_map(|(x, y, z)| Vec3::new(x, y, z)),
        ]
    }

    fn edge_rgb() -> impl proptest::strategy::Strategy<Value = Rgb> {
        use proptest::prelude::*;
        prop_oneof![
            3 => ((0.0 as Real)..2.0, (0.0 as Real)..2.0, (0.0 as Real)..2.0).prop_map(|(r, g, b)| Rgb::new(r, g, b)),
            1 => Just(Rgb::BLACK),
            1 => (edge_real(), edge_real(), edge_real()).prop_map(|(r, g, b)| Rgb::new(r, g, b)),
        ]
    }

    /// A light of any kind, with unvalidated fields (the struct is built directly), so
    /// the rare paths (∞ and NaN factors, zero directions) are reached.
    fn edge_light() -> impl proptest::strategy::Strategy<Value = Light> {
        use proptest::prelude::*;
        let source = prop_oneof![
            edge_vec().prop_map(|d| Source::Directional { to_light: unit_or_zero(d) }),
            edge_vec().prop_map(|p| Source::Point { position: p }),
        ];
        let attenuation = prop_oneof![
            2 => Just(Attenuation::NONE),
            1 => Just(Attenuation { constant: 0.0, linear: 0.0, quadratic: 1.0 }),
            1 => Just(Attenuation { constant: 2.0, linear: -0.0, quadratic: 0.0 }),
            1 => (edge_real(), edge_real(), edge_real()).prop_map(|(c, l, q)| Attenuation { constant: c, linear: l, quadratic: q }),
        ];
        let spot = prop_oneof![
            2 => Just(None),
            1 => (edge_vec(), (0.0 as Real)..1.5, (0.0 as Real)..8.0).prop_map(|(d, cutoff, e)| {
                Some(Spot { direction: unit_or_zero(d), cutoff, cos_cutoff: math::cos(cutoff), exponent: e })
            }),
        ];
        let colours = prop_oneof![
            3 => edge_rgb().prop_map(|c| (Rgb::BLACK, c, c)),
            1 => (edge_rgb(), edge_rgb(), edge_rgb()),
        ];
        (source, attenuation, spot, colours).prop_map(|(source, attenuation, spot, (ambient, diffuse, specular))| {
            Light { source, ambient, diffuse, specular, attenuation, spot }
        })
    }

    fn edge_material() -> impl proptest::strategy::Strategy<Value = Material> {
        use proptest::prelude::*;
        let lobe = prop_oneof![Just(Lobe::BlinnPhong), Just(Lobe::Phong)];
        let shininess = prop_oneof![3 => (0.0 as Real)..100.0, 1 => edge_real()];
        (edge_rgb(), edge_rgb(), edge_rgb(), edge_rgb(), shininess, lobe).prop_map(
            |(ambient, diffuse, specular, emission, shininess, lobe)| Material {
                ambient,
                diffuse,
                specular,
                emission,
                shininess,
                lobe,
            },
        )
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(4096))]

        /// `shade_parts` (and `sum_lights` with any lobe, as the power kernels use it)
        /// gives the guarded form's bits on every input: the fast path changes nothing.
        #[test]
        fn fast_path_matches_the_guarded_form_bit_for_bit(
            lights in proptest::collection::vec(edge_light(), 0..5),
            ambient in edge_rgb(),
            (local, eye) in (proptest::bool::ANY, edge_vec()),
            (two_sided, back) in (proptest::bool::ANY, proptest::option::of(edge_material())),
            material in edge_material(),
            position in edge_vec(),
            normal in edge_vec(),
            forced in edge_real(),
        ) {
            let viewer = if local { Viewer::Local(eye) } else { Viewer::Infinite(eye) };
            let mut scene = Lighting::new(ambient, &lights, viewer).with_two_sided(two_sided);
            if let Some(b) = back.as_ref() {
                scene = scene.with_back_material(b);
            }
            let own = |m: &Material, n: Vec3, l: Vec3, v: Vec3, n_dot_l: Real| match m.lobe {
                Lobe::BlinnPhong => blinn_phong_lit(n, l, v, m.shininess),
                Lobe::Phong => phong_lit(n, l, v, n_dot_l, m.shininess),
            };
            let fast = scene.shade_parts(&material, position, normal);
            let slow = guarded_sum_lights(&scene, &material, position, normal, own);
            let ok = same(fast.ambient, slow.ambient) && same(fast.diffuse, slow.diffuse) && same(fast.specular, slow.specular);
            proptest::prop_assert!(ok, "shade_parts {fast:?}, guarded {slow:?}");
            proptest::prop_assert!(same(scene.shade(&material, position, normal), slow.total()));
            // Any lobe value (a kernel's): NaN, 0, ∞ reach the rare paths of the sums.
            let fixed = |_: &Material, _: Vec3, _: Vec3, _: Vec3, _: Real| forced;
            let fast = scene.sum_lights(&material, position, normal, fixed);
            let slow = guarded_sum_lights(&scene, &material, position, normal, fixed);
            let ok = same(fast.ambient, slow.ambient) && same(fast.diffuse, slow.diffuse) && same(fast.specular, slow.specular);
            proptest::prop_assert!(ok, "sum_lights {fast:?}, guarded {slow:?}, lobe {forced}");
        }
    }

    #[test]
    fn opengl_default_state() {
        // Scene ambient 0.2, material ambient 0.2 / diffuse 0.8, light 0 white on +z,
        // infinite viewer on +z. N = +z: 0.04 + 0.8 = 0.84.
        let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::OPENGL_DEFAULT;
        assert!(close(s.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::splat(0.84), 1e-6));
        // N at 60° from the light: cos = 0.5 → 0.04 + 0.4.
        let n = Vec3::new(0.0, math::sqrt(0.75 as Real), 0.5);
        assert!(close(s.shade(&m, Vec3::ZERO, n), Rgb::splat(0.44), 1e-6));
        // Facing away: ambient only.
        assert!(close(s.shade(&m, Vec3::ZERO, Vec3::NEG_Z), Rgb::splat(0.04), 1e-7));
    }

    #[test]
    fn seed_ambient_plus_lambert_with_three_coloured_lights() {
        // I = Ia·ka + Σ Ii·kd·(N·Li), three lights, RGB throughout.
        let lights = [
            Light::directional(Vec3::Z, Rgb::new(1.0, 0.0, 0.0)),
            Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::new(0.0, 1.0, 0.0)),
            Light::directional(Vec3::new(0.0, -0.8, 0.6), Rgb::new(0.0, 0.0, 1.0)),
        ];
        let s = Lighting::new(Rgb::splat(0.1), &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::splat(1.0))
            .diffuse(Rgb::new(0.5, 0.5, 0.5))
            .specular(Rgb::BLACK)
            .shininess(0.0)
            .build()
            .unwrap();
        let c = s.shade(&m, Vec3::ZERO, Vec3::Z);
        // r: 0.1 + 0.5·1, g: 0.1 + 0.5·0.8, b: 0.1 + 0.5·0.6
        assert!(close(c, Rgb::new(0.6, 0.5, 0.4), 1e-6), "{c:?}");
    }

    #[test]
    fn highlight_has_the_light_colour_and_moves_with_the_viewer() {
        let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::new(1.0, 0.5, 0.25))];
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::splat(1.0))
            .shininess(50.0)
            .build()
            .unwrap();
        let mirror = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::new(0.0, -0.6, 0.8)));
        assert!(close(mirror.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::new(1.0, 0.5, 0.25), 1e-6));
        let above = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
        // N·H = 3/√10, (N·H)^50 = 0.9^25.
        let expect = math::powf(0.9 as Real, 25.0);
        let c = above.shade(&m, Vec3::ZERO, Vec3::Z);
        assert!((c.r - expect).abs() <= 64.0 * Real::EPSILON * expect, "{c:?}");
    }

    #[test]
    fn parts_sum_to_shade_and_emission_is_unlit() {
        let lights = [Light::point(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)];
        let s = Lighting::new(Rgb::splat(0.2), &lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
        let m = Material::builder()
            .ambient(Rgb::splat(0.3))
            .diffuse(Rgb::splat(0.6))
            .specular(Rgb::splat(0.4))
            .shininess(16.0)
            .build()
            .unwrap()
            .with_emission(Rgb::new(0.0, 0.0, 0.5))
            .unwrap();
        let p = s.shade_parts(&m, Vec3::ZERO, Vec3::Z);
        assert_eq!(p.total(), s.shade(&m, Vec3::ZERO, Vec3::Z));
        assert!(close(p.ambient, Rgb::new(0.06, 0.06, 0.56), 1e-6));
        let dark = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
        assert_eq!(dark.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::new(0.0, 0.0, 0.5));
    }

    #[test]
    fn no_highlight_where_the_viewer_direction_is_undefined() {
        let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let s = Lighting::new(Rgb::BLACK, &lights, Viewer::Local(Vec3::ZERO));
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::WHITE)
            .shininess(0.0)
            .build()
            .unwrap();
        assert_eq!(s.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::BLACK);
    }

    #[test]
    fn no_highlight_from_a_zero_infinite_viewer() {
        // `Viewer::Infinite(0)` has no direction: no highlight, as for a local eye at the
        // point. With n = 0 an evaluated lobe would be 1 (so this fails if the lobe runs).
        let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::WHITE)
            .shininess(0.0)
            .build()
            .unwrap();
        let zero = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::ZERO));
        assert_eq!(zero.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::BLACK);
        assert_eq!(zero.shade_parts(&m, Vec3::ZERO, Vec3::Z).specular, Rgb::BLACK);
        // A NaN direction is "defined" (NaN ≠ 0): it reaches the result.
        let nan = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::splat(Real::NAN)));
        assert!(nan.shade(&m, Vec3::ZERO, Vec3::Z).r.is_nan());
        // Lit from +z with the eye on +z: the lobe is 1.
        let eye = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
        assert_eq!(eye.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::WHITE);
    }

    #[test]
    fn per_light_colours_follow_opengl_2_1() {
        // One point light at (0, 0, 2) with kc = 0, kl = 0.25: att = 1/(0.25·2) = 2 at the
        // origin; eye at +z, so H = N and the lobe is 1.
        // Ia_i = (0.1, 0, 0), Id_i = (0, 0.5, 0), Is_i = (0, 0, 0.25);
        // ka = 0.5, kd = 0.8, ks = 0.4, scene Ia = 0.
        // r = 2·0.1·0.5 = 0.1; g = 2·1·0.5·0.8 = 0.8; b = 2·0.25·0.4·1 = 0.2.
        let lights = [Light::point(Vec3::new(0.0, 0.0, 2.0), Rgb::WHITE)
            .with_attenuation(0.0, 0.25, 0.0)
            .unwrap()
            .with_ambient(Rgb::new(0.1, 0.0, 0.0))
            .with_diffuse(Rgb::new(0.0, 0.5, 0.0))
            .with_specular(Rgb::new(0.0, 0.0, 0.25))];
        let s = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
        let m = Material::builder()
            .ambient(Rgb::splat(0.5))
            .diffuse(Rgb::splat(0.8))
            .specular(Rgb::splat(0.4))
            .shininess(30.0)
            .build()
            .unwrap();
        let p = s.shade_parts(&m, Vec3::ZERO, Vec3::Z);
        assert!(close(p.ambient, Rgb::new(0.1, 0.0, 0.0), 1e-7), "{p:?}");
        assert!(close(p.diffuse, Rgb::new(0.0, 0.8, 0.0), 1e-6), "{p:?}");
        assert!(close(p.specular, Rgb::new(0.0, 0.0, 0.2), 1e-6), "{p:?}");
        // Facing away from the light: the light's ambient stays (no N·L gate), the rest goes.
        let back = s.shade_parts(&m, Vec3::ZERO, Vec3::NEG_Z);
        assert!(close(back.ambient, Rgb::new(0.1, 0.0, 0.0), 1e-7), "{back:?}");
        assert_eq!((back.diffuse, back.specular), (Rgb::BLACK, Rgb::BLACK));
        // Outside a spot cone the factor is 0: nothing, not even ambient.
        let cut = [lights[0].with_spot(Vec3::Z, 0.1, 0.0).unwrap()];
        let dark = Lighting::new(Rgb::BLACK, &cut, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, Vec3::Z);
        assert_eq!(dark, Rgb::BLACK);
        // At the light itself (no direction): nothing either.
        let at = s.shade(&m, Vec3::new(0.0, 0.0, 2.0), Vec3::Z);
        assert_eq!(at, Rgb::BLACK);
    }

    #[test]
    fn one_colour_light_is_the_classic_form() {
        // A one-colour light has ambient black and equal diffuse and specular: the same
        // result as with_ambient(BLACK) and with_diffuse/with_specular of that colour.
        let c = Rgb::new(0.9, 0.6, 0.3);
        let one = [Light::directional(Vec3::new(1.0, 2.0, 3.0), c)];
        let three = [Light::directional(Vec3::new(1.0, 2.0, 3.0), Rgb::WHITE)
            .with_ambient(Rgb::BLACK)
            .with_diffuse(c)
            .with_specular(c)];
        let m = Material::builder()
            .ambient(Rgb::splat(0.2))
            .diffuse(Rgb::splat(0.6))
            .specular(Rgb::splat(0.3))
            .shininess(12.0)
            .build()
            .unwrap();
        let n = Vec3::new(0.2, 0.1, 0.9).normalize();
        let a = Lighting::new(Rgb::splat(0.1), &one, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, n);
        let b = Lighting::new(Rgb::splat(0.1), &three, Viewer::OPENGL_DEFAULT).shade(&m, Vec3::ZERO, n);
        assert_eq!(a, b);
    }

    #[test]
    fn two_sided_flips_the_normal_where_it_faces_away_from_the_viewer() {
        // Light and eye on −z, normal +z: one-sided sees the back face unlit.
        let lights = [Light::directional(Vec3::new(0.0, 0.6, -0.8), Rgb::WHITE)];
        let one = Lighting::new(Rgb::splat(0.25), &lights, Viewer::Infinite(Vec3::NEG_Z));
        let m = Material::builder()
            .ambient(Rgb::splat(0.4))
            .diffuse(Rgb::splat(0.5))
            .specular(Rgb::BLACK)
            .shininess(1.0)
            .build()
            .unwrap();
        // One-sided: ambient only, 0.25·0.4 = 0.1.
        assert!(close(one.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::splat(0.1), 1e-7));
        // Two-sided: lit with N = −z, N·L = 0.8: 0.1 + 0.5·0.8 = 0.5.
        let two = one.with_two_sided(true);
        assert!(close(two.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::splat(0.5), 1e-6));
        // Exactly the front-face result for the flipped normal.
        assert_eq!(two.shade(&m, Vec3::ZERO, Vec3::Z), one.shade(&m, Vec3::ZERO, Vec3::NEG_Z));
        // Front faces are unchanged.
        assert_eq!(two.shade(&m, Vec3::ZERO, Vec3::NEG_Z), one.shade(&m, Vec3::ZERO, Vec3::NEG_Z));
        // A back material (its emission shows it is used): 0.5 red emission + 0.25·0 + 0.
        let inside = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::BLACK)
            .shininess(0.0)
            .build()
            .unwrap()
            .with_emission(Rgb::new(0.5, 0.0, 0.0))
            .unwrap();
        let with_back = one.with_back_material(&inside);
        assert_eq!(with_back.shade(&m, Vec3::ZERO, Vec3::Z), Rgb::new(0.5, 0.0, 0.0));
        assert_eq!(with_back.shade(&m, Vec3::ZERO, Vec3::NEG_Z), one.shade(&m, Vec3::ZERO, Vec3::NEG_Z));
        // Decided per point from a local eye: the same normal is front at one point and
        // back at another. Eye at (0, 0, 1), normal +x: at (−1, 0, 0) the eye is on the
        // +x side (front), at (1, 0, 0) on the −x side (back).
        let local = Lighting::new(Rgb::BLACK, &[], Viewer::Local(Vec3::Z)).with_two_sided(true);
        assert_eq!(local.facing(&m, Vec3::new(-1.0, 0.0, 0.0), Vec3::X).1, Vec3::X);
        assert_eq!(local.facing(&m, Vec3::new(1.0, 0.0, 0.0), Vec3::X).1, Vec3::NEG_X);
        // At the eye, V is undefined: the front is used.
        assert_eq!(local.facing(&m, Vec3::Z, Vec3::X).1, Vec3::X);
    }
}
