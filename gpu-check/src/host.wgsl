// The check's host shader: one invocation per case, appended to phong::wgsl::MODEL and
// phong::wgsl::SHADE. Every term the check compares is written out.

struct Case {
    n: vec3<f32>,
    first_light: u32,
    l: vec3<f32>,
    shininess: f32,
    v: vec3<f32>,
    light_count: u32,
    p: vec3<f32>,
    distance: f32,
    scene_ambient: vec3<f32>,
    _pad: f32,
    viewer: GpuViewer,
    material: GpuMaterial,
}

struct CaseOut {
    // phong_lambert(n, l), phong_phong(n, l, v, s), phong_blinn_phong(n, l, v, s),
    // phong_attenuation(first light, distance)
    terms: vec4<f32>,
    // phong_incident(first light, p): (L, attenuation × spot)
    incident: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    total: vec4<f32>,
}

@group(0) @binding(0) var<storage, read> cases: array<Case>;
@group(0) @binding(1) var<storage, read> lights: array<GpuLight>;
@group(0) @binding(2) var<storage, read_write> outs: array<CaseOut>;

var<private> case_first: u32;
var<private> case_count: u32;

fn phong_light_count() -> u32 {
    return case_count;
}

fn phong_light(i: u32) -> GpuLight {
    return lights[case_first + i];
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= arrayLength(&cases) {
        return;
    }
    let c = cases[i];
    case_first = c.first_light;
    case_count = c.light_count;
    let first = lights[c.first_light];
    let parts = phong_shade_parts(c.material, c.scene_ambient, c.viewer, c.p, c.n);
    let total = phong_shade(c.material, c.scene_ambient, c.viewer, c.p, c.n);
    outs[i] = CaseOut(
        vec4<f32>(
            phong_lambert(c.n, c.l),
            phong_phong(c.n, c.l, c.v, c.shininess),
            phong_blinn_phong(c.n, c.l, c.v, c.shininess),
            phong_attenuation(first.attenuation, c.distance),
        ),
        phong_incident(first, c.p),
        vec4<f32>(parts.ambient, 0.0),
        vec4<f32>(parts.diffuse, 0.0),
        vec4<f32>(parts.specular, 0.0),
        vec4<f32>(total, 0.0),
    );
}
