//! Prints every number in `docs/stability.md`: where the classic methods fail, and by how
//! much, measured against the f64 twin (`phong::f64`) or an exact f64 evaluation.
//!
//!     cargo run --release --example stability_report > report.md
//!
//! Deterministic (no random seed: a fixed LCG), a few seconds in release. The tables are
//! Markdown, in the order of the nine sections of the document.

use glam::{DVec3, Vec3};
use phong::f64 as r64;
use phong::power::{
    Exact, Integer, IntegerWide, Kernel, PolyFast, PolyFine, PolyWide, PowerKernel, Schlick, SphericalGaussian, Table,
};
use phong::reflection::{blinn_phong, lambert, phong};
use phong::shading::{Flat, Gouraud, PhongShading, Triangle};
use phong::{Light, Lighting, Material, Rgb, Viewer};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// A fixed linear congruential generator: the same numbers on every run.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform on the unit sphere (f64).
    fn unit(&mut self) -> DVec3 {
        let z = 2.0 * self.next() - 1.0;
        let a = 2.0 * std::f64::consts::PI * self.next();
        let s = (1.0 - z * z).sqrt();
        DVec3::new(s * a.cos(), s * a.sin(), z)
    }
}

fn f32v(v: DVec3) -> Vec3 {
    v.as_vec3()
}

/// A unit vector in the xz-plane at `deg` degrees from +z toward +x.
fn at_angle(deg: f64) -> DVec3 {
    DVec3::new((deg * DEG).sin(), 0.0, (deg * DEG).cos())
}

/// Rotates `v` about unit `axis` by `a` radians (Rodrigues).
fn rotate(v: DVec3, axis: DVec3, a: f64) -> DVec3 {
    v * a.cos() + axis.cross(v) * a.sin() + axis * axis.dot(v) * (1.0 - a.cos())
}

/// Any unit vector perpendicular to unit `n`.
fn perpendicular(n: DVec3) -> DVec3 {
    let t = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    n.cross(t).normalize()
}

fn e(x: f64) -> String {
    if x == 0.0 { "0".into() } else { format!("{x:.2e}") }
}

fn header(cols: &[&str]) {
    println!("| {} |", cols.join(" | "));
    println!("|{}|", cols.iter().map(|_| "---").collect::<Vec<_>>().join("|"));
}

fn row(cells: &[String]) {
    println!("| {} |", cells.join(" | "));
}

// --- Sections 1 and 2: the shading schemes against Phong shading in f64 ------------------

/// Phong shading's colour (red channel) at barycentric `w`, in f64: the normalised f64
/// interpolation of the (widened) f32 vertex normals, shaded by the f64 twin.
fn phong_shading_64(scene: &r64::Lighting<'_>, m: &r64::Material, t: &Triangle, w: DVec3) -> f64 {
    let n = t.normals.map(|n| n.as_dvec3());
    let p = t.positions.map(|p| p.as_dvec3());
    let normal = (n[0] * w.x + n[1] * w.y + n[2] * w.z).normalize();
    scene.shade(m, p[0] * w.x + p[1] * w.y + p[2] * w.z, normal).r
}

/// A barycentric grid with `k` steps per edge (vertices, edge midpoints, centroid
/// included for k divisible by 6).
fn bary_grid(k: usize) -> Vec<DVec3> {
    let mut g = Vec::new();
    for i in 0..=k {
        for j in 0..=(k - i) {
            g.push(DVec3::new(i as f64, j as f64, (k - i - j) as f64) / k as f64);
        }
    }
    g
}

/// Three unit normals at polar angle `theta` (rad) around `axis`, 120° apart.
fn cone_normals(axis: DVec3, theta: f64) -> [Vec3; 3] {
    let p = perpendicular(axis);
    let tilt = |az: f64| f32v(rotate(rotate(axis, p, theta), axis, az));
    [tilt(0.0), tilt(120.0 * DEG), tilt(240.0 * DEG)]
}

