//! Properties of `agaa_math::aggregate`: identical samples aggregate exactly,
//! the shading parameters are averaged in the format used for shading, and
//! the Toksvig and SGGX lobes estimate the same lobe as the samples' mixture.

use agaa_math::aggregate::{NdfMode, PixelCentre, aggregate, aggregate_lobe_sggx, aggregate_lobe_toksvig};
use agaa_math::brdf::{diffuse_color, specular_color};
use agaa_math::cluster::{ClusterParams, Clusters, assign_clusters};
use agaa_math::gbuffer::GSample;
use agaa_math::registry::find;
use agaa_math::sggx::{Sggx, sggx_add, sggx_from_normal, sggx_to_ggx};
use agaa_math::strategies::{gsample, unit_vec3, unit_vec3_cap};
use agaa_math::toksvig::TOKSVIG_LENGTH_SLACK;
use glam::{DMat3, DVec3, Vec2, Vec3};
use proptest::prelude::*;

const CENTRE: PixelCentre = PixelCentre { ndc: Vec2::new(0.25, -0.5), tan_half_fov: Vec2::new(0.7, 0.4) };
const MODES: [NdfMode; 4] = [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso];

fn one_aggregate(px: &[GSample]) -> Clusters {
    assign_clusters(px, ClusterParams { split_threshold: f32::INFINITY, ..Default::default() }).unwrap()
}

proptest! {
    #[test]
    fn identical_samples_aggregate_to_the_sample(s in gsample(1), n in proptest::sample::select(&[1usize, 2, 4, 8, 16][..])) {
        let px = vec![s; n];
        let c = assign_clusters(&px, ClusterParams::default()).unwrap();
        for mode in MODES {
            let a = aggregate(&px, &c, 0, mode, CENTRE).unwrap();
            prop_assert!(aggregate(&px, &c, 1, mode, CENTRE).is_none());
            prop_assert_eq!(a.sample_count, n as u32);
            let tol = 1e-6 * n as f32;
            prop_assert!(a.diffuse_color.abs_diff_eq(diffuse_color(s.base_color, s.metallic), tol));
            prop_assert!(a.specular_color.abs_diff_eq(specular_color(s.base_color, s.metallic, s.specular), tol));
            prop_assert!((a.view_depth / s.depth - 1.0).abs() <= tol && (a.shadow - s.shadow).abs() <= tol);
            prop_assert!(a.lobe.normal.dot(s.normal) >= 1.0 - 1e-5);
            // α² exact up to the f32 rounding of the normal's length / of S's entries.
            let a2_tol = match mode {
                // The anisotropic mode's isotropic lobe is the mean one (its
                // matrix is what is shaded: tests below).
                NdfMode::None | NdfMode::SggxAniso => 1e-6 * n as f32,
                NdfMode::Toksvig => 4e-6 * n as f32 + 1e-6,
                NdfMode::Sggx => 128.0 * f32::EPSILON / s.a2_widened,
            };
            let (got, want) = (a.lobe.a2_iso, s.a2_widened);
            prop_assert!((got - want).abs() <= a2_tol * want.max(1e-3), "{mode:?}: α² {got} vs {want}");
        }
    }
}

/// The seed averages "the shading parameters (in the format used for
/// aggregate shading)": half gold metal, half white dielectric is a grey
/// diffuse of 0.5 and the mean of gold's F0 and 0.04, not the reflectance of
/// a half-metallic gold-and-white material.
#[test]
fn shading_parameters_are_averaged_in_the_shading_format() {
    let gold = Vec3::new(1.0, 0.782, 0.344);
    let metal = GSample::new(Vec3::Z, 3.0, 0.04, 0).with_material(gold, 1.0, 0.5);
    let white = GSample::new(Vec3::Z, 3.0, 0.04, 0).with_material(Vec3::ONE, 0.0, 0.5);
    let px = [metal, white, metal, white];
    let a = aggregate(&px, &one_aggregate(&px), 0, NdfMode::Sggx, CENTRE).unwrap();
    assert!(a.diffuse_color.abs_diff_eq(Vec3::splat(0.5), 1e-7), "{:?}", a.diffuse_color);
    assert!(a.specular_color.abs_diff_eq((gold + Vec3::splat(0.04)) * 0.5, 1e-7), "{:?}", a.specular_color);
    // What averaging the G-buffer attributes first would have given.
    let mean_base = (gold + Vec3::ONE) * 0.5;
    let naive = diffuse_color(mean_base, 0.5);
    assert!((naive - Vec3::new(0.5, 0.445, 0.336)).abs().max_element() < 1e-3, "{naive:?}");
}

