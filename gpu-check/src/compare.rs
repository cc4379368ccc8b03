//! GPU against CPU: the distance in ulps, the tolerance each term is allowed and why, and
//! the worst case per term and category.
//!
//! Every tolerance follows from WGSL's accuracy table (the WGSL specification, §15.7.4
//! "Floating Point Accuracy"): `x + y`, `x − y`, `x * y` correctly rounded (an
//! implementation may still reassociate, and fuse where that is at least as accurate,
//! §15.7.5); `x / y` 2.5 ulp for
//! |y| in [2⁻¹²⁶, 2¹²⁶]; `inverseSqrt` 2 ulp; `sqrt` inherited from `1.0 / inverseSqrt(x)`
//! (so ≤ 4.5 ulp); `normalize`, `length` inherited from `x / length(x)`, `sqrt(dot(x, x))`;
//! `log2` 3 ulp outside [0.5, 2], absolute 2⁻²¹ inside; `exp2` 3 + 2|x| ulp; `pow(x, y)`
//! inherited from `exp2(y * log2(x))`; and subnormals may be flushed to zero (§15.7.2
//! "Differences from IEEE-754").
//! `U = 2⁻²⁴` is f32's unit roundoff; 1 ulp of a value in [1, 2) is 2U.

use crate::cases::{Case, Category, Cpu};
use glam::{DVec3, Vec3};
use phong::{Light, Lobe, Source, Viewer};
use std::collections::BTreeMap;

/// f32's unit roundoff, 2⁻²⁴.
pub const U: f64 = 1.0 / 16_777_216.0;
/// The smallest normal f32, 2⁻¹²⁶: WGSL may flush anything smaller to 0.
const MIN_NORMAL: f64 = f32::MIN_POSITIVE as f64;

/// The terms compared, in table order.
pub const TERMS: [&str; 10] =
    ["lambert", "phong", "blinn", "attenuation", "L", "att×spot", "ambient", "diffuse", "specular", "total"];

/// `x` with a subnormal flushed to (+)0, as WGSL allows.
fn ftz(x: f32) -> f32 {
    if x.abs() < f32::MIN_POSITIVE { 0.0 } else { x }
}

/// Distance in ulps between two finite f32s (after flushing subnormals; ±0 are equal).
pub fn ulps(a: f32, b: f32) -> u64 {
    let key = |x: f32| -> i64 {
        let i = ftz(x).to_bits() as i32;
        if i < 0 { i64::from(i32::MIN) - i64::from(i) } else { i64::from(i) }
    };
    (key(a) - key(b)).unsigned_abs()
}

/// One ulp of `x` in f32 (of the smallest normal for |x| below it).
fn ulp(x: f64) -> f64 {
    let x = x.abs().max(MIN_NORMAL);
    2f64.powi(x.log2().floor() as i32 - 23)
}

/// Relative error bound of WGSL's `pow(x, y)` for x in (0, 1], y > 0: inherited from
/// `exp2(y * log2(x))`. `log2(x)` is off by at most 2⁻²¹ (x ≥ 0.5) or 3 ulp; `y * log2(x)`
/// adds half an ulp; the absolute error `E` of the exponent becomes the relative error
/// `2^E − 1`, and `exp2` adds its own `3 + 2|t|` ulp (≤ (3 + 2|t|)·2U relative).
pub fn pow_rel(x: f64, y: f64) -> f64 {
    if y == 0.0 || x <= 0.0 {
        return 0.0;
    }
    let lg = x.log2();
    let e_log = if (0.5..=2.0).contains(&x) { 2f64.powi(-21) } else { 3.0 * ulp(lg) };
    let t = y * lg;
    let e_t = y * e_log + 0.5 * ulp(t);
    (2f64.powf(e_t) - 1.0) + (3.0 + 2.0 * t.abs()) * 2.0 * U
}

/// Tolerance of a lobe `clamp(b, 0, 1)^n` computed on both sides from bases within `delta`
/// of the exact base `b`: the spread of `x^n` over [b − δ, b + δ] (the problem's own
/// conditioning, `n/x` times the base error), WGSL's `pow` bound, the CPU `powf`'s 2 ulp
/// (4U) and the subnormal flush.
pub fn lobe_tol(b: f64, n: f64, delta: f64) -> f64 {
    if n == 0.0 {
        return 0.0;
    }
    let b = b.clamp(0.0, 1.0);
    let (lo, mid, hi) = ((b - delta).max(0.0).powf(n), b.powf(n), (b + delta).min(1.0).powf(n));
    (hi - mid).max(mid - lo) + (pow_rel((b + delta).min(1.0), n) + 4.0 * U) * hi + MIN_NORMAL
}

fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// The exact lobe base (`R·V` or `N·H`) of f32 inputs, in f64.
fn base(lobe: Lobe, n: DVec3, l: DVec3, v: DVec3) -> f64 {
    match lobe {
        Lobe::Phong => (n * (2.0 * n.dot(l)) - l).dot(v),
        Lobe::BlinnPhong => {
            let s = l + v;
            let len = s.length();
            if len == 0.0 { 0.0 } else { n.dot(s) / len }
        }
    }
}

/// A term's allowed difference, and the extra difference allowed where a decision (the
/// `N·L` gate or the spot cone's edge) is within rounding of its threshold, so GPU and CPU
/// may decide differently. A case whose difference exceeds `tol` but not `tol + flip` is
/// counted as a decision flip; beyond that, as a failure.
#[derive(Clone, Copy, Default)]
struct Allow {
    tol: f64,
    flip: f64,
}

/// Tolerances of the shade parts of one case.
struct ShadeAllow {
    diffuse: [Allow; 3],
    specular: [Allow; 3],
    factor: Allow,
}

/// How far a direction computed per point on the GPU (`normalize` of a difference: `sqrt`
/// ≤ 4.5 ulp, the division 2.5 ulp, the squares and sums correctly rounded) may be from
/// the CPU's (correctly rounded `sqrt` and division): ≤ 12 ulp (24U) per component, as an
/// absolute error on a unit vector; and the error of a dot product with such a direction.
const DIR_ABS: f64 = 24.0 * U;
/// `N·L` of the same f32 vectors on both sides: 3 products and 2 sums, each side within
/// γ₃ ≤ 3U of the exact value (a fused multiply-add only lowers that): 8U between them.
const DOT_ABS: f64 = 8.0 * U;

fn shade_allow(case: &Case, lights: &[Light], cpu: &Cpu) -> ShadeAllow {
    let m = &case.material;
    let n = d(case.n);
    let p = case.p;
    let kd = [m.diffuse().r, m.diffuse().g, m.diffuse().b].map(f64::from);
    let ks = [m.specular().r, m.specular().g, m.specular().b].map(f64::from);
    let (v, v_per_point) = match case.viewer {
        Viewer::Infinite(_) => (case.viewer.to_viewer(p), false),
        Viewer::Local(_) => (case.viewer.to_viewer(p), true),
    };
    let specular_on = ks.iter().any(|&k| k != 0.0) && v != Vec3::ZERO;
    let mut diffuse = [Allow::default(); 3];
    let mut specular = [Allow::default(); 3];
    let mut factor = Allow::default();
    for (i, light) in lights[case.first..case.first + case.count].iter().enumerate() {
        let inc = light.incident(p);
        let l = d(inc.to_light);
        let (l_per_point, dist) = match light.source() {
            Source::Point { position } => (true, f64::from((position - p).length())),
            Source::Directional { .. } => (false, f64::INFINITY),
        };
        // The attenuation: the distance off by ≤ 12 ulp (sqrt and sums), Horner's
        // denominator changing by ≤ 2× that relative (d² term), its own rounding (a fused
        // step ≤ 2 ulp) and the division's 2.5 ulp: ≤ 64U relative.
        let att_rel = if l_per_point { 64.0 * U } else { 0.0 };
        // The spot: c = (−L)·D off by ≤ DIR_ABS + DOT_ABS, so c^e off by e·δc/c relative,
        // plus WGSL's pow; the cone edge is a decision within δc of cos(cutoff).
        let (spot_rel, spot_edge, spot_on_value) = match light.spot() {
            None => (0.0, false, 1.0),
            Some(s) => {
                let dc = if l_per_point { DIR_ABS + DOT_ABS } else { DOT_ABS };
                let c = (-l).dot(d(s.direction()));
                let e = f64::from(s.exponent());
                let cc = f64::from(phong::GpuLight::from(*light).spot_cos_cutoff);
                let edge = (c - cc).abs() <= 2.0 * dc || c.abs() <= 2.0 * dc;
                let rel = if c > 0.0 { e * dc / c + pow_rel(c.min(1.0), e) + 4.0 * U } else { 0.0 };
                (rel, edge, c.clamp(0.0, 1.0).powf(e))
            }
        };
        let att_value = if dist.is_finite() { f64::from(light.attenuation().factor(dist as f32)) } else { 1.0 };
        let f_rel = att_rel + spot_rel + 4.0 * U;
        let f_cpu = f64::from(inc.factor);
        if i == 0 {
            factor.tol = f_cpu * f_rel + MIN_NORMAL;
            if spot_edge {
                factor.flip = att_value * spot_on_value * (1.0 + f_rel);
            }
        }
        let color = [light.color().r, light.color().g, light.color().b].map(f64::from);
        // The gate: N·L with L from the GPU's own normalize (point lights) or the same L.
        let dnl = if l_per_point { DIR_ABS + DOT_ABS } else { DOT_ABS };
        let nl = n.dot(l);
        let gate_edge = nl.abs() <= 2.0 * dnl;
        let f_on = att_value * spot_on_value * (1.0 + f_rel);
        let lobe_delta = 40.0 * U + if l_per_point || v_per_point { 2.0 * DIR_ABS } else { 0.0 };
        // Either side may pass the gate where the exact N·L is within rounding below 0.
        let (lobe_value, lobe_tolerance) = if specular_on && nl > -2.0 * dnl {
            let b = base(m.lobe(), n, l, d(v));
            let s = f64::from(m.shininess());
            (if s == 0.0 { 1.0 } else { b.clamp(0.0, 1.0).powf(s) }, lobe_tol(b, s, lobe_delta))
        } else {
            (0.0, 0.0)
        };
        for ch in 0..3 {
            let e = color[ch] * f_cpu;
            diffuse[ch].tol += kd[ch] * e * (nl.clamp(0.0, 1.0) * f_rel + dnl);
            specular[ch].tol += ks[ch] * e * (lobe_tolerance + lobe_value * (f_rel + 8.0 * U));
            if gate_edge || spot_edge {
                diffuse[ch].flip += kd[ch] * color[ch] * f_on * (nl.abs() + dnl);
                specular[ch].flip += ks[ch] * color[ch] * f_on;
            }
        }
    }
    // Each sum of k lights rounds k times and is multiplied by kd or ks: 4 ulp of the result.
    let four_ulp = |x: f32| 4.0 * ulp(f64::from(x));
    let rgb = |c: phong::Rgb| [c.r, c.g, c.b];
    for ch in 0..3 {
        diffuse[ch].tol += four_ulp(rgb(cpu.parts.diffuse)[ch]);
        specular[ch].tol += four_ulp(rgb(cpu.parts.specular)[ch]);
    }
    ShadeAllow { diffuse, specular, factor }
}

