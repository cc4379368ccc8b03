// phong::wgsl — lights (mirrors src/light.rs), laid out as phong::GpuLight (96 bytes,
// std140 and std430): directional or point, OpenGL's attenuation 1 / (kc + kl·d + kq·d²)
// and spot cone c^e for c = (−L)·D ≥ cos(cutoff), c > 0; separate ambient, diffuse and
// specular colours as OpenGL 2.1 §2.14.1.
struct GpuLight {
    // Point light: its position. Directional light: the unit direction toward it.
    position: vec3<f32>,
    // PHONG_LIGHT_DIRECTIONAL or PHONG_LIGHT_POINT.
    kind: u32,
    // The unit spot axis D, from the light outward (zero: the light gives nothing).
    spot_direction: vec3<f32>,
    // cos(cutoff) of the spot cone.
    spot_cos_cutoff: f32,
    // (kc, kl, kq); ignored by directional lights.
    attenuation: vec3<f32>,
    // The spot exponent e ≥ 0.
    spot_exponent: f32,
    // The light's ambient colour (linear RGB).
    ambient: vec3<f32>,
    // 1 when the light has a spot cone, 0 when not.
    spot: u32,
    // The light's diffuse colour (linear RGB).
    diffuse: vec3<f32>,
    _pad0: f32,
    // The light's specular colour (linear RGB).
    specular: vec3<f32>,
    _pad1: f32,
}

// GpuLight.kind: a light at infinity.
const PHONG_LIGHT_DIRECTIONAL: u32 = 0u;
// GpuLight.kind: a light at a point.
const PHONG_LIGHT_POINT: u32 = 1u;

// 1 / (kc + kl·d + kq·d²) at distance d ≥ 0, in Horner's form; 1/kc exactly when there are
// no distance terms.
fn phong_attenuation(k: vec3<f32>, d: f32) -> f32 {
    if k.y == 0.0 && k.z == 0.0 {
        return 1.0 / k.x;
    }
    return 1.0 / (k.x + d * (k.y + d * k.z));
}

// The spot factor for a point seen from the light in unit direction from_light:
// c^e with c = from_light·D when c ≥ cos(cutoff) and c > 0, else 0.
fn phong_spot_factor(light: GpuLight, from_light: vec3<f32>) -> f32 {
    let c = dot(from_light, light.spot_direction);
    if c >= light.spot_cos_cutoff && c > 0.0 {
        // c ∈ (0, 1]; c⁰ = 1 exactly (the uniform cone).
        if light.spot_exponent == 0.0 {
            return 1.0;
        }
        return pow(min(c, 1.0), light.spot_exponent);
    }
    return 0.0;
}

// What a light delivers at `position`: (L, attenuation × spot). L is the unit direction
// toward the light (zero at a point light's own position), the factor ≥ 0.
fn phong_incident(light: GpuLight, position: vec3<f32>) -> vec4<f32> {
    var to_light = light.position;
    var attenuation = 1.0;
    if light.kind == PHONG_LIGHT_POINT {
        let ul = phong_unit_and_length(light.position - position);
        to_light = ul.xyz;
        attenuation = phong_attenuation(light.attenuation, ul.w);
    }
    var spot = 1.0;
    if light.spot != 0u {
        spot = phong_spot_factor(light, -to_light);
    }
    // ∞·0 → 0: an attenuation that overflowed near the light, outside the cone.
    return vec4<f32>(to_light, phong_mul_limit(vec3<f32>(attenuation), vec3<f32>(spot)).x);
}
