//! Oracles of `agaa_math::material`: the tangent-space normal against a
//! rotation built another way (a quaternion's frame, in f64), α² against
//! Toksvig's and Kaplanyan's closed forms evaluated directly, and the
//! sample's fields against its inputs.

use agaa_math::brdf::MIN_A2;
use agaa_math::material::{material_a2, material_normal, material_sample};
use glam::{DQuat, DVec3, Vec2, Vec3};
use proptest::prelude::*;

/// A right-handed frame (N, T, B = N × T) as a rotation of (+Z, +X, +Y):
/// drawn as an axis and an angle, so nothing of `material_normal`'s
/// Gram-Schmidt or cross product builds it.
fn frame(axis: [f64; 3], angle: f64) -> (DQuat, DVec3, DVec3) {
    let axis = DVec3::from_array(axis).try_normalize().unwrap_or(DVec3::Z);
    let q = DQuat::from_axis_angle(axis, angle);
    (q, q * DVec3::Z, q * DVec3::X)
}

fn close(got: Vec3, want: DVec3, tol: f64) -> bool {
    (got.as_dvec3() - want).abs().max_element() <= tol
}

proptest! {
    /// The map's value m lands at q·normalize(m) for the frame's rotation
    /// q, and at q·normalize(m.x, −m.y, m.z) for a negative sign; the same
    /// from a short interpolated normal, a tangent with a component along
    /// the normal (Gram-Schmidt removes it) and a filtered (short) m.
    #[test]
    fn material_normal_is_the_map_value_rotated_into_the_tangent_frame(
        axis in proptest::array::uniform3(-1.0f64..1.0), angle in -3.1f64..3.1,
        m in proptest::array::uniform3(-1.0f64..1.0), mz in 0.2f64..1.0,
        along in -0.5f64..0.5, shrink in 0.3f64..1.0,
    ) {
        let (q, n, t) = frame(axis, angle);
        let m = DVec3::new(m[0], m[1], mz);
        for (sign, flip) in [(1.0f32, 1.0), (-1.0, -1.0), (0.0, 1.0), (f32::NAN, 1.0)] {
            let want = q * DVec3::new(m.x, flip * m.y, m.z).normalize();
            let got = material_normal(n.as_vec3(), t.as_vec3(), sign, m.as_vec3());
            prop_assert!(close(got, want, 2.0e-6), "sign {sign}: {got} against {want}");
            let skewed = material_normal((n * shrink).as_vec3(), (t + n * along).as_vec3(), sign, (m * shrink).as_vec3());
            prop_assert!(close(skewed, want, 4.0e-6), "sign {sign}, skewed: {skewed} against {want}");
        }
    }

    /// α² = R⁴, then Toksvig's α² + (1 − α²) tan² θ̄ with cos θ̄ = L (1 at
    /// L ≤ 1/√2), then Kaplanyan's + 2b max(r)², clamped to [MIN_A2, 1].
    #[test]
    fn material_a2_is_r_to_the_fourth_widened_by_the_closed_forms(
        r in 0.0f64..1.0, l in 0.6f64..1.0, rect in proptest::array::uniform2(0.0f64..0.3), boost in 0.0f64..4.0,
    ) {
        let (r, l) = (r as f32 as f64, l as f32 as f64);
        let rect = Vec2::from_array(rect.map(|x| x as f32));
        let boost = boost as f32 as f64;
        let base = r.powi(4).clamp(MIN_A2 as f64, 1.0);
        let tan2 = (1.0 - l * l) / (l * l);
        let toksvig = if l * l <= 0.5 { 1.0 } else { (base + (1.0 - base) * tan2).min(1.0) };
        let widened = (toksvig + 2.0 * boost * (rect.x as f64).max(rect.y as f64).powi(2)).clamp(MIN_A2 as f64, 1.0);
        let got = material_a2(r as f32, l as f32, rect, boost as f32) as f64;
        prop_assert!((got - widened).abs() <= 4.0e-6 * widened, "{got} against {widened}");
        let unfiltered = material_a2(r as f32, 1.0, Vec2::ZERO, boost as f32) as f64;
        prop_assert!((unfiltered - base).abs() <= 3.0e-7 * base, "{unfiltered} against R⁴ {base}");
    }

    /// Every field a fill gives is the sample's as given; the normal is the
    /// frame's rotation of m and α² is R⁴ (no filter).
    #[test]
    fn material_sample_holds_the_material_the_frames_normal_and_r_to_the_fourth(
        axis in proptest::array::uniform3(-1.0f64..1.0), angle in -3.1f64..3.1,
        m in proptest::array::uniform3(-1.0f64..1.0), r in 0.05f32..1.0,
        base in proptest::array::uniform3(0.0f32..1.0), metallic in 0.0f32..1.0, specular in 0.0f32..1.0,
        emissive in proptest::array::uniform3(0.0f32..100.0), depth in 0.1f32..1000.0, shadow in 0.0f32..1.0, model in 0u32..3,
    ) {
        let (q, n, t) = frame(axis, angle);
        let m = DVec3::new(m[0], m[1], 0.5);
        let (base, emissive) = (Vec3::from_array(base), Vec3::from_array(emissive));
        let s = material_sample(base, metallic, r, specular, emissive, m.as_vec3(), n.as_vec3(), t.as_vec3(), -1.0, depth, shadow, model);
        prop_assert_eq!(
            (s.base_color, s.metallic, s.specular, s.emissive, s.depth, s.shadow, s.shading_model),
            (base, metallic, specular, emissive, depth, shadow, model)
        );
        let want = q * DVec3::new(m.x, -m.y, m.z).normalize();
        prop_assert!(close(s.normal, want, 2.0e-6), "{} against {want}", s.normal);
        let r4 = (r as f64).powi(4);
        prop_assert!((s.a2_widened as f64 - r4).abs() <= 3.0e-7 * r4, "{} against {r4}", s.a2_widened);
    }
}

