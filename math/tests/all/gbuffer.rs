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
