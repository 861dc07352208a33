// The formulas of `agaa_math::stages`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;
use crate::aggregate::NdfMode;

/// Shading model id of UE4's standard model (Lambert + GGX).
pub const MODEL_STANDARD: u32 = 0;
/// Shading model id of the wrapped-diffuse model ([`wrap_shading`]).
pub const MODEL_WRAPPED: u32 = 1;
/// Shading model id of unlit samples (the sky): emissive only.
pub const MODEL_UNLIT: u32 = 2;
/// Wrap of the wrapped-diffuse model.
pub const WRAP: F = 0.5;

/// One G-buffer sample at this precision (the fields of `GSample`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageSample {
    /// Unit shading normal, view space.
    pub normal: V3,
    /// View depth.
    pub depth: F,
    /// Base color.
    pub base_color: V3,
    /// Metallic.
    pub metallic: F,
    /// HDR emissive.
    pub emissive: V3,
    /// UE4 specular.
    pub specular: F,
    /// α², widened at sample level.
    pub a2: F,
    /// Shadow attenuation of the sun.
    pub shadow: F,
    /// Shading model.
    pub model: u32,
}

/// A point light in view space.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageLight {
    /// View-space position.
    pub position: V3,
    /// 1 / radius.
    pub inv_radius: F,
    /// Intensity (linear RGB).
    pub intensity: V3,
}

/// The sun in view space.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageSun {
    /// Unit direction toward the sun, view space.
    pub direction: V3,
    /// Illuminance (linear RGB).
    pub illuminance: V3,
}

/// What is shaded: an aggregate, or one sample (SSAA).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShadePoint {
    /// The lobe's unit normal and α².
    pub lobe: GgxLobe,
    /// The aggregate's widened SGGX matrix, shaded with its anisotropy
    /// ([`NdfMode::SggxAniso`]); `None` for an isotropic lobe.
    pub sggx: Option<Sggx>,
    /// Diffuse color.
    pub diffuse_color: V3,
    /// Specular color F0.
    pub specular_color: V3,
    /// View-space position.
    pub position: V3,
    /// Sun shadow attenuation.
    pub shadow: F,
    /// Shading model.
    pub model: u32,
    /// The α² of its members' unwidened lobe (their mean α², clamped) and
    /// of Toksvig's widening of it by their mean normal's length
    /// ([`aggregate_lobe_toksvig`]): the two lobes whose specular difference
    /// [`aggregation_error`] weighs, whatever lobe `lobe` is. A sample has
    /// its own α² twice, so no predicted error.
    pub spread_a2: [F; 2],
}

/// How far the spread of an aggregate's normals can move its highlight
/// toward `v` for a light from `l`: `|D_w(h) − D_n(h)| (n·l)`, the absolute
/// difference of its two [`ShadePoint::spread_a2`] lobes' GGX
/// ([`d_ggx_vec`], about the lobe's normal, at the half vector) times the
/// cosine. 0 for a model with no specular, and for a sample (its two α²
/// are equal). At most `1/(π MIN_A2)`, so finite.
/// WGSL twin: `light_specular_spread` in `wgsl/wgpu/src/light.wgsl`.
pub fn specular_spread(p: &ShadePoint, v: V3, l: V3) -> F {
    let [narrow, wide] = spread_lobes(p, v, l);
    (wide - narrow).abs()
}

/// The two terms [`specular_spread`] subtracts, `D(h) (n·l)` of the
/// unwidened lobe first; zero for a model with no specular.
fn spread_lobes(p: &ShadePoint, v: V3, l: V3) -> [F; 2] {
    if p.model != MODEL_STANDARD {
        return [0.0; 2];
    }
    let n = p.lobe.normal;
    let h = half_vector(v, l);
    let n_dot_l = saturate(n.dot(l));
    p.spread_a2.map(|a2| d_ggx_vec(a2, n, h) * n_dot_l)
}

