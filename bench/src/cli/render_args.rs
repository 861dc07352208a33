//! `render`'s command line: its arguments, their checks, and the modes
//! they name.

use super::scene_args::SceneArgs;
use super::{Failure, GpuTarget, PrefilterArg, bad, check_samples, parse_size};
use crate::scene::{DEFAULT_LIGHTS, DEFAULT_SEED};
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::{Mode, Output, Split};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// An anti-aliasing method on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Supersampling: every sample lit.
    Ssaa,
    /// Aggregate G-buffer anti-aliasing at the default per-pixel rate: at most two aggregates lit per pixel, the pixels whose predicted aggregation error (the specular their normals' spread moves, for the lights that reach them) is above 0.00003 lit sample by sample (with --output aggregates, whose two colors per pixel cannot hold those, as agaa-aggregated).
    Agaa,
    /// Aggregate G-buffer anti-aliasing as the seed builds it: every pixel lit as its aggregates (at most two).
    AgaaAggregated,
}

/// How AGAA builds each aggregate's normal distribution.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum NdfArg {
    /// Mean normal and mean α², unfiltered.
    None,
    /// α² widened by the mean normal's length.
    Toksvig,
    /// The samples' mean SGGX matrix, read back as an isotropic lobe.
    Sggx,
    /// The samples' mean SGGX matrix, shaded with its anisotropy.
    SggxAniso,
}

impl NdfArg {
    pub(crate) fn mode(self) -> NdfMode {
        match self {
            NdfArg::None => NdfMode::None,
            NdfArg::Toksvig => NdfMode::Toksvig,
            NdfArg::Sggx => NdfMode::Sggx,
            NdfArg::SggxAniso => NdfMode::SggxAniso,
        }
    }
}

/// When AGAA splits a pixel into two aggregates, on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum SplitArg {
    /// A fixed two aggregates (the I3D paper's).
    Fixed,
    /// When the clustering's seeds are farther apart than the distance threshold.
    Distance,
    /// When the seeds' depths differ by 1% or their normals by more than a lobe width.
    Lobe,
}

impl SplitArg {
    pub(crate) fn split(self) -> Split {
        match self {
            SplitArg::Fixed => Split::Fixed,
            SplitArg::Distance => Split::Distance,
            SplitArg::Lobe => Split::Lobe,
        }
    }
}

/// What the lighting pass writes, on the command line (`agaa_wgpu::Output`).
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputArg {
    /// The per-sample colors.
    Samples,
    /// AGAA's two lit colors per pixel, then a merge pass.
    Aggregates,
    /// The resolved image.
    Resolved,
}

impl OutputArg {
    /// AGAA's output.
    fn agaa(self) -> Output {
        match self {
            OutputArg::Samples => Output::Samples,
            OutputArg::Aggregates => Output::Aggregates,
            OutputArg::Resolved => Output::Resolved,
        }
    }

    /// SSAA's: it has no aggregates, so their layout is its per-sample colors.
    fn ssaa(self) -> Output {
        match self {
            OutputArg::Aggregates => Output::Samples,
            other => other.agaa(),
        }
    }
}

