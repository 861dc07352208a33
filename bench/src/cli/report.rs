//! `agaa-bench report`: speed against error for every mode, written to a
//! folder as `report.md`, `report.csv` and PNG plots.

use super::scene_args::SceneArgs;
use super::{Failure, GpuTarget, bad, environment};
use crate::gpu::Gpu;
use crate::harness::Harness;
use crate::output::OutputDir;
use crate::report::{ReportOptions, kernels, measure};
use crate::scene::DEFAULT_SEED;
use clap::Args;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// 160×90, 3 runs, small scaling grids: a check that everything is written, in about a minute.
    #[arg(long)]
    quick: bool,
    /// Also time every registry function and the lighting kernels on the GPU target.
    #[arg(long)]
    kernels: bool,
    /// Timed runs per mode (default 10, or 3 with --quick).
    #[arg(long)]
    runs: Option<u32>,
    /// Output folder (must not exist or be empty, unless --force).
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// Replace the output folder if it is not empty.
    #[arg(long)]
    force: bool,
    /// Seed of the scene.
    #[arg(long, value_parser = super::parse_seed, default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// The device.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    target: GpuTarget,
    /// The device the headline modes' stages and roofline are measured on too, in the same run (default: the other of vulkan and gl).
    #[arg(long, value_enum)]
    second_target: Option<SecondTargetArg>,
    /// The scene (`--scene`) and its camera, of the main measurements.
    #[command(flatten)]
    scene: SceneArgs,
}

/// The second target, on the command line.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum SecondTargetArg {
    /// wgpu's Vulkan backend.
    Vulkan,
    /// wgpu's GL backend.
    Gl,
    /// No second target.
    None,
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!("{cpu}, {cores} cores, {} {}", std::env::consts::OS, std::env::consts::ARCH)
}

fn commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown (not a git checkout)".into())
}

/// Runs `report`.
pub fn run(args: ReportArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let mut options = if args.quick { ReportOptions::quick() } else { ReportOptions::full() };
    if let Some(r) = args.runs {
        if r == 0 {
            return Err(bad("--runs must be at least 1"));
        }
        options.runs = r;
    }
    options.seed = args.seed;
    if args.scene.is_set() {
        options.scene = Some(args.scene.scene(options.lights, options.seed)?);
    }
    let dir = OutputDir::create(&args.out, args.force).map_err(bad)?;
    let start = Instant::now();
    let harness = Harness::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let gpu: &Gpu = harness.gpu();
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(200));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut progress = |step: &str| bar.set_message(step.to_string());
    let second = match args.second_target {
        Some(SecondTargetArg::None) => None,
        Some(SecondTargetArg::Vulkan) => Some(GpuTarget::Vulkan),
        Some(SecondTargetArg::Gl) => Some(GpuTarget::Gl),
        None if args.target == GpuTarget::Vulkan => Some(GpuTarget::Gl),
        None => Some(GpuTarget::Vulkan),
    };
    let second = second
        .map(|t| Gpu::open(t.target()).map_err(|e| environment(format!("{e} (or pass --second-target none)"))))
        .transpose()?;
    let mut report = measure(gpu, &options, &mut progress)?;
    if let Some(g) = &second {
        let _ = writeln!(log, "second adapter {}", g.describe());
        report.second = Some(crate::report::second::measure(g, &options, &mut progress)?);
        super::device_ok(g)?;
    }
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let mut md = report.markdown(&command, &machine(), &commit());
    if args.kernels {
        let cases = if args.quick { 1 << 14 } else { 1 << 18 };
        let mut k =
            kernels::measure(&harness, cases, options.runs.min(5), options.seed, &mut progress).map_err(environment)?;
        k.lighting = kernels::lighting(
            gpu,
            options.size,
            &options.light_counts,
            options.runs.div_ceil(2),
            options.seed,
            &mut progress,
        )
        .map_err(environment)?;
        md.push('\n');
        md.push_str(&k.markdown(&report.alu));
    }
    bar.finish_and_clear();
    let write = |name: &str, text: &str| {
        std::fs::write(dir.path(name), text).map_err(|e| environment(format!("cannot write {name}: {e}")))
    };
    write("report.md", &md)?;
    write("report.csv", &report.csv())?;
    report.pareto().map_err(environment)?.write_png(&dir.path("pareto.png")).map_err(environment)?;
    for (name, img) in report.scaling_plots().map_err(environment)? {
        img.write_png(&dir.path(&name)).map_err(environment)?;
    }
    super::device_ok(gpu)?;
    let target = dir.commit().map_err(environment)?;
    let _ = write!(out, "{}", report.headline_table());
    let _ = writeln!(
        out,
        "\n{} modes; report in {} ({:.0} s)",
        report.rows.len(),
        target.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
