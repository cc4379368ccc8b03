// phong::wgsl — shade over all lights (mirrors Lighting::shade and shade_parts).
//
// Needs phong::wgsl::MODEL and two functions from the including shader, which say where
// the lights are (a storage buffer, a uniform array, constants):
//
//   fn phong_light_count() -> u32
//   fn phong_light(i: u32) -> GpuLight

// The colour parts at `position` with outward `normal` (any length: normalised here): emission + ambient, diffuse,
// specular; linear RGB, unclamped.
fn phong_shade_parts(
    material: GpuMaterial,
    scene_ambient: vec3<f32>,
    viewer: GpuViewer,
    position: vec3<f32>,
    normal: vec3<f32>,
) -> PhongShadeParts {
    // One normal policy with the CPU: the normal is normalised (any length; zero is unlit).
    let n = phong_unit_and_length(normal).xyz;
    let v = phong_to_viewer(viewer, position);
    let specular_on = phong_specular_on(material, v);
    var sums = phong_sums_zero();
    let count = phong_light_count();
    for (var i = 0u; i < count; i += 1u) {
        sums = phong_add_light(sums, phong_light(i), material, position, n, v, specular_on);
    }
    return phong_finish(sums, material, scene_ambient);
}

// The colour at `position` with outward `normal` (normalised here): linear RGB, unclamped (HDR).
fn phong_shade(
    material: GpuMaterial,
    scene_ambient: vec3<f32>,
    viewer: GpuViewer,
    position: vec3<f32>,
    normal: vec3<f32>,
) -> vec3<f32> {
    return phong_total(phong_shade_parts(material, scene_ambient, viewer, position, normal));
}
