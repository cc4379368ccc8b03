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

/// Samples per parallel task: 4096 samples are 96 KiB of normals and positions and 48 KiB
/// of output, which stay in a core's L2 cache while it shades them, and long enough that
/// a task's cost (the batch call's set-up and `rayon`'s scheduling, a few µs) is under 1 %.
pub const PAR_CHUNK: usize = 4096;

/// [`shade`] on every core: the slices of `samples` (normals, and positions and per-sample
/// albedo if given) are cut into chunks of [`PAR_CHUNK`] samples that
/// run in parallel on `rayon`'s global pool.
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
/// let m = Material::new(Rgb::BLACK, Rgb::splat(0.5), Rgb::splat(0.5), 2.0)?;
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
/// let m = Material::new(Rgb::BLACK, Rgb::BLACK, Rgb::WHITE, 50.0)?;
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
    let SoaRgbMut { r, g, b } = out;
    (r.par_chunks_mut(PAR_CHUNK), g.par_chunks_mut(PAR_CHUNK), b.par_chunks_mut(PAR_CHUNK))
        .into_par_iter()
        .enumerate()
        .try_for_each(|(i, (r, g, b))| {
            let start = i * PAR_CHUNK;
            serial(samples.slice(start..start + r.len()), SoaRgbMut { r, g, b })
        })
}
