//! Oracles for `agaa_math::packing::{pack_r11g11b10, pack_r11g11b10_dithered, unpack_r11g11b10}`
//! (the seed's lit colors): the unsigned small floats of
//! `DXGI_FORMAT_R11G11B10_FLOAT` from their definition (5 exponent bits,
//! bias 15, 6 or 5 mantissa bits, no sign, subnormals), on every one of the
//! 2048 red/green and 1024 blue codes; channels in their documented bits,
//! checked on words built by hand; rounding to the nearest code, ties to
//! even, and the documented clamps; the dithered pack's codes against the
//! two codes around the value and its mean over the ranks against the
//! value. The f64 twins are the same bit
//! manipulation (`math/src/twin.rs`), so they cannot see a mistake in it.

use super::support::SplitMix;
use agaa_math::packing::{
    B10_MAX, R11_MAX, UFLOAT_MIN_NORMAL, pack_r11g11b10, pack_r11g11b10_dithered, unpack_r11g11b10,
};
use glam::Vec3;

/// Red and green: 6 mantissa bits. Blue: 5.
const RED: Channel = Channel { index: 0, shift: 0, mantissa_bits: 6, max: R11_MAX };
const GREEN: Channel = Channel { index: 1, shift: 11, mantissa_bits: 6, max: R11_MAX };
const BLUE: Channel = Channel { index: 2, shift: 22, mantissa_bits: 5, max: B10_MAX };
const CHANNELS: [Channel; 3] = [RED, GREEN, BLUE];

/// A color whose channels are log-uniform in `[lo, hi)`, each drawn apart.
fn log_color(rng: &mut SplitMix, lo: f64, hi: f64) -> Vec3 {
    Vec3::new(rng.log_range(lo, hi) as f32, rng.log_range(lo, hi) as f32, rng.log_range(lo, hi) as f32)
}

#[derive(Clone, Copy)]
struct Channel {
    index: usize,
    shift: u32,
    mantissa_bits: u32,
    max: f32,
}

impl Channel {
    /// Number of codes: 2^(5 + mantissa bits).
    fn codes(self) -> u32 {
        1 << (5 + self.mantissa_bits)
    }

    /// First code of exponent 31, the format's ∞/NaN, which the crate never
    /// writes ("no infinity kept"): every code below it is finite.
    fn first_special(self) -> u32 {
        31 << self.mantissa_bits
    }

    /// The value of `code` by the definition, in f64: subnormals
    /// `2⁻¹⁴ · m/2ᵏ`, normals `2^(e − 15) · (1 + m/2ᵏ)`. For exponent 31
    /// Direct3D reads ∞ or NaN; the crate reads the normal formula's
    /// continuation (its decoder keeps every output finite, as the GPU
    /// mirror needs), which this returns too.
    fn value(self, code: u32) -> f64 {
        let k = self.mantissa_bits;
        let e = (code >> k) as i32;
        let m = (code & ((1 << k) - 1)) as f64 / (1u32 << k) as f64;
        if e == 0 { 2f64.powi(-14) * m } else { 2f64.powi(e - 15) * (1.0 + m) }
    }

    fn get(self, c: Vec3) -> f32 {
        c[self.index]
    }

    fn with(self, mut c: Vec3, x: f32) -> Vec3 {
        c[self.index] = x;
        c
    }

    fn code_of(self, word: u32) -> u32 {
        (word >> self.shift) & (self.codes() - 1)
    }
}

