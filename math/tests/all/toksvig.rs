//! Properties of `agaa_math::toksvig`: identity at |N̄| = 1, monotone
//! widening, the limit at |N̄| = 0, and the mip chain.

use agaa_math::brdf::clamp_a2;
use agaa_math::strategies::{a2, unit_vec3};
use agaa_math::toksvig::{MipError, NormalMips, toksvig_a2};
use glam::Vec3;
use proptest::prelude::*;

proptest! {
    #[test]
    fn unit_length_is_the_identity(a2 in a2()) {
        prop_assert_eq!(toksvig_a2(a2, 1.0), clamp_a2(a2));
    }

    #[test]
    fn widens_monotonically_as_the_normal_shortens(a2 in a2(), l1 in 0.0f32..=1.0, l2 in 0.0f32..=1.0) {
        let (short, long) = if l1 <= l2 { (l1, l2) } else { (l2, l1) };
        let (wide, narrow) = (toksvig_a2(a2, short), toksvig_a2(a2, long));
        prop_assert!(wide >= narrow, "|N̄| {short} → {wide}, |N̄| {long} → {narrow}");
        prop_assert!(narrow >= clamp_a2(a2) && wide <= 1.0);
    }

    /// Against the definition in f64 by another route: the mean angle
    /// θ̄ = acos L, then α² + (1 − α²) tan² θ̄ (capped at 1).
    #[test]
    fn is_alpha2_plus_tan2_of_the_mean_angle(a2 in 1.0e-4f32..1.0, len in 0.05f32..=0.9999) {
        let (a, theta) = (a2 as f64, (len as f64).acos());
        let want = (a + (1.0 - a) * theta.tan().powi(2)).min(1.0);
        let got = toksvig_a2(a2, len) as f64;
        // L's rounding enters with condition 2(1 − α²)/(L² α'²).
        let kappa = 2.0 * (1.0 - a) / ((len as f64).powi(2) * want) + 4.0;
        prop_assert!((got / want - 1.0).abs() <= kappa * 1.2e-7, "{got} vs {want}");
    }

    #[test]
    fn mips_of_a_constant_map_keep_unit_length(n in unit_vec3(), w in 1u32..20, h in 1u32..20) {
        let mips = NormalMips::build(w, h, vec![n; (w * h) as usize]).unwrap();
        let last = mips.level_count() - 1;
        prop_assert_eq!(mips.size(last), Some((1, 1)));
        let top = mips.texel(last, 0, 0).unwrap();
        prop_assert!((top.length() - 1.0).abs() < 1e-5);
    }
}

/// The module docs' comparison with UE4's texture-compressor form, for k
/// normals tilted by θ around their mean (|N̄| = cos θ): the mixture's
/// Beckmann-proxy slope variance is α² + tan²θ; ours is within 1% of it,
/// UE4's form is 11% low at 16.7° and 22% at 25° (α² = 0.01).
#[test]
fn ue4_form_is_low_by_what_the_docs_say() {
    let ue4 = |a: f64, l: f64| {
        let b = 2.0 * (1.0 - l) / l * (a - 1.0);
        (b - a) / (b - 1.0)
    };
    for (deg, low) in [(16.7f64, 0.107), (25.0, 0.216)] {
        let l = deg.to_radians().cos();
        let mixture = 0.01 + deg.to_radians().tan().powi(2);
        let ours = toksvig_a2(0.01, l as f32) as f64;
        assert!((ours / mixture - 1.0).abs() < 0.011, "{deg}°: {ours} vs {mixture}");
        let shortfall = 1.0 - ue4(0.01, l) / mixture;
        assert!((shortfall - low).abs() < 0.002, "{deg}°: UE4 form low by {shortfall}");
    }
}

#[test]
fn opposite_normals_give_the_widest_lobe() {
    assert_eq!(toksvig_a2(0.01, 0.0), 1.0);
    assert_eq!(toksvig_a2(1.0, 0.0), 1.0);
    assert_eq!(toksvig_a2(0.0, 0.0), 1.0);
    assert_eq!(toksvig_a2(0.3, f32::NAN), 1.0, "NaN length is treated as 0");
}

#[test]
fn mip_chain_averages_without_normalizing() {
    // A 2×2 map with two opposite pairs averages to length 0 at level 1.
    let normals = vec![Vec3::Z, -Vec3::Z, Vec3::X, -Vec3::X];
    let mips = NormalMips::build(2, 2, normals).unwrap();
    assert_eq!(mips.level_count(), 2);
    assert_eq!(mips.texel(1, 0, 0), Some(Vec3::ZERO));
    assert_eq!(mips.toksvig_a2(1, 0, 0, 0.01), Some(1.0));
    assert_eq!(mips.toksvig_a2(0, 0, 0, 0.01), Some(0.01));
    assert_eq!(mips.texel(2, 0, 0), None);
    assert_eq!(mips.texel(0, 2, 0), None);
}

#[test]
fn odd_sizes_count_every_texel_once() {
    // 3×1: level 1 is 1×1 and holds the mean of all three.
    let mips = NormalMips::build(3, 1, vec![Vec3::X, Vec3::Y, Vec3::Z]).unwrap();
    assert_eq!(mips.size(1), Some((1, 1)));
    assert!(mips.texel(1, 0, 0).unwrap().abs_diff_eq(Vec3::splat(1.0 / 3.0), 1e-7));
}

