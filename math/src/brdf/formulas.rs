// The formulas of `agaa_math::brdf`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// Smallest α² any BRDF function uses: 2⁻⁶³.
///
/// At n·h = 1 the GGX denominator is (α²)², which must stay a normal f32
/// (≥ 2⁻¹²⁶) so that lavapipe does not flush it to 0: α² ≥ 2⁻⁶³. Then
/// D ≤ 1/(π·2⁻⁶³) ≈ 2.9e18 and Vis_Smith ≤ 1/α² = 2⁶³, and their product
/// (≈ 2.7e37) is still below f32::MAX (3.4e38).
pub const MIN_A2: F = 1.0 / 9223372036854775808.0;

/// Bias added to |n·v| in [`standard_shading`]: 10⁻⁵, UE4's.
///
/// UE4 (`ShadingModels.ush`, `StandardShading`'s callers) shades with
/// `n·v = saturate(|n·v| + 1e-5)`: a shading normal that faces away from
/// the viewer (common with normal maps, whose normals are not the
/// geometric one) is lit as its mirror image instead of going black, and
/// n·v never reaches 0, so Vis_Smith's view factor stays ≥ 1e-5 + α.
/// 1e-5 is far below any visible n·v and far above f32's ε at 1.
pub const N_DOT_V_BIAS: F = 1.0e-5;

/// Floor of the denominator of [`vis_smith_joint_approx`]: 2⁻⁶².
///
/// The denominator is 0 only at n·v = n·l = 0; the floor caps the result
/// at 0.5·2⁶² = 2⁶¹, below the 2⁶³ that [`vis_smith`] reaches there, so the
/// specular product stays finite for the same reason as [`MIN_A2`].
pub const MIN_VIS_DENOM: F = 1.0 / 4611686018427387904.0;

/// Clamps α² to the domain every BRDF function accepts: `[MIN_A2, 1]`.
///
/// NaN and −∞ map to [`MIN_A2`], +∞ to 1.
///
/// The registry's error bound holds for `a2` in [-1, 2].
#[inline]
pub fn clamp_a2(a2: F) -> F {
    clamp_nan_lo(a2, MIN_A2, 1.0)
}

/// Lambertian diffuse: `Fd = c_diff / π`.
///
/// Source: UE4 `BRDF.ush`, `Diffuse_Lambert`. Defined for every input;
/// the caller multiplies by n·l. WGSL twin: `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `diffuse_color` in [0, 1].
#[inline]
pub fn fd_lambert(diffuse_color: V3) -> V3 {
    diffuse_color * (1.0 / PI)
}

/// GGX / Trowbridge-Reitz normal distribution.
///
/// `D(h) = α² / (π ((n·h)² (α² − 1) + 1)²)`
///
/// Source: Walter et al. 2007, "Microfacet Models for Refraction", eq. 33;
/// UE4 `D_GGX`. The denominator is evaluated as
/// `(1 − n·h)(1 + n·h) + (n·h)² α²`, which adds only rounding error to
/// the given cosine near n·h = 1, where UE4's `(n·h·α² − n·h)·n·h + 1`
/// cancels. It cannot recover what the cosine itself lost: a dot product
/// near 1 carries an absolute error of ~ε, i.e. a relative error of
/// ~ε/(1 − n·h) in 1 − n·h, which D amplifies by up to 4/α² at its peak.
/// Where the vectors are at hand, [`d_ggx_vec`] takes `|n × h|²` instead
/// (Filament's form) and does not lose it. Domain: `a2` is clamped to `[MIN_A2, 1]`,
/// `n_dot_h` saturated to `[0, 1]`; the result is finite and ≤ 1/(π·MIN_A2).
/// WGSL twin: `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n_dot_h` = 1 − δ, δ in [6e-8, 1.05] (log-uniform).
#[inline]
pub fn d_ggx(a2: F, n_dot_h: F) -> F {
    let a2 = clamp_a2(a2);
    let n_dot_h = saturate(n_dot_h);
    let d = (1.0 - n_dot_h) * (1.0 + n_dot_h) + n_dot_h * n_dot_h * a2;
    a2 / (PI * d * d)
}

