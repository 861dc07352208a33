//! Every mirrored function on every GPU target, against the f64 reference
//! and the Rust f32 function, within the registry's bound: 2¹⁶ seeded random
//! cases plus the hard cases per function, then a proptest property over
//! batches so that a failure shrinks to a small input.

use agaa_bench::cases::{DEFAULT_CASES, hard_rows, random_rows};
use agaa_bench::compare::compare;
use agaa_math::registry::{Entry, registry};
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
        let mut rows = random_rows(e, DEFAULT_CASES, seed);
        rows.extend(hard_rows(e, true));
        let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
        let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
        for h in &harnesses {
            let got = h.run(&library, &e.wgsl_name(), &rows).unwrap_or_else(|err| panic!("{}: {err}", e.name));
            let s = compare(e, h.gpu().target, &rows, &got, &reference, Some(&cpu));
            eprintln!(
                "{:24} {:6} max {:10.2} ULP  p99 {:8.2}  bound {}",
                e.name,
                h.gpu().target,
                s.max_ulp,
                s.p99_ulp,
                s.bound_ulp
            );
            failures.extend(s.examples);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn check_batch(e: &'static Entry, h: &agaa_bench::Harness, rows: &[Vec<f64>]) -> Result<(), TestCaseError> {
    let got = h.run(&agaa_wgsl::library(), &e.wgsl_name(), rows).map_err(|err| TestCaseError::fail(err.to_string()))?;
    let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let s = compare(e, h.gpu().target, rows, &got, &reference, Some(&cpu));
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
