//! The `agaa-bench` command line: one file per command.

mod calibrate;
mod diff;
mod eval;
mod fuzz;
mod gbuffer;
mod lobes;
mod render;
mod render_args;
mod report;
mod scene_args;
mod sheet;
mod wgsl;

use clap::{Parser, Subcommand, ValueEnum};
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
    /// Hostile and random inputs for every function on the CPU: no panic, no NaN from finite input.
    Fuzz(fuzz::FuzzArgs),
    /// Fill the supersampled G-buffer of the default scene and write one PNG per attribute.
    Gbuffer(gbuffer::GbufferArgs),
    /// Render the default scene's ground truth, SSAA and AGAA: pictures, FLIP maps, the table.
    Render(render_args::RenderArgs),
    /// Speed against error for every mode: report.md, report.csv and plots.
    Report(report::ReportArgs),
    /// The pre-filters' parameters against the ground truth, on a calibration and a validation view.
    Calibrate(calibrate::CalibrateArgs),
    /// Write the WGSL library as plain WGSL, naga_oil modules or WESL modules into a directory.
    Wgsl(wgsl::WgslArgs),
    /// How well each aggregate's lobe stands for its samples: linear radiance, per term, per crop, per NDF mode.
    Lobes(lobes::LobesArgs),
}

/// A GPU target of the pipeline commands.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum GpuTarget {
    /// wgpu's Vulkan backend (Mesa lavapipe here).
    Vulkan,
    /// wgpu's GL backend (Mesa llvmpipe here).
    Gl,
}

impl GpuTarget {
    /// The harness's target.
    pub fn target(self) -> crate::target::Target {
        match self {
            GpuTarget::Vulkan => crate::target::Target::Vulkan,
            GpuTarget::Gl => crate::target::Target::Gl,
        }
    }
}

/// The sample-level pre-filter of the G-buffer fill, on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum PrefilterArg {
    /// What `agaa-bench calibrate` chose against the ground truth: no Toksvig, no Kaplanyan, the normal map's finest level.
    Calibrated,
    /// The talk's: Toksvig from the normal map's mips, Kaplanyan (boost 2, footprint 0.3).
    Talk,
    /// No Toksvig, no Kaplanyan, the normal map's mips (the seed's "G-buffer NDF pre-filtering OFF").
    Off,
    /// The talk's Toksvig alone, from the normal map's mips.
    Toksvig,
    /// The talk's Kaplanyan alone, the normal map's mips.
    Kaplanyan,
}

impl PrefilterArg {
    /// The pre-filter.
    pub fn prefilter(self) -> crate::scene::raycast::Prefilter {
        use crate::scene::raycast::Prefilter;
        match self {
            PrefilterArg::Calibrated => Prefilter::DEFAULT,
            PrefilterArg::Talk => Prefilter::TALK,
            PrefilterArg::Off => Prefilter::OFF,
            PrefilterArg::Toksvig => Prefilter { kaplanyan: false, ..Prefilter::TALK },
            PrefilterArg::Kaplanyan => Prefilter { toksvig: false, ..Prefilter::TALK },
        }
    }

    /// How a summary line names it.
    pub fn describe(self) -> &'static str {
        match self {
            PrefilterArg::Calibrated => "sample-level pre-filter as calibrated (none, finest normal-map level)",
            PrefilterArg::Talk => "the seed's Toksvig and Kaplanyan",
            PrefilterArg::Off => "pre-filtering off",
            PrefilterArg::Toksvig => "the seed's Toksvig alone",
            PrefilterArg::Kaplanyan => "the seed's Kaplanyan alone",
        }
    }
}

/// Largest image side the pipeline commands accept: 4096. The G-buffer
/// and every per-sample buffer live in system memory on a CPU adapter, and
/// [`MAX_FRAME_BYTES`] bounds them; 4096 is also every adapter's minimum
/// texture size.
pub const MAX_SIDE: u32 = 4096;
/// Largest frame ([`frame_bytes`]) the pipeline commands allocate: 1 GiB.
/// On a CPU adapter the frame lives in system memory beside the command's
/// host copies of it (read-backs, display images, the FLIP maps), so a
/// command stays within a few GiB on a small machine.
pub const MAX_FRAME_BYTES: u64 = 1 << 30;

/// Parses `WxH`.
pub(crate) fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X', '×'])
        .ok_or_else(|| format!("`{s}` is not a size: write WIDTHxHEIGHT, e.g. 640x360"))?;
    let side =
        |v: &str| v.trim().parse::<u32>().map_err(|_| format!("`{s}` is not a size: `{v}` is not a whole number"));
    let (w, h) = (side(w)?, side(h)?);
    if w == 0 || h == 0 {
        return Err(format!("`{s}`: width and height must be at least 1"));
    }
    if w > MAX_SIDE || h > MAX_SIDE {
        return Err(format!(
            "`{s}`: at most {MAX_SIDE} pixels per side (the G-buffer and per-sample buffers live in system memory on a CPU adapter)"
        ));
    }
    Ok((w, h))
}

