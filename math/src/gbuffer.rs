//! One supersampled G-buffer sample, laid out byte for byte like WGSL's.
//!
//! `#[repr(C, align(16))]` + bytemuck `Pod` rather than encase: every
//! `vec3<f32>` is followed by an f32 that fills its 16-byte slot, so glam's
//! 12-byte `Vec3` lands at the offsets WGSL's storage layout gives (0, 16,
//! 32), the struct is 64 bytes with no padding bytes, and its alignment is
//! WGSL's 16, so it can sit inside a larger `#[repr(C)]` struct at the offset
//! WGSL gives it. The last word is explicit, private padding: build samples
//! with [`GSample::new`] and the `with_*` methods. `math/tests/all/gbuffer.rs`
//! checks the offsets; `wgsl/tests/all/layout.rs` compares them with naga's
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
    /// Unit shading normal (normal map applied) in view space, the space
    /// of the positions the passes rebuild from depth and of their
    /// lights. Offset 0.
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

/// The two 32-bit RGBA texels one sample occupies in the G-buffer: 32 bytes.
///
/// The fill pass renders them into two `Rgba32Uint` texture-array layers,
/// the one integer format both Mesa adapters render to and read back
/// exactly (the GL backend renders neither `R32Float` nor `Rgba32Float`):
///
/// | word | bits |
/// |---|---|
/// | `surface.x` | view depth, f32 |
/// | `surface.y`, `surface.z` | octahedral normal ([`crate::packing::oct_encode`]), f32 each |
/// | `surface.w` | α², f32 |
/// | `material.x` | base color r, g, b and metallic, unorm8 each |
/// | `material.y` | specular, shadow, unorm16 each |
/// | `material.z` | emissive r, g, f16 each |
/// | `material.w` | emissive b f16 (bits 0..16), shading model (16..24), object id (24..32) |
///
/// (The fields are `surface` and `material`, not `t0`/`t1`: naga_oil
/// rejects struct members whose names end in a digit.)
///
/// Depth, normal and α² keep full f32 precision because clustering and the
/// NDF filters are sensitive to them; the material needs no more than
/// UE4's G-buffer gives it (8 bits of base color).
///
/// WGSL twin: `struct AgaaGTexels` in `wgsl/gbuffer.wgsl`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Pod, Zeroable)]
pub struct GTexels {
    /// Depth, octahedral normal, α².
    pub surface: glam::UVec4,
    /// Material, shadow, emissive, shading model, object id.
    pub material: glam::UVec4,
}

/// Encodes a sample (and the id of the object it belongs to) as the fill
/// pass does, with the same packing functions ([`crate::packing`]), so a
/// G-buffer built on the CPU has the GPU's bits. WGSL twin:
/// `agaa_gbuffer_encode` in `wgsl/gbuffer.wgsl`.
///
/// The registry's error bound holds for `s` a valid G-buffer sample (unit normal, depth in [0.1, 1000]), `object` an integer in [0, 255].
pub fn gbuffer_encode(s: GSample, object: u32) -> GTexels {
    use crate::packing::{f16_bits, oct_encode, unorm_bits};
    let oct = oct_encode(s.normal);
    let t0 = glam::UVec4::new(s.depth.to_bits(), oct.x.to_bits(), oct.y.to_bits(), s.a2_widened.to_bits());
    let b = s.base_color;
    let t1 = glam::UVec4::new(
        unorm_bits(b.x, 8) | unorm_bits(b.y, 8) << 8 | unorm_bits(b.z, 8) << 16 | unorm_bits(s.metallic, 8) << 24,
        unorm_bits(s.specular, 16) | unorm_bits(s.shadow, 16) << 16,
        f16_bits(s.emissive.x) | f16_bits(s.emissive.y) << 16,
        f16_bits(s.emissive.z) | (s.shading_model & 0xff) << 16 | (object & 0xff) << 24,
    );
    GTexels { surface: t0, material: t1 }
}