/// Arguments of `render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Image size, WIDTHxHEIGHT (at most 4096 per side; a frame, the ground truth's 8-sample batches included, at most 1 GiB of device memory: 36 B per sample, the G-buffer's 32 of them twice at one sample, and 28 B per pixel).
    #[arg(long, default_value = "640x360", value_parser = parse_size)]
    pub(super) size: (u32, u32),
    /// Sample counts to render each method at (comma-separated: 1, 2, 4, 8, 16).
    #[arg(long, value_delimiter = ',', default_values_t = [4, 8])]
    pub(super) samples: Vec<u32>,
    /// Methods (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [MethodArg::Ssaa, MethodArg::AgaaAggregated, MethodArg::Agaa])]
    pub(super) modes: Vec<MethodArg>,
    /// AGAA's normal distribution per aggregate.
    #[arg(long, value_enum, default_value_t = NdfArg::Sggx)]
    pub(super) ndf: NdfArg,
    /// When AGAA lights a pixel as two aggregates: always (the I3D paper's), or adaptively by distance or by lobe width.
    #[arg(long, value_enum, default_value_t = SplitArg::Lobe)]
    pub(super) split: SplitArg,
    /// What the lighting pass writes: the per-sample colors, a resolve pass after; AGAA's two lit colors per pixel, a merge pass and the resolve after (the talk's layout; SSAA writes the per-sample colors); or the resolved image (no per-sample color buffer, for pipelines with no sample-rate post-processing).
    #[arg(long, value_enum, default_value_t = OutputArg::Samples)]
    pub(super) output: OutputArg,
    /// AGAA also at each of these per-pixel rate thresholds (comma-separated, each finite and ≥ 0): the pixels whose predicted aggregation error is above it lit sample by sample, the rest as their aggregates; writes each one's rate map (white: lit sample by sample). Needs --output samples or resolved.
    #[arg(long, value_delimiter = ',')]
    pub(super) rates: Vec<f32>,
    /// Point lights (at most 256).
    #[arg(long, default_value_t = DEFAULT_LIGHTS)]
    pub(super) lights: usize,
    /// The G-buffer's sample-level pre-filter.
    #[arg(long, value_enum, default_value_t = PrefilterArg::Calibrated)]
    pub(super) prefilter: PrefilterArg,
    /// Frames along the sub-pixel camera path (0: a still frame only); writes them and a temporal-instability figure.
    #[arg(long, default_value_t = 0)]
    pub(super) frames: u32,
    /// Timed runs per mode, after one warm-up run each; the table gives the median times.
    #[arg(long, default_value_t = 3)]
    pub(super) runs: u32,
    /// Output folder (must not exist or be empty, unless --force).
    #[arg(long, default_value = "out")]
    pub(super) out: PathBuf,
    /// Replace the output folder if it is not empty.
    #[arg(long)]
    pub(super) force: bool,
    /// Seed of the scene (lights, bump phases, reference pattern).
    #[arg(long, value_parser = super::parse_seed, default_value_t = DEFAULT_SEED)]
    pub(super) seed: u64,
    /// The device.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    pub(super) target: GpuTarget,
    /// The scene (`--scene`) and its camera.
    #[command(flatten)]
    pub(super) scene: SceneArgs,
}

impl RenderArgs {
    /// The arguments' own checks, before anything is opened or written.
    pub(super) fn check(&self) -> Result<(), Failure> {
        if self.samples.is_empty() || self.modes.is_empty() {
            return Err(bad("--samples and --modes need at least one value"));
        }
        for &n in &self.samples {
            check_samples(n, self.size)?;
        }
        super::check_truth_budget(self.size)?;
        if self.lights > agaa_wgpu::MAX_LIGHTS {
            return Err(bad(format!(
                "--lights {}: at most {} (the light uniform's capacity)",
                self.lights,
                agaa_wgpu::MAX_LIGHTS
            )));
        }
        if self.runs == 0 {
            return Err(bad("--runs must be at least 1"));
        }
        if self.frames > 64 {
            return Err(bad(format!("--frames {}: at most 64 frames along the sub-pixel path", self.frames)));
        }
        if let Some(t) = self.rates.iter().find(|t| !t.is_finite() || **t < 0.0) {
            return Err(bad(format!("--rates {t}: a threshold is finite and at least 0")));
        }
        if !self.rates.is_empty() && self.output == OutputArg::Aggregates {
            return Err(bad(
                "--rates lights pixels sample by sample, which the seed's two colors per pixel cannot hold: it needs \
                 --output samples or resolved",
            ));
        }
        Ok(())
    }

    /// The modes to render, in order, each once: per sample count, the
    /// methods, and AGAA at each rate threshold.
    pub(super) fn modes(&self) -> Vec<Mode> {
        let mut modes: Vec<Mode> = Vec::new();
        for &n in &self.samples {
            let aggregated = Mode::agaa(n, self.ndf.mode(), self.split.split()).with_output(self.output.agaa());
            let rated = if self.output == OutputArg::Aggregates {
                aggregated
            } else {
                Mode { rate: agaa_wgpu::DEFAULT_RATE, ..aggregated }
            };
            for &m in &self.modes {
                let mode = match m {
                    MethodArg::Ssaa => Mode::ssaa(n).with_output(self.output.ssaa()),
                    MethodArg::Agaa => rated,
                    MethodArg::AgaaAggregated => aggregated,
                };
                let rates = self.rates.iter().map(|&t| aggregated.with_rate(t));
                let with_rates =
                    if m == MethodArg::Ssaa { vec![mode] } else { std::iter::once(mode).chain(rates).collect() };
                for mode in with_rates {
                    if !modes.contains(&mode) {
                        modes.push(mode);
                    }
                }
            }
        }
        modes
    }
}
