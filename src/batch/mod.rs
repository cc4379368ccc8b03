//! Batch shading: many samples at once, structure-of-arrays in and out, vectorised.
//!
//! The same illumination equation as [`Lighting::shade`] (the reflection *model*; the
//! *shading scheme* that produces the normals, e.g. Phong shading's interpolated normals,
//! is the caller's), evaluated for slices of samples with a chosen power kernel from
//! [`power`](crate::power):
//!
//! `I = ke + Ia ⊙ ka + Σᵢ fᵢ·Iᵢ ⊙ (kd·max(N·Lᵢ, 0) + ks·k(baseᵢ))`
//!
//! - Inputs: normals as three `f32` slices `x`, `y`, `z` ([`Soa3`]), **not necessarily
//!   unit** (interpolated normals are normalised here; a zero normal is unlit); positions
//!   likewise, needed only for point lights or a [`Viewer::Local`](crate::Viewer).
//! - Output: linear RGB into three `f32` slices ([`SoaRgbMut`]), unclamped, as `shade`.
//! - Any number of lights (tested 1 to 16), both lobes, every kernel.
//!
//! Samples go through in blocks of [`LANES`](crate::power::LANES) = 16 with branch-free
//! per-lane code that the compiler vectorises. With `std`, the CPU is detected at run time
//! (AVX-512, AVX2+FMA, or the portable baseline) by `multiversion`, so a default build
//! (no `-C target-cpu`) runs AVX-512 code on a CPU that has it. Without `std` the
//! features enabled at compile time are used. Scenes whose lights are all directional and
//! whose viewer is infinite (the common "sun and camera far away" case, where `L`, `V` and
//! `H` are the same for every sample) take a hand-written loop of AVX-512 or AVX2 + FMA
//! intrinsics instead (safe code, `src/batch/uniform.rs`), 3–5× faster than the
//! auto-vectorised one. See `docs/performance.md` for measurements.
//!
//! # Agreement with the scalar path
//! Each sample equals `lighting.shade_with(kernel, material, p, n/‖n‖)` up to rounding:
//! `1/‖n‖` comes from a bit-level guess and three Newton steps, or in the hand-written loop
//! from the hardware's approximate reciprocal square root and one Newton step (a few ulp either way, much cheaper than `sqrt` and a
//! division); when `L` and `V` are the same for all samples (directional lights, infinite
//! viewer) `N·H` is `(N·(L+V))·(1/‖L+V‖)` with the reciprocal taken once per light (the
//! hand-written loop scales `N·L`, `N·H` and `N·V` by `1/‖n‖` instead of normalising `n`, and
//! forms Phong's `R·V` as `2(N·L)(N·V) − L·V`); sums use FMA where the CPU has it. Each of these moves the lobe's base by a
//! few ulp, which `x^n` amplifies by `n`. `tests/batch_matches_scalar.rs` checks that the
//! difference stays within twice the kernel's stated error plus `(n + 1)·2⁻²⁰` (relative to
//! the light's energy).

#[cfg(target_arch = "x86_64")]
mod isa;
mod simd;
#[cfg(target_arch = "x86_64")]
mod uniform;

use crate::power::{Kernel, PowerKernel, Precision};
use crate::{Lighting, Material};

/// Three `f32` slices holding the x, y and z components of a list of vectors
/// (structure of arrays). All three must have the same length.
///
/// ```
/// use phong::batch::Soa3;
/// let (x, y, z) = ([0.0_f32; 4], [0.0_f32; 4], [1.0_f32; 4]);
/// let n = Soa3 { x: &x, y: &y, z: &z };
/// assert_eq!(n.len(), Some(4));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Soa3<'a> {
    /// The x components.
    pub x: &'a [f32],
    /// The y components.
    pub y: &'a [f32],
    /// The z components.
    pub z: &'a [f32],
}

