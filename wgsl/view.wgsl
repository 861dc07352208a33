// View-space position rebuilt at the pixel centre from a view depth
// (view space looks down −Z, ndc +Y up). Mirror: math/src/view.rs

// p = (ndc.x tan(fov_x/2) z, ndc.y tan(fov_y/2) z, −z).
// Mirror: math/src/view.rs view_position
fn agaa_view_position(ndc: vec2<f32>, view_depth: f32, tan_half_fov: vec2<f32>) -> vec3<f32> {
    let xy = ndc * tan_half_fov * view_depth;
    return vec3<f32>(xy.x, xy.y, -view_depth);
}
