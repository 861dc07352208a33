// examples/renderer.rs's G-buffer fill of a glTF material, after agaa-wgsl's
// material module: textures at their finest level, no sample-level filter
// (the crate docs' default), view space, agaa_material_sample's sample.
// The view (world → view), then each layer's jittered projection times it.
struct Fill { view: mat4x4<f32>, layers: array<mat4x4<f32>, 16> }
struct Material { base: vec4<f32>, emissive: vec3<f32>, normal_scale: f32, metallic: f32, roughness: f32, cutoff: f32, pad: f32 }
@group(0) @binding(0) var<uniform> fill: Fill;
@group(1) @binding(0) var<uniform> m: Material;
@group(1) @binding(1) var base_map: texture_2d<f32>;
@group(1) @binding(2) var mr_map: texture_2d<f32>;
@group(1) @binding(3) var normal_map: texture_2d<f32>;
@group(1) @binding(4) var emissive_map: texture_2d<f32>;
@group(1) @binding(5) var linear: sampler;
struct V { @builtin(position) clip: vec4<f32>, @location(0) at: vec3<f32>, @location(1) n: vec3<f32>, @location(2) t: vec4<f32>, @location(3) uv: vec2<f32> }
struct Texels { @location(0) surface: vec4<u32>, @location(1) material: vec4<u32> }

// Layer i is drawn as instance i.
@vertex
fn vs(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>, @location(2) t: vec4<f32>, @location(3) uv: vec2<f32>, @builtin(instance_index) layer: u32) -> V {
    let view_t = (fill.view * vec4<f32>(t.xyz, 0.0)).xyz;
    return V(fill.layers[layer] * vec4<f32>(p, 1.0), (fill.view * vec4<f32>(p, 1.0)).xyz, (fill.view * vec4<f32>(n, 0.0)).xyz, vec4<f32>(view_t, t.w), uv);
}

@fragment
fn fs(in: V, @builtin(front_facing) front: bool) -> Texels {
    let base = textureSampleLevel(base_map, linear, in.uv, 0.0) * m.base;
    let mr = textureSampleLevel(mr_map, linear, in.uv, 0.0);
    let nt = (textureSampleLevel(normal_map, linear, in.uv, 0.0).xyz * 2.0 - 1.0) * vec3<f32>(m.normal_scale, m.normal_scale, 1.0);
    let emissive = textureSampleLevel(emissive_map, linear, in.uv, 0.0).rgb * m.emissive;
    if base.a < m.cutoff {
        discard;
    }
    // A back face is lit from its side: its normal and frame turned.
    let side = select(-1.0, 1.0, front);
    let s = agaa_material_sample(base.rgb, saturate(m.metallic * mr.b), saturate(m.roughness * mr.g), 0.5, emissive, nt,
        in.n * side, in.t.xyz, in.t.w * side, -in.at.z, 1.0, 0u);
    let t = agaa_gbuffer_encode(s, 0u);
    return Texels(t.surface, t.material);
}
