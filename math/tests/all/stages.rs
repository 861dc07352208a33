//! `agaa_math::stages`, the passes' twins: the sample conversion both
//! precisions start from.

use agaa_math::gbuffer::GSample;
use agaa_math::stages::StageSample;
use glam::Vec3;

fn sample() -> GSample {
    let mut s = GSample::new(Vec3::new(0.6, 0.0, 0.8), 7.25, 0.0625, 1);
    s.base_color = Vec3::new(0.1, 0.2, 0.3);
    s.metallic = 0.75;
    s.emissive = Vec3::new(4.0, 5.0, 6.0);
    s.specular = 0.375;
    s.shadow = 0.5;
    s
}

#[test]
fn stage_samples_carry_every_field_at_both_precisions() {
    let s = sample();
    let f = StageSample::from(&s);
    assert_eq!(
        (f.normal, f.depth, f.base_color, f.metallic, f.emissive, f.specular, f.a2, f.shadow, f.model),
        (s.normal, 7.25, s.base_color, 0.75, s.emissive, 0.375, 0.0625, 0.5, 1)
    );
    let r = agaa_math::stages::reference::StageSample::from(&s);
    assert_eq!(
        (r.normal, r.depth, r.base_color, r.metallic, r.emissive, r.specular, r.a2, r.shadow, r.model),
        (s.normal.as_dvec3(), 7.25, s.base_color.as_dvec3(), 0.75, s.emissive.as_dvec3(), 0.375, 0.0625, 0.5, 1)
    );
}

use agaa_math::sggx::GgxLobe;
use agaa_math::stages::{
    MODEL_STANDARD, MODEL_UNLIT, MODEL_WRAPPED, ShadePoint, StageLight, StageSun, resolve_colors,
    resolve_colors_linear, sample_point, shade, shade_model,
};
use glam::Vec2;

/// A wrapped-diffuse point (the model with a one-line closed form) facing
/// the camera from 4 units away.
fn wrapped_point(model: u32) -> ShadePoint {
    ShadePoint {
        lobe: GgxLobe { normal: Vec3::new(0.0, 0.0, 1.0), a2_iso: 0.09 },
        sggx: None,
        diffuse_color: Vec3::new(0.6, 0.3, 0.15),
        specular_color: Vec3::splat(0.04),
        position: Vec3::new(1.0, 0.0, -4.0),
        shadow: 0.25,
        model,
        spread_a2: [0.09; 2],
    }
}

/// Green's wrap, `c/π · max(0, (n·l + w)/(1 + w))`, w = ½, in f64.
fn wrap_closed_form(c: Vec3, n_dot_l: f64) -> [f64; 3] {
    let k = ((n_dot_l + 0.5) / 1.5).clamp(0.0, 1.0) / std::f64::consts::PI;
    [c.x as f64 * k, c.y as f64 * k, c.z as f64 * k]
}

fn close(got: Vec3, want: [f64; 3], what: &str) {
    for k in 0..3 {
        let (g, w) = (got[k] as f64, want[k]);
        assert!((g - w).abs() <= 1.0e-6 * w.abs().max(1.0e-3), "{what}[{k}]: {g} vs {w}");
    }
}

#[test]
fn a_sample_shaded_alone_keeps_its_own_attributes_at_its_own_position() {
    let mut s = StageSample::from(&sample());
    s.a2 = 0.0; // below MIN_A2: the lobe clamps it
    let p = sample_point(&s, Vec2::new(0.5, -0.25), Vec2::new(0.8, 0.45));
    assert_eq!(p.lobe.normal, s.normal);
    assert_eq!(p.lobe.a2_iso, agaa_math::brdf::MIN_A2);
    close(p.diffuse_color, [0.025, 0.05, 0.075], "base · (1 − metallic)");
    // F0 = lerp(0.08 · specular, base, metallic) = 0.25·0.03 + 0.75·base.
    close(p.specular_color, [0.0825, 0.1575, 0.2325], "F0");
    // x = ndc · tan · depth, z = −depth.
    close(p.position, [0.5 * 0.8 * 7.25, -0.25 * 0.45 * 7.25, -7.25], "position");
    assert_eq!((p.shadow, p.model), (0.5, 1));
}

