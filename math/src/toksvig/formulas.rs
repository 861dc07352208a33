// The formulas of `agaa_math::toksvig`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Lengths within 2⁻²⁰ of 1 count as exactly 1.
///
/// The mean of up to 16 unit f32 normals is only known to ~16 u = 2⁻²⁰
/// of length, so a shortfall below that is rounding, not spread: without
/// the snap, identical samples would widen α² by ~2·2⁻²⁰ ≈ 2e-6, which
/// swamps a mirror's α². Above the snap the formula is used unchanged.
pub const TOKSVIG_LENGTH_SLACK: F = 1.0 / 1048576.0;

/// Toksvig-filtered α² from the sample's α² and the length of the averaged,
/// unnormalized normal.
///
/// `α'² = min(1, (α² L² + (1 − α²)(1 − L)(1 + L)) / L²)`, `L = |N̄|`
///
/// This is `α² + (1 − α²) tan² θ̄` with `cos θ̄ = L` (module docs), with
/// `1 − L²` as `(1 − L)(1 + L)` so that it does not cancel near L = 1. The
/// cap is tested before dividing (`num ≥ L²` returns 1), so L = 0 needs
/// no guard. Properties: L ≥ 1 − 2⁻²⁰ returns α² exactly
/// ([`TOKSVIG_LENGTH_SLACK`]); α'² grows monotonically as L falls and is
/// 1 for L ≤ 1/√2 (a mean angle of 45°, where tan² θ̄ = 1), whatever α²;
/// the final `max` keeps α'² ≥ α² under rounding. Domain: `a2`
/// clamped to `[MIN_A2, 1]`, `normal_length` saturated to `[0, 1]` (NaN
/// maps to 0, the widest lobe). WGSL twin: `wgsl/toksvig.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `normal_length` = 1 − δ, δ in [1e-9, 1] (log-uniform).
#[inline]
pub fn toksvig_a2(a2: F, normal_length: F) -> F {
    let a2 = clamp_a2(a2);
    let len = saturate(normal_length);
    let len = if len >= 1.0 - TOKSVIG_LENGTH_SLACK { 1.0 } else { len };
    let len2 = len * len;
    let num = a2 * len2 + (1.0 - a2) * ((1.0 - len) * (1.0 + len));
    if num >= len2 { 1.0 } else { a2.max(num / len2) }
}
