//! Batch shading: many samples at once, structure-of-arrays in and out, vectorised.
//!
//! The same illumination equation as [`Lighting::shade`] (the reflection *model*; the
//! *shading scheme* that produces the normals, e.g. Phong shading's interpolated normals,
//! is the caller's), evaluated for slices of samples with a chosen power kernel from
//! [`power`](crate::power) (OpenGL 2.1 §2.14.1, per light `i`):
//!
//! `I = ke + Ia ⊙ ka + Σᵢ fᵢ·(Iaᵢ ⊙ ka + max(N·Lᵢ, 0)·Idᵢ ⊙ kd ⊙ A_d + gᵢ·Isᵢ ⊙ ks ⊙ A_s·k(baseᵢ))`
//!
//! - Inputs ([`Samples`]): normals as three `f32` slices `x`, `y`, `z` ([`Soa3`]), **not
//!   necessarily unit** (normalised here; a zero normal is unlit); positions likewise,
//!   needed only for point lights or a [`Viewer::Local`](crate::Viewer); optionally
//!   per-sample diffuse and specular colours `A_d`, `A_s` ([`SoaRgb`], 1 when not given).
//! - Output: linear RGB into three `f32` slices ([`SoaRgbMut`]), unclamped, as `shade`.
//! - A scene shaded by many calls (a renderer's few thousand samples at a time, per
//!   material) is prepared once with [`PreparedScene`]: the same bits as [`shade`], without
//!   preparing the lights on every call.
//! - Any number of lights (tested 1 to 20), directional, point and spot, any mix; infinite
//!   and local viewers; both lobes; two-sided lighting ([`Lighting::with_two_sided`]);
//!   every kernel.
//!
//! One hand-written vector loop shades every scene (`src/batch/registers.rs`, safe code):
//! AVX-512 or AVX2 + FMA intrinsics where the CPU has them (detected at run time with
//! `std`, so a default build runs AVX-512 on a CPU that has it), else the same loop over
//! lane arrays that the compiler vectorises (`multiversion` compiles it per target). See
//! `docs/performance.md` for measurements.
//!
//! # Agreement with the scalar path
//! The reference for sample `i` is `parts = lighting.shade_parts_with(kernel, material, pᵢ,
//! n̂ᵢ)` with `n̂ᵢ = nᵢ/‖nᵢ‖` (computed in f64 and rounded once; zero stays zero; a NaN or
//! infinite component gives NaN), and `refᵢ = parts.ambient + A_d ⊙ parts.diffuse + A_s ⊙
//! parts.specular` (products with `∞·0 → 0`), which is `shade_with` itself without albedo.
//!
//! - **Class.** Every output channel has the reference's class: NaN, +∞, −∞ or finite, on
//!   every loop and for every input bit pattern. The loop keeps only samples in a range
//!   where both paths are provably finite (see `src/batch/registers.rs`: ordinary normals,
//!   differences, factors and scene values, and no decision taken within 2⁻²⁰ of its
//!   threshold); every other sample is shaded by the reference itself, one at a time, on a
//!   cold path (`src/batch/rare.rs`), so it gets the reference's bits.
//! - **Value.** Where the loop shades a sample, each channel differs from the reference by
//!   at most `E·(2·ε_k + β(n) + e_spot·2⁻²⁰ + 2⁻¹⁶)`, where `E = |parts.ambient| + Σᵢ fᵢ·(|Iaᵢ ⊙
//!   ka| + |Idᵢ ⊙ kd ⊙ A_d| + |Isᵢ ⊙ ks ⊙ A_s|)` is the energy at the sample, `ε_k` the kernel's
//!   stated relative error, `e_spot` the largest spot exponent, and `β(n)` the lobe base's
//!   difference through `x^n`: the bases differ by at most 2⁻²⁰ (absolute), so
//!   `β(n) = (n + 1)·2⁻²⁰` for `n ≥ 1` (`|aⁿ − bⁿ| ≤ n·|a − b|` on [0, 1]) and
//!   `β(n) = 2^(−20·n) + 2⁻²⁰` for `n < 1` (`|aⁿ − bⁿ| ≤ |a − b|ⁿ`: `xⁿ` is ill-conditioned near
//!   0 there; at `n = 0.25` that is 3.1e-2 of the energy, where `x^n` itself moves from
//!   0 to 0.03 between `x = 0` and `x = 2⁻²⁰`).
//!
//! Where the rounding comes from: `1/‖X‖` is the hardware's approximate reciprocal square
//! root and one Newton step (a few ulp; the portable loop: a bit-level guess and three
//! steps); `N` is never normalised (`N̂·X = (N·X)·(1/‖N‖)`), Phong's `R·V` is
//! `2(N̂·L)(N̂·V) − L·V`, `H` is uniform per directional light with an infinite viewer, the
//! light's colours are multiplied by the reflectances once per call, and sums use FMA where
//! the CPU has it. `tests/batch_matches_scalar.rs` checks the bound on realistic scenes,
//! `tests/batch_contract.rs` class and bound over arbitrary bits, on every loop.

