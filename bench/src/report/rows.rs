//! What a report run measures: its options, each mode's timings and error
//! row, the error split per region, the validation view's rows, the
//! scaling fits and the lights-heavy variant, and the report they make.

use super::timings::Timings;
use crate::measure::ErrorSplit;
use agaa_wgpu::Mode;
use glam::Vec3;

/// What to measure.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// Image size of the main measurements.
    pub size: (u32, u32),
    /// Point lights of the main measurements.
    pub lights: usize,
    /// Timed runs per mode (after one warm-up run).
    pub runs: u32,
    /// Frames of the sub-pixel camera path for temporal instability.
    pub frames: u32,
    /// Sample counts of the mode grid.
    pub samples: Vec<u32>,
    /// Light counts of the lights scaling plot.
    pub light_counts: Vec<usize>,
    /// Sizes of the resolution scaling plot.
    pub sizes: Vec<(u32, u32)>,
    /// Scene seed.
    pub seed: u64,
    /// The scene of the main measurements, the default one where `None`
    /// (the validation view and the lights-heavy variant are the default
    /// scene's either way).
    pub scene: Option<crate::scene::Scene>,
}

impl ReportOptions {
    /// The scene of the main measurements.
    pub fn main_scene(&self) -> crate::scene::Scene {
        self.scene.clone().unwrap_or_else(|| crate::scene::Scene::default_scene(self.lights, self.seed))
    }

    /// The full report: 640×360, 64 lights, 10 runs, 8 path frames.
    pub fn full() -> ReportOptions {
        ReportOptions {
            size: (640, 360),
            lights: 64,
            runs: 10,
            frames: 8,
            samples: vec![1, 2, 4, 8, 16],
            light_counts: vec![1, 4, 16, 64, 256],
            sizes: vec![(320, 180), (640, 360), (960, 540)],
            seed: crate::scene::DEFAULT_SEED,
            scene: None,
        }
    }

    /// `--quick`: 160×90, 3 runs, 4 path frames, the small scaling grids.
    pub fn quick() -> ReportOptions {
        ReportOptions {
            size: (160, 90),
            lights: 64,
            runs: 3,
            frames: 4,
            samples: vec![1, 2, 4, 8, 16],
            light_counts: vec![1, 16, 64],
            sizes: vec![(96, 54), (160, 90), (240, 135)],
            seed: crate::scene::DEFAULT_SEED,
            scene: None,
        }
    }
}

/// One mode's measurements.
#[derive(Debug, Clone)]
pub struct ModeRow {
    /// The mode.
    pub mode: Mode,
    /// Whether the G-buffer was filled with the default sample-level
    /// pre-filter ([`Prefilter::DEFAULT`], the calibrated one) rather than
    /// the seed's ([`Prefilter::TALK`]).
    pub prefilter: bool,
    /// Its timings.
    pub time: Timings,
    /// Lighting evaluations per frame.
    pub points_lit: u64,
    /// Pixels lit once.
    pub pixels_lit_once: u64,
    /// Pixels a per-pixel rate lit sample by sample.
    pub pixels_per_sample: u64,
    /// FLIP mean against the ground truth.
    pub flip: f64,
    /// FLIP mean against the ground truth before 8-bit rounding
    /// ([`crate::measure::flip_unrounded`]).
    pub flip_float: f64,
    /// PSNR (dB) against the ground truth.
    pub psnr: f64,
    /// Flicker against the ground truth along the sub-pixel path ([`flicker`]).
    pub flicker: f64,
    /// The displayed image.
    pub display: Vec<Vec3>,
}

impl ModeRow {
    /// The mode's name, `-talkfilter` with the talk's sample-level filters.
    pub fn name(&self) -> String {
        if self.prefilter { self.mode.name() } else { format!("{}-talkfilter", self.mode.name()) }
    }
}

/// An AGAA mode's error split per crop.
#[derive(Debug, Clone)]
pub struct Decomposition {
    /// The AGAA mode's name.
    pub mode: String,
    /// Region name (`all`, `door`, ...) → the mean squared error split
    /// (which adds up), FLIP of the mode against the truth and FLIP of SSAA
    /// at the same N.
    pub regions: Vec<(String, ErrorSplit, f64, f64)>,
}

