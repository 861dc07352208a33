// Kaplanyan et al. 2016 curvature filtering, as the seed's three listings,
// with the fine derivatives as inputs (the fill pass computes them with
// dpdxFine/dpdyFine). Variance is added to α², not R (see the Rust twin).
// Mirror: math/src/kaplanyan.rs

// Floor of N·q before projecting onto the parallel plane: 2⁻¹⁰.
// Mirror: math/src/kaplanyan.rs MIN_HPP_DOT
const AGAA_MIN_HPP_DOT: f32 = 0.0009765625; // 2⁻¹⁰

// The seed's AgaKaplanyanRoughnessMaxFootprint and AgaKaplanyanRoughnessBoost.
// Mirror: math/src/kaplanyan.rs KAPLANYAN_MAX_FOOTPRINT, KAPLANYAN_BOOST
const AGAA_KAPLANYAN_MAX_FOOTPRINT: f32 = 0.3;
const AGAA_KAPLANYAN_BOOST: f32 = 2.0;

// One axis of the quad mean: v − ∂v ((p & 1) − ½). The seed's
// GetAgaAverageQuadNormal is two steps, x then y, the y-derivative taken of
// the x-corrected normal: the exact mean of the quad's four values.
// Mirror: math/src/kaplanyan.rs quad_mean_step
fn agaa_quad_mean_step(v: vec3<f32>, dv: vec3<f32>, pixel: u32) -> vec3<f32> {
    let offset = f32(pixel & 1u) - 0.5;
    return v - dv * offset;
}

// hpp = (h·S, h·T), h = q / (N·q), in the fragment's frame (N, S, T).
// Mirror: math/src/kaplanyan.rs kaplanyan_hpp
fn agaa_kaplanyan_hpp(normal: vec3<f32>, tangent: vec3<f32>, quad_normal: vec3<f32>) -> vec2<f32> {
    let frame_n = agaa_normalize_or(normal, vec3<f32>(0.0, 0.0, 1.0));
    let frame_s = agaa_normalize_or(tangent - frame_n * dot(frame_n, tangent), agaa_orthonormal_tangent(frame_n));
    let frame_t = cross(frame_n, frame_s);
    let h = quad_normal / max(dot(frame_n, quad_normal), AGAA_MIN_HPP_DOT);
    return vec2<f32>(dot(h, frame_s), dot(h, frame_t));
}

// min(max_footprint, (|∂hpp/∂x| + |∂hpp/∂y|) / 2).
// Mirror: math/src/kaplanyan.rs kaplanyan_rect
fn agaa_kaplanyan_rect(dhpp_dx: vec2<f32>, dhpp_dy: vec2<f32>, max_footprint: f32) -> vec2<f32> {
    let cap = max(max_footprint, 0.0);
    let r = (abs(dhpp_dx) + abs(dhpp_dy)) * 0.5;
    return vec2<f32>(min(r.x, cap), min(r.y, cap));
}

// α'² = α² + max(2 b r.x², 2 b r.y²), clamped to [MIN_A2, 1].
// Mirror: math/src/kaplanyan.rs kaplanyan_a2
fn agaa_kaplanyan_a2(a2: f32, rect: vec2<f32>, boost: f32) -> f32 {
    let cov = rect * rect * (2.0 * max(boost, 0.0));
    return agaa_clamp_a2(agaa_clamp_a2(a2) + max(cov.x, cov.y));
}
