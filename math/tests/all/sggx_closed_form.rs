//! Oracles for the SGGX distribution (`agaa_math::sggx`): D against the
//! matrix inverse, σ against the quadratic form, both tied together by
//! their integral identities over the sphere (by quadrature), for random
//! matrices that are not surface-like; the builders against their linear
//! algebra; `sggx_specular` against Heitz's model written out in f64.

use super::support::{SplitMix, coeffs_of, mat_of, sphere_integral};
use agaa_math::sggx::{self, Sggx};
use glam::{DMat3, DVec3, Vec3};

const EPS: f64 = f32::EPSILON as f64;
const PI: f64 = core::f64::consts::PI;

fn to_f32(diag: DVec3, off: DVec3) -> Sggx {
    Sggx { diag: diag.as_vec3(), off: off.as_vec3() }
}

/// The f64 matrix of an f32 SGGX value (exactly its entries).
fn mat(s: Sggx) -> DMat3 {
    mat_of(s.diag.as_dvec3(), s.off.as_dvec3())
}

/// Heitz et al. 2015, eq. 9, by the matrix inverse: `1 / (π √|S| (mᵀS⁻¹m)²)`.
fn d_inverse(s: DMat3, m: DVec3) -> f64 {
    let q = m.dot(s.inverse() * m);
    1.0 / (PI * s.determinant().sqrt() * q * q)
}

/// A random SGGX matrix that is not surface-like: a random rotation of
/// eigenvalues `λ₃ ∈ [0.5, 1]`, `λ₁, λ₂ ∈ [min_ratio, 1]·λ₃`, independent.
fn random_sggx(rng: &mut SplitMix, min_ratio: f64) -> (Sggx, DVec3) {
    let l3 = rng.range(0.5, 1.0);
    let l = DVec3::new(rng.log_range(min_ratio, 1.0) * l3, rng.log_range(min_ratio, 1.0) * l3, l3);
    let (diag, off) = coeffs_of(rng.rotation(), l);
    (to_f32(diag, off), l)
}

#[test]
fn projected_area_of_d_is_sigma() {
    // ∫ D(m) max(0, ω·m) dm = σ(ω) = √(ωᵀSω) (Heitz et al. 2015, eq. 2 with
    // eq. 8): quadrature over the hemisphere about ω, where the integrand is
    // smooth, against the quadratic form in f64.
    let mut rng = SplitMix(0x5166);
    for _ in 0..24 {
        let (s, _) = random_sggx(&mut rng, 0.1);
        let w = rng.unit();
        let sigma = w.dot(mat(s) * w).sqrt();
        for (name, d) in [("sggx_d", sggx::sggx_d as fn(Sggx, Vec3) -> f32), ("sggx_d_adjugate", sggx::sggx_d_adjugate)]
        {
            let area = sphere_integral(w, 0.0, 1.0, 48, 96, |m| d(s, m.as_vec3()) as f64 * m.dot(w));
            assert!((area / sigma - 1.0).abs() < 1.0e-5, "{name}: ∫D⟨ω,m⟩ = {area}, σ = {sigma} for {s:?}");
        }
        let got = sggx::sggx_sigma(s, w.as_vec3()) as f64;
        assert!((got / sigma - 1.0).abs() <= 8.0 * EPS, "sggx_sigma {got} vs {sigma}");
    }
}

#[test]
fn d_integrates_to_the_mean_projected_area() {
    // The normalization of a microflake D: with m = Au/|Au|, A = S^½, the
    // solid angle maps as dm = |A| du / |Au|³ and mᵀS⁻¹m = 1/|Au|², so
    // ∫ D(m) dm = (1/π) ∫ |S^½ u| du = (1/π) ∫ σ(u) du over the sphere
    // (4 for S = I, 2 ∫ D_GGX dω over a hemisphere for a surface). Both sides
    // by quadrature; the right one from the quadratic form in f64.
    let mut rng = SplitMix(0x50A);
    for _ in 0..24 {
        let (s, _) = random_sggx(&mut rng, 0.1);
        let sm = mat(s);
        let rhs = sphere_integral(DVec3::Z, -1.0, 1.0, 64, 128, |u| u.dot(sm * u).sqrt()) / PI;
        let lhs = sphere_integral(DVec3::Z, -1.0, 1.0, 64, 128, |m| sggx::sggx_d(s, m.as_vec3()) as f64);
        assert!((lhs / rhs - 1.0).abs() < 1.0e-5, "∫D = {lhs}, (1/π)∫σ = {rhs} for {s:?}");
    }
    let iso = Sggx { diag: Vec3::ONE, off: Vec3::ZERO };
    let total = sphere_integral(DVec3::Z, -1.0, 1.0, 16, 16, |m| sggx::sggx_d(iso, m.as_vec3()) as f64);
    assert!((total - 4.0).abs() < 1.0e-5, "S = I: ∫D = {total}");
}

