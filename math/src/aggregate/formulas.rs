// The formulas of `agaa_math::aggregate`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Plain lobe of an aggregate (NDF mode `none`): the mean normal
/// normalized and the mean α², with no widening for the spread.
///
/// A zero mean normal (opposite samples) gives +Z. The baseline the NDF
/// filters are measured against. WGSL twin: `wgsl/aggregate.wgsl`.
#[inline]
pub fn aggregate_lobe_mean(mean_normal: V3, mean_a2: F) -> GgxLobe {
    GgxLobe { normal: normalize_or(mean_normal, V3::new(0.0, 0.0, 1.0)), a2_iso: clamp_a2(mean_a2) }
}

/// Toksvig lobe of an aggregate: the mean normal normalized, and the mean
/// α² widened by the mean normal's length.
///
/// `n = N̄/|N̄|`, `α² = toksvig_a2(mean α², |N̄|)`. Source: Toksvig 2005
/// applied to an aggregate (Crassin et al. 2016, §5.2), in this crate's
/// slope-variance convention ([`crate::toksvig`]). A zero mean normal
/// (opposite samples) gives +Z and α² = 1. WGSL twin:
/// `wgsl/aggregate.wgsl`.
#[inline]
pub fn aggregate_lobe_toksvig(mean_normal: V3, mean_a2: F) -> GgxLobe {
    GgxLobe {
        normal: normalize_or(mean_normal, V3::new(0.0, 0.0, 1.0)),
        a2_iso: toksvig_a2(mean_a2, mean_normal.length()),
    }
}

/// SGGX lobe of an aggregate: the mean of the samples' surface-like
/// matrices, projected back to GGX, with the spread counted in the same
/// convention as Toksvig's.
///
/// `α² = 2 α̃² − ᾱ²`, `α̃² = (λ₁ + λ₂)/(2λ₃)` ([`crate::sggx::sggx_to_ggx`]),
/// `ᾱ²` the samples' mean α², floored at ᾱ².
///
/// Why the doubling: a surface-like S holds its lobe's α² as tangential
/// eigenvalue, but the normals' spread enters the mean S as their
/// per-axis slope variance σ² (the tangential eigenvalue of the mean is
/// ≈ ᾱ² + σ² over λ₃). In the Beckmann-proxy slope convention of
/// Kaplanyan and Toksvig ([`crate::toksvig`]) a lobe of α² has per-axis
/// variance α²/2, so the mixture's equivalent α² is ᾱ² + 2σ² = 2α̃² − ᾱ².
/// For a single lobe, or identical normals, it returns ᾱ² (α̃² = ᾱ²);
/// `λ_t/λ₃ ≥ ᾱ²` holds exactly (S − ᾱ² I is PSD and λ₃ ≤ 1), the floor
/// only absorbs rounding. On four normals tilted 16.7° at α² = 0.01 it
/// gives 0.101, Toksvig 0.099, the mixture's slope variance 0.100 (Heitz's
/// ratio alone, 0.0554, counts the spread once; `math/tests/all/aggregate.rs`).
/// Normal oriented like the mean normal. Source: Heitz et al. 2015, §5;
/// Crassin et al. 2016, §5.2. WGSL twin: `wgsl/aggregate.wgsl`.
#[inline]
pub fn aggregate_lobe_sggx(s: Sggx, mean_normal: V3, mean_a2: F) -> GgxLobe {
    let lobe = sggx_to_ggx(s, mean_normal);
    let mean = clamp_a2(mean_a2);
    GgxLobe { normal: lobe.normal, a2_iso: clamp_a2((2.0 * lobe.a2_iso - mean).max(mean)) }
}
