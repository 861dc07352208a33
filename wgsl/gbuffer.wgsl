// One supersampled G-buffer sample, 64 bytes, the same bytes as the Rust
// #[repr(C, align(16))] struct (each vec3 fills its 16-byte slot with the f32 after it).
// Mirror: math/src/gbuffer.rs GSample
struct AgaaGSample {
    normal: vec3<f32>,
    depth: f32,
    base_color: vec3<f32>,
    metallic: f32,
    emissive: vec3<f32>,
    specular: f32,
    a2_widened: f32,
    shadow: f32,
    shading_model: u32,
    _pad: u32,
}
