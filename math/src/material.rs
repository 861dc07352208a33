//! A metallic-roughness material (glTF 2.0's, UE4's default lit) sampled
//! in a G-buffer fill, to the [`GSample`] the fill encodes.
//!
//! What a fill computes per sample, in the order it runs:
//!
//! 1. the material's values at the sample, sampled by the renderer: linear
//!    base color and emissive (sRGB textures read through `*Srgb` views),
//!    metallic, perceptual roughness R, and the normal map's tangent-space
//!    value decoded to `[−1, 1]` with its scale on x and y;
//! 2. [`material_normal`]: that value in the surface's tangent frame
//!    (geometric normal, tangent and bitangent sign, in view space);
//! 3. [`material_a2`]: `α² = R⁴`, optionally widened by the sample-level
//!    filters (Toksvig from the filtered normal's length, Kaplanyan from
//!    the curvature's filtering rectangle);
//! 4. [`material_sample`]: the sample itself, unfiltered (the documented
//!    default; a fill that filters replaces its `a2_widened` with
//!    [`material_a2`] of its filter's inputs).
//!
//! WGSL twin: `wgsl/material.wgsl` (`agaa_material_normal`,
//! `agaa_material_a2`, `agaa_material_sample`), composed after the
//! `gbuffer`, `toksvig` and `kaplanyan` modules it calls.

use crate::gbuffer::GSample;
use glam::{Vec2, Vec3};

use crate::twin::prelude32 as precision;

#[path = "material/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("material/formulas.rs");

/// The G-buffer sample of a metallic-roughness material at one sample,
/// with no sample-level filter.
///
/// The fields the sample takes as given: `base_color` (linear), `metallic`,
/// `specular` (UE4's; glTF's materials have 0.5, F0 = 0.04), `emissive`
/// (linear HDR), `depth` (positive view depth), `shadow` (the sun's
/// visibility in `[0, 1]`) and `shading_model`; the encode's unorm fields
/// saturate them. The shading normal is [`material_normal`] of
/// `tangent_normal` in the frame of `normal`, `tangent` and `sign` (view
/// space: the space of the lights); α² is [`material_a2`]`(roughness, 1,
/// 0, 0)`, `clamp_a2(R⁴)`. WGSL twin: `wgsl/material.wgsl`.
///
/// The registry's error bound holds for `base_color` in [0, 1], `metallic` in [0, 1], `roughness` in [0, 1], `specular` in [0, 1], `emissive` in [0, 100], `tangent_normal` unit with z ≥ 0.5, `normal` unit with z ≥ 0.8, `tangent` unit with |z| ≤ 0.2, `sign` in [-1, 1], `depth` in [0.1, 1000] (log-uniform), `shadow` in [0, 1], `shading_model` an integer in [0, 2].
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn material_sample(
    base_color: Vec3,
    metallic: f32,
    roughness: f32,
    specular: f32,
    emissive: Vec3,
    tangent_normal: Vec3,
    normal: Vec3,
    tangent: Vec3,
    sign: f32,
    depth: f32,
    shadow: f32,
    shading_model: u32,
) -> GSample {
    let n = material_normal(normal, tangent, sign, tangent_normal);
    GSample::new(n, depth, material_a2(roughness, 1.0, Vec2::ZERO, 0.0), shading_model)
        .with_material(base_color, metallic, specular)
        .with_emissive(emissive)
        .with_shadow(shadow)
}
