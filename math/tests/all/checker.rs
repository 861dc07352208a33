//! Tests of the checker itself (`agaa_math::registry`'s acceptance
//! intervals): for every registry function, values it must reject are
//! rejected and the values it must take are taken; the classification into
//! well- and ill-conditioned cases; the hull against a brute-force search of
//! the whole neighbourhood; the interval's arithmetic on hand-made hulls.

use agaa_math::registry::{
    Acceptance, Entry, GGX_ANISO, GSAMPLE, Hull, ILL_CONDITIONED, SGGX, Ty, find, registry, ulp_of,
};
use glam::DVec3;

/// SplitMix64, for rows of the declared domains.
struct SplitMix(u64);

impl SplitMix {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The hard rows, then random rows of the domains.
fn rows(e: &Entry, random: usize) -> Vec<Vec<f64>> {
    let mut rng = SplitMix(0xC4EC_4E12);
    let mut out: Vec<Vec<f64>> = e.hard_cases.iter().map(|r| r.to_vec()).collect();
    for _ in 0..random {
        let mut row = Vec::new();
        e.sample(&mut || rng.uniform(), &mut row);
        out.push(row);
    }
    out
}

/// A case where every slot is well-conditioned, with a slot whose
/// interval holds neither 0 nor the negated reference (so those two must
/// be rejected), on the CPU and the GPU alike.
fn well_conditioned_case(e: &Entry) -> Option<(Vec<f64>, usize)> {
    rows(e, 2000).into_iter().find_map(|row| {
        let hulls = e.hulls(&row);
        if hulls.iter().any(|h| h.ill_conditioned() || !h.reference.is_finite()) {
            return None;
        }
        let outside = |a: &Acceptance| !a.accepts(0.0) && !a.accepts(-a.reference);
        let slot = (0..hulls.len())
            .find(|&k| outside(&e.bound.accept(&hulls[k], false)) && outside(&e.bound.accept(&hulls[k], true)))?;
        Some((row, slot))
    })
}

/// The unit the interval's k ULP are counted in at an end of `h`.
fn unit(h: &Hull, end: f64) -> f64 {
    ulp_of(end.abs().max(h.scale))
}

/// For every registry function, on a well-conditioned case, in every slot
/// and on both kinds of target: the reference and the f32 result are
/// taken; the hull's ends moved out by k ULP (and on GPU targets the error
/// on directions) are taken and by k + 1 ULP are not (for a function with no neighbourhood that is the
/// reference moved by k + 1 ULP); NaN and ±∞ are not; and in the slot whose
/// interval is away from 0, neither 0 nor the negated reference is.
#[test]
fn every_function_rejects_what_it_must_and_takes_what_it_must() {
    let mut problems = Vec::new();
    for e in registry() {
        let Some((row, away)) = well_conditioned_case(e) else {
            problems.push(format!("{}: no well-conditioned case with a slot away from 0", e.name));
            continue;
        };
        let cpu = (e.cpu)(&row);
        for gpu in [false, true] {
            let b = &e.bound;
            let k = if gpu { b.gpu_ulp } else { b.cpu_ulp };
            for (slot, h) in e.hulls(&row).iter().enumerate() {
                let a = b.accept(h, gpu);
                let floor = if gpu && h.vector { b.gpu_abs * h.scale } else { 0.0 };
                let mut check = |what: &str, value: f64, want: bool| {
                    if a.accepts(value) != want {
                        problems.push(format!(
                            "{} ({}) slot {slot} at {row:?}: {what} {value:e} {} by [{:e}, {:e}]",
                            e.name,
                            if gpu { "gpu" } else { "cpu" },
                            if want { "rejected" } else { "accepted" },
                            a.lo,
                            a.hi
                        ));
                    }
                };
                check("the reference", h.reference, true);
                if !gpu {
                    check("the f32 result", cpu[slot], true);
                }
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    check("a non-finite value", bad, false);
                }
                if h.exact {
                    // u32 slots and exact bounds: the next value either way.
                    let step = if e.output.slot_is_u32()[slot] { 1.0 } else { ulp_of(h.reference) };
                    check("the reference + 1", h.reference + step, false);
                    check("the reference − 1", h.reference - step, false);
                } else {
                    check("hi + k ULP", h.hi + k * unit(h, h.hi) + floor, true);
                    check("lo − k ULP", h.lo - k * unit(h, h.lo) - floor, true);
                    check("hi + (k + 1) ULP", h.hi + (k + 1.0) * unit(h, h.hi) + floor, false);
                    check("lo − (k + 1) ULP", h.lo - (k + 1.0) * unit(h, h.lo) - floor, false);
                    if b.backward == 0.0 {
                        assert!(h.lo == h.reference && h.hi == h.reference, "{}: no neighbourhood, {h:?}", e.name);
                    }
                }
                if slot == away {
                    check("0", 0.0, false);
                    check("the negated reference", -h.reference, false);
                }
            }
        }
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
}

/// The share of the interval: 0 at the reference, 1 at either end, more
/// outside, +∞ for NaN and ±∞.
#[test]
fn the_share_of_the_interval_is_one_at_its_ends() {
    for e in registry() {
        let Some((row, slot)) = well_conditioned_case(e) else { continue };
        let h = e.hulls(&row)[slot];
        let a = e.bound.accept(&h, false);
        assert_eq!(a.share(a.reference), 0.0, "{}", e.name);
        if h.exact || e.bound.cpu_ulp == 0.0 && e.bound.backward == 0.0 {
            // An exact slot: anything else uses infinitely much.
            assert_eq!(a.share(a.reference + ulp_of(a.reference)), f64::INFINITY, "{}", e.name);
            continue;
        }
        for end in [a.lo, a.hi] {
            assert!((a.share(end) - 1.0).abs() < 1e-9, "{}: share {} at {end:e}", e.name, a.share(end));
        }
        let beyond = a.hi + (a.hi - a.reference);
        assert!((a.share(beyond) - 2.0).abs() < 1e-6, "{}: {}", e.name, a.share(beyond));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(a.share(bad), f64::INFINITY, "{}", e.name);
        }
        assert_eq!(a.radius(), (a.hi - a.reference).max(a.reference - a.lo));
    }
}