/// A mode measured on the validation view ([`Scene::validation`]).
#[derive(Debug, Clone)]
pub struct ValidationRow {
    /// The mode.
    pub mode: Mode,
    /// Shading ms, median.
    pub shading_ms: f64,
    /// FLIP against the validation view's truth: the whole image, the door, the pipe.
    pub flip: [f64; 3],
    /// FLIP of the whole image before 8-bit rounding.
    pub flip_float: f64,
    /// Flicker against its truth along the sub-pixel path.
    pub flicker: f64,
}

/// One method's scaling: name, points `(x, median shading ms)`, fitted `(intercept, slope)`.
pub type Fitted = (String, Vec<(f64, f64)>, (f64, f64));

/// A fitted scaling measurement.
#[derive(Debug, Clone)]
pub struct Scaling {
    /// What varies (`samples`, `lights`, `megapixels`).
    pub variable: &'static str,
    /// Per method.
    pub series: Vec<Fitted>,
}

/// The lights-heavy scene variant ([`Scene::lights_heavy`]): its tiles'
/// light counts and its modes' timings.
#[derive(Debug, Clone)]
pub struct Heavy {
    /// Point lights.
    pub lights: usize,
    /// Lights per tile as the lighting pass culls them: min, median, max.
    pub tile_lights: [u32; 3],
    /// Mode, timings, points lit.
    pub rows: Vec<(Mode, Timings, u64)>,
}

/// A crop region: name, and `(x, y, side)` in pixels (`None`: the whole image).
pub type Region = (String, Option<(u32, u32, u32)>);

/// Everything the report writes.
#[derive(Debug, Clone)]
pub struct Report {
    /// Options it ran with.
    pub options: ReportOptions,
    /// FLIP of the ground truth against its 1024-sample version.
    pub convergence: f64,
    /// One row per mode.
    pub rows: Vec<ModeRow>,
    /// Error decompositions of the AGAA modes.
    pub decompositions: Vec<Decomposition>,
    /// Scaling fits.
    pub scaling: Vec<Scaling>,
    /// The lights-heavy variant.
    pub heavy: Heavy,
    /// The validation view's modes.
    pub validation: Vec<ValidationRow>,
    /// The adapter's copy bandwidth (the roofline's).
    pub bandwidth: super::roofline::Bandwidth,
    /// The decode's and the clustering's ALU cost per evaluation.
    pub alu: super::alu::Alu,
    /// The headline modes on a second target, if one was measured.
    pub second: Option<super::second::SecondTarget>,
    /// The adapter, for the record.
    pub adapter: String,
}

impl Report {
    /// The row of `mode` with pre-filtering `on`.
    pub fn row(&self, mode: Mode, on: bool) -> Option<&ModeRow> {
        self.rows.iter().find(|r| r.mode == mode && r.prefilter == on)
    }

    /// The SSAA row a mode is compared with: the same N and pre-filtering,
    /// resolved in the lighting pass if the mode is, else per-sample colors.
    pub fn baseline(&self, row: &ModeRow) -> Option<&ModeRow> {
        self.row(row.mode.baseline(), row.prefilter)
    }

    /// The speed-up of a row's shading time over its SSAA baseline's.
    pub fn ratio(&self, row: &ModeRow) -> Option<f64> {
        self.baseline(row).map(|b| b.time.shading_ms[0] / row.time.shading_ms[0].max(1e-9))
    }

    /// The ideal speed-up of a row: its baseline's shading time over what
    /// that would be lighting only as many points as the row does,
    /// `T / (T − (1 − P/P_SSAA)·(L − U))`, with `T` SSAA's shading time, `L`
    /// and `U` its lighting pass lit and unlit, `P` points lit: the loading,
    /// merging and resolving of every sample stay, so this is the most
    /// lighting fewer points can buy on this device.
    pub fn ideal(&self, row: &ModeRow) -> Option<f64> {
        let b = self.baseline(row)?;
        let lighting = (b.time.light_ms[0] - b.time.unlit_ms).max(0.0);
        let saved = (1.0 - row.points_lit as f64 / b.points_lit.max(1) as f64) * lighting;
        Some(b.time.shading_ms[0] / (b.time.shading_ms[0] - saved).max(1e-9))
    }

    /// Samples lit by SSAA over points lit by the row: the ratio were
    /// lighting everything.
    pub fn points_ratio(&self, row: &ModeRow) -> f64 {
        let pixels = (self.options.size.0 * self.options.size.1) as f64;
        pixels * row.mode.samples as f64 / row.points_lit.max(1) as f64
    }
}
