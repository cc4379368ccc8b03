// phong::wgsl — the sum over lights (mirrors Lighting::shade_parts in src/lighting.rs):
//
//   I = ke + Ia ⊙ ka + Σᵢ fᵢ·(Iaᵢ ⊙ ka + [N·Lᵢ > 0]·(Idᵢ ⊙ kd·(N·Lᵢ) + Isᵢ ⊙ ks·lobe(N, Lᵢ, V)))
//
// with fᵢ = attenuation × spot and OpenGL 2.1's (§2.14.1) per-light ambient, diffuse and
// specular colours. kd, ks and ka are factored out of the sums, as on the CPU.

// The three sums before the material's colours multiply them.
struct PhongSums {
    // Σᵢ fᵢ·Iaᵢ (every light that reaches the point, lit side or not, as in OpenGL).
    ambient: vec3<f32>,
    // Σᵢ fᵢ·Idᵢ·(N·Lᵢ) over the lights with N·Lᵢ > 0.
    diffuse: vec3<f32>,
    // Σᵢ fᵢ·Isᵢ·lobeᵢ over the lights with N·Lᵢ > 0.
    specular: vec3<f32>,
}

// The three parts of the colour, as phong::ShadeParts: `ambient` is ke + Ia ⊙ ka (plus the
// lights' ambient), `diffuse` and `specular` the two sums times kd and ks.
struct PhongShadeParts {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// Empty sums, to start the loop over lights with.
fn phong_sums_zero() -> PhongSums {
    return PhongSums(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
}

// Whether a highlight can be seen at all: ks ≠ 0 and V defined.
fn phong_specular_on(material: GpuMaterial, v: vec3<f32>) -> bool {
    return any(material.specular != vec3<f32>(0.0)) && any(v != vec3<f32>(0.0));
}

// `sums` plus one light's contribution at `position` with unit `normal` and viewer
// direction `v` (from phong_to_viewer); `specular_on` from phong_specular_on.
fn phong_add_light(
    sums: PhongSums,
    light: GpuLight,
    material: GpuMaterial,
    position: vec3<f32>,
    normal: vec3<f32>,
    v: vec3<f32>,
    specular_on: bool,
) -> PhongSums {
    var out = sums;
    let incident = phong_incident(light, position);
    let l = incident.xyz;
    let f = vec3<f32>(incident.w);
    // Exactly 0 for a black ambient colour: then the sum is bit for bit the CPU's.
    out.ambient += phong_mul_limit(light.ambient, f);
    let n_dot_l = dot(normal, l);
    // The gate: no light from behind.
    if n_dot_l <= 0.0 || incident.w == 0.0 {
        return out;
    }
    // ∞·0 → 0: a colour channel of 0 times an overflowed factor (inverse-square light very
    // close) adds nothing.
    // The CPU's order: the factor times the scalar first, then the colour.
    out.diffuse += light.diffuse * (incident.w * clamp(n_dot_l, 0.0, 1.0));
    if specular_on {
        var lobe: f32;
        if material.lobe == PHONG_LOBE_PHONG {
            lobe = phong_phong_lit(normal, l, v, n_dot_l, material.shininess);
        } else {
            lobe = phong_blinn_phong_lit(normal, l, v, material.shininess);
        }
        // A zero lobe adds exactly nothing (and skipping it avoids ∞·0).
        if lobe != 0.0 {
            out.specular += light.specular * (incident.w * lobe);
        }
    }
    return out;
}

// The parts of the colour from the sums: ke + (Ia ⊙ ka + (Σ fᵢIaᵢ) ⊙ ka), kd ⊙ Σ…, ks ⊙ Σ…,
// in the CPU's order.
fn phong_finish(sums: PhongSums, material: GpuMaterial, scene_ambient: vec3<f32>) -> PhongShadeParts {
    return PhongShadeParts(
        material.emission + (scene_ambient * material.ambient + phong_mul_limit(sums.ambient, material.ambient)),
        phong_mul_limit(sums.diffuse, material.diffuse),
        phong_mul_limit(sums.specular, material.specular),
    );
}

// ambient + diffuse + specular, in that order (as phong::ShadeParts::total).
fn phong_total(parts: PhongShadeParts) -> vec3<f32> {
    return parts.ambient + parts.diffuse + parts.specular;
}
