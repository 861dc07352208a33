// Octahedral unit vectors and R11G11B10F colors, bit-exact with Rust.
// Mirror: math/src/packing/formulas.rs

// Largest finite 11-bit and 10-bit unsigned floats (R11G11B10F), and
// their smallest normal value, 2⁻¹⁴.
// Mirror: math/src/packing/formulas.rs R11_MAX, B10_MAX, UFLOAT_MIN_NORMAL
const AGAA_R11_MAX: f32 = 65024.0;
const AGAA_B10_MAX: f32 = 64512.0;
const AGAA_UFLOAT_MIN_NORMAL: f32 = 1.0 / 16384.0;

// @private
// ±1 by the sign of x, +1 for ±0. Mirror: math/src/packing/formulas.rs sign_not_zero
fn agaa_sign_not_zero(x: f32) -> f32 {
    return select(-1.0, 1.0, x >= 0.0);
}

// p = n.xy / |n|₁, folded outward in the lower hemisphere (Cigolle et al. 2014).
// Mirror: math/src/packing/formulas.rs oct_encode
fn agaa_oct_encode(n: vec3<f32>) -> vec2<f32> {
    let l1 = max(abs(n.x) + abs(n.y) + abs(n.z), AGAA_MIN_LEN2);
    let p = vec2<f32>(n.x / l1, n.y / l1);
    if n.z >= 0.0 {
        return p;
    }
    return vec2<f32>((1.0 - abs(p.y)) * agaa_sign_not_zero(p.x), (1.0 - abs(p.x)) * agaa_sign_not_zero(p.y));
}

// v = (e, 1 − |e.x| − |e.y|), unfolded where v.z < 0, normalized.
// Mirror: math/src/packing/formulas.rs oct_decode
fn agaa_oct_decode(e: vec2<f32>) -> vec3<f32> {
    let c = clamp(e, vec2<f32>(-1.0), vec2<f32>(1.0));
    let z = 1.0 - abs(c.x) - abs(c.y);
    var v = vec3<f32>(c.x, c.y, z);
    if z < 0.0 {
        v = vec3<f32>((1.0 - abs(c.y)) * agaa_sign_not_zero(c.x), (1.0 - abs(c.x)) * agaa_sign_not_zero(c.y), z);
    }
    return agaa_normalize_or(v, vec3<f32>(0.0, 0.0, 1.0));
}

// @private
// Unsigned float with 5 exponent bits (bias 15) and mantissa_bits, rounded to
// nearest even from x clamped to [0, max].
// Mirror: math/src/packing/formulas.rs pack_ufloat
fn agaa_pack_ufloat(x: f32, mantissa_bits: u32, max_value: f32) -> u32 {
    let c = clamp(x, 0.0, max_value);
    let drop = 23u - mantissa_bits;
    if c < AGAA_UFLOAT_MIN_NORMAL {
        let scale = f32(1u << (14u + mantissa_bits));
        return u32(round(c * scale));
    }
    let bits = bitcast<u32>(c);
    let exponent = (bits >> 23u) + 15u - 127u;
    let mantissa = bits & 0x007fffffu;
    let kept = (exponent << mantissa_bits) | (mantissa >> drop);
    let rest = mantissa & ((1u << drop) - 1u);
    let half = 1u << (drop - 1u);
    if rest > half || (rest == half && (kept & 1u) == 1u) {
        return kept + 1u;
    }
    return kept;
}

// @private
// The value of an unsigned float code; exact.
// Mirror: math/src/packing/formulas.rs unpack_ufloat
fn agaa_unpack_ufloat(code: u32, mantissa_bits: u32) -> f32 {
    let exponent = (code >> mantissa_bits) & 31u;
    let mantissa = code & ((1u << mantissa_bits) - 1u);
    if exponent == 0u {
        return f32(mantissa) / f32(1u << (14u + mantissa_bits));
    }
    return bitcast<f32>(((exponent + 127u - 15u) << 23u) | (mantissa << (23u - mantissa_bits)));
}

// R11G11B10F bits: red 0..11, green 11..22, blue 22..32, round to nearest even.
// Mirror: math/src/packing/formulas.rs pack_r11g11b10
fn agaa_pack_r11g11b10(c: vec3<f32>) -> u32 {
    return agaa_pack_ufloat(c.x, 6u, AGAA_R11_MAX) | (agaa_pack_ufloat(c.y, 6u, AGAA_R11_MAX) << 11u)
        | (agaa_pack_ufloat(c.z, 5u, AGAA_B10_MAX) << 22u);
}

// @private
// agaa_pack_ufloat's rounding dithered as value rank of count that a mean
// averages: up when 2·count·rest ≥ (2(count − rank) − 1)·2^drop; count 1
// and denormal codes round to nearest even.
// Mirror: math/src/packing/formulas.rs pack_ufloat_dithered
fn agaa_pack_ufloat_dithered(x: f32, mantissa_bits: u32, max_value: f32, rank: u32, count: u32) -> u32 {
    let n = clamp(count, 1u, 16u);
    let d = agaa_ufloat_dither(x, mantissa_bits, max_value, n);
    return d.x + select(0u, 1u, min(rank, n - 1u) + d.y >= n);
}

