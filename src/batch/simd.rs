//! Which loop runs (the intrinsics need the default `simd` feature): the CPU detected at run time (`std`) or the features enabled at compile
//! time (no `std`), and [`Loop`](super::Loop)'s choice for tests and benchmarks.
//!
//! - AVX-512 (`pulp::x86::V4`, 16 lanes) or AVX2 + FMA (`V3`, 8 lanes): the hand-written
//!   [`registers`](super::registers) loop on intrinsics, two registers of samples per
//!   iteration on both (measured best; see `docs/performance.md`);
//! - anything else (and [`Loop::Portable`](super::Loop::Portable)): the same loop over
//!   [`Portable`] lane arrays, vectorised by the compiler (for NEON on aarch64 through
//!   `multiversion`, for the build's own target features elsewhere).

use crate::power::PowerKernel;

use super::isa::Portable;
use super::registers;
use super::scene::Scene;
use super::{Loop, Samples, SoaRgbMut};

/// The portable loop, for CPUs without the hand-written loop's instruction sets: compiled
/// per target by `multiversion` where that helps (NEON on aarch64, chosen at run time with
/// `std`); on x86-64 every CPU with AVX2 + FMA runs the intrinsics loop, so the portable one
/// is compiled once, for the build's own features (one copy per kernel keeps build times
/// down: the loop is large and inlined whole).
#[cfg_attr(feature = "simd", multiversion::multiversion(targets("aarch64+neon")))]
fn dispatch<K: PowerKernel>(scene: &Scene<'_>, kernel: &K, samples: Samples<'_>, out: SoaRgbMut<'_>) {
    #[cfg(feature = "simd")]
    let fma = multiversion::target::target_cfg_f!(target_feature = "fma");
    #[cfg(not(feature = "simd"))]
    let fma = cfg!(target_feature = "fma");
    if fma {
        registers::shade::<_, 1, K>(Portable::<true>, scene, kernel, samples, out);
    } else {
        registers::shade::<_, 1, K>(Portable::<false>, scene, kernel, samples, out);
    }
}

/// Runs the loop `which` asks for, or the best one (lengths already checked by the caller);
/// `false` if `which` was not available and the best one ran instead.
///
/// A run-time [`Kernel`](crate::power::Kernel) runs the loop of the concrete kernel it holds
/// ([`PowerKernel::visit_concrete`]): the same code, hence the same bits, as passing that
/// kernel itself, with the common scene's own copy of the loop, and no copies of the loop
/// for the enum to build.
#[inline]
pub(super) fn run<K: PowerKernel>(
    which: Loop,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> bool {
    struct Run<'a, 's, 'o> {
        which: Loop,
        scene: &'a Scene<'s>,
        samples: Samples<'s>,
        out: SoaRgbMut<'o>,
    }
    impl crate::power::KernelVisitor for Run<'_, '_, '_> {
        type Output = bool;
        fn visit<C: PowerKernel>(self, kernel: &C) -> bool {
            run_concrete(self.which, self.scene, kernel, self.samples, self.out)
        }
    }
    kernel.visit_concrete(Run { which, scene, samples, out })
}

/// [`run`] for a kernel type that is its own concrete kernel.
fn run_concrete<K: PowerKernel>(
    which: Loop,
    scene: &Scene<'_>,
    kernel: &K,
    samples: Samples<'_>,
    out: SoaRgbMut<'_>,
) -> bool {
    #[cfg(all(target_arch = "x86_64", feature = "simd"))]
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
