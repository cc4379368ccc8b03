// phong::wgsl — the material, laid out as phong::GpuMaterial (64 bytes, std140 and std430).
struct GpuMaterial {
    ambient: vec3<f32>,
    shininess: f32,
    diffuse: vec3<f32>,
    lobe: u32,
    specular: vec3<f32>,
    _pad0: f32,
    emission: vec3<f32>,
    _pad1: f32,
}

// GpuMaterial.lobe: Phong's max(R·V, 0)^n.
const PHONG_LOBE_PHONG: u32 = 0u;
// GpuMaterial.lobe: Blinn-Phong's max(N·H, 0)^n.
const PHONG_LOBE_BLINN_PHONG: u32 = 1u;
