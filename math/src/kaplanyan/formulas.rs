// The formulas of `agaa_math::kaplanyan`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Floor of `N·N̄_quad` before projecting onto the parallel plane: 2⁻¹⁰.
///
/// `hpp` is a slope `tan θ` of the quad normal seen from the fragment's
/// frame; the filtering rectangle is clamped at a 0.3 slope footprint, so
/// slopes past 1024 (θ > 89.94°) carry nothing, and the floor keeps `hpp`
/// and its screen derivatives finite when the quad normal is at or beyond
/// 90° from the fragment's.
pub const MIN_HPP_DOT: F = 1.0 / 1024.0;

/// One axis of the 2×2 quad mean: `v − ∂v ((p & 1) − ½)`.
///
/// With `∂v` the fine derivative of `v` along that axis (the difference
/// between the two pixels of the quad's row or column) and `p` the pixel's
/// integer coordinate on the axis, this is the mean of `v` over the pair,
/// the same in both pixels. The seed's `GetAgaAverageQuadNormal` is two
/// steps, x then y, and takes `ddy_fine` of the *already x-corrected*
/// normal:
///
/// `n_x = quad_mean_step(n, ddx_fine(n), x)`,
/// `n_q = quad_mean_step(n_x, ddy_fine(n_x), y)`
///
/// which is the exact mean of the quad's four values for any field (the
/// y-derivative of `n_x` is the difference of the two row means), where
/// two independent derivatives of `n` leave the four pixels disagreeing
/// by the mixed difference ÷ 4 (`math/tests/all/kaplanyan.rs`). Source: the
/// seed, `GetAgaAverageQuadNormal`. Unnormalized, as in the listing.
/// WGSL twin: `wgsl/kaplanyan.wgsl`.
///
/// The registry's error bound holds for `v` unit, `dv` in [-0.5, 0.5], `pixel` an integer in [0,
/// 4096].
#[inline]
pub fn quad_mean_step(v: V3, dv: V3, pixel: u32) -> V3 {
    let offset = (pixel & 1) as F - 0.5;
    v - dv * offset
}

/// Half vector in the parallel plane: the quad normal as a slope in the
/// fragment's shading frame.
///
/// `N = n/|n|`, `S = normalize(t − N (N·t))`, `T = N × S`,
/// `h = q / (N·q)`, `hpp = (h·S, h·T)`
///
/// Source: the seed's `GetAgaKaplanyanFilteringRect`, first half;
/// Kaplanyan et al. 2016, eq. 12. Guards: a zero `n` becomes +Z; a tangent
/// parallel to the normal is replaced by Duff et al.'s tangent; `N·q` is
/// floored at [`MIN_HPP_DOT`]. WGSL twin: `wgsl/kaplanyan.wgsl`.
///
/// The registry's error bound holds for `normal` of length 1 − δ, δ in [1e-9, 0.5] (log-uniform), `tangent` unit with |z| ≤ 0.2, `quad_normal` unit with z ≥ 0.8.
#[inline]
pub fn kaplanyan_hpp(normal: V3, tangent: V3, quad_normal: V3) -> V2 {
    let frame_n = normalize_or(normal, V3::new(0.0, 0.0, 1.0));
    let frame_s = normalize_or(tangent - frame_n * frame_n.dot(tangent), orthonormal_tangent(frame_n));
    let frame_t = frame_n.cross(frame_s);
    let h = quad_normal / frame_n.dot(quad_normal).max(MIN_HPP_DOT);
    V2::new(h.dot(frame_s), h.dot(frame_t))
}

/// Filtering rectangle from the fine derivatives of `hpp`:
/// `min(max_footprint, (|∂hpp/∂x| + |∂hpp/∂y|) / 2)`.
///
/// Source: the seed's `GetAgaKaplanyanFilteringRect`, second half (its
/// `ddd_fine` is `ddx_fine`). `max_footprint` (the seed uses 0.3) bounds
/// the first-order footprint at grazing angles; it is floored at 0, and a
/// NaN extent becomes `max_footprint`. WGSL twin: `wgsl/kaplanyan.wgsl`.
///
/// The registry's error bound holds for `dhpp_dx` in [-1, 1], `dhpp_dy` in [-1, 1], `max_footprint`
/// in [0, 1].
#[inline]
pub fn kaplanyan_rect(dhpp_dx: V2, dhpp_dy: V2, max_footprint: F) -> V2 {
    let cap = max_footprint.max(0.0);
    let r = (dhpp_dx.abs() + dhpp_dy.abs()) * 0.5;
    V2::new(r.x.min(cap), r.y.min(cap))
}

/// α² widened by the curvature inside the filtering rectangle.
///
/// `v = max(2 b r.x², 2 b r.y²)`, `α'² = α² + v`
///
/// Source: the seed's `GetAgaKaplanyanRoughness` (the 2 converts the
/// pixel filter's σ to roughness, `b` is `AgaKaplanyanRoughnessBoost`,
/// 2 in the seed; the larger edge keeps it isotropic), applied on α
/// rather than R (module docs). Domain: `a2` clamped to `[MIN_A2, 1]`,
/// `boost` floored at 0; the result is clamped to `[MIN_A2, 1]`; a zero
/// rectangle returns `a2`. WGSL twin: `wgsl/kaplanyan.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `rect` in [0, 0.3], `boost` in [0, 4].
#[inline]
pub fn kaplanyan_a2(a2: F, rect: V2, boost: F) -> F {
    let cov = rect * rect * (2.0 * boost.max(0.0));
    clamp_a2(clamp_a2(a2) + cov.x.max(cov.y))
}
