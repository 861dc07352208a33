// The formulas of `agaa_math::guard`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Floor of a squared length before a normalization: 2⁻¹²⁶, the smallest
/// normal f32.
///
/// Anything smaller is a subnormal that lavapipe flushes to zero (and
/// `inverseSqrt(0)` is +∞); at the floor `inverseSqrt` is 2⁶³, finite.
pub const MIN_LEN2: F = 1.0 / 85070591730234615865843651857942052864.0;

/// Clamps `x` to `[lo, hi]`; NaN maps to `lo`. WGSL twin: builtin `clamp`.
#[inline]
pub fn clamp_nan_lo(x: F, lo: F, hi: F) -> F {
    x.max(lo).min(hi)
}

/// Clamps `x` to `[0, 1]`; NaN maps to 0. WGSL twin: builtin `saturate`.
#[inline]
pub fn saturate(x: F) -> F {
    clamp_nan_lo(x, 0.0, 1.0)
}

/// `x⁵` by three multiplies, as UE4's `Pow5`. WGSL twin: `wgsl/guard.wgsl`.
///
/// The registry's error bound holds for `x` in [0, 1].
#[inline]
pub fn pow5(x: F) -> F {
    let x2 = x * x;
    x2 * x2 * x
}

/// `v / |v|`, or `fallback` when `|v|² < MIN_LEN2` (zero or subnormal
/// length). WGSL twin: `wgsl/guard.wgsl`.
///
/// The registry's error bound holds for `v` in [-1, 1], `fallback` unit.
#[inline]
pub fn normalize_or(v: V3, fallback: V3) -> V3 {
    let l2 = v.length_squared();
    if l2 >= MIN_LEN2 { v / l2.sqrt() } else { fallback }
}

/// A unit vector orthogonal to the unit vector `n`, without dividing by a
/// near-zero component.
///
/// `s = sign(n.z)`, `a = −1/(s + n.z)`, `t = (1 + s n.x² a, s n.x n.y a, −s n.x)`
///
/// Source: Duff et al. 2017, "Building an Orthonormal Basis, Revisited",
/// Listing 3 (first basis vector). `sign(0) = +1` on both sides of the
/// mirror. Domain: unit `n`. WGSL twin: `wgsl/guard.wgsl`.
///
/// The registry's error bound holds for `n` unit.
#[inline]
pub fn orthonormal_tangent(n: V3) -> V3 {
    let s: F = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (s + n.z);
    V3::new(1.0 + s * n.x * n.x * a, s * n.x * n.y * a, -s * n.x)
}