#[test]
fn diverging_normals_widen_the_lobe_in_the_filtering_modes_only() {
    let s = |n: Vec3| GSample::new(n.normalize(), 2.0, 0.01, 0);
    let px = [
        s(Vec3::new(0.3, 0.0, 1.0)),
        s(Vec3::new(-0.3, 0.0, 1.0)),
        s(Vec3::new(0.0, 0.3, 1.0)),
        s(Vec3::new(0.0, -0.3, 1.0)),
    ];
    let c = one_aggregate(&px);
    for mode in MODES {
        let a = aggregate(&px, &c, 0, mode, CENTRE).unwrap();
        assert!(a.lobe.normal.abs_diff_eq(Vec3::Z, 1e-6), "{mode:?}");
        match mode {
            // The anisotropic mode's lobe is the mean; its spread is in the
            // matrix it shades with (`the_anisotropic_aggregate_keeps_the_spread_as_a_matrix`).
            NdfMode::None | NdfMode::SggxAniso => assert!((a.lobe.a2_iso - 0.01).abs() < 1e-8, "{}", a.lobe.a2_iso),
            _ => assert!(a.lobe.a2_iso > 0.05, "{mode:?}: α² {} must exceed the samples' 0.01", a.lobe.a2_iso),
        }
    }
}

#[test]
fn position_is_rebuilt_at_the_pixel_centre() {
    let px = [GSample::new(Vec3::Z, 4.0, 0.1, 0); 4];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    let a = aggregate(&px, &c, 0, NdfMode::Toksvig, CENTRE).unwrap();
    assert!(a.position.abs_diff_eq(Vec3::new(0.25 * 0.7 * 4.0, -0.5 * 0.4 * 4.0, -4.0), 1e-6));
}

#[test]
fn opposite_normals_give_the_widest_toksvig_lobe_and_a_unit_normal() {
    let px = [GSample::new(Vec3::Z, 1.0, 0.01, 0), GSample::new(-Vec3::Z, 1.0, 0.01, 0)];
    let c = one_aggregate(&px);
    let a = aggregate(&px, &c, 0, NdfMode::Toksvig, CENTRE).unwrap();
    assert_eq!(a.lobe.a2_iso, 1.0);
    assert_eq!(a.lobe.normal, Vec3::Z);
    let a = aggregate(&px, &c, 0, NdfMode::Sggx, CENTRE).unwrap();
    assert!((a.lobe.normal.length() - 1.0).abs() < 1e-6 && a.lobe.a2_iso.is_finite());
}

/// The reference lobe of a mixture of GGX lobes: the isotropic α² whose
/// Beckmann-proxy slope variance equals the mixture's second moment of
/// slopes about the mean normal (each lobe contributes α²/2 per axis, each
/// normal its slope; GGX's own slope variance is infinite, hence the proxy,
/// the one Kaplanyan et al. 2016 and the seed's "Beckmann proxy
/// convolution" use). In f64, from the normals themselves: nothing of the
/// code under test.
fn reference_a2(normals: &[DVec3], a2: &[f64]) -> f64 {
    let mean = normals.iter().sum::<DVec3>().normalize();
    let t = mean.any_orthonormal_vector();
    let b = mean.cross(t);
    let k = normals.len() as f64;
    let second_moment: f64 =
        normals.iter().map(|n| ((n.dot(t) / n.dot(mean)).powi(2) + (n.dot(b) / n.dot(mean)).powi(2)) / k).sum();
    a2.iter().sum::<f64>() / k + second_moment
}

fn lobes(normals: &[Vec3], a2: &[f32]) -> (f32, f32, f32) {
    let k = normals.len() as f32;
    let mean_normal = normals.iter().sum::<Vec3>() / k;
    let mean_a2 = a2.iter().sum::<f32>() / k;
    let s =
        normals.iter().zip(a2).fold(Sggx::default(), |acc, (n, a)| sggx_add(acc, sggx_from_normal(*n, *a), 1.0 / k));
    let heitz = sggx_to_ggx(s, mean_normal).a2_iso;
    (aggregate_lobe_toksvig(mean_normal, mean_a2).a2_iso, aggregate_lobe_sggx(s, mean_normal, mean_a2).a2_iso, heitz)
}

