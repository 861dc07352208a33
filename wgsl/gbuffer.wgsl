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

// The two Rgba32Uint texels of a sample: surface = (depth, oct.x, oct.y, α²)
// as f32 bits; material = (base rgb + metallic unorm8, specular + shadow
// unorm16, emissive rg f16, emissive b f16 | model << 16 | object << 24).
// Mirror: math/src/gbuffer.rs GTexels
struct AgaaGTexels {
    surface: vec4<u32>,
    material: vec4<u32>,
}

// Encodes a sample and its object id (the fill pass's output).
// Mirror: math/src/gbuffer.rs gbuffer_encode
fn agaa_gbuffer_encode(s: AgaaGSample, object: u32) -> AgaaGTexels {
    let oct = agaa_oct_encode(s.normal);
    let t0 = vec4<u32>(bitcast<u32>(s.depth), bitcast<u32>(oct.x), bitcast<u32>(oct.y), bitcast<u32>(s.a2_widened));
    let b = s.base_color;
    let t1 = vec4<u32>(
        agaa_unorm_bits(b.x, 8u) | (agaa_unorm_bits(b.y, 8u) << 8u) | (agaa_unorm_bits(b.z, 8u) << 16u) | (agaa_unorm_bits(s.metallic, 8u) << 24u),
        agaa_unorm_bits(s.specular, 16u) | (agaa_unorm_bits(s.shadow, 16u) << 16u),
        agaa_f16_bits(s.emissive.x) | (agaa_f16_bits(s.emissive.y) << 16u),
        agaa_f16_bits(s.emissive.z) | ((s.shading_model & 0xffu) << 16u) | ((object & 0xffu) << 24u),
    );
    return AgaaGTexels(t0, t1);
}

// Decodes the two texels of a sample: the field accessors below, and the
// material's unorm fields.
// Mirror: math/src/gbuffer.rs gbuffer_decode
fn agaa_gbuffer_decode(surface: vec4<u32>, material: vec4<u32>) -> AgaaGSample {
    let t1 = material;
    let base = vec3<f32>(agaa_unorm_value(t1.x & 0xffu, 8u), agaa_unorm_value((t1.x >> 8u) & 0xffu, 8u), agaa_unorm_value((t1.x >> 16u) & 0xffu, 8u));
    return AgaaGSample(
        agaa_gbuffer_normal(surface), agaa_gbuffer_depth(surface),
        base, agaa_unorm_value(t1.x >> 24u, 8u),
        agaa_gbuffer_emissive(material), agaa_unorm_value(t1.y & 0xffffu, 16u),
        agaa_gbuffer_a2_widened(surface), agaa_unorm_value(t1.y >> 16u, 16u),
        agaa_gbuffer_shading_model(material), 0u,
    );
}

// A sample's view depth. Mirror: math/src/gbuffer.rs gbuffer_depth
fn agaa_gbuffer_depth(surface: vec4<u32>) -> f32 {
    return bitcast<f32>(surface.x);
}

// A sample's unit normal (its octahedral code decoded).
// Mirror: math/src/gbuffer.rs gbuffer_normal
fn agaa_gbuffer_normal(surface: vec4<u32>) -> vec3<f32> {
    return agaa_oct_decode(vec2<f32>(bitcast<f32>(surface.y), bitcast<f32>(surface.z)));
}

// A sample's widened GGX α². Mirror: math/src/gbuffer.rs gbuffer_a2_widened
fn agaa_gbuffer_a2_widened(surface: vec4<u32>) -> f32 {
    return bitcast<f32>(surface.w);
}

// A sample's shading-model id. Mirror: math/src/gbuffer.rs gbuffer_shading_model
fn agaa_gbuffer_shading_model(material: vec4<u32>) -> u32 {
    return (material.w >> 16u) & 0xffu;
}

// A sample's HDR emissive radiance. Mirror: math/src/gbuffer.rs gbuffer_emissive
fn agaa_gbuffer_emissive(material: vec4<u32>) -> vec3<f32> {
    return vec3<f32>(agaa_f16_value(material.z & 0xffffu), agaa_f16_value(material.z >> 16u), agaa_f16_value(material.w & 0xffffu));
}

// The emissive's f16 codes OR-ed: 0 exactly when every channel is +0.
// Mirror: math/src/gbuffer.rs gbuffer_emissive_bits
fn agaa_gbuffer_emissive_bits(material: vec4<u32>) -> u32 {
    return material.z | (material.w & 0xffffu);
}
