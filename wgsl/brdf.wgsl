// UE4's standard shading model: Lambert diffuse plus GGX specular.
// Conventions: roughness R, α = R², a2 = α². Dot products are saturated on
// entry. Mirror: math/src/brdf.rs (doc comments there carry the sources).

// Smallest α²: 2⁻⁶³, so that (α²)² stays a normal f32.
// Mirror: math/src/brdf.rs MIN_A2
const MIN_A2: f32 = 0x1p-63f;

// Floor of vis_smith_joint_approx's denominator: 2⁻⁶².
// Mirror: math/src/brdf.rs MIN_VIS_DENOM
const MIN_VIS_DENOM: f32 = 0x1p-62f;

// α² clamped to [MIN_A2, 1]. Mirror: math/src/brdf.rs clamp_a2
fn clamp_a2(a2: f32) -> f32 {
    return clamp(a2, MIN_A2, 1.0);
}

// Fd = c_diff / π. Mirror: math/src/brdf.rs fd_lambert
fn fd_lambert(diffuse_color: vec3<f32>) -> vec3<f32> {
    return diffuse_color * (1.0 / PI);
}

// D(h) = α² / (π ((n·h)² (α² − 1) + 1)²), denominator as
// (1 − n·h)(1 + n·h) + (n·h)² α² to avoid cancellation at n·h → 1.
// Walter et al. 2007, eq. 33. Mirror: math/src/brdf.rs d_ggx
fn d_ggx(a2: f32, n_dot_h: f32) -> f32 {
    let a = clamp_a2(a2);
    let c = saturate(n_dot_h);
    let d = (1.0 - c) * (1.0 + c) + c * c * a;
    return a / (PI * d * d);
}

// UE4's exact separable Smith visibility G / (4 n·v n·l):
// 1 / ((n·v + √((n·v)²(1 − α²) + α²)) (n·l + √((n·l)²(1 − α²) + α²))).
// Mirror: math/src/brdf.rs vis_smith
fn vis_smith(a2: f32, n_dot_v: f32, n_dot_l: f32) -> f32 {
    let a = clamp_a2(a2);
    let nv = saturate(n_dot_v);
    let nl = saturate(n_dot_l);
    let vis_v = nv + sqrt(nv * (nv - nv * a) + a);
    let vis_l = nl + sqrt(nl * (nl - nl * a) + a);
    return 1.0 / (vis_v * vis_l);
}

// UE4's Vis_SmithJointApprox:
// 0.5 / (n·l (n·v (1 − α) + α) + n·v (n·l (1 − α) + α)).
// Mirror: math/src/brdf.rs vis_smith_joint_approx
fn vis_smith_joint_approx(a2: f32, n_dot_v: f32, n_dot_l: f32) -> f32 {
    let a = sqrt(clamp_a2(a2));
    let nv = saturate(n_dot_v);
    let nl = saturate(n_dot_l);
    let vis_v = nl * (nv * (1.0 - a) + a);
    let vis_l = nv * (nl * (1.0 - a) + a);
    return 0.5 / max(vis_v + vis_l, MIN_VIS_DENOM);
}

// F = sat(50 F0.g) Fc + (1 − Fc) F0, Fc = (1 − v·h)⁵ (Schlick 1994, UE4).
// Mirror: math/src/brdf.rs f_schlick
fn f_schlick(specular_color: vec3<f32>, v_dot_h: f32) -> vec3<f32> {
    let fc = pow5(1.0 - saturate(v_dot_h));
    return vec3<f32>(saturate(50.0 * specular_color.y) * fc) + specular_color * (1.0 - fc);
}

// c_diff = base (1 − metallic). Mirror: math/src/brdf.rs diffuse_color
fn diffuse_color(base_color: vec3<f32>, metallic: f32) -> vec3<f32> {
    let m = saturate(metallic);
    return base_color - base_color * m;
}

// F0 = 0.08 specular (1 − metallic) + base metallic.
// Mirror: math/src/brdf.rs specular_color
fn specular_color(base_color: vec3<f32>, metallic: f32, specular: f32) -> vec3<f32> {
    let m = saturate(metallic);
    let dielectric = vec3<f32>(0.08 * saturate(specular));
    return dielectric * (1.0 - m) + base_color * m;
}

// h = (v + l) / |v + l|, the zero vector when v = −l.
// Mirror: math/src/brdf.rs half_vector
fn half_vector(v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    let s = v + l;
    return s * (1.0 / sqrt(max(dot(s, s), MIN_LEN2)));
}

// L = (c_diff/π + D(h) Vis(v, l) F(v·h)) (n·l) for a light of unit illuminance.
// Mirror: math/src/brdf.rs standard_shading
fn standard_shading(diffuse_color: vec3<f32>, specular_color: vec3<f32>, a2: f32, n: vec3<f32>, v: vec3<f32>, l: vec3<f32>) -> vec3<f32> {
    let h = half_vector(v, l);
    let n_dot_l = saturate(dot(n, l));
    let n_dot_v = saturate(dot(n, v));
    let n_dot_h = saturate(dot(n, h));
    let v_dot_h = saturate(dot(v, h));
    let spec = d_ggx(a2, n_dot_h) * vis_smith(a2, n_dot_v, n_dot_l);
    return (fd_lambert(diffuse_color) + f_schlick(specular_color, v_dot_h) * spec) * n_dot_l;
}
