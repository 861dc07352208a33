//! The lighting pass's tiles, counted on the host.

use super::twin::{TwinInputs, ndc};
use agaa_math::stages::MODEL_UNLIT;
use agaa_wgpu::{GBufferData, TILE};
use glam::Vec2;

/// The point lights of each 8×8 tile as the lighting pass culls them (its
/// tile box from the lit samples' depth bounds, each light's sphere against
/// it), counted: row-major over the tiles, 0 for a tile with no lit sample.
/// For the report's lights-heavy scene, which must give every tile many.
pub fn tile_light_counts(g: &GBufferData, inputs: &TwinInputs<'_>) -> Vec<u32> {
    let (w, h) = (g.width, g.height);
    let (tw, th) = (w.div_ceil(TILE), h.div_ceil(TILE));
    let mut out = Vec::with_capacity((tw * th) as usize);
    for ty in 0..th {
        for tx in 0..tw {
            let (mut near, mut far) = (f32::INFINITY, 0.0f32);
            for y in ty * TILE..((ty + 1) * TILE).min(h) {
                for x in tx * TILE..((tx + 1) * TILE).min(w) {
                    for s in g.pixel(x, y).iter().filter(|s| s.shading_model != MODEL_UNLIT) {
                        near = near.min(s.depth);
                        far = far.max(s.depth);
                    }
                }
            }
            if near > far {
                out.push(0);
                continue;
            }
            let a = ndc(w, h, tx * TILE, ty * TILE, Vec2::splat(-0.5));
            let b = ndc(w, h, tx * TILE + TILE - 1, ty * TILE + TILE - 1, Vec2::splat(0.5));
            let (lo_ndc, hi_ndc, tan) = (a.min(b), a.max(b), inputs.tan_half_fov);
            let lo = (lo_ndc * tan * near).min(lo_ndc * tan * far).extend(-far);
            let hi = (hi_ndc * tan * near).max(hi_ndc * tan * far).extend(-near);
            let touching = inputs
                .lights
                .points
                .iter()
                .zip(&inputs.lights.radii)
                .filter(|(l, r)| {
                    let q = l.position.clamp(lo, hi) - l.position;
                    q.dot(q) <= *r * *r
                })
                .count();
            out.push(touching as u32);
        }
    }
    out
}