/// The worst case of one term in one category.
#[derive(Clone, Copy, Default)]
pub struct Worst {
    /// The largest distance in ulps.
    pub ulps: u64,
    /// The largest absolute difference.
    pub abs: f64,
    /// The largest difference divided by its tolerance (cases with a decision flip aside).
    pub ratio: f64,
    /// Cases where a decision at its threshold went the other way on the GPU.
    pub flips: usize,
    /// Cases beyond tolerance (and beyond a flip's allowance).
    pub failures: usize,
    /// Cases beyond 4 ulp (the target for ambient and diffuse).
    pub beyond_4_ulp: usize,
    /// Of those, cases where no `pow` enters the term (no spot cone with an exponent > 0).
    pub beyond_4_ulp_pow_free: usize,
    /// The index of the case with the largest ratio.
    pub worst_case: usize,
}

/// Everything measured.
#[derive(Default)]
pub struct Report {
    pub worst: BTreeMap<(Category, &'static str), Worst>,
    pub cases: BTreeMap<Category, usize>,
    /// Outputs where one side is finite and the other not.
    pub finiteness_mismatches: usize,
    /// The first few failures, for the log.
    pub failures: Vec<String>,
    /// Channels of pow-free diffuse terms compared (see `Worst::beyond_4_ulp_pow_free`).
    pub pow_free_cases: usize,
    /// Whether the case being compared has no spot exponent (its diffuse has no `pow`).
    pow_free: bool,
}

impl Report {
    fn record(&mut self, index: usize, case: &Case, term: &'static str, cpu: f32, gpu: f32, allow: Allow) {
        let w = self.worst.entry((case.category, term)).or_default();
        if cpu.is_finite() != gpu.is_finite() {
            self.finiteness_mismatches += 1;
            w.failures += 1;
            if self.failures.len() < 20 {
                self.failures.push(format!("case {index} ({:?}) {term}: cpu {cpu:e}, gpu {gpu:e}", case.category));
            }
            return;
        }
        if !cpu.is_finite() {
            return; // both infinite or NaN: nothing to measure
        }
        let u = ulps(cpu, gpu);
        let diff = (f64::from(ftz(cpu)) - f64::from(ftz(gpu))).abs();
        w.ulps = w.ulps.max(u);
        w.abs = w.abs.max(diff);
        if u > 4 {
            w.beyond_4_ulp += 1;
            if self.pow_free {
                w.beyond_4_ulp_pow_free += 1;
            }
        }
        if diff <= allow.tol {
            let ratio = if allow.tol > 0.0 { diff / allow.tol } else { 0.0 };
            if ratio > w.ratio {
                w.ratio = ratio;
                w.worst_case = index;
            }
        } else if diff <= allow.tol + allow.flip {
            w.flips += 1;
        } else {
            w.failures += 1;
            w.ratio = w.ratio.max(diff / allow.tol);
            if self.failures.len() < 20 {
                self.failures.push(format!(
                    "case {index} ({:?}) {term}: cpu {cpu:e}, gpu {gpu:e}, |Δ| {diff:e} > tolerance {:e} (+ flip {:e}); {case:?}",
                    case.category, allow.tol, allow.flip
                ));
            }
        }
    }