/// Parses `X,Y,Z`: three finite numbers.
pub(crate) fn parse_vec3(s: &str) -> Result<glam::Vec3, String> {
    let v: Vec<f32> = s
        .split(',')
        .map(|c| c.trim().parse::<f32>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(|| format!("`{s}` is not a point: write X,Y,Z, three finite numbers"))?;
    match v[..] {
        [x, y, z] => Ok(glam::Vec3::new(x, y, z)),
        _ => Err(format!("`{s}` is not a point: write X,Y,Z, three numbers")),
    }
}

/// Parses a vertical field of view in degrees, in (0, 180).
pub(crate) fn parse_fov(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(v) if v > 0.0 && v < 180.0 => Ok(v),
        _ => Err(format!("`{s}` is not a field of view: degrees, more than 0 and less than 180")),
    }
}

/// Checks a sample count against the supported set and a frame of it
/// against [`MAX_FRAME_BYTES`].
pub(crate) fn check_samples(samples: u32, size: (u32, u32)) -> Result<(), Failure> {
    if !agaa_wgpu::STANDARD_COUNTS.contains(&samples) {
        return Err(bad(format!(
            "--samples {samples}: supported sample counts are 1, 2, 4, 8, 16 (the D3D standard patterns)"
        )));
    }
    check_budget(&format!("{samples} samples"), samples, size)
}

/// Checks that a frame of `layers` samples per pixel (`what`) fits
/// [`MAX_FRAME_BYTES`].
pub(crate) fn check_budget(what: &str, layers: u32, size: (u32, u32)) -> Result<(), Failure> {
    let bytes = frame_bytes(size.0, size.1, layers);
    if bytes > MAX_FRAME_BYTES {
        return Err(bad(format!(
            "{}x{} at {what} needs {} MiB of device memory; the limit is {} MiB: lower --size or --samples",
            size.0,
            size.1,
            bytes.div_ceil(1 << 20),
            MAX_FRAME_BYTES >> 20
        )));
    }
    Ok(())
}

/// Checks the ground truth's batches (`SUPERSAMPLE_BATCH` samples per
/// pass) against [`MAX_FRAME_BYTES`]: every command that computes a truth
/// allocates one.
pub(crate) fn check_truth_budget(size: (u32, u32)) -> Result<(), Failure> {
    let batch = crate::pipeline::reference::SUPERSAMPLE_BATCH;
    check_budget(&format!("the ground truth's batches of {batch} samples"), batch, size)
}

pub(crate) use crate::cases::parse_seed;
use agaa_wgpu::frame_bytes;

/// A command's failure: the message and the exit code.
#[derive(Debug)]
pub struct Failure {
    /// What went wrong, for stderr.
    pub message: String,
    /// 1 when the comparison ran and found errors beyond a bound, 2 for bad
    /// input, 3 when the environment failed (no adapter, a device error, I/O).
    pub code: i32,
}

pub(crate) fn bad(message: impl Into<String>) -> Failure {
    Failure { message: message.into(), code: 2 }
}

pub(crate) fn environment(message: impl Into<String>) -> Failure {
    Failure { message: message.into(), code: 3 }
}

/// A pipeline's failure as the command's: a request beyond the device's or
/// the library's limits is bad input (exit 2), with what to change where a
/// smaller frame would fit; anything else the environment's (exit 3).
impl From<agaa_wgpu::Error> for Failure {
    fn from(e: agaa_wgpu::Error) -> Failure {
        use agaa_wgpu::Error;
        match e {
            Error::BufferTooLarge { .. } | Error::TextureTooLarge { .. } | Error::OutOfMemory { .. } => {
                bad(format!("{e}: lower --size or --samples"))
            }
            Error::BadInput(_) => bad(e.to_string()),
            _ => environment(e.to_string()),
        }
    }
}

/// The first device error no error scope caught during the command, as
/// its failure (exit 3), checked before the command commits its output.
pub(crate) fn device_ok(gpu: &crate::gpu::Gpu) -> Result<(), Failure> {
    gpu.uncaptured().map_or(Ok(()), |e| Err(environment(format!("{}: device error: {e}", gpu.target))))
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
        Command::Fuzz(args) => fuzz::run(args, out, log),
        Command::Gbuffer(args) => gbuffer::run(args, out, log),
        Command::Render(args) => render::run(args, out, log),
        Command::Report(args) => report::run(args, out, log),
        Command::Calibrate(args) => calibrate::run(args, out, log),
        Command::Wgsl(args) => wgsl::run(args, out, log),
        Command::Lobes(args) => lobes::run(args, out, log),
    }
}
