//! Evaluating a function on a target and measuring it against f64.

use crate::expect::Agreement;
use crate::harness::{Harness, HarnessError};
use crate::target::Target;
use agaa_math::registry::{Entry, contract_violation, ulp_of};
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
///
/// Every case is one of three: an *accuracy pass* (every slot
/// well-conditioned and inside its acceptance interval, the contract and
/// the expectation kept), *ill-conditioned* (a slot whose hull is wider than
/// [`agaa_math::registry::ILL_CONDITIONED`]: only the robustness contract
/// and the expectation against the Rust result are checked, and it is
/// never counted as a pass), or a *failure* (a well-conditioned slot
/// outside its interval, the contract broken, or the expectation missed).
#[derive(Debug, Clone)]
pub struct Stats {
    /// Function.
    pub function: &'static str,
    /// Target.
    pub target: Target,
    /// Cases compared.
    pub cases: usize,
    /// Cases that pass the accuracy check: `cases = accurate + ill_conditioned + failures`.
    pub accurate: usize,
    /// Cases with an ill-conditioned slot (and no failure).
    pub ill_conditioned: usize,
    /// Largest distance from the reference over the well-conditioned slots,
    /// in ULP at the slot's scale ([`scaled_ulps`]).
    pub max_ulp: f64,
    /// 99th percentile of the same.
    pub p99_ulp: f64,
    /// Largest absolute error against the reference (well-conditioned slots).
    pub max_abs: f64,
    /// Largest error against the reference relative to the slot's scale
    /// (the larger of |reference| and its output's largest |reference|),
    /// over well-conditioned slots of a normal f32 scale (relative error
    /// means nothing at 0).
    pub max_rel: f64,
    /// Largest distance from the Rust f32 result (GPU targets), over every
    /// slot, in ULP at the slot's scale ([`scaled_ulps`]).
    pub max_ulp_vs_cpu: Option<f64>,
    /// GPU targets: the expectation the results were held to, if any.
    pub expectation: Option<Agreement>,
    /// GPU targets: the largest distance from the CPU result as a share of
    /// the CPU's acceptance radius at the case (what [`Agreement::Share`]
    /// limits), over every slot.
    pub max_share_vs_cpu: Option<f64>,
    /// The bound that applies, as a formula ([`agaa_math::registry::Bound::describe`]).
    pub bound: String,
    /// Its ULP part.
    pub bound_ulp: f64,
    /// The largest share of its acceptance interval any well-conditioned
    /// slot uses ([`agaa_math::registry::Acceptance::share`]): ≤ 1 means
    /// every one is inside.
    pub bound_used: f64,
    /// Failing cases.
    pub failures: usize,
    /// The first few failures, fully described.
    pub examples: Vec<String>,
    /// Indices of the first failing cases (at most [`KEPT_FAILURES`]).
    pub failing_cases: Vec<usize>,
}

/// Failing cases kept per function and target for `failures.csv`.
pub const KEPT_FAILURES: usize = 64;

/// Failures described in full per function and target.
const DESCRIBED_FAILURES: usize = 5;

impl Stats {
    /// Whether no case failed.
    pub fn pass(&self) -> bool {
        self.failures == 0
    }
}

