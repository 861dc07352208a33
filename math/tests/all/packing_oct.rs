//! Oracles for `agaa_math::packing::{oct_encode, oct_decode}` (the
//! G-buffer's normal): the octahedral map written a second way, as the
//! piecewise-linear map between the octahedron's eight faces and the eight
//! triangles of the square, interpolated by barycentric coordinates from a
//! table of vertices (Cigolle et al. 2014, §3.1, Fig. 2), in f64. The crate
//! folds and unfolds by the listing's formulas; a mistake in them would be
//! copied into its f64 twin (`math/src/twin.rs`) but not into this table.
//! Plus points known by hand, the L1 geometry of the map, and round trips.

use super::support::SplitMix;
use agaa_math::packing::{oct_decode, oct_encode};
use glam::{DVec2, DVec3, Vec2, Vec3};

/// Unit roundoff of f32.
const U: f64 = f32::EPSILON as f64 / 2.0;

/// The eight triangles of `[−1, 1]²` and the octahedron face each maps to:
/// `[(corner in the square, vertex of |x| + |y| + |z| = 1); 3]`. Upper
/// hemisphere: the inner diamond's four quadrants; lower: the four corner
/// triangles, whose outer corner is −Z.
fn triangles() -> Vec<[(DVec2, DVec3); 3]> {
    let mut t = Vec::new();
    for sx in [1.0, -1.0] {
        for sy in [1.0, -1.0] {
            let x = (DVec2::new(sx, 0.0), DVec3::new(sx, 0.0, 0.0));
            let y = (DVec2::new(0.0, sy), DVec3::new(0.0, sy, 0.0));
            t.push([(DVec2::ZERO, DVec3::Z), x, y]);
            t.push([(DVec2::new(sx, sy), -DVec3::Z), x, y]);
        }
    }
    t
}

fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The point of the octahedron that the map sends `e` ∈ [−1, 1]² to,
/// normalized: barycentric coordinates of `e` in the triangle holding it,
/// applied to that face's vertices.
fn oracle_decode(e: DVec2) -> DVec3 {
    for [(a, va), (b, vb), (c, vc)] in triangles() {
        let den = cross2(b - a, c - a);
        let lb = cross2(e - a, c - a) / den;
        let lc = cross2(b - a, e - a) / den;
        let la = 1.0 - lb - lc;
        if la >= -1e-12 && lb >= -1e-12 && lc >= -1e-12 {
            return (va * la + vb * lb + vc * lc).normalize();
        }
    }
    panic!("{e} is outside the square");
}

/// The code of `n` (no zero component): its point on the octahedron
/// q = n/‖n‖₁ has barycentric coordinates (|q.x|, |q.y|, |q.z|) on the face
/// of its octant; the same weights on that face's corners in the square.
fn oracle_encode(n: DVec3) -> DVec2 {
    let q = n / (n.x.abs() + n.y.abs() + n.z.abs());
    let (sx, sy) = (n.x.signum(), n.y.signum());
    let z_corner = if n.z > 0.0 { DVec2::ZERO } else { DVec2::new(sx, sy) };
    DVec2::new(sx, 0.0) * q.x.abs() + DVec2::new(0.0, sy) * q.y.abs() + z_corner * q.z.abs()
}

fn d2(v: Vec2) -> DVec2 {
    v.as_dvec2()
}

#[test]
fn the_oracles_map_the_vertices_and_invert_each_other() {
    // The table itself, before it judges the crate.
    for (e, n) in [
        (DVec2::ZERO, DVec3::Z),
        (DVec2::X, DVec3::X),
        (-DVec2::X, -DVec3::X),
        (DVec2::Y, DVec3::Y),
        (-DVec2::Y, -DVec3::Y),
        (DVec2::ONE, -DVec3::Z),
        (-DVec2::ONE, -DVec3::Z),
    ] {
        assert!((oracle_decode(e) - n).length() < 1e-15, "oracle_decode({e})");
    }
    let mut rng = SplitMix(0x0C7A);
    for _ in 0..1000 {
        let n = rng.unit();
        assert!((oracle_decode(oracle_encode(n)) - n).length() < 1e-14, "{n}");
    }
}