impl Soa3<'_> {
    /// The common length of the three slices, or `None` if they differ.
    ///
    /// ```
    /// use phong::batch::Soa3;
    /// assert_eq!(Soa3 { x: &[1.0], y: &[], z: &[] }.len(), None);
    /// ```
    #[must_use]
    pub fn len(&self) -> Option<usize> {
        let n = self.x.len();
        (self.y.len() == n && self.z.len() == n).then_some(n)
    }

    /// Whether the slices are all empty.
    ///
    /// ```
    /// assert!(phong::batch::Soa3 { x: &[], y: &[], z: &[] }.is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }
}

/// Three mutable `f32` slices receiving the r, g and b channels (linear RGB).
///
/// ```
/// use phong::batch::SoaRgbMut;
/// let (mut r, mut g, mut b) = ([0.0_f32; 2], [0.0_f32; 2], [0.0_f32; 2]);
/// let out = SoaRgbMut { r: &mut r, g: &mut g, b: &mut b };
/// assert_eq!(out.len(), Some(2));
/// ```
#[derive(Debug)]
pub struct SoaRgbMut<'a> {
    /// Red channel.
    pub r: &'a mut [f32],
    /// Green channel.
    pub g: &'a mut [f32],
    /// Blue channel.
    pub b: &'a mut [f32],
}

impl SoaRgbMut<'_> {
    /// The common length of the three slices, or `None` if they differ.
    ///
    /// ```
    /// use phong::batch::SoaRgbMut;
    /// let (mut r, mut g, mut b) = ([0.0_f32; 2], [0.0_f32; 1], [0.0_f32; 2]);
    /// assert_eq!(SoaRgbMut { r: &mut r, g: &mut g, b: &mut b }.len(), None);
    /// ```
    #[must_use]
    pub fn len(&self) -> Option<usize> {
        let n = self.r.len();
        (self.g.len() == n && self.b.len() == n).then_some(n)
    }

    /// Whether the slices are all empty.
    ///
    /// ```
    /// use phong::batch::SoaRgbMut;
    /// assert!(SoaRgbMut { r: &mut [], g: &mut [], b: &mut [] }.is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }
}

/// Why a batch call was refused (nothing is written then).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BatchError {
    /// The slices of the normals, positions or output differ in length.
    LengthMismatch,
    /// A point light or a local viewer needs positions, and none were given.
    PositionsRequired,
}

impl core::fmt::Display for BatchError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            BatchError::LengthMismatch => f.write_str("batch slices differ in length"),
            BatchError::PositionsRequired => f.write_str("point lights and local viewers need positions"),
        }
    }
}

impl core::error::Error for BatchError {}

/// Shades every sample with the power computed by `kernel` (built for the material's
/// exponent: its exponent replaces `material.shininess()`).
///
/// `out[i] = shade_with(kernel, material, positions[i], normals[i]/‖normals[i]‖)`, see the
/// [module docs](self) for inputs, the agreement with the scalar path and performance.
/// Errors (nothing written): [`BatchError::LengthMismatch`] if any slice length differs,
/// [`BatchError::PositionsRequired`] if positions are needed and `None`.
///
/// ```
/// use phong::batch::{shade, Soa3, SoaRgbMut};
/// use phong::power::Integer;
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::splat(0.5)).specular(Rgb::splat(0.5)).shininess(2.0).build()?;
/// // Two normals, the second unnormalised (length 2) and facing away.
/// let (x, y, z) = ([0.0, 0.0], [0.0, 0.0], [1.0, -2.0]);
/// let (mut r, mut g, mut b) = ([0.0; 2], [0.0; 2], [0.0; 2]);
/// let k = Integer::new(2.0).unwrap();
/// shade(&scene, &m, &k, Soa3 { x: &x, y: &y, z: &z }, None, SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// // By hand for N = +z: 0.5·0.8 + 0.5·(3/√10)² = 0.4 + 0.45 = 0.85.
/// assert!((r[0] - 0.85).abs() < 1e-6);
/// assert_eq!(r[1], 0.0); // N·L < 0: unlit
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shade<K: PowerKernel>(
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &K,
    normals: Soa3<'_>,
    positions: Option<Soa3<'_>>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    shade_on(Loop::Auto, lighting, material, kernel, normals, positions, out).map(|_| ())
}

