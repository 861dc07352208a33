//! Evaluating a function on a target and measuring it against f64.

use crate::expect::Agreement;
use crate::harness::{Harness, HarnessError};
use crate::target::Target;
use agaa_math::registry::{Entry, ulp_distance, within};
use agaa_wgsl::Composed;

/// Evaluates `entry` on `target` over `rows` (GPU targets run `library`).
pub fn evaluate(
    entry: &Entry,
    target: Target,
    rows: &[Vec<f64>],
    harness: Option<&Harness>,
    library: &Composed,
) -> Result<Vec<Vec<f64>>, HarnessError> {
    match target {
        Target::Cpu => Ok(rows.iter().map(|r| (entry.cpu)(r)).collect()),
        Target::Ref => Ok(rows.iter().map(|r| (entry.reference)(r)).collect()),
        _ => {
            let h = harness.ok_or_else(|| HarnessError::Gpu(format!("no device opened for {target}")))?;
            h.run(library, &entry.wgsl_name(), rows)
        }
    }
}

/// The measurement of one function on one target.
#[derive(Debug, Clone)]
pub struct Stats {
    /// Function.
    pub function: &'static str,
    /// Target.
    pub target: Target,
    /// Cases compared.
    pub cases: usize,
    /// Largest ULP distance from the reference, over every slot.
    pub max_ulp: f64,
    /// 99th percentile of the same.
    pub p99_ulp: f64,
    /// Largest absolute error against the reference.
    pub max_abs: f64,
    /// Largest relative error against the reference, over slots whose
    /// reference is a normal f32 (relative error means nothing at 0).
    pub max_rel: f64,
    /// Largest ULP distance from the Rust f32 result (GPU targets).
    pub max_ulp_vs_cpu: Option<f64>,
    /// GPU targets: the largest distance from the CPU result as a share of
    /// the CPU's bound at the case (what [`Agreement::Share`] limits).
    pub max_share_vs_cpu: Option<f64>,
    /// The bound that applies, as a formula ([`agaa_math::registry::Bound::describe`]).
    pub bound: String,
    /// Its ULP part.
    pub bound_ulp: f64,
    /// The largest share of the bound any slot uses (its error over what
    /// the bound allows at its case), so ≤ 1 means every slot is within it.
    pub bound_used: f64,
    /// Slots outside the bound.
    pub failures: usize,
    /// The first few failures, fully described.
    pub examples: Vec<String>,
    /// Indices of the first failing cases (at most [`KEPT_FAILURES`]).
    pub failing_cases: Vec<usize>,
}

/// Failing cases kept per function and target for `failures.csv`.
pub const KEPT_FAILURES: usize = 64;

impl Stats {
    /// Whether every case is within the bound.
    pub fn pass(&self) -> bool {
        self.failures == 0
    }
}

fn describe_row(entry: &Entry, row: &[f64]) -> String {
    let names = entry.input_names();
    let is_u32 = entry.input_is_u32();
    row.iter()
        .zip(names.iter().zip(is_u32))
        .map(
            |(x, (n, u))| {
                if u { format!("{n}={x}") } else { format!("{n}={:#010x} ({:e})", (*x as f32).to_bits(), *x as f32) }
            },
        )
        .collect::<Vec<_>>()
        .join(", ")
}

/// Compares `got` (from `target`) with the reference and, for GPU targets,
/// with `cpu`, against the registry bound (per case: its ULP part, its
/// condition part from [`Entry::sensitivity`], its floor). GPU against CPU
/// is held to `vs_cpu`, the target's expectation ([`crate::expect`]) when
/// it has one, else to the sum of both bounds (the triangle inequality
/// through the reference).
pub fn compare(
    entry: &'static Entry,
    target: Target,
    rows: &[Vec<f64>],
    got: &[Vec<f64>],
    reference: &[Vec<f64>],
    cpu: Option<&[Vec<f64>]>,
    vs_cpu: Option<Agreement>,
) -> Stats {
    let b = &entry.bound;
    let gpu = target.is_gpu();
    let bound_ulp = if gpu { b.gpu_ulp } else { b.cpu_ulp };
    let names = entry.output_names();
    let mut ulps = Vec::new();
    let (mut max_rel, mut max_abs, mut vs_cpu_max, mut failures) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    let mut share_vs_cpu_max = 0.0f64;
    let mut bound_used = 0.0f64;
    let mut examples = Vec::new();
    let mut failing_cases = Vec::new();
    for (i, ((g_row, r_row), row)) in got.iter().zip(reference).zip(rows).enumerate() {
        let sens = entry.sensitivity(row);
        for (k, (&g, &r)) in g_row.iter().zip(r_row).enumerate() {
            let u = ulp_distance(g, r);
            ulps.push(u);
            let err = if g == r { 0.0 } else { (g - r).abs() };
            max_abs = max_abs.max(err);
            let allowed = b.allowed(gpu, r, sens[k]);
            let share = if err == 0.0 {
                0.0
            } else if allowed > 0.0 && err.is_finite() {
                err / allowed
            } else {
                f64::INFINITY
            };
            bound_used = bound_used.max(share);
            if r.abs() > f32::MIN_POSITIVE as f64 && r.is_finite() {
                max_rel = max_rel.max(err / r.abs());
            }
            let mut ok = within(b, gpu, g, r, sens[k]);
            let mut c_text = String::new();
            if let Some(c) = cpu.map(|c| c[i][k]) {
                let uc = ulp_distance(g, c);
                let allowed_cpu = b.allowed(false, r, sens[k]);
                let sc = if g == c { 0.0 } else { (g - c).abs() / allowed_cpu };
                vs_cpu_max = vs_cpu_max.max(uc);
                share_vs_cpu_max = share_vs_cpu_max.max(sc);
                ok &= match vs_cpu {
                    Some(a) => a.admits(uc, sc),
                    None => g == c || (g - c).abs() <= allowed + allowed_cpu,
                };
                c_text = format!(
                    ", cpu {c:e} ({uc:.1} ULP, {sc:.2} of its bound from it{})",
                    vs_cpu.map_or(String::new(), |a| format!(", expected {a}"))
                );
            }
            if !ok {
                failures += 1;
                if failing_cases.len() < KEPT_FAILURES && failing_cases.last() != Some(&i) {
                    failing_cases.push(i);
                }
                if examples.len() < 5 {
                    examples.push(format!(
                        "{} on {target}: case {i} [{}] {}: got {g:e} ({:#010x}){c_text}, ref {r:e}: {u:.1} ULP, allowed {allowed:.3e} = {} at S = {:.3e} ({})",
                        entry.name,
                        describe_row(entry, row),
                        names[k],
                        (g as f32).to_bits(),
                        b.describe(gpu),
                        sens[k],
                        b.reason
                    ));
                }
            }
        }
    }
    ulps.sort_by(f64::total_cmp);
    let max_ulp = ulps.last().copied().unwrap_or(0.0);
    let p99_ulp = if ulps.is_empty() { 0.0 } else { ulps[((ulps.len() - 1) as f64 * 0.99) as usize] };
    Stats {
        function: entry.name,
        target,
        cases: rows.len(),
        max_ulp,
        p99_ulp,
        max_abs,
        max_rel,
        max_ulp_vs_cpu: cpu.map(|_| vs_cpu_max),
        max_share_vs_cpu: cpu.map(|_| share_vs_cpu_max),
        bound: b.describe(gpu),
        bound_ulp,
        bound_used,
        failures,
        examples,
        failing_cases,
    }
}