/// Points by hand. +Z is the centre, ±X and ±Y the diamond's corners, −Z
/// every corner of the square ((1, 1) for ±0 components: the documented
/// sign of zero is +). The diagonal (1, 1, ±1)/√3 has q = (⅓, ⅓, ±⅓):
/// (⅓, ⅓) above, folded to (1 − ⅓, 1 − ⅓) below. Tolerance: ‖n‖₁ is two
/// rounded sums (2u), n.x/‖n‖₁ one more (3u relative), the fold's 1 − |p|
/// one more (≤ 4u absolute).
#[test]
fn oct_encode_of_points_known_by_hand() {
    for (n, e) in [
        (Vec3::Z, Vec2::ZERO),
        (Vec3::X, Vec2::X),
        (-Vec3::X, -Vec2::X),
        (Vec3::Y, Vec2::Y),
        (-Vec3::Y, -Vec2::Y),
        (-Vec3::Z, Vec2::ONE),
        (Vec3::new(-0.0, -0.0, -1.0), Vec2::ONE),
        (Vec3::ZERO, Vec2::ZERO), // documented: the L1 norm's floor
        // Equator points with an exact ‖n‖₁ (scale does not matter): on the
        // diamond, from both sides of z = 0.
        (Vec3::new(0.75, -0.25, 0.0), Vec2::new(0.75, -0.25)),
        (Vec3::new(0.75, -0.25, -1.0e-30), Vec2::new(0.75, -0.25)),
        (Vec3::new(-0.5, 0.5, -0.0), Vec2::new(-0.5, 0.5)),
    ] {
        assert_eq!(oct_encode(n), e, "oct_encode({n})");
    }
    let c = 1.0 / 3f32.sqrt();
    let third = 1.0 / 3.0;
    for (n, e, tol) in [
        (Vec3::new(c, c, c), DVec2::splat(third), 3.0 * U * third),
        (Vec3::new(-c, c, c), DVec2::new(-third, third), 3.0 * U * third),
        (Vec3::new(c, c, -c), DVec2::splat(2.0 * third), 4.0 * U),
        (Vec3::new(-c, c, -c), DVec2::new(-2.0 * third, 2.0 * third), 4.0 * U),
        (Vec3::new(c, -c, -c), DVec2::new(2.0 * third, -2.0 * third), 4.0 * U),
        (Vec3::new(-c, -c, -c), DVec2::splat(-2.0 * third), 4.0 * U),
    ] {
        let got = d2(oct_encode(n));
        assert!((got - e).abs().max_element() <= tol * (1.0 + 1e-6), "oct_encode({n}) = {got}, want {e}");
    }
    // Scaling by a power of two changes no rounding: the same code.
    let mut rng = SplitMix(0x5CA1E);
    for _ in 0..1000 {
        let n = rng.unit32();
        for k in [-40, -3, 7, 60] {
            assert_eq!(oct_encode(n * 2f32.powi(k)), oct_encode(n), "oct_encode(2^{k} · {n})");
        }
    }
}

/// The crate's code against the face map's, for random unit n (no zero
/// component): ≤ 4u per component (the hand-point derivation above; f32
/// n is taken as exact, the map is scale-invariant). And the L1 geometry,
/// in both hemispheres at once: |e.x| + |e.y| = 1 − n.z/‖n‖₁, so the code
/// is inside the diamond exactly when n.z ≥ 0 (to 8u, the two components'
/// errors).
#[test]
fn oct_encode_is_the_face_map_and_its_l1_geometry() {
    let mut rng = SplitMix(0x0C7E);
    let mut lower = 0;
    for i in 0..100_000 {
        let mut n = rng.unit32();
        if i % 10 == 0 {
            n.z *= 1.0e-6; // near the equator, where the fold meets the diamond
        }
        let nd = n.as_dvec3();
        let got = d2(oct_encode(n));
        let want = oracle_encode(nd);
        let tol = 4.0 * U * (1.0 + 1e-6);
        assert!((got - want).abs().max_element() <= tol, "oct_encode({n}) = {got}, face map {want}");
        let l1 = nd.x.abs() + nd.y.abs() + nd.z.abs();
        let side = 1.0 - nd.z / l1;
        let s = got.x.abs() + got.y.abs();
        assert!((s - side).abs() <= 2.0 * tol, "|e|₁ = {s}, 1 − n.z/‖n‖₁ = {side} at {n}");
        if (1.0 - side).abs() > 2.0 * tol {
            assert_eq!(s < 1.0, n.z > 0.0, "inside the diamond exactly in the upper hemisphere: {n} → {got}");
            lower += (n.z < 0.0) as u32;
        }
        assert!(got.abs().max_element() <= 1.0, "in the square: {got}");
    }
    assert!(lower > 40_000, "both hemispheres: {lower}");
}

/// The crate's decode against the face map's, for random and grid codes.
/// Tolerance per component: the unfolded v has |Δvᵢ| ≤ 2u (1 − |e.x| and
/// − |e.y|: two roundings of values ≤ 1), and ‖v‖₁ = 1 gives |v| ≥ 1/√3,
/// so the direction moves ≤ √3 · 2u · √3 = 6u; normalize_or adds
/// |v|² (3u), √ (½ of it + u), ÷ (u): 3.5u relative. Total 9.5u; the
/// result's length is within 3.5u of 1.
#[test]
fn oct_decode_is_the_face_map_and_unit() {
    let mut rng = SplitMix(0xDEC0);
    let check = |e: Vec2| {
        let got = oct_decode(e).as_dvec3();
        let want = oracle_decode(d2(e));
        assert!((got - want).abs().max_element() <= 9.5 * U * (1.0 + 1e-6), "oct_decode({e}) = {got}, face map {want}");
        assert!((got.length() - 1.0).abs() <= 3.5 * U * (1.0 + 1e-6), "|oct_decode({e})| = {}", got.length());
    };
    for _ in 0..100_000 {
        check(Vec2::new(rng.range(-1.0, 1.0) as f32, rng.range(-1.0, 1.0) as f32));
    }
    for i in 0..=64 {
        for j in 0..=64 {
            check(Vec2::new(i as f32 / 32.0 - 1.0, j as f32 / 32.0 - 1.0));
        }
    }
}

