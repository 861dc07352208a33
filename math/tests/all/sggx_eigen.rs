//! Oracles for the SGGX eigen-solver (`sggx_max_eigenvalue`, `sggx_axis`,
//! `sggx_principal`, `sggx_tangent_block`, `sggx_eigenvalues`,
//! `sggx_to_ggx`, `sggx_to_ggx_aniso`) against cyclic Jacobi rotations in
//! f64 (`support::jacobi`), a different algorithm: no trigonometry, no
//! cross products, no Rayleigh step.
//!
//! Error model (backward stability): the f32 routes see S to ~ε·λ₃, so an
//! eigenvalue is good to a few ε·λ₃ absolute and an eigenvector to a few
//! ε·λ₃ over its eigenvalue gap.

use super::support::{SplitMix, coeffs_of, jacobi, mat_of};
use agaa_math::sggx::{self, Sggx};
use glam::{DMat3, DVec3, Vec3};

const EPS: f64 = f32::EPSILON as f64;

fn mat(s: Sggx) -> DMat3 {
    mat_of(s.diag.as_dvec3(), s.off.as_dvec3())
}

/// A case: S (f32), Jacobi's eigenvalues and eigenvectors of exactly that
/// f32 matrix, and a hint in the hemisphere of the principal axis.
struct Case {
    s: Sggx,
    lambda: [f64; 3],
    axes: [DVec3; 3],
    hint: Vec3,
}

/// Random S of four kinds: a rotated diagonal with separated eigenvalues
/// (anisotropic, λ₁/λ₃ down to 10⁻⁴); one whose top two eigenvalues are
/// within 0.5% to 5% (an ill-conditioned axis, where the eigen-solver's
/// degeneracy tests sit close to their thresholds); means of 2 to 4 surface
/// lobes within 40° (what aggregation builds), none surface-like; every
/// kind also scaled down by up to 10³ (SGGX is defined up to scale, and the
/// solver's tolerances must be relative).
fn cases(seed: u64, n: usize) -> Vec<Case> {
    let mut rng = SplitMix(seed);
    (0..n)
        .map(|i| {
            let scale = if i % 3 == 0 { rng.log_range(1.0e-3, 1.0) } else { 1.0 };
            let (diag, off) = if i % 4 == 0 {
                let l3 = rng.range(0.5, 1.0);
                let l1 = rng.log_range(1.0e-4, 0.3) * l3;
                let l2 = l1 + rng.range(0.05, 0.4) * l3;
                coeffs_of(rng.rotation(), DVec3::new(l1, l2, l3) * scale)
            } else if i % 4 == 2 {
                let l3 = rng.range(0.5, 1.0);
                let l1 = rng.log_range(1.0e-4, 0.5) * l3;
                let l2 = l3 * (1.0 - rng.log_range(5.0e-3, 5.0e-2));
                coeffs_of(rng.rotation(), DVec3::new(l1, l2, l3) * scale)
            } else {
                let axis = rng.unit();
                let k = 2 + (i / 2) % 3;
                let mut m = DMat3::ZERO;
                for _ in 0..k {
                    let n = (axis + rng.unit() * rng.range(0.0, 0.7)).normalize();
                    let a2 = rng.log_range(1.0e-4, 0.3);
                    m += (DMat3::from_diagonal(DVec3::splat(a2))
                        + DMat3::from_cols(n * n.x, n * n.y, n * n.z) * (1.0 - a2))
                        * (scale / k as f64);
                }
                (DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z), DVec3::new(m.y_axis.x, m.z_axis.x, m.z_axis.y))
            };
            let s = Sggx { diag: diag.as_vec3(), off: off.as_vec3() };
            let (lambda, axes) = jacobi(mat(s));
            let hint = (axes[2] * axes[2].dot(rng.unit()).signum() + rng.unit() * 0.3).normalize().as_vec3();
            Case { s, lambda, axes, hint }
        })
        .collect()
}

/// `|a ∓ b|` for the nearer sign (eigenvectors have no sign).
fn axis_err(a: Vec3, b: DVec3) -> f64 {
    let a = a.as_dvec3();
    (a - b).length().min((a + b).length())
}

#[test]
fn max_eigenvalue_is_jacobis_largest() {
    for c in cases(0xE16, 4000) {
        let got = sggx::sggx_max_eigenvalue(c.s) as f64;
        // Smith's formula: acos and cos of r ≈ ±1 lose √ε in the angle but
        // λ₃ = q + 2p cos(φ) is flat there; a few ε·λ₃, 64 with the trig.
        assert!((got - c.lambda[2]).abs() <= 64.0 * EPS * c.lambda[2], "{got} vs {:?}", c.lambda);
    }
}

