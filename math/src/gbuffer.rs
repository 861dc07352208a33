//! One supersampled G-buffer sample, laid out byte for byte like WGSL's.
//!
//! `#[repr(C)]` + bytemuck `Pod` rather than encase: every `vec3<f32>` is
//! followed by an f32 that fills its 16-byte slot, so glam's 12-byte `Vec3`
//! lands at the offsets WGSL's storage layout gives (0, 16, 32) with no
//! padding bytes and the struct is 64 bytes, a multiple of its WGSL
//! alignment 16. `tests` check the offsets; naga checks the WGSL side.
//!
//! WGSL twin: `struct GSample` in `wgsl/gbuffer.wgsl`.

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// One G-buffer sample, as the fill pass writes it and the clustering,
/// aggregation and lighting passes read it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default, Pod, Zeroable)]
pub struct GSample {
    /// Unit world-space shading normal (normal map applied). Offset 0.
    pub normal: Vec3,
    /// Positive view-space depth. Offset 12.
    pub depth: f32,
    /// Linear base color. Offset 16.
    pub base_color: Vec3,
    /// Metallic in `[0, 1]`. Offset 28.
    pub metallic: f32,
    /// Linear HDR emissive radiance; stays per sample. Offset 32.
    pub emissive: Vec3,
    /// UE4 specular in `[0, 1]` (0.5 gives F0 = 0.04). Offset 44.
    pub specular: f32,
    /// GGX α², already widened at sample level (Toksvig, Kaplanyan). Offset 48.
    pub a2: f32,
    /// Shadow attenuation of the shadowed light in `[0, 1]` (1 = lit). Offset 52.
    pub shadow: f32,
    /// Shading-model id, `< MAX_SHADING_MODELS16`. Offset 56.
    pub shading_model: u32,
    /// Explicit padding to the WGSL size of 64. Offset 60.
    pub _pad: u32,
}

/// Size of [`GSample`] in bytes, equal to WGSL's `SizeOf(GSample)`.
pub const GSAMPLE_SIZE: usize = core::mem::size_of::<GSample>();
