//! The worst relative error of each kernel in the size table, micromath's `powf` included,
//! with the sweep of `tests/power_contracts.rs`: every f32 in `[1 − 2⁻¹¹, 1]`, 2¹⁶ + 1
//! uniform points of `[0, 1]` and a geometric sweep down to 2⁻⁴⁰; relative error
//! `|k − xⁿ| / max(xⁿ, 2⁻¹⁴)` against `xⁿ` in f64. Prints `name worst_at_32 worst_over_n`
//! (the worst over n in {0.5, 1, 5, 10, 50, 128, 500, 1000}; integer n only for `integer`).
//!
//! Run on the host: `cargo run --release --example errors --target <host triple>`.

use phong::power::{Exact, Integer, PolyFast, PolyFine, PowerKernel, Table};
use phong_embedded::Micromath;

const EXPONENTS: [f32; 8] = [0.5, 1.0, 5.0, 10.0, 50.0, 128.0, 500.0, 1000.0];
const FLOOR: f64 = 1.0 / 16384.0;

fn samples() -> Vec<f32> {
    let mut xs = Vec::new();
    let lo = (1.0_f32 - 1.0 / 2048.0).to_bits();
    xs.extend((lo..=1.0_f32.to_bits()).map(f32::from_bits));
    xs.extend((0..=65_536).map(|i| i as f32 / 65_536.0));
    xs.extend((0..=40 * 64).map(|k| (-(k as f32) / 64.0).exp2()));
    xs
}

fn worst<K: PowerKernel>(k: &K, xs: &[f32]) -> f64 {
    let n = f64::from(k.exponent());
    xs.iter()
        .map(|&x| {
            let r = f64::from(x).powf(n);
            (f64::from(k.pow(x)) - r).abs() / r.max(FLOOR)
        })
        .fold(0.0, f64::max)
}

fn row<K: PowerKernel>(name: &str, make: impl Fn(f32) -> Option<K>, xs: &[f32]) {
    let at32 = make(32.0).map_or(f64::NAN, |k| worst(&k, xs));
    let all = EXPONENTS.iter().filter_map(|&n| make(n)).map(|k| worst(&k, xs)).fold(0.0, f64::max);
    println!("{name} {at32:.2e} {all:.2e}");
}

fn main() {
    let xs = samples();
    row("exact", |n| Some(Exact::new(n)), &xs);
    row("integer", Integer::new, &xs);
    row("poly-fast", |n| Some(PolyFast::new(n)), &xs);
    row("poly-fine", |n| Some(PolyFine::new(n)), &xs);
    row("table", |n| Some(Table::new(n)), &xs);
    row("micromath", |n| Some(Micromath::new(n)), &xs);
}
