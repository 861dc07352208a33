//! Per-aggregate pre-filtered shading attributes.
//!
//! AGAA §5 (Crassin et al. 2016) and the seed: most attributes are averaged;
//! the normals and α² of the samples become one NDF (Toksvig or SGGX); view
//! depth is averaged and the position rebuilt at the pixel centre; shadow
//! attenuation is averaged. Emissive is left out: it stays per sample and is
//! added back in the merge (the seed's firefly rule).
//!
//! WGSL twin: `wgsl/aggregate.wgsl` (the lobe builders, mirrored function
//! for function); the per-pixel loop over samples is the aggregation pass's.

use crate::cluster::Clusters;
use crate::gbuffer::GSample;
use crate::sggx::GgxLobe;
use crate::stages::{StageSample, aggregate_samples};
use glam::{Vec2, Vec3};

use crate::twin::prelude32 as precision;

#[path = "aggregate/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("aggregate/formulas.rs");

/// How an aggregate's NDF is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NdfMode {
    /// No filtering: mean normal and mean α² ([`aggregate_lobe_mean`]); the
    /// baseline that shows what the filters buy.
    None,
    /// Isotropic: mean α², widened by the length of the mean normal
    /// ([`aggregate_lobe_toksvig`]). Cheap.
    Toksvig,
    /// Mean of the samples' surface-like SGGX matrices, projected back to an
    /// isotropic GGX lobe ([`aggregate_lobe_sggx`]).
    Sggx,
    /// The same mean matrix, its spread over the mean lobe doubled as
    /// [`aggregate_lobe_sggx`] doubles it, shaded with its anisotropy:
    /// [`crate::sggx::sggx_specular`] instead of an isotropic GGX
    /// ([`crate::stages::sggx_widened`]).
    SggxAniso,
}

/// Pre-filtered attributes of one aggregate, in the format used for shading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aggregate {
    /// The lobe: unit normal and α² of the aggregate's NDF.
    pub lobe: GgxLobe,
    /// Mean diffuse color `base · (1 − metallic)` of the samples.
    pub diffuse_color: Vec3,
    /// Mean specular color F0 of the samples.
    pub specular_color: Vec3,
    /// Mean view depth.
    pub view_depth: f32,
    /// View-space position rebuilt at the pixel centre from `view_depth`.
    pub position: Vec3,
    /// Mean shadow attenuation.
    pub shadow: f32,
    /// Shading model of the aggregate (its cluster's).
    pub model: u32,
    /// Number of samples averaged.
    pub sample_count: u32,
}

/// Where a pixel's centre lies for the position rebuild.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelCentre {
    /// Normalized device coordinates of the pixel centre, +Y up.
    pub ndc: Vec2,
    /// `(tan(fov_x/2), tan(fov_y/2))` of the camera.
    pub tan_half_fov: Vec2,
}

/// Aggregates the samples of `pixel` whose bit in `clusters.mask` equals
/// `which`; `None` when that aggregate is empty (or `which > 1`).
///
/// The seed: "for each GBuffer sample, we reconstruct the shading parameters
/// (in the format used for aggregate shading) ... and we average these":
/// each sample's diffuse color and F0 are computed from its base color,
/// metallic and specular ([`crate::brdf::diffuse_color`],
/// [`crate::brdf::specular_color`]) and those are averaged, so a half-metal,
/// half-dielectric aggregate is shaded with the mean of what its samples
/// reflect, not with the reflectance of a half-metallic material. Every
/// sample covers the same pixel area, so every mean is plain. The NDF
/// follows `mode`; the lobe's α² is in `[MIN_A2, 1]` and its normal is unit,
/// oriented like the mean normal (+Z if the members' normals cancel
/// exactly). This is [`crate::stages::aggregate_samples`], the twin of the
/// aggregation pass, over `GSample`s.
pub fn aggregate(
    pixel: &[GSample],
    clusters: &Clusters,
    which: usize,
    mode: NdfMode,
    centre: PixelCentre,
) -> Option<Aggregate> {
    if which > 1 {
        return None;
    }
    let samples: Vec<StageSample> = pixel.iter().map(StageSample::from).collect();
    let model = clusters.models[which];
    let p =
        aggregate_samples(&samples, clusters.mask, which as u32, model, mode, 1.0, centre.ndc, centre.tan_half_fov)?;
    let sample_count = (0..pixel.len()).filter(|&i| clusters.aggregate_of(i) == which).count() as u32;
    Some(Aggregate {
        lobe: p.lobe,
        diffuse_color: p.diffuse_color,
        specular_color: p.specular_color,
        view_depth: -p.position.z,
        position: p.position,
        shadow: p.shadow,
        model,
        sample_count,
    })
}
