// The G-buffer fill of examples/renderer.rs: one jittered layer, every
// sample written with the library's agaa_gbuffer_encode, its α² widened
// with the library's Toksvig (from the normal map's mean normal) and
// Kaplanyan (from fine derivatives). Composed after agaa-wgsl's gbuffer,
// toksvig and kaplanyan modules.

struct Fill {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    // One sample's footprint in pixels (1/√N) and its log2, the normal
    // map's mip bias.
    footprint: f32,
    lod_bias: f32,
    pad0: f32,
    pad1: f32,
}

struct Material {
    base_color: vec3<f32>,
    metallic: f32,
    emissive: vec3<f32>,
    roughness: f32,
    specular: f32,
    model: u32,
    normal_mapped: u32,
    pad: u32,
}

struct Materials {
    items: array<Material, 4>,
}

@group(0) @binding(0) var<uniform> fill: Fill;
@group(0) @binding(1) var<uniform> materials: Materials;
@group(0) @binding(2) var normal_map: texture_2d<f32>;
@group(0) @binding(3) var normal_sampler: sampler;

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec3<f32>,
    @location(3) uv: vec2<f32>,
    @location(4) @interpolate(flat) material: u32,
}

@vertex
fn vs(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) tangent: vec3<f32>, @location(3) uv: vec2<f32>, @location(4) material: u32) -> Varyings {
    return Varyings(fill.view_proj * vec4<f32>(position, 1.0), position, normal, tangent, uv, material);
}

struct Texels {
    @location(0) surface: vec4<u32>,
    @location(1) material: vec4<u32>,
}

@fragment
fn fs(in: Varyings) -> Texels {
    let m = materials.items[in.material];
    // View space: the space of the lights and of the passes.
    let n_geo = normalize((fill.view * vec4<f32>(in.normal, 0.0)).xyz);
    let t_geo = (fill.view * vec4<f32>(in.tangent, 0.0)).xyz;
    // Derivatives first, in uniform control flow: Kaplanyan from the quad's
    // mean normal, the normal map's mean (unnormalized) normal at the
    // sample's footprint.
    let n_x = agaa_quad_mean_step(n_geo, dpdxFine(n_geo), u32(in.clip.x));
    let n_q = agaa_quad_mean_step(n_x, dpdyFine(n_x), u32(in.clip.y));
    let hpp = agaa_kaplanyan_hpp(n_geo, t_geo, n_q);
    let rect = agaa_kaplanyan_rect(dpdxFine(hpp) * fill.footprint, dpdyFine(hpp) * fill.footprint, AGAA_KAPLANYAN_MAX_FOOTPRINT);
    let nt = textureSampleBias(normal_map, normal_sampler, in.uv, fill.lod_bias).xyz;
    let r2 = m.roughness * m.roughness;
    var a2 = agaa_clamp_a2(r2 * r2);
    var normal = n_geo;
    if m.normal_mapped != 0u {
        a2 = agaa_toksvig_a2(a2, length(nt));
        let t = agaa_normalize_or(t_geo - n_geo * dot(n_geo, t_geo), agaa_orthonormal_tangent(n_geo));
        normal = agaa_normalize_or(t * nt.x + cross(n_geo, t) * nt.y + n_geo * nt.z, n_geo);
    }
    a2 = agaa_kaplanyan_a2(a2, rect, AGAA_KAPLANYAN_BOOST);
    let depth = -(fill.view * vec4<f32>(in.world, 1.0)).z;
    let s = AgaaGSample(normal, depth, m.base_color, m.metallic, m.emissive, m.specular, a2, 1.0, m.model, 0u);
    let texels = agaa_gbuffer_encode(s, in.material);
    return Texels(texels.surface, texels.material);
}