#[test]
fn bad_sizes_are_errors() {
    assert_eq!(NormalMips::build(0, 4, vec![]), Err(MipError::Empty));
    assert_eq!(NormalMips::build(2, 2, vec![Vec3::Z; 3]), Err(MipError::SizeMismatch { expected: 4, got: 3 }));
}

/// The length slack: lengths within 2⁻²⁰ of 1 are rounding and give α²
/// exactly; the first f32 below the slack already widens, by the formula.
#[test]
fn the_length_slack_is_exactly_two_to_the_minus_twenty() {
    use agaa_math::toksvig::TOKSVIG_LENGTH_SLACK;
    assert_eq!(TOKSVIG_LENGTH_SLACK, 2f32.powi(-20));
    let edge = 1.0 - TOKSVIG_LENGTH_SLACK; // exact in f32
    let below = f32::from_bits(edge.to_bits() - 1);
    for a2 in [1.0e-6f32, 1.0e-4, 0.01, 0.3] {
        assert_eq!(toksvig_a2(a2, edge), a2, "at the slack");
        assert_eq!(toksvig_a2(a2, 0.9999999), a2, "inside the slack");
        let got = toksvig_a2(a2, below) as f64;
        let (a, theta) = (a2 as f64, (below as f64).acos());
        let want = a + (1.0 - a) * theta.tan().powi(2);
        // At L ≈ 1 − 2⁻²⁰, 1 − L² is exact (Sterbenz) and the spread ≈ 2⁻¹⁹.
        assert!((got - want).abs() <= 4.0 * f32::EPSILON as f64 * want, "α² {a2}: {got} vs {want}");
        assert!(got > a, "just past the slack the lobe widens");
    }
}

/// A mean angle of 45° or more (L ≤ 1/√2, tan² θ̄ ≥ 1) is the widest lobe;
/// just inside it is not.
#[test]
fn forty_five_degrees_of_spread_is_the_widest_lobe() {
    let l = core::f64::consts::FRAC_1_SQRT_2;
    assert_eq!(toksvig_a2(0.01, (l - 1.0e-6) as f32), 1.0);
    let inside = toksvig_a2(0.01, (l + 1.0e-3) as f32) as f64;
    let theta = (l + 1.0e-3).acos();
    let want = 0.01 + 0.99 * theta.tan().powi(2);
    assert!(inside < 1.0 && (inside / want - 1.0).abs() < 1.0e-5, "{inside} vs {want}");
}

/// A 5×3 map of distinct texels: every level's size, every texel's value
/// as the mean of the texels it covers (computed here by brute force over
/// level-0 coordinates), and no texel outside the level.
#[test]
fn mip_chain_of_a_non_square_map_is_the_block_means() {
    let (w, h) = (5u32, 3u32);
    let texel = |x: u32, y: u32| Vec3::new(x as f32, 10.0 * y as f32, 1.0 + (x * y) as f32);
    let mips = NormalMips::build(w, h, (0..h).flat_map(|y| (0..w).map(move |x| texel(x, y))).collect()).unwrap();
    // 5×3 → 2×1 → 1×1: odd edges join the texel before them.
    assert_eq!(mips.level_count(), 3);
    assert_eq!(
        [mips.size(0), mips.size(1), mips.size(2), mips.size(3)],
        [Some((5, 3)), Some((2, 1)), Some((1, 1)), None]
    );
    for y in 0..h {
        for x in 0..w {
            assert_eq!(mips.texel(0, x, y), Some(texel(x, y)));
        }
    }
    // Level 1, texel (i, 0) covers x ∈ {2i, 2i + 1} (plus x = 4 for i = 1) and every y.
    for (i, xs) in [(0u32, vec![0u32, 1]), (1, vec![2, 3, 4])] {
        let cover: Vec<Vec3> = xs.iter().flat_map(|&x| (0..h).map(move |y| texel(x, y))).collect();
        let mean = cover.iter().sum::<Vec3>() / cover.len() as f32;
        assert!(mips.texel(1, i, 0).unwrap().abs_diff_eq(mean, 1e-5), "level 1 ({i}, 0)");
    }
    let all = (0..h).flat_map(|y| (0..w).map(move |x| texel(x, y))).sum::<Vec3>() / 15.0;
    // Level 2 is the mean of level 1's two texels (6 and 9 texels: not the plain mean of all 15).
    let l1 = (mips.texel(1, 0, 0).unwrap() + mips.texel(1, 1, 0).unwrap()) * 0.5;
    assert!(mips.texel(2, 0, 0).unwrap().abs_diff_eq(l1, 1e-5) && !l1.abs_diff_eq(all, 1e-3));
    assert_eq!(mips.texel(0, 5, 0), None);
    assert_eq!(mips.texel(0, 0, 3), None);
    assert_eq!(mips.texel(1, 2, 0), None);
    assert_eq!(mips.texel(1, 0, 1), None);
    assert_eq!(mips.toksvig_a2(0, 5, 0, 0.1), None);
    // A 1×4 column halves only its height.
    let mips = NormalMips::build(1, 4, vec![Vec3::Z; 4]).unwrap();
    assert_eq!([mips.size(1), mips.size(2)], [Some((1, 2)), Some((1, 1))]);
}

#[test]
fn mip_errors_say_what_is_wrong() {
    assert_eq!(MipError::Empty.to_string(), "normal map has zero width or height");
    assert_eq!(
        MipError::SizeMismatch { expected: 4, got: 3 }.to_string(),
        "normal map needs width x height = 4 texels, got 3"
    );
}
