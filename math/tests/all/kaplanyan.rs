//! Properties of `agaa_math::kaplanyan`: zero curvature is the identity, the
//! quad average, the rectangle clamp, and that variance adds to α², not R.

use agaa_math::brdf::clamp_a2;
use agaa_math::kaplanyan::{
    KAPLANYAN_BOOST, KAPLANYAN_MAX_FOOTPRINT, kaplanyan_a2, kaplanyan_hpp, kaplanyan_rect, quad_mean_step,
};
use agaa_math::strategies::{a2, unit_vec3, unit_vec3_cap};
use glam::{Vec2, Vec3};
use proptest::prelude::*;

proptest! {
    #[test]
    fn zero_curvature_is_the_identity(a2 in a2(), boost in 0.0f32..8.0) {
        prop_assert_eq!(kaplanyan_a2(a2, Vec2::ZERO, boost), clamp_a2(a2));
        prop_assert_eq!(kaplanyan_rect(Vec2::ZERO, Vec2::ZERO, KAPLANYAN_MAX_FOOTPRINT), Vec2::ZERO);
    }

    #[test]
    fn flat_quads_average_to_the_normal(n in unit_vec3(), x in 0u32..4096) {
        prop_assert_eq!(quad_mean_step(n, Vec3::ZERO, x), n);
    }

    /// The seed's listing on a field that is not affine: four arbitrary
    /// normals on one quad, derivatives as `dpdxFine`/`dpdyFine` compute
    /// them (the difference along the quad's row or column, the same in both
    /// pixels). x-step, then the y-derivative *of the x-corrected value*:
    /// every pixel gets the exact mean of the four.
    #[test]
    fn the_four_pixels_of_a_quad_agree_on_the_exact_mean(
        q in proptest::array::uniform4(unit_vec3()), qx in 0u32..2048, qy in 0u32..2048
    ) {
        let at = |i: usize, j: usize| q[2 * j + i];
        let mean = (q[0] + q[1] + q[2] + q[3]) * 0.25;
        let ddx = |j: usize| at(1, j) - at(0, j);
        // n_x at each pixel, then its fine y-derivative.
        let nx = |i: usize, j: usize| quad_mean_step(at(i, j), ddx(j), 2 * qx + i as u32);
        for (i, j) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let ddy_nx = nx(i, 1) - nx(i, 0);
            let got = quad_mean_step(nx(i, j), ddy_nx, 2 * qy + j as u32);
            prop_assert!(got.abs_diff_eq(mean, 4.0 * f32::EPSILON), "pixel ({i}, {j}): {got:?} vs {mean:?}");
        }
        // Independent derivatives of n (the previous form) leave the
        // corners off the mean by ±(mixed difference)/4.
        let mixed = at(1, 1) - at(1, 0) - at(0, 1) + at(0, 0);
        let ddy_n = |i: usize| at(i, 1) - at(i, 0);
        let independent = quad_mean_step(quad_mean_step(at(0, 0), ddx(0), 2 * qx), ddy_n(0), 2 * qy);
        let off = independent - mean;
        prop_assert!(off.abs_diff_eq(mixed * -0.25, 8.0 * f32::EPSILON), "{off:?} vs {:?}", mixed * -0.25);
    }

    #[test]
    fn the_quad_normal_itself_has_zero_slope(n in unit_vec3_cap(0.0), t in unit_vec3()) {
        let hpp = kaplanyan_hpp(n, t, n);
        // Gram-Schmidt of t against n amplifies rounding by 1/|n × t|.
        let sin = n.cross(t).length();
        prop_assume!(sin > 1e-3);
        prop_assert!(hpp.abs().max_element() <= 16.0 * f32::EPSILON / sin, "{hpp:?}");
    }

    #[test]
    fn rect_is_clamped_at_the_footprint(dx in proptest::array::uniform2(-10.0f32..10.0), dy in proptest::array::uniform2(-10.0f32..10.0)) {
        let r = kaplanyan_rect(Vec2::from(dx), Vec2::from(dy), KAPLANYAN_MAX_FOOTPRINT);
        prop_assert!(r.max_element() <= KAPLANYAN_MAX_FOOTPRINT && r.min_element() >= 0.0);
    }

    #[test]
    fn variance_is_added_to_alpha_squared(a2 in 1.0e-4f32..0.5, r in 0.0f32..0.3) {
        let rect = Vec2::new(r, 0.5 * r);
        let v = 2.0 * KAPLANYAN_BOOST * r * r;
        let got = kaplanyan_a2(a2, rect, KAPLANYAN_BOOST);
        prop_assert!((got - (a2 + v).min(1.0)).abs() <= 2.0 * f32::EPSILON * got);
    }
}

