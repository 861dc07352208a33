//! Every guard, saturate, snap, clamp and threshold of the mirrored
//! functions has cases on both sides of it in the mirror's rows (the
//! default seed's random cases plus the hard cases, as `tests/all/mirror.rs`
//! runs them), and the guarded side is reached by a hard case, so the
//! coverage does not hang on the seed. A twin that drops a guard then
//! differs on a row the mirror runs.
//!
//! Each predicate reads the row (inputs rounded to f32, in the registry's
//! flat layout) and says whether the guard is active: whether the value it
//! clamps or tests lies beyond its threshold. It computes the guarded
//! quantity in f64 from the inputs, not with the function under test.

use agaa_bench::cases::{DEFAULT_CASES, DEFAULT_SEED, hard_rows, random_rows};
use agaa_math::registry::find;

type V = [f64; 3];

fn v(r: &[f64], at: usize) -> V {
    [r[at], r[at + 1], r[at + 2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn unit(a: V) -> V {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
/// `ωᵀSω` for an SGGX matrix stored at `at` (diagonal, then xy, xz, yz).
fn quad(r: &[f64], at: usize, w: V) -> f64 {
    let (d, o) = (v(r, at), v(r, at + 3));
    d[0] * w[0] * w[0]
        + d[1] * w[1] * w[1]
        + d[2] * w[2] * w[2]
        + 2.0 * (o[0] * w[0] * w[1] + o[1] * w[0] * w[2] + o[2] * w[1] * w[2])
}
fn det(r: &[f64], at: usize) -> f64 {
    let (d, o) = (v(r, at), v(r, at + 3));
    d[0] * (d[1] * d[2] - o[2] * o[2]) - o[0] * (o[0] * d[2] - o[2] * o[1]) + o[1] * (o[0] * o[2] - d[1] * o[1])
}
fn trace(r: &[f64], at: usize) -> f64 {
    r[at] + r[at + 1] + r[at + 2]
}

const MIN_A2: f64 = agaa_math::brdf::MIN_A2 as f64;
const MIN_LEN2: f64 = agaa_math::guard::MIN_LEN2 as f64;
const SNAP: f64 = 1.0 - agaa_math::toksvig::TOKSVIG_LENGTH_SLACK as f64;

/// (function, guard, whether the row is on the guarded side).
#[allow(clippy::type_complexity)]
const GUARDS: &[(&str, &str, fn(&[f64]) -> bool)] = &[
    ("clamp_a2", "a2 below MIN_A2", |r| r[0] < MIN_A2),
    ("clamp_a2", "a2 above 1", |r| r[0] > 1.0),
    ("d_ggx", "saturate(n·h) below 0", |r| r[1] < 0.0),
    ("d_ggx", "saturate(n·h) above 1", |r| r[1] > 1.0),
    ("d_ggx", "clamp_a2 below MIN_A2", |r| r[0] < MIN_A2),
    ("d_ggx_vec", "saturate(n·h) below 0", |r| dot(v(r, 1), v(r, 4)) < 0.0),
    ("vis_smith", "saturate(n·v) or saturate(n·l) below 0", |r| r[1] < 0.0 || r[2] < 0.0),
    ("vis_smith_joint_approx", "saturate(n·v) or saturate(n·l) below 0", |r| r[1] < 0.0 || r[2] < 0.0),
    ("vis_smith_joint_approx", "MIN_VIS_DENOM: both cosines ≤ 0", |r| r[1] <= 0.0 && r[2] <= 0.0),
    ("f_schlick", "saturate(v·h) below 0", |r| r[3] < 0.0),
    ("f_schlick", "saturate(50·specular.y) at 1", |r| 50.0 * r[1] >= 1.0),
    ("diffuse_color", "saturate(metallic) outside [0, 1]", |r| !(0.0..=1.0).contains(&r[3])),
    ("specular_color", "saturate(metallic) outside [0, 1]", |r| !(0.0..=1.0).contains(&r[3])),
    ("specular_color", "saturate(specular) outside [0, 1]", |r| !(0.0..=1.0).contains(&r[4])),
    ("half_vector", "|v + l|² below MIN_LEN2", |r| dot(add(v(r, 0), v(r, 3)), add(v(r, 0), v(r, 3))) < MIN_LEN2),
    ("standard_shading", "saturate(n·l) below 0", |r| dot(v(r, 7), v(r, 13)) < 0.0),
    ("standard_shading", "clamp_a2 below MIN_A2", |r| r[6] < MIN_A2),
    ("wrap_shading", "saturate((n·l + w)/(1 + w)) below 0", |r| dot(v(r, 4), v(r, 7)) + r[3].max(0.0) < 0.0),
    ("wrap_shading", "max(w, 0)", |r| r[3] < 0.0),
    ("normalize_or", "|v|² below MIN_LEN2: the fallback", |r| dot(v(r, 0), v(r, 0)) < MIN_LEN2),
    ("toksvig_a2", "the length snap at 1 − 2⁻²⁰", |r| r[1] >= SNAP),
    ("toksvig_a2", "saturate(length) above 1", |r| r[1] > 1.0),
    ("aggregate_lobe_toksvig", "the length snap at 1 − 2⁻²⁰", |r| dot(v(r, 0), v(r, 0)).sqrt() >= SNAP),
    ("aggregate_lobe_mean", "normalize_or's fallback", |r| dot(v(r, 0), v(r, 0)) < MIN_LEN2),
    ("sggx_d", "det below MIN_SGGX_DET", |r| det(r, 0) < agaa_math::sggx::MIN_SGGX_DET as f64),
    ("sggx_principal", "nearly isotropic: the hint is returned", |r| {
        let t = trace(r, 0) / 3.0;
        let spread = [r[0] - t, r[1] - t, r[2] - t, r[3], r[4], r[5]].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        spread <= agaa_math::sggx::EIGEN_DEGENERATE as f64 * t
    }),
    ("aggregate_lobe_sggx", "max(spread − ᾱ², ᾱ²): the mean α² wins", |r| {
        let n = unit(v(r, 6));
        let q = quad(r, 0, n);
        (trace(r, 0) - q) / q - r[9] < r[9]
    }),
    ("kaplanyan_hpp", "N·q below MIN_HPP_DOT", |r| {
        dot(unit(v(r, 0)), v(r, 6)) < agaa_math::kaplanyan::MIN_HPP_DOT as f64
    }),
    ("kaplanyan_rect", "the footprint cap", |r| {
        let cap = r[4].max(0.0);
        0.5 * (r[0].abs() + r[2].abs()) > cap || 0.5 * (r[1].abs() + r[3].abs()) > cap
    }),
    ("kaplanyan_rect", "max(cap, 0)", |r| r[4] < 0.0),
    ("kaplanyan_a2", "clamp_a2 above 1", |r| {
        let c = 2.0 * r[3].max(0.0) * (r[1] * r[1]).max(r[2] * r[2]);
        r[0].clamp(MIN_A2, 1.0) + c > 1.0
    }),
    ("kaplanyan_a2", "max(boost, 0)", |r| r[3] < 0.0),
    ("cluster_distance", "different models: CLUSTER_INCOMPATIBLE", |r| r[0] != r[5]),
    ("cluster_distance", "saturate(|Δz|/max): depths of opposite sign", |r| r[1] * r[6] < 0.0),
    ("oct_encode", "the lower hemisphere fold", |r| r[2] < 0.0),
    ("oct_decode", "the lower hemisphere fold", |r| 1.0 - r[0].abs() - r[1].abs() < 0.0),
    ("pack_r11g11b10", "a channel below 0 (clamped to 0)", |r| r[0] < 0.0 || r[1] < 0.0 || r[2] < 0.0),
    ("pack_r11g11b10", "a channel above R11_MAX or B10_MAX", |r| {
        r[0] > agaa_math::packing::R11_MAX as f64
            || r[1] > agaa_math::packing::R11_MAX as f64
            || r[2] > agaa_math::packing::B10_MAX as f64
    }),
    ("unorm_bits", "saturate(x) below 0", |r| r[0] < 0.0),
    ("unorm_bits", "saturate(x) above 1", |r| r[0] > 1.0),
    ("f16_bits", "overflow past 65504", |r| r[0].abs() > 65504.0),
    ("f16_bits", "binary16 subnormals below 2⁻¹⁴", |r| r[0].abs() < 1.0 / 16384.0),
    ("light_falloff", "saturate(window): beyond the radius", |r| r[0] * r[1] * r[1] > 1.0),
    ("light_falloff", "max(d², 0)", |r| r[0] < 0.0),
    ("tonemap_karis", "a channel above HDR_MAX", |r| r[..3].iter().any(|&c| c > agaa_math::tonemap::HDR_MAX as f64)),
    ("tonemap_karis", "a channel below 0", |r| r[..3].iter().any(|&c| c < 0.0)),
    ("tonemap_karis_inv", "max(T) above TONEMAP_T_MAX", |r| {
        r[..3].iter().any(|&t| t > agaa_math::tonemap::TONEMAP_T_MAX as f64)
    }),
];

#[test]
fn every_guard_has_mirror_cases_on_both_sides_and_a_hard_case_on_the_guarded_one() {
    let mut missing = Vec::new();
    for &(function, guard, active) in GUARDS {
        let e = find(function).unwrap_or_else(|| panic!("{function}: not in the registry"));
        let f32_row = |r: &Vec<f64>| -> Vec<f64> { r.iter().map(|&x| x as f32 as f64).collect() };
        let hard: Vec<Vec<f64>> = hard_rows(e, true).iter().map(f32_row).collect();
        let random: Vec<Vec<f64>> = random_rows(e, DEFAULT_CASES, DEFAULT_SEED).iter().map(f32_row).collect();
        let on = |rows: &[Vec<f64>]| rows.iter().filter(|r| active(r)).count();
        let (hard_on, random_on) = (on(&hard), on(&random));
        let all = hard.len() + random.len();
        eprintln!("{function:24} {guard:48} guarded: {hard_on} hard, {random_on} random of {all}");
        if hard_on == 0 {
            missing.push(format!("{function}: no hard case on the guarded side of `{guard}`"));
        }
        if hard_on + random_on == all {
            missing.push(format!("{function}: no case on the unguarded side of `{guard}`"));
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}
