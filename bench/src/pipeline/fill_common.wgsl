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

// The curvature filter's footprint (Kaplanyan): the rectangle the
// geometric normal's half vector sweeps over one sample's footprint, from
// fine quad derivatives. Call in uniform control flow.
fn fill_kaplanyan_rect(n_geo: vec3<f32>, tangent: vec3<f32>, px: u32, py: u32) -> vec2<f32> {
    let n_x = agaa_quad_mean_step(n_geo, dpdxFine(n_geo), px);
    let n_q = agaa_quad_mean_step(n_x, dpdyFine(n_x), py);
    let hpp = agaa_kaplanyan_hpp(n_geo, tangent, n_q);
    return agaa_kaplanyan_rect(dpdxFine(hpp) * fill.footprint, dpdyFine(hpp) * fill.footprint, fill.kaplanyan_max_footprint);
}

// Toksvig's widening of a2 by the filtered normal nt's length, applied at
// fill.toksvig_scale of its full amount.
fn fill_toksvig(a2: f32, nt: vec3<f32>) -> f32 {
    let widened = agaa_toksvig_a2(a2, length(nt));
    return select(a2 + fill.toksvig_scale * (widened - a2), widened, fill.toksvig_scale == 1.0);
}

// Kaplanyan's widening of a2 over the footprint rect, on α (flags bit 1)
// or, with bit 2, the listing read literally on R: α' = R'² = R² + v, so
// α'² = (√α² + v)², v = max(2 b r.x², 2 b r.y²) as kaplanyan_a2's.
fn fill_kaplanyan(a2: f32, rect: vec2<f32>) -> f32 {
    if (fill.flags & 6u) == 2u {
        return agaa_kaplanyan_a2(a2, rect, fill.kaplanyan_boost);
    }
    if (fill.flags & 6u) == 6u {
        let cov = rect * rect * (2.0 * max(fill.kaplanyan_boost, 0.0));
        let r = sqrt(a2) + max(cov.x, cov.y);
        return agaa_clamp_a2(r * r);
    }
    return a2;
}

// The sample at world position `world` as its two texels: the library's
// material sample (agaa_material_sample) of the material's values, its
// tangent-space normal nt in the frame of the geometric normal n_geo and
// tangent (world space, turned into view space here) with bitangent sign
// `sign`, its α² then widened by the filters the flags select (Toksvig from
// nt's length, Kaplanyan over rect); the sun's shadow.
fn fill_texels(world: vec3<f32>, n_geo: vec3<f32>, tangent: vec3<f32>, sign: f32, nt: vec3<f32>, base_color: vec3<f32>, metallic: f32, roughness: f32, emissive: vec3<f32>, specular: f32, model: u32, rect: vec2<f32>, object: u32) -> FillTexels {
    let depth = -(fill.view * vec4<f32>(world, 1.0)).z;
    let view_n = (fill.view * vec4<f32>(n_geo, 0.0)).xyz;
    let view_t = (fill.view * vec4<f32>(tangent, 0.0)).xyz;
    var s = agaa_material_sample(base_color, metallic, roughness, specular, emissive, nt, view_n, view_t, sign, depth, fill_shadow(world, n_geo), model);
    if (fill.flags & 1u) != 0u {
        s.a2_widened = fill_toksvig(s.a2_widened, nt);
    }
    s.a2_widened = fill_kaplanyan(s.a2_widened, rect);
    let texels = agaa_gbuffer_encode(s, object);
    return FillTexels(texels.surface, texels.material);
}