#[test]
fn axis_of_the_exact_eigenvalue_is_the_eigenvector() {
    for c in cases(0xA715, 4000) {
        let v = sggx::sggx_axis(c.s, c.lambda[2] as f32, c.hint);
        let gap = c.lambda[2] - c.lambda[1];
        assert!((v.as_dvec3().length() - 1.0).abs() <= 4.0 * EPS, "unit");
        assert!(axis_err(v, c.axes[2]) <= 64.0 * EPS * c.lambda[2] / gap, "{v:?} vs {:?}", c.axes[2]);
        assert!(v.dot(c.hint) >= 0.0, "in the hint's hemisphere");
    }
}

#[test]
fn principal_is_jacobis_top_eigenvector_in_the_hints_hemisphere() {
    for c in cases(0x9121, 4000) {
        let v = sggx::sggx_principal(c.s, c.hint);
        let gap = c.lambda[2] - c.lambda[1];
        assert!(axis_err(v, c.axes[2]) <= 32.0 * EPS * c.lambda[2] / gap, "{v:?} vs {:?} ({:?})", c.axes[2], c.lambda);
        assert!(v.dot(c.hint) > 0.0, "{v:?} against hint {:?}", c.hint);
    }
}

#[test]
fn eigenvalues_are_jacobis() {
    for c in cases(0xE1, 4000) {
        let got = sggx::sggx_eigenvalues(c.s).as_dvec3();
        for k in 0..3 {
            assert!((got[k] - c.lambda[k]).abs() <= 16.0 * EPS * c.lambda[2], "λ{k}: {got:?} vs {:?}", c.lambda);
        }
    }
}

#[test]
fn tangent_block_in_the_exact_frame_gives_the_tangent_eigenpairs() {
    for c in cases(0x7B, 4000) {
        let n = c.axes[2].as_vec3();
        let t = agaa_math::guard::orthonormal_tangent(n);
        let b = n.cross(t);
        let (l1, l2, angle) = sggx::sggx_tangent_block(c.s, t, b);
        let tol = 16.0 * EPS * c.lambda[2];
        assert!(
            (l1 as f64 - c.lambda[0]).abs() <= tol && (l2 as f64 - c.lambda[1]).abs() <= tol,
            "{l1} {l2} vs {:?}",
            c.lambda
        );
        // λ₁'s axis at `angle` from t toward b (0 where λ₁ ≈ λ₂ within
        // EIGEN_DEGENERATE, by design).
        let axis = t * angle.cos() + b * angle.sin();
        let gap = c.lambda[1] - c.lambda[0];
        // The block's r = (λ₂ − λ₁)/2 against EIGEN_DEGENERATE · m, with 4× margin.
        let threshold = sggx::EIGEN_DEGENERATE as f64 * (c.lambda[0] + c.lambda[1]);
        if gap > 4.0 * threshold {
            assert!(axis_err(axis, c.axes[0]) <= 32.0 * EPS * c.lambda[2] / gap, "{axis:?} vs {:?}", c.axes[0]);
        } else if gap < 0.25 * threshold {
            assert_eq!(angle, 0.0);
        }
    }
}

#[test]
fn to_ggx_is_the_mean_tangent_ratio_of_jacobis_eigenvalues() {
    for c in cases(0x6611, 4000) {
        let lobe = sggx::sggx_to_ggx(c.s, c.hint);
        let want = (0.5 * (c.lambda[0] + c.lambda[1]) / c.lambda[2]).clamp(agaa_math::brdf::MIN_A2 as f64, 1.0);
        assert!((lobe.a2_iso as f64 - want).abs() <= 16.0 * EPS, "α² {} vs {want}", lobe.a2_iso);
        let gap = c.lambda[2] - c.lambda[1];
        assert!(axis_err(lobe.normal, c.axes[2]) <= 32.0 * EPS * c.lambda[2] / gap);
        assert!(lobe.normal.dot(c.hint) > 0.0);
    }
}