    /// Compares one case (`gpu`: its 24 output floats).
    pub fn compare(&mut self, index: usize, case: &Case, lights: &[Light], cpu: &Cpu, gpu: &[f32]) {
        *self.cases.entry(case.category).or_default() += 1;
        self.pow_free =
            lights[case.first..case.first + case.count].iter().all(|l| l.spot().is_none_or(|s| s.exponent() == 0.0));
        if self.pow_free {
            self.pow_free_cases += 1;
        }
        let exact = |tol: f64| Allow { tol, flip: 0.0 };
        // The free terms, on the same f32 inputs on both sides.
        let nl = d(case.n).dot(d(case.l));
        let gate = Allow { tol: 0.0, flip: if nl.abs() <= 2.0 * DOT_ABS { 1.0 } else { 0.0 } };
        self.record(index, case, "lambert", cpu.lambert, gpu[0], exact(DOT_ABS));
        let s = f64::from(case.shininess);
        for (k, lobe, c) in [(1, Lobe::Phong, cpu.phong), (2, Lobe::BlinnPhong, cpu.blinn)] {
            let tol = if nl > -2.0 * DOT_ABS {
                lobe_tol(base(lobe, d(case.n), d(case.l), d(case.v)), s, 40.0 * U)
            } else {
                0.0
            };
            self.record(index, case, ["", "phong", "blinn"][k], c, gpu[k], Allow { tol, ..gate });
        }
        // 1/(kc + d(kl + d·kq)): a fused step in Horner's form (≤ 2 ulp of the
        // denominator) and the division's 2.5 ulp: 6 ulp of the result.
        self.record(index, case, "attenuation", cpu.attenuation, gpu[3], exact(6.0 * ulp(f64::from(cpu.attenuation))));
        let allow = shade_allow(case, lights, cpu);
        for k in 0..3 {
            self.record(index, case, "L", cpu.to_light[k], gpu[4 + k], exact(DIR_ABS));
        }
        self.record(index, case, "att×spot", cpu.factor, gpu[7], allow.factor);
        let rgb = |c: phong::Rgb| [c.r, c.g, c.b];
        for ch in 0..3 {
            // ke + Ia ⊙ ka: one product and one sum, correctly rounded (a fused step is
            // within 1 ulp): the 4 ulp target itself.
            let a = rgb(cpu.parts.ambient)[ch];
            self.record(index, case, "ambient", a, gpu[8 + ch], exact(4.0 * ulp(f64::from(a))));
            self.record(index, case, "diffuse", rgb(cpu.parts.diffuse)[ch], gpu[12 + ch], allow.diffuse[ch]);
            self.record(index, case, "specular", rgb(cpu.parts.specular)[ch], gpu[16 + ch], allow.specular[ch]);
            let total = Allow {
                tol: 4.0 * ulp(f64::from(a))
                    + allow.diffuse[ch].tol
                    + allow.specular[ch].tol
                    + 4.0 * ulp(f64::from(rgb(cpu.total)[ch])),
                flip: allow.diffuse[ch].flip + allow.specular[ch].flip,
            };
            self.record(index, case, "total", rgb(cpu.total)[ch], gpu[20 + ch], total);
        }
    }

    /// The number of failures (beyond tolerance, or finite on one side only).
    pub fn failure_count(&self) -> usize {
        self.worst.values().map(|w| w.failures).sum::<usize>()
    }
}
