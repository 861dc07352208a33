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

pub mod alu;
mod crops;
pub mod figures;
pub mod goals;
pub mod kernels;
pub mod markdown;
pub mod plot;
pub mod roofline;
mod rows;
pub mod second;
mod timings;

pub use crops::{crop_rect, regions};
use crops::{decompose, flip_map, mean_over};
pub use rows::*;
pub use timings::{Timings, quartiles};

use crate::gpu::Gpu;
use crate::measure::truth::truth;
use crate::measure::{display, flicker, flip, flip_unrounded, psnr};
use crate::pipeline::frame::Frame;
use crate::pipeline::reference::{CONVERGENCE_SIDE, TRUTH_SIDE};
use crate::pipeline::renderer::Renderer;
use crate::pipeline::tiles::tile_light_counts;
use crate::scene::Scene;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::Error;
use agaa_wgpu::Variant;
use agaa_wgpu::{DEFAULT_NDF, DEFAULT_SPLIT, Mode, Output, Rate, Resolve, Split};
use glam::{Vec2, Vec3};
use plot::fit_line;

/// The sample counts of the headline, the stage table and the outputs
/// compared: those of the seed (4, 8) and 16.
pub const HEADLINE_SAMPLES: [u32; 3] = [4, 8, 16];

/// The report's default AGAA mode at `n` samples ([`Mode::default_agaa`]):
/// the SGGX aggregate read back as an isotropic lobe ([`DEFAULT_NDF`]),
/// split by lobe width, the pixels whose predicted aggregation error is
/// above the default threshold lit sample by sample
/// ([`agaa_wgpu::DEFAULT_RATE`]), per-sample colors. Its
/// [`Mode::aggregated`] twin is AGAA as the seed builds it.
pub fn default_agaa(n: u32) -> Mode {
    Mode::default_agaa(n)
}

/// The modes of the grid: SSAA at every count; AGAA at every count ≥ 2
/// with every NDF (the default split) and with every split rule (the
/// default NDF); at the headline counts, SSAA resolved in its lighting pass
/// and the default AGAA with the seed's merge pass and resolved in its
/// lighting pass; then the 4× and 8× SSAA and default AGAA with the seed's
/// sample-level pre-filter instead of the calibrated one; then the default
/// AGAA at every count ≥ 2 and its other rate thresholds.
pub fn mode_grid(samples: &[u32]) -> Vec<(Mode, bool)> {
    let mut out: Vec<(Mode, bool)> = samples.iter().map(|&n| (Mode::ssaa(n), true)).collect();
    for &n in samples.iter().filter(|&&n| n >= 2) {
        for ndf in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
            out.push((Mode::agaa(n, ndf, DEFAULT_SPLIT), true));
        }
        for split in [Split::Distance, Split::Fixed].into_iter().filter(|s| *s != DEFAULT_SPLIT) {
            out.push((Mode::agaa(n, DEFAULT_NDF, split), true));
        }
    }
    for n in HEADLINE_SAMPLES.into_iter().filter(|n| samples.contains(n)) {
        out.push((Mode::ssaa(n).with_output(Output::Resolved), true));
        out.push((default_agaa(n).aggregated().with_output(Output::Aggregates), true));
        out.push((default_agaa(n).with_output(Output::Resolved), true));
    }
    for n in [4, 8].into_iter().filter(|n| samples.contains(n)) {
        out.push((Mode::ssaa(n), false));
        out.push((default_agaa(n), false));
    }
    for &n in samples.iter().filter(|&&n| n >= 2) {
        let thresholds: &[f32] = if n == 8 { &RATE_THRESHOLDS } else { &RATE_THRESHOLDS[..1] };
        out.extend(thresholds.iter().map(|&t| (default_agaa(n).with_rate(t), true)));
    }
    out
}

/// The per-pixel rate thresholds the report measures the default AGAA mode
/// at: the default's ([`agaa_wgpu::DEFAULT_RATE_THRESHOLD`]) at every count,
/// and at 8× two more inside the views' range of predicted errors
/// (`agaa-bench lobes` lists the errors at each share of pixels), the
/// curve toward aggregated.
pub const RATE_THRESHOLDS: [f32; 3] = [agaa_wgpu::DEFAULT_RATE_THRESHOLD, 1.0e-4, 1.0e-3];

/// Whether a mode is one of the headline's: SSAA, the default AGAA or its
/// aggregated twin at a headline count, per-sample colors.
pub fn headline(mode: &Mode) -> bool {
    let n = mode.samples;
    HEADLINE_SAMPLES.contains(&n)
        && (*mode == Mode::ssaa(n) || *mode == default_agaa(n) || *mode == default_agaa(n).aggregated())
}

