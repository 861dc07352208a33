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
    let px = u32(in.clip.x);
    let py = u32(in.clip.y);
    let m = materials[in.object];
    let n_geo = normalize(in.normal);
    // Derivatives first, in uniform control flow.
    let n_x = agaa_quad_mean_step(n_geo, dpdxFine(n_geo), px);
    let n_q = agaa_quad_mean_step(n_x, dpdyFine(n_x), py);
    let hpp = agaa_kaplanyan_hpp(n_geo, in.tangent.xyz, n_q);
    let rect = agaa_kaplanyan_rect(dpdxFine(hpp) * fill.footprint, dpdyFine(hpp) * fill.footprint, fill.kaplanyan_max_footprint);
    let filtered = textureSampleBias(normal_map, normal_sampler, in.uv / fill.normal_tile, fill.lod_bias).xyz;
    let finest = textureSampleLevel(normal_map, normal_sampler, in.uv / fill.normal_tile, 0.0).xyz;
    let nt = select(filtered, finest, (fill.flags & 8u) != 0u);
    let r2 = m.roughness * m.roughness;
    var a2 = agaa_clamp_a2(r2 * r2);
    var normal = n_geo;
    if m.normal_mapped != 0u {
        if (fill.flags & 1u) != 0u {
            let widened = agaa_toksvig_a2(a2, length(nt));
            a2 = select(a2 + fill.toksvig_scale * (widened - a2), widened, fill.toksvig_scale == 1.0);
        }
        let t = agaa_normalize_or(in.tangent.xyz - n_geo * dot(n_geo, in.tangent.xyz), agaa_orthonormal_tangent(n_geo));
        let b = cross(n_geo, t);
        normal = agaa_normalize_or(t * nt.x + b * nt.y + n_geo * nt.z, n_geo);
    }
    if (fill.flags & 6u) == 2u {
        a2 = agaa_kaplanyan_a2(a2, rect, fill.kaplanyan_boost);
    } else if (fill.flags & 6u) == 6u {
        // The listing read literally, on R: α' = R'² = R² + v, so
        // α'² = (√α² + v)², v = max(2 b r.x², 2 b r.y²) as kaplanyan_a2's.
        let cov = rect * rect * (2.0 * max(fill.kaplanyan_boost, 0.0));
        let r = sqrt(a2) + max(cov.x, cov.y);
        a2 = agaa_clamp_a2(r * r);
    }
    let depth = -(fill.view * vec4<f32>(in.world, 1.0)).z;
    let view_normal = agaa_normalize_or((fill.view * vec4<f32>(normal, 0.0)).xyz, normal);
    let s = AgaaGSample(view_normal, depth, m.base_color, m.metallic, m.emissive, m.specular, a2, fill_shadow(in.world, n_geo), m.shading_model, 0u);
    let texels = agaa_gbuffer_encode(s, in.object);
    return FillTexels(texels.surface, texels.material);
}
