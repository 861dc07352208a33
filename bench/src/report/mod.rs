//! `agaa-bench report`: speed against error for every mode, measured side
//! by side in one run, counted whole: a mode's *shading* time is every pass
//! after the G-buffer fill (AGAA's clustering and merge are in its lighting
//! pass, or its merge is a pass of its own), per pass in a stage table.
//!
//! Timing: GPU timestamps per pass (on a CPU device they measure CPU time
//! and carry the machine's noise), the median of `runs` runs after a
//! warm-up, modes interleaved (ABAB…) so drift spreads evenly, the spread
//! given as the interquartile range. Each mode's lighting pass is also timed
//! *unlit* (its lighting compiled out, everything it loads and builds kept):
//! what the mode costs before any light, from which the *ideal* ratio is
//! the best that lighting fewer points can give on this device. Error: FLIP
//! and PSNR of the displayed image against the 64-sample reference
//! ([`crate::measure`]); the error split, the scaling fits and a
//! lights-heavy scene variant follow.

pub mod figures;
pub mod kernels;
pub mod markdown;
pub mod plot;

use crate::gpu::Gpu;
use crate::measure::{display, flip, psnr, temporal_std};
use crate::pipeline::PipelineError;
use crate::pipeline::check::{TwinInputs, tile_light_counts};
use crate::pipeline::frame::{Frame, Pipeline};
use crate::pipeline::mode::{Mode, Output};
use crate::scene::Scene;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use glam::{Vec2, Vec3};
use plot::fit_line;
use std::collections::BTreeMap;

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
}

impl ReportOptions {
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
        }
    }
}

/// Median, first and third quartile of `v` (zeros when empty).
pub fn quartiles(mut v: Vec<f64>) -> [f64; 3] {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| if v.is_empty() { 0.0 } else { v[((v.len() - 1) as f64 * q).round() as usize] };
    [at(0.5), at(0.25), at(0.75)]
}

/// One mode's timings: per pass and whole, over the timed runs.
#[derive(Debug, Clone, Default)]
pub struct Timings {
    /// Median ms per pass (`fill`, `light`, `merge`, `resolve`).
    pub pass_ms: BTreeMap<&'static str, f64>,
    /// Shading ms (every pass after the fill): median, first and third quartile.
    pub shading_ms: [f64; 3],
    /// The lighting pass alone: median, first and third quartile.
    pub light_ms: [f64; 3],
    /// The lighting pass unlit (its lighting compiled out), median ms.
    pub unlit_ms: f64,
    /// Every pass, fill included, median ms.
    pub frame_ms: f64,
}

impl Timings {
    fn of(frames: &[Frame], unlit: &[Frame]) -> Timings {
        let mut per_pass: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
        for f in frames {
            for (p, ms) in &f.pass_ms {
                per_pass.entry(p).or_default().push(*ms);
            }
        }
        Timings {
            pass_ms: per_pass.into_iter().map(|(p, v)| (p, quartiles(v)[0])).collect(),
            shading_ms: quartiles(frames.iter().map(Frame::shading_ms).collect()),
            light_ms: quartiles(frames.iter().map(|f| f.ms("light")).collect()),
            unlit_ms: quartiles(unlit.iter().map(|f| f.ms("light")).collect())[0],
            frame_ms: quartiles(frames.iter().map(|f| f.pass_ms.values().sum()).collect())[0],
        }
    }
}

/// One mode's measurements.
#[derive(Debug, Clone)]
pub struct ModeRow {
    /// The mode.
    pub mode: Mode,
    /// Whether sample-level pre-filtering was on.
    pub prefilter: bool,
    /// Its timings.
    pub time: Timings,
    /// Lighting evaluations per frame.
    pub points_lit: u64,
    /// Pixels lit once.
    pub pixels_lit_once: u64,
    /// FLIP mean against the reference.
    pub flip: f64,
    /// PSNR (dB) against the reference.
    pub psnr: f64,
    /// Temporal instability minus the reference's, where measured.
    pub temporal: Option<f64>,
    /// The displayed image.
    pub display: Vec<Vec3>,
}

impl ModeRow {
    /// The mode's name, `-noprefilter` when off.
    pub fn name(&self) -> String {
        if self.prefilter { self.mode.name() } else { format!("{}-noprefilter", self.mode.name()) }
    }
}

