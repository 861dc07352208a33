//! The `agaa-bench` command line.

use crate::cases::{DEFAULT_CASES, DEFAULT_SEED};
use crate::compare::evaluate;
use crate::csvio::{format_output, parse_input, write_atomic};
use crate::diff::{DiffOptions, csv, markdown, open_devices, run_diff, table};
use crate::target::Target;
use agaa_math::registry::{Entry, find, registry};
use clap::{Parser, Subcommand};
use std::io::{Read, Write};
use std::path::PathBuf;

/// The agaa test bench: mirrored shading functions on CPU, f64 and real GPU targets.
#[derive(Parser, Debug)]
#[command(name = "agaa-bench", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Evaluate one function on one target over a CSV of inputs, or list the functions.
    Eval {
        /// List every function with its parameters and output arity.
        #[arg(long)]
        list: bool,
        /// The function (see --list).
        function: Option<String>,
        /// cpu, ref, vulkan or gl.
        #[arg(long, default_value = "cpu")]
        target: String,
        /// Input CSV (header: one column per scalar slot, `n.x,n.y,n.z` for vectors); stdin if absent.
        #[arg(long)]
        input: Option<PathBuf>,
        /// Output CSV, written whole or not at all; stdout if absent.
        #[arg(long)]
        output: Option<PathBuf>,
    },
    /// Compare every function on every target against the f64 reference and print the table.
    Diff {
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
    },
}

fn parse_seed(s: &str) -> Result<u64, String> {
    let r = match s.strip_prefix("0x") {
        Some(hex) => u64::from_str_radix(hex, 16),
        None => s.parse(),
    };
    r.map_err(|e| format!("`{s}` is not a seed: {e}"))
}

/// A command's failure: the message and the exit code.
#[derive(Debug)]
pub struct Failure {
    /// What went wrong, for stderr.
    pub message: String,
    /// 1 when the comparison ran and found errors beyond a bound, 2 for bad input.
    pub code: i32,
}

fn bad(message: impl Into<String>) -> Failure {
    Failure { message: message.into(), code: 2 }
}

fn entry(name: &str) -> Result<&'static Entry, Failure> {
    find(name).ok_or_else(|| bad(format!("unknown function `{name}` (see `agaa-bench eval --list`)")))
}

/// Runs a parsed command, writing results to `out` and progress to `log`.
pub fn run(cli: Cli, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    match cli.command {
        Command::Eval { list: true, .. } => {
            for e in registry() {
                let params: Vec<String> = e.params.iter().map(|p| format!("{}: {}", p.name, p.ty.wgsl())).collect();
                let _ = writeln!(
                    out,
                    "{:28} {}::{}({}) -> {} [{} outputs]",
                    e.name,
                    e.module,
                    e.name,
                    params.join(", "),
                    e.output.wgsl(),
                    e.output_width()
                );
            }
            Ok(())
        }
        Command::Eval { list: false, function, target, input, output } => {
            let function = function.ok_or_else(|| bad("eval needs a FUNCTION, or --list"))?;
            let e = entry(&function)?;
            let target: Target = target.parse().map_err(bad)?;
            let text = match &input {
                Some(p) => {
                    std::fs::read_to_string(p).map_err(|err| bad(format!("cannot read {}: {err}", p.display())))?
                }
                None => {
                    let mut s = String::new();
                    std::io::stdin().read_to_string(&mut s).map_err(|err| bad(format!("cannot read stdin: {err}")))?;
                    s
                }
            };
            let where_ = input.as_ref().map_or("stdin".to_string(), |p| p.display().to_string());
            let rows = parse_input(e, &text, !target.is_gpu()).map_err(|m| bad(format!("{where_}: {m}")))?;
            let devices = open_devices(&[target], log).map_err(bad)?;
            let got = evaluate(e, target, &rows, devices.get(&target), &agaa_wgsl::library())
                .map_err(|err| bad(err.to_string()))?;
            let csv = format_output(e, &got, target == Target::Ref);
            match output {
                Some(p) => write_atomic(&p, &csv).map_err(bad),
                None => out.write_all(csv.as_bytes()).map_err(|err| bad(err.to_string())),
            }
        }
        Command::Diff { functions, targets, cases, seed, report } => {
            let functions = if functions.is_empty() {
                registry().iter().collect()
            } else {
                functions.iter().map(|f| entry(f)).collect::<Result<Vec<_>, _>>()?
            };
            let targets: Vec<Target> = if targets.is_empty() {
                let skip = Target::skipped_by_env().map_err(|m| bad(format!("AGAA_SKIP_TARGETS: {m}")))?;
                for t in &skip {
                    let _ = writeln!(log, "skipping target {t} (AGAA_SKIP_TARGETS)");
                }
                [Target::Cpu, Target::Vulkan, Target::Gl].into_iter().filter(|t| !skip.contains(t)).collect()
            } else {
                targets.iter().map(|t| t.parse()).collect::<Result<_, _>>().map_err(bad)?
            };
            if cases == 0 && functions.iter().all(|e| e.hard_cases.is_empty()) {
                return Err(bad("--cases 0 leaves nothing to compare"));
            }
            let opts = DiffOptions { functions, targets, cases, seed: seed.unwrap_or(DEFAULT_SEED) };
            let stats = run_diff(&opts, &agaa_wgsl::library(), log).map_err(bad)?;
            let _ = out.write_all(table(&stats).as_bytes());
            let md = report.with_extension("md");
            write_atomic(&md, &markdown(&stats)).map_err(bad)?;
            write_atomic(&report.with_extension("csv"), &csv(&stats)).map_err(bad)?;
            let _ = writeln!(log, "report: {} and .csv", md.display());
            let failed = stats.iter().filter(|s| !s.pass()).count();
            if failed > 0 {
                return Err(Failure {
                    message: format!("{failed} function × target pairs exceed their bound"),
                    code: 1,
                });
            }
            Ok(())
        }
    }
}
