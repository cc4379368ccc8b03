//! Parallel batches (the `rayon` feature): [`shade`] split into cache-sized chunks that
//! `rayon`'s work-stealing pool shades on every core.
//!
//! Each sample's result depends on its own inputs only, never on where the slice is split
//! (the tail of a call is padded and goes through the same code, see the module docs of
//! [`batch`](super)); so shading the chunks on different threads gives the same bits as one
//! serial call. `tests/par.rs` checks that bit for bit on every loop.

use rayon::prelude::*;

use super::{BatchError, Samples, SoaRgbMut, check_lengths, shade, shade_kernel};
use crate::power::{Kernel, PowerKernel, Precision};
use crate::{Lighting, Material};

/// The smallest parallel task, and the unit tasks are made of: 4096 samples are 96 KiB of
/// normals and positions and 48 KiB of output, which stay in a core's L2 cache while it
/// shades them, and long enough that a task's cost (the batch call's set-up and `rayon`'s
/// scheduling, a few µs) is under 1 %. Long slices go in four tasks per thread (whole
/// multiples of this), so that from 2¹⁶ samples per task the batch path streams its
/// outputs as one serial call would (measured: 2²⁰ samples of the sun scene ran at 0.74×
/// the serial call in 4096-sample tasks, 1.0× in these, on the loaded 2-core VM).
pub const PAR_CHUNK: usize = 4096;

/// [`shade`] on every core: the slices of `samples` (normals, and positions and per-sample
/// albedo if given) are cut into chunks of a multiple of [`PAR_CHUNK`] samples (four per
/// thread for long slices) that run in parallel on `rayon`'s global pool.
///
/// Same inputs, outputs and errors as [`shade`], and the same bits in `out` (each sample's
/// value does not depend on the split). Errors are found before anything is written.
/// Worth it from a few chunks upwards; below [`PAR_CHUNK`] samples it is one serial call.
///
/// ```
/// use phong::batch::{par_shade, shade, Soa3, SoaRgbMut};
/// use phong::power::Integer;
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::new(0.0, 0.6, 0.8), Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::splat(0.5)).specular(Rgb::splat(0.5)).shininess(2.0).build()?;
/// let count = 10_000;
/// let z: Vec<f32> = (0..count).map(|i| 1.0 + i as f32 / count as f32).collect();
/// let zero = vec![0.0; count];
/// let n = Soa3 { x: &zero, y: &zero, z: &z };
/// let k = Integer::new(2.0).unwrap();
/// let (mut r, mut g, mut b) = (vec![0.0; count], vec![0.0; count], vec![0.0; count]);
/// par_shade(&scene, &m, &k, n.into(), SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// // N = +z (any length): 0.5·0.8 + 0.5·(3/√10)² = 0.85, as the serial call says.
/// assert!((r[9_999] - 0.85).abs() < 1e-6);
/// let (mut r1, mut g1, mut b1) = (vec![0.0; count], vec![0.0; count], vec![0.0; count]);
/// shade(&scene, &m, &k, n.into(), SoaRgbMut { r: &mut r1, g: &mut g1, b: &mut b1 })?;
/// assert_eq!(r, r1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn par_shade<K: PowerKernel + Sync>(
    lighting: &Lighting<'_>,
    material: &Material,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<(), BatchError> {
    par_run(samples, out, |s, o| shade(lighting, material, kernel, s, o))
}

/// [`shade_at`](super::shade_at) on every core: the kernel chosen by the output
/// precision, as [`shade_at`](super::shade_at) chooses it, then [`par_shade`]. Returns
/// the kernel used.
///
/// ```
/// use phong::batch::{par_shade_at, Soa3, SoaRgbMut};
/// use phong::power::{PowerKernel, Precision};
/// use phong::{Light, Lighting, Material, Rgb, Viewer};
/// use glam::Vec3;
/// let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
/// let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::Infinite(Vec3::Z));
/// let m = Material::builder().ambient(Rgb::BLACK).diffuse(Rgb::BLACK).specular(Rgb::WHITE).shininess(50.0).build()?;
/// let (zero, one) = (vec![0.0; 9000], vec![1.0; 9000]);
/// let (mut r, mut g, mut b) = (vec![0.0; 9000], vec![0.0; 9000], vec![0.0; 9000]);
/// let k = par_shade_at(&scene, &m, Precision::Srgb8, Soa3 { x: &zero, y: &zero, z: &one }.into(),
///     SoaRgbMut { r: &mut r, g: &mut g, b: &mut b })?;
/// assert_eq!(k.name(), "integer");
/// // H = N: 1⁵⁰ = 1, up to the batch's few-ulp 1/‖N‖ raised to the 50th power.
/// assert!(r.iter().all(|&x| (x - 1.0).abs() < 1e-5));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn par_shade_at(
    lighting: &Lighting<'_>,
    material: &Material,
    precision: Precision,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> Result<Kernel, BatchError> {
    let kernel = precision.kernel(material.shininess());
    par_run(samples, out, |s, o| shade_kernel(lighting, material, &kernel, s, o))?;
    Ok(kernel)
}

/// Checks the lengths as the serial path does, then runs `serial` on every chunk in
/// parallel.
fn par_run(
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
    serial: impl Fn(Samples<'_>, SoaRgbMut<'_>) -> Result<(), BatchError> + Sync,
) -> Result<(), BatchError> {
    let len = check_lengths(&samples, &out)?;
    // The other errors (positions needed but absent, a kernel built for another exponent)
    // depend on the scene and the kernel only, so every chunk's serial call refuses before
    // writing anything.
    if len <= PAR_CHUNK {
        return serial(samples, out);
    }
    // Long slices in larger pieces (four per thread, whole blocks of `PAR_CHUNK`): from 2¹⁶
    // samples on, each serial call then takes the batch path's streaming mode (outputs
    // aligned to cache lines), as one serial call over the whole slice would.
    let pieces = 4 * rayon::current_num_threads();
    let chunk = len.div_ceil(pieces).next_multiple_of(PAR_CHUNK).max(PAR_CHUNK);
    let SoaRgbMut { r, g, b } = out;
    (r.par_chunks_mut(chunk), g.par_chunks_mut(chunk), b.par_chunks_mut(chunk))
        .into_par_iter()
        .enumerate()
        .try_for_each(|(i, (r, g, b))| {
            let start = i * chunk;
            serial(samples.slice(start..start + r.len()), SoaRgbMut { r, g, b })
        })
}
