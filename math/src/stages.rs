//! The pipeline's stages over one pixel: the Rust twins of the AGAA passes.
//!
//! Each AGAA pass (`wgsl/wgpu/src/`) has a twin here, written once for f32 and f64
//! (`stages/formulas.rs` and its `reference` copy), over the pixel's samples:
//!
//! | pass | twin |
//! |---|---|
//! | clustering, AGAA (the start of `wgsl/wgpu/src/light.wgsl`) | [`crate::cluster::assign_clusters_with_margin`] |
//! | aggregation + lighting, AGAA (the same pass) | [`aggregate_samples`] then [`shade`] per aggregate |
//! | lighting, SSAA (the same pass) | [`sample_point`] then [`shade`] per sample, plus its emissive |
//! | merge, AGAA (`wgsl/wgpu/src/resolve.wgsl`) | [`crate::packing::unpack_r11g11b10`] of the aggregate's color + the sample's emissive |
//! | resolve (the same file) | [`resolve_colors`] |
//!
//! Lighting is in view space (the camera at the origin looking down −Z):
//! the host transforms the lights once, and both sides read the same f32
//! values. The order of every sum is the pass's: samples in index order,
//! the sun first, then the point lights in index order (a light the pass
//! culls would add exactly 0, its falloff window being 0 beyond the radius,
//! so the twin sums them all).

use crate::twin::prelude32 as precision;

#[path = "stages/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("stages/formulas.rs");

impl From<&crate::gbuffer::GSample> for StageSample {
    fn from(s: &crate::gbuffer::GSample) -> Self {
        StageSample {
            normal: s.normal,
            depth: s.depth,
            base_color: s.base_color,
            metallic: s.metallic,
            emissive: s.emissive,
            specular: s.specular,
            a2: s.a2_widened,
            shadow: s.shadow,
            model: s.shading_model,
        }
    }
}

#[cfg(feature = "reference")]
impl From<&crate::gbuffer::GSample> for reference::StageSample {
    fn from(s: &crate::gbuffer::GSample) -> Self {
        reference::StageSample {
            normal: s.normal.as_dvec3(),
            depth: s.depth as f64,
            base_color: s.base_color.as_dvec3(),
            metallic: s.metallic as f64,
            emissive: s.emissive.as_dvec3(),
            specular: s.specular as f64,
            a2: s.a2_widened as f64,
            shadow: s.shadow as f64,
            model: s.shading_model,
        }
    }
}
