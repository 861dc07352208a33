// The G-buffer fill of a glTF asset (bench/src/scene/gltf/): the same
// jittered 1-sample passes and the same sample-level pre-filters as the
// procedural scene's (gbuffer_fill.wgsl), on a metallic-roughness material
// of textures and factors. One draw per material; its textures are group 1.
// Host side: bench/src/pipeline/asset_fill.rs.

// One material's factors (asset_fill.rs AssetGpuMaterial, 64 bytes).
struct AssetMaterial {
    // Linear base color and alpha factor.
    base_color: vec4<f32>,
    // Linear emissive factor; the normal map's scale (glTF normalTexture.scale).
    emissive: vec3<f32>,
    normal_scale: f32,
    metallic: f32,
    roughness: f32,
    // alphaMode MASK's cutoff, or a negative value for an opaque material.
    alpha_cutoff: f32,
    // Bit 0: double sided (a back face is lit with its normal flipped;
    // otherwise it is not drawn).
    flags: u32,
    // Its shading model (the bench's model ids).
    model: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(1) var<storage, read> materials: array<AssetMaterial>;
// sRGB-encoded textures are Rgba8UnormSrgb (the sampler returns linear);
// the normal map is the unnormalized mean of the unit texel normals per mip
// (agaa_math::toksvig::NormalMips, Rgba16Float), so its length at the mip
// the sampler picks is Toksvig's |N̄|.
@group(1) @binding(0) var base_color_map: texture_2d<f32>;
@group(1) @binding(1) var metallic_roughness_map: texture_2d<f32>;
@group(1) @binding(2) var normal_map: texture_2d<f32>;
@group(1) @binding(3) var emissive_map: texture_2d<f32>;
@group(1) @binding(4) var material_sampler: sampler;

@fragment
fn asset_fs(in: FillVertex, @builtin(front_facing) front: bool) -> FillTexels {
    let px = u32(in.clip.x);
    let py = u32(in.clip.y);
    let m = materials[in.object];
    let side = select(-1.0, 1.0, front);
    let n_geo = normalize(in.normal) * side;
    // Derivatives and implicit-LOD samples first, in uniform control flow.
    let n_x = agaa_quad_mean_step(n_geo, dpdxFine(n_geo), px);
    let n_q = agaa_quad_mean_step(n_x, dpdyFine(n_x), py);
    let hpp = agaa_kaplanyan_hpp(n_geo, in.tangent.xyz, n_q);
    let rect = agaa_kaplanyan_rect(dpdxFine(hpp) * fill.footprint, dpdyFine(hpp) * fill.footprint, fill.kaplanyan_max_footprint);
    let finest = (fill.flags & 8u) != 0u;
    let base = textureSampleBias(base_color_map, material_sampler, in.uv, fill.lod_bias) * m.base_color;
    let mr = textureSampleBias(metallic_roughness_map, material_sampler, in.uv, fill.lod_bias);
    let emissive = textureSampleBias(emissive_map, material_sampler, in.uv, fill.lod_bias).rgb * m.emissive;
    let filtered = textureSampleBias(normal_map, material_sampler, in.uv, fill.lod_bias).xyz;
    let level0 = textureSampleLevel(normal_map, material_sampler, in.uv, 0.0).xyz;
    if (m.alpha_cutoff >= 0.0 && base.a < m.alpha_cutoff) || (!front && (m.flags & 1u) == 0u) {
        discard;
    }
    let nt = select(filtered, level0, finest) * vec3<f32>(m.normal_scale, m.normal_scale, 1.0);
    let roughness = saturate(m.roughness * mr.g);
    let r2 = roughness * roughness;
    var a2 = agaa_clamp_a2(r2 * r2);
    if (fill.flags & 1u) != 0u {
        let widened = agaa_toksvig_a2(a2, length(nt));
        a2 = select(a2 + fill.toksvig_scale * (widened - a2), widened, fill.toksvig_scale == 1.0);
    }
    // glTF's tangent frame: bitangent = cross(normal, tangent) · w.
    let t = agaa_normalize_or(in.tangent.xyz - n_geo * dot(n_geo, in.tangent.xyz), agaa_orthonormal_tangent(n_geo));
    let b = cross(n_geo, t) * select(-1.0, 1.0, in.tangent.w >= 0.0) * side;
    let normal = agaa_normalize_or(t * nt.x + b * nt.y + n_geo * nt.z, n_geo);
    if (fill.flags & 6u) == 2u {
        a2 = agaa_kaplanyan_a2(a2, rect, fill.kaplanyan_boost);
    } else if (fill.flags & 6u) == 6u {
        let cov = rect * rect * (2.0 * max(fill.kaplanyan_boost, 0.0));
        let r = sqrt(a2) + max(cov.x, cov.y);
        a2 = agaa_clamp_a2(r * r);
    }
    let depth = -(fill.view * vec4<f32>(in.world, 1.0)).z;
    let view_normal = agaa_normalize_or((fill.view * vec4<f32>(normal, 0.0)).xyz, normal);
    // UE4's default specular 0.5 (F0 = 0.04 for a dielectric).
    let s = AgaaGSample(view_normal, depth, base.rgb, saturate(m.metallic * mr.b), emissive, 0.5, a2, fill_shadow(in.world, n_geo), m.model, 0u);
    let texels = agaa_gbuffer_encode(s, in.object);
    return FillTexels(texels.surface, texels.material);
}