fn section1() {
    println!("## 1. Gouraud losing a highlight inside a face\n");
    println!("Blinn-Phong, ks = 1, kd = 0, light = viewer = H = +z; error = |Gouraud (f32) − Phong shading");
    println!("(f64)|. Edge: two vertex normals at ±α/2 about H");
    println!("(mid-edge: Phong shading sees the peak 1, Gouraud averages cos^n(α/2)). Triangle: three");
    println!("normals on a cone about H with pairwise angle α (half-angle θ, cos α = cos²θ − ½sin²θ); worst");
    println!("over a 60-step barycentric grid, against 1 − cos^n θ (the centroid, where the interpolated");
    println!("normal is H and every vertex sees cos^n θ).\n");
    header(&["n", "α", "mid-edge error", "bound 1 − cos^n(α/2)", "triangle worst", "at", "1 − cos^n θ (cone θ)"]);
    let lights = [Light::directional(Vec3::Z, Rgb::WHITE)];
    let scene = Lighting::new(Rgb::BLACK, &lights, Viewer::OPENGL_DEFAULT);
    let l64 = [r64::Light::from(lights[0])];
    let s64 = r64::Lighting::new(r64::Rgb::BLACK, &l64, Viewer::OPENGL_DEFAULT.into());
    let grid = bary_grid(60);
    let mut thresholds = Vec::new();
    for n in [10.0f32, 50.0, 100.0, 500.0, 1000.0] {
        let m = Material::builder()
            .ambient(Rgb::BLACK)
            .diffuse(Rgb::BLACK)
            .specular(Rgb::WHITE)
            .shininess(n)
            .build()
            .unwrap();
        let m64 = r64::Material::from(m);
        let edge_error = |alpha: f64| {
            let (a, b) = (f32v(at_angle(alpha / 2.0 / DEG)), f32v(at_angle(-alpha / 2.0 / DEG)));
            let t = Triangle::new([Vec3::X, Vec3::NEG_X, Vec3::Y], [a, b, Vec3::Z]);
            let w = DVec3::new(0.5, 0.5, 0.0);
            let g = Gouraud::new(&scene, &m, &t).at(w.as_vec3()).r as f64;
            (phong_shading_64(&s64, &m64, &t, w) - g).abs()
        };
        for alpha_deg in [1.0, 2.0, 5.0, 10.0, 20.0, 30.0] {
            let alpha = alpha_deg * DEG;
            let bound = 1.0 - (alpha / 2.0).cos().powf(n as f64);
            // Cone half-angle θ with pairwise angle α: cos α = cos²θ − ½ sin²θ.
            let theta = (2.0 * (1.0 - alpha.cos()) / 3.0).sqrt().asin();
            let normals = cone_normals(DVec3::Z, theta);
            let t = Triangle::new([Vec3::X, Vec3::new(-0.5, 0.866, 0.0), Vec3::new(-0.5, -0.866, 0.0)], normals);
            let gouraud = Gouraud::new(&scene, &m, &t);
            let (mut worst, mut at) = (0.0f64, DVec3::ZERO);
            for w in &grid {
                let err = (phong_shading_64(&s64, &m64, &t, *w) - gouraud.at(w.as_vec3()).r as f64).abs();
                if err > worst {
                    (worst, at) = (err, *w);
                }
            }
            row(&[
                format!("{n}"),
                format!("{alpha_deg}°"),
                e(edge_error(alpha)),
                e(bound),
                e(worst),
                format!("({:.2}, {:.2}, {:.2})", at.x, at.y, at.z),
                e(1.0 - theta.cos().powf(n as f64)),
            ]);
        }
        // The α at which the mid-edge error first exceeds 1/255 (bisection on the measured
        // error, against the bound's closed form 2·acos((1 − 1/255)^(1/n))).
        let (mut lo, mut hi) = (0.0f64, 60.0 * DEG);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if edge_error(mid) > 1.0 / 255.0 { hi = mid } else { lo = mid }
        }
        let closed = 2.0 * (1.0 - 1.0 / 255.0f64).powf(1.0 / n as f64).acos();
        thresholds.push((n, hi / DEG, closed / DEG));
    }
    println!("\nThe vertex-normal angle α at which Gouraud's mid-edge error exceeds 1/255:\n");
    header(&["n", "α measured", "α from the bound"]);
    for (n, m, c) in thresholds {
        row(&[format!("{n}"), format!("{m:.3}°"), format!("{c:.3}°")]);
    }
    println!();
}

