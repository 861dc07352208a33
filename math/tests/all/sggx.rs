//! Properties of `agaa_math::sggx`: surface-like SGGX is GGX, its σ and
//! Smith identities, aggregation of identical lobes, the eigen route.

use agaa_math::brdf::{self, reference as b64};
use agaa_math::sggx::{self, Sggx, reference as s64};
use agaa_math::strategies::{a2, unit_vec3};
use glam::{DVec3, Vec3};
use proptest::prelude::*;

fn d64(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

proptest! {
    /// The identity itself, in f64 where the formula is not limited by f32's
    /// determinant cancellation.
    #[test]
    fn surface_like_sggx_is_ggx(n in unit_vec3(), m in unit_vec3(), a2 in 1.0e-4f64..=1.0) {
        let (n, m) = (d64(n).normalize(), d64(m).normalize());
        let s = s64::sggx_from_normal(n, a2);
        let want = b64::d_ggx(a2, n.dot(m).abs());
        prop_assert!((s64::sggx_d(s, m) / want - 1.0).abs() < 1e-6, "D_SGGX {} D_GGX {want}", s64::sggx_d(s, m));
        let cos = n.dot(m);
        let sigma = (cos * cos + a2 * (1.0 - cos * cos)).sqrt();
        prop_assert!((s64::sggx_sigma(s, m) - sigma).abs() < 1e-12);
    }

    /// In f32 on the domain the registry bounds (α² ≥ 1/16).
    #[test]
    fn surface_like_sggx_is_ggx_in_f32(n in unit_vec3(), m in unit_vec3(), a2 in 0.0625f32..=1.0) {
        let s = sggx::sggx_from_normal(n, a2);
        let want = brdf::d_ggx(a2, n.dot(m).abs());
        let got = sggx::sggx_d(s, m);
        prop_assert!((got / want - 1.0).abs() < 2e-4, "D_SGGX {got} D_GGX {want}");
    }

    #[test]
    fn sigma_gives_ue4_vis_smith(n in unit_vec3(), v in unit_vec3(), l in unit_vec3(), a2 in 1.0e-4f64..=1.0) {
        let (n, v, l) = (d64(n).normalize(), d64(v).normalize(), d64(l).normalize());
        let s = s64::sggx_from_normal(n, a2);
        // The identity holds on the upper hemisphere, where Vis_Smith's dots are not clamped.
        prop_assume!(n.dot(v) >= 0.0 && n.dot(l) >= 0.0);
        let (nv, nl) = (n.dot(v), n.dot(l));
        let vis = 1.0 / ((nv + s64::sggx_sigma(s, v)) * (nl + s64::sggx_sigma(s, l)));
        prop_assert!((vis / b64::vis_smith(a2, nv, nl) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn sggx_specular_of_a_surface_is_ue4_specular(n in unit_vec3(), v in unit_vec3(), l in unit_vec3(), a2 in 1.0e-4f64..=1.0) {
        let (n, v, l) = (d64(n).normalize(), d64(v).normalize(), d64(l).normalize());
        prop_assume!(n.dot(v) >= 0.0 && n.dot(l) >= 0.0);
        let f0 = DVec3::new(0.04, 0.5, 0.9);
        let got = s64::sggx_specular(s64::sggx_from_normal(n, a2), n, v, l, f0);
        let h = b64::half_vector(v, l);
        let want = b64::f_schlick(f0, v.dot(h)) * (b64::d_ggx(a2, n.dot(h)) * b64::vis_smith(a2, n.dot(v), n.dot(l)));
        prop_assert!((got - want).abs().max_element() <= 1e-9 * want.max_element().max(1.0));
    }

    #[test]
    fn aggregating_identical_lobes_returns_the_lobe(n in unit_vec3(), a2 in 1.0e-3f32..=1.0, k in 1usize..16) {
        let one = sggx::sggx_from_normal(n, a2);
        let w = 1.0 / k as f32;
        let s = (0..k).fold(Sggx::default(), |acc, _| sggx::sggx_add(acc, one, w));
        let lobe = sggx::sggx_to_ggx(s, n);
        // Entries of S carry ~kε absolute error: α² is good to that over α².
        let tol = 64.0 * f32::EPSILON / a2;
        prop_assert!((lobe.a2_iso / a2 - 1.0).abs() <= tol.max(1e-5), "α² {} for {a2}", lobe.a2_iso);
        prop_assert!(lobe.normal.dot(n) > 1.0 - 1e-5, "normal {:?} for {n:?}", lobe.normal);
    }

    #[test]
    fn eigen_route_recovers_anisotropic_lobes(n in unit_vec3(), t_hint in unit_vec3(), at in 1.0e-3f64..0.2) {
        let n = d64(n).normalize();
        let t = (d64(t_hint) - n * n.dot(d64(t_hint))).normalize_or(n.any_orthonormal_vector());
        let b = n.cross(t);
        let ab = 3.0 * at;
        let m = |x: DVec3, y: DVec3| at * t.dot(x) * t.dot(y) + ab * b.dot(x) * b.dot(y) + n.dot(x) * n.dot(y);
        let s = s64::Sggx {
            diag: DVec3::new(m(DVec3::X, DVec3::X), m(DVec3::Y, DVec3::Y), m(DVec3::Z, DVec3::Z)),
            off: DVec3::new(m(DVec3::X, DVec3::Y), m(DVec3::X, DVec3::Z), m(DVec3::Y, DVec3::Z)),
        };
        let lobe = s64::sggx_to_ggx_aniso(s, n);
        prop_assert!(lobe.normal.dot(n) > 1.0 - 1e-9);
        prop_assert!(lobe.tangent.dot(t).abs() > 1.0 - 1e-6, "tangent {:?} vs {t:?}", lobe.tangent);
        prop_assert!((lobe.a2_t / at - 1.0).abs() < 1e-9 && (lobe.a2_b / ab - 1.0).abs() < 1e-9);
        let iso = s64::sggx_to_ggx(s, n);
        prop_assert!((iso.a2_iso / (0.5 * (at + ab)) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn eigenvalues_sum_to_the_trace(n0 in unit_vec3(), n1 in unit_vec3(), a in a2(), b in a2()) {
        let s = sggx::sggx_add(sggx::sggx_add(Sggx::default(), sggx::sggx_from_normal(n0, a), 0.5), sggx::sggx_from_normal(n1, b), 0.5);
        let l = sggx::sggx_eigenvalues(s);
        prop_assert!(l.x <= l.y + 1e-6 && l.y <= l.z + 1e-6, "ascending {l:?}");
        let trace = s.diag.x + s.diag.y + s.diag.z;
        prop_assert!((l.x + l.y + l.z - trace).abs() < 1e-5);
    }
}

#[test]
fn eigen_route_is_accurate_for_smooth_isotropic_lobes() {
    // The case the trigonometric formula gets wrong: λ₁ = λ₂ ≪ λ₃.
    let n = Vec3::new(0.48, -0.6, 0.64);
    for a2 in [1.0e-4f32, 1.0e-3, 1.0e-2] {
        let lobe = sggx::sggx_to_ggx(sggx::sggx_from_normal(n, a2), n);
        assert!((lobe.a2_iso / a2 - 1.0).abs() < 16.0 * f32::EPSILON / a2, "α² {} for {a2}", lobe.a2_iso);
    }
}

#[test]
fn degenerate_matrices_have_finite_values() {
    let zero = Sggx::default();
    assert!(sggx::sggx_d(zero, Vec3::Z).is_finite());
    assert!(sggx::sggx_d(zero, Vec3::ZERO).is_finite());
    assert_eq!(sggx::sggx_sigma(zero, Vec3::Z), 0.0);
    let lobe = sggx::sggx_to_ggx(zero, Vec3::ZERO);
    assert_eq!(lobe.normal, Vec3::Z, "S = 0 and a zero hint fall back to +Z");
    assert_eq!(lobe.a2_iso, brdf::MIN_A2);
    // Rank one (a perfect mirror, α² = 0): S = n nᵀ.
    let mirror = Sggx { diag: Vec3::new(0.0, 0.0, 1.0), off: Vec3::ZERO };
    let lobe = sggx::sggx_to_ggx(mirror, Vec3::Z);
    assert_eq!(lobe.normal, Vec3::Z);
    assert!(sggx::sggx_d(mirror, Vec3::Z).is_finite());
    // Two perpendicular mirrors: λ₃ is repeated, the normal is the hint's projection.
    let two = Sggx { diag: Vec3::new(0.5, 0.0, 0.5), off: Vec3::ZERO };
    let hint = Vec3::new(1.0, 0.0, 1.0);
    let lobe = sggx::sggx_to_ggx(two, hint);
    assert!(lobe.normal.abs_diff_eq(hint.normalize(), 1e-6), "{:?}", lobe.normal);
    // Isotropic S = I: every direction is the normal; the hint is kept.
    let iso = Sggx { diag: Vec3::ONE, off: Vec3::ZERO };
    let hint = Vec3::new(0.0, 0.6, 0.8);
    let lobe = sggx::sggx_to_ggx(iso, hint);
    assert!(lobe.normal.abs_diff_eq(hint, 1e-6) && lobe.a2_iso == 1.0);
}
