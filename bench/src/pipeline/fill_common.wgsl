// What both G-buffer fills share (the procedural scene's, gbuffer_fill.wgsl,
// and a glTF asset's, asset_fill.wgsl): the per-layer uniforms, the vertex
// stage, the two texels a sample writes and the sun's filtered shadow test.
// Host side: bench/src/pipeline/gbuffer.rs (FillUniforms).

struct FillUniforms {
    // World → clip, shifted by this layer's sample offset.
    view_proj: mat4x4<f32>,
    // World → view (view depth is −z).
    view: mat4x4<f32>,
    // World → the sun's shadow-map clip space.
    light_view_proj: mat4x4<f32>,
    // Unit direction toward the sun; flags: bit 0 Toksvig, bit 1 Kaplanyan,
    // bit 2 Kaplanyan's widening on perceptual roughness R (the listing's
    // literal sqrt(R² + v)) instead of α, bit 3 the normal map at its finest
    // level (the ground truth's: no pre-filtered mips).
    sun_direction: vec3<f32>,
    flags: u32,
    // Metres per normal-map tile; world size of a shadow-map texel; its uv size.
    normal_tile: f32,
    shadow_texel_world: f32,
    shadow_texel_uv: f32,
    shadow_depth_bias: f32,
    // One sample's footprint in pixels (1/√N) and its log2, the normal map's
    // LOD bias: each layer's derivatives measure a pixel, a sample covers 1/N.
    footprint: f32,
    lod_bias: f32,
    // The share of Toksvig's widening applied (1: Toksvig's), Kaplanyan's
    // boost and largest footprint (the seed's AgaKaplanyanRoughnessBoost and
    // AgaKaplanyanRoughnessMaxFootprint).
    toksvig_scale: f32,
    kaplanyan_boost: f32,
    kaplanyan_max_footprint: f32,
    pad0: f32,
    pad1: f32,
    pad2: f32,
}

@group(0) @binding(0) var<uniform> fill: FillUniforms;
@group(0) @binding(4) var shadow_map: texture_depth_2d;
@group(0) @binding(5) var shadow_sampler: sampler_comparison;

struct FillVertex {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    @location(3) uv: vec2<f32>,
    @location(4) @interpolate(flat) object: u32,
}

@vertex
fn fill_vs(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) tangent: vec4<f32>, @location(3) uv: vec2<f32>, @location(4) object: u32) -> FillVertex {
    var out: FillVertex;
    out.clip = fill.view_proj * vec4<f32>(position, 1.0);
    out.world = position;
    out.normal = normal;
    out.tangent = tangent;
    out.uv = uv;
    out.object = object;
    return out;
}

struct FillTexels {
    @location(0) t0: vec4<u32>,
    @location(1) t1: vec4<u32>,
}

// The sun's visibility: 3×3 bilinear PCF taps of the shadow map, the
// receiver pushed off along its geometric normal by 1.5 shadow texels
// (normal-offset shadows) plus a small constant depth bias.
fn fill_shadow(world: vec3<f32>, n_geo: vec3<f32>) -> f32 {
    let side = select(-1.0, 1.0, dot(n_geo, fill.sun_direction) >= 0.0);
    let p = world + n_geo * (side * 1.5 * fill.shadow_texel_world);
    let ls = fill.light_view_proj * vec4<f32>(p, 1.0);
    let uv = ls.xy * vec2<f32>(0.5, -0.5) + vec2<f32>(0.5);
    var lit = 0.0;
    for (var j = -1; j <= 1; j++) {
        for (var i = -1; i <= 1; i++) {
            let o = vec2<f32>(f32(i), f32(j)) * fill.shadow_texel_uv;
            lit += textureSampleCompareLevel(shadow_map, shadow_sampler, uv + o, ls.z - fill.shadow_depth_bias);
        }
    }
    return lit / 9.0;
}