fn section2() {
    println!("## 2. Flat shading: first-order error against the normal spread\n");
    println!("Lambert only (kd = 1), light at β = 45° from the face normal +z; vertex normals on a cone of");
    println!("half-angle θ about +z. Flat uses the face normal; error = max over the face of |Flat − Phong");
    println!("shading (f64)|, against the first-order prediction sin β · θ. Last column: Blinn-Phong n = 50,");
    println!("ks = 1, kd = 0 with the viewer on the mirror direction (highlight at the face normal).\n");
    header(&["θ", "diffuse error", "sin β · θ", "ratio", "specular n = 50 error"]);
    let beta = 45.0;
    let lights = [Light::directional(f32v(at_angle(beta)), Rgb::WHITE)];
    let viewer = Viewer::Infinite(f32v(at_angle(-beta)));
    let scene = Lighting::new(Rgb::BLACK, &lights, viewer);
    let l64 = [r64::Light::from(lights[0])];
    let s64 = r64::Lighting::new(r64::Rgb::BLACK, &l64, viewer.into());
    let diffuse = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::WHITE)
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let shiny = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::BLACK)
        .specular(Rgb::WHITE)
        .shininess(50.0)
        .build()
        .unwrap();
    let grid = bary_grid(60);
    for theta_deg in [0.5, 1.0, 2.0, 5.0, 10.0, 20.0] {
        let theta: f64 = theta_deg * DEG;
        let t = Triangle::new(
            [Vec3::X, Vec3::new(-0.5, 0.866, 0.0), Vec3::new(-0.5, -0.866, 0.0)],
            cone_normals(DVec3::Z, theta),
        );
        let worst = |m: &Material| {
            let f = Flat::new(&scene, m, &t).color().r as f64;
            let m64 = r64::Material::from(*m);
            grid.iter().map(|w| (phong_shading_64(&s64, &m64, &t, *w) - f).abs()).fold(0.0, f64::max)
        };
        let d = worst(&diffuse);
        let pred = (beta * DEG).sin() * theta;
        row(&[format!("{theta_deg}°"), e(d), e(pred), format!("{:.3}", d / pred), e(worst(&shiny))]);
    }
    println!();
}

// --- Section 3: Phong against Blinn-Phong at grazing angles ---------------------------

fn section3() {
    println!("## 3. Phong against Blinn-Phong at grazing angles\n");
    println!("N = +z, light at θ_L from N in the xz-plane; viewer swept over the whole upper hemisphere");
    println!("(2° steps). Phong n against Blinn-Phong 4n (the matched exponent), both in f64. Cut: the");
    println!("share of the viewer hemisphere (by solid angle) where Phong is 0 because R·V < 0 but");
    println!("Blinn-Phong is still above 1/255.\n");
    header(&["θ_L", "n (Phong) / 4n (Blinn)", "max |Phong − Blinn|", "at viewer (θ, φ)", "cut by R·V < 0"]);
    for theta_l in [0.0, 45.0, 75.0, 85.0, 89.0] {
        for n in [1.0, 10.0, 50.0] {
            let l = at_angle(theta_l);
            let (mut worst, mut at, mut cut, mut total) = (0.0f64, (0.0, 0.0), 0.0, 0.0);
            for ti in 0..45 {
                let tv = (ti as f64 + 0.5) * 2.0;
                for pi in 0..180 {
                    let pv = pi as f64 * 2.0;
                    let v = DVec3::new(
                        (tv * DEG).sin() * (pv * DEG).cos(),
                        (tv * DEG).sin() * (pv * DEG).sin(),
                        (tv * DEG).cos(),
                    );
                    let p = r64::reflection::phong(DVec3::Z, l, v, n);
                    let b = r64::reflection::blinn_phong(DVec3::Z, l, v, 4.0 * n);
                    let w = (tv * DEG).sin();
                    total += w;
                    if (p - b).abs() > worst {
                        (worst, at) = ((p - b).abs(), (tv, pv));
                    }
                    let r = 2.0 * l.z * DVec3::Z - l;
                    if r.dot(v) < 0.0 && b > 1.0 / 255.0 {
                        cut += w;
                    }
                }
            }
            row(&[
                format!("{theta_l}°"),
                format!("{n} / {}", 4.0 * n),
                format!("{worst:.3}"),
                format!("({:.0}°, {:.0}°)", at.0, at.1),
                format!("{:.2}%", 100.0 * cut / total),
            ]);
        }
    }
    println!();
}

// --- Section 4: the terminator --------------------------------------------------------

