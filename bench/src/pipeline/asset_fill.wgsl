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
    let m = materials[in.object];
    let side = select(-1.0, 1.0, front);
    let n_geo = normalize(in.normal) * side;
    // Derivatives and implicit-LOD samples first, in uniform control flow.
    let rect = fill_kaplanyan_rect(n_geo, in.tangent.xyz, u32(in.clip.x), u32(in.clip.y));
    let base = textureSampleBias(base_color_map, material_sampler, in.uv, fill.lod_bias) * m.base_color;
    let mr = textureSampleBias(metallic_roughness_map, material_sampler, in.uv, fill.lod_bias);
    let emissive = textureSampleBias(emissive_map, material_sampler, in.uv, fill.lod_bias).rgb * m.emissive;
    let filtered = textureSampleBias(normal_map, material_sampler, in.uv, fill.lod_bias).xyz;
    let level0 = textureSampleLevel(normal_map, material_sampler, in.uv, 0.0).xyz;
    if (m.alpha_cutoff >= 0.0 && base.a < m.alpha_cutoff) || (!front && (m.flags & 1u) == 0u) {
        discard;
    }
    let nt = select(filtered, level0, (fill.flags & 8u) != 0u) * vec3<f32>(m.normal_scale, m.normal_scale, 1.0);
    // glTF's tangent frame: bitangent = cross(normal, tangent) · w (and
    // the frame turned with a back face's normal). UE4's default specular
    // 0.5 (F0 = 0.04 for a dielectric).
    let sign = select(-1.0, 1.0, in.tangent.w >= 0.0) * side;
    let roughness = saturate(m.roughness * mr.g);
    return fill_texels(in.world, n_geo, in.tangent.xyz, sign, nt, base.rgb, saturate(m.metallic * mr.b), roughness, emissive, 0.5, m.model, rect, in.object);
}
