// A metallic-roughness material sampled in a G-buffer fill, to the sample
// agaa_gbuffer_encode takes. Composed after gbuffer, toksvig and kaplanyan.
// Mirror: math/src/material.rs

// normalize(T m.x + B m.y + N m.z) in the frame N = n/|n|, T = t
// Gram-Schmidt against N, B = s (N × T), s = −1 for a negative sign (glTF's
// TANGENT.w), +1 otherwise; m at any length. (The Rust twin falls back to
// N for a non-finite result; WGSL's inputs are finite, so no test here.)
// Mirror: math/src/material.rs material_normal
fn agaa_material_normal(normal: vec3<f32>, tangent: vec3<f32>, sign: f32, tangent_normal: vec3<f32>) -> vec3<f32> {
    let frame_n = agaa_normalize_or(normal, vec3<f32>(0.0, 0.0, 1.0));
    let frame_t = agaa_normalize_or(tangent - frame_n * dot(frame_n, tangent), agaa_orthonormal_tangent(frame_n));
    let frame_b = cross(frame_n, frame_t) * select(1.0, -1.0, sign < 0.0);
    let m = tangent_normal;
    return agaa_normalize_or(frame_t * m.x + frame_b * m.y + frame_n * m.z, frame_n);
}

// α² = R⁴ (R saturated), widened by Toksvig with the filtered normal's
// length, then by Kaplanyan over rect; 1 and vec2(0.0) apply neither.
// Mirror: math/src/material.rs material_a2
fn agaa_material_a2(roughness: f32, normal_length: f32, rect: vec2<f32>, boost: f32) -> f32 {
    let r = saturate(roughness);
    let a = r * r;
    return agaa_kaplanyan_a2(agaa_toksvig_a2(a * a, normal_length), rect, boost);
}

// The sample of a metallic-roughness material with no sample-level filter:
// the shading normal agaa_material_normal, α² agaa_material_a2(R, 1, 0, 0),
// the other fields as given (view space, positive view depth).
// Mirror: math/src/material.rs material_sample
fn agaa_material_sample(base_color: vec3<f32>, metallic: f32, roughness: f32, specular: f32, emissive: vec3<f32>, tangent_normal: vec3<f32>, normal: vec3<f32>, tangent: vec3<f32>, sign: f32, depth: f32, shadow: f32, shading_model: u32) -> AgaaGSample {
    let n = agaa_material_normal(normal, tangent, sign, tangent_normal);
    let a2 = agaa_material_a2(roughness, 1.0, vec2<f32>(0.0), 0.0);
    return AgaaGSample(n, depth, base_color, metallic, emissive, specular, a2, shadow, shading_model, 0u);
}