/// The numbers: four normals tilted 16.7° at α² = 0.01.
#[test]
fn both_ndf_modes_estimate_the_mixture_on_the_four_tilted_normals() {
    let (s, c) = (16.7f64.to_radians().sin(), 16.7f64.to_radians().cos());
    let normals = [DVec3::new(s, 0.0, c), DVec3::new(-s, 0.0, c), DVec3::new(0.0, s, c), DVec3::new(0.0, -s, c)];
    let reference = reference_a2(&normals, &[0.01; 4]);
    assert!((reference - 0.1).abs() < 1e-3, "{reference}");
    let normals32: Vec<Vec3> = normals.iter().map(|n| n.as_vec3()).collect();
    let (toksvig, sggx, heitz) = lobes(&normals32, &[0.01; 4]);
    for (what, got) in [("toksvig", toksvig), ("sggx", sggx)] {
        assert!((got as f64 / reference - 1.0).abs() < 0.02, "{what}: {got} vs reference {reference}");
    }
    // Heitz's eigenvalue ratio alone counts the spread once: about half.
    assert!((heitz - 0.0554).abs() < 1e-3, "{heitz}");
}

proptest! {
    /// Random mixtures: k ∈ 2..16 normals within `spread` of a random axis,
    /// random α² per sample. Toksvig and SGGX stay within 10% of the
    /// reference (and of each other) for spreads up to 20°, while the two
    /// conventions they replace were 21% (UE4's Toksvig form at 25°) and 45%
    /// (Heitz's ratio) off.
    #[test]
    fn both_ndf_modes_estimate_the_mixture(
        axis in unit_vec3(), k in 2usize..16, spread_deg in 0.5f64..20.0,
        dirs in proptest::collection::vec((0.0f64..1.0, 0.0f64..core::f64::consts::TAU), 16),
        a2s in proptest::collection::vec(1.0e-4f64..0.1, 16),
    ) {
        let axis = axis.as_dvec3().normalize();
        let t = axis.any_orthonormal_vector();
        let b = axis.cross(t);
        let normals: Vec<DVec3> = dirs[..k].iter().map(|&(r, phi)| {
            let theta = spread_deg.to_radians() * r.sqrt();
            (axis * theta.cos() + (t * phi.cos() + b * phi.sin()) * theta.sin()).normalize()
        }).collect();
        let a2 = &a2s[..k];
        let reference = reference_a2(&normals, a2);
        let n32: Vec<Vec3> = normals.iter().map(|n| n.as_vec3()).collect();
        let a32: Vec<f32> = a2.iter().map(|&a| a as f32).collect();
        let (toksvig, sggx, _) = lobes(&n32, &a32);
        for (what, got) in [("toksvig", toksvig as f64), ("sggx", sggx as f64)] {
            prop_assert!((got / reference - 1.0).abs() < 0.10, "{what}: {got} vs reference {reference}");
        }
    }
}

/// The plain lobe: the mean normal normalized (f64 reference by glam) and
/// the mean α² clamped.
#[test]
fn mean_lobe_is_the_normalized_mean_and_the_clamped_alpha() {
    use agaa_math::aggregate::aggregate_lobe_mean;
    let mut x = 0x1234_5678u32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f32 / u32::MAX as f32 * 2.0 - 1.0
    };
    for _ in 0..10_000 {
        let m = Vec3::new(u(), u(), u()) * 0.6;
        if m.length() < 1.0e-3 {
            continue;
        }
        let a2 = u().abs();
        let lobe = aggregate_lobe_mean(m, a2);
        let want = m.as_dvec3().normalize();
        assert!((lobe.normal.as_dvec3() - want).abs().max_element() <= 4.0 * f32::EPSILON as f64, "{m:?}");
        assert_eq!(lobe.a2_iso, a2.clamp(agaa_math::brdf::MIN_A2, 1.0));
    }
    assert_eq!(aggregate_lobe_mean(Vec3::ZERO, 2.0).normal, Vec3::Z);
    assert_eq!(aggregate_lobe_mean(Vec3::ZERO, 2.0).a2_iso, 1.0);
}

/// The Toksvig lobe at a mean normal of length L is `α² + (1 − α²) tan² θ̄`,
/// cos θ̄ = L (the definition, by acos and tan in f64), along the mean.
#[test]
fn toksvig_lobe_at_a_length_is_the_tan2_of_its_mean_angle() {
    let mut x = 0x9E37_79B9u32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f64 / u32::MAX as f64
    };
    for _ in 0..10_000 {
        let z = 2.0 * u() - 1.0;
        let phi = core::f64::consts::TAU * u();
        let dir = DVec3::new((1.0 - z * z).sqrt() * phi.cos(), (1.0 - z * z).sqrt() * phi.sin(), z);
        let len = 0.72 + 0.2799 * u();
        let a2 = (1.0e-4f64.ln() * u()).exp();
        let mean = (dir * len).as_vec3();
        let l32 = mean.as_dvec3().length();
        let lobe = aggregate_lobe_toksvig(mean, a2 as f32);
        let a = a2 as f32 as f64;
        let want = (a + (1.0 - a) * l32.acos().tan().powi(2)).min(1.0);
        // |N̄|'s rounding enters with condition 2(1 − α²)/(L² α'²) (toksvig.rs).
        let kappa = 2.0 * (1.0 - a) / (l32 * l32 * want) + 4.0;
        assert!(
            (lobe.a2_iso as f64 / want - 1.0).abs() <= kappa * 2.0 * f32::EPSILON as f64,
            "L {l32} α² {a}: {} vs {want}",
            lobe.a2_iso
        );
        assert!((lobe.normal.as_dvec3() - dir).abs().max_element() <= 8.0 * f32::EPSILON as f64);
    }
}

