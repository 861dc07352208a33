//! Properties of `agaa_math::tonemap`: range, inverse, and that the
//! tone-mapped resolve tames a firefly.

use agaa_math::tonemap::{HDR_MAX, resolve, tonemap_karis, tonemap_karis_inv};
use glam::Vec3;
use proptest::prelude::*;

proptest! {
    #[test]
    fn inverse_round_trips(c in proptest::array::uniform3(0.0f32..1000.0)) {
        let c = Vec3::from(c);
        let back = tonemap_karis_inv(tonemap_karis(c));
        // κ = 1/(1 − T) = 1 + max(c): the inverse's relative error grows with brightness.
        prop_assert!((back - c).abs().max_element() <= 4.0 * f32::EPSILON * (1.0 + c.max_element()).powi(2));
    }

    #[test]
    fn tone_map_stays_below_one(c in proptest::array::uniform3(any::<f32>())) {
        let t = tonemap_karis(Vec3::from(c));
        prop_assert!(t.is_finite() && t.min_element() >= 0.0 && t.max_element() < 1.0);
        prop_assert!(tonemap_karis_inv(t).max_element() <= HDR_MAX);
    }
}

#[test]
fn resolve_averages_tone_mapped_samples() {
    let firefly = [Vec3::splat(1000.0), Vec3::splat(0.1), Vec3::splat(0.1), Vec3::splat(0.1)];
    let hdr_mean = firefly.iter().sum::<Vec3>() / 4.0;
    let r = resolve(&firefly);
    let want = (tonemap_karis(firefly[0]) + 3.0 * tonemap_karis(firefly[1])) / 4.0;
    assert!(r.abs_diff_eq(want, 1e-7));
    // A tone map of the HDR mean would be almost white; the resolve is not.
    assert!(tonemap_karis(hdr_mean).x > 0.99 && r.x < 0.33);
    assert_eq!(resolve(&[]), Vec3::ZERO);
}

/// Karis' T(c) = c / (1 + max c) and its inverse at hand-evaluated points,
/// and against the closed form in f64 over the HDR range.
#[test]
fn tone_map_and_inverse_are_karis_closed_forms() {
    assert_eq!(tonemap_karis(Vec3::new(1.0, 0.5, 0.0)), Vec3::new(0.5, 0.25, 0.0));
    assert_eq!(tonemap_karis(Vec3::new(3.0, 1.0, 2.0)), Vec3::new(0.75, 0.25, 0.5));
    assert_eq!(tonemap_karis(Vec3::new(0.0, 0.0, 7.0)), Vec3::new(0.0, 0.0, 0.875));
    assert_eq!(tonemap_karis_inv(Vec3::new(0.5, 0.25, 0.0)), Vec3::new(1.0, 0.5, 0.0));
    assert_eq!(tonemap_karis_inv(Vec3::new(0.25, 0.0, 0.75)), Vec3::new(1.0, 0.0, 3.0));
    assert_eq!(tonemap_karis(Vec3::new(1.0e9, 0.0, 0.0)).x, HDR_MAX / (1.0 + HDR_MAX), "clamped at HDR_MAX");
    // Display values past T(HDR_MAX) (1 or more: not a tone-mapped color) are
    // clamped to T(HDR_MAX) = 65024/65025 before inverting: the result is
    // HDR_MAX there and the other channels are scaled by 1/(1 − T(HDR_MAX)) = 65025.
    let back = tonemap_karis_inv(Vec3::new(1.5, 1.0e-3, 0.0));
    assert_eq!(back.x, HDR_MAX);
    assert!((back.y as f64 / 65.025 - 1.0).abs() < 1.0e-3, "{back:?}");
    assert_eq!(tonemap_karis_inv(Vec3::splat(2.0)), Vec3::splat(HDR_MAX));
    let mut x = 0xBADC_0FFEu32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f64 / u32::MAX as f64
    };
    for _ in 0..10_000 {
        let c = Vec3::new(
            (u() * 14.0 - 7.0).exp() as f32,
            (u() * 14.0 - 7.0).exp() as f32,
            (u() * 14.0 - 7.0).exp() as f32,
        );
        let c64 = c.as_dvec3();
        let want = c64 / (1.0 + c64.max_element());
        let got = tonemap_karis(c).as_dvec3();
        assert!((got - want).abs().cmple(want * 2.0 * f32::EPSILON as f64).all(), "T({c:?}) = {got:?}, want {want:?}");
        let t = Vec3::new(u() as f32, u() as f32, u() as f32) * 0.999;
        let t64 = t.as_dvec3();
        let want = t64 / (1.0 - t64.max_element());
        let got = tonemap_karis_inv(t).as_dvec3();
        assert!(
            (got - want).abs().cmple(want * 2.0 * f32::EPSILON as f64).all(),
            "T⁻¹({t:?}) = {got:?}, want {want:?}"
        );
    }
}
