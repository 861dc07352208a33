//! The `diff` comparison: every function on every target against f64, and
//! the GPU targets against the Rust f32 function, as a table.

use crate::cases::{hard_rows, random_rows};
use crate::compare::{Stats, compare, evaluate};
use crate::expect::{Agreement, expected};
use crate::failures::FailureRow;
use crate::harness::Harness;
use crate::target::Target;
use agaa_math::registry::Entry;
use agaa_wgsl::Composed;
use std::collections::BTreeMap;
use std::io::Write;

/// What to compare.
pub struct DiffOptions {
    /// Functions, in registry order.
    pub functions: Vec<&'static Entry>,
    /// Targets measured against the reference (`ref` itself is the yardstick).
    pub targets: Vec<Target>,
    /// Random cases per function (the hard cases come on top).
    pub cases: usize,
    /// Seed of the random cases.
    pub seed: u64,
}

/// Opens one harness per GPU target in `targets`, logging each adapter once.
pub fn open_devices(targets: &[Target], log: &mut dyn Write) -> Result<BTreeMap<Target, Harness>, String> {
    let mut out = BTreeMap::new();
    for &t in targets.iter().filter(|t| t.is_gpu()) {
        let h = Harness::open(t).map_err(|e| e.to_string())?;
        let _ = writeln!(log, "adapter {}", h.gpu().describe());
        out.insert(t, h);
    }
    Ok(out)
}

/// Runs the comparison over `library` and returns one row per function ×
/// target, and the first failing cases of each as replayable rows.
pub fn run_diff(
    opts: &DiffOptions,
    library: &Composed,
    log: &mut dyn Write,
) -> Result<(Vec<Stats>, Vec<FailureRow>), String> {
    let devices = open_devices(&opts.targets, log)?;
    let _ = writeln!(log, "seed {:#x}, {} random cases per function plus its hard cases", opts.seed, opts.cases);
    let mut stats = Vec::new();
    let mut failing = Vec::new();
    for &e in &opts.functions {
        let mut rows = random_rows(e, opts.cases, opts.seed);
        rows.extend(hard_rows(e, true));
        let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
        let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
        for &t in opts.targets.iter().filter(|t| **t != Target::Ref) {
            let s = if t == Target::Cpu {
                compare(e, t, &rows, &cpu, &reference, None, None)
            } else {
                let h = devices.get(&t);
                let got = evaluate(e, t, &rows, h, library).map_err(|err| err.to_string())?;
                let vs_cpu = h.and_then(|h| expected(e.name, t, &h.gpu().info.name));
                compare(e, t, &rows, &got, &reference, t.is_gpu().then_some(&cpu[..]), vs_cpu)
            };
            for ex in &s.examples {
                let _ = writeln!(log, "FAIL {ex}");
            }
            failing.extend(s.failing_cases.iter().map(|&i| FailureRow::new(e, t, &rows[i])));
            stats.push(s);
        }
    }
    Ok((stats, failing))
}

/// The GPU's largest distance from the CPU in the measure its expectation
/// limits, and the expectation: `2.00 ULP (≤ 2 ULP)`, `0.52 (≤ 1 of the CPU
/// radius)`; `-` on the CPU.
fn vs_cpu(s: &Stats) -> String {
    let (Some(ulp), Some(share)) = (s.max_ulp_vs_cpu, s.max_share_vs_cpu) else { return "-".into() };
    match s.expectation {
        Some(Agreement::Share(f)) => format!("{share:.2} (≤ {f} of the CPU radius)"),
        Some(a) => format!("{ulp:.2} ULP ({a})"),
        None => format!("{ulp:.2} ULP, {share:.2} of the CPU radius"),
    }
}

fn cells(s: &Stats) -> [String; COLUMNS] {
    [
        s.function.to_string(),
        s.target.to_string(),
        s.cases.to_string(),
        s.ill_conditioned.to_string(),
        format!("{:.2}", s.max_ulp),
        format!("{:.2}", s.p99_ulp),
        format!("{:.2e}", s.max_rel),
        vs_cpu(s),
        s.bound.clone(),
        format!("{:.0}%", 100.0 * s.bound_used),
        if s.pass() { "pass".into() } else { format!("FAIL ({})", s.failures) },
    ]
}

const COLUMNS: usize = 11;
/// The columns: the ULP and error figures are over the well-conditioned
/// slots, ULPs counted at each slot's scale (the ill-conditioned cases are
/// counted in `ill-cond.` and checked against the contract and the
/// expectation only); `vs cpu` is over every slot, in the expectation's
/// measure (ULP, or a share of the CPU's acceptance radius).
const HEADER: [&str; COLUMNS] = [
    "function",
    "target",
    "cases",
    "ill-cond.",
    "max ULP",
    "p99 ULP",
    "max rel err",
    "vs cpu (expected)",
    "bound",
    "bound used",
    "result",
];

/// A fixed-width text table.
pub fn table(stats: &[Stats]) -> String {
    let rows: Vec<[String; COLUMNS]> = stats.iter().map(cells).collect();
    let width = |k: usize| rows.iter().map(|r| r[k].len()).chain([HEADER[k].len()]).max().unwrap_or(0);
    let widths: Vec<usize> = (0..COLUMNS).map(width).collect();
    let line = |r: &[String]| {
        r.iter()
            .zip(&widths)
            .enumerate()
            .map(|(k, (c, w))| if k < 2 { format!("{c:<w$}") } else { format!("{c:>w$}") })
            .collect::<Vec<_>>()
            .join("  ")
    };
    let mut out = line(&HEADER.map(String::from));
    out.push('\n');
    for r in &rows {
        out.push_str(&line(r));
        out.push('\n');
    }
    out
}

/// The same table in Markdown.
pub fn markdown(stats: &[Stats]) -> String {
    let mut out = format!("| {} |\n|{}\n", HEADER.join(" | "), "---|".repeat(COLUMNS));
    for s in stats {
        out.push_str(&format!("| {} |\n", cells(s).join(" | ")));
    }
    out
}

/// The same table as CSV (numbers unformatted).
pub fn csv(stats: &[Stats]) -> String {
    let mut out = String::from(
        "function,target,cases,accurate,ill_conditioned,failures,max_ulp,p99_ulp,max_abs,max_rel,max_ulp_vs_cpu,max_share_vs_cpu,bound,bound_used\n",
    );
    for s in stats {
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            s.function,
            s.target,
            s.cases,
            s.accurate,
            s.ill_conditioned,
            s.failures,
            s.max_ulp,
            s.p99_ulp,
            s.max_abs,
            s.max_rel,
            s.max_ulp_vs_cpu.map_or(String::new(), |u| u.to_string()),
            s.max_share_vs_cpu.map_or(String::new(), |u| u.to_string()),
            s.bound,
            s.bound_used,
        ));
    }
    out
}
