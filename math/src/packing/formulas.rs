// The formulas of `agaa_math::packing`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Largest finite value of an 11-bit unsigned float (R11G11B10F red and
/// green): 2¹⁵ · (1 + 63/64) = 65024.
pub const R11_MAX: F = 65024.0;

/// Largest finite value of a 10-bit unsigned float (R11G11B10F blue):
/// 2¹⁵ · (1 + 31/32) = 64512.
pub const B10_MAX: F = 64512.0;

/// Smallest normal value of both unsigned floats: exponent field 1 of bias
/// 15, 2¹⁻¹⁵ = 2⁻¹⁴. Below it a code is denormal.
pub const UFLOAT_MIN_NORMAL: F = 1.0 / 16384.0;

/// `1` or `−1` by the sign of `x`, with `+1` for ±0 (octahedral folding must
/// not map a zero component to zero). Private helper of the twins.
#[inline]
pub fn sign_not_zero(x: F) -> F {
    if x >= 0.0 { 1.0 } else { -1.0 }
}

/// Octahedral encoding of a unit vector into `[−1, 1]²`.
///
/// `p = n.xy / (|n.x| + |n.y| + |n.z|)`; in the lower hemisphere the
/// triangles fold outward: `p = (1 − |p.yx|) · sign(p)`.
///
/// Source: Cigolle et al. 2014, "A Survey of Efficient Representations for
/// Independent Unit Vectors", JCGT 3(2), §3.1 (Listing 1). Stored as two f32,
/// so the round trip through [`oct_decode`] is good to a few ULP (the
/// 16-bit form loses 2⁻¹⁵). Domain: any `n`; the L1 norm is floored at
/// `MIN_LEN2`, so `n = 0` encodes as (0, 0), which decodes to +Z. WGSL twin:
/// `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `n` unit.
#[inline]
pub fn oct_encode(n: V3) -> V2 {
    let l1 = (n.x.abs() + n.y.abs() + n.z.abs()).max(MIN_LEN2);
    let p = V2::new(n.x / l1, n.y / l1);
    if n.z >= 0.0 { p } else { V2::new((1.0 - p.y.abs()) * sign_not_zero(p.x), (1.0 - p.x.abs()) * sign_not_zero(p.y)) }
}

/// Unit vector of an octahedral code: `v = (e, 1 − |e.x| − |e.y|)`, unfolded
/// where `v.z < 0`, then normalized.
///
/// Source: Cigolle et al. 2014, Listing 2. Domain: `e` in `[−1, 1]²`
/// (components are clamped there; NaN maps to −1); the result is unit: the
/// L1 norm of `v` is 1 before normalizing, folded or not, so its length is
/// at least 1/√3 and never needs the fallback.
/// WGSL twin: `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `e` in [-1, 1].
#[inline]
pub fn oct_decode(e: V2) -> V3 {
    let e = V2::new(clamp_nan_lo(e.x, -1.0, 1.0), clamp_nan_lo(e.y, -1.0, 1.0));
    let z = 1.0 - e.x.abs() - e.y.abs();
    let v = if z >= 0.0 {
        V3::new(e.x, e.y, z)
    } else {
        V3::new((1.0 - e.y.abs()) * sign_not_zero(e.x), (1.0 - e.x.abs()) * sign_not_zero(e.y), z)
    };
    normalize_or(v, V3::new(0.0, 0.0, 1.0))
}

/// An unsigned float of `mantissa_bits` bits of mantissa and 5 of exponent
/// (bias 15, no sign, no infinity kept), rounded to nearest even from
/// `x` clamped to `[0, max]` (NaN maps to 0). Private helper of the twins.
///
/// Normal range (x ≥ 2⁻¹⁴): the f32 bits are rebiased and the low
/// `23 − mantissa_bits` bits are rounded off, the carry running into the
/// exponent as it should. Below: the denormal code `round_even(x · 2^(14 + m))`,
/// exact since the scaling is by a power of two.
#[inline]
pub fn pack_ufloat(x: F, mantissa_bits: u32, max: F) -> u32 {
    let x = clamp_nan_lo(x, 0.0, max) as f32;
    let drop = 23 - mantissa_bits;
    if x < UFLOAT_MIN_NORMAL as f32 {
        let scale = (1u32 << (14 + mantissa_bits)) as f32;
        (x * scale).round_ties_even() as u32
    } else {
        let bits = x.to_bits();
        let exponent = (bits >> 23) + 15 - 127;
        let mantissa = bits & 0x007f_ffff;
        let kept = (exponent << mantissa_bits) | (mantissa >> drop);
        let rest = mantissa & ((1u32 << drop) - 1);
        let half = 1u32 << (drop - 1);
        if rest > half || (rest == half && (kept & 1) == 1) { kept + 1 } else { kept }
    }
}

