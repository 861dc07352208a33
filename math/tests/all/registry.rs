//! The registry's yardstick, `ulp_distance`, against ULPs counted by hand
//! from the f32 grid (not from the function's own exponent arithmetic).

use agaa_math::registry::ulp_distance;

/// The f32 ULP of the binade `[2^k, 2^(k+1))`, for normal binades, from
/// the spacing of two adjacent f32 values.
fn f32_ulp_of_binade(k: i32) -> f64 {
    let lo = 2f32.powi(k);
    (f32::from_bits(lo.to_bits() + 1) - lo) as f64
}

#[test]
fn one_ulp_is_one_ulp_in_every_binade_and_at_its_edges() {
    for k in -126..=127 {
        let ulp = f32_ulp_of_binade(k);
        let p = 2f64.powi(k);
        assert_eq!(ulp_distance(p + ulp, p), 1.0, "2^{k}");
        assert_eq!(ulp_distance(-p - 3.0 * ulp, -p), 3.0, "-2^{k}");
        // The f64 just below 2^k lies in the binade below: half the ULP.
        // (log2 of it rounds to k for |k| ≥ 2, where ⌊log2⌋ doubled the ULP.)
        let below = f64::from_bits(p.to_bits() - 1);
        if k > -126 {
            let half = f32_ulp_of_binade(k - 1);
            assert_eq!(ulp_distance(below - half, below), 1.0, "just below 2^{k}");
        }
    }
    // The case that needed the exponent bits: ⌊log2⌋ is k here, not k − 1.
    let below = f64::from_bits(2f64.powi(64).to_bits() - 1);
    assert_eq!(below.log2().floor(), 64.0, "the rounding this test guards against");
}

#[test]
fn below_the_normal_range_the_ulp_is_the_subnormal_spacing() {
    let sub = 2f64.powi(-149); // the spacing of f32 subnormals = 2⁻¹²⁶·2⁻²³
    assert_eq!(f32::from_bits(1) as f64, sub);
    assert_eq!(ulp_distance(5.0 * sub, 0.0), 5.0);
    assert_eq!(ulp_distance(1.0e-40, 1.0e-40 + 2.0 * sub), 2.0);
    assert_eq!(ulp_distance(f32::MIN_POSITIVE as f64 + sub, f32::MIN_POSITIVE as f64), 1.0);
}

#[test]
fn non_finite_values_are_infinitely_far_unless_equal() {
    assert_eq!(ulp_distance(f64::INFINITY, f64::INFINITY), 0.0);
    assert_eq!(ulp_distance(f64::NAN, 1.0), f64::INFINITY);
    assert_eq!(ulp_distance(1.0, f64::NAN), f64::INFINITY);
    assert_eq!(ulp_distance(f64::INFINITY, 1.0e38), f64::INFINITY);
    assert_eq!(ulp_distance(-f64::INFINITY, f64::INFINITY), f64::INFINITY);
    assert_eq!(ulp_distance(0.0, -0.0), 0.0);
}
