//! `agaa-bench fuzz`: hostile and random inputs for every function, on the CPU.

use super::{Failure, entry, environment, parse_seed};
use crate::csvio::write_atomic;
use crate::failures::{FAILURES_PATH, failures_file};
use crate::fuzz::{DEFAULT_FUZZ_CASES, FuzzStats, fuzz};
use agaa_math::registry::registry;
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `fuzz`.
#[derive(Args, Debug)]
pub struct FuzzArgs {
    /// Cases per function.
    #[arg(long, default_value_t = DEFAULT_FUZZ_CASES)]
    cases: u64,
    /// Comma-separated functions (default: all).
    #[arg(long, value_delimiter = ',')]
    functions: Vec<String>,
    /// Seed (decimal or 0x hex).
    #[arg(long, value_parser = parse_seed, default_value = "0xa6aa2016")]
    seed: u64,
    /// Worker threads (default: every core).
    #[arg(long)]
    threads: Option<usize>,
    /// Where the failing cases go, one replayable row each.
    #[arg(long, default_value = FAILURES_PATH)]
    failures: PathBuf,
    /// Where the summary goes, as Markdown and CSV (`PATH.md`, `PATH.csv`):
    /// the run's settings and one row per function, written whether or not
    /// a case failed (`bench/docs/fuzz.md` is a copy of the last full run).
    #[arg(long, default_value = "target/agaa/fuzz")]
    summary: PathBuf,
}

/// Runs `fuzz`.
pub fn run(args: FuzzArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let functions = if args.functions.is_empty() {
        registry().iter().collect()
    } else {
        args.functions.iter().map(|f| entry(f)).collect::<Result<Vec<_>, _>>()?
    };
    if args.cases == 0 {
        return Err(super::bad("--cases 0 leaves nothing to fuzz"));
    }
    let threads = args.threads.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let _ = writeln!(log, "fuzz: {} cases per function, seed {:#x}, {threads} threads", args.cases, args.seed);
    // A panicking case is a finding, reported as a row: keep the default
    // hook from printing a backtrace per case.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let stats: Vec<FuzzStats> = functions.iter().map(|e| fuzz(e, args.cases, args.seed, threads)).collect();
    std::panic::set_hook(hook);
    let _ = out.write_all(table(&stats).as_bytes());
    let md = args.summary.with_extension("md");
    write_atomic(&md, &markdown(&stats, args.cases, args.seed)).map_err(environment)?;
    write_atomic(&args.summary.with_extension("csv"), &csv(&stats)).map_err(environment)?;
    let _ = writeln!(log, "summary: {} and .csv", md.display());
    let rows: Vec<_> = stats.iter().flat_map(|s| s.examples.iter().map(|(_, r, _)| r.clone())).collect();
    for s in &stats {
        for (_, r, why) in s.examples.iter().take(3) {
            let _ = writeln!(log, "FAIL {}: {why}", r.to_line());
        }
    }
    let failed: u64 = stats.iter().map(|s| s.failures).sum();
    if failed > 0 {
        write_atomic(&args.failures, &failures_file(&rows)).map_err(environment)?;
        let _ = writeln!(
            log,
            "{} failing cases written to {} (replay: agaa-bench eval --replay {})",
            rows.len(),
            args.failures.display(),
            args.failures.display()
        );
        return Err(Failure { message: format!("{failed} cases broke the robustness contract"), code: 1 });
    }
    Ok(())
}

fn table(stats: &[FuzzStats]) -> String {
    let mut out = format!(
        "{:28} {:>12} {:>12} {:>9} {:>7} {:>10}\n",
        "function", "cases", "non-finite", "failures", "panics", "Mcases/s"
    );
    for s in stats {
        out.push_str(&format!(
            "{:28} {:>12} {:>12} {:>9} {:>7} {:>10.2}\n",
            s.function,
            s.cases,
            s.non_finite_inputs,
            s.failures,
            s.panics,
            s.cases as f64 / s.seconds.max(1e-9) / 1e6
        ));
    }
    let cases: u64 = stats.iter().map(|s| s.cases).sum();
    let seconds: f64 = stats.iter().map(|s| s.seconds).sum();
    out.push_str(&format!(
        "total: {cases} cases in {seconds:.1} s ({:.2} Mcases/s)\n",
        cases as f64 / seconds.max(1e-9) / 1e6
    ));
    out
}

/// The summary in Markdown: what was run and one row per function. No
/// timings: the file is committed (`bench/docs/fuzz.md`) and quoted by
/// `bench/docs/accuracy.md`, so it holds only what the same command reproduces on any
/// machine (the cases are the same on any number of threads).
pub fn markdown(stats: &[FuzzStats], cases: u64, seed: u64) -> String {
    let total: u64 = stats.iter().map(|s| s.cases).sum();
    let failures: u64 = stats.iter().map(|s| s.failures).sum();
    let panics: u64 = stats.iter().map(|s| s.panics).sum();
    let non_finite: u64 = stats.iter().map(|s| s.non_finite_inputs).sum();
    let mut out = format!(
        "# Fuzz summary\n\nWritten by `agaa-bench fuzz` (`cargo run --release -p agaa-bench -- fuzz`): {} functions, \
         {cases} cases each, seed {seed:#x}; the robustness contract \
         (`agaa_math::registry::contract_violation`) on every case.\n\n\
         **{total} cases, {non_finite} with a non-finite input, {failures} failures, {panics} panics.**\n\n\
         | function | cases | non-finite inputs | failures | panics |\n|---|---:|---:|---:|---:|\n",
        stats.len()
    );
    for s in stats {
        out.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            s.function, s.cases, s.non_finite_inputs, s.failures, s.panics
        ));
    }
    out
}

/// The summary as CSV, with each function's wall time.
pub fn csv(stats: &[FuzzStats]) -> String {
    let mut out = String::from("function,cases,non_finite_inputs,failures,panics,seconds\n");
    for s in stats {
        out.push_str(&format!(
            "{},{},{},{},{},{}\n",
            s.function, s.cases, s.non_finite_inputs, s.failures, s.panics, s.seconds
        ));
    }
    out
}
