//! Oracles for `agaa_math::brdf`: each term against its closed form written
//! out here in f64, in a form other than the crate's (Walter's D from the
//! angle, Schlick by `powi(5)`, the joint approximation expanded, UE4's
//! metallic workflow as a lerp), so a mistake in a formula, which its f64
//! twin copies, shows up.

use super::support::{SplitMix, sphere_integral};
use agaa_math::brdf::{self, MIN_A2};
use glam::{DVec3, Vec3};

const EPS: f64 = f32::EPSILON as f64;

/// Walter et al. 2007, eq. 33, from the angle θ between n and h:
/// `D = α² / (π (sin²θ + α² cos²θ)²)`.
fn walter_d(a2: f64, theta: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    a2 / (core::f64::consts::PI * (s * s + a2 * c * c).powi(2))
}

#[test]
fn fd_lambert_reflects_its_color_over_the_hemisphere() {
    // ∫ (c/π) cos θ dω = c: the white furnace of the diffuse term.
    let c = Vec3::new(0.25, 0.5, 1.0);
    let fd = brdf::fd_lambert(c).as_dvec3();
    let albedo = DVec3::new(
        sphere_integral(DVec3::Z, 0.0, 1.0, 16, 4, |w| fd.x * w.z),
        sphere_integral(DVec3::Z, 0.0, 1.0, 16, 4, |w| fd.y * w.z),
        sphere_integral(DVec3::Z, 0.0, 1.0, 16, 4, |w| fd.z * w.z),
    );
    assert!((albedo - c.as_dvec3()).abs().max_element() < 2.0 * EPS, "{albedo:?}");
}

#[test]
fn clamp_a2_keeps_the_documented_range() {
    // MIN_A2 = 2⁻⁶³ from its exponent bits: (127 − 63) << 23.
    assert_eq!(MIN_A2.to_bits(), (127 - 63) << 23);
    for x in [MIN_A2, 1.0e-6, 0.04, 0.5, 1.0] {
        assert_eq!(brdf::clamp_a2(x), x);
    }
    for (x, want) in [(0.0, MIN_A2), (-3.0, MIN_A2), (1.0e-30, MIN_A2), (1.5, 1.0), (f32::NAN, MIN_A2)] {
        assert_eq!(brdf::clamp_a2(x), want, "clamp_a2({x})");
    }
}

#[test]
fn d_ggx_is_walters_closed_form() {
    let mut rng = SplitMix(0xD66);
    for _ in 0..20_000 {
        let a2 = rng.log_range(1.0e-4, 1.0) as f32;
        let c = rng.range(0.0, 1.0) as f32;
        let theta = (c as f64).acos();
        let want = walter_d(a2 as f64, theta);
        let got = brdf::d_ggx(a2, c) as f64;
        // D of the given cosine: the registry's 8 ULP (ULP ≤ ε relative); acos
        // and sin_cos in f64 add ~1e-16 relative to sin²θ and cos²θ.
        let tol = 8.0 * EPS;
        assert!((got / want - 1.0).abs() <= tol, "d_ggx({a2}, {c}) = {got}, Walter {want}");
    }
    // Documented values: the peak 1/(πα²), grazing α²/π, and the clamp below MIN_A2.
    let pi = core::f64::consts::PI;
    assert!((brdf::d_ggx(0.25, 1.0) as f64 * pi * 0.25 - 1.0).abs() < 2.0 * EPS);
    assert!((brdf::d_ggx(0.25, 0.0) as f64 * pi / 0.25 - 1.0).abs() < 2.0 * EPS);
    assert_eq!(brdf::d_ggx(0.5, -0.3), brdf::d_ggx(0.5, 0.0), "n·h saturated at 0");
    assert_eq!(brdf::d_ggx(0.5, 1.7), brdf::d_ggx(0.5, 1.0), "n·h saturated at 1");
}