// Top-down: the entry points here, then the prepared scene, the choice of loop, the loop
// and its per-sample path, then the instruction sets the loop is written over.
mod isa;
#[cfg(feature = "rayon")]
mod par;
mod prepared;
mod rare;
mod registers;
mod scene;
mod simd;
#[cfg(all(target_arch = "x86_64", feature = "simd"))]
mod x86;

use crate::power::{Kernel, PowerKernel, Precision};
use crate::{Lighting, Material};

pub use prepared::PreparedScene;
pub(crate) use prepared::SceneRef;

#[cfg(feature = "rayon")]
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub use par::{PAR_CHUNK, par_shade, par_shade_at};

/// The common length of three slices, or `None` if they differ: the `len` of every SoA type.
#[inline]
fn common_len(a: usize, b: usize, c: usize) -> Option<usize> {
    (b == a && c == a).then_some(a)
}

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
        common_len(self.x.len(), self.y.len(), self.z.len())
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

/// Three mutable `f32` slices receiving the x, y and z components of a list of vectors
/// (structure of arrays), e.g. the normals and positions a span interpolates
/// ([`PhongShading::interpolate`](crate::shading::PhongShading::interpolate)). All three
/// must have the same length.
///
/// ```
/// use phong::batch::Soa3Mut;
/// let (mut x, mut y, mut z) = ([0.0_f32; 3], [0.0_f32; 3], [0.0_f32; 3]);
/// let v = Soa3Mut { x: &mut x, y: &mut y, z: &mut z };
/// assert_eq!(v.len(), Some(3));
/// ```
#[derive(Debug)]
pub struct Soa3Mut<'a> {
    /// The x components.
    pub x: &'a mut [f32],
    /// The y components.
    pub y: &'a mut [f32],
    /// The z components.
    pub z: &'a mut [f32],
}

impl Soa3Mut<'_> {
    /// The common length of the three slices, or `None` if they differ.
    ///
    /// ```
    /// use phong::batch::Soa3Mut;
    /// let (mut x, mut y, mut z) = ([0.0_f32; 3], [0.0_f32; 2], [0.0_f32; 3]);
    /// assert_eq!(Soa3Mut { x: &mut x, y: &mut y, z: &mut z }.len(), None);
    /// ```
    #[must_use]
    pub fn len(&self) -> Option<usize> {
        common_len(self.x.len(), self.y.len(), self.z.len())
    }

    /// Whether the slices are all empty.
    ///
    /// ```
    /// use phong::batch::Soa3Mut;
    /// assert!(Soa3Mut { x: &mut [], y: &mut [], z: &mut [] }.is_empty());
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
        common_len(self.r.len(), self.g.len(), self.b.len())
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

/// Three `f32` slices holding per-sample linear RGB colours (structure of arrays), e.g. a
/// texture's albedo looked up per sample. All three must have the same length.
///
/// ```
/// use phong::batch::SoaRgb;
/// let (r, g, b) = ([1.0_f32; 3], [0.5_f32; 3], [0.25_f32; 3]);
/// assert_eq!(SoaRgb { r: &r, g: &g, b: &b }.len(), Some(3));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct SoaRgb<'a> {
    /// Red channel.
    pub r: &'a [f32],
    /// Green channel.
    pub g: &'a [f32],
    /// Blue channel.
    pub b: &'a [f32],
}

