//! The `agaa-bench` command line: one file per command.

mod diff;
mod eval;
mod wgsl;

use clap::{Parser, Subcommand};
use std::io::Write;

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
    Eval(eval::EvalArgs),
    /// Compare every function on every target against the f64 reference and print the table.
    Diff(diff::DiffArgs),
    /// Write the WGSL library as plain WGSL, naga_oil modules or WESL modules into a directory.
    Wgsl(wgsl::WgslArgs),
}

/// Parses a seed written in decimal or as `0x` hex.
pub(crate) fn parse_seed(s: &str) -> Result<u64, String> {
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

pub(crate) fn bad(message: impl Into<String>) -> Failure {
    Failure { message: message.into(), code: 2 }
}

pub(crate) fn entry(name: &str) -> Result<&'static agaa_math::registry::Entry, Failure> {
    agaa_math::registry::find(name)
        .ok_or_else(|| bad(format!("unknown function `{name}` (see `agaa-bench eval --list`)")))
}

/// Runs a parsed command, writing results to `out` and progress to `log`.
pub fn run(cli: Cli, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    match cli.command {
        Command::Eval(args) => eval::run(args, out, log),
        Command::Diff(args) => diff::run(args, out, log),
        Command::Wgsl(args) => wgsl::run(args, out, log),
    }
}
