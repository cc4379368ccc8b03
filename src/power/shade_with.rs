//! The scalar sum over lights with a chosen power kernel: [`Lighting::shade_with`].

use super::PowerKernel;
use crate::{Lighting, Lobe, Material, Rgb, ShadeParts};
use glam::Vec3;

/// Below this, `‖L + V‖²` may have lost bits to underflow: the scaled path (as in
/// `reflection::blinn_phong`).
const TINY: f32 = f32::MIN_POSITIVE / f32::EPSILON;

/// `N·H` with `H = normalize(L + V)`, exactly as [`blinn_phong`](crate::reflection::blinn_phong)
/// computes it: `N·(L + V)/‖L + V‖`, scaled when `‖L + V‖²` under- or overflows, 0 for
/// `L = −V`.
#[inline(always)]
pub(crate) fn n_dot_h(n: Vec3, l: Vec3, v: Vec3) -> f32 {
    let s = l + v;
    let len2 = s.length_squared();
    if (TINY..f32::INFINITY).contains(&len2) { n.dot(s) / crate::math::sqrt(len2) } else { n_dot_h_scaled(n, s) }
}

/// The cold path of [`n_dot_h`].
#[cold]
pub(crate) fn n_dot_h_scaled(n: Vec3, s: Vec3) -> f32 {
    // A NaN normal shows even where H is undefined (L = −V), as in `shade`.
    if s.is_nan() || n.is_nan() {
        return f32::NAN;
    }
    let m = s.abs().max_element();
    if m == 0.0 {
        return 0.0;
    }
    let t = s / m; // largest component exactly ±1: ‖t‖² in [1, 3]
    n.dot(t) / crate::math::sqrt(t.length_squared())
}

impl Lighting<'_> {
    /// [`shade`](Lighting::shade) with the specular power computed by `kernel` instead of
    /// `powf`.
    ///
    /// `I = ke + Ia ⊙ ka + Σᵢ fᵢ·Iᵢ ⊙ (kd·(N·Lᵢ) + ks·k(baseᵢ))`, where `k` is the kernel
    /// and `baseᵢ` is `R·V` or `N·H` for the material's lobe. The kernel's exponent is
    /// used in place of `material.shininess()`: build it for that exponent, e.g. with
    /// [`Precision::kernel`](super::Precision::kernel). Inputs, units and edge cases are
    /// those of [`shade`](Lighting::shade) (the normal normalised, NaN in → NaN out, whatever the
    /// kernel gives for a NaN base: a NaN `R·V` or `N·H` makes the specular sum NaN); the result
    /// differs from `shade` by at most the kernel's error times `ks·Σ fᵢ·Iᵢ`. With
    /// [`Exact`](super::Exact) it equals `shade` bit for bit. `shade` itself is unchanged
    /// and does not pay for this choice.
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer, power::{Precision, PowerKernel}};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(50.0).build()?;
    /// let k = Precision::Srgb8.kernel(m.shininess());
    /// let c = scene.shade_with(&k, &m, Vec3::ZERO, Vec3::Z);
    /// // By hand: N·H = 3/√10, (N·H)^50 = 0.9^25 ≈ 0.0717898.
    /// assert!((c.r - 0.071_789_8).abs() < 0.071_789_8 * 4e-3);
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn shade_with<K: PowerKernel>(&self, kernel: &K, material: &Material, position: Vec3, normal: Vec3) -> Rgb {
        self.shade_parts_with(kernel, material, position, normal).total()
    }

    /// [`shade_parts`](Lighting::shade_parts) with the power computed by `kernel` (see
    /// [`shade_with`](Lighting::shade_with)); `shade_parts_with(..).total() == shade_with(..)`.
    ///
    /// ```
    /// use phong::{Light, Lighting, Material, Rgb, Viewer, power::Exact};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let scene = Lighting::new(Rgb::splat(0.2), &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::splat(0.2)).diffuse(Rgb::splat(0.8)).specular(Rgb::splat(0.5)).shininess(10.0).build()?;
    /// let p = scene.shade_parts_with(&Exact::new(10.0), &m, Vec3::ZERO, Vec3::Z);
    /// assert_eq!(p.specular, Rgb::splat(0.5)); // H = N: 1^10 = 1
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn shade_parts_with<K: PowerKernel>(
        &self,
        kernel: &K,
        material: &Material,
        position: Vec3,
        normal: Vec3,
    ) -> ShadeParts {
        // The loop of `shade_parts` (per-light colours, two-sided lighting, the ∞·0
        // guards), with the kernel's power in place of `powf`.
        self.sum_lights(material, position, normal, |m, n, l, v, n_dot_l| {
            let base = match m.lobe() {
                Lobe::BlinnPhong => n_dot_h(n, l, v),
                Lobe::Phong => (n * (2.0 * n_dot_l) - l).dot(v),
            };
            // A NaN base (a NaN viewer direction, say) gives NaN, as `shade` does: the
            // kernels' result for NaN is unspecified (`n = 0` gives 1).
            if base.is_nan() { f32::NAN } else { kernel.pow(base) }
        })
    }
}
