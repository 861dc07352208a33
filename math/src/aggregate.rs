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
use crate::sggx::{self, Sggx};
use glam::{Vec2, Vec3};

crate::twin::twin! {
    /// Toksvig lobe of an aggregate: the mean normal normalized, and the mean
    /// α² widened by the mean normal's length.
    ///
    /// `n = N̄/|N̄|`, `α² = toksvig_a2(mean α², |N̄|)`. Source: Toksvig 2005
    /// applied to an aggregate (Crassin et al. 2016, §5.2). A zero mean normal
    /// (opposite samples) gives +Z and α² = 1. WGSL twin: `wgsl/aggregate.wgsl`.
    #[inline]
    pub fn aggregate_lobe_toksvig(mean_normal: V3, mean_a2: F) -> GgxLobe {
        GgxLobe {
            normal: normalize_or(mean_normal, V3::new(0.0, 0.0, 1.0)),
            a2: toksvig_a2(mean_a2, mean_normal.length()),
        }
    }

    /// SGGX lobe of an aggregate: its mean matrix projected back to GGX,
    /// oriented like the mean normal ([`crate::sggx::sggx_to_ggx`]).
    ///
    /// Source: Heitz et al. 2015; Crassin et al. 2016, §5.2. WGSL twin:
    /// `wgsl/aggregate.wgsl`.
    #[inline]
    pub fn aggregate_lobe_sggx(s: Sggx, mean_normal: V3) -> GgxLobe {
        sggx_to_ggx(s, mean_normal)
    }
}

/// How an aggregate's NDF is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NdfMode {
    /// Isotropic: mean α², widened by the length of the mean normal
    /// ([`crate::toksvig::toksvig_a2`]). Cheap.
    Toksvig,
    /// Anisotropic-capable: mean of the samples' surface-like SGGX matrices,
    /// projected back to an isotropic GGX lobe ([`sggx::sggx_to_ggx`]).
    Sggx,
}

/// Pre-filtered attributes of one aggregate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aggregate {
    /// Unit mean normal of the lobe.
    pub normal: Vec3,
    /// GGX α² of the lobe.
    pub a2: f32,
    /// Mean of the samples' SGGX matrices (also filled in Toksvig mode, for
    /// callers that evaluate [`sggx::sggx_specular`] directly).
    pub sggx: Sggx,
    /// Mean base color.
    pub base_color: Vec3,
    /// Mean metallic.
    pub metallic: f32,
    /// Mean UE4 specular.
    pub specular: f32,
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
/// Each attribute is the plain mean over the members (every sample covers
/// the same pixel area). The NDF follows `mode`; the lobe's α² is in
/// `[MIN_A2, 1]` and its normal is unit, oriented like the mean normal (+Z
/// if the members' normals cancel exactly).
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
    let mean3 = |f: fn(&GSample) -> Vec3| members.iter().map(|s| f(s)).sum::<Vec3>() * w;
    let mean1 = |f: fn(&GSample) -> f32| members.iter().map(|s| f(s)).sum::<f32>() * w;
    let mean_normal = mean3(|s| s.normal);
    let mean_a2 = mean1(|s| s.a2);
    let s =
        members.iter().fold(Sggx::default(), |acc, m| sggx::sggx_add(acc, sggx::sggx_from_normal(m.normal, m.a2), w));
    let lobe = match mode {
        NdfMode::Toksvig => aggregate_lobe_toksvig(mean_normal, mean_a2),
        NdfMode::Sggx => aggregate_lobe_sggx(s, mean_normal),
    };
    let view_depth = mean1(|s| s.depth);
    Some(Aggregate {
        normal: lobe.normal,
        a2: lobe.a2,
        sggx: s,
        base_color: mean3(|s| s.base_color),
        metallic: mean1(|s| s.metallic),
        specular: mean1(|s| s.specular),
        view_depth,
        position: crate::view::view_position(centre.ndc, view_depth, centre.tan_half_fov),
        shadow: mean1(|s| s.shadow),
        sample_count: members.len() as u32,
    })
}
