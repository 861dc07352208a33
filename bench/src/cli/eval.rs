//! `agaa-bench eval`: one function on one target over a CSV of inputs, a
//! replay of recorded failures, or the list of functions.

use super::{Failure, bad, entry, environment};
use crate::compare::evaluate;
use crate::csvio::{format_output, parse_input, write_atomic};
use crate::diff::open_devices;
use crate::failures::parse_failures;
use crate::target::Target;
use agaa_math::registry::{Entry, registry, ulp_distance};
use clap::Args;
use std::io::{IsTerminal, Read, Write};
use std::path::PathBuf;

/// Arguments of `eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// List every function: signature, domain, error bound and its reason.
    #[arg(long)]
    list: bool,
    /// With --list: one JSON object per function, for tools.
    #[arg(long, requires = "list")]
    json: bool,
    /// Replay a failures file (`target/agaa/failures.csv` from `diff` or
    /// `fuzz`): each row on its recorded target, or on --target if given.
    #[arg(long, conflicts_with_all = ["list", "input"])]
    replay: Option<PathBuf>,
    /// The function (see --list).
    function: Option<String>,
    /// Where to evaluate.
    #[arg(long, value_enum)]
    target: Option<Target>,
    /// Input CSV (header: one column per scalar slot, `n.x,n.y,n.z` for
    /// vectors; values in decimal, as hex floats `0x1.8p-3` or as f32 bits
    /// `0x3f800000`); stdin if absent.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Output CSV, written whole or not at all; stdout if absent.
    #[arg(long)]
    output: Option<PathBuf>,
}

/// Runs `eval`.
pub fn run(args: EvalArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    if args.list {
        let text = if args.json {
            format!("[\n{}\n]\n", registry().iter().map(list_json).collect::<Vec<_>>().join(",\n"))
        } else {
            registry().iter().map(list_text).collect()
        };
        return out.write_all(text.as_bytes()).map_err(|err| environment(err.to_string()));
    }
    if let Some(path) = &args.replay {
        if args.function.is_some() {
            return Err(bad("--replay takes its functions from the file; give no FUNCTION"));
        }
        let text = std::fs::read_to_string(path)
            .map_err(|err| environment(format!("cannot read {}: {err}", path.display())))?;
        let csv = replay(&text, args.target, log)
            .map_err(|f| Failure { message: format!("{}: {}", path.display(), f.message), code: f.code })?;
        return emit(args.output, &csv, out);
    }
    let function = args.function.ok_or_else(|| bad("eval needs a FUNCTION, --list or --replay FILE"))?;
    let e = entry(&function)?;
    let target = args.target.unwrap_or(Target::Cpu);
    let text = match &args.input {
        Some(p) => {
            std::fs::read_to_string(p).map_err(|err| environment(format!("cannot read {}: {err}", p.display())))?
        }
        None => {
            let stdin = std::io::stdin();
            if stdin.is_terminal() {
                let _ = writeln!(
                    log,
                    "reading CSV from stdin: a header `{}`, then one row per case; end with Ctrl-D",
                    e.input_names().join(",")
                );
            }
            let mut s = String::new();
            stdin.lock().read_to_string(&mut s).map_err(|err| environment(format!("cannot read stdin: {err}")))?;
            s
        }
    };
    let where_ = args.input.as_ref().map_or("stdin".to_string(), |p| p.display().to_string());
    let rows = parse_input(e, &text, !target.is_gpu()).map_err(|m| bad(format!("{where_}: {m}")))?;
    let devices = open_devices(&[target], log).map_err(environment)?;
    let got = evaluate(e, target, &rows, devices.get(&target), &agaa_wgsl::library())
        .map_err(|err| environment(err.to_string()))?;
    emit(args.output, &format_output(e, &got, target == Target::Ref), out)
}

fn emit(output: Option<PathBuf>, csv: &str, out: &mut dyn Write) -> Result<(), Failure> {
    match output {
        Some(p) => write_atomic(&p, csv).map_err(environment),
        None => out.write_all(csv.as_bytes()).map_err(|err| environment(err.to_string())),
    }
}