/// d_ggx_vec against Walter's D at the exact angle between the f32 vectors
/// (atan2 of |n × h| and n·h in f64): no cosine is rounded, so the bound is
/// the crate's, not the cosine's conditioning.
#[test]
fn d_ggx_vec_is_walters_d_at_the_angle_of_its_vectors() {
    let mut rng = SplitMix(0xD6_6EC);
    for i in 0..20_000 {
        let a2 = rng.log_range(1.0e-4, 1.0);
        let n = rng.unit();
        let t = n.any_orthonormal_vector();
        let phi = rng.range(0.0, core::f64::consts::TAU);
        let t = t * phi.cos() + n.cross(t) * phi.sin();
        // Angles log-uniform down to 10⁻⁴ (inside the peak of the smoothest lobe).
        let theta = if i % 2 == 0 { rng.log_range(1.0e-4, 1.5) } else { rng.range(0.0, core::f64::consts::FRAC_PI_2) };
        let h = n * theta.cos() + t * theta.sin();
        let (n32, h32) = (n.as_vec3(), h.as_vec3());
        let (n64, h64) = (n32.as_dvec3(), h32.as_dvec3());
        let exact_theta = n64.cross(h64).length().atan2(n64.dot(h64));
        let want = walter_d(a2, exact_theta);
        let got = brdf::d_ggx_vec(a2 as f32, n32, h32) as f64;
        // Rounding: each component of n × h (two products and a difference of
        // O(1) terms) carries ~1.5ε absolute, |n × h| ≈ sin θ ~2.6ε, so sin²θ
        // is good to 5.2ε/θ relative and d = sin²θ + α² cos²θ to
        // 5.2εθ/(θ² + α²) (≤ 2.6ε/α at θ = α); D doubles it. The f32 vectors are
        // unit to 1 ULP, which scales both terms of d by ≤ 2ε: 4ε more on D,
        // plus the final products: 8ε.
        let tol = 8.0 * EPS + 10.4 * EPS * exact_theta / (exact_theta * exact_theta + a2);
        assert!((got / want - 1.0).abs() <= tol, "α² {a2} θ {exact_theta}: {got} vs {want}");
    }
}

#[test]
fn d_ggx_vec_agrees_with_d_ggx_where_the_cosine_is_accurate() {
    // Away from the peak (θ ≥ 0.1) the cosine's rounding is harmless: the two
    // forms of one D must agree (an identity across two functions).
    let mut rng = SplitMix(0xD6_6A);
    for _ in 0..20_000 {
        let a2 = rng.log_range(1.0e-3, 1.0) as f32;
        let (n, h) = (rng.unit32(), rng.unit32());
        let c = n.dot(h);
        if c > 0.995 {
            continue;
        }
        let (vec, cos) = (brdf::d_ggx_vec(a2, n, h) as f64, brdf::d_ggx(a2, c) as f64);
        assert!((vec / cos - 1.0).abs() < 2.0e-4, "α² {a2} n·h {c}: {vec} vs {cos}");
    }
    // Behind the surface: d_ggx of the saturated cosine, α²/π.
    let back = brdf::d_ggx_vec(0.3, Vec3::Z, Vec3::new(0.6, 0.0, -0.8)) as f64;
    assert!((back * core::f64::consts::PI / 0.3 - 1.0).abs() < 2.0 * EPS, "{back}");
    // A non-unit (zero) vector: the floor keeps D ≤ 1/(π α²).
    let zero = brdf::d_ggx_vec(0.01, Vec3::Z, Vec3::ZERO) as f64;
    assert!(zero.is_finite() && zero <= 1.0 / (core::f64::consts::PI * 0.01) * (1.0 + 4.0 * EPS), "{zero}");
}

#[test]
fn vis_smith_joint_approx_is_karis_expanded() {
    // 0.5 / (n·l (n·v (1 − α) + α) + n·v (n·l (1 − α) + α))
    //   = 0.5 / (2 n·v n·l (1 − α) + α (n·v + n·l)).
    let mut rng = SplitMix(0x1A7);
    for _ in 0..20_000 {
        let a2 = rng.log_range(1.0e-4, 1.0) as f32;
        let (nv, nl) = (rng.range(0.0, 1.0) as f32, rng.range(0.0, 1.0) as f32);
        let a = (a2 as f64).sqrt();
        let (v, l) = (nv as f64, nl as f64);
        let want = 0.5 / (2.0 * v * l * (1.0 - a) + a * (v + l));
        let got = brdf::vis_smith_joint_approx(a2, nv, nl) as f64;
        assert!((got / want - 1.0).abs() <= 10.0 * EPS, "({a2}, {nv}, {nl}): {got} vs {want}");
    }
}

