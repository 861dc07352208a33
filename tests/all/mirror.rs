//! Every mirrored function on every GPU target, against the f64 reference
//! and the Rust f32 function: each well-conditioned case inside its
//! acceptance interval, every case within the robustness contract and the
//! target's expectation, over 2¹⁶ seeded random cases plus the hard cases
//! per function; no GPU bound or expectation stale; then a proptest
//! property over batches so that a failure shrinks to a small input.

use agaa_bench::cases::{DEFAULT_CASES, DEFAULT_SEED, hard_rows, random_rows};
use agaa_bench::compare::compare;
use agaa_bench::expect::{Agreement, expected, is_mesa_cpu};
use agaa_math::registry::{Entry, STALE_SHARE, registry};
use agaa_math::strategies::registry_row;
use agaa_tests::gpu_harnesses;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

fn seed() -> u64 {
    agaa_bench::cases::seed_from_env().unwrap_or_else(|m| panic!("{m}"))
}

#[test]
fn every_function_is_within_its_bound_on_every_gpu_target() {
    let harnesses = gpu_harnesses();
    let library = agaa_wgsl::library();
    let seed = seed();
    eprintln!("seed {seed:#x} (set AGAA_SEED to change it)");
    let mut failures = Vec::new();
    for e in registry() {
        // The largest share of the GPU bound any target uses.
        let mut gpu_used = 0.0f64;
        let mut rows = random_rows(e, DEFAULT_CASES, seed);
        rows.extend(hard_rows(e, true));
        let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
        let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
        for h in &harnesses {
            let target = h.gpu().target;
            let expectation = expected(e.name, target, &h.gpu().info.name);
            if is_mesa_cpu(&h.gpu().info.name) && expectation.is_none() {
                failures.push(format!("{}: no row in agaa_bench::expect::MESA", e.name));
            }
            let got = h.run(&library, &e.wgsl_name(), &rows).unwrap_or_else(|err| panic!("{}: {err}", e.name));
            let s = compare(e, target, &rows, &got, &reference, Some(&cpu), expectation);
            let vs_cpu = s.max_ulp_vs_cpu.unwrap_or(0.0);
            let share = s.max_share_vs_cpu.unwrap_or(0.0);
            eprintln!(
                "{:24} {:6} {} ill-conditioned of {}, max {:.2} ULP, p99 {:.2}, bound {} used {:5.1}%, vs cpu {vs_cpu} ULP and {share:.3} of its radius (expected {expectation:?})",
                e.name,
                target,
                s.ill_conditioned,
                s.cases,
                s.max_ulp,
                s.p99_ulp,
                s.bound,
                100.0 * s.bound_used
            );
            gpu_used = gpu_used.max(s.bound_used);
            failures.extend(s.examples);
            // An expectation twice looser than measured hides a drift of that size.
            let stale = match expectation {
                Some(Agreement::Ulp(limit)) if limit > 2.0 * vs_cpu => Some(format!("{limit} ULP, measured {vs_cpu}")),
                Some(Agreement::Share(limit)) if limit > 2.0 * share => {
                    Some(format!("{limit} of the bound, measured {share}"))
                }
                _ => None,
            };
            if let Some(stale) = stale
                && seed == DEFAULT_SEED
            {
                failures.push(format!("{} on {target}: expectation {stale} is stale: tighten it", e.name));
            }
        }
        // The stale-bound rule of math/tests/all/accuracy.rs for the GPU
        // bound: every GPU target using less than ⅛ of it needs a written
        // reason, and a reason whose bound is used more is stale too.
        let b = &e.bound;
        let exact = b.gpu_ulp == 0.0 && b.backward == 0.0 && b.gpu_abs == 0.0;
        if !harnesses.is_empty() && !exact && seed == DEFAULT_SEED {
            if gpu_used < STALE_SHARE && b.gpu_slack.is_empty() {
                failures.push(format!(
                    "{}: the GPU targets use {:.1}% of {}: tighten it or say why in `gpu_slack`",
                    e.name,
                    100.0 * gpu_used,
                    b.describe(true)
                ));
            }
            if gpu_used >= STALE_SHARE && !b.gpu_slack.is_empty() {
                failures.push(format!("{}: GPU bound used {:.1}%: its `gpu_slack` is stale", e.name, 100.0 * gpu_used));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn check_batch(e: &'static Entry, h: &agaa_bench::Harness, rows: &[Vec<f64>]) -> Result<(), TestCaseError> {
    let got = h.run(&agaa_wgsl::library(), &e.wgsl_name(), rows).map_err(|err| TestCaseError::fail(err.to_string()))?;
    let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let vs_cpu = expected(e.name, h.gpu().target, &h.gpu().info.name);
    let s = compare(e, h.gpu().target, rows, &got, &reference, Some(&cpu), vs_cpu);
    prop_assert!(s.pass(), "{}", s.examples.join("\n"));
    Ok(())
}

#[test]
fn batches_shrink_to_a_minimal_failing_input() {
    let harnesses = gpu_harnesses();
    for e in registry() {
        for h in &harnesses {
            let mut runner = TestRunner::new(Config { cases: 16, failure_persistence: None, ..Config::default() });
            let batch = proptest::collection::vec(registry_row(e), 1..32);
            if let Err(err) = runner.run(&batch, |rows| check_batch(e, h, &rows)) {
                panic!("{} on {}: {err}", e.name, h.gpu().target);
            }
        }
    }
}
