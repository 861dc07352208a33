//! Properties of `agaa_math::brdf`: normalization, Smith, the joint
//! approximation's error, Schlick's end values, the metallic workflow.

use agaa_math::brdf::{self, MIN_A2, reference as b64};
use agaa_math::strategies::{a2, color, cosine, unit_vec3};
use approx::assert_relative_eq;
use glam::{DVec3, Vec3};
use proptest::prelude::*;

/// `∫ D(h) (n·h) dω_h` over the hemisphere, by the trapezoid rule.
///
/// With `x = (n·h)²` the integral is `π ∫₀¹ D(√x) dx`; `y = 1 − x` on a
/// logarithmic grid resolves the peak of width ~α² at y = 0.
fn ggx_projected_area(d: impl Fn(f64) -> f64) -> f64 {
    let steps = 40_000;
    let (lo, hi) = (1.0e-16f64.ln(), 0.0f64);
    let mut sum = 0.0;
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=steps {
        let y = (lo + (hi - lo) * i as f64 / steps as f64).exp();
        let f = d((1.0 - y).max(0.0).sqrt());
        if let Some((py, pf)) = prev {
            sum += 0.5 * (f + pf) * (y - py);
        }
        prev = Some((y, f));
    }
    // [0, 1e-16]: D is at its peak 1/(π α²) there.
    sum += d(1.0) * 1.0e-16;
    core::f64::consts::PI * sum
}

proptest! {
    #[test]
    fn d_ggx_is_normalized(a2 in 1.0e-4f32..=1.0) {
        let area = ggx_projected_area(|c| brdf::d_ggx(a2, c as f32) as f64);
        prop_assert!((area - 1.0).abs() < 1.0e-3, "∫D(n·h)dω = {area} for α² = {a2}");
    }

    #[test]
    fn vis_smith_is_smith_g1_product(a2 in a2(), nv in 0.01f32..=1.0, nl in 0.01f32..=1.0) {
        // G1(v) = 2 n·v / (n·v + √(α² + (1 − α²)(n·v)²)), Walter et al. 2007 eq. 34.
        let g1 = |c: f64| 2.0 * c / (c + (a2 as f64 + (1.0 - a2 as f64) * c * c).sqrt());
        let (nv64, nl64) = (nv as f64, nl as f64);
        let want = g1(nv64) * g1(nl64) / (4.0 * nv64 * nl64);
        let got = brdf::vis_smith(a2, nv, nl) as f64;
        prop_assert!((got / want - 1.0).abs() < 1.0e-5, "Vis {got} vs G1·G1/(4 n·v n·l) {want}");
    }

    #[test]
    fn f_schlick_end_values(f0 in color(), vh in cosine()) {
        prop_assert_eq!(brdf::f_schlick(f0, 1.0), f0);
        let grazing = (50.0 * f0.y).clamp(0.0, 1.0);
        prop_assert_eq!(brdf::f_schlick(f0, 0.0), Vec3::splat(grazing));
        let f = brdf::f_schlick(f0, vh);
        for k in 0..3 {
            let (lo, hi) = (f0[k].min(grazing), f0[k].max(grazing));
            prop_assert!(f[k] >= lo - 1e-6 && f[k] <= hi + 1e-6, "F between F0 and F90");
        }
    }

    #[test]
    fn metallic_workflow_ends(base in color(), spec in 0.0f32..=1.0) {
        prop_assert_eq!(brdf::diffuse_color(base, 0.0), base);
        prop_assert_eq!(brdf::diffuse_color(base, 1.0), Vec3::ZERO);
        prop_assert_eq!(brdf::specular_color(base, 1.0, spec), base);
        prop_assert!(brdf::specular_color(base, 0.0, spec).abs_diff_eq(Vec3::splat(0.08 * spec), 1e-7));
    }

    /// Against UE4's model written out in f64 from the papers' forms, not
    /// through this crate's functions: Walter's D, Smith's G1 product,
    /// Schlick with UE4's 2% occlusion, UE4's `saturate(|n·v| + 1e-5)`.
    #[test]
    fn standard_shading_is_lambert_plus_ggx_times_n_dot_l(
        base in color(), a2 in 1.0e-3f32..=1.0, n in unit_vec3(), v in unit_vec3(), l in unit_vec3()
    ) {
        let (dc, sc) = (brdf::diffuse_color(base, 0.3), brdf::specular_color(base, 0.3, 0.5));
        let got = brdf::standard_shading(dc, sc, a2, n, v, l);
        let (n64, v64, l64, a) = (n.as_dvec3(), v.as_dvec3(), l.as_dvec3(), a2 as f64);
        let nl = n64.dot(l64);
        if nl <= 0.0 {
            prop_assert_eq!(got, Vec3::ZERO);
        } else {
            let h = (v64 + l64).normalize_or_zero();
            let nh = n64.dot(h).max(0.0);
            let d = a / (core::f64::consts::PI * (nh * nh * (a - 1.0) + 1.0).powi(2));
            let nv = (n64.dot(v64).abs() + 1e-5).min(1.0);
            let g1 = |c: f64| 2.0 * c / (c + (a + (1.0 - a) * c * c).sqrt());
            let vis = g1(nv) * g1(nl) / (4.0 * nv * nl);
            let f0 = sc.as_dvec3();
            let fc = (1.0 - v64.dot(h).clamp(0.0, 1.0)).powi(5);
            let f = DVec3::splat((50.0 * f0.y).clamp(0.0, 1.0) * fc) + f0 * (1.0 - fc);
            let want = (dc.as_dvec3() / core::f64::consts::PI + f * (d * vis)) * nl;
            let err = (got.as_dvec3() - want).abs().max_element();
            prop_assert!(err <= 1e-4 * want.max_element().max(1.0), "got {got:?} want {want:?}");
        }
    }

}

