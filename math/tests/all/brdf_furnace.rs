//! Oracles for `agaa_math::brdf::standard_shading` as a whole: Helmholtz
//! reciprocity (v ↔ l) and the white furnace (with F = 1 the specular lobe
//! reflects at most what arrives), by quadrature, against the same model
//! written out independently in f64.

use super::support::SplitMix;
use agaa_math::brdf::standard_shading;
use glam::{DVec3, Vec3};

const PI: f64 = core::f64::consts::PI;

/// UE4's specular model in f64 from the papers: Walter's D, Smith's G1
/// product (Walter et al. 2007, eqs. 33-34) over 4 n·v n·l, F = 1.
fn model_specular(a2: f64, n: DVec3, v: DVec3, l: DVec3) -> f64 {
    let h = (v + l).normalize();
    let (nh, nv, nl) = (n.dot(h), n.dot(v), n.dot(l));
    if nl <= 0.0 || nv <= 0.0 || nh <= 0.0 {
        return 0.0;
    }
    let d = a2 / (PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2));
    let g1 = |c: f64| 2.0 * c / (c + (a2 + (1.0 - a2) * c * c).sqrt());
    d * g1(nv) * g1(nl) / (4.0 * nv * nl)
}

/// Directional albedo `∫ f(v, l) (n·l) dω_l` of a specular lobe, with the
/// half vector drawn from GGX itself: `tan² θ_h = α² u / (1 − u)` makes
/// `D(h)(n·h) dω_h = du dφ / 2π`, and `dω_l = 4 (v·h) dω_h`, so the
/// integrand `radiance(l) · 4 (v·h) / (D(h)(n·h))` is smooth in (u, φ) even
/// for glossy lobes. Midpoint rule. `radiance(l)` is `f(v, l)(n·l)`.
fn albedo(a2: f64, v: DVec3, radiance: impl Fn(DVec3) -> f64) -> f64 {
    let (nu, nphi) = (400, 256);
    let mut sum = 0.0;
    for i in 0..nu {
        let u = (i as f64 + 0.5) / nu as f64;
        let theta = (a2 * u / (1.0 - u)).sqrt().atan();
        let (s, c) = theta.sin_cos();
        let d = a2 / (PI * (s * s + a2 * c * c).powi(2));
        for j in 0..nphi {
            let phi = 2.0 * PI * (j as f64 + 0.5) / nphi as f64;
            let h = DVec3::new(s * phi.cos(), s * phi.sin(), c);
            let vh = v.dot(h);
            if vh <= 0.0 {
                continue;
            }
            let l = h * (2.0 * vh) - v;
            sum += radiance(l) * 4.0 * vh / (d * c);
        }
    }
    sum / (nu * nphi) as f64
}

#[test]
fn white_furnace_specular_reflects_at_most_what_arrives() {
    // Diffuse 0, F0 = 1 (so F = 1): ∫ spec (n·l) dω ≤ 1 (single scattering
    // loses energy to masking, never gains). n = +Z.
    for a2 in [1.0e-3, 1.0e-2, 0.1, 0.5, 1.0] {
        for theta_v in [0.0f64, 0.5, 1.0, 1.4] {
            let v = DVec3::new(theta_v.sin(), 0.0, theta_v.cos());
            let ours = albedo(a2, v, |l| {
                let r = standard_shading(Vec3::ZERO, Vec3::ONE, a2 as f32, Vec3::Z, v.as_vec3(), l.as_vec3());
                r.x as f64
            });
            let model = albedo(a2, v, |l| model_specular(a2, DVec3::Z, v, l) * l.z.max(0.0));
            // The quadrature is the same for both; they differ by f32 rounding
            // and UE4's n·v bias of 1e-5 (relative 1e-5/n·v in Vis).
            let tol = 2.0e-5 / v.z + 1.0e-5;
            assert!((ours - model).abs() <= tol * model, "α² {a2} θv {theta_v}: ours {ours} model {model}");
            // Energy: the quadrature error at this resolution is < 10⁻³.
            assert!(ours <= 1.0 + 1.0e-3, "α² {a2} θv {theta_v}: albedo {ours} > 1");
            if a2 <= 1.0e-2 && theta_v <= 0.5 {
                // A smooth lobe seen near normal incidence is almost a mirror:
                // masking costs ≤ 2%.
                assert!(ours >= 0.98, "α² {a2} θv {theta_v}: albedo {ours}");
            }
        }
    }
}

#[test]
fn lambert_part_of_the_furnace_is_the_diffuse_color() {
    // Specular 0 (F0 = 0, so F = 0 everywhere): L = (c/π)(n·l), ∫ over the
    // hemisphere = c, whatever v and α².
    let v = DVec3::new(0.6, 0.0, 0.8);
    let c = Vec3::new(0.2, 0.5, 0.9);
    let mut sum = DVec3::ZERO;
    let (nt, np) = (200, 64);
    for i in 0..nt {
        // Uniform in cos θ: dω = d(cos θ) dφ.
        let ct = (i as f64 + 0.5) / nt as f64;
        let st = (1.0 - ct * ct).sqrt();
        for j in 0..np {
            let phi = 2.0 * PI * (j as f64 + 0.5) / np as f64;
            let l = DVec3::new(st * phi.cos(), st * phi.sin(), ct);
            sum += standard_shading(c, Vec3::ZERO, 0.3, Vec3::Z, v.as_vec3(), l.as_vec3()).as_dvec3();
        }
    }
    let albedo = sum * (2.0 * PI / (nt * np) as f64);
    assert!((albedo - c.as_dvec3()).abs().max_element() < 1.0e-4, "{albedo:?}");
}

#[test]
fn standard_shading_is_reciprocal() {
    // f(v, l) = L(v, l)/(n·l) = L(l, v)/(n·v) (Helmholtz). The half vector is
    // the same sum either way and D, F see the same h; Vis swaps its
    // arguments, so only UE4's bias of 1e-5 on the view cosine breaks the
    // symmetry: ∂ln(n·v + σ(v))/∂(n·v) ≤ 2/n·v, so ≤ 2e-5 (1/n·v + 1/n·l)
    // relative between the two, plus F's rounding of v·h against l·h (a few
    // ULP of F).
    let mut rng = SplitMix(0x4E1);
    for _ in 0..20_000 {
        let n = rng.unit();
        let (v, l) = (rng.unit(), rng.unit());
        let (nv, nl) = (n.dot(v), n.dot(l));
        if nv < 0.05 || nl < 0.05 {
            continue;
        }
        let a2 = rng.log_range(1.0e-3, 1.0) as f32;
        let dc = Vec3::new(rng.uniform() as f32, rng.uniform() as f32, rng.uniform() as f32);
        let sc = Vec3::new(rng.uniform() as f32, rng.uniform() as f32, rng.uniform() as f32);
        let (n32, v32, l32) = (n.as_vec3(), v.as_vec3(), l.as_vec3());
        let f_vl = standard_shading(dc, sc, a2, n32, v32, l32).as_dvec3() / n32.dot(l32) as f64;
        let f_lv = standard_shading(dc, sc, a2, n32, l32, v32).as_dvec3() / n32.dot(v32) as f64;
        let tol = 2.0e-5 * (1.0 / nv + 1.0 / nl) + 1.0e-6;
        let rel = ((f_vl - f_lv).abs() / f_vl.max(f_lv)).max_element();
        assert!(rel <= tol, "α² {a2}: f(v,l) {f_vl:?} f(l,v) {f_lv:?}");
    }
}
