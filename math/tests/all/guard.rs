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

/// normalize_or against glam's f64 normalization, and exactly at the
/// MIN_LEN2 threshold: |v|² = 2⁻¹²⁶ normalizes, one ULP less falls back.
#[test]
fn normalize_or_is_the_f64_direction_down_to_min_len2() {
    let mut x = 0x2545_F491u32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f32 / u32::MAX as f32 * 2.0 - 1.0
    };
    for _ in 0..10_000 {
        let v = Vec3::new(u(), u(), u()) * 10f32.powi((u() * 15.0) as i32); // |v|² within f32 range
        let want = v.as_dvec3().normalize();
        let got = normalize_or(v, Vec3::X).as_dvec3();
        assert!((got - want).abs().max_element() <= 4.0 * f32::EPSILON as f64, "{v:?}");
    }
    let edge = 2f32.powi(-63); // |v|² = 2⁻¹²⁶ = MIN_LEN2
    assert_eq!(normalize_or(Vec3::new(edge, 0.0, 0.0), Vec3::Y), Vec3::X);
    let below = f32::from_bits(edge.to_bits() - 1);
    assert_eq!(normalize_or(Vec3::new(below, 0.0, 0.0), Vec3::Y), Vec3::Y);
}

/// Duff et al. 2017, Listing 3, at the axes (hand-evaluated): s = sign(n.z)
/// with sign(0) = +1.
#[test]
fn orthonormal_tangent_at_the_axes_is_duffs_listing() {
    assert_eq!(orthonormal_tangent(Vec3::Z), Vec3::X);
    assert_eq!(orthonormal_tangent(-Vec3::Z), Vec3::X);
    assert_eq!(orthonormal_tangent(Vec3::X), Vec3::new(0.0, 0.0, -1.0));
    assert_eq!(orthonormal_tangent(Vec3::Y), Vec3::X);
    assert_eq!(orthonormal_tangent(-Vec3::X), Vec3::new(0.0, 0.0, 1.0));
    // n = (0.6, 0, −0.8): s = −1, a = −1/(−1 − 0.8) = 1/1.8, t = (1 − 0.36/1.8, 0, 0.6).
    let t = orthonormal_tangent(Vec3::new(0.6, 0.0, -0.8));
    assert!(t.abs_diff_eq(Vec3::new(0.8, 0.0, 0.6), 1.0e-7), "{t:?}");
}