/// A shading normal facing away from the viewer (normal maps do this) is not
/// black: n·v enters Vis as |n·v| + 1e-5 (UE4), so n·v = −0.5 shades with the
/// visibility of n·v = 0.5; the proptest above checks the general case
/// against the written-out formula.
#[test]
fn back_facing_normals_are_lit_with_the_absolute_cosine() {
    let (n, l) = (Vec3::Z, Vec3::new(0.6, 0.0, 0.8));
    let v = Vec3::new(0.0, 0.8660254, -0.5);
    let got = brdf::standard_shading(Vec3::splat(0.5), Vec3::splat(0.04), 0.25, n, v, l);
    assert!(got.min_element() > 0.0, "{got:?}");
    let h = brdf::half_vector(v, l);
    let vis = brdf::vis_smith(0.25, 0.5 + 1.0e-5, 0.8);
    let want = (Vec3::splat(0.5 / core::f32::consts::PI)
        + brdf::f_schlick(Vec3::splat(0.04), v.dot(h)) * (brdf::d_ggx(0.25, n.dot(h).max(0.0)) * vis))
        * 0.8;
    assert!((got - want).abs().max_element() < 1e-6, "{got:?} vs {want:?}");
}

/// The joint approximation's error against the exact forms, on the grid the
/// doc comment of `vis_smith_joint_approx` quotes.
#[test]
fn vis_smith_joint_approx_error_is_as_documented() {
    let height_correlated = |a2: f64, nv: f64, nl: f64| {
        0.5 / (nl * (nv * nv * (1.0 - a2) + a2).sqrt() + nv * (nl * nl * (1.0 - a2) + a2).sqrt())
    };
    let (mut g_err, mut rel_err, mut rel_err_01) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..=200 {
        let a2 = 10f64.powf(-4.0 + 4.0 * i as f64 / 200.0);
        for j in 0..=200 {
            let nv = j as f64 / 200.0;
            for k in 0..=200 {
                let nl = k as f64 / 200.0;
                let approx = b64::vis_smith_joint_approx(a2, nv, nl);
                g_err = g_err.max(4.0 * nv * nl * (approx - b64::vis_smith(a2, nv, nl)).abs());
                if nv > 0.0 && nl > 0.0 {
                    let r = (approx / height_correlated(a2, nv, nl) - 1.0).abs();
                    rel_err = rel_err.max(r);
                    if nv >= 0.1 && nl >= 0.1 {
                        rel_err_01 = rel_err_01.max(r);
                    }
                }
            }
        }
    }
    assert!(g_err <= 0.223 + 5e-4, "|ΔG| vs separable Smith = {g_err}");
    assert!(rel_err <= 0.29 + 5e-3, "relative error vs height-correlated = {rel_err}");
    assert!(rel_err_01 <= 0.26 + 5e-3, "relative error vs height-correlated, n·v, n·l ≥ 0.1 = {rel_err_01}");
    // And it is an approximation, not a copy: the errors are not zero.
    assert!(g_err > 0.1 && rel_err_01 > 0.1);
}