/// Known ill-conditioned cases are classified so (the sharpest lobes'
/// peaks, opposite directions, the Toksvig snap, an isotropic lobe's
/// tangent), a function with no neighbourhood never has one, and known
/// well-conditioned cases are not.
#[test]
fn the_classification_finds_what_rounding_makes_meaningless() {
    let ill = |name: &str, row: &[f64], slot: usize| find(name).unwrap().hulls(row)[slot].ill_conditioned();
    // GGX at α² = 10⁻¹², h 10⁻⁷ rad off the normal: the cosine's rounding moves D by its whole peak.
    assert!(ill("d_ggx_vec", &[1.0e-12, 0.0, 0.0, 1.0, 1.0e-7, 0.0, 1.0], 0));
    assert!(!ill("d_ggx_vec", &[0.25, 0.0, 0.0, 1.0, 0.6, 0.0, 0.8], 0));
    // v and l nearly opposite: their sum is all rounding.
    assert!(ill("half_vector", &[0.6, 0.0, 0.8, -0.6, 0.0, -0.79999995], 0));
    assert!(!ill("half_vector", &[0.6, 0.0, 0.8, 0.0, 0.0, 1.0], 0));
    // The mean normal's length rounds onto the snap at 1 − 2⁻²⁰.
    assert!(ill("aggregate_lobe_toksvig", &[0.0021837219, 0.019981852, 0.999797, 1.0e-6], 3));
    assert!(!ill("aggregate_lobe_toksvig", &[0.0, 0.6, 0.7, 0.01], 3));
    // An isotropic tangent block (α_t² = α_b²): the tangent is any direction.
    // Tangent variances 10⁻⁸ and 4·10⁻⁸ under a normal of variance 1: the
    // inputs' rounding (4 ULP of 1 = 2.4e-7) is larger than their gap, so
    // the tangent is any direction. (Exactly equal ones are not: the
    // degenerate guard then fixes the angle at 0, EIGEN_DEGENERATE, and
    // the tangent is well-conditioned, while α² = 10⁻⁵ of a matrix of size 1
    // moves by 2.4e-7 per entry: ill-conditioned.)
    let close = [1.0e-8, 4.0e-8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!((3..6).any(|k| ill("sggx_to_ggx_aniso", &close, k)));
    let iso = |a: f64| [a, a, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!((0..6).all(|k| !ill("sggx_to_ggx_aniso", &iso(1.0e-3), k)));
    assert!(ill("sggx_to_ggx_aniso", &iso(1.0e-5), 6) && ill("sggx_to_ggx_aniso", &iso(1.0e-5), 7));
    assert!((3..6).all(|k| !ill("sggx_to_ggx_aniso", &[0.1, 0.4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], k)));
    // A u32 input never moves (quad_mean_step's pixel parity picks the
    // sign of its step), and a group of size 0 has itself as its
    // neighbourhood (a zero matrix stays zero), so neither is ill-conditioned.
    assert!(!ill("quad_mean_step", &[0.5, 0.5, 0.5, 0.25, 0.25, 0.25, 4096.0], 0));
    assert!(!ill("quad_mean_step", &[0.5, 0.5, 0.5, 0.25, 0.25, 0.25, 4095.0], 0));
    assert!(!ill("sggx_quad", &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], 0));
    // No neighbourhood, no ill-conditioned case.
    for e in registry().iter().filter(|e| e.bound.backward == 0.0) {
        for row in rows(e, 200) {
            assert!(e.hulls(&row).iter().all(|h| !h.ill_conditioned()), "{} at {row:?}", e.name);
        }
    }
}

/// The limit itself, on hand-made hulls: a width of exactly 2⁻¹⁰ of the
/// scale is well-conditioned, the next f64 above is not; a hull that is
/// not finite is ill-conditioned; an exact slot never is; a zero scale
/// takes only a zero width.
#[test]
fn the_limit_is_two_to_the_minus_ten_of_the_scale() {
    let hull = |lo: f64, hi: f64, scale: f64| Hull { reference: lo, lo, hi, scale, exact: false, vector: false };
    assert_eq!(ILL_CONDITIONED, 2f64.powi(-10));
    assert!(!hull(1.0, 1.0 + ILL_CONDITIONED, 1.0).ill_conditioned());
    assert!(hull(1.0, f64::from_bits((1.0 + ILL_CONDITIONED).to_bits() + 1), 1.0).ill_conditioned());
    assert!(!hull(-3.0, -3.0 + 3.0 * ILL_CONDITIONED, 3.0).ill_conditioned());
    assert!(hull(-3.0, -3.0 + 3.5 * ILL_CONDITIONED, 3.0).ill_conditioned());
    assert!(hull(1.0, f64::INFINITY, 1.0).ill_conditioned());
    assert!(hull(f64::NEG_INFINITY, 1.0, 1.0).ill_conditioned());
    assert!(hull(f64::INFINITY, f64::INFINITY, 1.0).ill_conditioned(), "∞ − ∞ is NaN");
    assert!(!hull(0.0, 0.0, 0.0).ill_conditioned());
    assert!(hull(0.0, 1.0e-300, 0.0).ill_conditioned());
    assert!(!Hull { reference: 1.0, lo: 0.0, hi: 2.0, scale: 1.0, exact: true, vector: false }.ill_conditioned());
}

/// The interval on hand-made hulls: k ULP at the larger of each end and
/// the scale; on GPU targets the error on directions, a share of the
/// scale, in vector slots only; an exact slot takes only its reference.
#[test]
fn the_interval_widens_the_hull_by_k_ulp_at_the_scale() {
    let b = find("sggx_to_ggx_aniso").unwrap().bound; // 4 ULP, GPU 4 + 4e-6 on directions
    assert_eq!((b.cpu_ulp, b.gpu_ulp, b.gpu_abs), (4.0, 4.0, 4.0e-6));
    let u = 2f64.powi(-24); // the ULP of [0.5, 1)
    let h = Hull { reference: 0.25, lo: 0.2, hi: 0.3, scale: 0.5, exact: false, vector: true };
    let a = b.accept(&h, false);
    assert_eq!((a.lo, a.hi, a.reference), (0.2 - 4.0 * u, 0.3 + 4.0 * u, 0.25));
    let g = b.accept(&h, true);
    assert_eq!((g.lo, g.hi), (0.2 - 4.0 * u - 2.0e-6, 0.3 + 4.0 * u + 2.0e-6));
    // A scalar slot: no error on directions; an end above the scale counts its own ULP.
    let scalar = Hull { reference: 1.0, lo: 0.75, hi: 3.0, scale: 1.0, exact: false, vector: false };
    let s = b.accept(&scalar, true);
    assert_eq!((s.lo, s.hi), (0.75 - 4.0 * 2.0 * u, 3.0 + 4.0 * 4.0 * u));
    let exact = Hull { reference: 7.0, lo: 6.0, hi: 8.0, scale: 7.0, exact: true, vector: false };
    let a = b.accept(&exact, true);
    assert!(a.accepts(7.0) && !a.accepts(6.0) && !a.accepts(7.000001) && !a.ill_conditioned);
    // An ill-conditioned hull's interval says so.
    let wide = Hull { reference: 1.0, lo: 0.5, hi: 1.0, scale: 1.0, exact: false, vector: false };
    assert!(b.accept(&wide, false).ill_conditioned);
}

/// The smallest and largest reference value per output slot over the 3ⁿ
/// grid `{xᵢ − δ, xᵢ, xᵢ + δ}` of `row` (rounded to f32, δ = backward ULP of
/// the largest magnitude of the slot's group), by brute force.
fn grid_range(e: &Entry, row: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = e.input_width();
    let is_u32 = e.input_is_u32();
    let mut delta = vec![0.0; n];
    let mut at = 0;
    for p in e.params {
        let groups = p.ty.slot_groups();
        for (i, g) in groups.iter().enumerate() {
            let size = (0..groups.len())
                .filter(|j| groups[*j] == *g)
                .map(|j| (row[at + j] as f32 as f64).abs())
                .fold(0.0, f64::max);
            if !is_u32[at + i] && size > 0.0 {
                delta[at + i] = e.bound.backward * ulp_of(size);
            }
        }
        at += p.ty.width();
    }
    let width = e.output_width();
    let (mut lo, mut hi) = (vec![f64::INFINITY; width], vec![f64::NEG_INFINITY; width]);
    let mut x = vec![0.0; n];
    for code in 0..3usize.pow(n as u32) {
        let mut c = code;
        for i in 0..n {
            let step = (c % 3) as f64 - 1.0;
            c /= 3;
            x[i] = if is_u32[i] { row[i] } else { (row[i] as f32 as f64 + step * delta[i]) as f32 as f64 };
        }
        for (k, v) in (e.reference)(&x).into_iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    (lo, hi)
}

/// The hull holds the grid's range to first order: its search reaches what
/// the grid's combined moves do up to the box's curvature, which the test
/// allows as 1% of the grid's width, and it is not wider than the grid by
/// more than half.
fn hull_holds_the_grid(e: &Entry, row: &[f64]) -> Result<(), String> {
    let (lo, hi) = grid_range(e, row);
    for (k, h) in e.hulls(row).iter().enumerate() {
        let width = hi[k] - lo[k];
        let slack = 0.01 * width + 4.0 * f64::EPSILON * h.scale.max(h.reference.abs());
        if h.lo > lo[k] + slack || hi[k] > h.hi + slack || h.hi - h.lo > 1.5 * width + slack {
            return Err(format!("{} slot {k} at {row:?}: grid [{:e}, {:e}] hull {h:?}", e.name, lo[k], hi[k]));
        }
    }
    Ok(())
}

/// The hull against a brute-force search of its neighbourhood on
/// well-conditioned random cases of functions whose inputs are few enough
/// to search (3ⁿ points).
#[test]
fn the_hull_holds_the_whole_neighbourhood() {
    for name in [
        "half_vector",
        "quad_mean_step",
        "oct_encode",
        "oct_decode",
        "light_falloff",
        "orthonormal_tangent",
        "d_ggx_vec",
        "sggx_sigma",
    ] {
        let e = find(name).unwrap();
        for row in rows(e, 40).into_iter().skip(e.hard_cases.len()) {
            if e.hulls(&row).iter().any(|h| h.ill_conditioned()) {
                continue;
            }
            hull_holds_the_grid(e, &row).unwrap_or_else(|m| panic!("{m}"));
        }
    }
}

/// The search at peaks (GGX at n = h, the normal's and the half vector's
/// secants level; and 4·10⁻⁷ rad off the peak of α² = 1.9·10⁻⁵, where the
/// drops of their components add up and only the first-order enclosure's
/// sum reaches the grid's combined drop), at a valley (σ(ω) along S's
/// smallest axis) and
/// on two slopes of the light's window.
#[test]
fn the_hull_reaches_peaks_valleys_and_curved_corners() {
    let cases: [(&str, &[f64]); 5] = [
        ("d_ggx_vec", &[0.25, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]),
        (
            "d_ggx_vec",
            &[
                1.876723581517581e-5,
                0.4111596643924713,
                -0.9090337753295898,
                0.06786217540502548,
                0.4111596345901489,
                -0.9090338349342346,
                0.06786179542541504,
            ],
        ),
        ("sggx_sigma", &[0.25, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]),
        ("light_falloff", &[40.0, 0.1]),
        ("light_falloff", &[0.3, 1.5]),
    ];
    for (name, row) in cases {
        let e = find(name).unwrap();
        assert!(e.hulls(row).iter().all(|h| !h.ill_conditioned()), "{name} at {row:?}");
        hull_holds_the_grid(e, row).unwrap_or_else(|m| panic!("{m}"));
    }
}

/// Where the steepest corners earn theirs: a mean normal of three equal
/// components whose length lies 1.2e-7 below Toksvig's snap (1 − 2⁻²⁰). One
/// component moved by its 2 ULP moves the length by 2 ULP/√3, short of the
/// snap; all three together move it by √3 · 2 ULP, across it. Only the corner
/// reaches the snapped α², so only the corner makes the case ill-conditioned.
#[test]
fn the_steepest_corner_reaches_a_snap_no_single_input_does() {
    let e = find("aggregate_lobe_toksvig").unwrap();
    let snap = 1.0 - agaa_math::toksvig::TOKSVIG_LENGTH_SLACK as f64;
    let c = ((snap - 1.2e-7) / 3f64.sqrt()) as f32 as f64;
    let delta = e.bound.backward * ulp_of(c);
    let length = |x: [f64; 3]| DVec3::from(x.map(|v| v as f32 as f64)).length();
    assert!(length([c; 3]) < snap && length([c + delta, c, c]) < snap, "one input does not reach it");
    assert!(length([c + delta; 3]) >= snap, "all three do");
    let a2 = 1.0e-6;
    let hull = e.hulls(&[c, c, c, a2])[3];
    assert!(hull.lo <= a2 * (1.0 + 1.0e-6), "the hull holds the snapped α²: {hull:?}");
    assert!(hull.ill_conditioned(), "{hull:?}");
}

/// What the hull says of its slot: exact for a u32 slot or a reference that
/// is not finite, a vector slot for a vector's or a matrix's components.
#[test]
fn the_hull_marks_exact_and_vector_slots() {
    let exact = |name: &str, row: &[f64]| find(name).unwrap().hulls(row).iter().map(|h| h.exact).collect::<Vec<_>>();
    let vector = |name: &str, row: &[f64]| find(name).unwrap().hulls(row).iter().map(|h| h.vector).collect::<Vec<_>>();
    assert_eq!(exact("meta_pack", &[8.0, 255.0, 1.0, 2.0]), [true]);
    assert_eq!(exact("pow5", &[0.5]), [false]);
    assert_eq!(exact("pow5", &[f64::INFINITY]), [true], "a reference that is not finite");
    assert_eq!(vector("d_ggx", &[0.25, 0.9]), [false]);
    assert_eq!(vector("half_vector", &[0.6, 0.0, 0.8, 0.0, 0.0, 1.0]), [true; 3]);
    let iso = [0.1, 0.4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert_eq!(vector("sggx_to_ggx_aniso", &iso), [true, true, true, true, true, true, false, false]);
    assert_eq!(vector("sggx_add", &[0.5; 13]), [true; 6], "a matrix is one group");
}

/// The groups that share a scale: a vector is one, an SGGX matrix one, a
/// struct one per field.
#[test]
fn slots_group_by_vector_matrix_and_field() {
    assert_eq!(Ty::F32.slot_groups(), vec![0]);
    assert_eq!(Ty::Vec3.slot_groups(), vec![0, 0, 0]);
    assert_eq!(SGGX.slot_groups(), vec![0; 6]);
    assert_eq!(GGX_ANISO.slot_groups(), vec![0, 0, 0, 1, 1, 1, 2, 3]);
    assert_eq!(GSAMPLE.slot_groups(), vec![0, 0, 0, 1, 2, 2, 2, 3, 4, 4, 4, 5, 6, 7, 8, 9]);
    // A vector slot's scale is its vector's largest component.
    let e = find("half_vector").unwrap();
    let hulls = e.hulls(&[0.6, 0.0, 0.8, 0.0, 0.0, 1.0]);
    let scale = hulls.iter().map(|h| h.reference.abs()).fold(0.0, f64::max);
    assert!(hulls.iter().all(|h| h.scale == scale), "{hulls:?}");
}

/// Hand-made functions of two scalars x, y near 1 (each moved by δ = 1 ULP
/// of 1 = 2⁻²³ in the neighbourhood, backward 1), where the hull's parts
/// can be told apart: a valley and a peak whose secants are level (only
/// the first-order enclosure adds the two moves up), and steps that a
/// joint move crosses and no single one does (only the steepest corner of
/// each slot, with that slot's own signs, reaches them).
#[test]
fn the_hull_s_search_and_enclosure_on_hand_made_functions() {
    use agaa_math::registry::{Bound, Domain, Param};
    const D: f64 = 1.0 / 8_388_608.0;
    const XY: &[Param] = &[
        Param { name: "x", ty: Ty::F32, domain: Domain::Uniform(0.5, 1.5) },
        Param { name: "y", ty: Ty::F32, domain: Domain::Uniform(0.5, 1.5) },
    ];
    fn bowls(x: &[f64]) -> Vec<f64> {
        let (dx, dy) = (x[0] - 1.0, x[1] - 1.0);
        let bowl = 1.0e14 * (dx * dx + dy * dy);
        vec![bowl, -bowl]
    }
    fn steps(x: &[f64]) -> Vec<f64> {
        let (dx, dy) = (x[0] - 1.0, x[1] - 1.0);
        // The steps are tilted toward their jump, so their secants point there.
        let sum = (dx + dy > 1.5 * D) as u8 as f64 + (dx + dy);
        let difference = (dx - dy > 1.5 * D) as u8 as f64 + (dx - dy);
        vec![sum, difference, 1.0e7 * (dx - dy)]
    }
    let entry = |name, output, f: fn(&[f64]) -> Vec<f64>| Entry {
        name,
        module: "test",
        params: XY,
        output,
        cpu: f,
        reference: f,
        bound: Bound::ulp(1.0, 1.0, "test").backward(1.0),
        hard_cases: &[],
    };
    // Separate entries: a slot's corners are evaluated for every slot.
    let b = entry("bowls", Ty::Vec2, bowls).hulls(&[1.0, 1.0]);
    let two = 2.0e14 * D * D;
    assert!((b[0].lo, b[0].reference) == (0.0, 0.0) && (b[0].hi - two).abs() < 1e-9 * two, "valley: {:?}", b[0]);
    assert!((b[1].hi, b[1].reference) == (0.0, 0.0) && (b[1].lo + two).abs() < 1e-9 * two, "peak: {:?}", b[1]);
    let e = entry("steps", Ty::Vec3, steps);
    let h = e.hulls(&[1.0, 1.0]);
    assert!(h[0].hi > 1.0 && h[0].lo < 0.0, "x + y crosses only on the (+, +) corner: {:?}", h[0]);
    assert!(h[1].hi > 1.0 && h[1].lo < 0.0, "x − y crosses only on the (+, −) corner: {:?}", h[1]);
    assert!((h[2].hi - 2.0e7 * D).abs() < 1e-9 && (h[2].lo + 2.0e7 * D).abs() < 1e-9, "slope: {:?}", h[2]);
    // The grid agrees.
    let (_, hi) = grid_range(&e, &[1.0, 1.0]);
    assert!((hi[0] - h[0].hi).abs() < 1e-12 && (hi[1] - h[1].hi).abs() < 1e-12, "{hi:?} {h:?}");
}