/// Which loop the batch path runs: for benchmarks and tests that compare them on one machine
/// (not part of the stable API).
#[doc(hidden)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Loop {
    /// The best for this CPU and scene (what [`shade`] runs).
    Auto,
    /// The auto-vectorised block loop, even where a hand-written one applies.
    Portable,
    /// The hand-written loop on AVX2 + FMA, even where AVX-512 is available.
    Avx2,
}

/// [`shade`] on a chosen [`Loop`]; `Ok(false)` (after shading with [`Loop::Auto`]) if that
/// loop is not available for this CPU or scene (not part of the stable API).
#[doc(hidden)]
pub fn shade_on<K: PowerKernel>(
    which: Loop,
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &K,
    normals: Soa3<'_>,
    positions: Option<Soa3<'_>>,
    out: SoaRgbMut<'_>,
) -> Result<bool, BatchError> {
    let len = normals.len().ok_or(BatchError::LengthMismatch)?;
    if out.len() != Some(len) {
        return Err(BatchError::LengthMismatch);
    }
    if let Some(p) = positions
        && p.len() != Some(len)
    {
        return Err(BatchError::LengthMismatch);
    }
    let scene = simd::Scene::new(lighting, material);
    if scene.needs_positions() && positions.is_none() {
        return Err(BatchError::PositionsRequired);
    }
    Ok(simd::run(which, &scene, kernel, normals, positions, out))
}

/// [`shade`] with the kernel chosen by the output precision: the cheapest kernel meeting
/// `precision` for `material.shininess()` ([`Precision::kernel`]). Returns the kernel used.
///
/// ```
/// use phong::batch::{shade_at, Soa3, SoaRgbMut};
/// use phong::power::{PowerKernel, Precision};
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(50.0).build()?;
/// let (x, y, z) = ([0.0], [0.0], [1.0]);
/// let (mut r, mut g, mut b) = ([0.0], [0.0], [0.0]);
/// let k = shade_at(&scene, &m, Precision::Srgb8, Soa3 { x: &x, y: &y, z: &z }, None,
///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// assert_eq!(k.name(), "integer");
/// // H = N: 1^50 = 1, up to the batch's few-ulp 1/‖N‖ raised to the 50th power.
/// assert!((r[0] - 1.0).abs() < 1e-5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shade_at(
    lighting: &Lighting<'_>,
    material: &Material,
    precision: Precision,
    normals: Soa3<'_>,
    positions: Option<Soa3<'_>>,
    out: SoaRgbMut<'_>,
) -> Result<Kernel, BatchError> {
    let kernel = precision.kernel(material.shininess());
    shade_kernel(lighting, material, &kernel, normals, positions, out)?;
    Ok(kernel)
}

/// [`shade`] for a run-time [`Kernel`]: matches once and runs that kernel's monomorphised
/// loop (rather than matching per block).
///
/// ```
/// use phong::batch::{shade_kernel, Soa3, SoaRgbMut};
/// use phong::power::{Kernel, PolyFast};
/// use phong::{Lighting, Material, Rgb, Viewer};
/// let scene = Lighting::new(Rgb::splat(0.5), &[], Viewer::OPENGL_DEFAULT);
/// let m = Material::builder().ambient(Rgb::splat(0.5)).diffuse(Rgb::BLACK).specular(Rgb::BLACK).shininess(8.0).build()?;
/// let (mut r, mut g, mut b) = ([0.0; 3], [0.0; 3], [0.0; 3]);
/// let z = [1.0; 3];
/// shade_kernel(&scene, &m, &Kernel::PolyFast(PolyFast::new(8.0)), Soa3 { x: &z, y: &z, z: &z }, None,
///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// assert_eq!(g, [0.25; 3]); // ambient only: 0.5·0.5
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shade_kernel(
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &Kernel,
    normals: Soa3<'_>,
    positions: Option<Soa3<'_>>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    match kernel {
        Kernel::Exact(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::IntegerWide(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::Integer(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::PolyWide(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::PolyFine(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::PolyFast(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::Table(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::Schlick(k) => shade(lighting, material, k, normals, positions, out),
        Kernel::SphericalGaussian(k) => shade(lighting, material, k, normals, positions, out),
    }
}
