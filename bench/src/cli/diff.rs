//! `agaa-bench diff`: every function on every target against f64, as a table.

use super::{Failure, bad, entry, parse_seed};
use crate::cases::{DEFAULT_CASES, DEFAULT_SEED};
use crate::csvio::write_atomic;
use crate::diff::{DiffOptions, csv, markdown, run_diff, table};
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
    /// Comma-separated targets (default: cpu,vulkan,gl minus AGAA_SKIP_TARGETS).
    #[arg(long, value_delimiter = ',')]
    targets: Vec<String>,
    /// Random cases per function, on top of its hard cases.
    #[arg(long, default_value_t = DEFAULT_CASES)]
    cases: usize,
    /// Seed of the random cases (decimal or 0x hex).
    #[arg(long, value_parser = parse_seed)]
    seed: Option<u64>,
    /// Where to write the table as Markdown and CSV (`PATH.md`, `PATH.csv`).
    #[arg(long, default_value = "target/agaa/diff")]
    report: PathBuf,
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
    } else {
        args.targets.iter().map(|t| t.parse()).collect::<Result<_, _>>().map_err(bad)?
    };
    if args.cases == 0 && functions.iter().all(|e| e.hard_cases.is_empty()) {
        return Err(bad("--cases 0 leaves nothing to compare"));
    }
    let opts = DiffOptions { functions, targets, cases: args.cases, seed: args.seed.unwrap_or(DEFAULT_SEED) };
    let stats = run_diff(&opts, &agaa_wgsl::library(), log).map_err(bad)?;
    let _ = out.write_all(table(&stats).as_bytes());
    let md = args.report.with_extension("md");
    write_atomic(&md, &markdown(&stats)).map_err(bad)?;
    write_atomic(&args.report.with_extension("csv"), &csv(&stats)).map_err(bad)?;
    let _ = writeln!(log, "report: {} and .csv", md.display());
    let failed = stats.iter().filter(|s| !s.pass()).count();
    if failed > 0 {
        return Err(Failure { message: format!("{failed} function × target pairs exceed their bound"), code: 1 });
    }
    Ok(())
}
