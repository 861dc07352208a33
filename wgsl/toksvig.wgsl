// Toksvig normal-map pre-filtering in α²: α'² = α² + (1 − α²) tan² θ̄, cos θ̄ = |N̄|.
// Mirror: math/src/toksvig.rs (the mip-chain builder is host-side only).

// Lengths within 2⁻²⁰ of 1 are rounding, not spread: they count as 1.
// Mirror: math/src/toksvig.rs TOKSVIG_LENGTH_SLACK
const AGAA_TOKSVIG_LENGTH_SLACK: f32 = 9.5367431640625e-7; // 2⁻²⁰

// α'² = min(1, (α²L² + (1 − α²)(1 − L)(1 + L)) / L²), L = |N̄|; the cap is
// tested before the division, so L = 0 needs no guard.
// Mirror: math/src/toksvig.rs toksvig_a2
fn agaa_toksvig_a2(a2: f32, normal_length: f32) -> f32 {
    let a = agaa_clamp_a2(a2);
    let l0 = saturate(normal_length);
    let len = select(l0, 1.0, l0 >= 1.0 - AGAA_TOKSVIG_LENGTH_SLACK);
    let len2 = len * len;
    let num = a * len2 + (1.0 - a) * ((1.0 - len) * (1.0 + len));
    if num >= len2 {
        return 1.0;
    }
    return max(a, num / len2);
}
