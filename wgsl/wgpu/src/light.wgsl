// Clustering, aggregation and lighting in one tiled pass: the seed's tiled
// deferred shader, with AGAA's clustering and aggregation at the start of
// its shading phase. Per TILE × TILE tile the point lights are culled against the
// tile's view-space box (its pixels' frustum between the tile's depth
// bounds). AGAA: each pixel's samples are loaded, clustered into at
// most two aggregates (the metadata is written), each aggregate's
// attributes are averaged once, before the tile's barriers, and the
// aggregates are lit by the sun and the tile's lights; then merged: each
// sample's color is its aggregate's plus its own emissive. SSAA: every
// sample is lit at its own sub-pixel position and its emissive added. With
// RATE, AGAA lights the pixels whose predicted aggregation error (summed
// while their aggregates are lit, light_shade_rated) is above
// RATE_THRESHOLD as SSAA does, from a per-tile list that the whole
// workgroup shares after a third barrier (light_rate_samples). Both
// write the per-sample colors, or resolve them here (OUTPUT); AGAA can
// also write its two lit colors for the seed's separate merge pass.
// Rust twins: math/src/cluster.rs assign_clusters_with_margin (the stage
// in light_cluster.wgsl), math/src/stages/formulas.rs aggregate_samples
// (light_aggregate.wgsl), sample_point, shade, resolve_colors (here).

// Set per pipeline (one pipeline per sample count and method): every loop
// over the samples has a constant trip count, so the driver unrolls it (the
// long ones run in chunks of LIGHT_CHUNK samples so that it does) and the
// per-sample arrays below are registers, not memory indexed at run time;
// the other methods' branches fold away. The Mesa targets run both
// sides of every branch (gallivm masks them, eight invocations a vector)
// and a loop until its last lane is done, so rare work (emissive samples,
// a third shading model) is a loop over a bit mask, not a branch per sample.
// Samples per pixel, the G-buffer's layers (1, 2, 4, 8, 16).
override SAMPLES: u32 = 4u;
// AGAA (at most two aggregates lit per pixel) or SSAA (every sample lit).
override AGAA: bool = true;
// An aggregate's NDF: NDF_NONE (mean normal and α²), NDF_TOKSVIG,
// NDF_SGGX (read back as an isotropic lobe), NDF_SGGX_ANISO (shaded with
// its anisotropy).
override NDF: u32 = NDF_SGGX;
// Always two aggregates, lit even when one is empty (the I3D paper's), not adaptive.
override FIXED: bool = false;
// The split criterion: the lobe one (depths 1% apart, or normals more than
// frame.split_threshold lobe widths apart) or the distance one
// (cluster_distance of the seeds above frame.split_threshold).
override LOBE_SPLIT: bool = false;
// Shade (the default), or write (next to) black: the pass's cost without
// its lighting, i.e. of loading, clustering and aggregating the samples,
// which the report measures to say how much of a mode's time lighting is.
override SHADE: bool = true;
// Cluster (the default), or keep every pixel one aggregate: with SHADE
// off, the difference is what the clustering costs.
override CLUSTER: bool = true;
// What the pass writes: OUTPUT_SAMPLES the per-sample colors (each
// sample's lit color plus its own emissive: the sample-rate color buffer),
// OUTPUT_AGGREGATES AGAA's two lit colors per pixel (the seed's layout,
// merged by the merge pass), OUTPUT_RESOLVED the resolved pixel (the mean
// of the tone-mapped per-sample colors).
override OUTPUT: u32 = OUTPUT_SAMPLES;
// The resolve's samples tone-mapped (Karis, the seed's) or linear (the host
// tone-maps the mean).
override TONEMAP: bool = true;
// AGAA: light the pixels whose predicted aggregation error is above
// RATE_THRESHOLD sample by sample (OUTPUT_SAMPLES, or OUTPUT_RESOLVED with
// TONEMAP), the rest as their aggregates.
override RATE: bool = false;
override RATE_THRESHOLD: f32 = 0.0;
// The unlit color's scale: 2⁻¹⁰⁰, so every attribute of a point reaches
// the output (the compiler cannot drop the work that built it, as it could
// for a constant black) and the color rounds to black.
const LIGHT_UNLIT_SCALE: f32 = 7.888609052210118e-31;
// The largest finite f32: a predicted aggregation error's ceiling (the
// twin's F::MAX), where an illuminance times a peak overflows.
const LIGHT_F32_MAX: f32 = 3.40282347e38;

