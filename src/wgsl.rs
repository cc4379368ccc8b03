//! The model as WGSL source: the same reflection terms, lights, viewer and `shade` as the
//! crate, for a shader to include, so a GPU renderer lights exactly as the CPU does.
//!
//! Two `&'static str`s, shipped inside the crate (no run-time dependency, no feature):
//!
//! - [`MODEL`]: self-contained. The structs `GpuMaterial`, `GpuLight`, `GpuViewer`
//!   (laid out as [`GpuMaterial`](crate::GpuMaterial), [`GpuLight`](crate::GpuLight) and
//!   [`GpuViewer`](crate::GpuViewer); upload those with the `bytemuck` feature), and the
//!   functions, all named `phong_*`:
//!   - `phong_lambert(n, l)`, `phong_phong(n, l, v, shininess)`,
//!     `phong_blinn_phong(n, l, v, shininess)`: [`reflection`](crate::reflection)'s terms;
//!   - `phong_attenuation(k, d)`, `phong_spot_factor(light, from_light)`,
//!     `phong_incident(light, p)` (`vec4(L, attenuation × spot)`): [`Light`](crate::Light)'s;
//!   - `phong_to_viewer(viewer, p)`: [`Viewer::to_viewer`](crate::Viewer::to_viewer);
//!   - `phong_sums_zero()`, `phong_specular_on(material, v)`, `phong_add_light(sums,
//!     light, material, p, n, v, specular_on)`, `phong_finish(sums, material, ambient)`
//!     and `phong_total(parts)`: the sum over lights one light at a time, for lights kept
//!     anywhere.
//! - [`SHADE`]: `phong_shade_parts(material, ambient, viewer, p, n)` and
//!   `phong_shade(...)`, [`Lighting::shade_parts`](crate::Lighting::shade_parts) and
//!   [`Lighting::shade`](crate::Lighting::shade). It needs `MODEL` and two functions from
//!   the including shader that say where the lights are:
//!   `fn phong_light_count() -> u32` and `fn phong_light(i: u32) -> GpuLight`.
//!
//! The conventions are the crate's (see `docs/formulas.md`): `N`, `L`, `V` unit and
//! pointing away from the surface; both lobes 0 where `N·L ≤ 0`; the base clamped to
//! [0, 1] before the power; `0⁰ = 1`; `L = −V` gives a Blinn-Phong lobe of 0; the half
//! vector and directions are computed with the same scaled forms where `‖v‖²` would under-
//! or overflow; `∞·0 = 0` in the colour products. Each function evaluates the same
//! operations in the same order as the Rust code.
//!
//! What a GPU cannot promise, and so the shader does not either: WGSL lets an
//! implementation assume there are no infinities or NaNs and flush subnormals to zero
//! (WGSL specification, §15.7.2 "Differences from IEEE-754"), so
//! the CPU's NaN propagation and its handling of overflowed inputs (points ~1e38 apart) are
//! not mirrored; and WGSL's `pow`, `sqrt` and division are not correctly rounded (§15.7.4
//! "Floating Point Accuracy": `pow` is only as accurate as `exp2(y·log2(x))`). How
//! close a real device comes is measured, per term and case, in `docs/gpu.md`.
//!
//! OpenGL 2.1's per-light ambient colour (§2.14.1 of the specification) is in `GpuLight`
//! and added as `fᵢ·Iaᵢ ⊙ ka`; [`GpuLight::from`](crate::GpuLight) fills it with black, as
//! [`Light`](crate::Light) has one colour, so the two sides compute the same sum.
//!
//! ```
//! // A compute shader that shades with the crate's model, lights from a storage buffer.
//! let shader = format!(
//!     "{}{}{}",
//!     phong::wgsl::MODEL,
//!     phong::wgsl::SHADE,
//!     r#"
//! @group(0) @binding(0) var<storage, read> lights: array<GpuLight>;
//! @group(0) @binding(1) var<storage, read_write> out: array<vec4<f32>>;
//! fn phong_light_count() -> u32 { return arrayLength(&lights); }
//! fn phong_light(i: u32) -> GpuLight { return lights[i]; }
//! @compute @workgroup_size(1)
//! fn main() {
//!     let m = GpuMaterial(vec3(0.2), 10.0, vec3(0.8), PHONG_LOBE_BLINN_PHONG, vec3(0.5), 0.0, vec3(0.0), 0.0);
//!     let eye = GpuViewer(vec3(0.0, 0.0, 1.0), 0u);
//!     out[0] = vec4(phong_shade(m, vec3(0.2), eye, vec3(0.0), vec3(0.0, 0.0, 1.0)), 1.0);
//! }
//! "#
//! );
//! let module = naga::front::wgsl::parse_str(&shader).expect("parses");
//! naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
//!     .validate(&module)
//!     .expect("validates");
//! // By hand: six rows of 16 bytes.
//! let light = module.types.iter().find(|(_, t)| t.name.as_deref() == Some("GpuLight")).unwrap().1;
//! assert!(matches!(light.inner, naga::TypeInner::Struct { span: 96, .. }));
//! ```

/// The model, self-contained: the structs `GpuMaterial`, `GpuLight`, `GpuViewer` and the
/// `phong_*` functions listed in the [module docs](self).
pub const MODEL: &str = concat!(
    include_str!("wgsl/direction.wgsl"),
    "\n",
    include_str!("wgsl/reflection.wgsl"),
    "\n",
    include_str!("wgsl/material.wgsl"),
    "\n",
    include_str!("wgsl/light.wgsl"),
    "\n",
    include_str!("wgsl/viewer.wgsl"),
    "\n",
    include_str!("wgsl/lighting.wgsl"),
);

/// `phong_shade_parts` and `phong_shade` over all lights: needs [`MODEL`] and the
/// shader's own `fn phong_light_count() -> u32` and `fn phong_light(i: u32) -> GpuLight`.
pub const SHADE: &str = include_str!("wgsl/shade.wgsl");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_is_namespaced() {
        for src in [MODEL, SHADE] {
            for line in src.lines().filter(|l| l.starts_with("fn ")) {
                assert!(line.starts_with("fn phong_"), "{line}");
            }
        }
        assert!(MODEL.contains("struct GpuLight {") && SHADE.contains("fn phong_shade("));
    }
}
