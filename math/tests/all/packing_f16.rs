//! Oracles for `agaa_math::packing::{f16_bits, f16_value}` (the G-buffer's
//! emissive): IEEE 754 binary16 from its definition, not from the crate's
//! bit manipulation. `f16_value` is checked on all 65536 codes against
//! `(−1)ˢ · 2^(e − 15) · (1 + m/1024)` (subnormals `2⁻¹⁴ · m/1024`) evaluated
//! in f64; `f16_bits` is then checked against those values: every code
//! comes back, every midpoint between neighbours rounds to the even one and
//! one f32 ULP either side to the nearer, and a random f32 lands on the
//! nearest code. The f64 twins of these functions are the same bit
//! manipulation (`math/src/twin.rs`), so they cannot see a mistake in it.

use super::support::SplitMix;
use agaa_math::packing::{f16_bits, f16_value};

/// The value of binary16 code `h` by IEEE 754-2008 §3.4, in f64: `None` for
/// a NaN, ±∞ for the all-ones exponent with zero mantissa.
fn binary16(h: u32) -> Option<f64> {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let e = ((h >> 10) & 31) as i32;
    let m = (h & 1023) as f64;
    match e {
        0 => Some(sign * 2f64.powi(-14) * (m / 1024.0)),
        31 if m == 0.0 => Some(sign * f64::INFINITY),
        31 => None,
        _ => Some(sign * 2f64.powi(e - 15) * (1.0 + m / 1024.0)),
    }
}

/// Codes of finite binary16 values of one sign: exponent < 31.
fn finite_codes() -> impl Iterator<Item = u32> {
    (0u32..0x7c00).chain(0x8000..0xfc00)
}

#[test]
fn f16_value_is_the_binary16_definition_on_every_code() {
    for h in 0u32..=0xffff {
        let got = f16_value(h);
        match binary16(h) {
            None => assert!(got.is_nan(), "f16_value({h:#06x}) = {got}, want NaN"),
            Some(want) => {
                assert_eq!(got as f64, want, "f16_value({h:#06x})");
                // ±0 included: the sign bit is bit 15 of the code.
                assert_eq!(got.is_sign_negative(), h & 0x8000 != 0, "sign of f16_value({h:#06x}) = {got}");
            }
        }
        // Only the low 16 bits are the code (documented).
        let high = f16_value(h | 0xa5c3_0000);
        assert!(high.to_bits() == got.to_bits(), "f16_value ignores bits 16..32: {h:#06x}");
    }
}

#[test]
fn f16_bits_returns_every_finite_code_and_the_infinities() {
    for h in finite_codes() {
        let x = f16_value(h);
        assert_eq!(f16_bits(x), h, "f16_bits(f16_value({h:#06x}) = {x:e})");
    }
    assert_eq!(f16_bits(f32::INFINITY), 0x7c00);
    assert_eq!(f16_bits(f32::NEG_INFINITY), 0xfc00);
    // Signed zeros by hand: +0 is code 0, −0 is the sign bit alone.
    assert_eq!((f16_bits(0.0), f16_bits(-0.0)), (0x0000, 0x8000));
    // A few codes by hand: 1 = 2⁰ (e = 15), 2, 0.5, −2.5 = −2¹ · 1.25,
    // 65504 the largest finite, 2⁻¹⁴ the smallest normal, 2⁻²⁴ the smallest
    // subnormal, 2⁻¹⁴ − 2⁻²⁴ the largest subnormal.
    for (x, h) in [
        (1.0, 0x3c00),
        (2.0, 0x4000),
        (0.5, 0x3800),
        (-2.5, 0xc100),
        (65504.0, 0x7bff),
        (2f32.powi(-14), 0x0400),
        (2f32.powi(-24), 0x0001),
        (2f32.powi(-14) - 2f32.powi(-24), 0x03ff),
    ] {
        assert_eq!(f16_bits(x), h, "f16_bits({x:e})");
    }
}

