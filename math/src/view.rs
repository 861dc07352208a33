//! View-space position rebuilt at the pixel centre from a view depth.
//!
//! AGAA averages view depth per aggregate and rebuilds the position at the
//! pixel centre (the seed: "much faster ... no visible artifacts"), instead of
//! averaging world positions. View space looks down −Z (right-handed, like
//! glam's `perspective_rh`); `ndc` is in `[−1, 1]²` with +Y up.
//!
//! WGSL twin: `wgsl/view.wgsl`.

crate::twin::twin! {
    /// View-space position on the ray through `ndc` at view depth `z`:
    /// `p = (ndc.x tan(fov_x/2) z, ndc.y tan(fov_y/2) z, −z)`.
    ///
    /// Source: the inverse of a symmetric perspective projection. Domain:
    /// every finite input gives a finite output while the products stay in
    /// range (|z| · |tan| < f32::MAX). WGSL twin: `wgsl/view.wgsl`.
    #[inline]
    pub fn view_position(ndc: V2, view_depth: F, tan_half_fov: V2) -> V3 {
        let xy = ndc * tan_half_fov * view_depth;
        V3::new(xy.x, xy.y, -view_depth)
    }
}