#[test]
fn each_shading_model_shades_its_own_way() {
    let (v, l) = (Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, -0.28, 0.96));
    let std_point = wrapped_point(MODEL_STANDARD);
    let standard = agaa_math::brdf::standard_shading(
        std_point.diffuse_color,
        std_point.specular_color,
        0.09,
        std_point.lobe.normal,
        v,
        l,
    );
    assert_eq!(shade_model(&std_point, v, l), standard);
    close(shade_model(&wrapped_point(MODEL_WRAPPED), v, l), wrap_closed_form(Vec3::new(0.6, 0.3, 0.15), 0.96), "wrap");
    // Behind the terminator the wrap still lights: n·l = −0.2 > −w.
    let behind = Vec3::new(0.0, 0.9798, -0.2);
    close(
        shade_model(&wrapped_point(MODEL_WRAPPED), v, behind),
        wrap_closed_form(Vec3::new(0.6, 0.3, 0.15), -0.2),
        "wrap",
    );
    assert_eq!(shade_model(&wrapped_point(MODEL_UNLIT), v, l), Vec3::ZERO);
    assert_ne!(standard, shade_model(&wrapped_point(MODEL_WRAPPED), v, l));
}

#[test]
fn a_point_sums_the_shadowed_sun_and_every_light_with_its_falloff() {
    let p = wrapped_point(MODEL_WRAPPED);
    let c = p.diffuse_color;
    let sun = StageSun { direction: Vec3::new(0.0, 0.6, 0.8), illuminance: Vec3::new(2.0, 3.0, 4.0) };
    // Two lights straight above the point's normal and one to the side,
    // at distances 2, 1 and 3 with radii 4, 2 and 10.
    let lights = [
        StageLight {
            position: p.position + Vec3::new(0.0, 0.0, 2.0),
            inv_radius: 0.25,
            intensity: Vec3::new(5.0, 6.0, 7.0),
        },
        StageLight { position: p.position + Vec3::new(0.0, 0.0, 1.0), inv_radius: 0.5, intensity: Vec3::splat(1.0) },
        StageLight { position: p.position + Vec3::new(3.0, 0.0, 0.0), inv_radius: 0.1, intensity: Vec3::splat(8.0) },
    ];
    // UE4's falloff: (1 − (d²/r²)²)² / (d² + 10⁻⁴).
    let falloff = |d2: f64, inv_r: f64| (1.0 - (d2 * inv_r * inv_r).powi(2)).max(0.0).powi(2) / (d2 + 1.0e-4);
    let mut want = [0.0f64; 3];
    let terms = [
        (0.8, [2.0 * 0.25, 3.0 * 0.25, 4.0 * 0.25]),
        (1.0, [5.0 * falloff(4.0, 0.25), 6.0 * falloff(4.0, 0.25), 7.0 * falloff(4.0, 0.25)]),
        (1.0, [falloff(1.0, 0.5); 3]),
        (0.0, [8.0 * falloff(9.0, 0.1); 3]),
    ];
    for (n_dot_l, e) in terms {
        let r = wrap_closed_form(c, n_dot_l);
        for k in 0..3 {
            want[k] += r[k] * e[k];
        }
    }
    close(shade(&p, sun, &lights), want, "lit color");
    // Without lights only the shadowed sun remains.
    let sun_only = wrap_closed_form(c, 0.8);
    close(shade(&p, sun, &[]), [sun_only[0] * 0.5, sun_only[1] * 0.75, sun_only[2] * 1.0], "sun");
}

#[test]
fn the_resolve_is_the_mean_of_the_tone_mapped_samples() {
    // Karis: c / (1 + max(c)).
    let colors =
        [Vec3::new(1.0, 0.0, 0.0), Vec3::new(3.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.5, 1.0)];
    let want = [(0.5 + 0.75) / 4.0, (0.25 + 0.25) / 4.0, 0.5 / 4.0];
    close(resolve_colors(&colors), want, "resolve");
    assert_eq!(resolve_colors(&[]), Vec3::ZERO);
}