/// A mean normal whose f32 length rounds onto Toksvig's snap (1 − 2⁻²⁰, the
/// length slack) while its exact length lies 1.8e-8 below it: the f32 lobe
/// keeps the mean α², the exact one is widened by `(1 − α²) tan² θ̄`. No
/// bound that accepts the f32 result there could fail a formula that
/// forgot the widening, so the case must be ill-conditioned: the inputs'
/// rounding neighbourhood (the registry entry's backward error, each
/// component ± 2 ULP of |N̄|) reaches both sides of the snap, and its hull
/// holds the snapped α² and the widened one. A neighbourhood too small to
/// reach the snap (backward 0, or a step below the 1.8e-8) fails here, and
/// so would a classification that let the jump through as accurate.
#[test]
fn a_length_rounding_onto_the_snap_is_ill_conditioned() {
    let mean = Vec3::new(0.0021837219, 0.019981852, 0.999797);
    let snap = 1.0 - TOKSVIG_LENGTH_SLACK;
    let exact = mean.as_dvec3().length();
    assert!(mean.length() >= snap && exact < snap as f64, "f32 |N̄| {} exact {exact}", mean.length());
    let entry = find("aggregate_lobe_toksvig").unwrap();
    for a2 in [1.0e-8f32, 1.0e-6, 1.0e-4] {
        let lobe = aggregate_lobe_toksvig(mean, a2);
        assert_eq!(lobe.a2_iso, a2, "snapped: no widening");
        // The definition at the exact length, by acos and tan in f64. 1 − L
        // carries f64's rounding of L, 1.1e-16 of 9.7e-7: 1.2e-10 relative.
        let a = a2 as f64;
        let want = a + (1.0 - a) * exact.acos().tan().powi(2);
        let row = [mean.x as f64, mean.y as f64, mean.z as f64, a];
        let hull = entry.hulls(&row)[3];
        assert!((hull.reference / want - 1.0).abs() <= 1.0e-9, "α² {a}: reference {} vs {want}", hull.reference);
        assert!(hull.ill_conditioned(), "α² {a}: {hull:?}");
        assert!(hull.lo <= a && want <= hull.hi, "α² {a}: the hull {hull:?} holds both sides of the snap");
        // The f32 result is one of the values the neighbourhood reaches.
        assert!(hull.lo <= lobe.a2_iso as f64 && lobe.a2_iso as f64 <= hull.hi, "α² {a}: {hull:?}");
    }
}

/// The SGGX lobe of two lobes tilted ±θ in the xz plane, in closed form:
/// the mean of their surface matrices has eigenvalues α² + (1 − α²) sin²θ
/// (x), α² (y) and α² + (1 − α²) cos²θ (z, the normal for θ < 45°), so
/// α̃² = (λx + λy)/(2 λz) and the lobe is 2α̃² − α².
#[test]
fn sggx_lobe_of_two_tilted_lobes_is_its_closed_form() {
    for deg in [0.0f64, 1.0, 5.0, 16.7, 30.0, 44.0] {
        for a2 in [1.0e-3f64, 0.01, 0.1, 0.5] {
            let (s, c) = deg.to_radians().sin_cos();
            let normals = [Vec3::new(s as f32, 0.0, c as f32), Vec3::new(-s as f32, 0.0, c as f32)];
            let a32 = a2 as f32;
            let sg = normals.iter().fold(Sggx::default(), |acc, n| sggx_add(acc, sggx_from_normal(*n, a32), 0.5));
            let mean_normal = (normals[0] + normals[1]) * 0.5;
            let lobe = aggregate_lobe_sggx(sg, mean_normal, a32);
            let a = a32 as f64;
            let (lx, ly, lz) = (a + (1.0 - a) * s * s, a, a + (1.0 - a) * c * c);
            let want = (2.0 * (lx + ly) / (2.0 * lz) - a).clamp(a, 1.0);
            // sggx_to_ggx's 64 ULP relative, doubled by 2α̃² − ᾱ² where the spread is small.
            let tol = 256.0 * f32::EPSILON as f64 * (lx + ly) / lz + 4.0 * f32::EPSILON as f64 * want;
            assert!((lobe.a2_iso as f64 - want).abs() <= tol, "{deg}° α² {a2}: {} vs {want}", lobe.a2_iso);
            assert!(lobe.normal.abs_diff_eq(Vec3::Z, 1.0e-6), "{:?}", lobe.normal);
        }
    }
}

