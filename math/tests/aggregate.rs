//! Properties of `agaa_math::aggregate`: identical samples aggregate exactly,
//! the NDF widens with the spread, emissive is left out.

use agaa_math::aggregate::{NdfMode, PixelCentre, aggregate};
use agaa_math::cluster::{ClusterParams, assign_clusters};
use agaa_math::gbuffer::GSample;
use agaa_math::strategies::gsample;
use glam::{Vec2, Vec3};
use proptest::prelude::*;

const CENTRE: PixelCentre = PixelCentre { ndc: Vec2::new(0.25, -0.5), tan_half_fov: Vec2::new(0.7, 0.4) };

proptest! {
    #[test]
    fn identical_samples_aggregate_to_the_sample(s in gsample(1), n in proptest::sample::select(&[1usize, 2, 4, 8, 16][..])) {
        let px = vec![s; n];
        let c = assign_clusters(&px, ClusterParams::default()).unwrap();
        for mode in [NdfMode::Toksvig, NdfMode::Sggx] {
            let a = aggregate(&px, &c, 0, mode, CENTRE).unwrap();
            prop_assert!(aggregate(&px, &c, 1, mode, CENTRE).is_none());
            prop_assert_eq!(a.sample_count, n as u32);
            let tol = 1e-6 * n as f32;
            prop_assert!(a.base_color.abs_diff_eq(s.base_color, tol));
            prop_assert!((a.metallic - s.metallic).abs() <= tol && (a.specular - s.specular).abs() <= tol);
            prop_assert!((a.view_depth / s.depth - 1.0).abs() <= tol && (a.shadow - s.shadow).abs() <= tol);
            prop_assert!(a.normal.dot(s.normal) >= 1.0 - 1e-5);
            // α² exact up to the f32 rounding of the normal's length / of S's entries.
            let a2_tol = match mode { NdfMode::Toksvig => 4e-6 * n as f32 + 1e-6, NdfMode::Sggx => 64.0 * f32::EPSILON / s.a2 };
            prop_assert!((a.a2 - s.a2).abs() <= a2_tol * s.a2.max(1e-3), "{mode:?}: α² {} vs {}", a.a2, s.a2);
        }
    }
}

#[test]
fn diverging_normals_widen_the_lobe_in_both_modes() {
    let s = |n: Vec3| GSample { normal: n.normalize(), depth: 2.0, a2: 0.01, shadow: 1.0, ..Default::default() };
    let px = [
        s(Vec3::new(0.3, 0.0, 1.0)),
        s(Vec3::new(-0.3, 0.0, 1.0)),
        s(Vec3::new(0.0, 0.3, 1.0)),
        s(Vec3::new(0.0, -0.3, 1.0)),
    ];
    let c = assign_clusters(&px, ClusterParams { split_threshold: f32::INFINITY }).unwrap();
    for mode in [NdfMode::Toksvig, NdfMode::Sggx] {
        let a = aggregate(&px, &c, 0, mode, CENTRE).unwrap();
        assert!(a.normal.abs_diff_eq(Vec3::Z, 1e-6), "{mode:?}");
        assert!(a.a2 > 0.05, "{mode:?}: α² {} must exceed the samples' 0.01", a.a2);
    }
}

#[test]
fn position_is_rebuilt_at_the_pixel_centre() {
    let px = [GSample { normal: Vec3::Z, depth: 4.0, a2: 0.1, ..Default::default() }; 4];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    let a = aggregate(&px, &c, 0, NdfMode::Toksvig, CENTRE).unwrap();
    assert!(a.position.abs_diff_eq(Vec3::new(0.25 * 0.7 * 4.0, -0.5 * 0.4 * 4.0, -4.0), 1e-6));
}

#[test]
fn opposite_normals_give_the_widest_toksvig_lobe_and_a_unit_normal() {
    let px = [
        GSample { normal: Vec3::Z, depth: 1.0, a2: 0.01, ..Default::default() },
        GSample { normal: -Vec3::Z, depth: 1.0, a2: 0.01, ..Default::default() },
    ];
    let c = assign_clusters(&px, ClusterParams { split_threshold: f32::INFINITY }).unwrap();
    let a = aggregate(&px, &c, 0, NdfMode::Toksvig, CENTRE).unwrap();
    assert_eq!(a.a2, 1.0);
    assert_eq!(a.normal, Vec3::Z);
    let a = aggregate(&px, &c, 0, NdfMode::Sggx, CENTRE).unwrap();
    assert!((a.normal.length() - 1.0).abs() < 1e-6 && a.a2.is_finite());
}