#[test]
fn the_linear_resolve_tone_maps_the_mean_of_the_samples() {
    // The same samples' mean is (1, 0.375, 0.25), whose max is 1: T = mean / 2.
    let colors =
        [Vec3::new(1.0, 0.0, 0.0), Vec3::new(3.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.0, 0.5, 1.0)];
    close(resolve_colors_linear(&colors), [0.5, 0.1875, 0.125], "linear resolve");
    assert_eq!(resolve_colors_linear(&[]), Vec3::ZERO);
}

#[test]
fn a_standard_point_is_seen_from_the_camera() {
    // The view vector is toward the camera at the origin: −position.
    let p = wrapped_point(MODEL_STANDARD);
    let sun = StageSun { direction: Vec3::new(0.0, 0.6, 0.8), illuminance: Vec3::splat(2.0) };
    let v = Vec3::new(-1.0, 0.0, 4.0) / 17.0f32.sqrt();
    let want =
        agaa_math::brdf::standard_shading(p.diffuse_color, p.specular_color, 0.09, p.lobe.normal, v, sun.direction)
            * (2.0 * 0.25);
    let got = shade(&p, sun, &[]);
    for k in 0..3 {
        assert!((got[k] - want[k]).abs() <= 1.0e-6 * want[k].abs(), "{got} vs {want}");
    }
}

/// A standard-model aggregate facing the camera, its two spread lobes
/// `narrow` and `wide`: at the mirror direction of the view (v = l = n = +Z)
/// every factor of the spread has a closed form.
fn mirror_aggregate(narrow: f32, wide: f32) -> ShadePoint {
    ShadePoint {
        lobe: GgxLobe { normal: Vec3::Z, a2_iso: 0.5 * (narrow + wide) },
        specular_color: Vec3::new(0.9, 0.6, 0.3),
        position: Vec3::new(0.0, 0.0, -3.0),
        shadow: 0.5,
        model: MODEL_STANDARD,
        spread_a2: [narrow, wide],
        ..wrapped_point(MODEL_STANDARD)
    }
}