/// The predicted aggregation error of an aggregate `p` holding `share` of
/// its pixel's samples: `share · L(F₀) · Σⱼ L(Eⱼ) sⱼ`, with `sⱼ` the
/// [`specular_spread`] of light j (the sun then every point light, in
/// [`shade`]'s order and with its illuminances `Eⱼ`), `F₀` its specular
/// colour and `L` Rec. 709 luminance. A linear radiance (the specular
/// term's, with Fresnel at normal incidence and visibility 1), the share
/// of it the pixel's resolve weighs: how much of the pixel's highlight the
/// members' normals' spread decides, for the lights that reach it.
///
/// Why this measure. Lit one by one, the members' highlights spread over
/// the directions their normals span, which no single lobe follows; where
/// the unwidened and the fully widened lobe light the pixel alike, the
/// spread changes nothing the lights can show and one lobe stands for the
/// members, whatever their normals. The lobe study (`agaa-bench lobes`,
/// `bench/docs/accuracy.md`) ranks each aggregate by this and by its
/// actual displayed error. The earlier predictor, the difference of the
/// two lobes' GGX peaks with no light in it, put the mirror-smooth pixels
/// of a normal-mapped asset first whether or not a light's reflection
/// reaches them. F and Vis are left out: they scale both lobes alike and
/// vary slowly where D does, and each costs the lighting pass per light.
///
/// Non-negative and finite for every finite input: the sum is clamped to
/// `F::MAX` before the factors (each at most 1 for a share and a colour
/// in [0, 1]) scale it. Where it is above a threshold the lighting pass
/// lights the pixel (the sum over its lit aggregates) sample by sample
/// (`agaa_wgpu::Rate`). WGSL twin: `light_aggregation_error` in
/// `wgsl/wgpu/src/light.wgsl`, its sum inside `light_shade_rated`'s loop.
pub fn aggregation_error(p: &ShadePoint, share: F, sun: StageSun, lights: &[StageLight]) -> F {
    weigh_spread(p, share, sun, lights, specular_spread)
}

/// The scale of [`aggregation_error`]'s rounding: the same weighing of the
/// two lobes' terms added rather than subtracted. The difference cancels
/// where the lobes light the pixel alike, so its rounding error is a few
/// ULP of this, not of the difference: what a decision against a
/// threshold computed on two devices can differ by.
pub fn aggregation_error_scale(p: &ShadePoint, share: F, sun: StageSun, lights: &[StageLight]) -> F {
    weigh_spread(p, share, sun, lights, |p, v, l| {
        let [narrow, wide] = spread_lobes(p, v, l);
        wide + narrow
    })
}

/// Rec. 709 luminance. WGSL twin: `light_luminance` in
/// `wgsl/wgpu/src/light.wgsl`.
fn luminance(c: V3) -> F {
    c.dot(V3::new(0.2126, 0.7152, 0.0722))
}

/// `share · L(F₀) · Σⱼ L(Eⱼ) term(p, v, lⱼ)` over the sun and the point
/// lights in [`shade`]'s order, the sum clamped to `F::MAX`.
fn weigh_spread(
    p: &ShadePoint,
    share: F,
    sun: StageSun,
    lights: &[StageLight],
    term: impl Fn(&ShadePoint, V3, V3) -> F,
) -> F {
    let v = normalize_or(-p.position, V3::new(0.0, 0.0, 1.0));
    let mut spread = term(p, v, sun.direction) * (luminance(sun.illuminance) * p.shadow);
    for light in lights {
        let d = light.position - p.position;
        let d2 = d.dot(d);
        let l = normalize_or(d, V3::new(0.0, 0.0, 1.0));
        spread += term(p, v, l) * (luminance(light.intensity) * light_falloff(d2, light.inv_radius));
    }
    (share * luminance(p.specular_color) * spread.min(F::MAX)).min(F::MAX)
}