/// GGX normal distribution from the vectors, with `1 − (n·h)²` computed as
/// `|n × h|²`.
///
/// `D(h) = α² / (π (|n × h|² + (n·h)² α²)²)`
///
/// Source: Walter et al. 2007, eq. 33, in Filament's form (`D_GGX` in
/// `brdf.fs`, "Lagarde's trick"): `|n × h|²` has a relative error of a few
/// ε even when n ≈ h, while `1 − (n·h)²` from a rounded cosine has an
/// absolute one. The error of D is then ~ε/α relative at its peak (the
/// conditioning of D in the angle between n and h), against ~ε/α² for
/// [`d_ggx`] of a computed cosine: at α² = 10⁻⁴ a factor ~10² at the peak.
/// It costs a cross product and its squared length more than
/// `d_ggx(a2, n.dot(h))`, a small share of [`standard_shading`], which uses
/// it (`bench/benches/brdf.rs` times both; `bench/docs/performance.md`).
/// Domain: unit `n`,
/// `h`; `a2` clamped to `[MIN_A2, 1]`; where n·h ≤ 0 the value is
/// `d_ggx(a2, 0) = α²/π`, as [`d_ggx`] of the saturated cosine. For unit vectors the denominator
/// `d = 1 − (n·h)²(1 − α²)` is ≥ α²; it is floored there, which changes
/// nothing for unit vectors and keeps D ≤ 1/(π α²) for any others (a
/// tiny or zero `n` or `h`, where both terms underflow). WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n` unit, `h` unit, half uniform and half at 1 − cos θ in [1e-14, 2] (log-uniform) from `n`.
#[inline]
pub fn d_ggx_vec(a2: F, n: V3, h: V3) -> F {
    let a2 = clamp_a2(a2);
    let n_dot_h = saturate(n.dot(h));
    let n_cross_h = n.cross(h);
    let sin2 = if n_dot_h > 0.0 { n_cross_h.dot(n_cross_h) } else { 1.0 };
    let d = (sin2 + n_dot_h * n_dot_h * a2).max(a2);
    a2 / (PI * d * d)
}

/// UE4's exact separable Smith visibility for GGX, `G / (4 n·v n·l)`.
///
/// `Vis = 1 / ((n·v + √((n·v)²(1 − α²) + α²)) (n·l + √((n·l)²(1 − α²) + α²)))`
///
/// Source: Smith 1967; Walter et al. 2007, eq. 34 with the 4 n·v n·l folded
/// in; UE4 `Vis_Smith` (the one the seed's timings used). Domain: `a2` in
/// `[MIN_A2, 1]`, dot products saturated; at n·v = n·l = 0 the value is
/// 1/α², finite. WGSL twin: `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n_dot_v` in [1e-8, 1] (log-uniform), `n_dot_l` in [1e-8, 1] (log-uniform).
#[inline]
pub fn vis_smith(a2: F, n_dot_v: F, n_dot_l: F) -> F {
    let a2 = clamp_a2(a2);
    let n_dot_v = saturate(n_dot_v);
    let n_dot_l = saturate(n_dot_l);
    let vis_v = n_dot_v + (n_dot_v * (n_dot_v - n_dot_v * a2) + a2).sqrt();
    let vis_l = n_dot_l + (n_dot_l * (n_dot_l - n_dot_l * a2) + a2).sqrt();
    1.0 / (vis_v * vis_l)
}

