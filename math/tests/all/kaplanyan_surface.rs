//! Oracles for `agaa_math::kaplanyan` on analytic curved surfaces: the
//! seed's whole chain (quad mean, hpp, fine differences, rectangle, α²) run
//! on the normals of a sphere and of a cylinder seen orthographically, with
//! interpolated (non-unit) fragment normals and tangents that are not
//! orthogonal to them, against what the exact curvature predicts: the
//! normal turns by `dn = S(dP)` (the shape operator: `dP/R` on a sphere of
//! radius R, its component across the axis over R on a cylinder), so over
//! one pixel of size h the slope `hpp` moves by `−h (n_x·S, n_x·T)` along x
//! (and likewise along y), which gives the rectangle and the widening.

use super::support::SplitMix;
use agaa_math::kaplanyan::{
    KAPLANYAN_BOOST, KAPLANYAN_MAX_FOOTPRINT, kaplanyan_a2, kaplanyan_hpp, kaplanyan_rect, quad_mean_step,
};
use glam::{DMat3, DVec3, Vec2, Vec3};

/// An analytic surface `z = f(x, y)` seen orthographically down −Z, one
/// pixel per `h` of x and y: its point, unit normal, and the exact
/// derivatives of the normal along screen x and y.
#[derive(Debug, Clone, Copy)]
enum Surface {
    /// Sphere of radius R about the origin, upper half.
    Sphere(f64),
    /// Cylinder of radius R about the y axis, upper half.
    Cylinder(f64),
}

impl Surface {
    fn point(self, x: f64, y: f64) -> DVec3 {
        match self {
            Surface::Sphere(r) => DVec3::new(x, y, (r * r - x * x - y * y).sqrt()),
            Surface::Cylinder(r) => DVec3::new(x, y, (r * r - x * x).sqrt()),
        }
    }

    fn normal(self, x: f64, y: f64) -> DVec3 {
        let p = self.point(x, y);
        match self {
            Surface::Sphere(r) => p / r,
            Surface::Cylinder(r) => DVec3::new(p.x, 0.0, p.z) / r,
        }
    }

    /// ∂P/∂x and ∂P/∂y of the screen parametrization.
    fn tangents(self, x: f64, y: f64) -> (DVec3, DVec3) {
        let p = self.point(x, y);
        match self {
            Surface::Sphere(_) => (DVec3::new(1.0, 0.0, -x / p.z), DVec3::new(0.0, 1.0, -y / p.z)),
            Surface::Cylinder(_) => (DVec3::new(1.0, 0.0, -x / p.z), DVec3::new(0.0, 1.0, 0.0)),
        }
    }

    /// ∂n/∂x and ∂n/∂y from the curvature: the shape operator applied to
    /// ∂P/∂x and ∂P/∂y (1/R on a sphere; 1/R across the axis, 0 along it,
    /// on a cylinder).
    fn normal_derivatives(self, x: f64, y: f64) -> (DVec3, DVec3) {
        let (px, py) = self.tangents(x, y);
        match self {
            Surface::Sphere(r) => (px / r, py / r),
            Surface::Cylinder(r) => {
                let across = |d: DVec3| DVec3::new(d.x, 0.0, d.z) / r;
                (across(px), across(py))
            }
        }
    }
}

/// The seed's G-buffer fill on one 2×2 quad whose pixel (0, 0) sits at
/// integer pixel `(px, py)` (even): fine derivatives as differences along
/// the quad's rows and columns, exactly as `ddx_fine`/`ddy_fine`.
/// Returns per pixel `(hpp, rect, α²)` in the order (0,0), (1,0), (0,1), (1,1).
struct Quad {
    hpp: [Vec2; 4],
    rect: [Vec2; 4],
    a2: [f32; 4],
}

