//! Oracles for `agaa_math::light::light_falloff`: UE4's windowed
//! inverse-square law as its closed form written another way in f64
//! (`max(0, 1 − (d²/r²)²)² / (d² + 10⁻⁴)` by `powi`, r from the radius, not
//! the crate's `(1 − x)(1 + x)`), with a bound from the window's condition
//! number; exactly 0 from the radius on; the plain inverse-square law
//! without a radius; monotone in distance. The f64 twin is the crate's own
//! formula (`math/src/twin.rs`), so it cannot see a mistake in it.

use super::support::SplitMix;
use agaa_math::light::{LIGHT_MIN_DIST2, light_falloff};

/// Unit roundoff of f32.
const U: f64 = f32::EPSILON as f64 / 2.0;

/// Karis 2013, eq. 9, with the radius r and the distance d: UE4's window
/// `saturate(1 − (d/r)⁴)²` over `d² + 1 cm²`.
fn closed_form(dist2: f64, radius: f64) -> f64 {
    let window = (1.0 - (dist2 / (radius * radius)).powi(2)).max(0.0).powi(2);
    window / (dist2 + 1.0e-4)
}

/// The relative error the f32 evaluation may have at x = d²/r² < 1.
/// x̃ = d² · fl(r⁻²) carries two roundings, x̃ = x(1 + η) with |η| ≤ 2u;
/// (1 − x̃)(1 + x̃) = w₀ − x²(2η + η²), w₀ = 1 − x², is off by ≤ 4u x²/w₀
/// relative, and its three roundings add 3u; squaring doubles it and adds
/// u; the denominator d² + fl(10⁻⁴) is off by ≤ 2u (the constant's and the
/// sum's rounding), the division adds u: 8u x²/w₀ + 10u, to first order.
fn tolerance(x: f64) -> f64 {
    (8.0 * x * x / (1.0 - x * x) + 10.0) * U * (1.0 + 1e-5)
}

#[test]
fn falloff_is_the_windowed_inverse_square_closed_form() {
    let mut rng = SplitMix(0x1167);
    let mut windowed = 0;
    for i in 0..200_000 {
        let radius = rng.log_range(0.1, 1000.0);
        let inv_radius = (1.0 / radius) as f32;
        let r = 1.0 / inv_radius as f64; // the radius the f32 argument means
        // Distances over the whole light, a fifth of them near its edge.
        let dist2 = if i % 5 == 0 { r * r * rng.range(0.9, 1.1) } else { r * r * rng.log_range(1.0e-8, 1.2) } as f32;
        let got = light_falloff(dist2, inv_radius) as f64;
        let want = closed_form(dist2 as f64, r);
        let x = dist2 as f64 / (r * r);
        if x < 1.0 {
            windowed += 1;
            let tol = tolerance(x);
            assert!(
                (got - want).abs() <= tol * want,
                "light_falloff({dist2:e}, {inv_radius:e}) = {got:e}, closed form {want:e}"
            );
        } else if x < 1.0 + 4.0 * U {
            // At the edge x̃ may round either side of 1: the window is at
            // most its error x²(2|η| + η²) ≤ 4.01u, so the result ≤ 17u²/den.
            assert!(
                got <= 17.0 * U * U / (dist2 as f64 + 1.0e-4),
                "light_falloff({dist2:e}, {inv_radius:e}) = {got:e} at the edge"
            );
        } else {
            assert_eq!(got, 0.0, "light_falloff({dist2:e}, {inv_radius:e}) beyond the radius");
        }
    }
    assert!(windowed > 150_000, "{windowed}");
    // By hand: r = 2 (inv_radius ½), d² = 2: x = ½, window (1 − ¼)² = 9/16.
    let got = light_falloff(2.0, 0.5) as f64;
    let want = 9.0 / 16.0 / (2.0 + 1.0e-4);
    assert!((got / want - 1.0).abs() <= tolerance(0.5), "{got:e} vs {want:e}");
}

