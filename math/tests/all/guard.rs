//! Properties of `agaa_math::guard`: the orthonormal tangent and the
//! guarded normalization.

use agaa_math::guard::{normalize_or, orthonormal_tangent, pow5};
use agaa_math::strategies::{hard_f32, unit_vec3};
use glam::Vec3;
use proptest::prelude::*;

proptest! {
    #[test]
    fn tangent_is_unit_and_orthogonal(n in unit_vec3()) {
        let t = orthonormal_tangent(n);
        prop_assert!((t.length() - 1.0).abs() < 4.0 * f32::EPSILON, "|t| = {}", t.length());
        prop_assert!(t.dot(n).abs() < 4.0 * f32::EPSILON, "t·n = {}", t.dot(n));
    }

    #[test]
    fn normalize_or_is_unit_or_the_fallback(x in hard_f32(), y in hard_f32(), z in hard_f32()) {
        let v = Vec3::new(x, y, z);
        let n = normalize_or(v, Vec3::X);
        let l2 = v.length_squared();
        if l2 >= f32::MIN_POSITIVE && l2.is_finite() {
            prop_assert!((n.length() - 1.0).abs() < 4.0 * f32::EPSILON);
        } else if l2 < f32::MIN_POSITIVE {
            prop_assert_eq!(n, Vec3::X);
        }
    }

    #[test]
    fn pow5_is_x_to_the_fifth(x in 0.0f32..=1.0) {
        let want = (x as f64).powi(5);
        prop_assert!((pow5(x) as f64 - want).abs() <= 4.0 * f32::EPSILON as f64 * want);
    }
}
