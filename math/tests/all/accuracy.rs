//! Every registry function in f32 against its f64 reference over its
//! declared domain and its hard cases: each well-conditioned case inside its
//! acceptance interval (`agaa_math::registry::Entry::acceptance`), every
//! case within the robustness contract, and no bound stale. (The GPU
//! bounds' staleness is checked where GPU results exist, in
//! `tests/all/mirror.rs`, with the same [`STALE_SHARE`].)

use agaa_math::registry::{Entry, STALE_SHARE, contract_violation, registry, ulp_distance};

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

/// What one function's CPU results do against their acceptance intervals.
#[derive(Default)]
struct Measured {
    /// Largest share of its interval a well-conditioned slot uses.
    worst: f64,
    /// Cases with an ill-conditioned slot (checked against the contract only).
    ill: usize,
    /// The first row outside an interval or breaking the contract.
    failure: Option<String>,
}

fn measure(e: &Entry, rows: &[Vec<f64>]) -> Measured {
    let mut m = Measured::default();
    for row in rows {
        let got = (e.cpu)(row);
        assert_eq!(got.len(), e.output_width(), "{}: output width", e.name);
        if let Some(why) = contract_violation(e, row, &got) {
            m.failure = Some(format!("{}: input {row:?}: {why}", e.name));
            return m;
        }
        let accept = e.acceptance(row, false);
        m.ill += accept.iter().any(|a| a.ill_conditioned) as usize;
        for (k, (&g, a)) in got.iter().zip(&accept).enumerate() {
            if a.ill_conditioned {
                continue;
            }
            m.worst = m.worst.max(a.share(g));
            if !a.accepts(g) {
                m.failure = Some(format!(
                    "{}: input {row:?} slot {k}: cpu {g:e} ref {:e} ({} ULP) outside [{:e}, {:e}] ({})",
                    e.name,
                    a.reference,
                    ulp_distance(g, a.reference),
                    a.lo,
                    a.hi,
                    e.bound.describe(false)
                ));
                return m;
            }
        }
    }
    m
}

/// `CASES` random rows of each function's domain, from one fixed seed.
fn random_rows(e: &Entry, rng: &mut SplitMix) -> Vec<Vec<f64>> {
    (0..CASES)
        .map(|_| {
            let mut row = Vec::new();
            e.sample(&mut || rng.uniform(), &mut row);
            row
        })
        .collect()
}

#[test]
fn every_function_is_within_its_cpu_bound_over_its_domain() {
    let mut rng = SplitMix(0x5EED_A6AA);
    let mut failures = Vec::new();
    for e in registry() {
        let rows = random_rows(e, &mut rng);
        let m = measure(e, &rows);
        println!(
            "{:28} uses {:6.1}% of {}, {} of {CASES} cases ill-conditioned",
            e.name,
            100.0 * m.worst,
            e.bound.describe(false),
            m.ill
        );
        failures.extend(m.failure);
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
        failures.extend(measure(e, &rows).failure);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// libm's xfail idea: a bound the fixed-seed cases (random and hard,
/// well-conditioned ones) use less than [`STALE_SHARE`] of is stale unless
/// the entry says why in `slack`, and a `slack` whose bound is used more
/// than that is stale too. Exact bounds (0 ULP, no neighbourhood, no
/// floor) are not shares of anything and are skipped.
#[test]
fn no_bound_is_stale() {
    let mut rng = SplitMix(0x5EED_A6AA);
    let mut stale = Vec::new();
    for e in registry() {
        let b = &e.bound;
        let exact = b.cpu_ulp == 0.0 && b.backward == 0.0;
        let mut rows = random_rows(e, &mut rng);
        if exact {
            continue;
        }
        rows.extend(e.hard_cases.iter().map(|r| r.to_vec()));
        let worst = measure(e, &rows).worst;
        if worst < STALE_SHARE && b.slack.is_empty() {
            stale.push(format!(
                "{}: uses {:.1}% of {}: tighten it or say why in `slack`",
                e.name,
                100.0 * worst,
                b.describe(false)
            ));
        }
        if worst >= STALE_SHARE && !b.slack.is_empty() {
            stale.push(format!("{}: uses {:.1}% of its bound; its `slack` is no longer needed", e.name, 100.0 * worst));
        }
    }
    assert!(stale.is_empty(), "{}", stale.join("\n"));
}
