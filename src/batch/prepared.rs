//! A scene prepared once for many batch calls: the lights, the material and the kernel of
//! [`shade`](super::shade) checked and folded together a single time, then reused by every
//! call (a renderer prepares one per material per frame and shades each few thousand
//! samples with it).
//!
//! [`shade`](super::shade) prepares the scene on every call: for a six-light scene that is
//! a few hundred nanoseconds, which is nothing over 4096 samples and most of the cost over
//! a 24-pixel span. [`PreparedScene::shade`] gives the same bits as `shade` on the same
//! inputs (it runs the same loop on the same prepared scene).

use super::scene::Scene;
use super::{BatchError, Loop, Samples, SoaRgbMut, check_lengths, simd};
use crate::power::{Kernel, PowerKernel, Precision};
use crate::{Lighting, Material};

/// A [`Lighting`], a [`Material`] and a power kernel prepared once for any number of
/// [`shade`](PreparedScene::shade) calls.
///
/// Each call computes, per sample `i`, exactly what [`batch::shade`](super::shade)
/// computes with the same lighting, material and kernel (the same bits; see the
/// [module docs](super) for the agreement with the scalar path):
/// `out[i] = shade_with(kernel, material, positions[i], normals[i]/‖normals[i]‖)`, with
/// per-sample albedo as [`Samples`] says. What `shade` does once per call (the per-light
/// colour products `Iaᵢ ⊙ ka`, `Idᵢ ⊙ kd`, `Isᵢ ⊙ ks`, each directional light's half vector
/// with an infinite viewer, the range checks that pick the vector loop, the exponent check)
/// is done here once, in [`new`](PreparedScene::new).
///
/// Build it with [`new`](PreparedScene::new) for a kernel type known at compile time, or
/// with [`at`](PreparedScene::at) / [`with_kernel`](PreparedScene::with_kernel) for a
/// run-time [`Kernel`] (which then runs its own monomorphised loop, as
/// [`shade_kernel`](super::shade_kernel) does).
///
/// ```
/// use phong::batch::{PreparedScene, Samples, Soa3, SoaRgbMut};
/// use phong::power::Integer;
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
/// let lighting = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::splat(0.5)).specular(Rgb::splat(0.5)).shininess(2.0).build()?;
/// let scene = PreparedScene::new(&lighting, &m, Integer::new(2.0).unwrap())?;
/// // Two calls on the one prepared scene: N = +z, then N = −z (facing away).
/// let (mut r, mut g, mut b) = ([0.0; 1], [0.0; 1], [0.0; 1]);
/// let (x, y, z) = ([0.0], [0.0], [1.0]);
/// scene.shade(Samples::new(Soa3 { x: &x, y: &y, z: &z }), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// // By hand: 0.5·(N·L = 0.8) + 0.5·(N·H = 3/√10)² = 0.4 + 0.45 = 0.85.
/// assert!((r[0] - 0.85).abs() < 1e-6);
/// let z = [-1.0];
/// scene.shade(Samples::new(Soa3 { x: &x, y: &y, z: &z }), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// assert_eq!(r[0], 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct PreparedScene<'a, K = Kernel> {
    scene: Scene<'a>,
    kernel: K,
}

