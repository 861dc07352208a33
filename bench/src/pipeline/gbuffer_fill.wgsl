// The G-buffer fill: one jittered 1-sample pass per layer, writing each
// sample's two Rgba32Uint texels (agaa_gbuffer_encode). Sample-level
// pre-filtering as the seed does it: Toksvig from the normal map's mip chain
// (the hardware filter returns the unnormalized mean, whose length is |N̄| at
// the mip it picks), Kaplanyan from fine derivatives of the geometric normal.
// The shading normal is written in view space, the space of the lights and
// of the positions the passes rebuild from depth.
// Rust twin: bench/src/scene/raycast.rs (the analytic ray caster).

// One object's material (bench/src/pipeline/gbuffer.rs GpuMaterial).
struct FillMaterial {
    base_color: vec3<f32>,
    metallic: f32,
    emissive: vec3<f32>,
    specular: f32,
    roughness: f32,
    shading_model: u32,
    normal_mapped: u32,
    _pad: u32,
}

@group(0) @binding(1) var<storage, read> materials: array<FillMaterial>;
@group(0) @binding(2) var normal_map: texture_2d<f32>;
@group(0) @binding(3) var normal_sampler: sampler;

@fragment
fn fill_fs(in: FillVertex) -> FillTexels {
    let m = materials[in.object];
    let n_geo = normalize(in.normal);
    // Derivatives first, in uniform control flow.
    let rect = fill_kaplanyan_rect(n_geo, in.tangent.xyz, u32(in.clip.x), u32(in.clip.y));
    let filtered = textureSampleBias(normal_map, normal_sampler, in.uv / fill.normal_tile, fill.lod_bias).xyz;
    let finest = textureSampleLevel(normal_map, normal_sampler, in.uv / fill.normal_tile, 0.0).xyz;
    let mapped = select(filtered, finest, (fill.flags & 8u) != 0u);
    // An unmapped surface's tangent-space normal is +Z: its geometric
    // normal, and no Toksvig widening (length 1).
    let nt = select(vec3<f32>(0.0, 0.0, 1.0), mapped, m.normal_mapped != 0u);
    return fill_texels(in.world, n_geo, in.tangent.xyz, 1.0, nt, m.base_color, m.metallic, m.roughness, m.emissive, m.specular, m.shading_model, rect, in.object);
}