/// The predicted aggregation error against its closed form, in f64: at
/// v = l = n the half vector is n, so D(α²) = 1/(π α²) and n·l = 1; the
/// error of an aggregate holding `share` of the pixel, of specular colour
/// F₀, lit by a sun of illuminance E and shadow s, is
/// `share · L(F₀) · s L(E) · |1/α²_w − 1/α²_n| / π`, and the rounding
/// scale the same with the two lobes' peaks added.
#[test]
fn the_aggregation_error_is_the_spread_lobes_specular_difference() {
    use agaa_math::stages::{aggregation_error, aggregation_error_scale};
    let lum = |c: [f64; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    let sun = StageSun { direction: Vec3::Z, illuminance: Vec3::new(2.0, 3.0, 4.0) };
    let lit = lum([0.9, 0.6, 0.3]) * 0.5 * lum([2.0, 3.0, 4.0]);
    for (narrow, wide, share) in [(0.01f32, 0.05f32, 0.5f32), (0.2, 0.21, 1.0), (1e-4, 0.3, 0.125)] {
        let p = mirror_aggregate(narrow, wide);
        let (n, w) = (narrow as f64, wide as f64);
        let pi = std::f64::consts::PI;
        let want = share as f64 * lit * (1.0 / n - 1.0 / w) / pi;
        let got = aggregation_error(&p, share, sun, &[]) as f64;
        assert!((got / want - 1.0).abs() < 1e-5, "α² {narrow}..{wide}: {got} vs {want}");
        let want = share as f64 * lit * (1.0 / n + 1.0 / w) / pi;
        let got = aggregation_error_scale(&p, share, sun, &[]) as f64;
        assert!((got / want - 1.0).abs() < 1e-5, "scale, α² {narrow}..{wide}: {got} vs {want}");
    }
    // Off the mirror direction: a sun θ from the normal, the view along it,
    // so n·h = cos(θ/2), D(α²) = α²/(π((n·h)²(α² − 1) + 1)²), n·l = cos θ.
    let theta = 0.5f64;
    let tilted = StageSun { direction: Vec3::new(theta.sin() as f32, 0.0, theta.cos() as f32), ..sun };
    let (narrow, wide) = (0.05f64, 0.2f64);
    let c = (theta / 2.0).cos();
    let d = |a: f64| a / (std::f64::consts::PI * (c * c * (a - 1.0) + 1.0).powi(2));
    let want = lit * (d(wide) - d(narrow)).abs() * theta.cos();
    let got = aggregation_error(&mirror_aggregate(narrow as f32, wide as f32), 1.0, tilted, &[]) as f64;
    assert!((got / want - 1.0).abs() < 1e-5, "θ {theta}: {got} vs {want}");
    let want = lit * (d(wide) + d(narrow)) * theta.cos();
    let got = aggregation_error_scale(&mirror_aggregate(narrow as f32, wide as f32), 1.0, tilted, &[]) as f64;
    assert!((got / want - 1.0).abs() < 1e-5, "scale, θ {theta}: {got} vs {want}");
    // The lobes' order does not matter: the difference is absolute.
    let e = aggregation_error(&mirror_aggregate(0.01, 0.05), 0.5, sun, &[]);
    assert_eq!(aggregation_error(&mirror_aggregate(0.05, 0.01), 0.5, sun, &[]), e);
}

/// No spread, no error: equal lobes (a sample, or identical normals), a
/// model with no specular, no light, or no share; a light out of its range
/// adds exactly nothing, one in range adds its own spread; a sum past
/// f32's range is clamped to the largest finite value before the share
/// and F₀'s luminance scale it, so the error is finite, not ∞ or NaN.
#[test]
fn the_aggregation_error_is_zero_without_spread_and_finite_past_overflow() {
    use agaa_math::brdf::MIN_A2;
    use agaa_math::stages::aggregation_error;
    let sun = StageSun { direction: Vec3::Z, illuminance: Vec3::splat(2.0) };
    let spread = mirror_aggregate(0.01, 0.05);
    assert!(aggregation_error(&spread, 1.0, sun, &[]) > 0.0);
    assert_eq!(aggregation_error(&mirror_aggregate(0.03, 0.03), 1.0, sun, &[]), 0.0);
    let mut s = StageSample::from(&sample());
    s.model = MODEL_STANDARD;
    let alone = sample_point(&s, Vec2::new(0.25, -0.5), Vec2::new(1.0, 0.5625));
    assert_eq!(aggregation_error(&alone, 1.0, sun, &[]), 0.0, "a sample has no spread");
    for model in [MODEL_WRAPPED, MODEL_UNLIT] {
        assert_eq!(aggregation_error(&ShadePoint { model, ..spread }, 1.0, sun, &[]), 0.0, "model {model}");
    }
    assert_eq!(aggregation_error(&spread, 0.0, sun, &[]), 0.0, "no share");
    let dark = StageSun { direction: Vec3::Z, illuminance: Vec3::ZERO };
    assert_eq!(aggregation_error(&spread, 1.0, dark, &[]), 0.0, "no light");
    // A point light straight above the point, at the mirror direction.
    let above = |distance: f32| StageLight {
        position: spread.position + Vec3::new(0.0, 0.0, distance),
        inv_radius: 1.0 / 2.0,
        intensity: Vec3::splat(5.0),
    };
    let sun_only = aggregation_error(&spread, 1.0, sun, &[]);
    assert_eq!(aggregation_error(&spread, 1.0, sun, &[above(2.5)]), sun_only, "out of range");
    assert!(aggregation_error(&spread, 1.0, sun, &[above(1.0)]) > sun_only, "in range");
    let blinding = StageSun { direction: Vec3::Z, illuminance: Vec3::splat(1.0e30) };
    let peak = aggregation_error(&mirror_aggregate(MIN_A2, 1.0), 1.0, blinding, &[]);
    let f0 = 0.2126f32 * 0.9 + 0.7152 * 0.6 + 0.0722 * 0.3;
    assert_eq!(peak, f0 * f32::MAX);
    let none = aggregation_error(&mirror_aggregate(MIN_A2, 1.0), 0.0, blinding, &[]);
    assert_eq!(none, 0.0, "no share, even past the range");
}