/// The mean S of identical samples is the sample's S, and its SGGX lobe is
/// the sample's normal and α²: the definition of aggregation on one lobe.
#[test]
fn sggx_lobe_of_identical_samples_is_the_sample() {
    let mut x = 0xC0FF_EE11u32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f64 / u32::MAX as f64
    };
    for _ in 0..4000 {
        let z = 2.0 * u() - 1.0;
        let phi = core::f64::consts::TAU * u();
        let n = DVec3::new((1.0 - z * z).sqrt() * phi.cos(), (1.0 - z * z).sqrt() * phi.sin(), z).as_vec3();
        let a2 = (1.0e-3f64.ln() * u()).exp() as f32;
        let k = 1 + (u() * 15.0) as usize;
        let one = sggx_from_normal(n, a2);
        let s = (0..k).fold(Sggx::default(), |acc, _| sggx_add(acc, one, 1.0 / k as f32));
        let lobe = aggregate_lobe_sggx(s, n, a2);
        // S's entries carry ~kε absolute from the sum: α² good to that over α².
        assert!((lobe.a2_iso / a2 - 1.0).abs() <= 64.0 * f32::EPSILON / a2, "α² {} for {a2}", lobe.a2_iso);
        assert!(lobe.normal.dot(n) > 1.0 - 1.0e-5);
    }
}

/// Both aggregates of a split pixel exist, each with its own members'
/// means; there is no third.
#[test]
fn both_aggregates_of_a_split_pixel_hold_their_members() {
    let near = GSample::new(Vec3::Z, 1.0, 0.01, 0).with_shadow(1.0);
    let far = GSample::new(Vec3::Z, 3.0, 0.25, 0).with_shadow(0.0);
    let px = [near, far, near, far];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    assert_eq!(c.counts, [2, 2]);
    for mode in MODES {
        let (a0, a1) = (aggregate(&px, &c, 0, mode, CENTRE).unwrap(), aggregate(&px, &c, 1, mode, CENTRE).unwrap());
        let (d0, d1) = if a0.view_depth < a1.view_depth { (a0, a1) } else { (a1, a0) };
        assert_eq!((d0.view_depth, d0.shadow, d0.sample_count), (1.0, 1.0, 2));
        assert_eq!((d1.view_depth, d1.shadow, d1.sample_count), (3.0, 0.0, 2));
        assert!((d0.lobe.a2_iso - 0.01).abs() < 1e-6 && (d1.lobe.a2_iso - 0.25).abs() < 1e-6);
        assert!(aggregate(&px, &c, 2, mode, CENTRE).is_none());
    }
}

/// The aggregate NDF filters' widening scale, from its definition
/// `α² = ᾱ² + k (α²_filter − ᾱ²)`: 0 is the unfiltered mean α², 1 the
/// filter's own lobe, and it is linear in k, on normals spread 20° apart.
#[test]
fn the_spread_scale_interpolates_between_the_mean_and_the_filter() {
    use agaa_math::stages::{StageSample, aggregate_samples};
    let tilt = |a: f32| GSample::new(Vec3::new(a.sin(), 0.0, a.cos()), 2.0, 0.01, 0);
    let px = [tilt(-0.17), tilt(0.17), tilt(-0.17), tilt(0.17)];
    let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
    let mean_n = px.iter().map(|s| s.normal).sum::<Vec3>() / 4.0;
    let s = px.iter().fold(Sggx::default(), |acc, p| sggx_add(acc, sggx_from_normal(p.normal, p.a2_widened), 0.25));
    for (mode, filtered) in [
        (NdfMode::Toksvig, aggregate_lobe_toksvig(mean_n, 0.01).a2_iso),
        (NdfMode::Sggx, aggregate_lobe_sggx(s, mean_n, 0.01).a2_iso),
    ] {
        let at = |k: f32| aggregate_samples(&stage, 0, 0, 0, mode, k, CENTRE.ndc, CENTRE.tan_half_fov).unwrap();
        assert!(filtered > 0.03, "{mode:?}: the spread widens ({filtered})");
        assert_eq!(at(1.0).lobe.a2_iso, filtered, "{mode:?}: k = 1 is the filter");
        assert!((at(0.0).lobe.a2_iso - 0.01).abs() < 1e-8, "{mode:?}: k = 0 is the mean");
        for k in [0.25f32, 0.5, 2.0] {
            let want = 0.01 + k * (filtered - 0.01);
            assert!((at(k).lobe.a2_iso - want).abs() <= 2e-7, "{mode:?} k {k}: {} vs {want}", at(k).lobe.a2_iso);
        }
    }
}