#[test]
fn f_schlick_interior_is_the_lerp_by_powi_5() {
    // F = F0 + (sat(50 F0.g) − F0)(1 − v·h)⁵, evaluated as a lerp with powi.
    let mut rng = SplitMix(0xF5);
    for _ in 0..20_000 {
        let f0 = Vec3::new(rng.uniform() as f32, rng.uniform() as f32, rng.uniform() as f32);
        let vh = rng.range(0.0, 1.0) as f32;
        let fc = (1.0 - vh as f64).powi(5);
        let f90 = (50.0 * f0.y as f64).clamp(0.0, 1.0);
        let want = f0.as_dvec3() + (DVec3::splat(f90) - f0.as_dvec3()) * fc;
        let got = brdf::f_schlick(f0, vh).as_dvec3();
        // 6 ULP relative (the registry's), or the 1 − Fc absolute rounding near Fc = 1.
        let err = (got - want).abs();
        let tol = want * 6.0 * EPS + DVec3::splat(2.4e-7);
        assert!(err.cmple(tol).all(), "F({f0:?}, {vh}) = {got:?}, want {want:?}");
    }
    // Interior points by hand: F0 = 0.04, v·h = 0.5: 0.04 + 0.96/32 = 0.07.
    let f = brdf::f_schlick(Vec3::splat(0.04), 0.5);
    assert!((f - Vec3::splat(0.07)).abs().max_element() < 2.0e-8, "{f:?}");
    // F0.g below 2%: the grazing term is darkened to 50 F0.g (UE4's occlusion).
    let f = brdf::f_schlick(Vec3::new(0.01, 0.01, 0.01), 0.0);
    assert!((f - Vec3::splat(0.5)).abs().max_element() < 1.0e-7, "{f:?}");
}

#[test]
fn metallic_workflow_is_ue4s_lerp() {
    let mut rng = SplitMix(0x3E7);
    for _ in 0..20_000 {
        let base = Vec3::new(rng.uniform() as f32, rng.uniform() as f32, rng.uniform() as f32);
        let (m, s) = (rng.uniform() as f32, rng.uniform() as f32);
        let (b, m64, s64) = (base.as_dvec3(), m as f64, s as f64);
        // UE4: DiffuseColor = BaseColor − BaseColor·Metallic (exact in f64).
        let want = b - b * m64;
        let got = brdf::diffuse_color(base, m).as_dvec3();
        assert!((got - want).abs().cmple(want * 2.0 * EPS).all(), "diffuse {got:?} vs {want:?}");
        // UE4: F0 = lerp(0.08 specular, base, metallic) = d + (b − d) m.
        let d = DVec3::splat(0.08 * s64);
        let want = d + (b - d) * m64;
        let got = brdf::specular_color(base, m, s).as_dvec3();
        assert!((got - want).abs().cmple(want * 4.0 * EPS + DVec3::splat(1e-12)).all(), "F0 {got:?} vs {want:?}");
    }
    assert_eq!(brdf::specular_color(Vec3::ONE, 0.0, 0.5), Vec3::splat(0.04), "UE4's default dielectric F0");
    assert_eq!(brdf::diffuse_color(Vec3::ONE, 2.0), Vec3::ZERO, "metallic saturated");
}

#[test]
fn half_vector_bisects_at_half_the_angle() {
    // h is the unit vector in the plane of v and l with h·v = h·l = cos(θ/2),
    // cos θ = v·l: properties, not the formula.
    let mut rng = SplitMix(0xBA1F);
    for _ in 0..20_000 {
        let (v, l) = (rng.unit32(), rng.unit32());
        let (v64, l64) = (v.as_dvec3(), l.as_dvec3());
        let cos = v64.dot(l64);
        if cos < -0.99 {
            continue;
        }
        let h = brdf::half_vector(v, l).as_dvec3();
        let half = ((1.0 + cos) / 2.0).sqrt();
        // Each property to the rounding of the sum over |v + l| = 2 cos(θ/2).
        let tol = 8.0 * EPS / half;
        assert!((h.length() - 1.0).abs() <= 4.0 * EPS, "|h| = {}", h.length());
        assert!((h.dot(v64) - half).abs() <= tol && (h.dot(l64) - half).abs() <= tol, "{h:?} for {v:?}, {l:?}");
        assert!(h.dot(v64.cross(l64)).abs() <= tol, "h leaves the plane of v and l");
    }
}
