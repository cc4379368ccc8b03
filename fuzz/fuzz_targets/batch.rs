//! Fuzz target for the batch entry points alone: every input is a batch call (see
//! `areas::batches`: each entry point on every loop against the scalar reference, sample
//! by sample, class and bound, on arbitrary bits).
//!
//!     cargo +nightly fuzz run batch -- -max_total_time=600
#![no_main]

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;

#[allow(dead_code, reason = "the other areas are fuzzed by the `api` target")]
#[path = "areas.rs"]
mod areas;

fuzz_target!(|data: &[u8]| {
    let _ = areas::batches(&mut Unstructured::new(data));
});