fn run_quad(surface: Surface, h: f64, px: u32, py: u32, centre: (f64, f64), tangent_along_y: bool, a2: f32) -> Quad {
    let at = |i: usize, j: usize| (centre.0 + (i as f64 - 0.5) * h, centre.1 + (j as f64 - 0.5) * h);
    let idx = |i: usize, j: usize| 2 * j + i;
    // Unit geometric normals (the listing's normalize(TangentToWorld[2])).
    let n: Vec<Vec3> = (0..4)
        .map(|k| {
            let (x, y) = at(k % 2, k / 2);
            surface.normal(x, y).as_vec3()
        })
        .collect();
    // Quad mean: x step with ddx_fine(n), then y step with ddy_fine of the result.
    let nx: Vec<Vec3> = (0..4)
        .map(|k| {
            let (i, j) = (k % 2, k / 2);
            quad_mean_step(n[k], n[idx(1, j)] - n[idx(0, j)], px + i as u32)
        })
        .collect();
    let q: Vec<Vec3> = (0..4)
        .map(|k| {
            let (i, j) = (k % 2, k / 2);
            quad_mean_step(nx[k], nx[idx(i, 1)] - nx[idx(i, 0)], py + j as u32)
        })
        .collect();
    // Interpolated fragment normals are not unit; tangents are not orthogonal.
    let hpp: Vec<Vec2> = (0..4)
        .map(|k| {
            let (x, y) = at(k % 2, k / 2);
            let nn = surface.normal(x, y);
            let (tx, ty) = surface.tangents(x, y);
            let t = if tangent_along_y { ty } else { tx } + nn * 0.4;
            kaplanyan_hpp((nn * 1.7).as_vec3(), t.as_vec3(), q[k])
        })
        .collect();
    let mut out = Quad { hpp: [Vec2::ZERO; 4], rect: [Vec2::ZERO; 4], a2: [0.0; 4] };
    for k in 0..4 {
        let (i, j) = (k % 2, k / 2);
        let ddx = hpp[idx(1, j)] - hpp[idx(0, j)];
        let ddy = hpp[idx(i, 1)] - hpp[idx(i, 0)];
        out.hpp[k] = hpp[k];
        out.rect[k] = kaplanyan_rect(ddx, ddy, KAPLANYAN_MAX_FOOTPRINT);
        out.a2[k] = kaplanyan_a2(a2, out.rect[k], KAPLANYAN_BOOST);
    }
    out
}

/// The curvature's prediction at a point: the fragment frame (S, T) there
/// and the exact normal derivatives times the pixel size.
fn predict(surface: Surface, h: f64, at: (f64, f64), tangent_along_y: bool) -> (DVec3, DVec3, DVec3, DVec3) {
    let (x, y) = at;
    let n = surface.normal(x, y);
    let (tx, ty) = surface.tangents(x, y);
    let t = if tangent_along_y { ty } else { tx };
    let s = (t - n * n.dot(t)).normalize();
    let b = n.cross(s);
    let (dnx, dny) = surface.normal_derivatives(x, y);
    (s, b, dnx * h, dny * h)
}

#[test]
fn the_chain_on_a_sphere_and_a_cylinder_follows_the_curvature() {
    let mut rng = SplitMix(0xCA1);
    for case in 0..400 {
        let r = rng.log_range(5.0, 50.0);
        let surface = if case % 2 == 0 { Surface::Sphere(r) } else { Surface::Cylinder(r) };
        // κh = h/R ∈ [0.004, 0.02]: the first-order prediction is good to O(κh).
        let h = r * rng.range(0.004, 0.02);
        let centre = (rng.range(-0.6, 0.6) * r, rng.range(-0.5, 0.5) * r);
        let centre = if matches!(surface, Surface::Sphere(_)) && centre.0.hypot(centre.1) > 0.7 * r {
            (0.3 * r, 0.2 * r)
        } else {
            centre
        };
        let along_y = rng.uniform() < 0.5;
        let (px, py) = (2 * (rng.uniform() * 1000.0) as u32, 2 * (rng.uniform() * 1000.0) as u32);
        let a2 = rng.log_range(1.0e-4, 0.1) as f32;
        let quad = run_quad(surface, h, px, py, centre, along_y, a2);
        let (s, b, dx, dy) = predict(surface, h, centre, along_y);
        for k in 0..4 {
            let (oi, oj) = ((k % 2) as f64 - 0.5, (k / 2) as f64 - 0.5);
            // hpp: the quad normal's slope seen from this pixel, −(offset · dn)
            // in (S, T), to first order (O(κh) relative).
            let delta = -(dx * oi + dy * oj);
            let want = Vec2::new(delta.dot(s) as f32, delta.dot(b) as f32);
            let scale = (dx.length() + dy.length()) as f32;
            assert!(
                (quad.hpp[k] - want).abs().max_element() <= 0.03 * scale,
                "{surface:?} pixel {k}: hpp {:?} vs curvature {want:?}",
                quad.hpp[k]
            );
            // rect: half the summed |fine differences|. This pixel's x
            // difference is along its row, centred at (x_c, y_j), and its y
            // difference along its column, centred at (x_i, y_c), where the
            // normal's turn is predicted to second order. What remains is first
            // order: the fragment frame also twists in its plane from pixel to
            // pixel (the projected tangent field turns by ~κh·tanθ at view angle
            // θ), seen through the quad normal's O(κh) slope.
            let (sx, bx, dxr, _) = predict(surface, h, (centre.0, centre.1 + oj * h), along_y);
            let (sy, by, _, dyc) = predict(surface, h, (centre.0 + oi * h, centre.1), along_y);
            let rect = Vec2::new(
                0.5 * (dxr.dot(sx).abs() + dyc.dot(sy).abs()) as f32,
                0.5 * (dxr.dot(bx).abs() + dyc.dot(by).abs()) as f32,
            );
            // f32: hpp ~κh carries ~4ε absolute, each difference ~8ε.
            let tan_view = (1.0 / surface.normal(centre.0, centre.1).z.powi(2) - 1.0).sqrt();
            let tol = (h / r) * (0.5 + tan_view) * rect.max_element() as f64 + 8.0 * f32::EPSILON as f64;
            assert!(
                (quad.rect[k] - rect).abs().max_element() as f64 <= tol,
                "{surface:?} h {h} centre {centre:?} along_y {along_y} pixel {k}: rect {:?} vs curvature {rect:?}",
                quad.rect[k]
            );
            let widened = a2 as f64 + 2.0 * KAPLANYAN_BOOST as f64 * (rect.max_element() as f64).powi(2);
            // 2b r² doubles rect's relative error; then f32 rounding of the sum.
            let tol = 2.0 * (h / r) * (0.5 + tan_view) * (widened - a2 as f64) + 4.0 * f32::EPSILON as f64 * widened;
            assert!((quad.a2[k] as f64 - widened).abs() <= tol, "pixel {k}: α² {} vs {widened}", quad.a2[k]);
        }
    }
}