fn section4() {
    println!("## 4. The terminator: the N·L gate cuts the highlight off\n");
    println!("The specular term just before the gate closes (N·L = 10⁻⁶, the light 1e-6 rad above the");
    println!("horizon) and after (N·L ≤ 0: exactly 0); the jump equals the value before. The viewer is at");
    println!("angle φ from N, in the plane of the light, on the mirror side (f64; Blinn-Phong). Smooth");
    println!("column: the same lobe multiplied by N·L (the BRDF form), which goes to 0 continuously.\n");
    header(&["n", "φ = 0°", "φ = 45°", "φ = 80°", "φ = 89°", "smooth, worst φ"]);
    let just_lit = DVec3::new(-(1.0f64 - 1e-12).sqrt(), 0.0, 1e-6);
    for n in [1.0, 4.0, 10.0, 50.0, 200.0, 1000.0] {
        let mut cells = vec![format!("{n}")];
        let mut smooth_worst = 0.0f64;
        for phi in [0.0, 45.0, 80.0, 89.0] {
            let v = at_angle(phi);
            let s = r64::reflection::blinn_phong(DVec3::Z, just_lit, v, n);
            cells.push(e(s));
        }
        for k in 0..=900 {
            let v = at_angle(k as f64 * 0.1);
            let s =
                r64::reflection::blinn_phong(DVec3::Z, just_lit, v, n) * r64::reflection::lambert(DVec3::Z, just_lit);
            smooth_worst = smooth_worst.max(s);
        }
        cells.push(e(smooth_worst));
        row(&cells);
    }
    println!("\nThe jump as the light crosses the horizon for a viewer on the grazing mirror direction");
    println!("(φ → 90°): H → N, so the jump is the full lobe, 1·ks, for every n. And against the light");
    println!("angle: the lobe at a lit light angle ψ (N·L = cos ψ) for a viewer at φ = 60°, n = 50:\n");
    header(&["ψ", "Blinn-Phong", "× N·L (smooth)", "Phong n = 12.5"]);
    let v = at_angle(60.0);
    for psi in [60.0, 75.0, 85.0, 89.0, 89.9, 90.0] {
        let l = at_angle(-psi);
        let b = r64::reflection::blinn_phong(DVec3::Z, l, v, 50.0);
        let p = r64::reflection::phong(DVec3::Z, l, v, 12.5);
        row(&[format!("{psi}°"), e(b), e(b * r64::reflection::lambert(DVec3::Z, l)), e(p)]);
    }
    println!();
}

// --- Section 5: L ≈ −V -----------------------------------------------------------------

fn section5() {
    println!("## 5. L ≈ −V: the ill-conditioned half vector\n");
    println!("N random, L random with N·L > 0, V = −L tilted by δ (so ‖L + V‖ ≈ δ), 2000 draws per row,");
    println!("Blinn-Phong base (n = 1). Evaluation error: f32 `blinn_phong` against the f64 twin on the");
    println!("same (widened) f32 inputs. Input sensitivity: the f64 result for the f32-rounded inputs");
    println!("against the f64 result for the exact f64 inputs — the conditioning, not the code.\n");
    header(&["‖L + V‖", "max evaluation error", "max input sensitivity"]);
    let mut rng = Lcg(5);
    for delta in [1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-10, 1e-20, 1e-30, 1e-38] {
        let (mut eval, mut sens) = (0.0f64, 0.0f64);
        let mut k = 0;
        while k < 2000 {
            let n = rng.unit();
            let l = rng.unit();
            if n.dot(l) < 0.05 {
                continue;
            }
            k += 1;
            let p = perpendicular(l);
            let v = -l + p * delta; // ‖L + V‖ = δ exactly in real arithmetic
            let v = v / v.length();
            let (nf, lf, vf) = (f32v(n), f32v(l), f32v(v));
            // For tiny δ, V rounded to f32 is −L rounded; build V in f32 from the offset so
            // the f32 inputs carry the offset too.
            let vf = if delta < 1e-6 { -lf + f32v(p * delta) } else { vf };
            let got = blinn_phong(nf, lf, vf, 1.0) as f64;
            let on_f32_inputs = r64::reflection::blinn_phong(nf.as_dvec3(), lf.as_dvec3(), vf.as_dvec3(), 1.0);
            let exact = r64::reflection::blinn_phong(n, l, v, 1.0);
            eval = eval.max((got - on_f32_inputs).abs());
            sens = sens.max((on_f32_inputs - exact).abs());
        }
        row(&[e(delta), e(eval), e(sens)]);
    }
    let l = Vec3::new(0.0, 0.6, 0.8);
    println!(
        "\nAt L = −V exactly: blinn_phong = {} for n = 10, {} for n = 0; Phong's R·V is defined there: phong = {} (R·V = 1 − 2(N·L)² = −0.28 → 0).",
        blinn_phong(Vec3::Z, l, -l, 10.0),
        blinn_phong(Vec3::Z, l, -l, 0.0),
        phong(Vec3::Z, l, -l, 10.0)
    );
    let tiny = Vec3::new(0.0, -0.6, -0.8) + Vec3::new(1e-30, 0.0, 0.0);
    println!(
        "‖L + V‖ = 1e-30 (its square underflows f32): blinn_phong(N = x̂·0.6 + ẑ·0.8) = {} (H = +x exactly, so N·H = 0.6).\n",
        blinn_phong(Vec3::new(0.6, 0.0, 0.8), l, tiny, 1.0)
    );
}

