// Aggregation and lighting in one tiled pass (the seed's tiled deferred
// shader): per 8×8 tile, the point lights are culled against the tile's
// view-space box (its pixels' frustum between the tile's depth bounds);
// per pixel the aggregates' attributes are averaged once (AGAA) and reused
// for every light of the tile; each aggregate, or in SSAA each sample, is
// lit by the sun and the tile's lights and stored as R11G11B10F.
// Rust twin: math/src/stages/formulas.rs aggregate_samples, sample_point, shade.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<uniform> lights: Lights;
@group(0) @binding(2) var g0: texture_2d_array<u32>;
@group(0) @binding(3) var g1: texture_2d_array<u32>;
@group(0) @binding(4) var<storage, read> meta_words: array<u32>;
@group(0) @binding(5) var<storage, read_write> lit: array<u32>;

var<workgroup> tile_near: atomic<u32>;
var<workgroup> tile_far: atomic<u32>;
var<workgroup> tile_lights: array<atomic<u32>, 8>;

const TILE: u32 = 8u;

// Radiance toward the camera of a point lit by unit illuminance from l.
// Rust twin: math/src/stages/formulas.rs shade_model
fn light_model(p: LightPoint, v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    if p.model == MODEL_STANDARD {
        return agaa_standard_shading(p.diffuse_color, p.specular_color, p.lobe.a2_iso, p.lobe.normal, v, l);
    }
    if p.model == MODEL_WRAPPED {
        return agaa_wrap_shading(p.diffuse_color, WRAP, p.lobe.normal, l);
    }
    return vec3<f32>(0.0);
}

// What is shaded: an aggregate or a sample. Rust twin: stages ShadePoint
struct LightPoint {
    lobe: AgaaGgxLobe,
    diffuse_color: vec3<f32>,
    specular_color: vec3<f32>,
    position: vec3<f32>,
    shadow: f32,
    model: u32,
}

// The sun, then the tile's lights in index order. Rust twin: stages shade
fn light_shade(p: LightPoint) -> vec3<f32> {
    let v = agaa_normalize_or(-p.position, vec3<f32>(0.0, 0.0, 1.0));
    var c = light_model(p, v, frame.sun_direction) * (frame.sun_illuminance * p.shadow);
    for (var word = 0u; word < 8u; word++) {
        var bits = atomicLoad(&tile_lights[word]);
        while bits != 0u {
            let k = word * 32u + firstTrailingBit(bits);
            bits &= bits - 1u;
            let light = lights.items[k];
            let d = light.position - p.position;
            let l = agaa_normalize_or(d, vec3<f32>(0.0, 0.0, 1.0));
            c += light_model(p, v, l) * (light.intensity * agaa_light_falloff(dot(d, d), light.inv_radius));
        }
    }
    return c;
}

// Whether a light's sphere meets the tile's view-space box.
fn light_touches(light: PassLight, lo: vec3<f32>, hi: vec3<f32>) -> bool {
    let q = clamp(light.position, lo, hi) - light.position;
    return dot(q, q) <= light.radius * light.radius;
}

