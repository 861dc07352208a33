// UE4's standard shading model: Lambert diffuse plus GGX specular.
// Conventions: roughness R, α = R², a2 = α². Dot products are saturated on
// entry. Mirror: math/src/brdf.rs (doc comments there carry the sources).

// Smallest α²: 2⁻⁶³, so that (α²)² stays a normal f32.
// Mirror: math/src/brdf.rs MIN_A2
const AGAA_MIN_A2: f32 = 1.0842021724855044e-19; // 2⁻⁶³

// Bias added to |n·v| in standard_shading: 1e-5, UE4's (a back-facing shading
// normal is shaded as its mirror image, and n·v never reaches 0).
// Mirror: math/src/brdf.rs N_DOT_V_BIAS
const AGAA_N_DOT_V_BIAS: f32 = 1.0e-5;

// Floor of vis_smith_joint_approx's denominator: 2⁻⁶².
// Mirror: math/src/brdf.rs MIN_VIS_DENOM
const AGAA_MIN_VIS_DENOM: f32 = 2.168404344971009e-19; // 2⁻⁶²

// α² clamped to [MIN_A2, 1]. Mirror: math/src/brdf.rs clamp_a2
fn agaa_clamp_a2(a2: f32) -> f32 {
    return clamp(a2, AGAA_MIN_A2, 1.0);
}

// Fd = c_diff / π. Mirror: math/src/brdf.rs fd_lambert
fn agaa_fd_lambert(diffuse_color: vec3<f32>) -> vec3<f32> {
    return diffuse_color * (1.0 / AGAA_PI);
}

// D(h) = α² / (π ((n·h)² (α² − 1) + 1)²), denominator as
// (1 − n·h)(1 + n·h) + (n·h)² α² (no cancellation beyond the cosine's own).
// Walter et al. 2007, eq. 33. Mirror: math/src/brdf.rs d_ggx
fn agaa_d_ggx(a2: f32, n_dot_h: f32) -> f32 {
    let a = agaa_clamp_a2(a2);
    let c = saturate(n_dot_h);
    let d = (1.0 - c) * (1.0 + c) + c * c * a;
    return a / (AGAA_PI * d * d);
}

// D(h) = α² / (π (|n × h|² + (n·h)² α²)²): 1 − (n·h)² as |n × h|², which
// keeps its relative accuracy when n ≈ h (Filament's form); α²/π where n·h ≤ 0;
// the denominator floored at α², its minimum for unit vectors.
// Mirror: math/src/brdf.rs d_ggx_vec
fn agaa_d_ggx_vec(a2: f32, n: vec3<f32>, h: vec3<f32>) -> f32 {
    let a = agaa_clamp_a2(a2);
    let c = saturate(dot(n, h));
    let x = cross(n, h);
    let sin2 = select(1.0, dot(x, x), c > 0.0);
    let d = max(sin2 + c * c * a, a);
    return a / (AGAA_PI * d * d);
}

// UE4's exact separable Smith visibility G / (4 n·v n·l):
// 1 / ((n·v + √((n·v)²(1 − α²) + α²)) (n·l + √((n·l)²(1 − α²) + α²))).
// Mirror: math/src/brdf.rs vis_smith
fn agaa_vis_smith(a2: f32, n_dot_v: f32, n_dot_l: f32) -> f32 {
    let a = agaa_clamp_a2(a2);
    let nv = saturate(n_dot_v);
    let nl = saturate(n_dot_l);
    let vis_v = nv + sqrt(nv * (nv - nv * a) + a);
    let vis_l = nl + sqrt(nl * (nl - nl * a) + a);
    return 1.0 / (vis_v * vis_l);
}

// UE4's Vis_SmithJointApprox:
// 0.5 / (n·l (n·v (1 − α) + α) + n·v (n·l (1 − α) + α)).
// Mirror: math/src/brdf.rs vis_smith_joint_approx
fn agaa_vis_smith_joint_approx(a2: f32, n_dot_v: f32, n_dot_l: f32) -> f32 {
    let a = sqrt(agaa_clamp_a2(a2));
    let nv = saturate(n_dot_v);
    let nl = saturate(n_dot_l);
    let vis_v = nl * (nv * (1.0 - a) + a);
    let vis_l = nv * (nl * (1.0 - a) + a);
    return 0.5 / max(vis_v + vis_l, AGAA_MIN_VIS_DENOM);
}

// F = sat(50 F0.g) Fc + (1 − Fc) F0, Fc = (1 − v·h)⁵ (Schlick 1994, UE4).
// Mirror: math/src/brdf.rs f_schlick
fn agaa_f_schlick(specular_color: vec3<f32>, v_dot_h: f32) -> vec3<f32> {
    let x = saturate(v_dot_h);
    let m = 1.0 - x;
    let fc = agaa_pow5(m);
    // 1 − Fc without cancellation: x(1 + m + m² + m³ + m⁴).
    let one_minus_fc = x * (1.0 + m * (1.0 + m * (1.0 + m * (1.0 + m))));
    return vec3<f32>(saturate(50.0 * specular_color.y) * fc) + specular_color * one_minus_fc;
}

// c_diff = base (1 − metallic). Mirror: math/src/brdf.rs diffuse_color
fn agaa_diffuse_color(base_color: vec3<f32>, metallic: f32) -> vec3<f32> {
    return base_color * (1.0 - saturate(metallic));
}

// F0 = 0.08 specular (1 − metallic) + base metallic.
// Mirror: math/src/brdf.rs specular_color
fn agaa_specular_color(base_color: vec3<f32>, metallic: f32, specular: f32) -> vec3<f32> {
    let m = saturate(metallic);
    let dielectric = vec3<f32>(0.08 * saturate(specular));
    return dielectric * (1.0 - m) + base_color * m;
}

// h = (v + l) / |v + l|, the zero vector when v = −l.
// Mirror: math/src/brdf.rs half_vector
fn agaa_half_vector(v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    let s = v + l;
    return s * (1.0 / sqrt(max(dot(s, s), AGAA_MIN_LEN2)));
}

// L = (c_diff/π + D(h) Vis(v, l) F(v·h)) (n·l) for a light of unit illuminance,
// n·v = saturate(|n·v| + N_DOT_V_BIAS), D from the vectors (d_ggx_vec).
// Mirror: math/src/brdf.rs standard_shading
fn agaa_standard_shading(diffuse_color: vec3<f32>, specular_color: vec3<f32>, a2: f32, n: vec3<f32>, v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    let h = agaa_half_vector(v, l);
    let n_dot_l = saturate(dot(n, l));
    let n_dot_v = saturate(abs(dot(n, v)) + AGAA_N_DOT_V_BIAS);
    let v_dot_h = saturate(dot(v, h));
    // n·l multiplies D·Vis before F does (no overflow short of the result's).
    let spec = agaa_d_ggx_vec(a2, n, h) * agaa_vis_smith(a2, n_dot_v, n_dot_l) * n_dot_l;
    return agaa_fd_lambert(diffuse_color) * n_dot_l + agaa_f_schlick(specular_color, v_dot_h) * spec;
}

// The second shading model: wrapped Lambert, c_diff/π · saturate((n·l + w)/(1 + w)).
// Mirror: math/src/brdf/formulas.rs wrap_shading
fn agaa_wrap_shading(diffuse_color: vec3<f32>, wrap: f32, n: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    let w = max(wrap, 0.0);
    return agaa_fd_lambert(diffuse_color) * saturate((dot(n, l) + w) / (1.0 + w));
}