/// The value of an unsigned float code (see [`pack_ufloat`]); exact. Private
/// helper of the twins.
#[inline]
pub fn unpack_ufloat(code: u32, mantissa_bits: u32) -> F {
    let exponent = (code >> mantissa_bits) & 31;
    let mantissa = code & ((1u32 << mantissa_bits) - 1);
    if exponent == 0 {
        (mantissa as f32 / (1u32 << (14 + mantissa_bits)) as f32) as F
    } else {
        f32::from_bits(((exponent + 127 - 15) << 23) | (mantissa << (23 - mantissa_bits))) as F
    }
}

/// Packs a linear HDR color into R11G11B10F bits: red in bits 0..11, green
/// 11..22, blue 22..32, each rounded to nearest even.
///
/// Source: the format of the seed's per-aggregate lit colors (Direct3D's
/// `DXGI_FORMAT_R11G11B10_FLOAT`, Vulkan's `B10G11R11_UFLOAT_PACK32` bit
/// order). Components are clamped to `[0, R11_MAX]` (red, green) and
/// `[0, B10_MAX]` (blue), NaN to 0: every input has a finite code. Relative
/// error ≤ 2⁻⁷ (red, green) and 2⁻⁶ (blue) in the normal range (x ≥ 2⁻¹⁴),
/// absolute ≤ 2⁻²¹ / 2⁻²⁰ below. WGSL twin: `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `c` in [1e-6, 60000] (log-uniform).
#[inline]
pub fn pack_r11g11b10(c: V3) -> u32 {
    pack_ufloat(c.x, 6, R11_MAX) | (pack_ufloat(c.y, 6, R11_MAX) << 11) | (pack_ufloat(c.z, 5, B10_MAX) << 22)
}

/// [`pack_ufloat`] with its rounding dithered across `count` values that
/// a mean will average (a pixel's samples). Value `rank` of them rounds up
/// when the part of a code step its mantissa drops is at least
/// `1 − (2·rank + 1)/(2·count)`: the thresholds are the midpoints of
/// `count` equal cells of the step, so of `count` equal values
/// `⌊count·part + ½⌋` round up, `count` minus that down, and their mean is
/// within `step/(2·count)` of `x` where each rounded to nearest is up to
/// half a step off. The comparison is `2·count·rest ≥ (2(count − rank) − 1)·2^drop`
/// on the dropped bits `rest` (both sides < 2²³): integer and exact on
/// every target. `count` is clamped to `[1, 16]` and `rank` to
/// `[0, count − 1]`; one value (`count` 1) and the denormal codes
/// (`x < 2⁻¹⁴`, at most 6·10⁻⁵ of linear light) round to nearest even as
/// [`pack_ufloat`] does. Private helper of the twins.
#[inline]
pub fn pack_ufloat_dithered(x: F, mantissa_bits: u32, max: F, rank: u32, count: u32) -> u32 {
    let n = count.clamp(1, 16);
    let [kept, up] = ufloat_dither(x, mantissa_bits, max, n);
    kept + u32::from(rank.min(n - 1) + up >= n)
}

/// [`pack_ufloat_dithered`]'s rounding decision for every rank of `count`
/// at once: `[kept, up]`, the code rounded down (to nearest even where it
/// does not dither) and how many of the top ranks round up, so rank `j`
/// rounds up iff `j + up ≥ count`. The comparison's right side
/// `(2(n − j) − 1)·2^drop` is a multiple of `2^drop`, so it is
/// `q ≥ 2(n − j) − 1` with `q = ⌊2·n·rest / 2^drop⌋`, and as `2(n − j) − 1`
/// is odd, `n − j ≤ ⌊(q + 1)/2⌋ = up`. The lighting pass decides it once
/// per aggregate for all its members (`wgsl/wgpu/src/light.wgsl`). Private
/// helper of the twins.
#[inline]
pub fn ufloat_dither(x: F, mantissa_bits: u32, max: F, count: u32) -> [u32; 2] {
    let n = count.clamp(1, 16);
    let c = clamp_nan_lo(x, 0.0, max) as f32;
    if n == 1 || c < UFLOAT_MIN_NORMAL as f32 {
        return [pack_ufloat(x, mantissa_bits, max), 0];
    }
    let drop = 23 - mantissa_bits;
    let bits = c.to_bits();
    let exponent = (bits >> 23) + 15 - 127;
    let mantissa = bits & 0x007f_ffff;
    let kept = (exponent << mantissa_bits) | (mantissa >> drop);
    let rest = mantissa & ((1u32 << drop) - 1);
    [kept, (((2 * n * rest) >> drop) + 1) >> 1]
}

