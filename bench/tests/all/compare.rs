//! Tests of the comparison `diff`, the mirror test and `report --kernels`
//! share (`agaa_bench::compare::compare`): an ill-conditioned case is never
//! an accuracy pass, but it still fails on a broken robustness contract or
//! a missed expectation against the Rust result; a well-conditioned one
//! fails just outside its interval; the table counts each kind. No device:
//! GPU results are stood in for by hand.

use agaa_bench::Target;
use agaa_bench::compare::{Stats, compare};
use agaa_bench::diff::{csv, table};
use agaa_bench::expect::Agreement;
use agaa_math::registry::{Entry, find, ulp_of};

/// `aggregate_lobe_toksvig`: a well-conditioned case, and one whose mean
/// normal's length rounds onto the snap at 1 − 2⁻²⁰ (ill-conditioned in
/// its α² slot, 3).
fn toksvig() -> (&'static Entry, Vec<Vec<f64>>) {
    let e = find("aggregate_lobe_toksvig").unwrap();
    let rows = vec![vec![0.0, 0.6, 0.7, 0.01], vec![0.0021837219, 0.019981852, 0.999797, 1.0e-6]];
    let hulls: Vec<_> = rows.iter().map(|r| e.hulls(r)).collect();
    assert!(hulls[0].iter().all(|h| !h.ill_conditioned()) && hulls[1][3].ill_conditioned());
    (e, rows)
}

fn run(e: &'static Entry, t: Target, rows: &[Vec<f64>], got: &[Vec<f64>], vs: Option<Agreement>) -> Stats {
    let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    compare(e, t, rows, got, &reference, t.is_gpu().then_some(&cpu[..]), vs)
}

#[test]
fn an_ill_conditioned_case_is_counted_apart_and_never_passes() {
    let (e, rows) = toksvig();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let s = run(e, Target::Cpu, &rows, &cpu, None);
    assert_eq!((s.cases, s.accurate, s.ill_conditioned, s.failures), (2, 1, 1, 0), "{:?}", s.examples);
    // Any finite value is within the contract there: still ill-conditioned, not a pass, not a failure.
    let mut got = cpu.clone();
    got[1][3] = 0.5;
    let s = run(e, Target::Cpu, &rows, &got, None);
    assert_eq!((s.accurate, s.ill_conditioned, s.failures), (1, 1, 0));
    // NaN or ∞ breaks the contract: a failure, ill-conditioned or not.
    for bad in [f64::NAN, f64::INFINITY] {
        for case in 0..2 {
            let mut got = cpu.clone();
            got[case][3] = bad;
            let s = run(e, Target::Cpu, &rows, &got, None);
            assert_eq!((s.failures, s.failing_cases.clone()), (1, vec![case]), "{bad} in case {case}");
            assert!(s.examples[0].contains("robustness contract"), "{}", s.examples[0]);
        }
    }
}

#[test]
fn a_well_conditioned_case_fails_just_outside_its_interval() {
    let (e, rows) = toksvig();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let a = e.acceptance(&rows[0], false)[3];
    let mut got = cpu.clone();
    got[0][3] = a.hi;
    let s = run(e, Target::Cpu, &rows, &got, None);
    assert_eq!((s.accurate, s.failures), (1, 0), "the end itself is inside");
    assert!((s.bound_used - 1.0).abs() < 1e-9, "{}", s.bound_used);
    got[0][3] = a.hi + ulp_of(a.hi);
    let s = run(e, Target::Cpu, &rows, &got, None);
    assert_eq!((s.accurate, s.ill_conditioned, s.failures), (0, 1, 1));
    assert!(s.examples[0].contains("outside"), "{}", s.examples[0]);
}

#[test]
fn gpu_results_keep_their_expectation_on_ill_conditioned_cases() {
    let (e, rows) = toksvig();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let s = run(e, Target::Vulkan, &rows, &cpu, Some(Agreement::Exact));
    assert_eq!((s.accurate, s.ill_conditioned, s.failures), (1, 1, 0));
    // One ULP off the CPU where it is ill-conditioned: the expectation fails it.
    let mut got = cpu.clone();
    got[1][3] = cpu[1][3] + ulp_of(cpu[1][3]);
    let s = run(e, Target::Vulkan, &rows, &got, Some(Agreement::Exact));
    assert_eq!((s.failures, s.failing_cases.clone()), (1, vec![1]), "{:?}", s.examples);
    assert!(s.examples[0].contains("expected bit-identical"), "{}", s.examples[0]);
    assert!(run(e, Target::Vulkan, &rows, &got, Some(Agreement::Ulp(1.0))).pass());
    // A share of the CPU's acceptance radius, measured at the case.
    let radius = e.acceptance(&rows[1], false)[3].radius();
    for (share, pass) in [(0.5, true), (1.5, false)] {
        let mut got = cpu.clone();
        got[1][3] = cpu[1][3] + share * radius;
        let s = run(e, Target::Gl, &rows, &got, Some(Agreement::Share(1.0)));
        assert_eq!(s.pass(), pass, "{share} of the radius: {:?}", s.examples);
        assert!((s.max_share_vs_cpu.unwrap() - share).abs() < 1e-6, "{:?}", s.max_share_vs_cpu);
    }
}

#[test]
fn the_table_shows_the_ill_conditioned_count() {
    let (e, rows) = toksvig();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let s = run(e, Target::Cpu, &rows, &cpu, None);
    let text = table(std::slice::from_ref(&s));
    let header: Vec<&str> = text.lines().next().unwrap().split("  ").map(str::trim).filter(|c| !c.is_empty()).collect();
    let row: Vec<&str> = text.lines().nth(1).unwrap().split("  ").map(str::trim).filter(|c| !c.is_empty()).collect();
    let at = |name: &str| row[header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("{text}"))];
    assert_eq!((at("cases"), at("ill-cond."), at("result")), ("2", "1", "pass"), "{text}");
    let csv = csv(&[s]);
    assert!(csv.lines().nth(1).unwrap().starts_with("aggregate_lobe_toksvig,cpu,2,1,1,0,"), "{csv}");
}

/// `bench/docs/accuracy.md`'s count of the expectations
/// (`bench/src/expect.rs`): how many functions each Mesa target returns bit
/// for bit, and how many SGGX routes lavapipe does not.
#[test]
fn the_accuracy_doc_counts_the_expectations_the_table_holds() {
    use agaa_bench::expect::MESA;
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/accuracy.md")).unwrap();
    let text = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    let vulkan = MESA.iter().filter(|e| e.vulkan == Agreement::Exact).count();
    let gl = MESA.iter().filter(|e| e.gl == Agreement::Exact).count();
    let sggx = MESA.iter().filter(|e| e.vulkan != Agreement::Exact && e.function.starts_with("sggx")).count();
    assert_eq!(MESA.len(), agaa_math::registry::registry().len());
    let words = ["", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"];
    for want in [
        format!("lavapipe returns it bit for bit on {vulkan} of the {} functions", MESA.len()),
        format!("nor on {} SGGX routes", words[sggx]),
        format!("llvmpipe on {gl};"),
    ] {
        assert!(text.contains(&want), "bench/docs/accuracy.md should say `{want}`");
    }
}