#[test]
fn to_ggx_aniso_is_jacobis_frame_and_ratios() {
    for c in cases(0xA115, 4000) {
        let lobe = sggx::sggx_to_ggx_aniso(c.s, c.hint);
        let (want_t, want_b) = (c.lambda[0] / c.lambda[2], c.lambda[1] / c.lambda[2]);
        assert!((lobe.a2_t as f64 - want_t).abs() <= 16.0 * EPS, "α_t² {} vs {want_t}", lobe.a2_t);
        assert!((lobe.a2_b as f64 - want_b).abs() <= 16.0 * EPS, "α_b² {} vs {want_b}", lobe.a2_b);
        let gap_n = c.lambda[2] - c.lambda[1];
        let gap_t = c.lambda[1] - c.lambda[0];
        assert!(axis_err(lobe.normal, c.axes[2]) <= 32.0 * EPS * c.lambda[2] / gap_n);
        assert!(lobe.tangent.as_dvec3().dot(lobe.normal.as_dvec3()).abs() <= 8.0 * EPS);
        assert!((lobe.tangent.as_dvec3().length() - 1.0).abs() <= 8.0 * EPS);
        // The tangent is λ₁'s axis and n × t λ₂'s (a right-handed frame),
        // except where λ₁ ≈ λ₂ within EIGEN_DEGENERATE (the axis is arbitrary
        // there by design); 4× that keeps rounding off the threshold.
        if gap_t > 4.0 * sggx::EIGEN_DEGENERATE as f64 * (c.lambda[0] + c.lambda[1]) {
            let tol = 64.0 * EPS * c.lambda[2] / gap_t;
            assert!(axis_err(lobe.tangent, c.axes[0]) <= tol, "{:?} vs {:?} λ {:?}", lobe.tangent, c.axes[0], c.lambda);
            assert!(axis_err(lobe.normal.cross(lobe.tangent), c.axes[1]) <= tol + 64.0 * EPS * c.lambda[2] / gap_n);
        }
    }
}

#[test]
fn degenerate_spectra_match_jacobi() {
    // Isotropic, rank one, two equal mirrors, and a crease of two mirrors.
    for (diag, off) in [
        (Vec3::ONE, Vec3::ZERO),
        (Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO),
        (Vec3::new(0.5, 0.0, 0.5), Vec3::ZERO),
        (Vec3::new(0.36, 0.0, 0.64), Vec3::new(0.0, 0.48, 0.0)),
        (Vec3::new(0.25, 0.25, 0.5), Vec3::new(0.25, 0.0, 0.0)),
    ] {
        let s = Sggx { diag, off };
        let (lambda, _) = jacobi(mat(s));
        let got = sggx::sggx_eigenvalues(s).as_dvec3();
        for k in 0..3 {
            assert!((got[k] - lambda[k]).abs() <= 1.0e-6, "{s:?}: {got:?} vs {lambda:?}");
        }
    }
}

/// Isotropy to EIGEN_DEGENERATE: for S = diag(λ − δ, λ, λ + δ) the rows of
/// S − (λ + δ)I are (−2δ, 0, 0) and (0, −δ, 0), so S counts as isotropic,
/// and the hint comes back, while 2δ ≤ EIGEN_DEGENERATE · tr S = 3λ·2⁻¹⁰;
/// past that the axis is Z.
#[test]
fn nearly_isotropic_matrices_return_the_hint_up_to_the_documented_tolerance() {
    let hint = Vec3::new(0.3, 0.5, 0.81).normalize();
    for lambda in [0.5f32, 1.0e-3] {
        let at = |f: f32| {
            let delta = f * sggx::EIGEN_DEGENERATE * lambda;
            let s = Sggx { diag: Vec3::new(lambda - delta, lambda, lambda + delta), off: Vec3::ZERO };
            (sggx::sggx_axis(s, lambda + delta, hint), sggx::sggx_principal(s, hint))
        };
        // 2δ = 2.4 ED·λ < 3 ED·λ: isotropic.
        assert_eq!(at(1.2), (hint, hint), "λ {lambda}");
        // 2δ = 4 ED·λ > 3 ED·λ: the axis.
        let (axis, principal) = at(2.0);
        assert!(axis.abs_diff_eq(Vec3::Z, 1.0e-6) && principal.abs_diff_eq(Vec3::Z, 1.0e-6), "{axis:?} {principal:?}");
    }
}