/// UE4's approximation of height-correlated Smith visibility.
///
/// `Vis ≈ 0.5 / (n·l (n·v (1 − α) + α) + n·v (n·l (1 − α) + α))`
///
/// Source: Heitz 2014, "Understanding the Masking-Shadowing Function",
/// approximated as in UE4 `Vis_SmithJointApprox` (Karis). On a 201³ grid
/// over α² ∈ [10⁻⁴, 1] and n·v, n·l ∈ [0, 1] (`math/tests/all/brdf.rs` asserts each bound):
/// against the separable [`vis_smith`] the shadowing term `G = 4(n·v)(n·l)Vis`
/// differs by at most 0.223 (at grazing n·v = n·l ≈ 0.02, smooth α²: the
/// separable form double-counts correlated masking); against the exact
/// height-correlated Smith the relative error is at most 0.29 (at
/// n·v = n·l = 0.01, α² = 10⁻⁴) and 0.26 for n·v, n·l ≥ 0.1. Domain as [`vis_smith`];
/// the denominator is floored at [`MIN_VIS_DENOM`]. WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n_dot_v` in [1e-8, 1] (log-uniform), `n_dot_l` in [1e-8, 1] (log-uniform).
#[inline]
pub fn vis_smith_joint_approx(a2: F, n_dot_v: F, n_dot_l: F) -> F {
    let a = clamp_a2(a2).sqrt();
    let n_dot_v = saturate(n_dot_v);
    let n_dot_l = saturate(n_dot_l);
    let vis_v = n_dot_l * (n_dot_v * (1.0 - a) + a);
    let vis_l = n_dot_v * (n_dot_l * (1.0 - a) + a);
    0.5 / (vis_v + vis_l).max(MIN_VIS_DENOM)
}

/// Schlick's Fresnel with UE4's specular-occlusion term.
///
/// `F = sat(50 F0.g) Fc + (1 − Fc) F0`, `Fc = (1 − v·h)⁵`
///
/// Source: Schlick 1994, eq. 15; UE4 `F_Schlick` (an F0 below 0.02, where
/// 50 F0.g falls under 1, is treated as pre-baked occlusion and darkens the
/// grazing term). Domain:
/// `v_dot_h` saturated; F(1) = F0, F(0) = sat(50 F0.g). `1 − Fc` is
/// computed as `x(1 + m + m² + m³ + m⁴)`, `x = v·h`, `m = 1 − x`, a sum of
/// non-negative terms: `1 − pow5(m)` cancels as `v·h → 0` and turned pow5's
/// 4 ULP of `Fc` into 30 ULP of an F0-dominated result. WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `specular_color` in [0, 1], `v_dot_h` in [-0.05, 1].
#[inline]
pub fn f_schlick(specular_color: V3, v_dot_h: F) -> V3 {
    let x = saturate(v_dot_h);
    let m = 1.0 - x;
    let fc = pow5(m);
    let one_minus_fc = x * (1.0 + m * (1.0 + m * (1.0 + m * (1.0 + m))));
    V3::splat(saturate(50.0 * specular_color.y) * fc) + specular_color * one_minus_fc
}

/// Diffuse color of the metallic workflow: `c_diff = base (1 − metallic)`.
///
/// Source: UE4 `DiffuseColor = BaseColor - BaseColor * Metallic`,
/// evaluated as `base · (1 − m)`: 1 − m is exact for m ≥ ½ (Sterbenz), so
/// the result is within 1.5 ULP for every m, where UE4's difference
/// cancels as m → 1 and keeps the product's absolute rounding error.
/// `metallic` is saturated. WGSL twin: `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `base_color` in [0, 1], `metallic` in [0, 1].
#[inline]
pub fn diffuse_color(base_color: V3, metallic: F) -> V3 {
    base_color * (1.0 - saturate(metallic))
}

/// Specular color F0 of the metallic workflow:
/// `F0 = lerp(0.08 specular, base, metallic)`.
///
/// Source: UE4 `ComputeF0`; `specular = 0.5` gives the dielectric F0 of
/// 0.04. Written `d (1 − m) + base m` so both ends are exact.
/// `metallic` and `specular` are saturated. WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `base_color` in [0, 1], `metallic` in [0, 1], `specular` in
/// [0, 1].
#[inline]
pub fn specular_color(base_color: V3, metallic: F, specular: F) -> V3 {
    let metallic = saturate(metallic);
    let dielectric = V3::splat(0.08 * saturate(specular));
    dielectric * (1.0 - metallic) + base_color * metallic
}