#[test]
fn material_normal_guards_give_the_documented_fallbacks() {
    // A zero normal is +Z; a tangent along the normal is replaced by a
    // perpendicular one; a zero map value is the normal.
    let m = Vec3::new(0.6, 0.0, 0.8);
    let zero_normal = material_normal(Vec3::ZERO, Vec3::X, 1.0, m);
    assert!((zero_normal - m).abs().max_element() < 1.0e-6, "{zero_normal}");
    let parallel = material_normal(Vec3::Z, Vec3::Z, 1.0, m);
    assert!((parallel.length() - 1.0).abs() < 1.0e-6 && (parallel.z - 0.8).abs() < 1.0e-6, "{parallel}");
    let n = Vec3::new(0.0, 0.6, 0.8);
    assert_eq!(material_normal(n, Vec3::X, 1.0, Vec3::ZERO), n);
    // Roughness outside [0, 1] saturates; NaN is the smoothest lobe.
    assert_eq!(material_a2(2.0, 1.0, Vec2::ZERO, 0.0), 1.0);
    assert_eq!(material_a2(-1.0, 1.0, Vec2::ZERO, 0.0), MIN_A2);
    assert_eq!(material_a2(f32::NAN, 1.0, Vec2::ZERO, 0.0), MIN_A2);
    // Past 45° of mean spread Toksvig's lobe is the widest.
    assert_eq!(material_a2(0.1, 0.7, Vec2::ZERO, 0.0), 1.0);
}

#[test]
fn the_hard_cases_keep_and_flip_the_bitangent() {
    // The sign's branch (negative flips B) on both sides in each function's
    // hard cases, which every target runs: the sign is slot 6 of
    // material_normal's row and slot 18 of material_sample's.
    for (name, slot) in [("material_normal", 6), ("material_sample", 18)] {
        let e = agaa_math::registry::registry().iter().find(|e| e.name == name).unwrap();
        let signs: Vec<f64> = e.hard_cases.iter().map(|row| row[slot]).collect();
        assert!(signs.iter().any(|&s| s < 0.0) && signs.iter().any(|&s| s >= 0.0), "{name}: signs {signs:?}");
    }
}
