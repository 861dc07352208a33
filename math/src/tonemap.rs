//! Tone map and resolve of tone-mapped samples (Karis 2014).
//!
//! Averaging HDR samples lets one bright sample (a firefly, an emissive)
//! dominate the pixel. Karis 2014 ("High-Quality Temporal Supersampling",
//! SIGGRAPH course) resolves `T(c) = c / (1 + max(c))` instead; the seed
//! requires it too, and orders the frame as: lit colors per sample (the
//! merge adds each sample's own emissive), post-processing at sample rate
//! ("performed with super-sampling"), and the resolve last, as the mean of
//! the tone-mapped per-sample colors ([`resolve`]). Nothing is meant to run
//! between the resolve and the display: [`tonemap_karis_inv`] exists for a
//! consumer that must hand the resolved pixel back to an HDR stage (a
//! temporal accumulator, as in Karis' TAA), and its conditioning near 1 is
//! why the resolve is not the place to go back to HDR.
//!
//! WGSL twin: `wgsl/tonemap.wgsl`.

use glam::Vec3;

use crate::twin::prelude32 as precision;

#[path = "tonemap/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("tonemap/formulas.rs");

/// Resolve of one pixel: the mean of the tone-mapped samples, `Σ T(cᵢ) / N`.
///
/// Display-referred, in `[0, 1)`. An empty slice resolves to black. WGSL twin:
/// the resolve pass.
pub fn resolve(samples: &[Vec3]) -> Vec3 {
    if samples.is_empty() {
        return Vec3::ZERO;
    }
    samples.iter().map(|&c| tonemap_karis(c)).sum::<Vec3>() / samples.len() as f32
}