/// At and beyond the radius the window is 0, so the light adds exactly 0
/// (the doc's promise to culling). At d² ≥ r²(1 + 4u), x̃ ≥ (1 + 4u)(1 − 2u)
/// > 1 whatever the roundings, so the window saturates to 0.
#[test]
fn falloff_is_exactly_zero_from_the_radius_on() {
    // Exactly at the radius with exact operands: r = 2, d² = 4.
    assert_eq!(light_falloff(4.0, 0.5), 0.0);
    assert_eq!(light_falloff(1.0, 1.0), 0.0);
    let mut rng = SplitMix(0x2E60);
    for _ in 0..50_000 {
        let inv_radius = (1.0 / rng.log_range(0.1, 1000.0)) as f32;
        let r2 = 1.0 / (inv_radius as f64).powi(2);
        let dist2 = (r2 * (1.0 + 4.0 * U) * rng.log_range(1.0, 1.0e6)) as f32;
        let dist2 = if (dist2 as f64) < r2 * (1.0 + 4.0 * U) { f32::from_bits(dist2.to_bits() + 1) } else { dist2 };
        assert_eq!(light_falloff(dist2, inv_radius), 0.0, "light_falloff({dist2:e}, {inv_radius:e})");
    }
    for dist2 in [1.0e30, f32::MAX, f32::INFINITY] {
        assert_eq!(light_falloff(dist2, 0.05), 0.0, "light_falloff({dist2:e}, 0.05)");
    }
}

/// Without a radius (inv_radius = 0) the window is 1 and the falloff is the
/// inverse-square law 1/(d² + 10⁻⁴): the denominator's 2u and the
/// division's u. At the light it peaks at 10⁴; negative and NaN distances
/// are taken as 0 (documented).
#[test]
fn falloff_without_a_radius_is_the_inverse_square_law() {
    let mut rng = SplitMix(0x1_5E);
    for _ in 0..50_000 {
        let dist2 = rng.log_range(1.0e-8, 1.0e8) as f32;
        let got = light_falloff(dist2, 0.0) as f64;
        let want = 1.0 / (dist2 as f64 + 1.0e-4);
        assert!((got / want - 1.0).abs() <= 3.0 * U, "light_falloff({dist2:e}, 0) = {got:e}, want {want:e}");
    }
    let peak = light_falloff(0.0, 0.05) as f64;
    assert!((peak / 1.0e4 - 1.0).abs() <= 2.0 * U, "peak {peak}");
    assert!(((LIGHT_MIN_DIST2 as f64) / 1.0e-4 - 1.0).abs() <= U, "LIGHT_MIN_DIST2 is 1 cm²");
    for d in [-0.0, -1.0, -1.0e30, f32::NEG_INFINITY, f32::NAN] {
        assert_eq!(light_falloff(d, 0.05), light_falloff(0.0, 0.05), "light_falloff({d:e}, 0.05)");
        assert_eq!(light_falloff(d, 0.0), light_falloff(0.0, 0.0), "light_falloff({d:e}, 0)");
    }
}

/// Farther is never brighter. The grid steps d² by 0.1% from 10⁻⁶ on,
/// which lowers the inverse square by 0.1% · d²/(d² + 10⁻⁴) ≥ 10⁻⁵ and the
/// window by ≈ 0.4% · x²/w₀ more, while the derived error is 10u (≈ 6e-7)
/// plus 8u x²/w₀ per value: the computed values must be ordered as the
/// true ones.
#[test]
fn falloff_decreases_with_distance() {
    for inv_radius in [0.0f32, 0.01, 0.05, 0.09, 0.5, 3.0] {
        let mut d2 = 1.0e-6f64;
        let mut prev = light_falloff(0.0, inv_radius);
        while d2 < 1.0e6 {
            let f = light_falloff(d2 as f32, inv_radius);
            assert!(f <= prev, "light_falloff({d2:e}, {inv_radius}) = {f:e} > {prev:e} at a shorter distance");
            if f > 0.0 {
                assert!(f < prev, "strictly while lit: light_falloff({d2:e}, {inv_radius}) = {f:e}");
            }
            prev = f;
            d2 *= 1.001;
        }
    }
}
