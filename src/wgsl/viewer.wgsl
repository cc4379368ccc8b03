// phong::wgsl — the viewer (mirrors src/viewer.rs), laid out as phong::GpuViewer (16 bytes).
struct GpuViewer {
    // Infinite viewer: the unit direction toward it. Local viewer: the eye position.
    position: vec3<f32>,
    // 0: at infinity (OpenGL's default); 1: at `position`.
    local: u32,
}

// V, the unit direction from `position` toward the viewer, or zero where undefined
// (a local viewer at the point itself).
fn phong_to_viewer(viewer: GpuViewer, position: vec3<f32>) -> vec3<f32> {
    if viewer.local == 0u {
        return viewer.position;
    }
    return phong_unit_and_length(viewer.position - position).xyz;
}
