//! Properties of `agaa_math::view`: the rebuilt position projects back to
//! the pixel centre at the given depth.

use agaa_math::view::view_position;
use glam::{Vec2, Vec4};
use proptest::prelude::*;

proptest! {
    #[test]
    fn position_projects_back_to_its_pixel(x in -1.0f32..1.0, y in -1.0f32..1.0, z in 0.1f32..1000.0, fov in 0.3f32..2.5, aspect in 0.5f32..2.5) {
        let tan_y = (0.5 * fov).tan();
        let p = view_position(Vec2::new(x, y), z, Vec2::new(tan_y * aspect, tan_y));
        prop_assert!((p.z + z).abs() <= f32::EPSILON * z, "view depth");
        let proj = glam::camera::rh::proj::directx::perspective(fov, aspect, 0.01, 10000.0);
        let clip = proj * Vec4::new(p.x, p.y, p.z, 1.0);
        let ndc = Vec2::new(clip.x, clip.y) / clip.w;
        prop_assert!(ndc.abs_diff_eq(Vec2::new(x, y), 1e-5), "ndc {ndc:?} for ({x}, {y})");
    }
}
