// Karis 2014 tone map and its inverse, for the tone-mapped resolve.
// Mirror: math/src/tonemap.rs

// Largest HDR component: 65504, the largest finite f16.
// Mirror: math/src/tonemap.rs HDR_MAX
const HDR_MAX: f32 = 65504.0;

// T(c) = c / (1 + max(c)), c clamped to [0, HDR_MAX].
// Mirror: math/src/tonemap.rs tonemap_karis
fn tonemap_karis(c: vec3<f32>) -> vec3<f32> {
    let cc = clamp(c, vec3<f32>(0.0), vec3<f32>(HDR_MAX));
    return cc / (1.0 + max(max(cc.x, cc.y), cc.z));
}

// c = T / (1 − max(T)), T clamped to [0, T(HDR_MAX)], result capped at HDR_MAX.
// Mirror: math/src/tonemap.rs tonemap_karis_inv
fn tonemap_karis_inv(t: vec3<f32>) -> vec3<f32> {
    let hi = HDR_MAX / (1.0 + HDR_MAX);
    let tt = clamp(t, vec3<f32>(0.0), vec3<f32>(hi));
    return min(tt / (1.0 - max(max(tt.x, tt.y), tt.z)), vec3<f32>(HDR_MAX));
}