impl SoaRgb<'_> {
    /// The common length of the three slices, or `None` if they differ.
    ///
    /// ```
    /// use phong::batch::SoaRgb;
    /// assert_eq!(SoaRgb { r: &[1.0], g: &[1.0], b: &[] }.len(), None);
    /// ```
    #[must_use]
    pub fn len(&self) -> Option<usize> {
        common_len(self.r.len(), self.g.len(), self.b.len())
    }

    /// Whether the slices are all empty.
    ///
    /// ```
    /// assert!(phong::batch::SoaRgb { r: &[], g: &[], b: &[] }.is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == Some(0)
    }
}

/// What a batch call shades: per sample a normal and, where needed, a position, and
/// optionally per-sample colours that multiply the material's reflectances.
///
/// - `normals`: not necessarily unit (normalised here; a zero normal is unlit).
/// - `positions`: needed by point lights and a [`Viewer::Local`](crate::Viewer).
/// - `diffuse`: per-sample albedo `A_d ≥ 0`, multiplying `kd` (a texture's colour).
/// - `specular`: per-sample `A_s ≥ 0`, multiplying `ks` (a specular map).
///
/// With albedo, sample `i` is `ambient + A_d[i] ⊙ diffuse + A_s[i] ⊙ specular`, where
/// `ambient`, `diffuse` and `specular` are the parts of
/// [`Lighting::shade_parts_with`](crate::Lighting::shade_parts_with) for that sample: the
/// albedo multiplies the lit terms only, not `ke + Ia ⊙ ka` (give a material whose `ka` is 0
/// and add a textured ambient yourself if you need one).
///
/// ```
/// use phong::batch::{Samples, Soa3, SoaRgb};
/// let (x, y, z) = ([0.0_f32; 2], [0.0_f32; 2], [1.0_f32; 2]);
/// let (r, g, b) = ([1.0_f32; 2], [0.5_f32; 2], [0.0_f32; 2]);
/// let s = Samples::new(Soa3 { x: &x, y: &y, z: &z }).with_diffuse(SoaRgb { r: &r, g: &g, b: &b });
/// assert!(s.positions.is_none() && s.diffuse.is_some() && s.specular.is_none());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Samples<'a> {
    /// The normals.
    pub normals: Soa3<'a>,
    /// The positions, if any.
    pub positions: Option<Soa3<'a>>,
    /// Per-sample diffuse albedo (multiplies `kd`), if any.
    pub diffuse: Option<SoaRgb<'a>>,
    /// Per-sample specular colour (multiplies `ks`), if any.
    pub specular: Option<SoaRgb<'a>>,
}

