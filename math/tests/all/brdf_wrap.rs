//! Oracles for `agaa_math::brdf::wrap_shading` (shading model 1): Green's
//! wrapped Lambert from the angle between n and l, written as
//! `c/π · saturate(1 − 2 sin²(θ/2)/(1 + w))` (the crate divides n·l + w),
//! Lambert at w = 0, and the terminator moved exactly to cos θ = −w. The f64
//! twin is the crate's own formula (`math/src/twin.rs`), so it cannot see a
//! mistake in it.

use super::support::SplitMix;
use agaa_math::brdf::wrap_shading;
use core::f64::consts::PI;
use glam::{DVec3, Vec3};

/// Unit roundoff of f32.
const U: f64 = f32::EPSILON as f64 / 2.0;

/// Green 2004, from the angle: (cos θ + w)/(1 + w) = 1 − (1 − cos θ)/(1 + w),
/// and 1 − cos θ = 2 sin²(θ/2).
fn wrapped(theta: f64, w: f64) -> f64 {
    (1.0 - 2.0 * (0.5 * theta).sin().powi(2) / (1.0 + w)).clamp(0.0, 1.0)
}

/// Unit n and l at the angle θ (f64, then rounded to f32).
fn pair(rng: &mut SplitMix, theta: f64) -> (Vec3, Vec3) {
    let n = rng.unit();
    let t = n.any_orthonormal_vector();
    let phi = rng.range(0.0, core::f64::consts::TAU);
    let t = t * phi.cos() + n.cross(t) * phi.sin();
    (n.as_vec3(), (n * theta.cos() + t * theta.sin()).as_vec3())
}

/// The bound per channel, c/π · 12u: rounding n and l to f32 moves n·l by
/// ≤ 2u, the f32 dot adds ≤ 3u (three products and two sums of terms whose
/// magnitudes sum to ≤ 1), + w adds ≤ u(1 + w): ≤ 6u + u w before ÷ (1 + w),
/// i.e. ≤ 6u on the ratio, whose own rounding and 1 + w's add 2u: 8u
/// absolute on a value ≤ 1. c · fl(1/fl(π)) is 3u relative, the product u:
/// (c/π)(8u + 4u).
fn tol(c: f64) -> f64 {
    c / PI * 12.0 * U * (1.0 + 1e-6)
}

#[test]
fn wrap_shading_is_greens_wrap_of_the_angle() {
    let mut rng = SplitMix(0x3_A9);
    let c = Vec3::new(0.25, 0.5, 1.0);
    for i in 0..100_000 {
        let w = match i % 4 {
            0 => 0.0,
            1 => 1.0,
            _ => rng.range(0.0, 1.0) as f32,
        };
        let theta = rng.range(0.0, PI);
        let (n, l) = pair(&mut rng, theta);
        let got = wrap_shading(c, w, n, l).as_dvec3();
        let want = c.as_dvec3() / PI * wrapped(theta, w as f64);
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() <= tol(c[k] as f64),
                "wrap_shading(w = {w}, θ = {theta}) = {got}, want {want}"
            );
        }
    }
}

