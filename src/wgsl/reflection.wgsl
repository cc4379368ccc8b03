// phong::wgsl — the reflection terms (mirrors src/reflection/): Lambert, Phong (1975)
// and Blinn-Phong (1977), with the crate's conventions: N, L, V unit and pointing away
// from the surface; both lobes 0 where N·L ≤ 0; the base clamped to [0, 1] before the
// power; 0⁰ = 1 (shininess 0 gives 1 over the lit side); L = −V gives a Blinn-Phong lobe
// of 0 for n > 0, never NaN.

// clamp(base, 0, 1)^n with 0⁰ = 1 and negative n read as 0.
//
// WGSL's pow(x, y) is only defined for x > 0 (its accuracy is that of exp2(y·log2(x))),
// so the x = 0 case, 0^n = 0 for n > 0, is written out.
fn phong_lobe_power(base: f32, shininess: f32) -> f32 {
    let x = clamp(base, 0.0, 1.0);
    if shininess > 0.0 {
        return select(pow(x, shininess), 0.0, x == 0.0);
    }
    return 1.0;
}

// Lambert's cosine law max(N·L, 0), clamped to ≤ 1 (rounding can push N·L of unit
// vectors just above 1).
fn phong_lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return clamp(dot(n, l), 0.0, 1.0);
}

// Phong's lobe where N·L = n_dot_l > 0 is already known: R = 2(N·L)N − L, max(R·V, 0)^n.
fn phong_phong_lit(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, n_dot_l: f32, shininess: f32) -> f32 {
    let r = n * (2.0 * n_dot_l) - l;
    return phong_lobe_power(dot(r, v), shininess);
}

// Phong's specular term max(R·V, 0)^n, 0 where N·L ≤ 0.
fn phong_phong(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, shininess: f32) -> f32 {
    let n_dot_l = dot(n, l);
    if n_dot_l <= 0.0 {
        return 0.0;
    }
    return phong_phong_lit(n, l, v, n_dot_l, shininess);
}

// Blinn-Phong's lobe where N·L > 0 is already known: N·H = N·(L + V) / ‖L + V‖ from the
// sum directly (one division, no normalised H). When ‖L + V‖² would under- or overflow,
// L + V is first divided by its largest |component|, so every L ≠ −V gets its true half
// vector; L = −V gives N·H = 0, so the lobe is 0^n.
fn phong_blinn_phong_lit(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, shininess: f32) -> f32 {
    let s = l + v;
    let len2 = dot(s, s);
    var cos_nh = 0.0;
    if len2 >= PHONG_TINY && len2 <= PHONG_F32_MAX {
        cos_nh = dot(n, s) / sqrt(len2);
    } else {
        let m = max(abs(s.x), max(abs(s.y), abs(s.z)));
        if m != 0.0 {
            let t = s / m;
            cos_nh = dot(n, t) / sqrt(dot(t, t));
        }
    }
    return phong_lobe_power(cos_nh, shininess);
}

// Blinn-Phong's specular term max(N·H, 0)^n, H = normalize(L + V), 0 where N·L ≤ 0.
fn phong_blinn_phong(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, shininess: f32) -> f32 {
    if dot(n, l) <= 0.0 {
        return 0.0;
    }
    return phong_blinn_phong_lit(n, l, v, shininess);
}