@group(0) @binding(0) var<uniform> frame: Frame;
// Binding 1, the lights (a uniform or a read-only storage buffer), is
// declared before this file with the constants (wgsl/wgpu/src/shared.rs).
@group(0) @binding(2) var g0: texture_2d_array<u32>;
@group(0) @binding(3) var g1: texture_2d_array<u32>;
@group(0) @binding(4) var<storage, read_write> meta_words: array<u32>;
// Per-sample colors (OUTPUT 0) or AGAA's per-aggregate colors (OUTPUT 1):
// u32 words, four to a vec4 (word k is lit[k / 4][k % 4]), so that a
// pixel's samples are stored four at a time (light_store_codes).
@group(0) @binding(5) var<storage, read_write> lit: array<vec4<u32>>;
@group(0) @binding(6) var<storage, read_write> resolved: array<vec4<f32>>;

// The tile's depth bounds over its lit samples. Workgroup memory starts at
// zero, so the nearest is kept as the complement of its bits (positive
// floats order like their bits): atomicMax of ~bits finds the nearest, and
// zero means no sample.
var<workgroup> tile_near_inv: atomic<u32>;
var<workgroup> tile_far: atomic<u32>;
// One bit per point light that touches the tile.
var<workgroup> tile_lights: array<atomic<u32>, FRAME_MAX_LIGHTS / 32u>;
// The tile's rate bits, a bit per pixel lit sample by sample (lid's bit
// lid % 32 of word lid / 32), written after the frame's metadata.
var<workgroup> tile_rate_bits: array<atomic<u32>, TILE * TILE / 32u>;
// Each pixel's 16-bit metadata (N ≤ 8), paired into words after a barrier.
var<workgroup> tile_meta: array<u32, TILE * TILE>;
// RATE: the tile's pixels lit sample by sample, as local invocation
// indices, and their count.
var<workgroup> tile_rate_pixels: array<u32, TILE * TILE>;
var<workgroup> tile_rate_count: atomic<u32>;
// RATE with OUTPUT_RESOLVED: each listed pixel's tone-mapped samples (each
// below 1) summed in LIGHT_RATE_FIXED units, three words per list entry.
// Integer sums are exact, so the order the workgroup adds them in does not
// change them; a sample rounds by at most half a unit, 2⁻²⁵, and 16 of
// them stay below 2²⁸.
var<workgroup> tile_rate_sums: array<atomic<u32>, TILE * TILE * 3u>;
const LIGHT_RATE_FIXED: f32 = 16777216.0; // 2²⁴

// What is shaded: an aggregate or a sample. Rust twin: stages ShadePoint
struct LightPoint {
    lobe: AgaaGgxLobe,
    // The aggregate's SGGX matrix, widened, and its principal frame (NDF 3;
    // zero otherwise).
    sg: AgaaSggx,
    frame: LightSggxFrame,
    diffuse_color: vec3<f32>,
    specular_color: vec3<f32>,
    position: vec3<f32>,
    shadow: f32,
    model: u32,
    // The α² of the unwidened and the fully widened lobe
    // (light_specular_spread); a sample's own α² twice.
    spread_a2: vec2<f32>,
}

// The principal frame of an SGGX matrix and the matrix written in it:
// what agaa_sggx_d builds on every call, built once per aggregate here.
struct LightSggxFrame {
    t: vec3<f32>,
    b: vec3<f32>,
    n: vec3<f32>,
    local: AgaaSggx,
}

fn light_sggx_frame(s: AgaaSggx) -> LightSggxFrame {
    let n = agaa_sggx_principal(s, vec3<f32>(0.0, 0.0, 1.0));
    let t = agaa_orthonormal_tangent(n);
    let b = cross(n, t);
    return LightSggxFrame(t, b, n, agaa_sggx_in_frame(s, t, b, n));
}