// --- Section 6: huge exponents, bases above 1, shininess 0 -----------------------------

fn section6() {
    println!("## 6. Huge exponents, bases slightly above 1, shininess 0\n");
    println!("Relative error of f32 `blinn_phong` against the f64 twin on the same inputs, over 20000");
    println!("random unit N, L, V with the base N·H ≥ 0.9 (near the peak, where the lobe is large):");
    println!("x^n turns the ≈ 2.7e-7 relative error of an f32 N·H into ≈ n·2.7e-7.\n");
    header(&["n", "max relative error", "÷ n", "max absolute error"]);
    let mut rng = Lcg(6);
    let mut draws = Vec::new();
    while draws.len() < 20000 {
        let (n, l) = (rng.unit(), rng.unit());
        if n.dot(l) <= 0.0 {
            continue;
        }
        // A viewer near the mirror direction: H within ~25° of N.
        let r = 2.0 * n.dot(l) * n - l;
        let v = (r + rng.unit() * 0.4).normalize();
        let h = (l + v).normalize();
        if n.dot(h) >= 0.9 {
            draws.push((f32v(n), f32v(l), f32v(v)));
        }
    }
    for s in [1.0f32, 10.0, 100.0, 1000.0, 10000.0, 100000.0] {
        let (mut rel, mut abs) = (0.0f64, 0.0f64);
        for (n, l, v) in &draws {
            let got = blinn_phong(*n, *l, *v, s) as f64;
            let want = r64::reflection::blinn_phong(n.as_dvec3(), l.as_dvec3(), v.as_dvec3(), s as f64);
            abs = abs.max((got - want).abs());
            if want > 1e-30 {
                rel = rel.max((got - want).abs() / want);
            }
        }
        row(&[format!("{s}"), e(rel), e(rel / s as f64), e(abs)]);
    }
    // How often an f32 N·H of unit vectors rounds above 1, and by how much.
    let mut rng = Lcg(7);
    let (mut above, mut worst, mut count) = (0usize, 0.0f64, 0usize);
    for _ in 0..200000 {
        let n = f32v(rng.unit());
        let h = f32v((n.as_dvec3() + rng.unit() * 1e-4).normalize()); // H ≈ N: the peak
        let l = h;
        let v = h;
        let base = n.dot(l + v) / (l + v).length();
        count += 1;
        if base > 1.0 {
            above += 1;
            worst = worst.max(base as f64 - 1.0);
        }
    }
    println!(
        "\nBases above 1: at the peak (H within 1e-4 rad of N, {count} draws) the f32 N·(L+V)/‖L+V‖ \
         exceeds 1 in {:.1}% of draws, by at most {} ({:.1} ulp of 1). Unclamped, (1 + that)^n would be:",
        100.0 * above as f64 / count as f64,
        e(worst),
        worst / f32::EPSILON as f64
    );
    println!();
    header(&["n", "(1 + excess)^n unclamped (f32 powf)", "crate (clamped to 1)"]);
    let x = 1.0 + worst as f32;
    for s in [1e3f32, 1e6, 1e7, 1e8, 1e9, f32::MAX] {
        row(&[e(s as f64), format!("{}", x.powf(s)), format!("{}", blinn_phong(Vec3::Z, Vec3::Z, Vec3::Z, s))]);
    }
    println!(
        "\nUnderflow: the lobe at a fixed base x against n (f32 crate result and the exact x^n of the same f32 x):\n"
    );
    header(&["x", "n", "crate (f32)", "exact", "absolute error"]);
    for (x, s) in [
        (0.999f32, 1e4f32),
        (0.999, 1e5),
        (0.999, 1.0e6),
        (0.5, 149.0),
        (0.5, 150.0),
        (0.5, 200.0),
        (0.99999994, 1e9),
        (0.99999994, f32::MAX),
    ] {
        let v = Vec3::new((1.0 - x * x).max(0.0).sqrt(), 0.0, x); // V.z = x
        let got = phong(Vec3::Z, Vec3::Z, v, s); // L = N = +z: R = +z, so R·V = x
        let want = (x as f64).powf(s as f64);
        row(&[format!("{x}"), e(s as f64), e(got as f64), e(want), e((got as f64 - want).abs())]);
    }
    let l = Vec3::new(0.6, 0.0, 0.8);
    println!(
        "\nShininess 0: lobe = {} on the lit side (0^0 = 1, even where R·V < 0: phong(V = −L) = {}), {} past 90°; NaN shininess on the lit side: {}.\n",
        blinn_phong(Vec3::Z, l, Vec3::Z, 0.0),
        phong(Vec3::Z, l, -l, 0.0),
        blinn_phong(Vec3::Z, -l, Vec3::Z, 0.0),
        blinn_phong(Vec3::Z, l, Vec3::Z, f32::NAN)
    );
}