/// The distance from `want` to `got` in f32 ULP at `scale` or `want`,
/// whichever is larger: the unit the acceptance interval counts its k ULP
/// in ([`agaa_math::registry::Bound::accept`]), so that a component near 0
/// of a unit vector is measured against the vector, as its rounding is.
/// 0 when equal, +∞ when either is not finite (unless equal).
pub fn scaled_ulps(got: f64, want: f64, scale: f64) -> f64 {
    if got == want {
        0.0
    } else if got.is_finite() && want.is_finite() {
        (got - want).abs() / ulp_of(want.abs().max(scale))
    } else {
        f64::INFINITY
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

/// Compares `got` (from `target`) with the acceptance intervals of the
/// registry bound ([`Entry::hulls`], [`agaa_math::registry::Bound::accept`])
/// and with the robustness contract
/// ([`agaa_math::registry::contract_violation`]) at every case and, for
/// GPU targets, with `cpu`: held to `vs_cpu`, the target's expectation
/// ([`crate::expect`]), when it has one, else to the two intervals' radii
/// (the triangle inequality through the reference). `reference` is each
/// row's f64 reference (the hulls' centre).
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
    let (mut max_rel, mut max_abs, mut vs_cpu_max, mut share_vs_cpu_max) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut accurate, mut ill_conditioned, mut failures, mut bound_used) = (0usize, 0usize, 0usize, 0.0f64);
    let mut examples = Vec::new();
    let mut failing_cases = Vec::new();
    for (i, ((g_row, r_row), row)) in got.iter().zip(reference).zip(rows).enumerate() {
        let hulls = entry.hulls(row);
        let mut why = contract_violation(entry, row, g_row).map(|c| format!("robustness contract: {c}"));
        let mut ill = false;
        for (k, (&g, &r)) in g_row.iter().zip(r_row).enumerate() {
            let h = &hulls[k];
            debug_assert!(h.reference.to_bits() == r.to_bits() || (h.reference.is_nan() && r.is_nan()));
            let accept = b.accept(h, gpu);
            let u = scaled_ulps(g, r, h.scale);
            let mut slot_why = None;
            if accept.ill_conditioned {
                ill = true;
            } else {
                ulps.push(u);
                let err = if g == r { 0.0 } else { (g - r).abs() };
                max_abs = max_abs.max(err);
                let scale = r.abs().max(h.scale);
                if scale > f32::MIN_POSITIVE as f64 && scale.is_finite() {
                    max_rel = max_rel.max(err / scale);
                }
                bound_used = bound_used.max(accept.share(g));
                if !accept.accepts(g) {
                    slot_why = Some(format!(
                        "outside [{:e}, {:e}] ({}, hull [{:e}, {:e}])",
                        accept.lo,
                        accept.hi,
                        b.describe(gpu),
                        h.lo,
                        h.hi
                    ));
                }
            }
            let mut c_text = String::new();
            if let Some(c) = cpu.map(|c| c[i][k]) {
                let cpu_accept = b.accept(h, false);
                let uc = scaled_ulps(g, c, h.scale);
                let sc = if g == c { 0.0 } else { (g - c).abs() / cpu_accept.radius() };
                vs_cpu_max = vs_cpu_max.max(uc);
                share_vs_cpu_max = share_vs_cpu_max.max(sc);
                let agrees = match vs_cpu {
                    Some(a) => a.admits(uc, sc),
                    None => g == c || (g - c).abs() <= accept.radius() + cpu_accept.radius(),
                };
                if !agrees && slot_why.is_none() {
                    slot_why = Some(format!(
                        "{uc:.1} ULP and {sc:.2} of the CPU's radius from the CPU's {c:e}, expected {}",
                        vs_cpu.map_or("within both radii".into(), |a| a.to_string())
                    ));
                }
                c_text = format!(", cpu {c:e}");
            }
            if let Some(slot_why) = slot_why {
                why.get_or_insert(format!(
                    "{}: got {g:e} ({:#010x}){c_text}, ref {r:e} ({u:.1} ULP{}): {slot_why}",
                    names[k],
                    (g as f32).to_bits(),
                    if accept.ill_conditioned { ", ill-conditioned" } else { "" }
                ));
            }
        }
        match why {
            Some(why) => {
                failures += 1;
                if failing_cases.len() < KEPT_FAILURES {
                    failing_cases.push(i);
                }
                if examples.len() < DESCRIBED_FAILURES {
                    examples.push(format!(
                        "{} on {target}: case {i} [{}] {why} ({})",
                        entry.name,
                        describe_row(entry, row),
                        b.reason
                    ));
                }
            }
            None if ill => ill_conditioned += 1,
            None => accurate += 1,
        }
    }
    ulps.sort_by(f64::total_cmp);
    let max_ulp = ulps.last().copied().unwrap_or(0.0);
    let p99_ulp = if ulps.is_empty() { 0.0 } else { ulps[((ulps.len() - 1) as f64 * 0.99) as usize] };
    Stats {
        function: entry.name,
        target,
        cases: rows.len(),
        accurate,
        ill_conditioned,
        max_ulp,
        p99_ulp,
        max_abs,
        max_rel,
        max_ulp_vs_cpu: cpu.map(|_| vs_cpu_max),
        expectation: vs_cpu,
        max_share_vs_cpu: cpu.map(|_| share_vs_cpu_max),
        bound: b.describe(gpu),
        bound_ulp,
        bound_used,
        failures,
        examples,
        failing_cases,
    }
}
