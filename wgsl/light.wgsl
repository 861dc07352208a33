// Punctual lights: UE4's inverse-square falloff with a radius window.
// Mirror: math/src/light/formulas.rs

// 1 cm² in m²: UE4's "+1" of 1/(d² + 1), whose unit is the centimetre.
// Mirror: math/src/light/formulas.rs LIGHT_MIN_DIST2
const AGAA_LIGHT_MIN_DIST2: f32 = 1.0e-4;

// saturate(1 − (d²/r²)²)² / (d² + 10⁻⁴) (Karis 2013, eq. 9).
// Mirror: math/src/light/formulas.rs light_falloff
fn agaa_light_falloff(dist2: f32, inv_radius: f32) -> f32 {
    let d2 = max(dist2, 0.0);
    let x = d2 * (inv_radius * inv_radius);
    let window = saturate((1.0 - x) * (1.0 + x));
    return window * window / (d2 + AGAA_LIGHT_MIN_DIST2);
}