/// At k = 1 the aggregate's lobe is the filter's own, bit for bit, over
/// spreads from 3° to 57° and lobes from α² = 10⁻⁴ to 0.25: the widening
/// formula is not applied at k = 1, where ᾱ² + 1·(α² − ᾱ²) would round to
/// another value than α² in about 2% of f32 pairs.
#[test]
fn at_a_spread_scale_of_one_the_lobe_is_the_filters_bit_for_bit() {
    use agaa_math::stages::{StageSample, aggregate_samples};
    for a2 in [1.0e-4f32, 0.003, 0.01, 0.05, 0.25] {
        for step in 1..=20 {
            let half = 0.025 * step as f32;
            let tilt = |a: f32| GSample::new(Vec3::new(a.sin(), 0.0, a.cos()), 2.0, a2, 0);
            let px = [tilt(-half), tilt(half), tilt(-half), tilt(half)];
            let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
            let mean_n = px.iter().map(|s| s.normal).sum::<Vec3>() / 4.0;
            let s = px.iter().fold(Sggx::default(), |acc, p| sggx_add(acc, sggx_from_normal(p.normal, a2), 0.25));
            for (mode, filtered) in [
                (NdfMode::Toksvig, aggregate_lobe_toksvig(mean_n, a2).a2_iso),
                (NdfMode::Sggx, aggregate_lobe_sggx(s, mean_n, a2).a2_iso),
            ] {
                let p = aggregate_samples(&stage, 0, 0, 0, mode, 1.0, CENTRE.ndc, CENTRE.tan_half_fov).unwrap();
                assert_eq!(p.lobe.a2_iso, filtered, "{mode:?} α² {a2}, ±{half} rad");
            }
        }
    }
}

/// An aggregate's spread lobes, what its predicted error compares, are its
/// members' mean α² and Toksvig's widening of it, worked out in f64 for
/// two normals ±θ apart (|N̄| = cos θ, α'² = ᾱ² + (1 − ᾱ²) tan² θ), in
/// every NDF mode and at every spread scale: the prediction does not move
/// with the lobe it is shaded with.
#[test]
fn the_spread_lobes_are_the_mean_and_toksvigs_whatever_the_mode() {
    use agaa_math::stages::{StageSample, aggregate_samples};
    for (theta, a2) in [(0.05f32, 0.01f32), (0.3, 0.01), (0.3, 0.2), (0.6, 0.002)] {
        let tilt = |a: f32| GSample::new(Vec3::new(a.sin(), 0.0, a.cos()), 2.0, a2, 0);
        let stage: Vec<StageSample> = [tilt(-theta), tilt(theta)].iter().map(StageSample::from).collect();
        let (t, m) = (theta as f64, a2 as f64);
        let widened = m + (1.0 - m) * t.tan() * t.tan();
        for mode in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
            for k in [0.0, 0.2, 1.0] {
                let p = aggregate_samples(&stage, 0, 0, 0, mode, k, CENTRE.ndc, CENTRE.tan_half_fov).unwrap();
                assert_eq!(p.spread_a2[0], a2, "{mode:?} k {k}");
                let got = p.spread_a2[1] as f64;
                assert!((got / widened - 1.0).abs() < 1e-4, "{mode:?} k {k}, θ {theta}: {got} vs {widened}");
            }
        }
    }
}