/// Decodes the two texels of a sample ([`GTexels`]): f32 and f16 fields
/// exactly, unorm fields by [`crate::packing::unorm_value`], the normal by
/// [`crate::packing::oct_decode`]. The object id is [`gbuffer_object`].
/// Each field has its accessor (`gbuffer_depth` ... `gbuffer_emissive`),
/// which the passes call when they need a few fields: the decode is those
/// accessors, so a field reads the same bits everywhere. WGSL twin:
/// `wgsl/gbuffer.wgsl`.
///
/// The registry's error bound holds for `surface` the first texel of a valid sample, `material` the second texel of a valid sample.
pub fn gbuffer_decode(surface: glam::UVec4, material: glam::UVec4) -> GSample {
    use crate::packing::unorm_value;
    let byte = |i: u32| unorm_value((material.x >> (8 * i)) & 0xff, 8);
    let word = |i: u32| unorm_value((material.y >> (16 * i)) & 0xffff, 16);
    GSample::new(
        gbuffer_normal(surface),
        gbuffer_depth(surface),
        gbuffer_a2_widened(surface),
        gbuffer_shading_model(material),
    )
    .with_material(Vec3::new(byte(0), byte(1), byte(2)), byte(3), word(0))
    .with_emissive(gbuffer_emissive(material))
    .with_shadow(word(1))
}

/// A sample's view depth (`surface.x`, f32 bits). WGSL twin:
/// `agaa_gbuffer_depth`.
///
/// The registry's error bound holds for `surface` the first texel of a valid sample.
pub fn gbuffer_depth(surface: glam::UVec4) -> f32 {
    f32::from_bits(surface.x)
}

/// A sample's unit normal, the octahedral code in `surface.y`, `surface.z`
/// decoded by [`crate::packing::oct_decode`]. WGSL twin:
/// `agaa_gbuffer_normal`.
///
/// The registry's error bound holds for `surface` the first texel of a valid sample.
pub fn gbuffer_normal(surface: glam::UVec4) -> Vec3 {
    crate::packing::oct_decode(glam::Vec2::new(f32::from_bits(surface.y), f32::from_bits(surface.z)))
}

/// A sample's widened GGX α² (`surface.w`, f32 bits). WGSL twin:
/// `agaa_gbuffer_a2_widened`.
///
/// The registry's error bound holds for `surface` the first texel of a valid sample.
pub fn gbuffer_a2_widened(surface: glam::UVec4) -> f32 {
    f32::from_bits(surface.w)
}

/// A sample's shading-model id (bits 16..24 of `material.w`). WGSL twin:
/// `agaa_gbuffer_shading_model`.
///
/// The registry's error bound holds for `material` the second texel of a valid sample.
pub fn gbuffer_shading_model(material: glam::UVec4) -> u32 {
    (material.w >> 16) & 0xff
}

/// A sample's HDR emissive radiance: the f16 codes in bits 0..16 and
/// 16..32 of `material.z` and 0..16 of `material.w`, exactly. WGSL twin:
/// `agaa_gbuffer_emissive`.
///
/// The registry's error bound holds for `material` the second texel of a valid sample.
pub fn gbuffer_emissive(material: glam::UVec4) -> Vec3 {
    use crate::packing::f16_value;
    Vec3::new(f16_value(material.z & 0xffff), f16_value(material.z >> 16), f16_value(material.w & 0xffff))
}

/// The emissive's three f16 codes OR-ed together: 0 exactly when every
/// channel is +0, so a pass that finds 0 can skip [`gbuffer_emissive`]
/// (which would add +0) without decoding it. WGSL twin:
/// `agaa_gbuffer_emissive_bits`.
///
/// The registry's error bound holds for `material` the second texel of a valid sample.
pub fn gbuffer_emissive_bits(material: glam::UVec4) -> u32 {
    material.z | (material.w & 0xffff)
}

/// The object id stored with a sample (bits 24..32 of `material.w`).
pub fn gbuffer_object(material: glam::UVec4) -> u32 {
    material.w >> 24
}
