// The formulas of `agaa_math::tonemap`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Largest HDR component accepted: 65024, the largest finite value of the
/// R11G11B10F format the seed stores lit colors in (the 11-bit channels:
/// 2¹⁵ · (1 + 63/64); the 10-bit blue channel stops at 64512, which
/// `pack_r11g11b10` clamps per channel). Inputs are clamped to
/// `[0, HDR_MAX]`, so `T(c) ≤ 65024/65025` and the inverse stays finite.
pub const HDR_MAX: F = 65024.0;

/// Largest tone-mapped value [`tonemap_karis_inv`] accepts: `T(HDR_MAX) =
/// 65024/65025` rounded to f32, 0.99998462200164794921875, written as that
/// f32 so that both twins clamp at the same value (computed in each
/// precision, the f64 edge sat 3·10⁻⁸ away, and `1 − T` there is 1.5·10⁻⁵:
/// 766 ULP between the twins of one function at its own clamp).
pub const TONEMAP_T_MAX: F = 0.99998462200164794921875;

/// Karis' tone map `T(c) = c / (1 + max(c.r, c.g, c.b))`.
///
/// Source: Karis 2014, slide "Resolve". Components are clamped to
/// `[0, HDR_MAX]` first (NaN maps to 0); the result is in `[0, 1)`.
/// WGSL twin: `wgsl/tonemap.wgsl`.
///
/// The registry's error bound holds for `c` in [0.001, 1000] (log-uniform).
#[inline]
pub fn tonemap_karis(c: V3) -> V3 {
    let c = V3::new(clamp_nan_lo(c.x, 0.0, HDR_MAX), clamp_nan_lo(c.y, 0.0, HDR_MAX), clamp_nan_lo(c.z, 0.0, HDR_MAX));
    c / (1.0 + c.max_element())
}

/// Inverse of [`tonemap_karis`]: `c = T / (1 − max(T))`.
///
/// Components are clamped to `[0, TONEMAP_T_MAX]` (NaN maps to 0) and the
/// result to `HDR_MAX` (the f32 rounding of `T(HDR_MAX)` is not exactly
/// invertible and can land above it), so it is in `[0, HDR_MAX]`. The inverse is ill-conditioned near 1
/// (κ = 1/(1 − T)). WGSL twin:
/// `wgsl/tonemap.wgsl`.
///
/// The registry's error bound holds for `t` = 1 − δ, δ in [1.6e-5, 1] (log-uniform).
#[inline]
pub fn tonemap_karis_inv(t: V3) -> V3 {
    let hi = TONEMAP_T_MAX;
    let t = V3::new(clamp_nan_lo(t.x, 0.0, hi), clamp_nan_lo(t.y, 0.0, hi), clamp_nan_lo(t.z, 0.0, hi));
    (t / (1.0 - t.max_element())).min(V3::splat(HDR_MAX))
}
