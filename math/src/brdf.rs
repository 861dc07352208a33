//! UE4's standard shading model: Lambert diffuse plus GGX specular.
//!
//! Conventions (DESIGN.md): `roughness` is perceptual R, `a = R²` is GGX α,
//! `a2 = α²`; every function that UE4 passes `a2` to takes `a2`. Dot products
//! are saturated to `[0, 1]` on entry (NaN maps to 0), the way UE4's callers
//! pass `saturate(dot(..))`.
//!
//! WGSL twin: `wgsl/brdf.wgsl`.

crate::twin::twin! {
    /// Smallest α² any BRDF function uses: 2⁻⁶³.
    ///
    /// At n·h = 1 the GGX denominator is (α²)², which must stay a normal f32
    /// (≥ 2⁻¹²⁶) so that lavapipe does not flush it to 0: α² ≥ 2⁻⁶³. Then
    /// D ≤ 1/(π·2⁻⁶³) ≈ 2.9e18 and Vis_Smith ≤ 1/α² = 2⁶³, and their product
    /// (≈ 2.7e37) is still below f32::MAX (3.4e38).
    pub const MIN_A2: F = 1.0 / 9223372036854775808.0;

    /// Floor of the denominator of [`vis_smith_joint_approx`]: 2⁻⁶².
    ///
    /// The denominator is 0 only at n·v = n·l = 0; the floor caps the result
    /// at 0.5·2⁶² = 2⁶¹, below the 2⁶³ that [`vis_smith`] reaches there, so the
    /// specular product stays finite for the same reason as [`MIN_A2`].
    pub const MIN_VIS_DENOM: F = 1.0 / 4611686018427387904.0;

    /// Clamps α² to the domain every BRDF function accepts: `[MIN_A2, 1]`.
    ///
    /// NaN and −∞ map to [`MIN_A2`], +∞ to 1.
    #[inline]
    pub fn clamp_a2(a2: F) -> F {
        clamp_nan_lo(a2, MIN_A2, 1.0)
    }

    /// Lambertian diffuse: `Fd = c_diff / π`.
    ///
    /// Source: UE4 `BRDF.ush`, `Diffuse_Lambert`. Defined for every input;
    /// the caller multiplies by n·l. WGSL twin: `wgsl/brdf.wgsl`.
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
    /// `(1 − n·h)(1 + n·h) + (n·h)² α²`, which is exact to rounding near
    /// n·h = 1 where UE4's `(n·h·α² − n·h)·n·h + 1` cancels (the scalar form of
    /// Filament's |n × h|² trick). Domain: `a2` is clamped to `[MIN_A2, 1]`,
    /// `n_dot_h` saturated to `[0, 1]`; the result is finite and ≤ 1/(π·MIN_A2).
    /// WGSL twin: `wgsl/brdf.wgsl`.
    #[inline]
    pub fn d_ggx(a2: F, n_dot_h: F) -> F {
        let a2 = clamp_a2(a2);
        let n_dot_h = saturate(n_dot_h);
        let d = (1.0 - n_dot_h) * (1.0 + n_dot_h) + n_dot_h * n_dot_h * a2;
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
    /// approximated as in UE4 `Vis_SmithJointApprox` (Karis). Measured on a
    /// 201³ grid over α² ∈ [10⁻⁴, 1] and n·v, n·l ∈ [0, 1] (`tests/brdf.rs`):
    /// against the separable [`vis_smith`] the shadowing term `G = 4(n·v)(n·l)Vis`
    /// differs by at most 0.223 (at grazing n·v = n·l ≈ 0.02, smooth α²: the
    /// separable form double-counts correlated masking); against the exact
    /// height-correlated Smith the relative error is at most 0.29 (at
    /// n·v = n·l = 0.01, α² = 10⁻⁴) and 0.26 for n·v, n·l ≥ 0.1. Domain as [`vis_smith`];
    /// the denominator is floored at [`MIN_VIS_DENOM`]. WGSL twin:
    /// `wgsl/brdf.wgsl`.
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
    /// Source: Schlick 1994, eq. 15; UE4 `F_Schlick` (anything below 2% F0 is
    /// treated as pre-baked occlusion and darkens the grazing term). Domain:
    /// `v_dot_h` saturated; F(1) = F0, F(0) = sat(50 F0.g). WGSL twin:
    /// `wgsl/brdf.wgsl`.
    #[inline]
    pub fn f_schlick(specular_color: V3, v_dot_h: F) -> V3 {
        let fc = pow5(1.0 - saturate(v_dot_h));
        V3::splat(saturate(50.0 * specular_color.y) * fc) + specular_color * (1.0 - fc)
    }

    /// Diffuse color of the metallic workflow: `c_diff = base (1 − metallic)`.
    ///
    /// Source: UE4 `DiffuseColor = BaseColor - BaseColor * Metallic`.
    /// `metallic` is saturated. WGSL twin: `wgsl/brdf.wgsl`.
    #[inline]
    pub fn diffuse_color(base_color: V3, metallic: F) -> V3 {
        let metallic = saturate(metallic);
        base_color - base_color * metallic
    }

    /// Specular color F0 of the metallic workflow:
    /// `F0 = lerp(0.08 specular, base, metallic)`.
    ///
    /// Source: UE4 `ComputeF0`; `specular = 0.5` gives the dielectric F0 of
    /// 0.04. Written `d (1 − m) + base m` so both ends are exact.
    /// `metallic` and `specular` are saturated. WGSL twin:
    /// `wgsl/brdf.wgsl`.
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
    #[inline]
    pub fn half_vector(v: V3, l: V3) -> V3 {
        let s = v + l;
        s * (1.0 / s.length_squared().max(MIN_LEN2).sqrt())
    }

    /// Radiance reflected toward `v` by UE4's standard shading model from a
    /// directional light of unit illuminance arriving from `l`.
    ///
    /// `L = (c_diff/π + D(h) Vis(v, l) F(v·h)) (n·l)`
    ///
    /// Source: UE4 `StandardShading` times n·l (the light's color and shadow
    /// are the caller's). Domain: unit `n`, `v`, `l`; `a2` clamped to
    /// `[MIN_A2, 1]`. The result is finite: D·Vis ≤ 2.7e37 (see [`MIN_A2`]) and
    /// it is exactly 0 when n·l ≤ 0. WGSL twin: `wgsl/brdf.wgsl`.
    #[inline]
    pub fn standard_shading(diffuse_color: V3, specular_color: V3, a2: F, n: V3, v: V3, l: V3) -> V3 {
        let h = half_vector(v, l);
        let n_dot_l = saturate(n.dot(l));
        let n_dot_v = saturate(n.dot(v));
        let n_dot_h = saturate(n.dot(h));
        let v_dot_h = saturate(v.dot(h));
        let spec = d_ggx(a2, n_dot_h) * vis_smith(a2, n_dot_v, n_dot_l);
        (fd_lambert(diffuse_color) + f_schlick(specular_color, v_dot_h) * spec) * n_dot_l
    }
}
