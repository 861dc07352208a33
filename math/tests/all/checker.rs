//! Tests of the checker itself (`agaa_math::registry`'s acceptance
//! intervals): for every registry function, values it must reject are
//! rejected and the values it must take are taken; the classification into
//! well- and ill-conditioned cases; the hull against a brute-force search of
//! the whole neighbourhood; the interval's arithmetic on hand-made hulls.

use agaa_math::registry::{
    Acceptance, Entry, GGX_ANISO, GSAMPLE, Hull, ILL_CONDITIONED, SGGX, Ty, find, registry, ulp_of,
};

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
    // the tangent is well-conditioned, while α² = 10⁻³ of a matrix of size 1
    // moves by 2.4e-7 per entry, 2⁻¹⁰ in all: ill-conditioned.)
    let close = [1.0e-8, 4.0e-8, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!((3..6).any(|k| ill("sggx_to_ggx_aniso", &close, k)));
    let iso = [1.0e-3, 1.0e-3, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!((0..6).all(|k| !ill("sggx_to_ggx_aniso", &iso, k)) && ill("sggx_to_ggx_aniso", &iso, 6));
    assert!((3..6).all(|k| !ill("sggx_to_ggx_aniso", &[0.1, 0.4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], k)));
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

/// The hull against a brute-force search of its neighbourhood: every point
/// of the 3ⁿ grid `{xᵢ − δ, xᵢ, xᵢ + δ}` (rounded to f32, δ = backward ULP
/// of each parameter's size), evaluated with the reference, lies in the
/// hull, and the hull is not wider than the grid's range by more than the
/// curvature its first-order enclosure adds (a half, here), on
/// well-conditioned random cases of functions whose inputs are few enough
/// to search.
#[test]
fn the_hull_holds_the_whole_neighbourhood() {
    for name in ["half_vector", "quad_mean_step", "oct_encode", "oct_decode", "light_falloff", "orthonormal_tangent"] {
        let e = find(name).unwrap();
        let n = e.input_width();
        let is_u32 = e.input_is_u32();
        for row in rows(e, 40).into_iter().skip(e.hard_cases.len()) {
            let hulls = e.hulls(&row);
            if hulls.iter().any(|h| h.ill_conditioned()) {
                continue;
            }
            // δ per slot: backward ULP of the largest magnitude of its group.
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
            let mut lo = vec![f64::INFINITY; hulls.len()];
            let mut hi = vec![f64::NEG_INFINITY; hulls.len()];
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
            for (k, h) in hulls.iter().enumerate() {
                let slack = 1.0e-9 * h.scale;
                assert!(
                    h.lo <= lo[k] + slack && hi[k] <= h.hi + slack,
                    "{name} slot {k} at {row:?}: grid [{:e}, {:e}] hull {h:?}",
                    lo[k],
                    hi[k]
                );
                let width = hi[k] - lo[k];
                assert!(
                    h.hi - h.lo <= 1.5 * width + slack,
                    "{name} slot {k} at {row:?}: grid [{:e}, {:e}] hull {h:?}",
                    lo[k],
                    hi[k]
                );
            }
        }
    }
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