/// Ties to even between every pair of neighbouring codes, and one f32 ULP
/// either side to the nearer. The midpoint of two binary16 values needs 12
/// significant bits, so it is an exact f32; the pair (0x7bff, 0x7c00) is
/// the overflow threshold 65520 = 65504 + 16 (half of 2¹⁵'s spacing 32),
/// where rounding with an unbounded exponent gives the even 2¹⁶, i.e. ∞.
#[test]
fn f16_bits_rounds_midpoints_to_even_and_neighbours_to_the_nearer() {
    let mut checked = 0;
    for lo in (0u32..0x7c00).chain(0x8000..0xfc00) {
        let hi = lo + 1;
        let (a, b) = (binary16(lo).unwrap(), binary16(hi).unwrap());
        // Above 65504 the next value is 2¹⁶ as if the exponent were unbounded.
        let b = if b.is_infinite() { b.signum() * 65536.0 } else { b };
        let mid = 0.5 * (a + b);
        let m = mid as f32;
        assert_eq!(m as f64, mid, "midpoint of {lo:#06x} and {hi:#06x} is an f32");
        let even = if lo & 1 == 0 { lo } else { hi };
        assert_eq!(f16_bits(m), even, "f16_bits(midpoint {mid:e} of {lo:#06x}, {hi:#06x})");
        // One f32 ULP toward each code (away from zero = toward hi).
        let toward_lo = f32::from_bits(m.to_bits() - 1);
        let toward_hi = f32::from_bits(m.to_bits() + 1);
        assert_eq!(f16_bits(toward_lo), lo, "f16_bits({toward_lo:e}) just inside {lo:#06x}");
        assert_eq!(f16_bits(toward_hi), hi, "f16_bits({toward_hi:e}) just inside {hi:#06x}");
        checked += 1;
    }
    assert_eq!(checked, 2 * 0x7c00);
    // The documented threshold: 65520 − 1 ULP is the largest finite code.
    assert_eq!(f16_bits(65519.996), 0x7bff);
    assert_eq!(f16_bits(65520.0), 0x7c00);
    assert_eq!(f16_bits(-65520.0), 0xfc00);
    for x in [65536.0, 1.0e6, 3.0e38, f32::MAX] {
        assert_eq!((f16_bits(x), f16_bits(-x)), (0x7c00, 0xfc00), "f16_bits(±{x:e}) overflows to ±∞");
    }
}

#[test]
fn f16_bits_of_nan_is_a_quiet_nan_and_tiny_values_are_signed_zeros() {
    // NaN: exponent all ones, the quiet bit (the mantissa's top bit) set,
    // the sign kept; signalling and payload-carrying f32 NaNs included.
    for bits in [0x7fc0_0000u32, 0x7f80_0001, 0x7fbf_ffff, 0x7fff_ffff, 0x7f80_2000] {
        for sign in [0, 0x8000_0000] {
            let h = f16_bits(f32::from_bits(bits | sign));
            assert_eq!(h & 0x7c00, 0x7c00, "NaN {bits:#x}: exponent of {h:#06x}");
            assert_ne!(h & 0x0200, 0, "NaN {bits:#x}: quiet bit of {h:#06x}");
            assert_eq!(h & 0x8000, sign >> 16, "NaN {bits:#x}: sign of {h:#06x}");
            assert_eq!(h >> 16, 0, "a 16-bit code");
        }
    }
    // Half the smallest subnormal is 2⁻²⁵, a tie that goes to the even 0;
    // everything below it, f32 subnormals included, is ±0.
    let half_min = 2f32.powi(-25);
    for x in [half_min, f32::from_bits(half_min.to_bits() - 1), 1.0e-10, 1.0e-30, f32::MIN_POSITIVE, 1.0e-45] {
        assert_eq!((f16_bits(x), f16_bits(-x)), (0x0000, 0x8000), "f16_bits(±{x:e})");
    }
    assert_eq!(f16_bits(f32::from_bits(half_min.to_bits() + 1)), 0x0001);
}

/// For random finite f32 of every magnitude, `f16_bits(x)` is a nearest
/// code: no neighbour is strictly closer, and at an exact tie it is the
/// even one. Distances are exact in f64 (both values have ≤ 24 bits).
#[test]
fn f16_bits_is_the_nearest_code_of_random_f32() {
    let mut rng = SplitMix(0xF16);
    for i in 0..200_000 {
        // Exponents uniformly over the f16 range and a little beyond it.
        let x = if i % 2 == 0 {
            let e = rng.range(-27.0, 16.0).floor() as i32;
            (2f64.powi(e) * rng.range(1.0, 2.0)) as f32
        } else {
            f32::from_bits((rng.uniform() * (0x4780_0000u32 as f64)) as u32)
        };
        let x = if rng.uniform() < 0.5 { -x } else { x };
        let h = f16_bits(x);
        let got = binary16(h).unwrap_or(f64::NAN);
        let x64 = x as f64;
        if x64.abs() >= 65520.0 {
            assert_eq!(got, x64.signum() * f64::INFINITY, "f16_bits({x:e})");
            continue;
        }
        assert!(got.is_finite(), "f16_bits({x:e}) = {h:#06x}");
        assert_eq!(h & 0x8000 != 0, x.is_sign_negative(), "sign of f16_bits({x:e}) = {h:#06x}");
        let d = (got - x64).abs();
        let mag = h & 0x7fff;
        let sign = h & 0x8000;
        let mut neighbours = vec![sign | (mag + 1)];
        if mag > 0 {
            neighbours.push(sign | (mag - 1));
        } else {
            neighbours.push(sign ^ 0x8001); // across zero: the other sign's smallest subnormal
        }
        for n in neighbours {
            let Some(v) = binary16(n).filter(|v| v.is_finite()) else { continue };
            let dn = (v - x64).abs();
            assert!(d <= dn, "f16_bits({x:e}) = {h:#06x} ({got:e}); {n:#06x} ({v:e}) is nearer");
            if d == dn && v != got {
                assert_eq!(h & 1, 0, "f16_bits({x:e}): a tie between {h:#06x} and {n:#06x} goes to the even code");
            }
        }
    }
}
