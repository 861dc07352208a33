//! Oracles for `agaa_math::packing::{unorm_bits, unorm_value}` (the
//! G-buffer's base color, metallic, specular, shadow): every code of every
//! width 1..=16 against the quotient `v/(2ᵇ − 1)` and back, random values
//! against the nearest code computed exactly in f64, and the documented
//! clamps. The f64 twins are the same formula (`math/src/twin.rs`), so they
//! cannot see a mistake in it.

use super::support::SplitMix;
use agaa_math::packing::{unorm_bits, unorm_value};

/// Unit roundoff of f32.
const U: f64 = f32::EPSILON as f64 / 2.0;

/// The spacing of f32 at `x` (> 0).
fn ulp32(x: f32) -> f64 {
    (f32::from_bits(x.to_bits() + 1) - x) as f64
}

/// `unorm_value(v, b)` is `v · fl(1/M)`, M = 2ᵇ − 1, rounded. Against the
/// exact quotient q = v/M: fl(1/M) = (1/M)(1 + δ₁), so v · fl(1/M) − q = q δ₁
/// with |δ₁| ≤ u, and the product's rounding adds ≤ ½ ULP of the result:
/// |got − q| ≤ ½ ulp(got) + u q (the registry's 1.5 ULP).
#[test]
fn unorm_value_is_the_quotient_on_every_code() {
    for bits in 1..=16u32 {
        let max = (1u32 << bits) - 1;
        for v in 0..=max {
            let got = unorm_value(v, bits);
            let q = v as f64 / max as f64;
            let tol = if v == 0 { 0.0 } else { 0.5 * ulp32(got) + U * q };
            assert!((got as f64 - q).abs() <= tol, "unorm_value({v}, {bits}) = {got:e}, quotient {q:e}");
        }
        // The ends exactly (1: checked here for every width, not a general
        // property of M · fl(1/M)).
        assert_eq!((unorm_value(0, bits), unorm_value(max, bits)), (0.0, 1.0), "ends of width {bits}");
    }
    // Widths are clamped to [1, 16].
    for v in [0, 1, 7, 255, 65535] {
        assert_eq!(unorm_value(v, 0), unorm_value(v, 1), "width 0 is 1");
        for b in [17, 31, 32, 1000] {
            assert_eq!(unorm_value(v, b), unorm_value(v, 16), "width {b} is 16");
        }
    }
    assert_eq!(unorm_value(1, 1), 1.0);
    assert_eq!(unorm_value(3, 0), 3.0, "width 0 is 1: M = 1");
}

#[test]
fn unorm_bits_returns_every_code() {
    for bits in 1..=16u32 {
        let max = (1u32 << bits) - 1;
        for v in 0..=max {
            assert_eq!(unorm_bits(unorm_value(v, bits), bits), v, "unorm_bits(unorm_value({v}, {bits}))");
            // The quotient rounded to f32 directly, without unorm_value.
            let q = (v as f64 / max as f64) as f32;
            assert_eq!(unorm_bits(q, bits), v, "unorm_bits({q:e}, {bits})");
        }
    }
}

/// `unorm_bits(x, b)` against the nearest code `⌊t + ½⌋`, t = x · M exact
/// in f64 (24 + 16 bits), with exact halves rounding up as WGSL's
/// `floor(0.5 + x · M)` does. The f32 evaluation rounds x · M (≤ ½ ulp(M))
/// and then + ½ (≤ ½ ulp(M + 1)), so it may step to the other neighbour only
/// where t is within ulp(M + 1) of a half: there either neighbour passes.
#[test]
fn unorm_bits_is_the_nearest_code() {
    let mut rng = SplitMix(0x0A0B);
    let mut near_half = 0;
    for i in 0..400_000 {
        let bits = 1 + (i % 16) as u32;
        let max = ((1u32 << bits) - 1) as f64;
        let x = rng.uniform() as f32;
        let t = x as f64 * max;
        let want = (t + 0.5).floor() as u32;
        let got = unorm_bits(x, bits);
        let margin = ulp32(max as f32 + 1.0);
        if ((t - t.floor()) - 0.5).abs() <= margin {
            near_half += 1;
            assert!(
                got == t.floor() as u32 || got == t.floor() as u32 + 1,
                "unorm_bits({x:e}, {bits}) = {got}, t = {t}"
            );
        } else {
            assert_eq!(got, want, "unorm_bits({x:e}, {bits}), t = {t}");
        }
    }
    assert!(near_half < 4_000, "the rounding zone is small: {near_half}");
    // Exact halves: 0.5 · M = (M − 1)/2 + ½ for every odd M = 2ᵇ − 1, and it
    // rounds up to 2ᵇ⁻¹.
    for bits in 1..=16u32 {
        assert_eq!(unorm_bits(0.5, bits), 1 << (bits - 1), "unorm_bits(0.5, {bits})");
    }
    // Hand values: 0.2 · 255 = 51, 0.25 · 65535 = 16383.75 → 16384,
    // 1/255 → 1, half of it (0.00196…) rounds up to 1, a little less to 0.
    assert_eq!(unorm_bits(0.2, 8), 51);
    assert_eq!(unorm_bits(0.25, 16), 16384);
    assert_eq!(unorm_bits(1.0 / 255.0, 8), 1);
    assert_eq!(unorm_bits(0.5 / 255.0, 8), 1);
    assert_eq!(unorm_bits(0.499 / 255.0, 8), 0);
}

#[test]
fn unorm_bits_saturates_and_clamps_the_width() {
    for bits in [1, 8, 16] {
        let max = (1u32 << bits) - 1;
        for x in [-0.0, -1.0e-30, -0.5, -1.0, f32::NEG_INFINITY, f32::NAN, -f32::NAN] {
            assert_eq!(unorm_bits(x, bits), 0, "unorm_bits({x:e}, {bits})");
        }
        for x in [1.0, 1.0 + f32::EPSILON, 1.5, 1.0e30, f32::INFINITY] {
            assert_eq!(unorm_bits(x, bits), max, "unorm_bits({x:e}, {bits})");
        }
    }
    assert_eq!(unorm_bits(1.0, 0), 1, "width 0 is 1");
    for b in [17, 31, 32, 1000] {
        assert_eq!(unorm_bits(1.0, b), 65535, "width {b} is 16");
        assert_eq!(unorm_bits(0.3, b), unorm_bits(0.3, 16), "width {b} is 16");
    }
}
