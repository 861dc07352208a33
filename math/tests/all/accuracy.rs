//! Every registry function in f32 against its f64 reference, in ULPs, over
//! its declared domain and its hard cases, checked against the registry bound.

use agaa_math::registry::{Entry, registry, ulp_distance, within};

/// SplitMix64: a tiny fixed-seed generator so the test needs no RNG crate.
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

const CASES: usize = 20_000;

/// Largest ULP distance over the rows (counting only slots outside `abs`),
/// and the first row that breaks the bound.
fn measure(e: &Entry, rows: &[Vec<f64>]) -> (f64, Option<String>) {
    let mut worst = 0.0f64;
    for row in rows {
        let got = (e.cpu)(row);
        let want = (e.reference)(row);
        assert_eq!(got.len(), e.output_width(), "{}: output width", e.name);
        for (k, (&g, &r)) in got.iter().zip(&want).enumerate() {
            if (g - r).abs() > e.bound.abs {
                worst = worst.max(ulp_distance(g, r));
            }
            if !within(&e.bound, false, g, r) {
                return (
                    worst,
                    Some(format!(
                        "{}: input {row:?} slot {k}: cpu {g:e} ref {r:e} ({} ULP, bound {})",
                        e.name,
                        ulp_distance(g, r),
                        e.bound.cpu_ulp
                    )),
                );
            }
        }
    }
    (worst, None)
}

#[test]
fn every_function_is_within_its_cpu_bound_over_its_domain() {
    let mut rng = SplitMix(0x5EED_A6AA);
    let mut failures = Vec::new();
    for e in registry() {
        let rows: Vec<Vec<f64>> = (0..CASES)
            .map(|_| {
                let mut row = Vec::new();
                e.sample(&mut || rng.uniform(), &mut row);
                row
            })
            .collect();
        let (worst, fail) = measure(e, &rows);
        println!("{:28} max {:10.2} ULP  (bound {})", e.name, worst, e.bound.cpu_ulp);
        failures.extend(fail);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_function_is_within_its_cpu_bound_on_its_hard_cases() {
    let mut failures = Vec::new();
    for e in registry() {
        let rows: Vec<Vec<f64>> = e.hard_cases.iter().map(|r| r.to_vec()).collect();
        assert!(!rows.is_empty(), "{} has no hard cases", e.name);
        for r in &rows {
            assert_eq!(r.len(), e.input_width(), "{}: hard case {r:?} has the wrong width", e.name);
        }
        failures.extend(measure(e, &rows).1);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
