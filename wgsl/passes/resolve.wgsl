// Merge and resolve. merge_main: per sample, its aggregate's lit color (or,
// in SSAA, its own) plus its own emissive, stored per sample as R11G11B10F
// for post-processing at sample rate (the seed's layout). resolve_main: the
// mean of the tone-mapped per-sample colors (Karis), last. merge_resolve_main:
// both in one pass when no sample-rate post-processing follows.
// Rust twin: math/src/stages/formulas.rs resolve_colors; the merge is
// unpack_r11g11b10 of the lit color + the sample's emissive.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var g1: texture_2d_array<u32>;
@group(0) @binding(2) var<storage, read> meta_words: array<u32>;
@group(0) @binding(3) var<storage, read> lit: array<u32>;
@group(0) @binding(4) var<storage, read_write> merged: array<u32>;
@group(0) @binding(5) var<storage, read_write> resolved: array<vec4<f32>>;

// The lit color of sample i of pixel `pixel`, plus its emissive.
fn resolve_sample_color(xy: vec2<u32>, pixel: u32, i: u32) -> vec3<f32> {
    let n = frame.samples;
    let t1 = textureLoad(g1, xy, i, 0);
    let emissive = vec3<f32>(agaa_f16_value(t1.z & 0xffffu), agaa_f16_value(t1.z >> 16u), agaa_f16_value(t1.w & 0xffffu));
    var slot = pixel * n + i;
    if (frame.flags & 8u) == 0u {
        let meta_word = select(meta_words[pixel >> 1u] >> (16u * (pixel & 1u)), meta_words[pixel], n > 8u);
        slot = pixel * 2u + agaa_meta_aggregate(meta_word, i);
    }
    return agaa_unpack_r11g11b10(lit[slot]) + emissive;
}

fn resolve_store(pixel: u32, sum: vec3<f32>) {
    var out = sum * frame.resolve_scale;
    if (frame.flags & 16u) != 0u {
        out += resolved[pixel].xyz;
    }
    resolved[pixel] = vec4<f32>(out, 1.0);
}

@compute @workgroup_size(8, 8)
fn merge_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    for (var i = 0u; i < frame.samples; i++) {
        merged[pixel * frame.samples + i] = agaa_pack_r11g11b10(resolve_sample_color(gid.xy, pixel, i));
    }
}

@compute @workgroup_size(8, 8)
fn resolve_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    var sum = vec3<f32>(0.0);
    for (var i = 0u; i < frame.samples; i++) {
        sum += agaa_tonemap_karis(agaa_unpack_r11g11b10(merged[pixel * frame.samples + i]));
    }
    resolve_store(pixel, sum);
}

@compute @workgroup_size(8, 8)
fn merge_resolve_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    var sum = vec3<f32>(0.0);
    for (var i = 0u; i < frame.samples; i++) {
        sum += agaa_tonemap_karis(resolve_sample_color(gid.xy, pixel, i));
    }
    resolve_store(pixel, sum);
}
