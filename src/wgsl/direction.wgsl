// phong::wgsl — directions and limit products (mirrors src/direction.rs and Rgb::mul_limit).
//
// Every name starts with `phong_` so the source can be pasted into any shader.

// Below this, ‖v‖² may have lost bits to underflow: take the scaled path (2^-126 / 2^-23).
const PHONG_TINY: f32 = 0x1p-103f;
// The largest finite f32: ‖v‖² above it has overflowed.
const PHONG_F32_MAX: f32 = 0x1.fffffep+127f;

// (v / ‖v‖, ‖v‖), or (0, 0) for the zero vector.
//
// v / sqrt(v·v) when v·v is a normal, finite number; otherwise v is first divided by its
// largest |component| (exact in direction, and that component becomes ±1), so tiny and
// huge vectors keep their true direction, as on the CPU.
fn phong_unit_and_length(v: vec3<f32>) -> vec4<f32> {
    let len2 = dot(v, v);
    if len2 >= PHONG_TINY && len2 <= PHONG_F32_MAX {
        let len = sqrt(len2);
        return vec4<f32>(v / len, len);
    }
    let m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if m == 0.0 {
        return vec4<f32>(0.0);
    }
    let u = v / m;
    let len_u = sqrt(dot(u, u));
    return vec4<f32>(u / len_u, m * len_u);
}

// a·b per channel, 0 where either factor is 0 (so ∞·0 = 0, never NaN), as Rgb::mul_limit.
fn phong_mul_limit(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    let zero = vec3<f32>(0.0);
    return select(a * b, zero, (a == zero) | (b == zero));
}