/// A repeated largest eigenvalue in a rotated frame: two perpendicular
/// mirrors n₁, n₂ (S = ½(n₁n₁ᵀ + n₂n₂ᵀ)). Every vector of their plane is an
/// eigenvector; the documented one is the hint projected onto the plane.
/// Rounding leaves the rows' crosses at ~ε², which must not be taken for
/// an axis.
#[test]
fn a_repeated_top_eigenvalue_gives_the_hint_projected_onto_its_plane() {
    let mut rng = SplitMix(0xC2EA5E);
    for _ in 0..2000 {
        let r = rng.rotation();
        let (n1, n2) = (r.col(0), r.col(1));
        let m = (DMat3::from_cols(n1 * n1.x, n1 * n1.y, n1 * n1.z) + DMat3::from_cols(n2 * n2.x, n2 * n2.y, n2 * n2.z))
            * 0.5;
        let s = Sggx {
            diag: DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z).as_vec3(),
            off: DVec3::new(m.y_axis.x, m.z_axis.x, m.z_axis.y).as_vec3(),
        };
        let hint = rng.unit();
        let plane_normal = r.col(2);
        let in_plane = hint - plane_normal * plane_normal.dot(hint);
        if in_plane.length() < 0.1 {
            continue; // the hint nearly along the plane's normal: the projection is ill-conditioned
        }
        let got = sggx::sggx_principal(s, hint.as_vec3()).as_dvec3();
        assert!((got - in_plane.normalize()).length() <= 1.0e-5, "{got:?} vs {:?}", in_plane.normalize());
    }
}

/// A matrix too small for f32's normal range (rows with subnormal squared
/// lengths) is isotropic to f32: the hint comes back (the CPU contract;
/// GPUs flush such inputs).
#[test]
fn a_subnormal_scale_matrix_returns_the_hint() {
    let s = Sggx { diag: Vec3::new(1.0e-20, 2.0e-20, 4.0e-20), off: Vec3::new(1.0e-21, 0.0, 0.0) };
    let hint = Vec3::new(0.6, 0.0, 0.8);
    assert_eq!(sggx::sggx_axis(s, 4.0e-20, hint), hint);
}

/// `longest3` returns the first of equally long vectors (its documented
/// tie rule, the WGSL twin's strict `>`): with an inexact λ the crossed rows
/// of `S − λI` can tie in length while pointing along different axes, so
/// the rule decides the axis and both twins must take the same one.
#[test]
fn longest3_keeps_the_first_of_a_tie() {
    let (x, y, z) = (Vec3::X, Vec3::Y, Vec3::Z);
    assert_eq!(sggx::longest3(x, y, z * 0.5), (x, 1.0), "a and b tie: a");
    assert_eq!(sggx::longest3(x * 0.5, y, z), (y, 1.0), "b and c tie: b");
    assert_eq!(sggx::longest3(x, y, z), (x, 1.0), "all three tie: a");
    assert_eq!(sggx::longest3(x * 0.5, y * 0.5, z), (z, 1.0), "the longest wins");
    // Through the eigenvector: S = diag(½, ½, ¼) with the estimate λ = 1 (not
    // an eigenvalue) has rows r₀ = (−½, 0, 0), r₁ = (0, −½, 0), r₂ = (0, 0, −¾),
    // whose crosses r₀ × r₁ = (0, 0, ¼), r₀ × r₂ = (0, −⅜, 0), r₁ × r₂ = (⅜, 0, 0)
    // tie between the second and the third: the second, −Y, turned into the
    // hint's hemisphere.
    let s = Sggx { diag: Vec3::new(0.5, 0.5, 0.25), off: Vec3::ZERO };
    let axis = sggx::sggx_axis(s, 1.0, Vec3::new(0.6, 0.6, 0.529_150_3));
    assert!(axis.abs_diff_eq(y, 1.0e-6), "{axis:?}: the first of the tied crosses");
}

/// A zero (or isotropic) tangent block has no λ₁ axis: the documented
/// answer is angle 0, so the anisotropic lobe's tangent is Duff et al.'s
/// `orthonormal_tangent(n)` itself (the registry's zero-matrix hard row of
/// `sggx_to_ggx_aniso`). `atan2(−0, −0) / 2 = −π/2` would turn it a quarter.
#[test]
fn a_zero_tangent_block_gives_the_orthonormal_tangent() {
    let (l1, l2, angle) = sggx::sggx_tangent_block(Sggx::default(), Vec3::X, Vec3::Y);
    assert_eq!((l1, l2, angle.to_bits()), (0.0, 0.0, 0.0f32.to_bits()));
    let (_, _, angle) = sggx::sggx_tangent_block(Sggx { diag: Vec3::ONE, off: Vec3::ZERO }, Vec3::X, Vec3::Y);
    assert_eq!(angle, 0.0, "isotropic: angle 0");
    for s in [Sggx::default(), Sggx { diag: Vec3::new(0.3, 0.3, 1.0), off: Vec3::ZERO }] {
        let lobe = sggx::sggx_to_ggx_aniso(s, Vec3::Z);
        let t0 = agaa_math::guard::orthonormal_tangent(lobe.normal);
        assert!(lobe.tangent.abs_diff_eq(t0, 1.0e-7), "{s:?}: {:?} vs {t0:?}", lobe.tangent);
    }
}
