// Clamps and bases shared by every module.
// Mirror: math/src/guard.rs. Rust's clamp_nan_lo and saturate are WGSL's
// builtins clamp and saturate (they agree on finite inputs, the only ones
// WGSL defines).
//
// Every f32 constant of the library is a decimal literal whose value is the
// f32 exactly (a power of two as its shortest f64 spelling, π as its f32's
// full decimal expansion), so every parser reads the same bits: WESL 0.4
// reads the `p` exponent of a hex float in base 16 (`0x1p-63` as 16⁻⁶³) and
// rejects hex floats with an `f` suffix. wgsl/tests/dialects.rs checks the
// bits after naga, naga_oil and WESL.

// π rounded to f32 (0x40490fdb). Mirror: math/src/twin.rs PI
const AGAA_PI: f32 = 3.1415927410125732421875;

// Floor of a squared length before a normalization: 2⁻¹²⁶, the smallest
// normal f32; lavapipe flushes anything smaller to 0.
// Mirror: math/src/guard.rs MIN_LEN2
const AGAA_MIN_LEN2: f32 = 1.1754943508222875e-38; // 2⁻¹²⁶

// x⁵ by three multiplies, as UE4's Pow5.
// Mirror: math/src/guard.rs pow5
fn agaa_pow5(x: f32) -> f32 {
    let x2 = x * x;
    return x2 * x2 * x;
}

// v / |v|, or fallback when |v|² < MIN_LEN2.
// Mirror: math/src/guard.rs normalize_or
fn agaa_normalize_or(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    let l2 = dot(v, v);
    if l2 >= AGAA_MIN_LEN2 {
        return v / sqrt(l2);
    }
    return fallback;
}

// A unit vector orthogonal to the unit vector n (Duff et al. 2017, Listing 3):
// s = sign(n.z), a = −1/(s + n.z), t = (1 + s n.x² a, s n.x n.y a, −s n.x);
// sign(0) = +1 as in Rust.
// Mirror: math/src/guard.rs orthonormal_tangent
fn agaa_orthonormal_tangent(n: vec3<f32>) -> vec3<f32> {
    let s = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (s + n.z);
    return vec3<f32>(1.0 + s * n.x * n.x * a, s * n.x * n.y * a, -s * n.x);
}