// agaa_sggx_specular with agaa_sggx_d's frame built once per aggregate
// (light_sggx_frame): the same operations on the same values, so the same
// result, at an eighth of the cost per light. Rust twin: sggx_specular
fn light_sggx_specular(s: AgaaSggx, f: LightSggxFrame, n: vec3<f32>, v: vec3<f32>, l: vec3<f32>, specular_color: vec3<f32>) -> vec3<f32> {
    let h = agaa_half_vector(v, l);
    let n_dot_v = saturate(dot(n, v));
    let n_dot_l = saturate(dot(n, l));
    let v_dot_h = saturate(dot(v, h));
    let vis_denom = (n_dot_v + agaa_sggx_sigma(s, v)) * (n_dot_l + agaa_sggx_sigma(s, l));
    let vis = 1.0 / max(vis_denom, AGAA_MIN_A2);
    let d = agaa_sggx_d_adjugate(f.local, vec3<f32>(dot(h, f.t), dot(h, f.b), dot(h, f.n)));
    return agaa_f_schlick(specular_color, v_dot_h) * min(d * vis, AGAA_MAX_SGGX_D_VIS);
}

// Radiance toward the camera of a point lit by unit illuminance from l.
// Rust twin: math/src/stages/formulas.rs shade_model
fn light_model(p: LightPoint, v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    if p.model == MODEL_STANDARD && NDF == NDF_SGGX_ANISO {
        let n_dot_l = saturate(dot(p.lobe.normal, l));
        return (agaa_fd_lambert(p.diffuse_color) + light_sggx_specular(p.sg, p.frame, p.lobe.normal, v, l, p.specular_color)) * n_dot_l;
    }
    if p.model == MODEL_STANDARD {
        return agaa_standard_shading(p.diffuse_color, p.specular_color, p.lobe.a2_iso, p.lobe.normal, v, l);
    }
    if p.model == MODEL_WRAPPED {
        return agaa_wrap_shading(p.diffuse_color, WRAP, p.lobe.normal, l);
    }
    return vec3<f32>(0.0);
}

// |D_w(h) − D_n(h)| (n·l): the absolute difference of p's two spread_a2
// lobes' GGX at the half vector (the cross product and n·h are
// light_model's, computed once), times the cosine; 0 for another model.
// Rust twin: stages specular_spread
fn light_specular_spread(p: LightPoint, v: vec3<f32>, l: vec3<f32>) -> f32 {
    if p.model != MODEL_STANDARD {
        return 0.0;
    }
    let n = p.lobe.normal;
    let h = agaa_half_vector(v, l);
    let n_dot_l = saturate(dot(n, l));
    let narrow = agaa_d_ggx_vec(p.spread_a2.x, n, h) * n_dot_l;
    let wide = agaa_d_ggx_vec(p.spread_a2.y, n, h) * n_dot_l;
    return abs(wide - narrow);
}

// Rec. 709 luminance. Rust twin: stages luminance (private)
fn light_luminance(c: vec3<f32>) -> f32 {
    return dot(c, vec3<f32>(0.2126, 0.7152, 0.0722));
}

// An aggregate's predicted aggregation error from its lights' summed
// spreads (light_shade_rated), its specular color and its share of the
// pixel's samples. Rust twin: stages aggregation_error
fn light_aggregation_error(spread: f32, specular_color: vec3<f32>, share: f32) -> f32 {
    return min(share * light_luminance(specular_color) * min(spread, LIGHT_F32_MAX), LIGHT_F32_MAX);
}

// A point's lit color and, where `rated`, its lights' summed spreads
// (light_specular_spread times each light's illuminance's luminance),
// which light_aggregation_error turns into its predicted aggregation error.
struct LightShaded {
    color: vec3<f32>,
    spread: f32,
}

// The sun, then the tile's lights in index order; with `rated` (a constant
// at each call, so the spreads fold away where it is false) also the
// spreads, summed in the same order. Without SHADE, no spread: no pixel is
// lit sample by sample. Rust twin: stages shade (and aggregation_error)
fn light_shade_rated(p: LightPoint, rated: bool) -> LightShaded {
    if !SHADE {
        let sum = p.lobe.normal + p.diffuse_color + p.specular_color + p.position + vec3<f32>(p.lobe.a2_iso + p.shadow + f32(p.model))
            + p.sg.diag + p.sg.off + p.frame.n + p.frame.local.diag + p.frame.local.off + vec3<f32>(p.spread_a2, 0.0);
        return LightShaded(sum * LIGHT_UNLIT_SCALE, 0.0);
    }
    let v = agaa_normalize_or(-p.position, vec3<f32>(0.0, 0.0, 1.0));
    let sun = frame.sun_illuminance * p.shadow;
    var c = light_model(p, v, frame.sun_direction) * sun;
    var spread = 0.0;
    if rated {
        spread = light_specular_spread(p, v, frame.sun_direction) * (light_luminance(frame.sun_illuminance) * p.shadow);
    }
    for (var word = 0u; word < FRAME_MAX_LIGHTS / 32u; word++) {
        var bits = atomicLoad(&tile_lights[word]);
        while bits != 0u {
            let k = word * 32u + firstTrailingBit(bits);
            bits &= bits - 1u;
            let light = lights.items[k];
            let d = light.position - p.position;
            let l = agaa_normalize_or(d, vec3<f32>(0.0, 0.0, 1.0));
            let falloff = agaa_light_falloff(dot(d, d), light.inv_radius);
            c += light_model(p, v, l) * (light.intensity * falloff);
            if rated {
                spread += light_specular_spread(p, v, l) * (light_luminance(light.intensity) * falloff);
            }
        }
    }
    return LightShaded(c, spread);
}

