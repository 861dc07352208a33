//! One supersampled G-buffer sample, laid out byte for byte like WGSL's.
//!
//! `#[repr(C, align(16))]` + bytemuck `Pod` rather than encase: every
//! `vec3<f32>` is followed by an f32 that fills its 16-byte slot, so glam's
//! 12-byte `Vec3` lands at the offsets WGSL's storage layout gives (0, 16,
//! 32), the struct is 64 bytes with no padding bytes, and its alignment is
//! WGSL's 16, so it can sit inside a larger `#[repr(C)]` struct at the offset
//! WGSL gives it. The last word is explicit, private padding: build samples
//! with [`GSample::new`] and the `with_*` methods. `math/tests/all/gbuffer.rs`
//! checks the offsets; `wgsl/tests/layout.rs` compares them with naga's
//! layout of the WGSL struct.
//!
//! WGSL twin: `struct AgaaGSample` in `wgsl/gbuffer.wgsl`.

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// One G-buffer sample, as the fill pass writes it (decoded) and the
/// clustering, aggregation and lighting passes read it.
#[repr(C, align(16))]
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
    /// (`a2_widened`, not `a2`: naga_oil rejects struct members whose names
    /// end in a digit.)
    pub a2_widened: f32,
    /// Shadow attenuation of the shadowed light in `[0, 1]` (1 = lit). Offset 52.
    pub shadow: f32,
    /// Shading-model id, `< MAX_SHADING_MODELS16`. Offset 56.
    pub shading_model: u32,
    /// Padding to the WGSL size of 64. Offset 60.
    _pad: u32,
}

impl GSample {
    /// A lit, black, dielectric sample (UE4's default specular 0.5) of the
    /// given geometry, α² and shading model; no emissive.
    pub const fn new(normal: Vec3, depth: f32, a2_widened: f32, shading_model: u32) -> GSample {
        GSample {
            normal,
            depth,
            base_color: Vec3::ZERO,
            metallic: 0.0,
            emissive: Vec3::ZERO,
            specular: 0.5,
            a2_widened,
            shadow: 1.0,
            shading_model,
            _pad: 0,
        }
    }

    /// The same sample with the metallic-workflow material `base_color`,
    /// `metallic`, `specular`.
    pub const fn with_material(mut self, base_color: Vec3, metallic: f32, specular: f32) -> GSample {
        self.base_color = base_color;
        self.metallic = metallic;
        self.specular = specular;
        self
    }

    /// The same sample with HDR emissive radiance `emissive`.
    pub const fn with_emissive(mut self, emissive: Vec3) -> GSample {
        self.emissive = emissive;
        self
    }

    /// The same sample with shadow attenuation `shadow`.
    pub const fn with_shadow(mut self, shadow: f32) -> GSample {
        self.shadow = shadow;
        self
    }
}

/// Size of [`GSample`] in bytes, equal to WGSL's `SizeOf(AgaaGSample)`.
pub const GSAMPLE_SIZE: usize = core::mem::size_of::<GSample>();