/// [`pack_r11g11b10`] with each channel's rounding dithered as value
/// `rank` of `count` that a mean averages ([`pack_ufloat_dithered`]): a
/// color written to `count` samples of a pixel as ranks `0..count` resolves
/// to within `1/(2·count)` of a code step of it, where the same code
/// written `count` times keeps up to half a step. The per-sample colors of
/// the lighting pass (`wgsl/wgpu/src/light.wgsl`). WGSL twin:
/// `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `c` in [1e-6, 60000] (log-uniform), `rank` an integer in [0, 15], `count` an integer in [1, 16].
#[inline]
pub fn pack_r11g11b10_dithered(c: V3, rank: u32, count: u32) -> u32 {
    pack_ufloat_dithered(c.x, 6, R11_MAX, rank, count)
        | (pack_ufloat_dithered(c.y, 6, R11_MAX, rank, count) << 11)
        | (pack_ufloat_dithered(c.z, 5, B10_MAX, rank, count) << 22)
}

/// The color of R11G11B10F bits (see [`pack_r11g11b10`]); exact.
/// WGSL twin: `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `packed` an integer in [0, 4294967295].
#[inline]
pub fn unpack_r11g11b10(packed: u32) -> V3 {
    V3::new(unpack_ufloat(packed & 0x7ff, 6), unpack_ufloat((packed >> 11) & 0x7ff, 6), unpack_ufloat(packed >> 22, 5))
}

/// An unsigned normalized integer of `bits` bits (8 or 16 in the G-buffer;
/// any value is clamped to `[1, 16]`): `⌊0.5 + x (2ᵇ − 1)⌋` of `x` clamped
/// to `[0, 1]` (NaN maps to 0).
///
/// Source: WGSL's `pack4x8unorm`/`pack2x16unorm` per component, written out
/// so both sides of the mirror round alike (the builtins' rounding differs
/// between implementations). WGSL twin: `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `x` in [-0.1, 1.1], `bits` an integer in [8, 16].
#[inline]
pub fn unorm_bits(x: F, bits: u32) -> u32 {
    let max = ((1u32 << bits.clamp(1, 16)) - 1) as f32;
    (0.5 + max * saturate(x) as f32).floor() as u32
}

/// The value of an unsigned normalized integer: `v · (1/(2ᵇ − 1))`.
///
/// A product with the rounded reciprocal rather than WGSL's `v ÷ (2ᵇ − 1)`:
/// within 1.5 ULP of the quotient, and bit-identical on every target
/// (multiplication is correctly rounded everywhere; WGSL's division is not).
/// `bits` is clamped to `[1, 16]` as in [`unorm_bits`]. WGSL twin:
/// `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `code` an integer in [0, 65535], `bits` an integer in [16, 16].
#[inline]
pub fn unorm_value(code: u32, bits: u32) -> F {
    let max = ((1u32 << bits.clamp(1, 16)) - 1) as f32;
    (code as f32 * (1.0 / max)) as F
}

/// f32 → binary16 bits, rounded to nearest even; overflow to infinity, NaN
/// to a quiet NaN.
///
/// Source: IEEE 754-2008 binary16, written out (WGSL's `pack2x16float`
/// needs a capability naga does not grant by default, and leaves its
/// rounding to the implementation). Finite inputs of magnitude ≥ 65520
/// round to ±∞, as round-to-nearest-even requires. WGSL twin:
/// `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `x` in [1e-9, 70000] (log-uniform).
#[inline]
pub fn f16_bits(x: F) -> u32 {
    let b = (x as f32).to_bits();
    let sign = (b >> 16) & 0x8000;
    let abs = b & 0x7fff_ffff;
    if abs > 0x7f80_0000 {
        sign | 0x7e00
    } else if abs >= 0x477f_f000 {
        sign | 0x7c00
    } else if abs < 0x3880_0000 {
        // Below 2⁻¹⁴: a denormal half, |x| · 2²⁴ rounded to nearest even.
        sign | (f32::from_bits(abs) * 16_777_216.0).round_ties_even() as u32
    } else {
        let kept = (((abs >> 23) + 15 - 127) << 10) | ((abs >> 13) & 0x3ff);
        let rest = abs & 0x1fff;
        if rest > 0x1000 || (rest == 0x1000 && (kept & 1) == 1) { sign | (kept + 1) } else { sign | kept }
    }
}

/// The value of binary16 bits (the low 16 of `h`); exact, infinities and
/// NaNs included. WGSL twin: `wgsl/packing.wgsl`.
///
/// The registry's error bound holds for `h` an integer in [0, 31743].
#[inline]
pub fn f16_value(h: u32) -> F {
    let exponent = (h >> 10) & 31;
    let mantissa = h & 0x3ff;
    let magnitude = if exponent == 0 {
        (mantissa as f32 * (1.0 / 16_777_216.0)).to_bits()
    } else if exponent == 31 {
        0x7f80_0000 | (mantissa << 13)
    } else {
        ((exponent + 127 - 15) << 23) | (mantissa << 13)
    };
    f32::from_bits(magnitude | ((h & 0x8000) << 16)) as F
}