impl<'a> Samples<'a> {
    /// Normals only: no positions, no per-sample colours.
    ///
    /// ```
    /// use phong::batch::{Samples, Soa3};
    /// let z = [1.0_f32];
    /// assert!(Samples::new(Soa3 { x: &z, y: &z, z: &z }).positions.is_none());
    /// ```
    #[must_use]
    pub fn new(normals: Soa3<'a>) -> Samples<'a> {
        Samples { normals, positions: None, diffuse: None, specular: None }
    }

    /// With positions (for point lights and a local viewer).
    ///
    /// ```
    /// use phong::batch::{Samples, Soa3};
    /// let z = [1.0_f32];
    /// let s = Samples::new(Soa3 { x: &z, y: &z, z: &z }).with_positions(Soa3 { x: &z, y: &z, z: &z });
    /// assert!(s.positions.is_some());
    /// ```
    #[must_use]
    pub fn with_positions(self, positions: Soa3<'a>) -> Samples<'a> {
        Samples { positions: Some(positions), ..self }
    }

    /// With a per-sample diffuse albedo (multiplies `kd`).
    ///
    /// ```
    /// use phong::batch::{Samples, Soa3, SoaRgb};
    /// let z = [1.0_f32];
    /// let s = Samples::new(Soa3 { x: &z, y: &z, z: &z }).with_diffuse(SoaRgb { r: &z, g: &z, b: &z });
    /// assert!(s.diffuse.is_some());
    /// ```
    #[must_use]
    pub fn with_diffuse(self, diffuse: SoaRgb<'a>) -> Samples<'a> {
        Samples { diffuse: Some(diffuse), ..self }
    }

    /// With a per-sample specular colour (multiplies `ks`).
    ///
    /// ```
    /// use phong::batch::{Samples, Soa3, SoaRgb};
    /// let z = [1.0_f32];
    /// let s = Samples::new(Soa3 { x: &z, y: &z, z: &z }).with_specular(SoaRgb { r: &z, g: &z, b: &z });
    /// assert!(s.specular.is_some());
    /// ```
    #[must_use]
    pub fn with_specular(self, specular: SoaRgb<'a>) -> Samples<'a> {
        Samples { specular: Some(specular), ..self }
    }

    /// The samples `range` of every slice (lengths already checked equal); empty slices
    /// if it is out of range (never: no panic path, for the no-panic proof).
    fn slice(&self, range: core::ops::Range<usize>) -> Samples<'a> {
        let empty = Soa3 { x: &[], y: &[], z: &[] };
        self.try_slice(range).unwrap_or(Samples { normals: empty, positions: None, diffuse: None, specular: None })
    }

    /// [`slice`](Samples::slice), `None` if `range` is out of range of any slice: every
    /// slice of `Some` has the length `range.len()`, which the optimiser then knows (the
    /// vector loop's bounds checks go away). Inlined: the loop calls it per iteration.
    #[inline(always)]
    fn try_slice(&self, range: core::ops::Range<usize>) -> Option<Samples<'a>> {
        let cut = |x: &'a [f32]| x.get(range.clone());
        let v = |s: Soa3<'a>| Some(Soa3 { x: cut(s.x)?, y: cut(s.y)?, z: cut(s.z)? });
        let c = |s: SoaRgb<'a>| Some(SoaRgb { r: cut(s.r)?, g: cut(s.g)?, b: cut(s.b)? });
        Some(Samples {
            normals: v(self.normals)?,
            positions: match self.positions {
                Some(x) => Some(v(x)?),
                None => None,
            },
            diffuse: match self.diffuse {
                Some(x) => Some(c(x)?),
                None => None,
            },
            specular: match self.specular {
                Some(x) => Some(c(x)?),
                None => None,
            },
        })
    }
}

impl<'a> From<Soa3<'a>> for Samples<'a> {
    /// [`Samples::new`].
    fn from(normals: Soa3<'a>) -> Samples<'a> {
        Samples::new(normals)
    }
}

/// Why a batch call was refused (nothing is written then).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BatchError {
    /// A slice's length differs from the normals' (`normals.x`'s) length.
    LengthMismatch {
        /// Which slice, e.g. `"positions.y"`, `"diffuse.r"` or `"out.b"`.
        slice: &'static str,
        /// The length of `normals.x`.
        expected: usize,
        /// The length of `slice`.
        found: usize,
    },
    /// A point light or a local viewer needs positions, and none were given.
    PositionsRequired,
    /// The kernel was built for another exponent than the material's shininess (the batch
    /// path never lets one silently replace the other): build it with
    /// `K::new(material.shininess())` or [`Precision::kernel`].
    ExponentMismatch {
        /// The kernel's exponent ([`PowerKernel::exponent`]).
        kernel: f32,
        /// `material.shininess()`.
        shininess: f32,
    },
}

impl core::fmt::Display for BatchError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            BatchError::LengthMismatch { slice, expected, found } => {
                write!(f, "batch slice {slice} has {found} samples, the normals have {expected}")
            }
            BatchError::PositionsRequired => f.write_str("point lights and local viewers need positions"),
            BatchError::ExponentMismatch { kernel, shininess } => {
                write!(f, "the kernel's exponent {kernel} is not the material's shininess {shininess}")
            }
        }
    }
}

impl core::error::Error for BatchError {}

