//! Independent tools for the oracles: nothing here calls `agaa_math`.
//!
//! A fixed-seed generator, Gauss-Legendre quadrature, a cyclic Jacobi
//! eigen-solver for symmetric 3×3 matrices, and conversions between the
//! crate's SGGX coefficients and `glam::DMat3`. Written from the textbooks
//! (Golub & Van Loan, "Matrix Computations", §8.5 for Jacobi; Press et al.,
//! "Numerical Recipes", §4.6 for Gauss-Legendre), so a mistake in the
//! crate's formulas cannot be copied into its own yardstick.

use glam::{DMat3, DVec3, Vec3};

/// SplitMix64: a tiny fixed-seed generator (Steele et al. 2014).
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Log-uniform in `[lo, hi)`.
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        self.range(lo.ln(), hi.ln()).exp()
    }

    /// Uniform on the unit sphere (Archimedes: uniform z).
    pub fn unit(&mut self) -> DVec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, core::f64::consts::TAU);
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    /// A uniformly random rotation (columns: a right-handed orthonormal frame).
    pub fn rotation(&mut self) -> DMat3 {
        let z = self.unit();
        let x = (self.unit() - z * z.dot(self.unit())).cross(z);
        let x = if x.length() > 1e-3 { x.normalize() } else { z.any_orthonormal_vector() };
        DMat3::from_cols(x, z.cross(x), z)
    }

    /// A unit f32 vector drawn from the sphere.
    pub fn unit32(&mut self) -> Vec3 {
        self.unit().as_vec3()
    }
}

/// Gauss-Legendre nodes and weights on `[lo, hi]` (`n` nodes, exact for
/// polynomials of degree `2n − 1`). Nodes by Newton's method on `P_n`
/// from Tricomi's initial guesses.
pub fn gauss_legendre(n: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (core::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            // P_n(x) and P_n'(x) by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((lo + (hi - lo) * 0.5 * (x + 1.0), w * 0.5 * (hi - lo)));
    }
    out
}

/// `∫ f(ω) dω` over the part of the unit sphere with `cos θ ∈ [cos_lo,
/// cos_hi]` about the pole `axis`: Gauss-Legendre in cos θ, the periodic
/// trapezoid rule (spectrally accurate) in φ.
pub fn sphere_integral(
    axis: DVec3,
    cos_lo: f64,
    cos_hi: f64,
    n_theta: usize,
    n_phi: usize,
    f: impl Fn(DVec3) -> f64,
) -> f64 {
    let z = axis.normalize();
    let x = z.any_orthonormal_vector();
    let y = z.cross(x);
    let mut sum = 0.0;
    for (c, w) in gauss_legendre(n_theta, cos_lo, cos_hi) {
        let s = (1.0 - c * c).max(0.0).sqrt();
        let mut ring = 0.0;
        for k in 0..n_phi {
            let phi = core::f64::consts::TAU * (k as f64 + 0.5) / n_phi as f64;
            ring += f(z * c + (x * phi.cos() + y * phi.sin()) * s);
        }
        sum += w * ring * core::f64::consts::TAU / n_phi as f64;
    }
    sum
}

/// Eigen-decomposition of a symmetric matrix by cyclic Jacobi rotations:
/// eigenvalues ascending and the matching unit eigenvectors (columns).
///
/// Each rotation zeroes one off-diagonal entry (Golub & Van Loan, Alg.
/// 8.5.2); sweeps continue until the off-diagonal mass is below 10⁻³⁰ of
/// the matrix's. Quadratically convergent; a handful of sweeps in f64.
pub fn jacobi(m: DMat3) -> ([f64; 3], [DVec3; 3]) {
    // a[i][j]: row i, column j (`to_cols_array_2d` is column-major, the same for a symmetric matrix).
    let mut a = m.to_cols_array_2d();
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let norm: f64 = a.iter().flatten().map(|x| x * x).sum();
    for _sweep in 0..64 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if off <= 1e-30 * norm.max(1e-300) {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← Jᵀ A J, J = [[c, s], [−s, c]] in the (p, q) plane: columns, then rows.
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = core::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = core::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let mut pairs: Vec<(f64, DVec3)> =
        (0..3).map(|i| (a[i][i], DVec3::new(v[0][i], v[1][i], v[2][i]).normalize())).collect();
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    ([pairs[0].0, pairs[1].0, pairs[2].0], [pairs[0].1, pairs[1].1, pairs[2].1])
}

/// The symmetric matrix of SGGX coefficients `diag = (xx, yy, zz)`,
/// `off = (xy, xz, yz)`.
pub fn mat_of(diag: DVec3, off: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(diag.x, off.x, off.y),
        DVec3::new(off.x, diag.y, off.z),
        DVec3::new(off.y, off.z, diag.z),
    )
}

/// `R diag(λ) Rᵀ` as SGGX coefficients `(diag, off)`.
pub fn coeffs_of(r: DMat3, lambda: DVec3) -> (DVec3, DVec3) {
    let m = r * DMat3::from_diagonal(lambda) * r.transpose();
    (DVec3::new(m.x_axis.x, m.y_axis.y, m.z_axis.z), DVec3::new(m.y_axis.x, m.z_axis.x, m.z_axis.y))
}

#[test]
fn gauss_legendre_integrates_polynomials_and_the_sphere_exactly() {
    // Degree 2n − 1 = 9 with n = 5: ∫₀¹ x⁹ dx = 1/10.
    let s: f64 = gauss_legendre(5, 0.0, 1.0).iter().map(|(x, w)| w * x.powi(9)).sum();
    assert!((s - 0.1).abs() < 1e-15, "{s}");
    let area = sphere_integral(DVec3::Z, -1.0, 1.0, 8, 8, |_| 1.0);
    assert!((area - 4.0 * core::f64::consts::PI).abs() < 1e-12, "{area}");
    // ∫ max(0, cos θ) over the sphere = π.
    let proj =
        sphere_integral(DVec3::new(0.3, -0.2, 0.9), 0.0, 1.0, 8, 8, |w| w.dot(DVec3::new(0.3, -0.2, 0.9).normalize()));
    assert!((proj - core::f64::consts::PI).abs() < 1e-12, "{proj}");
}

#[test]
fn jacobi_diagonalizes_known_matrices() {
    let mut rng = SplitMix(0x1AC0B1);
    for _ in 0..200 {
        let r = rng.rotation();
        let l = DVec3::new(rng.range(0.0, 0.3), rng.range(0.3, 0.6), rng.range(0.6, 1.0));
        let (diag, off) = coeffs_of(r, l);
        let (got, vecs) = jacobi(mat_of(diag, off));
        for k in 0..3 {
            assert!((got[k] - l[k]).abs() < 1e-14, "{got:?} vs {l:?}");
            assert!(vecs[k].dot(r.col(k)).abs() > 1.0 - 1e-12);
        }
    }
}