// A point's lit color. Rust twin: stages shade
fn light_shade(p: LightPoint) -> vec3<f32> {
    return light_shade_rated(p, false).color;
}

// Whether a light's sphere meets the tile's view-space box.
fn light_touches(light: PassLight, lo: vec3<f32>, hi: vec3<f32>) -> bool {
    let q = clamp(light.position, lo, hi) - light.position;
    return dot(q, q) <= light.radius * light.radius;
}

// One sample shaded on its own. Rust twin: stages sample_point
fn light_sample_point(s: AgaaGSample, ndc: vec2<f32>) -> LightPoint {
    let zero = AgaaSggx(vec3<f32>(0.0), vec3<f32>(0.0));
    let a2 = agaa_clamp_a2(s.a2_widened);
    return LightPoint(AgaaGgxLobe(s.normal, a2), zero, LightSggxFrame(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), zero),
        agaa_diffuse_color(s.base_color, s.metallic),
        agaa_specular_color(s.base_color, s.metallic, s.specular), agaa_view_position(ndc, s.depth, frame.tan_half_fov),
        s.shadow, s.shading_model, vec2<f32>(a2));
}

// Culling: every point light whose sphere meets the tile's view-space box
// (its pixel rectangle's corner rays between the tile's depth bounds) sets
// its bit in tile_lights. No Rust twin: a culled light adds exactly 0
// (its falloff window), so the twin sums them all.
fn light_cull(tile: vec2<u32>, lid: u32) {
    let near = bitcast<f32>(~atomicLoad(&tile_near_inv));
    let far = bitcast<f32>(atomicLoad(&tile_far));
    if near > far {
        return;
    }
    let a = frame_ndc(frame, tile * TILE, vec2<f32>(-0.5));
    let b = frame_ndc(frame, tile * TILE + vec2<u32>(TILE - 1u), vec2<f32>(0.5));
    let lo_ndc = min(a, b);
    let hi_ndc = max(a, b);
    let tan = frame.tan_half_fov;
    let lo = vec3<f32>(min(lo_ndc * tan * near, lo_ndc * tan * far), -far);
    let hi = vec3<f32>(max(hi_ndc * tan * near, hi_ndc * tan * far), -near);
    for (var k = lid; k < frame.light_count; k += TILE * TILE) {
        if light_touches(lights.items[k], lo, hi) {
            atomicOr(&tile_lights[k >> 5u], 1u << (k & 31u));
        }
    }
}

// The metadata: a word per pixel for N = 16; for N ≤ 8 two pixels of a
// row per word (rows padded to an even width), written by the even one.
fn light_write_meta(xy: vec2<u32>, lid: u32, packed: u32) {
    let at = frame_meta_word(frame, SAMPLES, xy).x;
    if SAMPLES > 8u {
        meta_words[at] = packed;
    } else if (xy.x & 1u) == 0u {
        let right = select(0u, tile_meta[lid + 1u], xy.x + 1u < frame.size.x);
        meta_words[at] = tile_meta[lid] | (right << 16u);
    }
}

// Sample i's rank among its aggregate's members (the samples of the same
// bit in the metadata's mask, its low SAMPLES bits) and their count: how
// its color's R11G11B10F rounding is dithered, so that the members' codes
// average to within 1/(2·count) of a step of the aggregate's color.
// Rust twin: bench/src/pipeline/twin.rs sample_ranks
fn light_sample_rank(packed: u32, i: u32) -> vec2<u32> {
    let all = (1u << SAMPLES) - 1u;
    let members = select(~packed & all, packed & all, ((packed >> i) & 1u) == 1u);
    return vec2<u32>(countOneBits(members & ((1u << i) - 1u)), countOneBits(members));
}