/// The anisotropic SGGX aggregate: of identical samples its matrix is the
/// sample's own surface-like one, whatever k, and it shades as UE4's
/// standard model (the DESIGN identity D_SGGX = D_GGX, σ = Vis_Smith's);
/// of two normals tilted ±20° about x its matrix is worked out by hand at
/// k = −½, ½, 1 and 2.
#[test]
fn the_anisotropic_aggregate_keeps_the_spread_as_a_matrix() {
    use agaa_math::brdf::standard_shading;
    use agaa_math::stages::{MODEL_STANDARD, StageSample, aggregate_samples, sggx_widened, shade_model};
    let one = GSample::new(Vec3::new(0.3, 0.1, 0.95).normalize(), 2.0, 0.04, MODEL_STANDARD).with_material(
        Vec3::new(0.8, 0.6, 0.4),
        0.0,
        0.5,
    );
    let stage = vec![StageSample::from(&one); 4];
    for k in [0.5f32, 1.0, 2.0] {
        let p = aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, k, CENTRE.ndc, CENTRE.tan_half_fov)
            .unwrap();
        let want = sggx_from_normal(one.normal, 0.04);
        let got = p.sggx.expect("a matrix");
        assert!(got.diag.abs_diff_eq(want.diag, 1e-6) && got.off.abs_diff_eq(want.off, 1e-6), "k {k}: {got:?}");
        let v = Vec3::new(0.0, 0.2, 1.0).normalize();
        for l in [Vec3::new(0.5, -0.1, 0.86).normalize(), Vec3::new(-0.3, 0.4, 0.87).normalize()] {
            let iso = standard_shading(p.diffuse_color, p.specular_color, 0.04, one.normal, v, l);
            let aniso = shade_model(&p, v, l);
            assert!((aniso - iso).abs().max_element() <= 1e-4 * iso.max_element(), "k {k}: {aniso} vs {iso}");
        }
    }
    // ±20° about x: normals (0, ±sin, cos). The mean matrix has
    // Syy = a2 cos² + sin², Szz = a2 sin² + cos², Syz = 0 (the tilts
    // cancel), Sxx = a2; the mean lobe is +Z with α² = a2: S₀ = diag(a2,
    // a2, 1), D = S − S₀ = diag(0, p, −p) with p = sin² (1 − a2), and D on
    // the tangent plane (x, y) is diag(0, p, 0). So k = 1 (t = 2) gives
    // S + (2 − 1) diag(0, p, 0) = diag(a2, a2 + 2p, 1 − p), and k = 2
    // (t = 4) diag(a2, a2 + 4p, 1 − p): the normal entry stays S's.
    let (a2, t) = (0.01f32, 20f32.to_radians());
    let tilt = |sign: f32| GSample::new(Vec3::new(0.0, sign * t.sin(), t.cos()), 2.0, a2, MODEL_STANDARD);
    let px = [tilt(1.0), tilt(-1.0)];
    let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
    let widened = |k: f32| {
        aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, k, CENTRE.ndc, CENTRE.tan_half_fov)
            .unwrap()
            .sggx
            .unwrap()
    };
    let p = aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, 1.0, CENTRE.ndc, CENTRE.tan_half_fov)
        .unwrap();
    let s2 = t.sin() * t.sin();
    let spread = s2 * (1.0 - a2);
    let want = Vec3::new(a2, a2 + 2.0 * spread, 1.0 - spread);
    let got = p.sggx.unwrap();
    assert!(got.diag.abs_diff_eq(want, 2e-6), "{:?} vs {want:?}", got.diag);
    let four = Vec3::new(a2, a2 + 4.0 * spread, 1.0 - spread);
    assert!(widened(2.0).diag.abs_diff_eq(four, 4e-6), "{:?} vs {four:?}", widened(2.0).diag);
    // A negative share is no share: the mean lobe's own matrix.
    let none = widened(-0.5);
    assert!(none.diag.abs_diff_eq(Vec3::new(a2, a2, 1.0), 1e-6) && none.off.abs_diff_eq(Vec3::ZERO, 1e-6), "{none:?}");
    // k = 1/2 keeps the mean matrix itself: S' = S₀ + 1·(S − S₀) = S =
    // diag(a2, a2 cos² + sin², a2 sin² + cos²).
    let half =
        aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, 0.5, CENTRE.ndc, CENTRE.tan_half_fov)
            .unwrap();
    let c2 = t.cos() * t.cos();
    let mean = Vec3::new(a2, a2 * c2 + s2, a2 * s2 + c2);
    assert!(half.sggx.unwrap().diag.abs_diff_eq(mean, 2e-6), "{:?} vs {mean:?}", half.sggx.unwrap().diag);
    assert!(got.off.abs_diff_eq(Vec3::ZERO, 1e-6), "{:?}", got.off);
    assert_eq!(
        got,
        sggx_widened(
            px.iter().fold(Sggx::default(), |acc, s| sggx_add(acc, sggx_from_normal(s.normal, a2), 0.5)),
            p.lobe,
            1.0
        )
    );
}