#[test]
fn unpack_is_the_small_float_definition_on_every_code() {
    let mut rng = SplitMix(0x11_11_10);
    for ch in CHANNELS {
        for code in 0..ch.codes() {
            // The other two channels hold random codes, so a mask or shift
            // that leaks between channels shows.
            let noise = (rng.uniform() * 4294967296.0) as u32;
            let word = (noise & !((ch.codes() - 1) << ch.shift)) | (code << ch.shift);
            let got = unpack_r11g11b10(word);
            for other in CHANNELS {
                let want = other.value(other.code_of(word));
                assert_eq!(
                    other.get(got) as f64,
                    want,
                    "unpack({word:#010x}) channel {} (code {:#x})",
                    other.index,
                    other.code_of(word)
                );
            }
        }
    }
    // By hand: 1.0 is exponent 15, 2⁻¹⁴ the smallest normal, 2⁻²⁰ (red) and
    // 2⁻¹⁹ (blue) the smallest subnormals; R11_MAX and B10_MAX the top codes.
    assert_eq!(unpack_r11g11b10(0x3c0), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(unpack_r11g11b10(0x1e0 << 22), Vec3::new(0.0, 0.0, 1.0));
    assert_eq!(
        unpack_r11g11b10(0x040 | 0x001 << 11 | 0x001 << 22),
        Vec3::new(2f32.powi(-14), 2f32.powi(-20), 2f32.powi(-19))
    );
    assert_eq!(unpack_r11g11b10(0xf7fd_ffbf), Vec3::new(R11_MAX, R11_MAX, B10_MAX));
    assert_eq!((R11_MAX as f64, B10_MAX as f64), (RED.value(0x7bf), BLUE.value(0x3df)));
    // The smallest normal, exponent 1 and mantissa 0, in both formats.
    assert_eq!(UFLOAT_MIN_NORMAL as f64, RED.value(1 << 6));
    assert_eq!(UFLOAT_MIN_NORMAL as f64, BLUE.value(1 << 5));
}

#[test]
fn pack_returns_every_finite_code_and_never_writes_exponent_31() {
    let mut rng = SplitMix(0xB10);
    for ch in CHANNELS {
        for code in 0..ch.first_special() {
            let x = ch.value(code) as f32;
            assert_eq!(x as f64, ch.value(code), "every code is an f32");
            let alone = pack_r11g11b10(ch.with(Vec3::ZERO, x));
            assert_eq!(alone, code << ch.shift, "pack of channel {} = {x:e} alone", ch.index);
            // Beside random values in the other channels.
            let c = Vec3::new(rng.range(0.0, 4.0) as f32, rng.range(0.0, 4.0) as f32, rng.range(0.0, 4.0) as f32);
            let word = pack_r11g11b10(ch.with(c, x));
            assert_eq!(ch.code_of(word), code, "pack of channel {} = {x:e} beside {c:?}", ch.index);
        }
        // Anything at or above the top value, ∞ included, is the top code.
        for x in [ch.max, ch.max + 1.0, 65535.0, 65536.0, 1.0e6, f32::MAX, f32::INFINITY] {
            assert_eq!(
                ch.code_of(pack_r11g11b10(Vec3::splat(x))),
                ch.first_special() - 1,
                "channel {} of {x:e}",
                ch.index
            );
        }
    }
    // The largest word pack can write: every channel at its top code.
    assert_eq!(pack_r11g11b10(Vec3::splat(f32::INFINITY)), 0xf7fd_ffbf);
}

/// Ties to even between neighbouring codes, one f32 ULP either side to the
/// nearer. Two neighbouring values have ≤ 7 significant bits, so their
/// midpoint (≤ 8) is an exact f32. Above the top code the doc clamps, so
/// the midpoint toward the next exponent stays at the top code.
#[test]
fn pack_rounds_midpoints_to_even_and_neighbours_to_the_nearer() {
    for ch in CHANNELS {
        for lo in 0..ch.first_special() - 1 {
            let hi = lo + 1;
            let mid = 0.5 * (ch.value(lo) + ch.value(hi));
            let m = mid as f32;
            assert_eq!(m as f64, mid);
            let even = if lo & 1 == 0 { lo } else { hi };
            let code = |x: f32| ch.code_of(pack_r11g11b10(ch.with(Vec3::ZERO, x)));
            assert_eq!(code(m), even, "channel {} midpoint {mid:e} of {lo:#x}, {hi:#x}", ch.index);
            assert_eq!(code(f32::from_bits(m.to_bits() - 1)), lo, "channel {} just below {mid:e}", ch.index);
            assert_eq!(code(f32::from_bits(m.to_bits() + 1)), hi, "channel {} just above {mid:e}", ch.index);
        }
        let top = ch.first_special() - 1;
        let next = 2f64.powi(16); // the next value if the exponent went on
        let beyond = (0.5 * (ch.value(top) + next)) as f32;
        assert_eq!(ch.code_of(pack_r11g11b10(Vec3::splat(beyond))), top, "channel {} clamps, no ∞", ch.index);
    }
}

#[test]
fn pack_clamps_negative_and_nan_to_zero() {
    for x in [-0.0, -1.0e-30, -1.0, -65536.0, f32::NEG_INFINITY, f32::NAN, -f32::NAN, f32::from_bits(0x7f80_0001)] {
        assert_eq!(pack_r11g11b10(Vec3::splat(x)), 0, "pack(splat({x:e}))");
        for ch in CHANNELS {
            let word = pack_r11g11b10(ch.with(Vec3::ONE, x));
            assert_eq!(ch.code_of(word), 0, "channel {} of {x:e}", ch.index);
            assert_eq!(word, pack_r11g11b10(ch.with(Vec3::ONE, 0.0)), "the others untouched by {x:e}");
        }
    }
    // Below half the smallest subnormal (2⁻²¹ red/green, 2⁻²⁰ blue): 0.
    for x in [1.0e-30, f32::from_bits(1), 2f32.powi(-21)] {
        assert_eq!(pack_r11g11b10(Vec3::splat(x)), 0, "pack(splat({x:e}))");
    }
}

#[test]
fn channels_sit_in_their_documented_bits() {
    // Red bits 0..11, green 11..22, blue 22..32 (the doc comment), words by
    // hand: 1.0 = exponent 15 → red/green 15 << 6 = 0x3c0, blue 15 << 5 = 0x1e0;
    // 2.0 → 16 << 6 = 0x400; 0.5 → 14 << 5 = 0x1c0; 0.25 → 13 << 6 = 0x340;
    // 3.0 = 2 · 1.5 → 16 << 6 | 32 = 0x420; 1.5 → 15 << 5 | 16 = 0x1f0.
    for (c, word) in [
        (Vec3::new(1.0, 0.0, 0.0), 0x0000_03c0),
        (Vec3::new(0.0, 1.0, 0.0), 0x3c0 << 11),
        (Vec3::new(0.0, 0.0, 1.0), 0x1e0 << 22),
        (Vec3::new(1.0, 2.0, 0.5), 0x7020_03c0),
        (Vec3::new(0.25, 3.0, 1.5), 0x7c21_0340),
    ] {
        assert_eq!(pack_r11g11b10(c), word, "pack({c:?})");
        assert_eq!(unpack_r11g11b10(word), c, "unpack({word:#010x})");
    }
}

/// For random colors of every magnitude in range, each channel's code is a
/// nearest one (no neighbour strictly closer; exact ties to the even code),
/// and the error is within the documented bounds: relative 2⁻⁷ (red,
/// green) or 2⁻⁶ (blue) for x ≥ 2⁻¹⁴ (half the spacing 2^(e−k) over the
/// binade's bottom 2ᵉ, k = 6 or 5), absolute 2⁻²¹ or 2⁻²⁰ below (half the
/// subnormal spacing 2⁻¹⁴⁻ᵏ).
#[test]
fn pack_is_the_nearest_code_of_random_colors() {
    let mut rng = SplitMix(0x7E1E);
    for _ in 0..100_000 {
        let c = log_color(&mut rng, 1.0e-8, 65536.0);
        let word = pack_r11g11b10(c);
        for ch in CHANNELS {
            let x = (ch.get(c) as f64).min(ch.max as f64);
            let code = ch.code_of(word);
            assert!(code < ch.first_special(), "finite code for {x:e}");
            let got = ch.value(code);
            let d = (got - x).abs();
            for n in [code.wrapping_sub(1), code + 1] {
                if n >= ch.first_special() {
                    continue;
                }
                let dn = (ch.value(n) - x).abs();
                assert!(d <= dn, "channel {} of {x:e}: code {code:#x} ({got:e}), {n:#x} is nearer", ch.index);
                if d == dn {
                    assert_eq!(code & 1, 0, "channel {} of {x:e}: tie to the even code", ch.index);
                }
            }
            let k = ch.mantissa_bits as i32;
            let bound = if x >= 2f64.powi(-14) { x * 2f64.powi(-k - 1) } else { 2f64.powi(-15 - k) };
            assert!(d <= bound, "channel {} of {x:e}: error {d:e} > {bound:e}", ch.index);
        }
        assert_eq!(unpack_r11g11b10(word), unpack_r11g11b10(pack_r11g11b10(unpack_r11g11b10(word))), "idempotent");
    }
}

/// The dithered pack of a value written as ranks `0..n` of `n`: each code is
/// the value's own code or one of the two around it (by the definition's
/// spacing `2^(e − k)`), the codes never fall as the rank rises, and their
/// mean is within `step/(2n)` of the value, where rounding each to nearest
/// keeps up to half a step.
#[test]
fn dithered_codes_average_to_within_a_step_over_twice_the_count() {
    let mut rng = SplitMix(0xD1_7E);
    for round in 0..20_000 {
        let c = log_color(&mut rng, 1.0e-4, 60000.0);
        let n = [2, 3, 4, 5, 7, 8, 16][round % 7];
        let words: Vec<u32> = (0..n).map(|j| pack_r11g11b10_dithered(c, j, n)).collect();
        for ch in CHANNELS {
            let x = ch.get(c) as f64;
            let k = ch.mantissa_bits as i32;
            let step = 2f64.powi(x.log2().floor() as i32 - k);
            let lo = (x / step).floor() * step;
            let values: Vec<f64> = words.iter().map(|w| ch.value(ch.code_of(*w))).collect();
            for (j, v) in values.iter().enumerate() {
                assert!(
                    *v == lo || *v == lo + step,
                    "channel {} of {x:e}, rank {j} of {n}: {v:e} not {lo:e} or the next",
                    ch.index
                );
            }
            assert!(values.windows(2).all(|w| w[0] <= w[1]), "channel {} of {x:e}: {values:?}", ch.index);
            let mean = values.iter().sum::<f64>() / n as f64;
            let bound = step / (2 * n) as f64;
            assert!(
                (mean - x).abs() <= bound,
                "channel {} of {x:e} over {n}: mean {mean:e}, off by {:e} > {bound:e}",
                ch.index,
                (mean - x).abs()
            );
        }
    }
}

/// One value, the denormal codes, and the clamps are the nearest-even
/// pack's; a rank past the count is the last rank.
#[test]
fn dithered_pack_is_the_nearest_pack_where_it_documents_so() {
    let mut rng = SplitMix(0xD1_7F);
    for _ in 0..20_000 {
        let c = log_color(&mut rng, 1.0e-8, 65536.0);
        let j = (rng.log_range(1.0, 64.0) as u32).min(40);
        assert_eq!(pack_r11g11b10_dithered(c, j, 1), pack_r11g11b10(c), "one value: {c:?}");
        assert_eq!(pack_r11g11b10_dithered(c, j, 0), pack_r11g11b10(c), "count 0 is 1: {c:?}");
        let tiny = c * 1.0e-5 / 65536.0;
        assert_eq!(pack_r11g11b10_dithered(tiny, j % 8, 8), pack_r11g11b10(tiny), "denormal codes: {tiny:?}");
        assert_eq!(pack_r11g11b10_dithered(c, 16 + j, 16), pack_r11g11b10_dithered(c, 15, 16), "rank past 16: {c:?}");
        assert_eq!(
            pack_r11g11b10_dithered(c, j, 40),
            pack_r11g11b10_dithered(c, j.min(15), 16),
            "count past 16: {c:?}"
        );
    }
    for j in 0..8 {
        assert_eq!(pack_r11g11b10_dithered(Vec3::new(-1.0, f32::NAN, 0.0), j, 8), 0, "negative and NaN to 0");
        assert_eq!(pack_r11g11b10_dithered(Vec3::splat(f32::INFINITY), j, 8), 0xf7fd_ffbf, "the top codes, no ∞");
        assert_eq!(pack_r11g11b10_dithered(Vec3::splat(1.0), j, 8), pack_r11g11b10(Vec3::ONE), "a code itself");
    }
    // Half a step above 1 (red and green: 1 + 2⁻⁷): four of eight up.
    let half = Vec3::new(1.0078125, 1.0078125, 1.015625);
    let ups = (0..8).filter(|&j| pack_r11g11b10_dithered(half, j, 8) != pack_r11g11b10_dithered(half, 0, 8)).count();
    assert_eq!(ups, 4, "ranks 4..8 round up");
}
