//! `phong::wgsl` without a GPU: the shipped WGSL parses and validates with naga (the
//! shader compiler wgpu uses), in every address space a shader would put it in, and every
//! struct's layout as naga computes it (member offsets, size, alignment, array stride)
//! equals the Rust layout type's.

use core::mem::{offset_of, size_of};
use naga::proc::{Alignment, Layouter};
use naga::valid::{Capabilities, ValidationFlags, Validator};
use naga::{Module, TypeInner};
use phong::{GpuLight, GpuMaterial, GpuViewer, wgsl};

/// The shader's own hooks for `wgsl::SHADE`, and uses of every struct in the uniform and
/// storage address spaces, where naga checks the layout rules (std140 for uniform arrays).
const HOST: &str = r#"
@group(0) @binding(0) var<storage, read> lights: array<GpuLight>;
@group(0) @binding(1) var<uniform> materials: array<GpuMaterial, 4>;
@group(0) @binding(2) var<uniform> uniform_lights: array<GpuLight, 4>;
@group(0) @binding(3) var<uniform> viewer: GpuViewer;
@group(0) @binding(4) var<storage, read_write> out: array<vec4<f32>>;
fn phong_light_count() -> u32 { return arrayLength(&lights); }
fn phong_light(i: u32) -> GpuLight { return lights[i]; }
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let m = materials[id.x % 4u];
    let n = vec3<f32>(0.0, 0.0, 1.0);
    let p = vec3<f32>(f32(id.x), 0.0, 0.0);
    var sums = phong_sums_zero();
    let v = phong_to_viewer(viewer, p);
    sums = phong_add_light(sums, uniform_lights[id.y % 4u], m, p, n, v, phong_specular_on(m, v));
    let one = phong_total(phong_finish(sums, m, vec3<f32>(0.1)));
    out[id.x] = vec4<f32>(phong_shade(m, vec3<f32>(0.1), viewer, p, n) + one, phong_lambert(n, v));
}
"#;

fn validated(source: &str) -> Module {
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    if let Err(e) = Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module) {
        panic!("{}", e.emit_to_string(source));
    }
    module
}

/// `(name, offset, size)` of each member of the WGSL struct `name`, and its layout.
fn wgsl_struct(module: &Module, name: &str) -> (Vec<(String, u32, u32)>, u32, Alignment, u32) {
    let mut layouter = Layouter::default();
    layouter.update(module.to_ctx()).expect("layouts");
    let (handle, ty) =
        module.types.iter().find(|(_, t)| t.name.as_deref() == Some(name)).unwrap_or_else(|| panic!("no {name}"));
    let TypeInner::Struct { members, span } = &ty.inner else { panic!("{name} is not a struct") };
    let fields = members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset, layouter[m.ty].size)).collect();
    (fields, *span, layouter[handle].alignment, layouter[handle].to_stride())
}

/// Compares the WGSL struct with the Rust fields `(name, offset, size)`, in order.
fn assert_same_layout(module: &Module, name: &str, rust: &[(&str, usize, usize)], rust_size: usize) {
    let (wgsl, span, align, stride) = wgsl_struct(module, name);
    let rust: Vec<(String, u32, u32)> = rust.iter().map(|&(n, o, s)| (n.to_owned(), o as u32, s as u32)).collect();
    assert_eq!(wgsl, rust, "{name}: WGSL members (left) vs Rust fields (right), as (name, offset, size)");
    assert_eq!(span as usize, rust_size, "{name}: WGSL size vs size_of");
    // 16-byte alignment in the shader; the Rust size is a multiple of it, so a Rust slice
    // has the shader array's stride.
    assert_eq!(align, Alignment::SIXTEEN, "{name}: alignment");
    assert_eq!(stride as usize, rust_size, "{name}: array stride vs size_of");
}

macro_rules! fields {
    ($t:ty: $($f:ident: $ft:ty),* $(,)?) => {
        [$((stringify!($f), offset_of!($t, $f), size_of::<$ft>())),*]
    };
}

#[test]
fn the_model_validates_on_its_own() {
    validated(wgsl::MODEL);
}

#[test]
fn model_shade_and_a_host_validate_together() {
    validated(&format!("{}\n{}\n{HOST}", wgsl::MODEL, wgsl::SHADE));
}

#[test]
fn shade_needs_the_host_hooks() {
    // Without `phong_light_count` / `phong_light` the source must not validate: the test
    // above is not passing because SHADE is empty or unused.
    let source = format!("{}\n{}", wgsl::MODEL, wgsl::SHADE);
    assert!(naga::front::wgsl::parse_str(&source).is_err());
}

#[test]
fn gpu_material_layout_matches_wgsl() {
    let m = validated(wgsl::MODEL);
    let rust = fields!(GpuMaterial: ambient: [f32; 3], shininess: f32, diffuse: [f32; 3], lobe: u32,
        specular: [f32; 3], _pad0: f32, emission: [f32; 3], _pad1: f32);
    assert_same_layout(&m, "GpuMaterial", &rust, size_of::<GpuMaterial>());
}

#[test]
fn gpu_light_layout_matches_wgsl() {
    let m = validated(wgsl::MODEL);
    let rust = fields!(GpuLight: position: [f32; 3], kind: u32, spot_direction: [f32; 3], spot_cos_cutoff: f32,
        attenuation: [f32; 3], spot_exponent: f32, ambient: [f32; 3], spot: u32, diffuse: [f32; 3], _pad0: f32,
        specular: [f32; 3], _pad1: f32);
    assert_same_layout(&m, "GpuLight", &rust, size_of::<GpuLight>());
}

#[test]
fn gpu_viewer_layout_matches_wgsl() {
    let m = validated(wgsl::MODEL);
    let rust = fields!(GpuViewer: position: [f32; 3], local: u32);
    assert_same_layout(&m, "GpuViewer", &rust, size_of::<GpuViewer>());
}

#[test]
fn the_wgsl_constants_are_the_rust_ones() {
    let m = validated(wgsl::MODEL);
    let value = |name: &str| -> u32 {
        let (_, c) = m.constants.iter().find(|(_, c)| c.name.as_deref() == Some(name)).expect(name);
        match m.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::U32(v)) => v,
            ref e => panic!("{name} = {e:?}"),
        }
    };
    assert_eq!(value("PHONG_LOBE_PHONG"), GpuMaterial::LOBE_PHONG);
    assert_eq!(value("PHONG_LOBE_BLINN_PHONG"), GpuMaterial::LOBE_BLINN_PHONG);
    assert_eq!(value("PHONG_LIGHT_DIRECTIONAL"), GpuLight::DIRECTIONAL);
    assert_eq!(value("PHONG_LIGHT_POINT"), GpuLight::POINT);
}