/// `sggx_widened` from its definition, in f64 matrices: `S = Σ wᵢ (α²ᵢ I +
/// (1 − α²ᵢ) nᵢnᵢᵀ)`, `S₀` the mean lobe's, `S₀ + t (S − S₀)` up to
/// `t = 2k = 1`, then `S + (t − 1) T (S − S₀) T` with `T = I − n̄n̄ᵀ`; and
/// the straight line `S₀ + t (S − S₀)` at every t, which it replaced.
fn widened_by_definition(px: &[agaa_math::stages::StageSample], n: DVec3, k: f64) -> (DMat3, DMat3) {
    let outer = |v: DVec3| DMat3::from_cols(v * v.x, v * v.y, v * v.z);
    let w = 1.0 / px.len() as f64;
    let mean_a2 = px.iter().map(|s| s.a2 as f64).sum::<f64>() * w;
    let s = px.iter().fold(DMat3::ZERO, |m, p| {
        let a2 = p.a2 as f64;
        m + (DMat3::IDENTITY * a2 + outer(p.normal.as_dvec3()) * (1.0 - a2)) * w
    });
    let s0 = DMat3::IDENTITY * mean_a2 + outer(n) * (1.0 - mean_a2);
    let t = (2.0 * k).max(0.0);
    let line = s0 + (s - s0) * t;
    if t <= 1.0 {
        return (line, line);
    }
    let tangent = DMat3::IDENTITY - outer(n);
    (s + tangent * (s - s0) * tangent * (t - 1.0), line)
}

proptest! {
    /// The anisotropic widening at any share k (0 to 8, ½ and 1 included)
    /// of 2 to 16 samples over the hemisphere: its matrix is the
    /// definition's (f64 matrix products, above), and positive definite with
    /// its smallest eigenvalue (Jacobi, f64) at least the samples' mean α²:
    /// S, S₀ and the convex combinations between them are ⪰ ᾱ² I, and past S
    /// the widening adds a positive semi-definite term.
    #[test]
    fn the_anisotropic_widening_is_positive_definite_at_every_share(
        samples in proptest::collection::vec((unit_vec3_cap(0.0), 1e-3f32..=1.0), 2..16),
        k in prop_oneof![Just(0.5f32), Just(1.0f32), 0.0f32..8.0],
    ) {
        use agaa_math::stages::{MODEL_STANDARD, StageSample, aggregate_samples};
        use super::support::{jacobi, mat_of};
        let px: Vec<GSample> = samples.iter().map(|&(n, a2)| GSample::new(n, 2.0, a2, MODEL_STANDARD)).collect();
        let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
        let p = aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, k, CENTRE.ndc, CENTRE.tan_half_fov)
            .unwrap();
        let got = p.sggx.unwrap();
        let got = mat_of(got.diag.as_dvec3(), got.off.as_dvec3());
        let (want, _) = widened_by_definition(&stage, p.lobe.normal.as_dvec3(), k as f64);
        // f32 entries of magnitude ≤ 1 + 2k, each a handful of roundings.
        let tol = 1e-6 * (1.0 + 2.0 * k as f64);
        prop_assert!((got - want).to_cols_array().iter().all(|d| d.abs() <= tol), "k {k}: {got:?} vs {want:?}");
        let mean_a2 = stage.iter().map(|s| s.a2 as f64).sum::<f64>() / stage.len() as f64;
        let (lambda, _) = jacobi(got);
        prop_assert!(lambda[0] >= mean_a2 - 3.0 * tol, "k {k}: eigenvalues {lambda:?} below ᾱ² {mean_a2}");
    }
}

/// Two normals 100° apart (±50° about x), where the straight line
/// `S₀ + 2k (S − S₀)` at k = 1 has a negative eigenvalue: its normal entry
/// is `1 − 2 sin² 50° (1 − α²) < 0`. The widening keeps S's normal entry,
/// `1 − sin² 50° (1 − α²)`, and is positive definite.
#[test]
fn the_anisotropic_widening_stays_definite_where_the_straight_line_does_not() {
    use super::support::jacobi;
    use agaa_math::stages::{MODEL_STANDARD, StageSample, aggregate_samples};
    let (a2, t) = (0.01f32, 50f32.to_radians());
    let px = [1.0f32, -1.0].map(|sign| GSample::new(Vec3::new(0.0, sign * t.sin(), t.cos()), 2.0, a2, MODEL_STANDARD));
    let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
    let p = aggregate_samples(&stage, 0, 0, MODEL_STANDARD, NdfMode::SggxAniso, 1.0, CENTRE.ndc, CENTRE.tan_half_fov)
        .unwrap();
    let (_, line) = widened_by_definition(&stage, DVec3::Z, 1.0);
    let spread = (t.sin() * t.sin() * (1.0 - a2)) as f64;
    assert!((line.z_axis.z - (1.0 - 2.0 * spread)).abs() <= 1e-6 && line.z_axis.z < 0.0, "{line:?}");
    assert!(jacobi(line).0[0] < 0.0);
    let got = p.sggx.unwrap();
    assert!((got.diag.z as f64 - (1.0 - spread)).abs() <= 1e-6, "{got:?}");
    assert!(got.diag.x > 0.0 && got.diag.y > 0.0 && got.diag.z > 0.0 && got.off.abs().max_element() <= 1e-6);
}
