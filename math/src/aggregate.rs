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

use crate::brdf::{diffuse_color, specular_color};
use crate::cluster::Clusters;
use crate::gbuffer::GSample;
use crate::sggx::{self, GgxLobe, Sggx};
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
}

/// Pre-filtered attributes of one aggregate, in the format used for shading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aggregate {
    /// The lobe: unit normal and α² of the aggregate's NDF.
    pub lobe: GgxLobe,
    /// Mean of the samples' SGGX matrices (filled in every mode, for callers
    /// that evaluate [`sggx::sggx_specular`] directly).
    pub sggx: Sggx,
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
/// exactly).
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
    let members: Vec<&GSample> =
        pixel.iter().enumerate().filter(|(i, _)| clusters.aggregate_of(*i) == which).map(|(_, s)| s).collect();
    if members.is_empty() {
        return None;
    }
    let w = 1.0 / members.len() as f32;
    let mean3 = |f: &dyn Fn(&GSample) -> Vec3| members.iter().map(|s| f(s)).sum::<Vec3>() * w;
    let mean1 = |f: fn(&GSample) -> f32| members.iter().map(|s| f(s)).sum::<f32>() * w;
    let mean_normal = mean3(&|s| s.normal);
    let mean_a2 = mean1(|s| s.a2_widened);
    let s = members
        .iter()
        .fold(Sggx::default(), |acc, m| sggx::sggx_add(acc, sggx::sggx_from_normal(m.normal, m.a2_widened), w));
    let lobe = match mode {
        NdfMode::None => aggregate_lobe_mean(mean_normal, mean_a2),
        NdfMode::Toksvig => aggregate_lobe_toksvig(mean_normal, mean_a2),
        NdfMode::Sggx => aggregate_lobe_sggx(s, mean_normal, mean_a2),
    };
    let view_depth = mean1(|s| s.depth);
    Some(Aggregate {
        lobe,
        sggx: s,
        diffuse_color: mean3(&|s| diffuse_color(s.base_color, s.metallic)),
        specular_color: mean3(&|s| specular_color(s.base_color, s.metallic, s.specular)),
        view_depth,
        position: crate::view::view_position(centre.ndc, view_depth, centre.tan_half_fov),
        shadow: mean1(|s| s.shadow),
        sample_count: members.len() as u32,
    })
}