// --- Section 7: shrinking, cancelling and unnormalised normals --------------------------

fn section7() {
    println!("## 7. Interpolated normals that shrink or cancel; unnormalised inputs\n");
    println!("Two unit vertex normals at angle π − 2γ, weights ½/½: the interpolated m has ‖m‖ = sin γ.");
    println!("Angles in rad, 500 random orientations per row. Evaluation error: f32 `Triangle::normal_at`");
    println!("against the f64 normalisation of the same f32 normals. Input sensitivity: that f64 direction");
    println!("against the one from the exact (unrounded) vertex normals — the rounding of the inputs");
    println!("amplified by 1/‖m‖. Last two: the prepared `PhongShading::normal_at` (vertex normals");
    println!("re-normalised first: an ulp each, amplified the same way) against `Triangle::normal_at`, and");
    println!("what the crate returns.\n");
    header(&["‖m‖", "evaluation error", "input sensitivity", "× ‖m‖ / ε", "PhongShading vs Triangle", "crate returns"]);
    let mut rng = Lcg(8);
    let scene = Lighting::new(Rgb::BLACK, &[], Viewer::OPENGL_DEFAULT);
    let angle = |a: DVec3, b: DVec3| a.normalize().cross(b.normalize()).length().asin();
    for m_len in [1.0f64, 0.1, 1e-2, 1e-3, 2e-4, 1.1e-4, 9e-5, 1e-6, 0.0] {
        let gamma = m_len.asin();
        let (mut eval, mut sens, mut prep) = (0.0f64, 0.0f64, 0.0f64);
        let mut face_used = 0;
        for _ in 0..500 {
            let axis = rng.unit();
            let p = perpendicular(axis);
            let half = std::f64::consts::FRAC_PI_2 - gamma; // each normal this far from axis
            let (a64, b64) = (rotate(axis, p, half), rotate(axis, p, -half));
            let (a, b) = (f32v(a64), f32v(b64));
            let t = Triangle::new([Vec3::ZERO, f32v(p), f32v(axis.cross(p))], [a, b, a]);
            let w = Vec3::new(0.5, 0.5, 0.0);
            let got = t.normal_at(w).as_dvec3();
            let same_inputs = a.as_dvec3() * 0.5 + b.as_dvec3() * 0.5;
            if same_inputs.length() < 1e-4 {
                face_used += 1;
                continue;
            }
            eval = eval.max(angle(got, same_inputs));
            if m_len > 0.0 {
                sens = sens.max(angle(same_inputs, a64 * 0.5 + b64 * 0.5));
            }
            let ps = PhongShading::new(&scene, &Material::OPENGL_DEFAULT, &t).normal_at(w).as_dvec3();
            prep = prep.max(angle(ps, got));
        }
        let what = if face_used == 500 {
            "face normal (cancelled)".to_string()
        } else if face_used > 0 {
            format!("face normal in {face_used}/500")
        } else {
            "unit m/‖m‖".into()
        };
        row(&[e(m_len), e(eval), e(sens), format!("{:.2}", sens * m_len / f32::EPSILON as f64), e(prep), what]);
    }
    println!("\nUnnormalised inputs: N scaled to length 1 + η (the caller forgot to normalise), 20000 random");
    println!("unit L, V with N·L > 0; max absolute error of each term against the f64 twin with unit N.\n");
    header(&["η", "lambert", "phong n = 10", "blinn_phong n = 50", "blinn_phong n = 500"]);
    let mut rng = Lcg(9);
    let mut draws = Vec::new();
    while draws.len() < 20000 {
        let (n, l, v) = (rng.unit(), rng.unit(), rng.unit());
        if n.dot(l) > 0.0 {
            draws.push((n, l, v));
        }
    }
    for eta in [-0.1, -1e-2, -1e-4, 1e-6, 1e-4, 1e-2, 0.1] {
        let mut worst = [0.0f64; 4];
        for (n, l, v) in &draws {
            let (nf, lf, vf) = (f32v(*n * (1.0 + eta)), f32v(*l), f32v(*v));
            let vals = [
                (lambert(nf, lf) as f64, r64::reflection::lambert(*n, *l)),
                (phong(nf, lf, vf, 10.0) as f64, r64::reflection::phong(*n, *l, *v, 10.0)),
                (blinn_phong(nf, lf, vf, 50.0) as f64, r64::reflection::blinn_phong(*n, *l, *v, 50.0)),
                (blinn_phong(nf, lf, vf, 500.0) as f64, r64::reflection::blinn_phong(*n, *l, *v, 500.0)),
            ];
            for (k, (got, want)) in vals.iter().enumerate() {
                worst[k] = worst[k].max((got - want).abs());
            }
        }
        row(&[format!("{eta:+e}"), e(worst[0]), e(worst[1]), e(worst[2]), e(worst[3])]);
    }
    println!();
}