/// Each recorded row again: its line, then each output on the target, the
/// f64 reference and the distance in ULP.
fn replay(text: &str, target: Option<Target>, log: &mut dyn Write) -> Result<String, Failure> {
    let rows = parse_failures(text).map_err(bad)?;
    if rows.is_empty() {
        return Err(bad("no rows to replay"));
    }
    let mut targets: Vec<Target> = rows.iter().map(|r| target.unwrap_or(r.target)).collect();
    targets.sort();
    targets.dedup();
    for t in &targets {
        if t.is_gpu()
            && let Some(r) = rows.iter().find(|r| r.inputs.iter().any(|x| !(*x as f32).is_finite()))
        {
            return Err(bad(format!(
                "`{}` has a non-finite input, which {t} cannot take (GPU targets assume finite math)",
                r.to_line()
            )));
        }
    }
    let devices = open_devices(&targets, log).map_err(environment)?;
    let library = agaa_wgsl::library();
    let mut csv = String::new();
    for row in rows {
        let t = target.unwrap_or(row.target);
        let got = evaluate(row.entry, t, std::slice::from_ref(&row.inputs), devices.get(&t), &library)
            .map_err(|err| environment(err.to_string()))?;
        let want = (row.entry.reference)(&row.inputs);
        let mut cells = vec![row.entry.name.to_string(), t.to_string()];
        cells.extend(row.to_line().split(',').skip(2).map(String::from));
        let is_u32 = row.entry.output.slot_is_u32();
        for (((name, &g), &r), &u) in row.entry.output_names().iter().zip(&got[0]).zip(&want).zip(&is_u32) {
            cells.push(if u {
                format!("{name}={} ref {}", g as u64, r as u64)
            } else {
                format!(
                    "{name}={:?} ({:#010x}) ref {r:?} {:.1} ULP",
                    g as f32,
                    (g as f32).to_bits(),
                    ulp_distance(g, r)
                )
            });
        }
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    Ok(csv)
}

fn list_text(e: &Entry) -> String {
    let params: Vec<String> = e.params.iter().map(|p| format!("{}: {}", p.name, p.ty.wgsl())).collect();
    let b = &e.bound;
    format!(
        "{:28} {}::{}({}) -> {} [{} outputs]\n    domain: {}\n    bound: cpu {}, gpu {} ({}): {}\n",
        e.name,
        e.module,
        e.name,
        params.join(", "),
        e.output.wgsl(),
        e.output_width(),
        e.params.iter().map(|p| p.domain.describe(p.name)).collect::<Vec<_>>().join(", "),
        b.describe(false),
        b.describe(true),
        b.basis.describe(),
        b.reason
    )
}

/// A JSON string literal.
fn json_str(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn list_json(e: &Entry) -> String {
    let params: Vec<String> = e
        .params
        .iter()
        .map(|p| {
            format!(
                "{{\"name\":{},\"type\":{},\"domain\":{}}}",
                json_str(p.name),
                json_str(p.ty.wgsl()),
                json_str(&p.domain.describe(p.name))
            )
        })
        .collect();
    let b = &e.bound;
    format!(
        "{{\"name\":{},\"module\":{},\"wgsl\":{},\"params\":[{}],\"output\":{},\"outputs\":{},\"bound\":{{\"cpu_ulp\":{},\"gpu_ulp\":{},\"backward\":{},\"gpu_abs\":{},\"reason\":{},\"basis\":{},\"slack\":{},\"gpu_slack\":{}}}}}",
        json_str(e.name),
        json_str(e.module),
        json_str(&e.wgsl_name()),
        params.join(","),
        json_str(e.output.wgsl()),
        e.output_width(),
        b.cpu_ulp,
        b.gpu_ulp,
        b.backward,
        b.gpu_abs,
        json_str(b.reason),
        json_str(&b.basis.describe()),
        json_str(b.slack),
        json_str(b.gpu_slack)
    )
}
