//! Failing cases as rows that replay: `target/agaa/failures.csv`.
//!
//! One line per case: the function, the target it failed on, then each
//! input slot as `name=value`, f32 slots as their bit patterns
//! (`a2=0x3c23d70a`) and `u32` slots as integers, so `agaa-bench eval
//! --replay` reads the exact case back, NaN payloads and signed zeros
//! included. Lines starting with `#` are comments.

use crate::csvio::parse_value;
use crate::target::Target;
use agaa_math::registry::{Entry, find};

/// Where `diff` and `fuzz` write their failing cases.
pub const FAILURES_PATH: &str = "target/agaa/failures.csv";

/// One failing case.
#[derive(Debug, Clone)]
pub struct FailureRow {
    /// The function.
    pub entry: &'static Entry,
    /// Where it failed.
    pub target: Target,
    /// The flat input row (f32 values held exactly in f64).
    pub inputs: Vec<f64>,
}

impl FailureRow {
    /// A row of `entry` on `target`.
    pub fn new(entry: &'static Entry, target: Target, inputs: &[f64]) -> FailureRow {
        FailureRow { entry, target, inputs: inputs.to_vec() }
    }

    /// The line, without its newline.
    pub fn to_line(&self) -> String {
        let mut cells = vec![self.entry.name.to_string(), self.target.to_string()];
        for ((name, &u), &x) in self.entry.input_names().iter().zip(&self.entry.input_is_u32()).zip(&self.inputs) {
            cells.push(if u {
                format!("{name}={}", x as u32)
            } else {
                format!("{name}={:#010x}", (x as f32).to_bits())
            });
        }
        cells.join(",")
    }

    /// Parses a line written by [`FailureRow::to_line`] (values may also be
    /// decimals or hex floats, as `eval` reads them).
    pub fn parse(line: &str) -> Result<FailureRow, String> {
        let mut cells = line.split(',').map(str::trim);
        let name = cells.next().filter(|c| !c.is_empty()).ok_or("an empty line")?;
        let entry = find(name).ok_or_else(|| format!("unknown function `{name}`"))?;
        let target: Target = cells.next().ok_or("no target after the function")?.parse()?;
        let names = entry.input_names();
        let is_u32 = entry.input_is_u32();
        let mut inputs = vec![None; names.len()];
        for cell in cells {
            let (k, v) = cell.split_once('=').ok_or_else(|| format!("`{cell}` is not name=value"))?;
            let slot = names
                .iter()
                .position(|n| n == k)
                .ok_or_else(|| format!("`{name}` has no input `{k}` (it takes: {})", names.join(",")))?;
            if inputs[slot].is_some() {
                return Err(format!("input `{k}` given twice"));
            }
            inputs[slot] = Some(parse_value(v, is_u32[slot]).map_err(|m| format!("`{k}`: {m}"))?);
        }
        let inputs = inputs
            .into_iter()
            .zip(&names)
            .map(|(x, n)| x.ok_or_else(|| format!("input `{n}` is missing")))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FailureRow { entry, target, inputs })
    }
}

/// The file's text: a comment that says how to replay it, then one line per row.
pub fn failures_file(rows: &[FailureRow]) -> String {
    let mut s =
        String::from("# function,target,input=value,... (f32 inputs as bits); replay: agaa-bench eval --replay FILE\n");
    for r in rows {
        s.push_str(&r.to_line());
        s.push('\n');
    }
    s
}

/// Parses a failures file; errors name the line.
pub fn parse_failures(text: &str) -> Result<Vec<FailureRow>, String> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(i, l)| FailureRow::parse(l).map_err(|m| format!("line {}: {m}", i + 1)))
        .collect()
}
