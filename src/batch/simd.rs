//! Which loop runs: the CPU detected at run time (`std`) or the features enabled at compile
//! time (no `std`), and [`Loop`](super::Loop)'s choice for tests and benchmarks.
//!
//! - AVX-512 (`pulp::x86::V4`, 16 lanes) or AVX2 + FMA (`V3`, 8 lanes): the hand-written
//!   [`registers`](super::registers) loop on intrinsics, two registers of samples per
//!   iteration on both (measured best; see `docs/performance.md`);
//! - anything else (and [`Loop::Portable`](super::Loop::Portable)): the same loop over
//!   [`Portable`] lane arrays, compiled by `multiversion` for AVX-512, AVX2 + FMA, NEON and
//!   the baseline and vectorised by the compiler.

use crate::power::PowerKernel;

use super::isa::Portable;
use super::registers;
use super::scene::Scene;
use super::{Loop, Samples, SoaRgbMut};

/// The portable loop compiled per CPU target, chosen at run time with `std`.
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512vl+avx512dq+avx512bw+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "x86_64+avx2+fma+bmi1+bmi2+lzcnt+popcnt",
    "aarch64+neon",
))]
fn dispatch<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: Samples<'_>, out: SoaRgbMut<'_>) {
    if multiversion::target::target_cfg_f!(target_feature = "fma") {
        registers::shade::<_, 1, K>(Portable::<true>, scene, kernel, samples, out);
    } else {
        registers::shade::<_, 1, K>(Portable::<false>, scene, kernel, samples, out);
    }
}

/// Runs the loop `which` asks for, or the best one (lengths already checked by the caller);
/// `false` if `which` was not available and the best one ran instead.
pub(super) fn run<K: PowerKernel>(
    which: Loop,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if which != Loop::Portable {
        if which == Loop::Auto
            && let Some(v4) = pulp::x86::V4::try_new()
        {
            registers::shade::<_, 2, K>(v4, scene, kernel, samples, out);
            return true;
        }
        if let Some(v3) = pulp::x86::V3::try_new() {
            registers::shade::<_, 2, K>(v3, scene, kernel, samples, out);
            return true;
        }
    }
    dispatch(scene, kernel, samples, out);
    match which {
        Loop::Auto | Loop::Portable => true,
        Loop::Avx2 => false,
    }
}