// @private
// agaa_pack_ufloat_dithered's decision for every rank of count at once:
// (kept, up), the code rounded down (to nearest even where it does not
// dither) and how many of the top ranks round up: rank j rounds up iff
// j + up ≥ count (up = ⌊(⌊2·n·rest / 2^drop⌋ + 1)/2⌋, a shift: naga
// writes an integer division as a helper function).
// Mirror: math/src/packing/formulas.rs ufloat_dither
fn agaa_ufloat_dither(x: f32, mantissa_bits: u32, max_value: f32, count: u32) -> vec2<u32> {
    let n = clamp(count, 1u, 16u);
    let c = clamp(x, 0.0, max_value);
    if n == 1u || c < AGAA_UFLOAT_MIN_NORMAL {
        return vec2<u32>(agaa_pack_ufloat(x, mantissa_bits, max_value), 0u);
    }
    let drop = 23u - mantissa_bits;
    let bits = bitcast<u32>(c);
    let exponent = (bits >> 23u) + 15u - 127u;
    let mantissa = bits & 0x007fffffu;
    let kept = (exponent << mantissa_bits) | (mantissa >> drop);
    let rest = mantissa & ((1u << drop) - 1u);
    return vec2<u32>(kept, (((2u * n * rest) >> drop) + 1u) >> 1u);
}

// R11G11B10F bits with each channel's rounding dithered as value rank of
// count that a mean averages (a pixel's samples).
// Mirror: math/src/packing/formulas.rs pack_r11g11b10_dithered
fn agaa_pack_r11g11b10_dithered(c: vec3<f32>, rank: u32, count: u32) -> u32 {
    return agaa_pack_ufloat_dithered(c.x, 6u, AGAA_R11_MAX, rank, count)
        | (agaa_pack_ufloat_dithered(c.y, 6u, AGAA_R11_MAX, rank, count) << 11u)
        | (agaa_pack_ufloat_dithered(c.z, 5u, AGAA_B10_MAX, rank, count) << 22u);
}

// The color of R11G11B10F bits; exact.
// Mirror: math/src/packing/formulas.rs unpack_r11g11b10
fn agaa_unpack_r11g11b10(packed: u32) -> vec3<f32> {
    return vec3<f32>(agaa_unpack_ufloat(packed & 0x7ffu, 6u), agaa_unpack_ufloat((packed >> 11u) & 0x7ffu, 6u), agaa_unpack_ufloat(packed >> 22u, 5u));
}

// ⌊0.5 + x (2ᵇ − 1)⌋ of x clamped to [0, 1] (WGSL's pack*unorm, written out).
// Mirror: math/src/packing/formulas.rs unorm_bits
fn agaa_unorm_bits(x: f32, bits: u32) -> u32 {
    let max_value = f32((1u << clamp(bits, 1u, 16u)) - 1u);
    return u32(floor(0.5 + max_value * saturate(x)));
}

// v · (1/(2ᵇ − 1)): a product, bit-identical everywhere.
// Mirror: math/src/packing/formulas.rs unorm_value
fn agaa_unorm_value(code: u32, bits: u32) -> f32 {
    let max_value = f32((1u << clamp(bits, 1u, 16u)) - 1u);
    return f32(code) * (1.0 / max_value);
}

// f32 → binary16 bits, round to nearest even (|x| ≥ 65520 → ∞).
// Mirror: math/src/packing/formulas.rs f16_bits
fn agaa_f16_bits(x: f32) -> u32 {
    let b = bitcast<u32>(x);
    let sign = (b >> 16u) & 0x8000u;
    let a = b & 0x7fffffffu;
    if a > 0x7f800000u {
        return sign | 0x7e00u;
    }
    if a >= 0x477ff000u {
        return sign | 0x7c00u;
    }
    if a < 0x38800000u {
        return sign | u32(round(bitcast<f32>(a) * 16777216.0));
    }
    let kept = (((a >> 23u) + 15u - 127u) << 10u) | ((a >> 13u) & 0x3ffu);
    let rest = a & 0x1fffu;
    if rest > 0x1000u || (rest == 0x1000u && (kept & 1u) == 1u) {
        return sign | (kept + 1u);
    }
    return sign | kept;
}

// The value of binary16 bits (low 16 of h); exact.
// Mirror: math/src/packing/formulas.rs f16_value
fn agaa_f16_value(h: u32) -> f32 {
    let exponent = (h >> 10u) & 31u;
    let mantissa = h & 0x3ffu;
    var magnitude = ((exponent + 127u - 15u) << 23u) | (mantissa << 13u);
    if exponent == 0u {
        magnitude = bitcast<u32>(f32(mantissa) * (1.0 / 16777216.0));
    } else if exponent == 31u {
        magnitude = 0x7f800000u | (mantissa << 13u);
    }
    return bitcast<f32>(magnitude | ((h & 0x8000u) << 16u));
}