/// The aggregate of the samples whose bit in `mask` is `which`, in the
/// format used for shading: mean diffuse color and F0, the NDF of `mode`
/// with the filter's widening scaled by `spread_scale` (`α² = ᾱ² + k
/// (α²_filter − ᾱ²)`, 1 the filter's own; for [`NdfMode::SggxAniso`] see
/// [`sggx_widened`]), mean view depth rebuilt at the pixel centre `ndc`, mean
/// shadow; `model` is the aggregate's shading model (the cluster's). `None`
/// when empty.
///
/// The same sums, in the same order, as the aggregation of
/// `wgsl/wgpu/src/light.wgsl`; [`crate::aggregate::aggregate`] is this over
/// `GSample`s.
#[allow(clippy::too_many_arguments)]
pub fn aggregate_samples(
    samples: &[StageSample],
    mask: u32,
    which: u32,
    model: u32,
    mode: NdfMode,
    spread_scale: F,
    ndc: V2,
    tan_half_fov: V2,
) -> Option<ShadePoint> {
    let mut count = 0u32;
    for (i, _) in samples.iter().enumerate() {
        if ((mask >> i) & 1) == which {
            count += 1;
        }
    }
    if count == 0 {
        return None;
    }
    let w = 1.0 / count as F;
    let mut normal = V3::ZERO;
    let mut a2 = 0.0;
    let mut diffuse = V3::ZERO;
    let mut f0 = V3::ZERO;
    let mut depth = 0.0;
    let mut shadow = 0.0;
    let mut s = Sggx::default();
    for (i, m) in samples.iter().enumerate() {
        if ((mask >> i) & 1) != which {
            continue;
        }
        normal += m.normal;
        a2 += m.a2;
        diffuse += diffuse_color(m.base_color, m.metallic);
        f0 += specular_color(m.base_color, m.metallic, m.specular);
        depth += m.depth;
        shadow += m.shadow;
        s = sggx_add(s, sggx_from_normal(m.normal, m.a2), w);
    }
    let (normal, a2, f0) = (normal * w, a2 * w, f0 * w);
    let mean = aggregate_lobe_mean(normal, a2);
    let mut lobe = match mode {
        NdfMode::None | NdfMode::SggxAniso => mean,
        NdfMode::Toksvig => aggregate_lobe_toksvig(normal, a2),
        NdfMode::Sggx => aggregate_lobe_sggx(s, normal, a2),
    };
    // The members' mean α², clamped: the widening's base and the unwidened
    // spread lobe.
    let m = clamp_a2(a2);
    if spread_scale != 1.0 && matches!(mode, NdfMode::Toksvig | NdfMode::Sggx) {
        lobe.a2_iso = clamp_a2(m + spread_scale * (lobe.a2_iso - m));
    }
    Some(ShadePoint {
        lobe,
        sggx: (mode == NdfMode::SggxAniso).then(|| sggx_widened(s, mean, spread_scale)),
        diffuse_color: diffuse * w,
        specular_color: f0,
        position: view_position(ndc, depth * w, tan_half_fov),
        shadow: shadow * w,
        model,
        spread_a2: [m, aggregate_lobe_toksvig(normal, m).a2_iso],
    })
}

/// An aggregate's mean SGGX matrix `s` with its spread over the mean lobe
/// `mean` doubled and scaled by `spread_scale` k. With `t = 2k`,
/// `S₀ = sggx_from_normal(n̄, ᾱ²)`, `D = S − S₀`, `T = I − n̄n̄ᵀ`:
/// - `t ≤ 1`: `S' = S₀ + t D`, between the mean lobe (k = 0) and the mean
///   matrix itself (k = ½);
/// - `t > 1`: `S' = S + (t − 1) T D T`: past S the spread grows in the mean
///   normal's tangent plane only;
/// - `t < 0` is taken as 0 (S₀): no share of a widening narrows the lobe.
///
/// The doubling is [`aggregate_lobe_sggx`]'s convention (the normals' slope
/// variance σ² enters the mean matrix once, while a lobe's α² holds 2σ²).
///
/// Why the tangent plane past S. For samples of unit normals nᵢ and α²ᵢ in
/// [0, 1] (what a G-buffer encodes), `T D T = Σ wᵢ (1 − α²ᵢ)(T nᵢ)(T nᵢ)ᵀ +
/// (Σ wᵢ α²ᵢ − ᾱ²) T`, the covariance of the normals projected on that
/// plane: positive semi-definite, so `S' ⪰ S`, positive definite for every
/// k. The straight line `S₀ + t D` is not: D's entry along n̄ is `−p`,
/// `p = Σ wᵢ (1 − α²ᵢ)|T nᵢ|²`, so its normal entry `1 − t p` is negative
/// once the normals' spread p exceeds `1/t` (the default frame has such
/// aggregates at k = 1, shading fireflies: the lobe study in `bench/docs/accuracy.md`). The
/// tangent-plane form keeps S's normal entry
/// `q = 1 − p` and at k = 1 has the tangential ratio `(ᾱ² + p)/(1 − p)`
/// about n̄, the isotropic [`aggregate_lobe_sggx`] α² (which divides by the
/// same q) less `ᾱ² p/(1 − p)`, where the line's is `(ᾱ² + p)/(1 − 2p)`.
/// WGSL twin: `light_sggx_widened` in `wgsl/wgpu/src/light_aggregate.wgsl`.
pub fn sggx_widened(s: Sggx, mean: GgxLobe, spread_scale: F) -> Sggx {
    let s0 = sggx_from_normal(mean.normal, mean.a2_iso);
    let t = (2.0 * spread_scale).max(0.0);
    let d = Sggx { diag: s.diag - s0.diag, off: s.off - s0.off };
    if t <= 1.0 {
        return Sggx { diag: s0.diag + d.diag * t, off: s0.off + d.off * t };
    }
    // T D T = D − n uᵀ − u nᵀ + (nᵀ D n) n nᵀ, u = D n.
    let n = mean.normal;
    let u = sggx_mul(d, n);
    let q = n.dot(u);
    let diag = d.diag - n * u * 2.0 + n * n * q;
    let cross = V3::new(n.x * u.y + u.x * n.y, n.x * u.z + u.x * n.z, n.y * u.z + u.y * n.z);
    let off = d.off - cross + V3::new(n.x * n.y, n.x * n.z, n.y * n.z) * q;
    let e = t - 1.0;
    Sggx { diag: s.diag + diag * e, off: s.off + off * e }
}

