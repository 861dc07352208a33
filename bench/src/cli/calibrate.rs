//! `agaa-bench calibrate`: the pre-filters' free parameters against the
//! ground truth, calibrated on one view and judged on another
//! ([`crate::calibrate`]); writes `calibration.md` and prints it.

use super::{Failure, GpuTarget, bad, environment, parse_size};
use crate::gpu::Gpu;
use crate::output::OutputDir;
use crate::scene::DEFAULT_LIGHTS;
use agaa_wgpu::Resolve;
use clap::Args;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `calibrate`.
#[derive(Args, Debug)]
pub struct CalibrateArgs {
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x360", value_parser = parse_size)]
    size: (u32, u32),
    /// Point lights (at most 256).
    #[arg(long, default_value_t = DEFAULT_LIGHTS)]
    lights: usize,
    /// Output folder (must not exist or be empty, unless --force).
    #[arg(long, default_value = "calibration")]
    out: PathBuf,
    /// Replace the output folder if it is not empty.
    #[arg(long)]
    force: bool,
    /// The device.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    target: GpuTarget,
    /// Resolve the truth and the modes linearly (`T(Σc/N)`) instead of the seed's tone-mapped `Σ T(c)/N`.
    #[arg(long)]
    linear: bool,
}

/// Runs `calibrate`.
pub fn run(args: CalibrateArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    if args.lights > agaa_wgpu::MAX_LIGHTS {
        return Err(bad(format!("--lights {}: at most {}", args.lights, agaa_wgpu::MAX_LIGHTS)));
    }
    super::check_samples(8, args.size)?;
    super::check_truth_budget(args.size)?;
    let dir = OutputDir::create(&args.out, args.force).map_err(bad)?;
    let start = Instant::now();
    let gpu = Gpu::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(200));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut progress = |step: &str| bar.set_message(step.to_string());
    let resolve = if args.linear { Resolve::Linear } else { Resolve::Tonemapped };
    let sweeps = crate::calibrate::calibrate(&gpu, args.size, args.lights, resolve, &mut progress)?;
    bar.finish_and_clear();
    let md = crate::calibrate::markdown(&sweeps, args.size, resolve);
    std::fs::write(dir.path("calibration.md"), &md)
        .map_err(|e| environment(format!("cannot write calibration.md: {e}")))?;
    super::device_ok(&gpu)?;
    let target = dir.commit().map_err(environment)?;
    let _ = write!(out, "{md}");
    let _ = writeln!(out, "written to {} ({:.0} s)", target.display(), start.elapsed().as_secs_f64());
    Ok(())
}
