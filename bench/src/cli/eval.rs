//! `agaa-bench eval`: one function on one target over a CSV of inputs.

use super::{Failure, bad, entry};
use crate::compare::evaluate;
use crate::csvio::{format_output, parse_input, write_atomic};
use crate::diff::open_devices;
use crate::target::Target;
use agaa_math::registry::registry;
use clap::Args;
use std::io::{Read, Write};
use std::path::PathBuf;

/// Arguments of `eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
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
}

/// Runs `eval`.
pub fn run(args: EvalArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    if args.list {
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
        return Ok(());
    }
    let function = args.function.ok_or_else(|| bad("eval needs a FUNCTION, or --list"))?;
    let e = entry(&function)?;
    let target: Target = args.target.parse().map_err(bad)?;
    let text = match &args.input {
        Some(p) => std::fs::read_to_string(p).map_err(|err| bad(format!("cannot read {}: {err}", p.display())))?,
        None => {
            let mut s = String::new();
            std::io::stdin().read_to_string(&mut s).map_err(|err| bad(format!("cannot read stdin: {err}")))?;
            s
        }
    };
    let where_ = args.input.as_ref().map_or("stdin".to_string(), |p| p.display().to_string());
    let rows = parse_input(e, &text, !target.is_gpu()).map_err(|m| bad(format!("{where_}: {m}")))?;
    let devices = open_devices(&[target], log).map_err(bad)?;
    let got =
        evaluate(e, target, &rows, devices.get(&target), &agaa_wgsl::library()).map_err(|err| bad(err.to_string()))?;
    let csv = format_output(e, &got, target == Target::Ref);
    match args.output {
        Some(p) => write_atomic(&p, &csv).map_err(bad),
        None => out.write_all(csv.as_bytes()).map_err(|err| bad(err.to_string())),
    }
}
