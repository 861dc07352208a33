//! GPU kernel benchmarks (`report --kernels`): every registry function
//! timed over one large batch with GPU timestamps and checked on it against
//! its acceptance intervals (`agaa_bench::compare`), the lighting kernels per
//! sample and per aggregate against the light count with the lights in a
//! uniform or a storage buffer, and each faster variant paired with its
//! error against the exact one from the same inputs.

use crate::cases::random_rows;
use crate::compare::compare;
use crate::expect::expected;
use crate::gpu::Gpu;
use crate::harness::Harness;
use crate::pipeline::renderer::Renderer;
use crate::scene::Scene;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_math::registry::{Entry, find, registry};
use agaa_wgpu::LightBinding;
use agaa_wgpu::{Mode, Split};
use glam::{DVec3, Vec2};

/// One timed kernel.
#[derive(Debug, Clone)]
pub struct KernelRow {
    /// The function (WGSL name without the prefix) or variant.
    pub name: String,
    /// Cases per dispatch.
    pub cases: usize,
    /// Median GPU ms per dispatch.
    pub ms: f64,
    /// The largest share of its acceptance interval any well-conditioned
    /// slot of the batch uses (≤ 1: inside).
    pub bound_used: f64,
    /// Cases of the batch that are ill-conditioned (checked against the
    /// contract and the expectation only).
    pub ill_conditioned: usize,
    /// Cases of the batch that fail (outside an interval, the contract or
    /// the expectation).
    pub failures: usize,
}

impl KernelRow {
    /// Nanoseconds per case.
    pub fn ns_per_case(&self) -> f64 {
        1.0e6 * self.ms / self.cases.max(1) as f64
    }
}