/// Shades every sample with the power computed by `kernel`, which must be built for the
/// material's shininess.
///
/// `out[i] = shade_with(kernel, material, positions[i], normals[i]/‖normals[i]‖)`, with
/// per-sample albedo as [`Samples`] says; see the [module docs](self) for the agreement with
/// the scalar path and performance.
/// Errors (nothing written): [`BatchError::LengthMismatch`] if any slice's length differs
/// from the normals', [`BatchError::PositionsRequired`] if positions are needed and `None`,
/// [`BatchError::ExponentMismatch`] if `kernel.exponent() ≠ material.shininess()`.
///
/// ```
/// use phong::batch::{shade, Samples, Soa3, SoaRgbMut};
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
/// let n = Soa3 { x: &x, y: &y, z: &z };
/// shade(&scene, &m, &k, Samples::new(n), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// // By hand for N = +z: 0.5·0.8 + 0.5·(3/√10)² = 0.4 + 0.45 = 0.85.
/// assert!((r[0] - 0.85).abs() < 1e-6);
/// assert_eq!(r[1], 0.0); // N·L < 0: unlit
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shade<K: PowerKernel>(
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    shade_on(Loop::Auto, lighting, material, kernel, samples, out).map(|_| ())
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

/// The first slice of `samples` and `out` whose length is not `normals.x`'s.
fn check_lengths(samples: &Samples<'_>, out: &SoaRgbMut<'_>) -> Result<usize, BatchError> {
    let expected = samples.normals.x.len();
    let named: [(&'static str, Option<usize>); 14] = [
        ("normals.y", Some(samples.normals.y.len())),
        ("normals.z", Some(samples.normals.z.len())),
        ("positions.x", samples.positions.map(|p| p.x.len())),
        ("positions.y", samples.positions.map(|p| p.y.len())),
        ("positions.z", samples.positions.map(|p| p.z.len())),
        ("diffuse.r", samples.diffuse.map(|c| c.r.len())),
        ("diffuse.g", samples.diffuse.map(|c| c.g.len())),
        ("diffuse.b", samples.diffuse.map(|c| c.b.len())),
        ("specular.r", samples.specular.map(|c| c.r.len())),
        ("specular.g", samples.specular.map(|c| c.g.len())),
        ("specular.b", samples.specular.map(|c| c.b.len())),
        ("out.r", Some(out.r.len())),
        ("out.g", Some(out.g.len())),
        ("out.b", Some(out.b.len())),
    ];
    same_lengths(expected, &named)?;
    Ok(expected)
}

/// [`BatchError::LengthMismatch`] naming the first slice whose length (`None`: a slice not
/// given) is not `expected`; shared by every batch, span and interpolation entry point.
pub(crate) fn same_lengths(expected: usize, named: &[(&'static str, Option<usize>)]) -> Result<(), BatchError> {
    for &(slice, len) in named {
        if let Some(found) = len
            && found != expected
        {
            return Err(BatchError::LengthMismatch { slice, expected, found });
        }
    }
    Ok(())
}

/// [`shade`] on a chosen [`Loop`]; `Ok(false)` (after shading with [`Loop::Auto`]) if that
/// loop is not available for this CPU or scene (not part of the stable API).
#[doc(hidden)]
pub fn shade_on<K: PowerKernel>(
    which: Loop,
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<bool, BatchError> {
    check_lengths(&samples, &out)?;
    let scene = scene::Scene::new(lighting, material);
    if scene.needs_positions() && samples.positions.is_none() {
        return Err(BatchError::PositionsRequired);
    }
    // Kernels store `clamp(n, 0, f32::MAX)`; a material's shininess is already in range.
    if kernel.exponent() != material.shininess() {
        return Err(BatchError::ExponentMismatch { kernel: kernel.exponent(), shininess: material.shininess() });
    }
    // Positions no light and no viewer reads are not loaded (the reference ignores them too).
    let samples = if scene.needs_positions() { samples } else { Samples { positions: None, ..samples } };
    Ok(simd::run(which, &scene, kernel, samples, out))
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
/// let k = shade_at(&scene, &m, Precision::Srgb8, Soa3 { x: &x, y: &y, z: &z }.into(),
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
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<Kernel, BatchError> {
    let kernel = precision.kernel(material.shininess());
    shade_kernel(lighting, material, &kernel, samples, out)?;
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
/// shade_kernel(&scene, &m, &Kernel::PolyFast(PolyFast::new(8.0)), Soa3 { x: &z, y: &z, z: &z }.into(),
///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// assert_eq!(g, [0.25; 3]); // ambient only: 0.5·0.5
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn shade_kernel(
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &Kernel,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    match kernel {
        Kernel::Exact(k) => shade(lighting, material, k, samples, out),
        Kernel::IntegerWide(k) => shade(lighting, material, k, samples, out),
        Kernel::Integer(k) => shade(lighting, material, k, samples, out),
        Kernel::PolyWide(k) => shade(lighting, material, k, samples, out),
        Kernel::PolyFine(k) => shade(lighting, material, k, samples, out),
        Kernel::PolyFast(k) => shade(lighting, material, k, samples, out),
        Kernel::Table(k) => shade(lighting, material, k, samples, out),
        Kernel::Schlick(k) => shade(lighting, material, k, samples, out),
        Kernel::SphericalGaussian(k) => shade(lighting, material, k, samples, out),
    }
}
