//! The G-buffer sample's byte layout matches WGSL's storage layout.

use agaa_math::gbuffer::{GSAMPLE_SIZE, GSample};
use core::mem::offset_of;

#[test]
fn offsets_follow_wgsl_storage_layout() {
    // WGSL: vec3<f32> has alignment 16 and size 12, so each vec3 starts a
    // 16-byte slot and the f32 after it fills the slot.
    assert_eq!(offset_of!(GSample, normal), 0);
    assert_eq!(offset_of!(GSample, depth), 12);
    assert_eq!(offset_of!(GSample, base_color), 16);
    assert_eq!(offset_of!(GSample, metallic), 28);
    assert_eq!(offset_of!(GSample, emissive), 32);
    assert_eq!(offset_of!(GSample, specular), 44);
    assert_eq!(offset_of!(GSample, a2_widened), 48);
    assert_eq!(offset_of!(GSample, shadow), 52);
    assert_eq!(offset_of!(GSample, shading_model), 56);
    assert_eq!(GSAMPLE_SIZE, 64);
    assert_eq!(GSAMPLE_SIZE % 16, 0, "array stride = size for a 16-aligned struct");
    assert_eq!(core::mem::align_of::<GSample>(), 16, "WGSL's alignment of the struct");
}

#[test]
fn gpu_twins_round_trip_and_zero_their_padding() {
    use agaa_math::sggx::{GgxAniso, GgxLobe, GpuGgxAniso, GpuSggx, Sggx};
    use glam::Vec3;
    let s = Sggx { diag: Vec3::new(1.0, 2.0, 3.0), off: Vec3::new(-0.5, 0.25, 0.125) };
    let g = GpuSggx::from(s);
    assert_eq!(Sggx::from(g), s);
    let words: &[u32] = agaa_math::bytemuck::cast_slice(core::slice::from_ref(&g));
    assert_eq!(words.len(), 8);
    assert_eq!((words[3], words[7]), (0, 0), "padding words are zero");
    assert_eq!(f32::from_bits(words[4]), -0.5, "off starts at byte 16");
    let a = GgxAniso { normal: Vec3::Z, tangent: Vec3::X, a2_t: 0.01, a2_b: 0.04 };
    let ga = GpuGgxAniso::from(a);
    assert_eq!(GgxAniso::from(ga), a);
    let words: &[u32] = agaa_math::bytemuck::cast_slice(core::slice::from_ref(&ga));
    assert_eq!(words.len(), 12);
    assert_eq!((f32::from_bits(words[4]), f32::from_bits(words[7]), f32::from_bits(words[8])), (1.0, 0.01, 0.04));
    let lobe = GgxLobe { normal: Vec3::Y, a2_iso: 0.5 };
    let words: &[u32] = agaa_math::bytemuck::cast_slice(core::slice::from_ref(&lobe));
    assert_eq!(words, &[0.0f32.to_bits(), 1.0f32.to_bits(), 0.0f32.to_bits(), 0.5f32.to_bits()]);
}
