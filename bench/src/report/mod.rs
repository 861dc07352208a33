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
//! and PSNR of the displayed image against the ground truth (256 samples,
//! no sample-level pre-filtering, the normal map's finest level, shown
//! converged against 1024; [`crate::measure::truth`]), flicker of every mode
//! against the truth along a sub-pixel path, the error split into sampling,
//! aggregation and their cross term (mean squared error, which adds up),
//! the orderings again on a validation view (another seed and camera); the
//! scaling fits and a lights-heavy scene variant follow.

pub mod figures;
pub mod goals;
pub mod kernels;
pub mod markdown;
pub mod plot;

use crate::gpu::Gpu;
use crate::measure::truth::truth;
use crate::measure::{ErrorSplit, display, error_split, flicker, flip, psnr};
use crate::pipeline::check::{TwinInputs, tile_light_counts};
use crate::pipeline::frame::{Frame, Pipeline};
use crate::pipeline::reference::{CONVERGENCE_SIDE, TRUTH_SIDE};
use crate::scene::Scene;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::Error;
use agaa_wgpu::Variant;
use agaa_wgpu::{DEFAULT_NDF, DEFAULT_SPLIT, Mode, Output, Resolve, Split};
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
    /// The lighting pass unlit and unclustered, median ms (AGAA; the same
    /// as unlit for SSAA): unlit minus this is what the clustering costs.
    pub unclustered_ms: f64,
    /// Every pass, fill included, median ms.
    pub frame_ms: f64,
}

