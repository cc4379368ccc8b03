//! The exact f32 sRGB encoder, one value at a time: linear f32 to the nearest 8-bit code
//! with one table lookup and no float arithmetic at all.
//!
//! The byte to return is fixed by the f64 reference ([`super::reference::encode_u8`]):
//! `code(x) = ⌊255·encode(x) + ½⌋`, a step function of `x` that never decreases. For
//! non-negative floats the bit patterns are ordered like the values, so `code` is a step
//! function of the bit pattern too, with 255 steps (the code boundaries) in [2⁻¹³, 1).
//! Two boundaries are at least 100 925 patterns apart (closest at x ≈ 0.506, where the
//! curve is steepest in bit terms), so cutting [2⁻¹³, 1) into buckets of 2¹⁶ consecutive
//! patterns (the table [`BUCKETS`], 1664 entries, 6.5 KB) leaves at most one boundary in
//! each: a bucket's entry holds the code of its first float and the offset of its boundary,
//! and the code is `(entry + low 16 bits of x) >> 16`, exactly, for every input in the
//! bucket. Outside [2⁻¹³, 1): 0 below (and for negatives and NaN), 255 at 1 and above.
//!
//! This is the bucketing of the table-driven encoders of Giesen's "float → sRGB8" and the
//! `fast-srgb8` crate (exponent and top mantissa bits pick a table entry), made exact: those
//! store a line per bucket and round it (±0.6 codes); here a bucket is narrow enough to hold
//! one step, so it stores the step itself. There is no estimate, so no error to bound: the
//! table is exact by construction (`examples/srgb_tables.rs` derives each step from the
//! reference by bisection), a unit test checks every bucket against the reference, and
//! `tests/srgb_exhaustive.rs` checks every f32 in [0, 1].
//!
//! The batch encoders use an arithmetic estimate instead (table lookups do not vectorise
//! without gathers): see [`super::x86`].

use super::tables::BUCKETS;

/// The first bit pattern of the bucket table: 2⁻¹³, below which every input encodes to 0
/// (code value 3294.6 · 2⁻¹³ = 0.40).
const BUCKET_MIN: u32 = (127 - 13) << 23;

/// The nearest 8-bit sRGB code of linear `x` (the reference's byte, exactly): clamps to
/// [0, 1], NaN gives 0.
///
/// About 8 integer operations and one load: the bucket of `x` is its bit pattern's offset
/// from 2⁻¹³ over 2¹⁶, and the entry plus the low 16 bits carries into the next code
/// exactly at the bucket's boundary. Negative floats, NaN and everything below 2⁻¹³ wrap
/// to an index past the table, as do 1 and above (and +∞); one comparison tells them apart.
#[inline(always)]
pub(super) fn encode_u8(x: f32) -> u8 {
    let bits = x.to_bits();
    match BUCKETS.get((bits.wrapping_sub(BUCKET_MIN) >> 16) as usize) {
        // The sum is below 256·2¹⁶ (the last bucket's code is 254 or 255), so the byte is it.
        Some(&entry) => ((entry + (bits & 0xffff)) >> 16) as u8,
        // NaN compares false: 0, the reference's byte.
        None if x >= 1.0 => 255,
        None => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::super::reference;
    use super::*;

    #[test]
    fn every_bucket_holds_the_reference_codes_at_its_ends_and_its_step() {
        for (i, &entry) in BUCKETS.iter().enumerate() {
            let start = BUCKET_MIN + ((i as u32) << 16);
            let base = entry >> 16;
            let step = (1 << 16) - (entry & 0xffff); // offset of the boundary, 2¹⁶ if none
            let code = |o: u32| reference::encode_u8(f32::from_bits(start + o));
            assert_eq!(u32::from(code(0)), base, "bucket {i}: first float");
            if step < 1 << 16 {
                assert_eq!(u32::from(code(step)), base + 1, "bucket {i}: boundary at +{step}");
                assert_eq!(u32::from(code(step - 1)), base, "bucket {i}: just below +{step}");
            }
            assert_eq!(code(0xffff), code(0) + u8::from(step < 1 << 16), "bucket {i}: last float");
        }
        assert_eq!(BUCKET_MIN + ((BUCKETS.len() as u32) << 16), 1.0f32.to_bits(), "the table ends at 1");
    }

    #[test]
    fn hand_worked_codes() {
        // 2⁻¹³: code value 3294.6 · 2⁻¹³ = 0.40 → 0; the float below 1 → 255.
        assert_eq!(encode_u8(f32::from_bits(BUCKET_MIN)), 0);
        assert_eq!(encode_u8(1.0 - f32::EPSILON / 2.0), 255);
        // 0.5 is code 127.5 at 0.214 041 14 (decode(0.5)); just above rounds up.
        assert_eq!(encode_u8(0.214_041_2), 128);
        assert_eq!(encode_u8(0.0), 0);
        assert_eq!(encode_u8(-0.0), 0);
        assert_eq!(encode_u8(1.0), 255);
        // Line: 255 · 12.92 · 0.001 = 3.2946 → 3.
        assert_eq!(encode_u8(0.001), 3);
        assert_eq!(encode_u8(f32::NAN), 0);
        assert_eq!(encode_u8(-f32::NAN), 0);
        assert_eq!(encode_u8(-1.0), 0);
        assert_eq!(encode_u8(f32::INFINITY), 255);
        assert_eq!(encode_u8(f32::NEG_INFINITY), 0);
        assert_eq!(encode_u8(f32::from_bits(1)), 0);
    }
}