/// An AGAA mode's error split per crop: total, sampling, aggregation FLIP.
#[derive(Debug, Clone)]
pub struct Decomposition {
    /// The AGAA mode's name.
    pub mode: String,
    /// Region name (`all`, `door`, ...) → (total, sampling, aggregation) FLIP means.
    pub regions: Vec<(String, [f64; 3])>,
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
type Region = (String, Option<(u32, u32, u32)>);

/// Everything the report writes.
#[derive(Debug, Clone)]
pub struct Report {
    /// Options it ran with.
    pub options: ReportOptions,
    /// The reference's lighting ms (one run).
    pub reference_ms: f64,
    /// The reference's temporal σ along the path.
    pub reference_temporal: f64,
    /// One row per mode.
    pub rows: Vec<ModeRow>,
    /// Error decompositions of the AGAA modes.
    pub decompositions: Vec<Decomposition>,
    /// Scaling fits.
    pub scaling: Vec<Scaling>,
    /// The lights-heavy variant.
    pub heavy: Heavy,
    /// The adapter, for the record.
    pub adapter: String,
}

/// The sample counts of the headline, the stage table and the outputs
/// compared: those of the seed (4, 8) and 16.
pub const HEADLINE_SAMPLES: [u32; 3] = [4, 8, 16];

/// The report's default AGAA mode at `n` samples: SGGX, adaptive, per-sample colors.
pub fn default_agaa(n: u32) -> Mode {
    Mode::agaa(n, NdfMode::Sggx, false)
}

/// The modes of the grid: SSAA at every count, AGAA at every count ≥ 2 with
/// every NDF, fixed and adaptive; at the headline counts, SSAA resolved in
/// its lighting pass and the default AGAA with the seed's merge pass and
/// resolved in its lighting pass; then the 4× and 8× SSAA and default AGAA
/// without pre-filtering.
pub fn mode_grid(samples: &[u32]) -> Vec<(Mode, bool)> {
    let mut out: Vec<(Mode, bool)> = samples.iter().map(|&n| (Mode::ssaa(n), true)).collect();
    for &n in samples.iter().filter(|&&n| n >= 2) {
        for ndf in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx] {
            for fixed in [false, true] {
                out.push((Mode::agaa(n, ndf, fixed), true));
            }
        }
    }
    for n in HEADLINE_SAMPLES.into_iter().filter(|n| samples.contains(n)) {
        out.push((Mode::ssaa(n).with_output(Output::Resolved), true));
        out.push((default_agaa(n).with_output(Output::Aggregates), true));
        out.push((default_agaa(n).with_output(Output::Resolved), true));
    }
    for n in [4, 8].into_iter().filter(|n| samples.contains(n)) {
        out.push((Mode::ssaa(n), false));
        out.push((default_agaa(n), false));
    }
    out
}

/// Whether a mode is one of the headline's: SSAA or the default AGAA at a
/// headline count, per-sample colors.
pub fn headline(mode: &Mode) -> bool {
    HEADLINE_SAMPLES.contains(&mode.samples)
        && (*mode == Mode::ssaa(mode.samples) || *mode == default_agaa(mode.samples))
}

fn prefilter(on: bool) -> Prefilter {
    if on { Prefilter::ON } else { Prefilter::OFF }
}

