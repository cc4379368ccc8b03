//! Fuzz target over the whole public f32 API of `phong`, from raw bytes.
//!
//! The first byte picks an area; the rest is read as raw `f32` bit patterns, lengths and
//! flags. Every call must not panic, and each area asserts what the docs promise (the same
//! oracles as `tests/bad_input.rs`), so a broken promise is a crash too:
//! - terms in [0, 1] for non-NaN input, NaN for NaN in N or L;
//! - validated constructors accept exactly the documented values and name the bad field;
//! - a finite scene (colours ≥ 0) with a unit normal never shades to NaN;
//! - kernels stay in [0, 1]; the chooser answers Phong shading for a NaN tolerance;
//! - batch: length mismatch is an error that writes nothing, the result of a slice
//!   equals the results of its pieces, bit for bit, however it is split, and every entry
//!   point on every loop gives each output channel the scalar `shade_parts_with`'s class
//!   (NaN, ±∞, finite) and a finite value within the stated batch/scalar bound.
#![no_main]

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;

#[path = "areas.rs"]
mod areas;

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(area) = u.arbitrary::<u8>() else { return };
    let _ = match area % 7 {
        0 => areas::terms(&mut u),
        1 => areas::colour_edges(&mut u),
        2 => areas::constructors(&mut u),
        3 => areas::scene_shade(&mut u),
        4 => areas::schemes(&mut u),
        5 => areas::kernels(&mut u),
        _ => areas::batches(&mut u),
    };
});
