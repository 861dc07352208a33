// Toksvig normal-map pre-filtering in α² (UE4's texture-compressor form).
// Mirror: math/src/toksvig.rs (the mip-chain builder is host-side only).

// Floor of toksvig_a2's denominator: 2⁻¹²⁶.
// Mirror: math/src/toksvig.rs MIN_TOKSVIG_DENOM
const MIN_TOKSVIG_DENOM: f32 = 0x1p-126f;

// Lengths within 2⁻²⁰ of 1 are rounding, not spread: they count as 1.
// Mirror: math/src/toksvig.rs TOKSVIG_LENGTH_SLACK
const TOKSVIG_LENGTH_SLACK: f32 = 0x1p-20f;

// α'² = (α²L + 2(1 − α²)(1 − L)) / (L + 2(1 − α²)(1 − L)), L = |N̄|
// (Toksvig 2005, eq. 2, in UE4's form multiplied through by L).
// Mirror: math/src/toksvig.rs toksvig_a2
fn toksvig_a2(a2: f32, normal_length: f32) -> f32 {
    let a = clamp_a2(a2);
    let l0 = saturate(normal_length);
    let len = select(l0, 1.0, l0 >= 1.0 - TOKSVIG_LENGTH_SLACK);
    let spread = 2.0 * (1.0 - a) * (1.0 - len);
    let num = a * len + spread;
    let den = max(len + spread, MIN_TOKSVIG_DENOM);
    return max(a, num / den);
}