/// Renders each of `modes` once (warm-up: pipelines are built on first
/// use), then `runs` times interleaved, then `runs / 2` (at least 1) unlit;
/// returns the first frame and the timings of each.
fn time_modes(
    gpu: &Gpu,
    pipeline: &Pipeline,
    modes: &[(Mode, bool)],
    runs: u32,
    label: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<(Frame, Timings)>, PipelineError> {
    let mut first = Vec::with_capacity(modes.len());
    for &(mode, on) in modes {
        progress(&format!("{label}warm-up {}", mode.name()));
        first.push(pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?);
        pipeline.render_unlit(gpu, mode, prefilter(on))?;
    }
    let mut frames: Vec<Vec<Frame>> = vec![Vec::new(); modes.len()];
    let mut unlit: Vec<Vec<Frame>> = vec![Vec::new(); modes.len()];
    for run in 0..runs {
        for (k, &(mode, on)) in modes.iter().enumerate() {
            progress(&format!("{label}run {}/{runs} {}", run + 1, mode.name()));
            frames[k].push(pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?);
            if run < runs.div_ceil(2) {
                unlit[k].push(pipeline.render_unlit(gpu, mode, prefilter(on))?);
            }
        }
    }
    Ok(first.into_iter().zip(frames.iter().zip(&unlit)).map(|(f, (fs, us))| (f, Timings::of(fs, us))).collect())
}

/// Runs every measurement. `progress` is told each step's name.
pub fn measure(gpu: &Gpu, options: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<Report, PipelineError> {
    let (w, h) = options.size;
    let scene = Scene::default_scene(options.lights, options.seed);
    let pipeline = Pipeline::new(gpu, &scene, w, h)?;
    progress("reference");
    let reference = pipeline.reference(gpu, Prefilter::ON, Vec2::ZERO)?;
    let reference_display = display(&reference.image);
    let grid = mode_grid(&options.samples);
    let timed = time_modes(gpu, &pipeline, &grid, options.runs, "", progress)?;
    let mut rows = Vec::new();
    for (&(mode, on), (f, time)) in grid.iter().zip(timed) {
        let d = display(&f.image);
        let (fl, _) = flip(&reference_display, &d, w, h);
        rows.push(ModeRow {
            mode,
            prefilter: on,
            time,
            points_lit: f.points_lit,
            pixels_lit_once: f.pixels_lit_once,
            flip: fl,
            psnr: psnr(&reference_display, &d),
            temporal: None,
            display: d,
        });
    }
    // Temporal instability of the headline modes along the sub-pixel path.
    let path = subpixel_path(options.frames, options.seed);
    let mut reference_temporal = 0.0;
    if !path.is_empty() {
        let mut seq = Vec::new();
        for (i, &s) in path.iter().enumerate() {
            progress(&format!("path {}/{} reference", i + 1, path.len()));
            seq.push(display(&pipeline.reference(gpu, Prefilter::ON, s)?.image));
        }
        reference_temporal = temporal_std(&seq).0;
        for row in rows.iter_mut().filter(|r| headline(&r.mode)) {
            let mut seq = Vec::new();
            for (i, &s) in path.iter().enumerate() {
                progress(&format!("path {}/{} {}", i + 1, path.len(), row.name()));
                seq.push(display(&pipeline.render(gpu, row.mode, prefilter(row.prefilter), s)?.image));
            }
            row.temporal = Some(temporal_std(&seq).0 - reference_temporal);
        }
    }
    let decompositions = decompose(&scene, w, h, &reference_display, &rows);
    let scaling = scale(gpu, options, &scene, &rows, progress)?;
    let heavy = heavy(gpu, options, progress)?;
    Ok(Report {
        options: options.clone(),
        reference_ms: reference.ms("light"),
        reference_temporal,
        rows,
        decompositions,
        scaling,
        heavy,
        adapter: gpu.describe(),
    })
}

/// The lights-heavy scene: SSAA and the default AGAA at the headline counts.
fn heavy(gpu: &Gpu, o: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<Heavy, PipelineError> {
    let scene = Scene::lights_heavy(o.seed);
    let (w, h) = o.size;
    let pipeline = Pipeline::new(gpu, &scene, w, h)?;
    let (_, buffers) = pipeline.render_buffers(gpu, Mode::ssaa(1), Prefilter::ON, Vec2::ZERO)?;
    let inputs = TwinInputs { lights: pipeline.view_lights(), tan_half_fov: pipeline.tan_half_fov() };
    let mut counts = tile_light_counts(&buffers.gbuffer, &inputs);
    counts.sort_unstable();
    let tile_lights = [counts[0], counts[counts.len() / 2], counts[counts.len() - 1]];
    let modes: Vec<(Mode, bool)> = HEADLINE_SAMPLES
        .iter()
        .filter(|n| o.samples.contains(n))
        .flat_map(|&n| [(Mode::ssaa(n), true), (default_agaa(n), true)])
        .collect();
    let timed = time_modes(gpu, &pipeline, &modes, o.runs.div_ceil(2), "lights-heavy ", progress)?;
    let rows = modes.iter().zip(timed).map(|(&(m, _), (f, t))| (m, t, f.points_lit)).collect();
    Ok(Heavy { lights: scene.lights.len(), tile_lights, rows })
}

/// The crop rectangle of a region, as the render command's contact sheet
/// takes it (a sixteenth of the width, centred on the region's point).
pub fn crop_rect(scene: &Scene, w: u32, h: u32, at: Vec3) -> (u32, u32, u32) {
    let crop = (w / 16).max(8).min(w).min(h);
    let c = scene.camera.project(w, h, at);
    let x = (c.x as i64 - crop as i64 / 2).clamp(0, (w - crop) as i64) as u32;
    let y = (c.y as i64 - crop as i64 / 2).clamp(0, (h - crop) as i64) as u32;
    (x, y, crop)
}

fn decompose(scene: &Scene, w: u32, h: u32, reference: &[Vec3], rows: &[ModeRow]) -> Vec<Decomposition> {
    let mean_over = |map: &[f32], rect: Option<(u32, u32, u32)>| -> f64 {
        match rect {
            None => map.iter().map(|v| *v as f64).sum::<f64>() / map.len().max(1) as f64,
            Some((x0, y0, c)) => {
                let mut s = 0.0;
                for y in y0..y0 + c {
                    for x in x0..x0 + c {
                        s += map[(y * w + x) as usize] as f64;
                    }
                }
                s / (c * c) as f64
            }
        }
    };
    let flip_map = |a: &[Vec3], b: &[Vec3]| -> Vec<f32> {
        let r = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(a));
        let t = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(b));
        nv_flip::flip(r, t, crate::measure::PIXELS_PER_DEGREE).to_vec()
    };
    let mut regions: Vec<Region> = vec![("all".into(), None)];
    regions.extend(scene.regions.iter().map(|r| (r.name.to_string(), Some(crop_rect(scene, w, h, r.at)))));
    let mut out = Vec::new();
    for row in rows.iter().filter(|r| r.mode.is_agaa() && r.prefilter && r.mode.output == Output::Samples) {
        let Some(ssaa) = rows.iter().find(|r| r.mode == Mode::ssaa(row.mode.samples) && r.prefilter) else { continue };
        let total = flip_map(reference, &row.display);
        let sampling = flip_map(reference, &ssaa.display);
        let aggregation = flip_map(&ssaa.display, &row.display);
        out.push(Decomposition {
            mode: row.name(),
            regions: regions
                .iter()
                .map(|(name, rect)| {
                    (
                        name.clone(),
                        [mean_over(&total, *rect), mean_over(&sampling, *rect), mean_over(&aggregation, *rect)],
                    )
                })
                .collect(),
        });
    }
    out
}

/// Shading time against samples (from the grid), lights and resolution
/// (8×, the default AGAA against SSAA), each with a fitted line.
fn scale(
    gpu: &Gpu,
    o: &ReportOptions,
    scene: &Scene,
    rows: &[ModeRow],
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Scaling>, PipelineError> {
    let ms_of = |mode: Mode| rows.iter().find(|r| r.mode == mode && r.prefilter).map(|r| r.time.shading_ms[0]);
    let fit = |name: &str, pts: Vec<(f64, f64)>| {
        let f = fit_line(&pts);
        (name.to_string(), pts, f)
    };
    let ssaa_n: Vec<(f64, f64)> =
        o.samples.iter().filter_map(|&n| ms_of(Mode::ssaa(n)).map(|t| (n as f64, t))).collect();
    let agaa_n: Vec<(f64, f64)> =
        o.samples.iter().filter(|&&n| n >= 2).filter_map(|&n| ms_of(default_agaa(n)).map(|t| (n as f64, t))).collect();
    let by_samples = Scaling { variable: "samples", series: vec![fit("SSAA", ssaa_n), fit("AGAA sggx", agaa_n)] };
    let n = if o.samples.contains(&8) { 8 } else { o.samples.iter().copied().max().unwrap_or(1) };
    let modes = [(Mode::ssaa(n), true), (default_agaa(n), true)];
    let runs = o.runs.div_ceil(2).max(1);
    // Lights: a scene with the most lights, lit by its first k.
    let most = o.light_counts.iter().copied().max().unwrap_or(1).min(crate::pipeline::frame::MAX_LIGHTS);
    let (w, h) = o.size;
    let mut p = Pipeline::new(gpu, &Scene::default_scene(most, o.seed), w, h)?;
    let (mut sl, mut al) = (Vec::new(), Vec::new());
    for &k in &o.light_counts {
        let k = p.use_lights(k);
        let t = time_modes(gpu, &p, &modes, runs, &format!("{k} lights "), progress)?;
        sl.push((k as f64, t[0].1.shading_ms[0]));
        al.push((k as f64, t[1].1.shading_ms[0]));
    }
    let by_lights = Scaling {
        variable: "lights",
        series: vec![fit(&format!("SSAA {n}x"), sl), fit(&format!("AGAA {n}x sggx"), al)],
    };
    let (mut sr, mut ar) = (Vec::new(), Vec::new());
    for &(sw, sh) in &o.sizes {
        let p = Pipeline::new(gpu, scene, sw, sh)?;
        let mp = (sw * sh) as f64 / 1.0e6;
        let t = time_modes(gpu, &p, &modes, runs, &format!("{sw}x{sh} "), progress)?;
        sr.push((mp, t[0].1.shading_ms[0]));
        ar.push((mp, t[1].1.shading_ms[0]));
    }
    let by_size = Scaling {
        variable: "megapixels",
        series: vec![fit(&format!("SSAA {n}x"), sr), fit(&format!("AGAA {n}x sggx"), ar)],
    };
    Ok(vec![by_samples, by_lights, by_size])
}

impl Report {
    /// The row of `mode` with pre-filtering `on`.
    pub fn row(&self, mode: Mode, on: bool) -> Option<&ModeRow> {
        self.rows.iter().find(|r| r.mode == mode && r.prefilter == on)
    }

    /// The SSAA row a mode is compared with: the same N and pre-filtering,
    /// resolved in the lighting pass if the mode is, else per-sample colors.
    pub fn baseline(&self, row: &ModeRow) -> Option<&ModeRow> {
        let output = if row.mode.output == Output::Resolved { Output::Resolved } else { Output::Samples };
        self.row(Mode::ssaa(row.mode.samples).with_output(output), row.prefilter)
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