/// SSAA and the default AGAA at each headline count among `samples`,
/// calibrated pre-filter: the side measurements' modes.
fn headline_modes(samples: &[u32]) -> Vec<(Mode, bool)> {
    HEADLINE_SAMPLES
        .iter()
        .filter(|n| samples.contains(n))
        .flat_map(|&n| [(Mode::ssaa(n), true), (default_agaa(n), true)])
        .collect()
}

fn prefilter(on: bool) -> Prefilter {
    if on { Prefilter::DEFAULT } else { Prefilter::TALK }
}

/// Renders each of `modes` once (warm-up: pipelines are built on first
/// use), then `runs` times interleaved, then `runs / 2` (at least 1) unlit;
/// returns the first frame and the timings of each.
fn time_modes(
    gpu: &Gpu,
    pipeline: &Renderer,
    modes: &[(Mode, bool)],
    runs: u32,
    label: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<(Frame, Timings)>, Error> {
    let mut first = Vec::with_capacity(modes.len());
    for &(mode, on) in modes {
        progress(&format!("{label}warm-up {}", mode.name()));
        // A per-pixel rate's first frame keeps its buffers: its twin counts
        // the pixels lit sample by sample, and their points.
        first.push(if mode.rate == Rate::Aggregated {
            pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?
        } else {
            pipeline.render_buffers(gpu, mode, prefilter(on), Vec2::ZERO)?.0
        });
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
    pipeline: &Renderer,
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
    pipeline: &Renderer,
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
    let scene = options.main_scene();
    let pipeline = Renderer::new(gpu, &scene, w, h)?;
    let path = subpixel_path(options.frames, options.seed);
    let mut shifts = vec![Vec2::ZERO];
    shifts.extend(&path);
    let mut truth_frames = truths(gpu, &scene, &pipeline, &shifts, "", progress)?;
    let ground = truth_frames.remove(0);
    progress("ground truth at 1024 samples");
    let dense = display(&truth(gpu, &scene, &pipeline, CONVERGENCE_SIDE, Vec2::ZERO, Resolve::Tonemapped)?.0);
    let convergence = flip(&dense, &ground, w, h).0;
    progress("copy bandwidth");
    let bandwidth = roofline::measure_bandwidth(gpu, options.runs)?;
    progress("ALU kernels");
    let alu = alu::measure_alu(gpu, options.runs)?;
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
            pixels_per_sample: f.pixels_per_sample,
            flip: flip(&ground, &d, w, h).0,
            flip_float: flip_unrounded(&ground, &d, w, h),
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
        bandwidth,
        alu,
        second: None,
        adapter: gpu.describe(),
    })
}

/// The modes the validation view measures: SSAA, the default AGAA and its
/// aggregated twin at 4× and 8×, and every other NDF at 8× (aggregated).
pub fn validation_modes() -> Vec<Mode> {
    let (a4, a8) = (default_agaa(4), default_agaa(8));
    let mut out = vec![Mode::ssaa(4), a4.aggregated(), a4, Mode::ssaa(8), a8.aggregated(), a8];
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
    let pipeline = Renderer::new(gpu, &scene, w, h)?;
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
            flip_float: flip_unrounded(&ground, &d, w, h),
            flicker: mode_flicker(gpu, &pipeline, mode, on, path, &frames)?,
        });
    }
    Ok(out)
}

/// The lights-heavy scene: SSAA and the default AGAA at the headline counts.
fn heavy(gpu: &Gpu, o: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<Heavy, Error> {
    let scene = Scene::lights_heavy(o.seed);
    let (w, h) = o.size;
    let pipeline = Renderer::new(gpu, &scene, w, h)?;
    let (_, buffers) = pipeline.render_buffers(gpu, Mode::ssaa(1), Prefilter::TALK, Vec2::ZERO)?;
    let inputs = pipeline.twin_inputs();
    let mut counts = tile_light_counts(&buffers.gbuffer, &inputs);
    counts.sort_unstable();
    let tile_lights = [counts[0], counts[counts.len() / 2], counts[counts.len() - 1]];
    let modes = headline_modes(&o.samples);
    let timed = time_modes(gpu, &pipeline, &modes, o.runs.div_ceil(2), "lights-heavy ", progress)?;
    let rows = modes.iter().zip(timed).map(|(&(m, _), (f, t))| (m, t, f.points_lit)).collect();
    Ok(Heavy { lights: scene.lights.len(), tile_lights, rows })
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
    // (A loaded scene keeps its own lights: it is lit by up to its count.)
    let lit = if o.scene.is_some() { scene.clone() } else { Scene::default_scene(most, o.seed) };
    let mut p = Renderer::new(gpu, &lit, w, h)?;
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
        let p = Renderer::new(gpu, scene, sw, sh)?;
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