/// Normalized half vector `h = (v + l) / |v + l|`.
///
/// Domain: unit `v`, `l`. At v = −l the sum is zero; its squared length is
/// floored at `MIN_LEN2` and `h` is the zero vector, so every dot product
/// with it is 0 and the BRDF built on it is finite. WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `v` unit, `l` unit.
#[inline]
pub fn half_vector(v: V3, l: V3) -> V3 {
    let s = v + l;
    s * (1.0 / s.length_squared().max(MIN_LEN2).sqrt())
}

/// Radiance reflected toward `v` by UE4's standard shading model from a
/// directional light of unit illuminance arriving from `l`.
///
/// `L = (c_diff/π + D(h) Vis(v, l) F(v·h)) (n·l)`, with
/// `n·v = saturate(|n·v| + N_DOT_V_BIAS)`
///
/// Source: UE4 `StandardShading` times n·l (the light's color and shadow
/// are the caller's), with UE4's treatment of n·v ([`N_DOT_V_BIAS`]: a
/// back-facing shading normal is shaded as if it faced the viewer) and D
/// from [`d_ggx_vec`], accurate at the peak of glossy lobes. Domain: unit
/// `n`, `v`, `l`; `a2` clamped to `[MIN_A2, 1]`. The result is finite:
/// D·Vis ≤ 2.7e37 (see [`MIN_A2`]) and it is exactly 0 when n·l ≤ 0.
/// WGSL twin: `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `diffuse_color` in [0, 1], `specular_color` in [0, 1], `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n` unit, `v` unit, `l` unit, half uniform and half the mirror of `v` about a half vector at 1 − cos θ in [1e-14, 2] (log-uniform) from `n`.
#[inline]
pub fn standard_shading(diffuse_color: V3, specular_color: V3, a2: F, n: V3, v: V3, l: V3) -> V3 {
    let h = half_vector(v, l);
    let n_dot_l = saturate(n.dot(l));
    let n_dot_v = saturate(n.dot(v).abs() + N_DOT_V_BIAS);
    let v_dot_h = saturate(v.dot(h));
    // n·l multiplies D·Vis (≤ 2.7e37, see MIN_A2) before F does, so the
    // product overflows only where the result itself is past f32::MAX.
    let spec = d_ggx_vec(a2, n, h) * vis_smith(a2, n_dot_v, n_dot_l) * n_dot_l;
    fd_lambert(diffuse_color) * n_dot_l + f_schlick(specular_color, v_dot_h) * spec
}

/// Radiance of the second shading model (id 1): wrapped Lambert, no
/// specular, for a light of unit illuminance from `l`.
///
/// `L = c_diff/π · saturate((n·l + w) / (1 + w))`
///
/// Source: Green 2004, "Real-Time Approximations to Subsurface Scattering",
/// GPU Gems ch. 16 (wrap lighting); UE4's cloth and subsurface models use
/// the same wrap. The cheapest model whose response differs visibly from
/// [`standard_shading`]: light reaches past the terminator and there is no
/// highlight, so an aggregate that mixed the two models would show it.
/// Domain: unit `n`, `l`; `wrap` floored at 0 (0 is Lambert). WGSL twin:
/// `wgsl/brdf.wgsl`.
///
/// The registry's error bound holds for `diffuse_color` in [0, 1], `wrap` in [0, 1], `n` unit, `l` unit.
#[inline]
pub fn wrap_shading(diffuse_color: V3, wrap: F, n: V3, l: V3) -> V3 {
    let w = wrap.max(0.0);
    fd_lambert(diffuse_color) * saturate((n.dot(l) + w) / (1.0 + w))
}
