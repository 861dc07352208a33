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
    let nt = select(filtered, finest, (fill.flags & 8u) != 0u);
    let r2 = m.roughness * m.roughness;
    var a2 = agaa_clamp_a2(r2 * r2);
    var normal = n_geo;
    if m.normal_mapped != 0u {
        if (fill.flags & 1u) != 0u {
            a2 = fill_toksvig(a2, nt);
        }
        normal = fill_tangent_normal(n_geo, in.tangent.xyz, 1.0, nt);
    }
    a2 = fill_kaplanyan(a2, rect);
    return fill_texels(in.world, n_geo, normal, m.base_color, m.metallic, m.emissive, m.specular, a2, m.shading_model, in.object);
}