/// One sample shaded on its own (SSAA), at its own sub-pixel position `ndc`.
pub fn sample_point(s: &StageSample, ndc: V2, tan_half_fov: V2) -> ShadePoint {
    ShadePoint {
        lobe: GgxLobe { normal: s.normal, a2_iso: clamp_a2(s.a2) },
        sggx: None,
        diffuse_color: diffuse_color(s.base_color, s.metallic),
        specular_color: specular_color(s.base_color, s.metallic, s.specular),
        position: view_position(ndc, s.depth, tan_half_fov),
        shadow: s.shadow,
        model: s.model,
        spread_a2: [clamp_a2(s.a2); 2],
    }
}

/// The radiance of `p` toward the camera for a light of unit illuminance
/// from `l`, in `p`'s shading model (0 for unlit): the standard model with
/// an isotropic lobe is [`standard_shading`], with an SGGX matrix
/// `(c_diff/π + sggx_specular(S, n, v, l, F0)) (n·l)`.
pub fn shade_model(p: &ShadePoint, v: V3, l: V3) -> V3 {
    if let (MODEL_STANDARD, Some(s)) = (p.model, p.sggx) {
        // The lobe's anisotropy: the SGGX specular with UE4's Lambert.
        let n_dot_l = saturate(p.lobe.normal.dot(l));
        (fd_lambert(p.diffuse_color) + sggx_specular(s, p.lobe.normal, v, l, p.specular_color)) * n_dot_l
    } else if p.model == MODEL_STANDARD {
        standard_shading(p.diffuse_color, p.specular_color, p.lobe.a2_iso, p.lobe.normal, v, l)
    } else if p.model == MODEL_WRAPPED {
        wrap_shading(p.diffuse_color, WRAP, p.lobe.normal, l)
    } else {
        V3::ZERO
    }
}

/// The lit color of `p`: the sun times its shadow, then every point light in
/// order, `E = I · light_falloff(d², 1/r)`.
pub fn shade(p: &ShadePoint, sun: StageSun, lights: &[StageLight]) -> V3 {
    let v = normalize_or(-p.position, V3::new(0.0, 0.0, 1.0));
    let mut c = shade_model(p, v, sun.direction) * (sun.illuminance * p.shadow);
    for light in lights {
        let d = light.position - p.position;
        let d2 = d.dot(d);
        let l = normalize_or(d, V3::new(0.0, 0.0, 1.0));
        c += shade_model(p, v, l) * (light.intensity * light_falloff(d2, light.inv_radius));
    }
    c
}

/// The linear resolve of one pixel: the mean of the per-sample colors,
/// tone-mapped after, `T(Σ cᵢ / N)`; what the seed's tone-mapped resolve
/// ([`resolve_colors`]) is compared with (its HDR samples are averaged
/// before the map, so one bright sample brightens the whole pixel).
pub fn resolve_colors_linear(colors: &[V3]) -> V3 {
    let mut sum = V3::ZERO;
    for c in colors {
        sum += *c;
    }
    tonemap_karis(if colors.is_empty() { sum } else { sum * (1.0 / colors.len() as F) })
}

/// The resolve of one pixel: the mean of the tone-mapped per-sample colors
/// `Σ T(cᵢ) / N` (Karis 2014), last, as the seed orders it.
pub fn resolve_colors(colors: &[V3]) -> V3 {
    let mut sum = V3::ZERO;
    for c in colors {
        sum += tonemap_karis(*c);
    }
    if colors.is_empty() { sum } else { sum * (1.0 / colors.len() as F) }
}