#[test]
fn d_is_the_inverse_form_for_glossy_and_rough_lobes() {
    // Pointwise against the inverse in f64 of the same f32 matrix. sggx_d is
    // good to ~4ε λ₃/λ₁ relative (the registry's derivation); the adjugate
    // of the entries to ~4ε/(λ₁λ₂/λ₃²) (it cancels the whole determinant).
    let mut rng = SplitMix(0xD1);
    for i in 0..20_000 {
        let (s, l) = random_sggx(&mut rng, 1.0e-4);
        // Directions: uniform, or within a few α of the principal axis.
        let (_, axis) = super::support::jacobi(mat(s));
        let m = if i % 2 == 0 {
            rng.unit()
        } else {
            (axis[2] + rng.unit() * (l.x / l.z).sqrt() * rng.range(0.0, 3.0)).normalize()
        };
        let want = d_inverse(mat(s), m.as_vec3().as_dvec3());
        let got = sggx::sggx_d(s, m.as_vec3()) as f64;
        let tol = 4.0 * EPS * l.z / l.x.min(l.y) + 16.0 * EPS;
        assert!((got / want - 1.0).abs() <= tol, "sggx_d {got} vs {want}, λ {l:?}");
        let adj = sggx::sggx_d_adjugate(s, m.as_vec3()) as f64;
        let tol_adj = 8.0 * EPS * l.z * l.z / (l.x * l.y) + 16.0 * EPS;
        assert!((adj / want - 1.0).abs() <= tol_adj, "sggx_d_adjugate {adj} vs {want}, λ {l:?}");
    }
}

#[test]
fn sggx_quad_is_the_quadratic_form() {
    let mut rng = SplitMix(0x0AD);
    for _ in 0..20_000 {
        let (s, l) = random_sggx(&mut rng, 1.0e-3);
        let w = rng.unit32();
        let want = w.as_dvec3().dot(mat(s) * w.as_dvec3());
        // Nine products and a sum of terms ≤ λ₃ in size: ≤ ~10ε λ₃ absolute.
        let got = sggx::sggx_quad(s, w) as f64;
        assert!((got - want).abs() <= 10.0 * EPS * l.z, "{got} vs {want}");
    }
}

#[test]
fn surface_lobes_have_their_normal_as_an_axis() {
    // S = α² I + (1 − α²) n nᵀ: S n = n, S t = α² t for t ⊥ n, tr S = 1 + 2α².
    let mut rng = SplitMix(0x5F);
    for _ in 0..20_000 {
        let n = rng.unit32();
        let a2 = rng.log_range(1.0e-4, 1.0) as f32;
        let sm = mat(sggx::sggx_from_normal(n, a2));
        let (n64, a) = (n.as_dvec3(), a2 as f64);
        let t = n64.any_orthonormal_vector();
        assert!((sm * n64 - n64).abs().max_element() <= 4.0 * EPS, "S n ≠ n");
        assert!((sm * t - t * a).abs().max_element() <= 4.0 * EPS, "S t ≠ α² t");
        assert!((sm.col(0).x + sm.col(1).y + sm.col(2).z - (1.0 + 2.0 * a)).abs() <= 4.0 * EPS);
    }
}

#[test]
fn sggx_add_is_the_weighted_matrix_sum() {
    let mut rng = SplitMix(0xADD);
    for _ in 0..20_000 {
        let (acc, _) = random_sggx(&mut rng, 0.01);
        let (s, _) = random_sggx(&mut rng, 0.01);
        let w = rng.uniform() as f32;
        let want = mat(acc) + mat(s) * w as f64;
        let got = mat(sggx::sggx_add(acc, s, w));
        let err = (0..3).map(|c| (got.col(c) - want.col(c)).abs().max_element()).fold(0.0, f64::max);
        assert!(err <= 2.0 * EPS, "{err}");
    }
}

#[test]
fn sggx_specular_is_heitz_model_with_schlick() {
    // F(v·h) D(h) / ((n·v + σ(v)) (n·l + σ(l))) written out in f64: D by the
    // inverse, σ by the quadratic form, F by powi(5). Rough-to-glossy S
    // (λ₁/λ₃ ≥ 10⁻²), n the principal axis; the tolerance is sggx_d's
    // 4ε λ₃/λ₁ plus σ's 2ε λ₃/λ₁ per factor.
    let mut rng = SplitMix(0x5BEC);
    for _ in 0..20_000 {
        let (s, l) = random_sggx(&mut rng, 1.0e-2);
        let (_, axes) = super::support::jacobi(mat(s));
        let n = axes[2];
        let (v, li) = (rng.unit(), rng.unit());
        let (nv, nl) = (n.dot(v), n.dot(li));
        if nv < 0.05 || nl < 0.05 {
            continue;
        }
        let f0 = Vec3::new(0.04, 0.5, 0.9);
        let (n32, v32, l32) = (n.as_vec3(), v.as_vec3(), li.as_vec3());
        let (n64, v64, l64) = (n32.as_dvec3(), v32.as_dvec3(), l32.as_dvec3());
        let sm = mat(s);
        let h = (v64 + l64).normalize();
        let sigma = |w: DVec3| w.dot(sm * w).sqrt();
        let fc = (1.0 - v64.dot(h)).powi(5);
        let f = f0.as_dvec3() * (1.0 - fc) + DVec3::splat((50.0 * 0.5f64).min(1.0) * fc);
        let want = f * d_inverse(sm, h) / ((n64.dot(v64) + sigma(v64)) * (n64.dot(l64) + sigma(l64)));
        let got = sggx::sggx_specular(s, n32, v32, l32, f0).as_dvec3();
        let tol = 8.0 * EPS * l.z / l.x.min(l.y) + 64.0 * EPS;
        let rel = ((got - want).abs() / want).max_element();
        assert!(rel <= tol, "{got:?} vs {want:?}, λ {l:?}");
    }
}
