//! The hard-case catalogue, run on every change.
//!
//! Contract (agaa-math's robustness promise, `registry::contract_violation`):
//! for every finite input up to `CONTRACT_MAX` no NaN comes out, and no
//! infinity where the exact result is a finite f32; at the documented edges
//! the documented value comes out; NaN and infinite inputs give the
//! documented result and never a panic.

use agaa_math::brdf::{self, MIN_A2};
use agaa_math::registry::{Entry, contract_violation, registry};
use agaa_math::{kaplanyan, sggx, toksvig, tonemap};
use glam::{Vec2, Vec3};

/// A typical input row: the middle of each parameter's hostile list is not
/// typical, so take the entry's first hard case.
fn typical(e: &Entry) -> Vec<f64> {
    e.hard_cases[0].to_vec()
}

/// Offsets of each parameter in a flat row.
fn offsets(e: &Entry) -> Vec<usize> {
    e.params
        .iter()
        .scan(0, |o, p| {
            let at = *o;
            *o += p.ty.width();
            Some(at)
        })
        .collect()
}

/// The robustness contract (`agaa_math::registry::contract_violation`,
/// which `agaa-bench fuzz` checks on 10⁷ random hostile cases per function).
fn check_row(e: &Entry, row: &[f64], failures: &mut Vec<String>) {
    let got = (e.cpu)(row);
    if let Some(why) = contract_violation(e, row, &got) {
        failures.push(format!("{}({row:?}): {why}", e.name));
    }
}

#[test]
fn finite_inputs_give_finite_outputs() {
    let mut failures = Vec::new();
    for e in registry() {
        let at = offsets(e);
        let hostile: Vec<Vec<Vec<f64>>> = e.params.iter().map(|p| p.domain.hostile(p.ty)).collect();
        // Every hard case, and every hostile value of each parameter in turn.
        for row in e.hard_cases {
            check_row(e, row, &mut failures);
        }
        for (p, values) in hostile.iter().enumerate() {
            for v in values {
                let mut row = typical(e);
                row[at[p]..at[p] + v.len()].copy_from_slice(v);
                check_row(e, &row, &mut failures);
            }
        }
        // Then every combination, sampled: hostile values in all slots at once.
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..4000 {
            let mut row = Vec::with_capacity(e.input_width());
            for values in &hostile {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                row.extend_from_slice(&values[(x % values.len() as u64) as usize]);
            }
            check_row(e, &row, &mut failures);
        }
    }
    failures.truncate(20);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn non_finite_inputs_never_panic() {
    for e in registry() {
        let is_u32 = e.input_is_u32();
        for slot in 0..e.input_width() {
            if is_u32[slot] {
                continue;
            }
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut row = typical(e);
                row[slot] = bad;
                let out = std::panic::catch_unwind(|| (e.cpu)(&row));
                assert!(out.is_ok(), "{} panicked with {bad} in slot {slot}", e.name);
                assert_eq!(out.unwrap().len(), e.output_width());
            }
        }
    }
}

#[test]
fn clamped_parameters_map_nan_to_their_lower_bound() {
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    assert_eq!(brdf::clamp_a2(nan), MIN_A2);
    assert_eq!(brdf::clamp_a2(-inf), MIN_A2);
    assert_eq!(brdf::clamp_a2(inf), 1.0);
    assert_eq!(brdf::d_ggx(nan, 0.7), brdf::d_ggx(MIN_A2, 0.7));
    assert_eq!(brdf::d_ggx(0.3, nan), brdf::d_ggx(0.3, 0.0));
    assert_eq!(brdf::vis_smith(inf, 0.5, 0.5), brdf::vis_smith(1.0, 0.5, 0.5));
    assert_eq!(brdf::vis_smith(0.3, nan, -inf), brdf::vis_smith(0.3, 0.0, 0.0));
    assert_eq!(brdf::f_schlick(Vec3::splat(0.04), nan), brdf::f_schlick(Vec3::splat(0.04), 0.0));
    assert_eq!(brdf::diffuse_color(Vec3::ONE, nan), Vec3::ONE);
    assert_eq!(toksvig::toksvig_a2(0.2, nan), 1.0);
    assert_eq!(toksvig::toksvig_a2(nan, 1.0), MIN_A2);
    assert_eq!(kaplanyan::kaplanyan_a2(0.2, Vec2::ZERO, nan), 0.2);
    assert_eq!(kaplanyan::kaplanyan_rect(Vec2::new(nan, 1.0), Vec2::ZERO, 0.3), Vec2::new(0.3, 0.3));
    assert_eq!(
        tonemap::tonemap_karis(Vec3::new(nan, -inf, inf)),
        Vec3::new(0.0, 0.0, tonemap::HDR_MAX / (1.0 + tonemap::HDR_MAX))
    );
    assert_eq!(tonemap::tonemap_karis_inv(Vec3::splat(nan)), Vec3::ZERO);
}

#[test]
fn documented_edge_values() {
    let pi = core::f32::consts::PI;
    // GGX at the peak of the smoothest lobe: finite, 1/(π MIN_A2).
    assert_eq!(brdf::d_ggx(0.0, 1.0), MIN_A2 / (pi * MIN_A2 * MIN_A2));
    assert!(brdf::d_ggx(1.0e-40, 0.99999994).is_finite());
    // Grazing both ways: Vis_Smith → 1/α².
    assert_eq!(brdf::vis_smith(0.25, -1.0e-3, -2.0e-3), 4.0);
    // Light behind the surface: exactly black.
    let l = Vec3::new(0.0, 0.6, -0.8);
    assert_eq!(brdf::standard_shading(Vec3::ONE, Vec3::ONE, 1.0e-4, Vec3::Z, Vec3::Z, l), Vec3::ZERO);
    // Mirror reflection at the smallest α²: the largest value, still finite.
    let v = Vec3::new(0.6, 0.0, 0.8);
    let r = Vec3::new(-0.6, 0.0, 0.8);
    assert!(brdf::standard_shading(Vec3::ZERO, Vec3::ONE, 0.0, Vec3::Z, v, r).is_finite());
    // Zero vectors normalize to the fallback.
    assert_eq!(agaa_math::guard::normalize_or(Vec3::ZERO, Vec3::X), Vec3::X);
    assert_eq!(agaa_math::guard::normalize_or(Vec3::splat(1.0e-40), Vec3::X), Vec3::X);
    // Tangent parallel to the normal: Duff et al.'s tangent, orthogonal and unit.
    let t = agaa_math::guard::orthonormal_tangent(-Vec3::Z);
    assert!(t.dot(Vec3::Z).abs() < 1e-7 && (t.length() - 1.0).abs() < 1e-7);
    // SGGX: a zero matrix and a zero direction stay finite.
    assert!(sggx::sggx_d(sggx::Sggx::default(), Vec3::ZERO).is_finite());
    // Depths: huge and tiny.
    use agaa_math::cluster::cluster_distance;
    assert_eq!(cluster_distance(0, 1.0e-30, Vec3::Z, 0, 1.0e30, Vec3::Z), 1.0 / 0.01);
    assert_eq!(cluster_distance(0, 0.0, Vec3::Z, 0, 0.0, Vec3::Z), 0.0);
    assert_eq!(cluster_distance(0, f32::MAX, Vec3::Z, 0, -f32::MAX, Vec3::Z), 100.0);
}