#[test]
fn oct_decode_of_points_known_by_hand_and_its_clamp() {
    let h = core::f64::consts::FRAC_1_SQRT_2;
    for (e, n) in [
        (Vec2::ZERO, Vec3::Z),
        (Vec2::X, Vec3::X),
        (-Vec2::X, -Vec3::X),
        (Vec2::Y, Vec3::Y),
        (-Vec2::Y, -Vec3::Y),
        (Vec2::ONE, -Vec3::Z),
        (-Vec2::ONE, -Vec3::Z),
        (Vec2::new(1.0, -1.0), -Vec3::Z),
        (Vec2::new(-1.0, 1.0), -Vec3::Z),
        (Vec2::new(0.75, -0.25), Vec3::new(0.75, -0.25, 0.0) / Vec3::new(0.75, -0.25, 0.0).length()),
    ] {
        assert_eq!(oct_decode(e), n, "oct_decode({e})");
    }
    // (½, ½) is on the equator half way between X and Y; (¼, ¼) lifts to
    // (¼, ¼, ½) = (1, 1, 2)/√6 and (¾, ¾) folds to (¼, ¼, −½).
    let s6 = 6f64.sqrt();
    for (e, n) in [
        (Vec2::splat(0.5), DVec3::new(h, h, 0.0)),
        (Vec2::splat(0.25), DVec3::new(1.0, 1.0, 2.0) / s6),
        (Vec2::splat(0.75), DVec3::new(1.0, 1.0, -2.0) / s6),
        (Vec2::new(-0.75, 0.75), DVec3::new(-1.0, 1.0, -2.0) / s6),
    ] {
        let got = oct_decode(e).as_dvec3();
        assert!((got - n).abs().max_element() <= 9.5 * U, "oct_decode({e}) = {got}, want {n}");
    }
    // Outside the square: clamped to it; NaN to −1 (documented).
    for (e, inside) in [
        (Vec2::new(2.0, -3.0), Vec2::new(1.0, -1.0)),
        (Vec2::new(1.5, 0.25), Vec2::new(1.0, 0.25)),
        (Vec2::new(-0.25, -7.0), Vec2::new(-0.25, -1.0)),
        (Vec2::new(f32::INFINITY, f32::NEG_INFINITY), Vec2::new(1.0, -1.0)),
        (Vec2::new(f32::NAN, 0.0), Vec2::new(-1.0, 0.0)),
        (Vec2::new(0.3, f32::NAN), Vec2::new(0.3, -1.0)),
    ] {
        assert_eq!(oct_decode(e), oct_decode(inside), "oct_decode({e})");
    }
    // The square's edges fold onto themselves: (1, y) and (1, −y) are one
    // point of the octahedron, as are (x, 1) and (−x, 1).
    let mut rng = SplitMix(0xED6E);
    for _ in 0..1000 {
        let t = rng.range(0.0, 1.0) as f32;
        assert_eq!(oct_decode(Vec2::new(1.0, t)), oct_decode(Vec2::new(1.0, -t)));
        assert_eq!(oct_decode(Vec2::new(-1.0, t)), oct_decode(Vec2::new(-1.0, -t)));
        assert_eq!(oct_decode(Vec2::new(t, 1.0)), oct_decode(Vec2::new(-t, 1.0)));
        assert_eq!(oct_decode(Vec2::new(t, -1.0)), oct_decode(Vec2::new(-t, -1.0)));
    }
}

/// decode(encode(n)) against n/|n|: encode moves each code component by
/// ≤ 4u, and the face map's q is linear in e with coefficients of
/// magnitude ≤ 1 (|Δq| ≤ √(4² + 4² + 8²) u ≈ 9.8u, direction ≤ √3 · 9.8u
/// ≈ 17u); decode adds its 9.5u per component (≤ 16.5u in length): a chord
/// of at most 34u ≈ 2.0e-6.
#[test]
fn oct_decode_of_oct_encode_is_the_direction() {
    let mut rng = SplitMix(0x0C70);
    for i in 0..100_000 {
        let mut n = rng.unit32();
        if i % 10 == 0 {
            n.z *= 1.0e-5;
        }
        let back = oct_decode(oct_encode(n)).as_dvec3();
        let dir = n.as_dvec3().normalize();
        assert!(
            (back - dir).length() <= 34.0 * U,
            "oct_decode(oct_encode({n})) = {back}, |Δ| = {:e}",
            (back - dir).length()
        );
    }
}