/// A fast variant against the exact function on the same inputs.
#[derive(Debug, Clone)]
pub struct Pair {
    /// What is compared.
    pub what: String,
    /// The exact one's name and ns per case.
    pub exact: (String, f64),
    /// The fast one's name and ns per case.
    pub fast: (String, f64),
    /// Largest and mean relative error of the fast one against the exact one
    /// (or, for the NDF lobes, of each against the mixture's reference α²).
    pub error: String,
    /// The exact one's and the fast one's kernels in
    /// [`super::alu::ALU_VARIANTS`], which price them alone.
    pub alu: [&'static str; 2],
}

/// The lighting kernels: light-pass ms at each light count.
#[derive(Debug, Clone)]
pub struct LightKernel {
    /// `ssaa4` or `agaa4-sggx`, and the light binding.
    pub name: String,
    /// `(lights, ms)`.
    pub points: Vec<(u32, f64)>,
}

/// Everything `--kernels` measures.
#[derive(Debug, Clone, Default)]
pub struct Kernels {
    /// Every registry function.
    pub functions: Vec<KernelRow>,
    /// Variant pairs.
    pub pairs: Vec<Pair>,
    /// Lighting kernels.
    pub lighting: Vec<LightKernel>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

fn timed(h: &Harness, e: &Entry, rows: &[Vec<f64>], repeats: u32) -> Result<(f64, Vec<Vec<f64>>), String> {
    let (t, out) = h.time(&agaa_wgsl::library(), &e.wgsl_name(), rows, repeats).map_err(|err| err.to_string())?;
    Ok((median(t), out))
}

fn relative(got: &[Vec<f64>], want: &[Vec<f64>]) -> (f64, f64) {
    let mut worst = 0.0f64;
    let mut sum = 0.0;
    let mut n = 0usize;
    for (g, w) in got.iter().zip(want) {
        for (a, b) in g.iter().zip(w) {
            if b.abs() > 1e-12 {
                let r = (a - b).abs() / b.abs();
                worst = worst.max(r);
                sum += r;
                n += 1;
            }
        }
    }
    (worst, sum / n.max(1) as f64)
}

/// Runs the kernel benchmarks on `harness`'s device.
pub fn measure(
    harness: &Harness,
    cases: usize,
    repeats: u32,
    seed: u64,
    progress: &mut dyn FnMut(&str),
) -> Result<Kernels, String> {
    let mut out = Kernels::default();
    for e in registry() {
        progress(e.name);
        let rows = random_rows(e, cases, seed);
        let (ms, got) = timed(harness, e, &rows, repeats)?;
        let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
        let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
        let gpu = harness.gpu();
        let vs_cpu = expected(e.name, gpu.target, &gpu.info.name);
        let s = compare(e, gpu.target, &rows, &got, &reference, Some(&cpu), vs_cpu);
        out.functions.push(KernelRow {
            name: e.name.to_string(),
            cases,
            ms,
            bound_used: s.bound_used,
            ill_conditioned: s.ill_conditioned,
            failures: s.failures,
        });
    }
    let ns = |name: &str, out: &Kernels| out.functions.iter().find(|k| k.name == name).map_or(0.0, |k| k.ns_per_case());
    // Vis_Smith against UE4's joint approximation, on the same inputs.
    const GRAZING: f64 = 0.01;
    let exact = find("vis_smith").ok_or("no vis_smith")?;
    let approx = find("vis_smith_joint_approx").ok_or("no vis_smith_joint_approx")?;
    // Away from grazing: as n·v, n·l → 0 the joint form grows as
    // 1/(n·v·α + n·l·α) while the separable one stays below 1/α², so their
    // ratio is unbounded there, and the comparison says nothing.
    let rows: Vec<Vec<f64>> =
        random_rows(exact, cases, seed).into_iter().filter(|r| r[1] >= GRAZING && r[2] >= GRAZING).collect();
    let want: Vec<Vec<f64>> = rows.iter().map(|r| (exact.reference)(r)).collect();
    let (_, got) = timed(harness, approx, &rows, 1)?;
    let (worst, mean) = relative(&got, &want);
    out.pairs.push(Pair {
        what: "Smith visibility".into(),
        exact: ("vis_smith".into(), ns("vis_smith", &out)),
        fast: ("vis_smith_joint_approx".into(), ns("vis_smith_joint_approx", &out)),
        error: format!("relative to vis_smith at n·v, n·l ≥ {GRAZING}: max {worst:.3}, mean {mean:.4}"),
        alu: ["alu_vis_smith", "alu_vis_smith_joint_approx"],
    });
    // pow(x, 5) against pow5, against x⁵ in f64.
    let pow5 = find("pow5").ok_or("no pow5")?;
    let rows = random_rows(pow5, cases, seed);
    let want: Vec<Vec<f64>> = rows.iter().map(|r| vec![(r[0] as f32 as f64).powi(5)]).collect();
    let library = agaa_wgsl::library()
        .with("pow_builtin.wgsl", "fn agaa_pow_builtin5(x: f32) -> f32 {\n    return pow(x, 5.0);\n}\n");
    let (module, _) = agaa_wgsl::validate(&library).map_err(|e| e.to_string())?;
    let wrapper = agaa_wgsl::wrapper::compute_wrapper(&module, "agaa_pow_builtin5")?;
    let (t, got_pow) = harness.time_wrapper(&library, wrapper, &rows, repeats).map_err(|e| e.to_string())?;
    let (_, got_pow5) = timed(harness, pow5, &rows, 1)?;
    let (w_pow, m_pow) = relative(&got_pow, &want);
    let (w_5, m_5) = relative(&got_pow5, &want);
    out.pairs.push(Pair {
        what: "x⁵".into(),
        exact: ("pow5 (3 multiplies)".into(), ns("pow5", &out)),
        fast: ("pow(x, 5.0)".into(), 1.0e6 * median(t) / cases as f64),
        error: format!(
            "relative to x⁵ in f64: pow5 max {w_5:.1e} mean {m_5:.1e}; pow max {w_pow:.1e} mean {m_pow:.1e}"
        ),
        alu: ["alu_pow5", "alu_pow_builtin"],
    });
    // The two NDF lobes of an aggregate, against the mixture's reference α².
    let (toksvig_rows, sggx_rows, reference) = lobe_cases(cases, seed);
    let tok = find("aggregate_lobe_toksvig").ok_or("no toksvig lobe")?;
    let sg = find("aggregate_lobe_sggx").ok_or("no sggx lobe")?;
    let (t_tok, got_tok) = timed(harness, tok, &toksvig_rows, repeats)?;
    let (t_sg, got_sg) = timed(harness, sg, &sggx_rows, repeats)?;
    let err = |got: &[Vec<f64>]| {
        let r: Vec<f64> = got.iter().zip(&reference).map(|(g, r)| (g[3] / r - 1.0).abs()).collect();
        (r.iter().copied().fold(0.0, f64::max), r.iter().sum::<f64>() / r.len().max(1) as f64)
    };
    let ((wt, mt), (ws, msg)) = (err(&got_tok), err(&got_sg));
    out.pairs.push(Pair {
        what: "aggregate NDF (k ≤ 16 normals within 20°)".into(),
        exact: ("aggregate_lobe_sggx".into(), 1.0e6 * t_sg / cases as f64),
        fast: ("aggregate_lobe_toksvig".into(), 1.0e6 * t_tok / cases as f64),
        error: format!("α² relative to the mixture's slope variance: SGGX max {ws:.3} mean {msg:.4}; Toksvig max {wt:.3} mean {mt:.4}"),
        alu: ["alu_lobe_sggx", "alu_lobe_toksvig"],
    });
    Ok(out)
}

/// Random aggregates of 2–16 normals within 20° of an axis: the Toksvig
/// lobe's inputs, the SGGX lobe's, and the mixture's reference α² (the
/// Beckmann-proxy second moment of slopes about the mean normal).
fn lobe_cases(cases: usize, seed: u64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>) {
    let mut x = seed | 1;
    let mut unit = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut t, mut s, mut r) = (Vec::with_capacity(cases), Vec::with_capacity(cases), Vec::with_capacity(cases));
    for _ in 0..cases {
        let z = 0.3 + 0.7 * unit();
        let phi = std::f64::consts::TAU * unit();
        let axis = DVec3::new((1.0 - z * z).sqrt() * phi.cos(), (1.0 - z * z).sqrt() * phi.sin(), z);
        let (e1, e2) = (axis.any_orthonormal_vector(), axis.cross(axis.any_orthonormal_vector()));
        let k = 2 + (unit() * 15.0) as usize;
        let mut normals = Vec::new();
        let mut a2 = Vec::new();
        for _ in 0..k {
            let theta = 20f64.to_radians() * unit().sqrt();
            let p = std::f64::consts::TAU * unit();
            normals.push((axis * theta.cos() + (e1 * p.cos() + e2 * p.sin()) * theta.sin()).normalize());
            a2.push((1.0e-4f64.ln() + (0.1f64.ln() - 1.0e-4f64.ln()) * unit()).exp());
        }
        let kf = k as f64;
        let mean = normals.iter().sum::<DVec3>() / kf;
        let mean_a2 = a2.iter().sum::<f64>() / kf;
        let nbar = mean.normalize();
        let (t1, t2) = (nbar.any_orthonormal_vector(), nbar.cross(nbar.any_orthonormal_vector()));
        let moment: f64 =
            normals.iter().map(|n| ((n.dot(t1) / n.dot(nbar)).powi(2) + (n.dot(t2) / n.dot(nbar)).powi(2)) / kf).sum();
        r.push(mean_a2 + moment);
        // Inputs as f32, as the GPU sees them.
        let f = |v: f64| v as f32 as f64;
        t.push(vec![f(mean.x), f(mean.y), f(mean.z), f(mean_a2)]);
        let mut sd = DVec3::ZERO;
        let mut so = DVec3::ZERO;
        for (n, a) in normals.iter().zip(&a2) {
            sd += (DVec3::splat(*a) + *n * *n * (1.0 - a)) / kf;
            so += DVec3::new(n.x * n.y, n.x * n.z, n.y * n.z) * (1.0 - a) / kf;
        }
        s.push(vec![f(sd.x), f(sd.y), f(sd.z), f(so.x), f(so.y), f(so.z), f(mean.x), f(mean.y), f(mean.z), f(mean_a2)]);
    }
    (t, s, r)
}

/// The lighting kernels: SSAA 4× (per sample) and AGAA 4× SGGX (per
/// aggregate) light-pass ms against the light count, lights in a uniform and
/// in a storage buffer.
pub fn lighting(
    gpu: &Gpu,
    size: (u32, u32),
    counts: &[usize],
    runs: u32,
    seed: u64,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<LightKernel>, String> {
    let most = counts.iter().copied().max().unwrap_or(1).min(agaa_wgpu::MAX_LIGHTS);
    let scene = Scene::default_scene(most, seed);
    let mut out = Vec::new();
    for binding in [LightBinding::Uniform, LightBinding::Storage] {
        let mut p = Renderer::with_light_binding(gpu, &scene, size.0, size.1, binding).map_err(|e| e.to_string())?;
        for mode in [Mode::ssaa(4), Mode::agaa(4, NdfMode::Sggx, Split::Distance)] {
            let mut points = Vec::new();
            for &k in counts {
                let k = p.use_lights(k);
                progress(&format!("{} {binding:?} {k} lights", mode.name()));
                let t: Vec<f64> = (0..runs.max(1))
                    .map(|_| p.render(gpu, mode, Prefilter::TALK, Vec2::ZERO).map(|f| f.ms("light")))
                    .collect::<Result<_, _>>()
                    .map_err(|e| e.to_string())?;
                points.push((k, median(t)));
            }
            out.push(LightKernel { name: format!("{} ({binding:?} lights)", mode.name()).to_lowercase(), points });
        }
    }
    Ok(out)
}

impl Kernels {
    /// The kernel tables in Markdown, the pairs priced alone by `alu`.
    pub fn markdown(&self, alu: &super::alu::Alu) -> String {
        let mut s = String::from(
            "## Kernels\n\nEvery registry function over one batch on the GPU target (median of the wall clock from each dispatch's submission to its completion), so a case's time is mostly the harness's own storage traffic (its inputs and outputs, tens of bytes a case, at the copy kernel's few GB/s; the roofline's *Per-sample ALU* prices functions alone), checked on that batch against its acceptance intervals: the largest share of the per-case interval a well-conditioned case uses (≤ 100%: inside), the cases too ill-conditioned for an interval to mean anything (checked against the robustness contract and the expectation against the Rust result only) and the failures.\n\n| function | cases | ms | ns/case | bound used | ill-conditioned | failures |\n|---|---:|---:|---:|---:|---:|---:|\n",
        );
        for k in &self.functions {
            s.push_str(&format!(
                "| {} | {} | {:.3} | {:.2} | {:.0}% | {} | {} |\n",
                k.name,
                k.cases,
                k.ms,
                k.ns_per_case(),
                100.0 * k.bound_used,
                k.ill_conditioned,
                k.failures
            ));
        }
        s.push_str(
            "\n### Faster variants against the exact ones\n\nEach pair's ns per case in the batch above (mostly the harness's traffic), \
             and alone, as the roofline's *Per-sample ALU* prices functions (inputs built in registers, their baseline taken off); \
             *fast / exact* is the ratio alone.\n\n\
             | what | exact (ns/case; alone) | fast (ns/case; alone) | fast / exact | error |\n|---|---|---|---:|---|\n",
        );
        // A figure at or below zero is the baseline's noise: nothing measured.
        let alone = |v: Option<f64>| match v {
            Some(v) if v > 0.0 => format!("{v:.3}"),
            Some(_) => "below resolution".to_string(),
            None => "unmeasured".to_string(),
        };
        for p in &self.pairs {
            let [exact, fast] = p.alu.map(|k| alu.variant_ns(k));
            let ratio = exact.zip(fast).filter(|(e, f)| *e > 0.0 && *f > 0.0);
            let ratio = ratio.map_or("–".to_string(), |(e, f)| format!("{:.2}", f / e));
            s.push_str(&format!(
                "| {} | {} ({:.2}; {}) | {} ({:.2}; {}) | {ratio} | {} |\n",
                p.what,
                p.exact.0,
                p.exact.1,
                alone(exact),
                p.fast.0,
                p.fast.1,
                alone(fast),
                p.error
            ));
        }
        s.push_str("\n### Lighting kernels (light-pass ms)\n\n| kernel |");
        let counts: Vec<u32> = self.lighting.first().map_or(Vec::new(), |l| l.points.iter().map(|p| p.0).collect());
        for c in &counts {
            s.push_str(&format!(" {c} lights |"));
        }
        s.push_str(&format!("\n|---|{}\n", "---:|".repeat(counts.len())));
        for l in &self.lighting {
            s.push_str(&format!("| {} |", l.name));
            for (_, ms) in &l.points {
                s.push_str(&format!(" {ms:.1} |"));
            }
            s.push('\n');
        }
        s
    }
}
