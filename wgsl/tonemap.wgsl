// Karis 2014 tone map and its inverse, for the tone-mapped resolve.
// Mirror: math/src/tonemap.rs

// Largest HDR component: 65024, the largest finite R11G11B10F value (11-bit channels).
// Mirror: math/src/tonemap.rs HDR_MAX
const AGAA_HDR_MAX: f32 = 65024.0;

// T(HDR_MAX) = 65024/65025 rounded to f32, as an exact decimal.
// Mirror: math/src/tonemap.rs TONEMAP_T_MAX
const AGAA_TONEMAP_T_MAX: f32 = 0.99998462200164794921875;

// T(c) = c / (1 + max(c)), c clamped to [0, HDR_MAX].
// Mirror: math/src/tonemap.rs tonemap_karis
fn agaa_tonemap_karis(c: vec3<f32>) -> vec3<f32> {
    let cc = clamp(c, vec3<f32>(0.0), vec3<f32>(AGAA_HDR_MAX));
    return cc / (1.0 + max(max(cc.x, cc.y), cc.z));
}

// c = T / (1 − max(T)), T clamped to [0, TONEMAP_T_MAX], result capped at HDR_MAX.
// Mirror: math/src/tonemap.rs tonemap_karis_inv
fn agaa_tonemap_karis_inv(t: vec3<f32>) -> vec3<f32> {
    let tt = clamp(t, vec3<f32>(0.0), vec3<f32>(AGAA_TONEMAP_T_MAX));
    return min(tt / (1.0 - max(max(tt.x, tt.y), tt.z)), vec3<f32>(AGAA_HDR_MAX));
}