#[test]
fn d_ggx_documented_values() {
    let pi = core::f32::consts::PI;
    assert_relative_eq!(brdf::d_ggx(1.0, 0.3), 1.0 / pi, max_relative = 2e-7);
    assert_relative_eq!(brdf::d_ggx(0.25, 1.0), 1.0 / (pi * 0.25), max_relative = 2e-7);
    assert_relative_eq!(brdf::d_ggx(0.25, 0.0), 0.25 / pi, max_relative = 2e-7);
    assert_relative_eq!(brdf::d_ggx(0.0, 1.0), 1.0 / (pi * MIN_A2), max_relative = 2e-7);
    // n·h = 1 − 2⁻²⁴ at α² = 10⁻⁶: UE4's form loses d to cancellation, ours does not.
    let (a2, nh) = (1.0e-6f32, 0.99999994f32);
    let exact = b64::d_ggx(a2 as f64, nh as f64);
    assert_relative_eq!(brdf::d_ggx(a2, nh) as f64, exact, max_relative = 1e-6);
    let ue4 = {
        let d = (nh * a2 - nh) * nh + 1.0;
        a2 / (pi * d * d)
    };
    assert!(((ue4 as f64) / exact - 1.0).abs() > 1e-3, "the cancellation this form avoids is real");
}

#[test]
fn vis_documented_values() {
    assert_relative_eq!(brdf::vis_smith(0.5, 0.0, 0.0), 2.0, max_relative = 2e-7);
    assert_relative_eq!(brdf::vis_smith(0.5, 1.0, 1.0), 0.25, max_relative = 2e-7);
    assert_relative_eq!(brdf::vis_smith_joint_approx(0.5, 1.0, 1.0), 0.25, max_relative = 2e-7);
    assert_eq!(brdf::vis_smith_joint_approx(0.5, 0.0, 0.0), 0.5 / brdf::MIN_VIS_DENOM);
    assert!(brdf::vis_smith(0.0, 0.0, 0.0).is_finite());
}

#[test]
fn half_vector_of_opposite_directions_is_zero() {
    assert_eq!(brdf::half_vector(Vec3::Z, -Vec3::Z), Vec3::ZERO);
    let l = Vec3::new(0.6, 0.0, 0.8);
    assert!(brdf::standard_shading(Vec3::ONE, Vec3::ONE, 0.1, Vec3::Z, -l, l).is_finite());
}

/// At a view exactly in the tangent plane (n·v = 0) UE4's bias is all of
/// n·v: Vis takes n·v = +1e-5, not 0 (and not −1e-5 saturated to 0), which
/// for a smooth lobe moves the view factor n·v + √((n·v)²(1 − α²) + α²) by
/// 0.1% at α² = 10⁻⁴.
#[test]
fn a_grazing_view_is_shaded_with_n_dot_v_of_the_bias() {
    let (n, v) = (Vec3::Z, Vec3::X);
    let l = Vec3::new(-0.6, 0.0, 0.8);
    let a2 = 1.0e-4f32;
    let got = brdf::standard_shading(Vec3::ZERO, Vec3::ONE, a2, n, v, l);
    let h = brdf::half_vector(v, l);
    let want = brdf::d_ggx_vec(a2, n, h) * brdf::vis_smith(a2, 1.0e-5, 0.8) * 0.8;
    let unbiased = brdf::d_ggx_vec(a2, n, h) * brdf::vis_smith(a2, 0.0, 0.8) * 0.8;
    assert!((got.x / want - 1.0).abs() < 1.0e-5, "{got:?} vs {want}");
    assert!((unbiased / want - 1.0).abs() > 5.0e-4, "the bias is visible here");
}
