//! `agaa-bench diff`: every function on every target against f64, as a table.

use super::{Failure, bad, entry, environment, parse_seed};
use crate::cases::{DEFAULT_CASES, DEFAULT_SEED};
use crate::csvio::write_atomic;
use crate::diff::{DiffOptions, csv, markdown, run_diff, table};
use crate::failures::{FAILURES_PATH, failures_file};
use crate::target::Target;
use agaa_math::registry::registry;
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `diff`.
#[derive(Args, Debug)]
pub struct DiffArgs {
    /// Comma-separated functions (default: all).
    #[arg(long, value_delimiter = ',')]
    functions: Vec<String>,
    /// Comma-separated targets (default: cpu,vulkan,gl minus AGAA_SKIP_TARGETS);
    /// `ref` is the yardstick, not a target of the comparison.
    #[arg(long, value_delimiter = ',', value_enum)]
    targets: Vec<Target>,
    /// Random cases per function, on top of its hard cases.
    #[arg(long, default_value_t = DEFAULT_CASES)]
    cases: usize,
    /// Seed of the random cases (decimal or 0x hex).
    #[arg(long, value_parser = parse_seed)]
    seed: Option<u64>,
    /// Where to write the table as Markdown and CSV (`PATH.md`, `PATH.csv`).
    #[arg(long, default_value = "target/agaa/diff")]
    report: PathBuf,
    /// Where the failing cases go, one replayable row each (`eval --replay`).
    #[arg(long, default_value = FAILURES_PATH)]
    failures: PathBuf,
}

/// Runs `diff`.
pub fn run(args: DiffArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let functions = if args.functions.is_empty() {
        registry().iter().collect()
    } else {
        args.functions.iter().map(|f| entry(f)).collect::<Result<Vec<_>, _>>()?
    };
    let targets: Vec<Target> = if args.targets.is_empty() {
        let skip = Target::skipped_by_env().map_err(|m| bad(format!("AGAA_SKIP_TARGETS: {m}")))?;
        for t in &skip {
            let _ = writeln!(log, "skipping target {t} (AGAA_SKIP_TARGETS)");
        }
        [Target::Cpu, Target::Vulkan, Target::Gl].into_iter().filter(|t| !skip.contains(t)).collect()
    } else if args.targets.contains(&Target::Ref) {
        return Err(bad(
            "--targets ref: the f64 reference is what every target is compared against; choose from cpu, vulkan, gl",
        ));
    } else {
        args.targets.clone()
    };
    if args.cases == 0 && functions.iter().all(|e| e.hard_cases.is_empty()) {
        return Err(bad("--cases 0 leaves nothing to compare"));
    }
    let opts = DiffOptions { functions, targets, cases: args.cases, seed: args.seed.unwrap_or(DEFAULT_SEED) };
    let (stats, rows) = run_diff(&opts, &agaa_wgsl::library(), log).map_err(environment)?;
    let _ = out.write_all(table(&stats).as_bytes());
    let md = args.report.with_extension("md");
    write_atomic(&md, &markdown(&stats)).map_err(environment)?;
    write_atomic(&args.report.with_extension("csv"), &csv(&stats)).map_err(environment)?;
    let _ = writeln!(log, "report: {} and .csv", md.display());
    let failed = stats.iter().filter(|s| !s.pass()).count();
    if failed > 0 {
        write_atomic(&args.failures, &failures_file(&rows)).map_err(environment)?;
        let _ = writeln!(
            log,
            "{} failing cases written to {} (replay: agaa-bench eval --replay {})",
            rows.len(),
            args.failures.display(),
            args.failures.display()
        );
        return Err(Failure { message: format!("{failed} function × target pairs exceed their bound"), code: 1 });
    }
    Ok(())
}