impl Timings {
    fn of(frames: &[Frame], unlit: &[Frame], unclustered: &[Frame]) -> Timings {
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
            unclustered_ms: quartiles(unclustered.iter().map(|f| f.ms("light")).collect())[0],
            frame_ms: quartiles(frames.iter().map(|f| f.pass_ms.values().sum()).collect())[0],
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
    /// the seed's ([`Prefilter::SEED`]).
    pub prefilter: bool,
    /// Its timings.
    pub time: Timings,
    /// Lighting evaluations per frame.
    pub points_lit: u64,
    /// Pixels lit once.
    pub pixels_lit_once: u64,
    /// FLIP mean against the ground truth.
    pub flip: f64,
    /// PSNR (dB) against the ground truth.
    pub psnr: f64,
    /// Flicker against the ground truth along the sub-pixel path ([`flicker`]).
    pub flicker: f64,
    /// The displayed image.
    pub display: Vec<Vec3>,
}

impl ModeRow {
    /// The mode's name, `-seedfilter` with the seed's sample-level filters.
    pub fn name(&self) -> String {
        if self.prefilter { self.mode.name() } else { format!("{}-seedfilter", self.mode.name()) }
    }
}

/// An AGAA mode's error split per crop.
#[derive(Debug, Clone)]
pub struct Decomposition {
    /// The AGAA mode's name.
    pub mode: String,
    /// Region name (`all`, `door`, ...) → the mean squared error split
    /// (which adds up) and FLIP of the mode against the truth.
    pub regions: Vec<(String, ErrorSplit, f64)>,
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
type Region = (String, Option<(u32, u32, u32)>);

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
    /// The adapter, for the record.
    pub adapter: String,
}

/// The sample counts of the headline, the stage table and the outputs
/// compared: those of the seed (4, 8) and 16.
pub const HEADLINE_SAMPLES: [u32; 3] = [4, 8, 16];

/// The report's default AGAA mode at `n` samples ([`Mode::default_agaa`]):
/// the SGGX aggregate read back as an isotropic lobe ([`DEFAULT_NDF`]),
/// split by lobe width, per-sample colors.
pub fn default_agaa(n: u32) -> Mode {
    Mode::default_agaa(n)
}

/// The modes of the grid: SSAA at every count; AGAA at every count ≥ 2
/// with every NDF (the default split) and with every split rule (the
/// default NDF); at the headline counts, SSAA resolved in its lighting pass
/// and the default AGAA with the seed's merge pass and resolved in its
/// lighting pass; then the 4× and 8× SSAA and default AGAA with the seed's
/// sample-level pre-filter instead of the calibrated one.
pub fn mode_grid(samples: &[u32]) -> Vec<(Mode, bool)> {
    let mut out: Vec<(Mode, bool)> = samples.iter().map(|&n| (Mode::ssaa(n), true)).collect();
    for &n in samples.iter().filter(|&&n| n >= 2) {
        for ndf in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
            out.push((Mode::agaa(n, ndf, DEFAULT_SPLIT), true));
        }
        for split in [Split::Distance, Split::Always].into_iter().filter(|s| *s != DEFAULT_SPLIT) {
            out.push((Mode::agaa(n, DEFAULT_NDF, split), true));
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
    if on { Prefilter::DEFAULT } else { Prefilter::SEED }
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
) -> Result<Vec<(Frame, Timings)>, Error> {
    let mut first = Vec::with_capacity(modes.len());
    for &(mode, on) in modes {
        progress(&format!("{label}warm-up {}", mode.name()));
        first.push(pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?);
        for v in [Variant::UNLIT, Variant::UNLIT_UNCLUSTERED] {
            pipeline.render_variant(gpu, mode, prefilter(on), v)?;
        }
    }
    let n = modes.len();
    let (mut frames, mut unlit, mut unclustered) = (vec![Vec::new(); n], vec![Vec::new(); n], vec![Vec::new(); n]);
    for run in 0..runs {
        for (k, &(mode, on)) in modes.iter().enumerate() {
            progress(&format!("{label}run {}/{runs} {}", run + 1, mode.name()));
            frames[k].push(pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?);
            if run < runs.div_ceil(2) {
                unlit[k].push(pipeline.render_variant(gpu, mode, prefilter(on), Variant::UNLIT)?);
                if mode.is_agaa() {
                    unclustered[k].push(pipeline.render_variant(
                        gpu,
                        mode,
                        prefilter(on),
                        Variant::UNLIT_UNCLUSTERED,
                    )?);
                } else {
                    unclustered[k] = unlit[k].clone();
                }
            }
        }
    }
    Ok((0..n).zip(first).map(|(k, f)| (f, Timings::of(&frames[k], &unlit[k], &unclustered[k]))).collect())
}

/// The ground truth of `scene` at each of `shifts` (cached), as displayed.
fn truths(
    gpu: &Gpu,
    scene: &Scene,
    pipeline: &Pipeline,
    shifts: &[Vec2],
    label: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Vec<Vec3>>, Error> {
    let mut out = Vec::with_capacity(shifts.len());
    for (i, &s) in shifts.iter().enumerate() {
        progress(&format!("{label}ground truth {}/{}", i + 1, shifts.len()));
        out.push(display(&truth(gpu, scene, pipeline, TRUTH_SIDE, s, Resolve::Tonemapped)?.0));
    }
    Ok(out)
}

/// The flicker of `mode` against `truths` along `path` ([`flicker`]).
fn mode_flicker(
    gpu: &Gpu,
    pipeline: &Pipeline,
    mode: Mode,
    on: bool,
    path: &[Vec2],
    truths: &[Vec<Vec3>],
) -> Result<f64, Error> {
    let seq: Vec<Vec<Vec3>> = path
        .iter()
        .map(|&s| pipeline.render(gpu, mode, prefilter(on), s).map(|f| display(&f.image)))
        .collect::<Result<_, _>>()?;
    Ok(flicker(&seq, truths))
}

/// Runs every measurement. `progress` is told each step's name.
pub fn measure(gpu: &Gpu, options: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<Report, Error> {
    let (w, h) = options.size;
    let scene = Scene::default_scene(options.lights, options.seed);
    let pipeline = Pipeline::new(gpu, &scene, w, h)?;
    let path = subpixel_path(options.frames, options.seed);
    let mut shifts = vec![Vec2::ZERO];
    shifts.extend(&path);
    let mut truth_frames = truths(gpu, &scene, &pipeline, &shifts, "", progress)?;
    let ground = truth_frames.remove(0);
    progress("ground truth at 1024 samples");
    let dense = display(&truth(gpu, &scene, &pipeline, CONVERGENCE_SIDE, Vec2::ZERO, Resolve::Tonemapped)?.0);
    let convergence = flip(&dense, &ground, w, h).0;
    let grid = mode_grid(&options.samples);
    let timed = time_modes(gpu, &pipeline, &grid, options.runs, "", progress)?;
    let mut rows = Vec::new();
    for (&(mode, on), (f, time)) in grid.iter().zip(timed) {
        progress(&format!("flicker {}", mode.name()));
        let d = display(&f.image);
        rows.push(ModeRow {
            mode,
            prefilter: on,
            time,
            points_lit: f.points_lit,
            pixels_lit_once: f.pixels_lit_once,
            flip: flip(&ground, &d, w, h).0,
            psnr: psnr(&ground, &d),
            flicker: mode_flicker(gpu, &pipeline, mode, on, &path, &truth_frames)?,
            display: d,
        });
    }
    let decompositions = decompose(&scene, w, h, &ground, &rows);
    let scaling = scale(gpu, options, &scene, &rows, progress)?;
    let heavy = heavy(gpu, options, progress)?;
    let validation = validate(gpu, options, &path, progress)?;
    Ok(Report {
        options: options.clone(),
        convergence,
        rows,
        decompositions,
        scaling,
        heavy,
        validation,
        adapter: gpu.describe(),
    })
}

/// The modes the validation view measures: SSAA and the default AGAA at 4×
/// and 8×, and every other NDF at 8×.
pub fn validation_modes() -> Vec<Mode> {
    let mut out = vec![Mode::ssaa(4), default_agaa(4), Mode::ssaa(8), default_agaa(8)];
    for ndf in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
        let m = Mode::agaa(8, ndf, DEFAULT_SPLIT);
        if !out.contains(&m) {
            out.push(m);
        }
    }
    out
}

/// The validation view ([`Scene::validation`]): its own truth, the
/// [`validation_modes`] timed, FLIP on the whole image and the door and
/// pipe crops, flicker along the path.
fn validate(
    gpu: &Gpu,
    o: &ReportOptions,
    path: &[Vec2],
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<ValidationRow>, Error> {
    let (w, h) = o.size;
    let scene = Scene::validation(o.lights);
    let pipeline = Pipeline::new(gpu, &scene, w, h)?;
    let mut shifts = vec![Vec2::ZERO];
    shifts.extend(path);
    let mut frames = truths(gpu, &scene, &pipeline, &shifts, "validation ", progress)?;
    let ground = frames.remove(0);
    let modes: Vec<(Mode, bool)> = validation_modes().into_iter().map(|m| (m, true)).collect();
    let timed = time_modes(gpu, &pipeline, &modes, o.runs.div_ceil(2), "validation ", progress)?;
    let crop = |name: &str| scene.regions.iter().find(|r| r.name == name).map(|r| crop_rect(&scene, w, h, r.at));
    let mut out = Vec::new();
    for (&(mode, on), (f, t)) in modes.iter().zip(timed) {
        progress(&format!("validation flicker {}", mode.name()));
        let d = display(&f.image);
        let map = flip_map(&ground, &d, w, h);
        let region = |name: &str| crop(name).map_or(0.0, |r| mean_over(&map, w, Some(r)));
        out.push(ValidationRow {
            mode,
            shading_ms: t.shading_ms[0],
            flip: [mean_over(&map, w, None), region("door"), region("pipe")],
            flicker: mode_flicker(gpu, &pipeline, mode, on, path, &frames)?,
        });
    }
    Ok(out)
}

/// The lights-heavy scene: SSAA and the default AGAA at the headline counts.
fn heavy(gpu: &Gpu, o: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<Heavy, Error> {
    let scene = Scene::lights_heavy(o.seed);
    let (w, h) = o.size;
    let pipeline = Pipeline::new(gpu, &scene, w, h)?;
    let (_, buffers) = pipeline.render_buffers(gpu, Mode::ssaa(1), Prefilter::SEED, Vec2::ZERO)?;
    let inputs = TwinInputs::of(&pipeline);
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

/// FLIP's per-pixel error map of `test` against `reference`.
fn flip_map(reference: &[Vec3], test: &[Vec3], w: u32, h: u32) -> Vec<f32> {
    let r = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(reference));
    let t = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(test));
    nv_flip::flip(r, t, crate::measure::PIXELS_PER_DEGREE).to_vec()
}

/// The mean of a per-pixel map over a crop (the whole image for `None`).
fn mean_over(map: &[f32], w: u32, rect: Option<(u32, u32, u32)>) -> f64 {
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
}

fn decompose(scene: &Scene, w: u32, h: u32, truth: &[Vec3], rows: &[ModeRow]) -> Vec<Decomposition> {
    let mut regions: Vec<Region> = vec![("all".into(), None)];
    regions.extend(scene.regions.iter().map(|r| (r.name.to_string(), Some(crop_rect(scene, w, h, r.at)))));
    let mut out = Vec::new();
    for row in rows.iter().filter(|r| r.mode.is_agaa() && r.prefilter && r.mode.output == Output::Samples) {
        let Some(ssaa) = rows.iter().find(|r| r.mode == Mode::ssaa(row.mode.samples) && r.prefilter) else { continue };
        let total = flip_map(truth, &row.display, w, h);
        out.push(Decomposition {
            mode: row.name(),
            regions: regions
                .iter()
                .map(|(name, rect)| {
                    let r = rect.map_or((0, 0, w, h), |(x, y, c)| (x, y, c, c));
                    (name.clone(), error_split(truth, &ssaa.display, &row.display, w, r), mean_over(&total, w, *rect))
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
) -> Result<Vec<Scaling>, Error> {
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
    let most = o.light_counts.iter().copied().max().unwrap_or(1).min(agaa_wgpu::MAX_LIGHTS);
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