@compute @workgroup_size(8, 8)
fn light_main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(local_invocation_index) lid: u32, @builtin(workgroup_id) wg: vec3<u32>) {
    if lid == 0u {
        atomicStore(&tile_near, 0x7f7fffffu);
        atomicStore(&tile_far, 0u);
    }
    if lid < 8u {
        atomicStore(&tile_lights[lid], 0u);
    }
    workgroupBarrier();
    let inside = gid.x < frame.size.x && gid.y < frame.size.y;
    let n = frame.samples;
    var samples: array<AgaaGSample, 16>;
    if inside {
        for (var i = 0u; i < n; i++) {
            samples[i] = frame_sample(g0, g1, gid.xy, i);
            if samples[i].shading_model != MODEL_UNLIT {
                // Positive floats order like their bits.
                atomicMin(&tile_near, bitcast<u32>(samples[i].depth));
                atomicMax(&tile_far, bitcast<u32>(samples[i].depth));
            }
        }
    }
    workgroupBarrier();
    let near = bitcast<f32>(atomicLoad(&tile_near));
    let far = bitcast<f32>(atomicLoad(&tile_far));
    if near <= far {
        // The tile's box: its pixel rectangle's corner rays at both depths.
        let a = frame_ndc(frame, wg.xy * TILE, vec2<f32>(-0.5));
        let b = frame_ndc(frame, wg.xy * TILE + vec2<u32>(TILE - 1u), vec2<f32>(0.5));
        let lo_ndc = min(a, b);
        let hi_ndc = max(a, b);
        let lo = vec3<f32>(min(lo_ndc * frame.tan_half_fov * near, lo_ndc * frame.tan_half_fov * far), -far);
        let hi = vec3<f32>(max(hi_ndc * frame.tan_half_fov * near, hi_ndc * frame.tan_half_fov * far), -near);
        for (var k = lid; k < frame.light_count; k += TILE * TILE) {
            if light_touches(lights.items[k], lo, hi) {
                atomicOr(&tile_lights[k >> 5u], 1u << (k & 31u));
            }
        }
    }
    workgroupBarrier();
    if !inside {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    if (frame.flags & 8u) != 0u {
        // SSAA: every sample at its own sub-pixel position.
        for (var i = 0u; i < n; i++) {
            let s = samples[i];
            let ndc = frame_ndc(frame, gid.xy, frame.offsets[i].xy);
            let p = LightPoint(AgaaGgxLobe(s.normal, agaa_clamp_a2(s.a2_widened)), agaa_diffuse_color(s.base_color, s.metallic),
                agaa_specular_color(s.base_color, s.metallic, s.specular), agaa_view_position(ndc, s.depth, frame.tan_half_fov), s.shadow, s.shading_model);
            lit[pixel * n + i] = agaa_pack_r11g11b10(light_shade(p));
        }
        return;
    }
    let meta_word = select(meta_words[pixel >> 1u] >> (16u * (pixel & 1u)), meta_words[pixel], n > 8u);
    let packed = select(meta_word & 0xffffu, meta_word, n > 8u);
    let ndc = frame_ndc(frame, gid.xy, vec2<f32>(0.0));
    let fixed = (frame.flags & 4u) != 0u;
    for (var which = 0u; which < 2u; which++) {
        var count = 0u;
        for (var i = 0u; i < n; i++) {
            count += select(0u, 1u, agaa_meta_aggregate(packed, i) == which);
        }
        if count == 0u && !fixed {
            continue;
        }
        // Aggregation: the same sums in the same order as the twin.
        let w = 1.0 / f32(max(count, 1u));
        var normal = vec3<f32>(0.0);
        var a2 = 0.0;
        var diffuse = vec3<f32>(0.0);
        var f0 = vec3<f32>(0.0);
        var depth = 0.0;
        var shadow = 0.0;
        var sg = AgaaSggx(vec3<f32>(0.0), vec3<f32>(0.0));
        for (var i = 0u; i < n; i++) {
            if agaa_meta_aggregate(packed, i) != which {
                continue;
            }
            let m = samples[i];
            normal += m.normal;
            a2 += m.a2_widened;
            diffuse += agaa_diffuse_color(m.base_color, m.metallic);
            f0 += agaa_specular_color(m.base_color, m.metallic, m.specular);
            depth += m.depth;
            shadow += m.shadow;
            sg = agaa_sggx_add(sg, agaa_sggx_from_normal(m.normal, m.a2_widened), w);
        }
        normal *= w;
        a2 *= w;
        let ndf = frame.flags & 3u;
        var lobe = agaa_aggregate_lobe_mean(normal, a2);
        if ndf == 1u {
            lobe = agaa_aggregate_lobe_toksvig(normal, a2);
        } else if ndf == 2u {
            lobe = agaa_aggregate_lobe_sggx(sg, normal, a2);
        }
        let p = LightPoint(lobe, diffuse * w, f0 * w, agaa_view_position(ndc, depth * w, frame.tan_half_fov), shadow * w,
            agaa_meta_model(packed, n, which));
        lit[pixel * 2u + which] = agaa_pack_r11g11b10(light_shade(p));
    }
}
