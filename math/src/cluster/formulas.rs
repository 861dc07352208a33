// The formulas of `agaa_math::cluster`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Relative depth difference that counts as one unit of distance: 0.01.
pub const CLUSTER_DEPTH_TOL: F = 0.01;
/// Normal chord `|n_a − n_b|/2 = sin(θ/2)` that counts as one unit:
/// √0.05 = 0.2236068, so one unit is θ = 25.84° (cos θ = 0.9).
pub const CLUSTER_NORMAL_TOL: F = 0.2236068;
/// Distance between samples of different shading models: 2²⁰, above twice
/// the largest compatible distance `1/0.01 + 1/√0.05 = 104.47` (so the
/// triangle inequality holds across models too).
pub const CLUSTER_INCOMPATIBLE: F = 1048576.0;
/// Floor of `max(|z_a|, |z_b|)`: 2⁻¹²⁶, so two zero depths are distance 0.
pub const MIN_CLUSTER_DEPTH: F = 1.0 / 85070591730234615865843651857942052864.0;

/// Distance between two G-buffer samples (module docs for the formula).
///
/// `d = Δz_rel / CLUSTER_DEPTH_TOL + (|n_a − n_b|/2) / CLUSTER_NORMAL_TOL`,
/// `Δz_rel = min(1, |z_a − z_b| / max(|z_a|, |z_b|))`
///
/// A metric (symmetric, zero on itself, triangle inequality): both terms
/// are, and so is their weighted sum. Source: this crate's design, chosen
/// on shading error (`math/tests/all/cluster_study.rs`; the seed states
/// only the goal). Domain: unit normals; the result is in `[0, 104.48]`
/// for the same shading model, [`CLUSTER_INCOMPATIBLE`] otherwise.
/// Non-finite depths saturate the depth term (NaN maps to 0). WGSL twin:
/// `wgsl/cluster.wgsl`. Each term is multiplied by its tolerance's folded reciprocal: lavapipe divides by a constant.
///
/// The registry's error bound holds for `model_a` an integer in [0, 1], `depth_a` in ±[0.1, 1000] (log-uniform, either sign), `normal_a` unit, `model_b` an integer in [0, 1], `depth_b` in ±[0.1, 1000] (log-uniform, either sign), `normal_b` unit, half uniform and half at 1 − cos θ in [1e-14, 2] (log-uniform) from `normal_a`.
#[inline]
pub fn cluster_distance(model_a: u32, depth_a: F, normal_a: V3, model_b: u32, depth_b: F, normal_b: V3) -> F {
    if model_a != model_b {
        return CLUSTER_INCOMPATIBLE;
    }
    let scale = depth_a.abs().max(depth_b.abs()).max(MIN_CLUSTER_DEPTH);
    let dz = saturate((depth_a - depth_b).abs() / scale);
    let dn = saturate(0.5 * (normal_a - normal_b).length());
    dz * (1.0 / CLUSTER_DEPTH_TOL) + dn * (1.0 / CLUSTER_NORMAL_TOL)
}

/// Packs the per-sample aggregate bits and the two shading models.
///
/// Layout in the module docs; `sample_count ≤ 8` gives the 16-bit layout
/// (the seed's R16_UINT), larger counts the 32-bit one. Bits of `mask`
/// past `sample_count` and model bits past the field width are dropped.
/// WGSL twin: `wgsl/cluster.wgsl`.
///
/// The registry's error bound holds for `sample_count` an integer in [1, 16], `mask` an integer in
/// [0, 65535], `model0` an integer in [0, 15], `model1` an integer in [0, 15].
#[inline]
pub fn meta_pack(sample_count: u32, mask: u32, model0: u32, model1: u32) -> u32 {
    let wide = sample_count > 8;
    let mask_bits: u32 = if wide { 16 } else { 8 };
    let model_bits: u32 = if wide { 8 } else { 4 };
    let n = sample_count.min(mask_bits);
    let keep = if n >= 32 { u32::MAX } else { (1u32 << n) - 1 };
    let model_mask = (1u32 << model_bits) - 1;
    (mask & keep) | ((model0 & model_mask) << mask_bits) | ((model1 & model_mask) << (mask_bits + model_bits))
}

/// The aggregate (0 or 1) that sample `sample_index` belongs to in `packed`. WGSL twin: `wgsl/cluster.wgsl`.
///
/// The registry's error bound holds for `packed` an integer in [0, 65535], `sample_index` an
/// integer in [0, 15].
#[inline]
pub fn meta_aggregate(packed: u32, sample_index: u32) -> u32 {
    (packed >> (sample_index & 31)) & 1
}

/// The shading model of aggregate `which` (0 or 1) in `packed`, laid out for `sample_count`.
/// WGSL twin: `wgsl/cluster.wgsl`.
///
/// The registry's error bound holds for `packed` an integer in [0, 4294967295], `sample_count` an
/// integer in [1, 16], `which` an integer in [0, 1].
#[inline]
pub fn meta_model(packed: u32, sample_count: u32, which: u32) -> u32 {
    let wide = sample_count > 8;
    let mask_bits: u32 = if wide { 16 } else { 8 };
    let model_bits: u32 = if wide { 8 } else { 4 };
    (packed >> (mask_bits + model_bits * (which & 1))) & ((1u32 << model_bits) - 1)
}
