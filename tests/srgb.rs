//! The sRGB edge: exact decode/encode against the standard curve, all 256 codes.

mod common;

use common::*;
use phong::srgb::{Srgb8, decode, decode_u8, encode, encode_u8};
use proptest::prelude::*;

/// IEC 61966-2-1 decode, evaluated here independently in f64.
fn decode_ref(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// IEC 61966-2-1 encode, in f64.
fn encode_ref(x: f64) -> f64 {
    if x <= 0.0031308 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 }
}

#[test]
fn all_256_codes_round_trip_through_linear() {
    for k in 0..=255u8 {
        let c = Srgb8::new(k, 255 - k, k / 2);
        assert_eq!(Srgb8::from_linear(c.to_linear()), c, "code {k}");
        assert_eq!(encode_u8(decode_u8(k)), k, "code {k}");
    }
}

#[test]
fn decoded_codes_are_correctly_rounded_and_increasing() {
    let mut last = -1.0f32;
    for k in 0..=255u8 {
        let exact = decode_ref(f64::from(k) / 255.0);
        let got = decode_u8(k);
        // Correctly rounded from f64: within half an f32 ulp of the exact value (+ f64 noise).
        let half_ulp = f64::from(f32::EPSILON) / 2.0 * exact;
        check_close("decode_u8 vs the curve", &k, exact, got.into(), half_ulp * 1.0001);
        assert!(got > last, "decode_u8 must increase strictly: code {k}");
        last = got;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    #[test]
    fn encode_u8_is_the_nearest_code(x in 0.0f32..=1.0) {
        let exact = encode_ref(x.into()) * 255.0;
        // Away from a half-code boundary (by more than the f64 evaluation's noise) the
        // nearest code is unambiguous.
        prop_assume!((exact.fract() - 0.5).abs() > 1e-9);
        let nearest = exact.round() as u8;
        prop_assert_eq!(encode_u8(x), nearest, "x = {}, exact code {}", x, exact);
    }

    #[test]
    fn encode_and_decode_invert_each_other(x in 0.0f32..=1.0) {
        let back = decode(encode(x));
        check_close("decode(encode(x)) = x", &x, x.into(), back.into(), 4.0 * f64::from(f32::EPSILON) * f64::from(x) + 1e-12);
    }

    #[test]
    fn out_of_range_inputs_are_clamped(x in prop::num::f32::ANY) {
        let e = encode_u8(x);
        if x.is_nan() || x <= 0.0 { prop_assert_eq!(e, 0); }
        if x >= 1.0 { prop_assert_eq!(e, 255); }
        let d = decode(x);
        prop_assert!(x.is_nan() == d.is_nan());
        if !x.is_nan() { prop_assert!((0.0..=1.0).contains(&d)); }
    }
}