/// w = 0 is Lambert, c/π · max(0, cos θ); at l = n the full c/π whatever w;
/// at w = 1 half of it at the terminator of Lambert (θ = π/2) and 0 only
/// straight behind (cos²(θ/2), Green's "half Lambert").
#[test]
fn wrap_shading_without_wrap_is_lambert_and_its_known_values() {
    let mut rng = SplitMix(0x1A3B);
    let c = Vec3::new(1.0, 0.5, 0.125);
    for _ in 0..50_000 {
        let theta = rng.range(0.0, PI);
        let (n, l) = pair(&mut rng, theta);
        let got = wrap_shading(c, 0.0, n, l).as_dvec3();
        let want = c.as_dvec3() / PI * theta.cos().max(0.0);
        for k in 0..3 {
            assert!((got[k] - want[k]).abs() <= tol(c[k] as f64), "Lambert at θ = {theta}: {got} vs {want}");
        }
        let half = wrap_shading(c, 1.0, n, l).as_dvec3();
        let want = c.as_dvec3() / PI * (0.5 * theta).cos().powi(2);
        for k in 0..3 {
            assert!((half[k] - want[k]).abs() <= tol(c[k] as f64), "half Lambert at θ = {theta}: {half} vs {want}");
        }
    }
    // Hand values at θ = 0, π/2, π, where n·l is exact: the ratio's two
    // roundings and c/π's three and the product's one, 6u relative.
    let exact = |got: Vec3, s: f64| {
        let want = c.as_dvec3() / PI * s;
        assert!((got.as_dvec3() - want).abs().cmple(want * 6.0 * U).all(), "{got} vs {want}");
    };
    for w in [0.0, 0.25, 0.5, 1.0, 3.0] {
        let w64 = w as f64;
        exact(wrap_shading(c, w, Vec3::Z, Vec3::Z), 1.0);
        // Lambert's terminator, θ = π/2: w/(1 + w).
        exact(wrap_shading(c, w, Vec3::Z, Vec3::X), w64 / (1.0 + w64));
        // Straight behind: (w − 1)/(w + 1), lit only by a wrap past 1.
        exact(wrap_shading(c, w, Vec3::Z, -Vec3::Z), ((w64 - 1.0) / (w64 + 1.0)).max(0.0));
    }
    // A negative or NaN wrap is 0: Lambert (documented floor).
    for _ in 0..1000 {
        let theta = rng.range(0.0, PI);
        let (n, l) = pair(&mut rng, theta);
        for w in [-0.5, -1.0, -1.0e30, f32::NEG_INFINITY, f32::NAN] {
            assert_eq!(wrap_shading(c, w, n, l), wrap_shading(c, 0.0, n, l), "wrap {w}");
        }
    }
}

/// Light reaches past Lambert's terminator exactly up to cos θ = −w: 0
/// beyond it, lit before it. With n = Z and l.z = −w ± δ (l.z exact in
/// f32) n·l is exactly l.z, so the edge is exact; for random pairs the side
/// is certain where |cos θ + w| exceeds n·l's error 5u.
#[test]
fn wrap_shading_reaches_exactly_to_cos_theta_minus_w() {
    let c = Vec3::ONE;
    for w in [0.0f32, 0.125, 0.5, 0.75, 1.0] {
        let at = |z: f32| {
            let l = DVec3::new((1.0 - (z as f64).powi(2)).max(0.0).sqrt(), 0.0, z as f64).as_vec3();
            let l = Vec3::new(l.x, 0.0, z);
            wrap_shading(c, w, Vec3::Z, l)
        };
        assert_eq!(at(-w), Vec3::ZERO, "w = {w}: the wrapped terminator");
        // One f32 step more negative (from −0 too: 0x8000_0001 is −2⁻¹⁴⁹).
        let below = f32::from_bits((-w).to_bits() + 1);
        assert!(below < -w);
        assert_eq!(at(below), Vec3::ZERO, "w = {w}: just behind it");
        let above = -w + 2f32.powi(-20);
        assert!(at(above).min_element() > 0.0, "w = {w}: just in front of it");
    }
    let mut rng = SplitMix(0x7E2);
    for _ in 0..100_000 {
        let w = rng.range(0.0, 1.0) as f32;
        let theta = rng.range(0.0, PI);
        let (n, l) = pair(&mut rng, theta);
        let got = wrap_shading(c, w, n, l);
        let margin = theta.cos() + w as f64;
        if margin < -5.0 * U {
            assert_eq!(got, Vec3::ZERO, "cos θ = {} < −w = {}", theta.cos(), -w);
        } else if margin > 5.0 * U {
            assert!(got.min_element() > 0.0, "cos θ = {} > −w = {}", theta.cos(), -w);
        }
    }
}
