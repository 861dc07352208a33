// The resolved image into a renderer's storage texture: one invocation per
// pixel, the image's row-major vec4 to the texel of the same (x, y).
// PresentTarget, the texture's WGSL type, and TILE are declared by the
// prelude agaa-wgpu writes for the target's format (wgsl/wgpu/src/present.rs,
// shared.rs).
// Rust twin: wgsl/wgpu/src/present.rs srgb_encode.

// Encode with the sRGB transfer function (8-bit targets: the image is
// display-linear, and 8 bits of linear band in the dark tones).
override SRGB: bool = false;

@group(0) @binding(0) var<storage, read> resolved: array<vec4<f32>>;
@group(0) @binding(1) var target_texture: PresentTarget;

// IEC 61966-2-1 for a linear c in [0, 1] (values outside are clamped).
fn present_srgb_encode(c: f32) -> f32 {
    let v = clamp(c, 0.0, 1.0);
    if v <= 0.0031308 {
        return 12.92 * v;
    }
    return 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

@compute @workgroup_size(TILE, TILE)
fn present_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let size = textureDimensions(target_texture);
    if gid.x >= size.x || gid.y >= size.y {
        return;
    }
    var c = resolved[gid.y * size.x + gid.x];
    if SRGB {
        c = vec4<f32>(present_srgb_encode(c.x), present_srgb_encode(c.y), present_srgb_encode(c.z), c.w);
    }
    textureStore(target_texture, gid.xy, c);
}
