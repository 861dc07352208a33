// Merge and resolve. merge_main (AGAA, the seed's separate pass): per
// sample, its aggregate's lit color plus its own emissive, stored per sample
// as R11G11B10F for post-processing at sample rate (by default the lighting
// pass merges itself). resolve_main: the mean of the tone-mapped per-sample
// colors (Karis), last.
// Rust twin: math/src/stages/formulas.rs resolve_colors; the merge is
// unpack_r11g11b10 of the lit color + the sample's emissive.

// Samples per pixel (a pipeline constant, as in the lighting pass).
override SAMPLES: u32 = 4u;
// The samples tone-mapped (Karis, the seed's) or linear (the host tone-maps the mean).
override TONEMAP: bool = true;

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var g1: texture_2d_array<u32>;
@group(0) @binding(2) var<storage, read> meta_words: array<u32>;
@group(0) @binding(3) var<storage, read> lit: array<u32>;
// The per-sample colors, u32 words four to a vec4 (word k is
// merged[k / 4][k % 4], as the lighting pass stores them), read and
// written four samples at a time where SAMPLES ≥ 4.
@group(0) @binding(4) var<storage, read_write> merged: array<vec4<u32>>;
@group(0) @binding(5) var<storage, read_write> resolved: array<vec4<f32>>;

// Sample i's color of pixel `xy`: its aggregate's lit color plus
// its own emissive (the two aggregates' colors unpacked once).
fn resolve_merge(xy: vec2<u32>, i: u32, colors: array<vec3<f32>, 2>, packed: u32) -> vec3<f32> {
    let emissive = agaa_gbuffer_emissive(textureLoad(g1, xy, i, 0));
    return select(colors[0], colors[1], agaa_meta_aggregate(packed, i) == 1u) + emissive;
}

// The pixel's metadata and its aggregates' lit colors.
fn resolve_aggregates(xy: vec2<u32>, pixel: u32, colors: ptr<function, array<vec3<f32>, 2>>) -> u32 {
    (*colors)[0] = agaa_unpack_r11g11b10(lit[pixel * 2u]);
    (*colors)[1] = agaa_unpack_r11g11b10(lit[pixel * 2u + 1u]);
    let at = frame_meta_word(frame, SAMPLES, xy);
    if SAMPLES > 8u {
        return meta_words[at.x];
    }
    return (meta_words[at.x] >> at.y) & 0xffffu;
}

fn resolve_store(pixel: u32, sum: vec3<f32>) {
    var out = sum * frame.resolve_scale;
    if (frame.flags & FRAME_ACCUMULATE) != 0u {
        out += resolved[pixel].xyz;
    }
    resolved[pixel] = vec4<f32>(out, 1.0);
}

@compute @workgroup_size(TILE, TILE)
fn merge_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    var colors: array<vec3<f32>, 2>;
    let packed = resolve_aggregates(gid.xy, pixel, &colors);
    var codes: array<u32, 16>;
    for (var i = 0u; i < SAMPLES; i++) {
        codes[i] = agaa_pack_r11g11b10(resolve_merge(gid.xy, i, colors, packed));
    }
    if SAMPLES >= 4u {
        for (var g = 0u; g < SAMPLES / 4u; g++) {
            merged[pixel * (SAMPLES / 4u) + g] = vec4<u32>(codes[4u * g], codes[4u * g + 1u], codes[4u * g + 2u], codes[4u * g + 3u]);
        }
    } else {
        for (var i = 0u; i < SAMPLES; i++) {
            let k = pixel * SAMPLES + i;
            merged[k >> 2u][k & 3u] = codes[i];
        }
    }
}

@compute @workgroup_size(TILE, TILE)
fn resolve_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let pixel = gid.y * frame.size.x + gid.x;
    var sum = vec3<f32>(0.0);
    if SAMPLES >= 4u {
        for (var g = 0u; g < SAMPLES / 4u; g++) {
            let q = merged[pixel * (SAMPLES / 4u) + g];
            for (var j = 0u; j < 4u; j++) {
                sum += frame_resolve_map(agaa_unpack_r11g11b10(q[j]), TONEMAP);
            }
        }
    } else {
        for (var i = 0u; i < SAMPLES; i++) {
            let k = pixel * SAMPLES + i;
            sum += frame_resolve_map(agaa_unpack_r11g11b10(merged[k >> 2u][k & 3u]), TONEMAP);
        }
    }
    resolve_store(pixel, sum);
}