// One aggregate's color as its members' R11G11B10F codes: per channel
// agaa_ufloat_dither's kept code and how many of the top ranks round up,
// decided once per aggregate where each member's code would decide it again.
struct LightDither {
    kept: u32,
    up: vec3<u32>,
}

// The members' codes of an aggregate of `count` samples and color c.
fn light_dither(c: vec3<f32>, count: u32) -> LightDither {
    let r = agaa_ufloat_dither(c.x, 6u, AGAA_R11_MAX, count);
    let g = agaa_ufloat_dither(c.y, 6u, AGAA_R11_MAX, count);
    let b = agaa_ufloat_dither(c.z, 5u, AGAA_B10_MAX, count);
    return LightDither(r.x | (g.x << 11u) | (b.x << 22u), vec3<u32>(r.y, g.y, b.y));
}

// The code of rank `rank` < `count` from its aggregate's LightDither
// (kept, up): agaa_pack_ufloat_dithered's `rank + up ≥ count` per channel,
// so agaa_pack_r11g11b10_dithered(c, rank, count) bit for bit (its clamps
// change nothing here: a member's rank is below the members' count, at
// most 16). A rounded-up channel stays inside its field: a channel whose
// dropped bits are not zero is below the largest finite code.
fn light_dithered_code(kept: u32, up: vec3<u32>, rank: u32, count: u32) -> u32 {
    let round_up = vec3<u32>(rank) + up >= vec3<u32>(count);
    return kept + select(0u, 1u, round_up.x) + select(0u, 1u << 11u, round_up.y) + select(0u, 1u << 22u, round_up.z);
}

// Word k of `lit`: a store of one u32, which another invocation's store
// to another word of the same vec4 does not race with.
fn light_store_word(k: u32, code: u32) {
    lit[k >> 2u][k & 3u] = code;
}

// A pixel's per-sample codes (its first SAMPLES), stored four to a vec4
// where SAMPLES ≥ 4: on the Mesa targets a store costs each lane about as
// much whatever its width (they store lane by lane), so four samples a
// store cost about a quarter of one a sample.
fn light_store_codes(pixel: u32, codes: array<u32, 16>) {
    if SAMPLES >= 4u {
        for (var g = 0u; g < SAMPLES / 4u; g++) {
            lit[pixel * (SAMPLES / 4u) + g] = vec4<u32>(codes[4u * g], codes[4u * g + 1u], codes[4u * g + 2u], codes[4u * g + 3u]);
        }
    } else {
        for (var i = 0u; i < SAMPLES; i++) {
            light_store_word(pixel * SAMPLES + i, codes[i]);
        }
    }
}

