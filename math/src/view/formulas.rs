// The formulas of `agaa_math::view`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// View-space position on the ray through `ndc` at view depth `z`:
/// `p = (ndc.x tan(fov_x/2) z, ndc.y tan(fov_y/2) z, −z)`.
///
/// Source: the inverse of a symmetric perspective projection. Domain:
/// every finite input gives a finite output while the products stay in
/// range (|z| · |tan| < f32::MAX). WGSL twin: `wgsl/view.wgsl`.
///
/// The registry's error bound holds for `ndc` in [-1, 1], `view_depth` in [0.01, 10000]
/// (log-uniform), `tan_half_fov` in [0.1, 2].
#[inline]
pub fn view_position(ndc: V2, view_depth: F, tan_half_fov: V2) -> V3 {
    let xy = ndc * tan_half_fov * view_depth;
    V3::new(xy.x, xy.y, -view_depth)
}
