// The formulas of `agaa_math::light`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Offset of the inverse-square law's denominator: 10⁻⁴ m², i.e. 1 cm².
///
/// UE4 writes `1 / (d² + 1)` with distances in its unit, the centimetre;
/// in metres that `+1` is 10⁻⁴. It keeps the falloff finite at the light
/// (≤ 10⁴) and changes it by less than a hundredth beyond 10 cm (10⁻⁴ against
/// d² ≥ 10⁻²).
pub const LIGHT_MIN_DIST2: F = 1.0e-4;

/// Illuminance factor of a point light at squared distance `dist2`:
/// `saturate(1 − (d²/r²)²)² / (d² + 10⁻⁴)`.
///
/// Source: UE4 `DeferredLightingCommon.ush` (inverse-squared falloff times
/// the radius window `Square(saturate(1 − Square(d² · invR²)))`), Karis
/// 2013, "Real Shading in Unreal Engine 4", eq. 9. The window reaches 0
/// exactly at d = r, so a light culled beyond its radius contributes
/// exactly nothing. `1 − x²` is written `(1 − x)(1 + x)`: exact subtraction
/// near the window's edge (Sterbenz), where the falloff is ill-conditioned
/// anyway (relative condition ≈ 8x²/(1 − x²) in d²). Domain: `dist2 ≥ 0` and `inv_radius ≥ 0` (negative or
/// NaN `dist2` is taken as 0); the result is in `[0, 10⁴]`. WGSL twin:
/// `wgsl/light.wgsl`.
///
/// The registry's error bound holds for `dist2` in [1e-6, 10000] (log-uniform), `inv_radius` in [0.001, 10] (log-uniform).
#[inline]
pub fn light_falloff(dist2: F, inv_radius: F) -> F {
    let d2 = dist2.max(0.0);
    let x = d2 * (inv_radius * inv_radius);
    let window = saturate((1.0 - x) * (1.0 + x));
    window * window / (d2 + LIGHT_MIN_DIST2)
}
