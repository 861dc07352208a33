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
///
/// The registry's error bound holds for `mean_normal` of length 1 − δ, δ in [1e-9, 1] (log-uniform), `mean_a2` in [1.0842021724855044e-19, 1] (log-uniform).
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
///
/// The registry's error bound holds for `mean_normal` of length 1 − δ, δ in [1e-9, 1] (log-uniform), `mean_a2` in [1.0842021724855044e-19, 1] (log-uniform).
#[inline]
pub fn aggregate_lobe_toksvig(mean_normal: V3, mean_a2: F) -> GgxLobe {
    GgxLobe {
        normal: normalize_or(mean_normal, V3::new(0.0, 0.0, 1.0)),
        a2_iso: toksvig_a2(mean_a2, mean_normal.length()),
    }
}

/// SGGX lobe of an aggregate: the mean of the samples' surface-like
/// matrices S, read about the mean normal, with the spread counted in the
/// same convention as Toksvig's.
///
/// `n = N̄/|N̄|`, `q = nᵀ S n`, `α̃² = (tr S − q) / (2q)`, `α² = 2 α̃² − ᾱ²`,
/// floored at ᾱ² (`ᾱ²` the samples' mean α²).
///
/// α̃² is the mean of S's two tangential variances about `n`, relative to
/// its normal one: for S's principal axis it is `(λ₁ + λ₂)/(2λ₃)`, Heitz's
/// ratio ([`crate::sggx::sggx_to_ggx`]). The axis is the mean normal rather
/// than the principal eigenvector for two reasons: the lobe is centred where
/// the aggregate's normals are (as Toksvig's, and as the mixture's second
/// moment about N̄ that `math/tests/all/aggregate.rs` fits), and the eigenvector
/// is discontinuous where λ₂ ≈ λ₃ (normals spread in a plane, such as the
/// two sides of a thin post): there rounding flipped it between the GPU and
/// the CPU (a pixel of the passes' test view whose two samples are 92° apart),
/// and no threshold can make a discontinuity agree. It also needs no eigen solver.
///
/// Why the doubling: a surface-like S holds its lobe's α² as tangential
/// eigenvalue, but the normals' spread enters the mean S as their per-axis
/// slope variance σ² (the tangential part of the mean is ≈ ᾱ² + σ² over the
/// normal one). In the Beckmann-proxy slope convention of Kaplanyan and
/// Toksvig ([`crate::toksvig`]) a lobe of α² has per-axis variance α²/2, so
/// the mixture's equivalent α² is ᾱ² + 2σ² = 2α̃² − ᾱ². For a single lobe,
/// or identical normals, it returns ᾱ² (`tr S = 1 + 2ᾱ²` and `q = 1`);
/// `α̃² ≥ ᾱ²` holds exactly (S − ᾱ² I is PSD with trace `1 − ᾱ²`), the floor
/// only absorbs rounding. On four normals tilted 16.7° at α² = 0.01 it gives
/// 0.101, Toksvig 0.099, the mixture's slope variance 0.100 (Heitz's ratio
/// alone, 0.0554, counts the spread once). `q` is floored at `MIN_SGGX_DET`
/// and a zero mean normal gives +Z. Source: Heitz et al. 2015, §5;
/// Crassin et al. 2016, §5.2. WGSL twin: `wgsl/aggregate.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `mean_normal` unit with z ≥ 0.9, `mean_a2` in [1e-8, 1] (log-uniform).
#[inline]
pub fn aggregate_lobe_sggx(s: Sggx, mean_normal: V3, mean_a2: F) -> GgxLobe {
    let n = normalize_or(mean_normal, V3::new(0.0, 0.0, 1.0));
    let q = sggx_quad(s, n).max(MIN_SGGX_DET);
    let trace = s.diag.x + s.diag.y + s.diag.z;
    let mean = clamp_a2(mean_a2);
    GgxLobe { normal: n, a2_iso: clamp_a2(((trace - q) / q - mean).max(mean)) }
}