// --- Section 8: power kernels at their worst input ------------------------------------

fn section8() {
    println!("## 8. Each power kernel at its worst input\n");
    println!("Relative error |k − x^n| / max(x^n, 2⁻¹⁴) against x^n in f64 of the same f32 x, over every f32");
    println!("in [1 − 2⁻¹¹, 1] plus 2²⁰ evenly spaced x in [0, 1]; worst over n ∈ {{0.5, 1, 5, 10, 50, 128,");
    println!("500, 1000}} (integer kernels: the integer n only), with the n and x where it occurs.\n");
    header(&["kernel", "worst relative error", "at n", "at x"]);
    let mut xs: Vec<f32> = Vec::new();
    let mut x = 1.0f32 - 1.0 / 2048.0;
    while x <= 1.0 {
        xs.push(x);
        x = f32::from_bits(x.to_bits() + 1);
    }
    let dense = 1u32 << 20;
    xs.extend((0..=dense).map(|i| i as f32 / dense as f32));
    let ns = [0.5f32, 1.0, 5.0, 10.0, 50.0, 128.0, 500.0, 1000.0];
    type Make = fn(f32) -> Option<Kernel>;
    let makers: [(&str, Make); 9] = [
        ("exact", |n| Some(Kernel::Exact(Exact::new(n)))),
        ("integer-wide", |n| IntegerWide::new(n).map(Kernel::IntegerWide)),
        ("integer", |n| Integer::new(n).map(Kernel::Integer)),
        ("poly-wide", |n| Some(Kernel::PolyWide(PolyWide::new(n)))),
        ("poly-fine", |n| Some(Kernel::PolyFine(PolyFine::new(n)))),
        ("poly-fast", |n| Some(Kernel::PolyFast(PolyFast::new(n)))),
        ("table", |n| Some(Kernel::Table(Table::new(n)))),
        ("schlick", |n| Some(Kernel::Schlick(Schlick::new(n)))),
        ("spherical-gaussian", |n| Some(Kernel::SphericalGaussian(SphericalGaussian::new(n)))),
    ];
    let floor = 2f64.powi(-14);
    for (name, make) in makers {
        let (mut worst, mut at_n, mut at_x) = (0.0f64, 0.0f32, 0.0f32);
        for n in ns {
            let Some(k) = make(n) else { continue };
            for chunk in xs.chunks(16) {
                let mut b = [0.0f32; 16];
                b[..chunk.len()].copy_from_slice(chunk);
                k.pow_block::<false>(&mut b);
                for (i, x) in chunk.iter().enumerate() {
                    let want = (*x as f64).powf(n as f64);
                    let err = (b[i] as f64 - want).abs() / want.max(floor);
                    if err > worst {
                        (worst, at_n, at_x) = (err, n, *x);
                    }
                }
            }
        }
        row(&[name.into(), e(worst), format!("{at_n}"), format!("{at_x:.9}")]);
    }
    println!();
}

// --- Section 9: colours near overflow, subnormal inputs --------------------------------