#[test]
fn a_cylinder_widens_across_its_axis_only() {
    // Tangent across the axis: all the curvature is in rect.x; along it, in rect.y.
    let (r, h) = (10.0, 0.1);
    let across = run_quad(Surface::Cylinder(r), h, 0, 0, (1.0, 0.0), false, 1.0e-4);
    let along = run_quad(Surface::Cylinder(r), h, 0, 0, (1.0, 0.0), true, 1.0e-4);
    // |∂P/∂x| = 1/cos θ at x = R sin θ: the pixel covers more arc, κh/(2 cos θ).
    let want = 0.5 * h / r / (1.0 - 0.01f64).sqrt();
    for k in 0..4 {
        assert!(
            (across.rect[k].x as f64 / want - 1.0).abs() < 1.0e-3 && across.rect[k].y.abs() < 1.0e-6,
            "{:?}",
            across.rect[k]
        );
        assert!(
            (along.rect[k].y as f64 / want - 1.0).abs() < 1.0e-3 && along.rect[k].x.abs() < 1.0e-6,
            "{:?}",
            along.rect[k]
        );
    }
    // The bitangent is N × S: with S along +Y on the cylinder's top, T = Z × Y = −X,
    // so pixel (0, 0), left of the quad centre, sees the quad normal at negative T-slope.
    let top = run_quad(Surface::Cylinder(r), h, 0, 0, (0.0, 0.0), true, 1.0e-4);
    assert!(top.hpp[0].y < 0.0 && top.hpp[1].y > 0.0, "{:?}", top.hpp);
    let top = run_quad(Surface::Cylinder(r), h, 0, 0, (0.0, 0.0), false, 1.0e-4);
    assert!(top.hpp[0].x > 0.0 && top.hpp[1].x < 0.0, "{:?}", top.hpp);
}

#[test]
fn a_tight_curve_is_capped_at_the_seeds_footprint() {
    // κh = 1: the first-order footprint (≈ 0.5) passes the 0.3 cap.
    let quad = run_quad(Surface::Sphere(1.0), 1.0, 0, 0, (0.0, 0.0), false, 0.01);
    for k in 0..4 {
        assert_eq!(quad.rect[k], Vec2::splat(KAPLANYAN_MAX_FOOTPRINT), "{:?}", quad.rect[k]);
        let want = 0.01 + 2.0 * KAPLANYAN_BOOST * KAPLANYAN_MAX_FOOTPRINT * KAPLANYAN_MAX_FOOTPRINT;
        assert!((quad.a2[k] - want).abs() < 1.0e-6, "{}", quad.a2[k]);
    }
}

#[test]
fn hpp_is_the_tangent_of_the_quad_normals_angle_in_the_fragments_frame() {
    // n = +Z, tangent +X: S = X, T = N × S = +Y. A quad normal at polar
    // angle θ, azimuth φ has slope tan θ (cos φ, sin φ), whatever the lengths
    // of n and q and the normal component of the tangent; and a rotation of
    // all three changes nothing.
    let mut rng = SplitMix(0x4BB);
    for _ in 0..10_000 {
        let theta = rng.range(0.0, 1.2);
        let phi = rng.range(0.0, core::f64::consts::TAU);
        let q = DVec3::new(theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()) * rng.range(0.3, 2.0);
        let (n, t) = (DVec3::Z * rng.range(0.3, 2.0), DVec3::X + DVec3::Z * rng.range(-2.0, 2.0));
        let rot: DMat3 = rng.rotation();
        let got = kaplanyan_hpp((rot * n).as_vec3(), (rot * t).as_vec3(), (rot * q).as_vec3()).as_dvec2();
        let want = glam::DVec2::new(phi.cos(), phi.sin()) * theta.tan();
        // f32 rotations: a few ε per vector, amplified by 1/cos²θ through the slope.
        let tol = 32.0 * f32::EPSILON as f64 / theta.cos().powi(2);
        assert!((got - want).abs().max_element() <= tol, "θ {theta} φ {phi}: {got:?} vs {want:?}");
    }
}