// AGAA after the barriers, its aggregates lit (c0, and c1 where `second`,
// black otherwise), merged: each sample's color is its aggregate's plus
// its own emissive (without emissive one of
// the aggregates' two lit or tone-mapped values). Writes the samples'
// colors (or, OUTPUT_AGGREGATES, the two lit colors) and returns the sum
// the resolve takes. The per-sample colors are written from the
// aggregates, each rounded as its rank among the aggregate's members
// (light_sample_rank; the rounding decided once per aggregate,
// light_dither), then rewritten for the samples of emissive_mask
// only: a loop over its bits costs one sample where a branch per sample
// would cost every sample on a driver that runs both sides (lavapipe,
// llvmpipe). The resolved sum keeps the samples' order (the twin's), so it
// branches.
// Rust twin: stages shade per aggregate, then the merge (the aggregate's
// color + the sample's emissive)
fn light_merge(xy: vec2<u32>, pixel: u32, c0: vec3<f32>, c1: vec3<f32>, second: bool, packed: u32, emissive_mask: u32) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    if OUTPUT == OUTPUT_AGGREGATES {
        light_store_word(pixel * 2u, agaa_pack_r11g11b10(c0));
        if second {
            light_store_word(pixel * 2u + 1u, agaa_pack_r11g11b10(c1));
        }
        return sum;
    }
    if OUTPUT == OUTPUT_SAMPLES {
        let in1 = countOneBits(packed & ((1u << SAMPLES) - 1u));
        let d0 = light_dither(c0, SAMPLES - in1);
        let d1 = light_dither(c1, in1);
        var codes: array<u32, 16>;
        for (var i = 0u; i < SAMPLES; i++) {
            let r = light_sample_rank(packed, i);
            let second_i = ((packed >> i) & 1u) == 1u;
            codes[i] = light_dithered_code(select(d0.kept, d1.kept, second_i), select(d0.up, d1.up, second_i), r.x, r.y);
        }
        light_store_codes(pixel, codes);
        var rest = emissive_mask;
        while rest != 0u {
            let i = firstTrailingBit(rest);
            rest &= rest - 1u;
            let c = select(c0, c1, ((packed >> i) & 1u) == 1u) + agaa_gbuffer_emissive(textureLoad(g1, xy, i, 0));
            let r = light_sample_rank(packed, i);
            light_store_word(pixel * SAMPLES + i, agaa_pack_r11g11b10_dithered(c, r.x, r.y));
        }
        return sum;
    }
    let t0 = frame_resolve_map(c0, TONEMAP);
    let t1 = frame_resolve_map(c1, TONEMAP);
    for (var i = 0u; i < SAMPLES; i++) {
        let in1 = ((packed >> i) & 1u) == 1u;
        if ((emissive_mask >> i) & 1u) == 1u {
            sum += frame_resolve_map(select(c0, c1, in1) + agaa_gbuffer_emissive(textureLoad(g1, xy, i, 0)), TONEMAP);
        } else {
            sum += select(t0, t1, in1);
        }
    }
    return sum;
}

// Sample i of pixel xy lit on its own at its sub-pixel position, plus its
// emissive (SSAA's color). Rust twin: stages sample_point, then shade,
// plus the sample's emissive
fn light_sample_color(xy: vec2<u32>, i: u32) -> vec3<f32> {
    let s = agaa_gbuffer_decode(textureLoad(g0, xy, i, 0), textureLoad(g1, xy, i, 0));
    return light_shade(light_sample_point(s, frame_ndc(frame, xy, frame.offsets[i].xy))) + s.emissive;
}

// SSAA after the barriers: every sample at its own sub-pixel position,
// plus its emissive. Writes (sample i rounded as rank i of SAMPLES) or
// sums the colors as light_merge does.
fn light_samples(xy: vec2<u32>, pixel: u32) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    var codes: array<u32, 16>;
    for (var i = 0u; i < SAMPLES; i++) {
        let c = light_sample_color(xy, i);
        if OUTPUT == OUTPUT_RESOLVED {
            sum += frame_resolve_map(c, TONEMAP);
        } else {
            codes[i] = agaa_pack_r11g11b10_dithered(c, i, SAMPLES);
        }
    }
    if OUTPUT != OUTPUT_RESOLVED {
        light_store_codes(pixel, codes);
    }
    return sum;
}

// The tile's pixels lit sample by sample (RATE), shared by the whole
// workgroup: item j is sample j % SAMPLES of the (j / SAMPLES)-th listed
// pixel, so the tile spends ⌈items / (TILE·TILE)⌉ iterations with every
// lane busy, where a per-pixel loop would cost each vector of lanes its
// busiest pixel's N. Each sample's color is SSAA's (light_sample_color).
// With OUTPUT_RESOLVED the colors are tone-mapped and summed per entry
// into tile_rate_sums instead.
fn light_rate_samples(tile: vec2<u32>, lid: u32) {
    let items = atomicLoad(&tile_rate_count) * SAMPLES;
    for (var j = lid; j < items; j += TILE * TILE) {
        let entry = j / SAMPLES;
        let local = tile_rate_pixels[entry];
        let i = j % SAMPLES;
        let xy = tile * TILE + vec2<u32>(local % TILE, local / TILE);
        let c = light_sample_color(xy, i);
        if OUTPUT == OUTPUT_RESOLVED {
            let q = vec3<u32>(frame_resolve_map(c, TONEMAP) * LIGHT_RATE_FIXED + 0.5);
            atomicAdd(&tile_rate_sums[entry * 3u], q.x);
            atomicAdd(&tile_rate_sums[entry * 3u + 1u], q.y);
            atomicAdd(&tile_rate_sums[entry * 3u + 2u], q.z);
        } else {
            light_store_word((xy.y * frame.size.x + xy.x) * SAMPLES + i, agaa_pack_r11g11b10_dithered(c, i, SAMPLES));
        }
    }
}