impl<'a, K: PowerKernel> PreparedScene<'a, K> {
    /// Prepares `lighting` and `material` for `kernel`, which must be built for the
    /// material's shininess (as for [`batch::shade`](super::shade)).
    ///
    /// - Cost: one pass over the lights (a few hundred nanoseconds for six), paid once
    ///   instead of per call.
    /// - Error: [`BatchError::ExponentMismatch`] if `kernel.exponent() ≠
    ///   material.shininess()`.
    /// - A run-time [`Kernel`] value as `K` runs the loop of the kernel it holds, matched
    ///   once per call (the same as [`with_kernel`](PreparedScene::with_kernel)).
    ///
    /// ```
    /// use phong::batch::{BatchError, PreparedScene};
    /// use phong::power::Integer;
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let lighting = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().shininess(8.0).build()?;
    /// assert!(PreparedScene::new(&lighting, &m, Integer::new(8.0).unwrap()).is_ok());
    /// let e = PreparedScene::new(&lighting, &m, Integer::new(4.0).unwrap()).unwrap_err();
    /// assert_eq!(e, BatchError::ExponentMismatch { kernel: 4.0, shininess: 8.0 });
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    pub fn new(lighting: &Lighting<'a>, material: &Material, kernel: K) -> Result<PreparedScene<'a, K>, BatchError> {
        PreparedScene::build(lighting, material, kernel)
    }

    fn build(lighting: &Lighting<'a>, material: &Material, kernel: K) -> Result<PreparedScene<'a, K>, BatchError> {
        // Kernels store `clamp(n, 0, f32::MAX)`; a material's shininess is already in range.
        if kernel.exponent() != material.shininess() {
            return Err(BatchError::ExponentMismatch { kernel: kernel.exponent(), shininess: material.shininess() });
        }
        Ok(PreparedScene { scene: Scene::new(lighting, material), kernel })
    }

    /// Shades every sample on the prepared scene: the same result as
    /// [`batch::shade`](super::shade) with the lighting, material and kernel this was
    /// prepared from (see [`PreparedScene`]).
    ///
    /// Errors (nothing written): [`BatchError::LengthMismatch`] if any slice's length
    /// differs from `samples.normals.x`'s, [`BatchError::PositionsRequired`] if a point
    /// light or a local viewer needs positions and `samples.positions` is `None`.
    ///
    /// ```
    /// use phong::batch::{BatchError, PreparedScene, Samples, Soa3, SoaRgbMut};
    /// use phong::power::Exact;
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// // A point light one unit above the sample at the origin: N·L = 1.
    /// let lights = [Light::point(Vec3::Z, Rgb::WHITE)];
    /// let lighting = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::WHITE).specular(Rgb::BLACK).shininess(1.0).build()?;
    /// let scene = PreparedScene::new(&lighting, &m, Exact::new(1.0))?;
    /// let (zero, one) = ([0.0], [1.0]);
    /// let n = Soa3 { x: &zero, y: &zero, z: &one };
    /// let (mut r, mut g, mut b) = ([9.0], [9.0], [9.0]);
    /// let e = scene.shade(Samples::new(n), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b });
    /// assert_eq!(e, Err(BatchError::PositionsRequired));
    /// assert_eq!(r, [9.0]); // nothing written
    /// let p = Soa3 { x: &zero, y: &zero, z: &zero };
    /// scene.shade(Samples::new(n).with_positions(p), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert!((r[0] - 1.0).abs() < 1e-6);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn shade(&self, samples: Samples<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        self.shade_on(Loop::Auto, samples, out).map(|_| ())
    }

    /// [`shade`](PreparedScene::shade) on a chosen [`Loop`]; `Ok(false)` (after shading
    /// with [`Loop::Auto`]) if that loop is not available (not part of the stable API).
    #[doc(hidden)]
    pub fn shade_on(&self, which: Loop, samples: Samples<'_>, out: SoaRgbMut<'_>) -> Result<bool, BatchError> {
        shade_scene(which, &self.scene, &self.kernel, samples, out)
    }

    /// Whether [`shade`](PreparedScene::shade) needs positions: a point (or spot) light,
    /// or a [`Viewer::Local`](crate::Viewer) eye.
    ///
    /// ```
    /// use phong::batch::PreparedScene;
    /// use phong::power::Precision;
    /// use phong::{Light, Lighting, Material, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, phong::Rgb::WHITE)];
    /// let m = Material::OPENGL_DEFAULT;
    /// let far = Lighting::new(phong::Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    /// assert!(!PreparedScene::at(&far, &m, Precision::Srgb8).needs_positions());
    /// let near = Lighting::new(phong::Rgb::BLACK, &lights, Viewer::Local(Vec3::Z));
    /// assert!(PreparedScene::at(&near, &m, Precision::Srgb8).needs_positions());
    /// ```
    #[must_use]
    pub fn needs_positions(&self) -> bool {
        self.scene.needs_positions()
    }

    /// The lighting this was prepared from.
    ///
    /// ```
    /// use phong::batch::PreparedScene;
    /// use phong::power::Precision;
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let lighting = Lighting::new(Rgb::splat(0.5), &[], Viewer::OPENGL_DEFAULT);
    /// let p = PreparedScene::at(&lighting, &Material::OPENGL_DEFAULT, Precision::Srgb8);
    /// assert_eq!(p.lighting().ambient(), Rgb::splat(0.5));
    /// ```
    #[must_use]
    pub fn lighting(&self) -> &Lighting<'a> {
        &self.scene.lighting
    }

    /// The material this was prepared from.
    ///
    /// ```
    /// use phong::batch::PreparedScene;
    /// use phong::power::Precision;
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let lighting = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let p = PreparedScene::at(&lighting, &Material::OPENGL_DEFAULT, Precision::Srgb8);
    /// assert_eq!(*p.material(), Material::OPENGL_DEFAULT);
    /// ```
    #[must_use]
    pub fn material(&self) -> &Material {
        &self.scene.material
    }

    /// The kernel the power is computed with.
    ///
    /// ```
    /// use phong::batch::PreparedScene;
    /// use phong::power::{PowerKernel, Precision};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let lighting = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().shininess(50.0).build()?;
    /// assert_eq!(PreparedScene::at(&lighting, &m, Precision::Srgb8).kernel().name(), "integer");
    /// # Ok::<(), phong::MaterialError>(())
    /// ```
    #[must_use]
    pub fn kernel(&self) -> &K {
        &self.kernel
    }
}