fn section9() {
    println!("## 9. Colours near overflow, subnormal inputs\n");
    println!("One directional light of intensity I (N·L = 0.8, viewer on the mirror direction so the");
    println!("lobe is 1), kd = 0.5, ks = 0.5: f32 `shade` against the f64 twin (exact range).\n");
    header(&["I", "f32 red", "f64 red", "relative error"]);
    let l = Vec3::new(0.6, 0.0, 0.8);
    let m = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(0.5))
        .specular(Rgb::splat(0.5))
        .shininess(10.0)
        .build()
        .unwrap();
    for i in [1.0f32, 1e30, 1e38, 3e38, f32::MAX] {
        let lights = [Light::directional(l, Rgb::splat(i))];
        let viewer = Viewer::Infinite(Vec3::new(-0.6, 0.0, 0.8));
        let c = Lighting::new(Rgb::BLACK, &lights, viewer).shade(&m, Vec3::ZERO, Vec3::Z).r as f64;
        let l64 = [r64::Light::from(lights[0])];
        let c64 = r64::Lighting::new(r64::Rgb::BLACK, &l64, viewer.into()).shade(&m.into(), DVec3::ZERO, DVec3::Z).r;
        let rel = if c.is_finite() { e((c - c64).abs() / c64) } else { "overflow (f64 > f32::MAX)".into() };
        row(&[e(i as f64), format!("{c:e}"), format!("{c64:e}"), rel]);
    }
    // Intermediate overflow: the per-light terms are summed before kd multiplies them.
    let three = [Light::directional(l, Rgb::splat(2e38)); 3];
    let kd = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::splat(0.25))
        .specular(Rgb::BLACK)
        .shininess(1.0)
        .build()
        .unwrap();
    let c = Lighting::new(Rgb::BLACK, &three, Viewer::OPENGL_DEFAULT).shade(&kd, Vec3::ZERO, Vec3::Z);
    let l64: Vec<r64::Light> = three.iter().map(|x| (*x).into()).collect();
    let c64 = r64::Lighting::new(r64::Rgb::BLACK, &l64, Viewer::OPENGL_DEFAULT.into()).shade(
        &kd.into(),
        DVec3::ZERO,
        DVec3::Z,
    );
    println!(
        "\nIntermediate overflow: three lights of 2e38, kd = 0.25: Σ I·N·L = 4.8e38 overflows before kd scales it; f32 red = {:e}, f64 red = {:e} (fits f32).",
        c.r, c64.r
    );
    let dark = Material::builder()
        .ambient(Rgb::BLACK)
        .diffuse(Rgb::new(0.0, 0.5, 0.5))
        .specular(Rgb::BLACK)
        .shininess(10.0)
        .build()
        .unwrap();
    let near = [Light::point(Vec3::new(0.0, 0.0, 1e-30), Rgb::WHITE).with_attenuation(0.0, 0.0, 1.0).unwrap()];
    let c = Lighting::new(Rgb::BLACK, &near, Viewer::OPENGL_DEFAULT).shade(&dark, Vec3::ZERO, Vec3::Z);
    println!(
        "Inverse-square light 1e-30 away (factor 1e60 overflows) on kd = (0, 0.5, 0.5): {:?} (red is 0, not ∞·0 = NaN).\n",
        c
    );

    println!("Subnormal inputs: light directions given as (3, 0, 4)·s and random directions scaled by s,");
    println!("normalised by `Light::directional` (max angle error against the exact direction, 2000 draws):\n");
    header(&["s", "(3, 0, 4)·s →", "max angle error (rad)"]);
    let mut rng = Lcg(10);
    for s in [1.0f32, 1e-20, 1e-38, 1e-40, 1e-44] {
        let d = Light::directional(Vec3::new(3.0 * s, 0.0, 4.0 * s), Rgb::WHITE);
        let phong::Source::Directional { to_light } = d.source() else { unreachable!() };
        let mut worst = 0.0f64;
        for _ in 0..2000 {
            let u = f32v(rng.unit());
            let scaled = u * s;
            let phong::Source::Directional { to_light: t } = Light::directional(scaled, Rgb::WHITE).source() else {
                unreachable!()
            };
            if scaled == Vec3::ZERO {
                continue;
            }
            let exact = scaled.as_dvec3().normalize();
            worst = worst.max(t.as_dvec3().cross(exact).length().asin());
        }
        row(&[e(s as f64), format!("{to_light:?}"), e(worst)]);
    }
    let sub = f32::from_bits(1);
    println!(
        "\nSubnormal normal component N = (1e-45, 0, 1): lambert = {}; subnormal shininess n = 1e-45: blinn_phong at N·H = 0.5 is {}; light colour 1e-40: diffuse red = {:e} (f64: {:e}).\n",
        lambert(Vec3::new(sub, 0.0, 1.0), Vec3::Z),
        blinn_phong(Vec3::Z, Vec3::new(0.0, 0.8660254, 0.5), Vec3::new(0.0, 0.8660254, 0.5), sub),
        Lighting::new(Rgb::BLACK, &[Light::directional(l, Rgb::splat(1e-40))], Viewer::OPENGL_DEFAULT)
            .shade(
                &Material::builder()
                    .ambient(Rgb::BLACK)
                    .diffuse(Rgb::WHITE)
                    .specular(Rgb::BLACK)
                    .shininess(1.0)
                    .build()
                    .unwrap(),
                Vec3::ZERO,
                Vec3::Z
            )
            .r,
        1e-40f32 as f64 * 0.8
    );
}

fn main() {
    println!("<!-- generated by `cargo run --release --example stability_report` -->\n");
    section1();
    section2();
    section3();
    section4();
    section5();
    section6();
    section7();
    section8();
    section9();
}