@compute @workgroup_size(TILE, TILE)
fn light_main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(local_invocation_index) lid: u32, @builtin(workgroup_id) wg: vec3<u32>) {
    let inside = gid.x < frame.size.x && gid.y < frame.size.y;
    let xy = gid.xy;
    var bounds = LightBounds(3.4e38, 0.0);
    // AGAA: the pixel's aggregates, built before the barriers (lit after them).
    var points: array<LightPoint, 2>;
    var second = FIXED;
    var packed = 0u;
    var emissive_mask = 0u;
    if inside && AGAA {
        var s = light_load_samples(xy);
        let c = light_assign_clusters(xy, &s);
        packed = agaa_meta_pack(SAMPLES, c.mask, c.models.x, c.models.y);
        points = light_aggregate_samples(xy, &s, c);
        second = FIXED || c.mask != 0u;
        bounds = s.bounds;
        emissive_mask = s.emissive_mask;
    } else if inside {
        bounds = light_depth_bounds(xy);
        atomicOr(&tile_rate_bits[lid / 32u], 1u << (lid % 32u));
    }
    if bounds.near <= bounds.far {
        atomicMax(&tile_near_inv, ~bitcast<u32>(bounds.near));
        atomicMax(&tile_far, bitcast<u32>(bounds.far));
    }
    if SAMPLES <= 8u {
        tile_meta[lid] = packed;
    }
    workgroupBarrier();
    light_cull(wg.xy, lid);
    if AGAA && inside {
        light_write_meta(xy, lid, packed);
    }
    workgroupBarrier();
    let pixel = xy.y * frame.size.x + xy.x;
    var sum = vec3<f32>(0.0);
    // AGAA: the aggregates lit; with RATE, the pixels whose predicted
    // aggregation error (the sum of its lit aggregates') is above
    // RATE_THRESHOLD listed for the whole workgroup to light sample by
    // sample after the next barrier, the others merged.
    var per_sample = false;
    var entry = 0u;
    if AGAA && inside {
        let a = light_shade_rated(points[0], RATE);
        var b = LightShaded(vec3<f32>(0.0), 0.0);
        if second {
            b = light_shade_rated(points[1], RATE);
        }
        if RATE {
            let in1 = f32(countOneBits(packed & ((1u << SAMPLES) - 1u)));
            let n = f32(SAMPLES);
            let error = light_aggregation_error(a.spread, points[0].specular_color, (n - in1) * (1.0 / n))
                + light_aggregation_error(b.spread, points[1].specular_color, in1 * (1.0 / n));
            per_sample = error > RATE_THRESHOLD;
        }
        if per_sample {
            entry = atomicAdd(&tile_rate_count, 1u);
            tile_rate_pixels[entry] = lid;
            atomicOr(&tile_rate_bits[lid / 32u], 1u << (lid % 32u));
        } else {
            sum = light_merge(xy, pixel, a.color, b.color, second, packed, emissive_mask);
        }
    } else if inside {
        sum = light_samples(xy, pixel);
    }
    if RATE {
        workgroupBarrier();
        light_rate_samples(wg.xy, lid);
        if OUTPUT == OUTPUT_RESOLVED {
            workgroupBarrier();
        }
    }
    // The rate bits: SSAA's set before the first barrier, a rate's before
    // the last.
    if lid < TILE * TILE / 32u {
        meta_words[frame_rate_word(frame, SAMPLES, wg.xy) + lid] = atomicLoad(&tile_rate_bits[lid]);
    }
    if !inside {
        return;
    }
    if per_sample && OUTPUT == OUTPUT_RESOLVED {
        let k = entry * 3u;
        let q = vec3<u32>(atomicLoad(&tile_rate_sums[k]), atomicLoad(&tile_rate_sums[k + 1u]), atomicLoad(&tile_rate_sums[k + 2u]));
        sum = vec3<f32>(q) * (1.0 / LIGHT_RATE_FIXED);
    }
    if OUTPUT == OUTPUT_RESOLVED {
        var out = sum * frame.resolve_scale;
        if (frame.flags & FRAME_ACCUMULATE) != 0u {
            out += resolved[pixel].xyz;
        }
        resolved[pixel] = vec4<f32>(out, 1.0);
    }
}
