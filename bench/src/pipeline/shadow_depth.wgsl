// The sun's shadow map: depth only, orthographic from the light.
// Rust twin: the ray caster's shadow rays (bench/src/scene/raycast.rs sunlit).

@group(0) @binding(0) var<uniform> shadow_view_proj: mat4x4<f32>;

@vertex
fn shadow_vs(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    return shadow_view_proj * vec4<f32>(position, 1.0);
}
