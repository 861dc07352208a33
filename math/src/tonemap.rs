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

crate::twin::twin! {
    /// Largest HDR component accepted: 65024, the largest finite value of the
    /// R11G11B10F format the seed stores lit colors in (the 11-bit channels:
    /// 2¹⁵ · (1 + 63/64); the 10-bit blue channel stops at 64512, which
    /// `pack_r11g11b10` clamps per channel). Inputs are clamped to
    /// `[0, HDR_MAX]`, so `T(c) ≤ 65024/65025` and the inverse stays finite.
    pub const HDR_MAX: F = 65024.0;

    /// Karis' tone map `T(c) = c / (1 + max(c.r, c.g, c.b))`.
    ///
    /// Source: Karis 2014, slide "Resolve". Components are clamped to
    /// `[0, HDR_MAX]` first (NaN maps to 0); the result is in `[0, 1)`.
    /// WGSL twin: `wgsl/tonemap.wgsl`.
    #[inline]
    pub fn tonemap_karis(c: V3) -> V3 {
        let c = V3::new(clamp_nan_lo(c.x, 0.0, HDR_MAX), clamp_nan_lo(c.y, 0.0, HDR_MAX), clamp_nan_lo(c.z, 0.0, HDR_MAX));
        c / (1.0 + c.max_element())
    }

    /// Inverse of [`tonemap_karis`]: `c = T / (1 − max(T))`.
    ///
    /// Components are clamped to `[0, T(HDR_MAX)]` (NaN maps to 0) and the
    /// result to `HDR_MAX` (the f32 rounding of `T(HDR_MAX)` is not exactly
    /// invertible and can land above it), so it is in `[0, HDR_MAX]`. The inverse is ill-conditioned near 1
    /// (κ = 1/(1 − T)). WGSL twin:
    /// `wgsl/tonemap.wgsl`.
    #[inline]
    pub fn tonemap_karis_inv(t: V3) -> V3 {
        let hi = HDR_MAX / (1.0 + HDR_MAX);
        let t = V3::new(clamp_nan_lo(t.x, 0.0, hi), clamp_nan_lo(t.y, 0.0, hi), clamp_nan_lo(t.z, 0.0, hi));
        (t / (1.0 - t.max_element())).min(V3::splat(HDR_MAX))
    }
}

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