/// The checks of every prepared call, then the loop.
fn shade_scene<K: PowerKernel>(
    which: Loop,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<bool, BatchError> {
    check_lengths(&samples, &out)?;
    let needs = scene.needs_positions();
    if needs && samples.positions.is_none() {
        return Err(BatchError::PositionsRequired);
    }
    // Positions no light and no viewer reads are not loaded (the reference ignores them too).
    let samples = if needs { samples } else { Samples { positions: None, ..samples } };
    // A direct call, not through a function pointer: a run-time `Kernel` reaches its
    // concrete kernel's loop in `simd::run`, and the no-panic proof sees through it.
    Ok(simd::run(which, scene, kernel, samples, out))
}

/// A [`PreparedScene`] borrowing its kernel, for the spans' chunk loop: one preparation
/// per span rather than per chunk (crate-internal; the same bits as `PreparedScene`).
pub(crate) struct SceneRef<'a, 'k, K> {
    scene: Scene<'a>,
    kernel: &'k K,
}

impl<'a, 'k, K: PowerKernel> SceneRef<'a, 'k, K> {
    /// As [`PreparedScene::new`].
    pub(crate) fn new(lighting: &Lighting<'a>, material: &Material, kernel: &'k K) -> Result<Self, BatchError> {
        SceneRef::build(lighting, material, kernel)
    }

    fn build(lighting: &Lighting<'a>, material: &Material, kernel: &'k K) -> Result<Self, BatchError> {
        if kernel.exponent() != material.shininess() {
            return Err(BatchError::ExponentMismatch { kernel: kernel.exponent(), shininess: material.shininess() });
        }
        Ok(SceneRef { scene: Scene::new(lighting, material), kernel })
    }

    /// As [`PreparedScene::shade`].
    pub(crate) fn shade(&self, samples: Samples<'_>, out: SoaRgbMut<'_>) -> Result<(), BatchError> {
        shade_scene(Loop::Auto, &self.scene, self.kernel, samples, out).map(|_| ())
    }
}

impl<'a, 'k> SceneRef<'a, 'k, Kernel> {
    /// As [`PreparedScene::with_kernel`].
    pub(crate) fn with_kernel(
        lighting: &Lighting<'a>,
        material: &Material,
        kernel: &'k Kernel,
    ) -> Result<Self, BatchError> {
        SceneRef::build(lighting, material, kernel)
    }
}

impl<'a> PreparedScene<'a, Kernel> {
    /// Prepares `lighting` and `material` for a run-time [`Kernel`], which then runs its own
    /// monomorphised loop (matched once per call, as [`shade_kernel`](super::shade_kernel)).
    ///
    /// Error: [`BatchError::ExponentMismatch`] if `kernel.exponent() ≠ material.shininess()`.
    ///
    /// ```
    /// use phong::batch::{PreparedScene, Soa3, SoaRgbMut};
    /// use phong::power::{Kernel, PolyFast};
    /// use phong::{Lighting, Material, Rgb, Viewer};
    /// let lighting = Lighting::new(Rgb::splat(0.5), &[], Viewer::OPENGL_DEFAULT);
    /// let m = Material::builder().ambient(Rgb::splat(0.5)).diffuse(Rgb::BLACK).specular(Rgb::BLACK).shininess(8.0).build()?;
    /// let scene = PreparedScene::with_kernel(&lighting, &m, Kernel::PolyFast(PolyFast::new(8.0)))?;
    /// let (mut r, mut g, mut b) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    /// let z = [1.0; 3];
    /// scene.shade(Soa3 { x: &z, y: &z, z: &z }.into(), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// assert_eq!(g, [0.25; 3]); // ambient only: 0.5·0.5
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_kernel(
        lighting: &Lighting<'a>,
        material: &Material,
        kernel: Kernel,
    ) -> Result<PreparedScene<'a, Kernel>, BatchError> {
        PreparedScene::build(lighting, material, kernel)
    }

    /// Prepares `lighting` and `material` with the kernel chosen by the output precision:
    /// the cheapest kernel meeting `precision` for `material.shininess()`
    /// ([`Precision::kernel`]), as [`shade_at`](super::shade_at) chooses it. Never fails:
    /// that kernel is built for the material's own exponent.
    ///
    /// ```
    /// use phong::batch::{PreparedScene, Soa3, SoaRgbMut};
    /// use phong::power::Precision;
    /// use phong::{Light, Lighting, Material, Rgb, Viewer};
    /// use glam::Vec3;
    /// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    /// let lighting = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
    /// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(50.0).build()?;
    /// let scene = PreparedScene::at(&lighting, &m, Precision::Srgb8);
    /// let (x, y, z) = ([0.0], [0.0], [1.0]);
    /// let (mut r, mut g, mut b) = ([0.0], [0.0], [0.0]);
    /// scene.shade(Soa3 { x: &x, y: &y, z: &z }.into(), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
    /// // H = N: 1^50 = 1, up to the batch's few-ulp 1/‖N‖ raised to the 50th power.
    /// assert!((r[0] - 1.0).abs() < 1e-5);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[must_use]
    pub fn at(lighting: &Lighting<'a>, material: &Material, precision: Precision) -> PreparedScene<'a, Kernel> {
        // `Precision::kernel` builds the kernel for the exponent it is given.
        let kernel = precision.kernel(material.shininess());
        PreparedScene { scene: Scene::new(lighting, material), kernel }
    }
}