#[test]
fn alpha_filtering_widens_smooth_surfaces_more_than_the_listing() {
    // The seed's listing adds v to R² (= α); this crate adds it to α². For a
    // smooth surface the listing's lobe barely widens: the aliasing it misses.
    let (a2, v) = (1.0e-4f32, 0.02f32);
    let listing_a2 = {
        let r = a2.sqrt().sqrt();
        let r2 = (r * r + v).sqrt();
        (r2 * r2) * (r2 * r2)
    };
    let ours = kaplanyan_a2(a2, Vec2::new((v / (2.0 * KAPLANYAN_BOOST)).sqrt(), 0.0), KAPLANYAN_BOOST);
    assert!((ours - (a2 + v)).abs() < 1e-6);
    assert!(ours > listing_a2 && listing_a2 < 1e-3 && ours > 1e-2, "ours {ours} listing {listing_a2}");
}

#[test]
fn degenerate_frames_have_finite_values() {
    // Tangent parallel to the normal, zero normal, quad normal behind the fragment.
    for (n, t, q) in [
        (Vec3::Z, Vec3::Z, Vec3::new(0.1, 0.0, 1.0)),
        (Vec3::ZERO, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, -Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::X),
    ] {
        let hpp = kaplanyan_hpp(n, t, q);
        assert!(hpp.is_finite(), "{n:?} {t:?} {q:?} → {hpp:?}");
    }
    // Quad normal at 90°: the slope is capped by the MIN_HPP_DOT floor.
    let hpp = kaplanyan_hpp(Vec3::Z, Vec3::X, Vec3::X);
    assert_eq!(hpp, Vec2::new(1024.0, 0.0));
    assert_eq!(kaplanyan_rect(Vec2::NAN, Vec2::ZERO, 0.3), Vec2::splat(0.3));
}

/// One quad step moves half the fine derivative, toward the pair's mean:
/// `+∂v/2` in the even pixel, `−∂v/2` in the odd one (parity of the integer
/// coordinate, whatever its size).
#[test]
fn quad_mean_step_moves_half_the_derivative_by_parity() {
    let (v, dv) = (Vec3::new(0.25, -0.5, 1.0), Vec3::new(0.5, 0.25, -1.0));
    assert_eq!(quad_mean_step(v, dv, 0), Vec3::new(0.5, -0.375, 0.5));
    assert_eq!(quad_mean_step(v, dv, 4096), Vec3::new(0.5, -0.375, 0.5));
    assert_eq!(quad_mean_step(v, dv, 1), Vec3::new(0.0, -0.625, 1.5));
    assert_eq!(quad_mean_step(v, dv, u32::MAX), Vec3::new(0.0, -0.625, 1.5));
}

/// The rectangle and the widening at hand-evaluated points.
#[test]
fn rect_and_alpha_at_documented_values() {
    let (dx, dy) = (Vec2::new(0.25, -0.5), Vec2::new(-0.125, 0.0625));
    assert_eq!(kaplanyan_rect(dx, dy, 1.0), Vec2::new(0.1875, 0.28125));
    assert_eq!(kaplanyan_rect(dx, dy, 0.2), Vec2::new(0.1875, 0.2));
    assert_eq!(kaplanyan_rect(dx, dy, -1.0), Vec2::ZERO, "cap floored at 0");
    // α'² = α² + max(2b r.x², 2b r.y²): 0.01 + 2·2·0.1² = 0.05, whichever edge is longer.
    assert!((kaplanyan_a2(0.01, Vec2::new(0.1, 0.05), 2.0) - 0.05).abs() < 1.0e-8);
    assert!((kaplanyan_a2(0.01, Vec2::new(0.05, 0.1), 2.0) - 0.05).abs() < 1.0e-8);
    assert!((kaplanyan_a2(0.01, Vec2::new(0.1, 0.0), 1.0) - 0.03).abs() < 1.0e-8, "boost scales the variance");
    assert_eq!(kaplanyan_a2(0.01, Vec2::new(0.1, 0.1), -1.0), 0.01, "boost floored at 0");
    assert_eq!(kaplanyan_a2(0.9, Vec2::new(0.3, 0.3), 2.0), 1.0, "clamped at 1");
}
