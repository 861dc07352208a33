// What every pass of a frame shares: the frame's uniforms, the lights, and
// the G-buffer sample loads. Bound by each pass at @group(0).
// Rust twin: wgsl/wgpu/src/params.rs (GpuFrame), wgsl/wgpu/src/lights.rs (GpuLight).
// The constants Rust and WGSL share (FRAME_MAX_LIGHTS, FRAME_ACCUMULATE,
// the shading models, WRAP, TILE, the NDF and OUTPUT ids) are not written
// here: agaa-wgpu declares them before this file from its Rust constants
// (wgsl/wgpu/src/shared.rs).

struct Frame {
    // Image size in pixels.
    size: vec2<u32>,
    // Samples per pixel in the G-buffer (layers), and point lights.
    samples: u32,
    light_count: u32,
    // (2/W, 2/H): ndc = (x + 0.5)·2/W − 1, a product on both sides of the mirror.
    ndc_scale: vec2<f32>,
    // (tan(fov_x/2), tan(fov_y/2)).
    tan_half_fov: vec2<f32>,
    // Unit direction toward the sun, view space; the clustering's split threshold.
    sun_direction: vec3<f32>,
    split_threshold: f32,
    // Sun illuminance; flags: bit 4 accumulate the resolve into the output
    // (a reference's batches). The method and sample count are the passes'
    // pipeline constants.
    sun_illuminance: vec3<f32>,
    flags: u32,
    // The resolve's scale (1/N, or 1/total over a reference's batches).
    resolve_scale: f32,
    // The share of an aggregate NDF filter's widening applied (1: the
    // filter's own): α² = ᾱ² + k (α²_filter − ᾱ²).
    spread_scale: f32,
    pad1: f32,
    pad2: f32,
    // Sub-pixel offset of each layer in pixels, +Y down (xy of each).
    offsets: array<vec4<f32>, 16>,
}

struct PassLight {
    // View-space position; 1/radius.
    position: vec3<f32>,
    inv_radius: f32,
    // Intensity; radius.
    intensity: vec3<f32>,
    radius: f32,
}

struct Lights {
    items: array<PassLight, FRAME_MAX_LIGHTS>,
}

// The metadata word of pixel `xy` at `samples` per pixel and the shift of
// its bits: for N ≤ 8 two pixels of a row per u32 (rows padded to an even
// width; GL cannot store to R16Uint textures, and one layout serves both
// targets), the even pixel in the low half; for N = 16 a word per pixel.
// Rust twin: wgsl/wgpu/src/outputs.rs meta_word
fn frame_meta_word(frame: Frame, samples: u32, xy: vec2<u32>) -> vec2<u32> {
    if samples > 8u {
        return vec2<u32>(xy.y * frame.size.x + xy.x, 0u);
    }
    return vec2<u32>(xy.y * ((frame.size.x + 1u) / 2u) + xy.x / 2u, 16u * (xy.x & 1u));
}

// The first word of tile `tile`'s rate bits (a bit per pixel, set when it
// is lit sample by sample: local pixel l = (y % TILE)·TILE + x % TILE is
// bit l % 32 of word l / 32), after the frame's metadata words.
// Rust twin: wgsl/wgpu/src/outputs.rs rate_bit
fn frame_rate_word(frame: Frame, samples: u32, tile: vec2<u32>) -> u32 {
    let words = select((frame.size.x + 1u) / 2u, frame.size.x, samples > 8u) * frame.size.y;
    return words + (tile.y * ((frame.size.x + TILE - 1u) / TILE) + tile.x) * (TILE * TILE / 32u);
}

// A sample's color as the resolve sums it: tone-mapped (Karis) or linear.
// Rust twin: math/src/stages/formulas.rs resolve_colors, resolve_colors_linear
fn frame_resolve_map(c: vec3<f32>, tonemap: bool) -> vec3<f32> {
    if tonemap {
        return agaa_tonemap_karis(c);
    }
    return c;
}

// NDC of a point `offset` pixels from the centre of pixel `xy` (+Y up).
fn frame_ndc(frame: Frame, xy: vec2<u32>, offset: vec2<f32>) -> vec2<f32> {
    let p = vec2<f32>(xy) + vec2<f32>(0.5) + offset;
    return vec2<f32>(p.x * frame.ndc_scale.x - 1.0, 1.0 - p.y * frame.ndc_scale.y);
}
