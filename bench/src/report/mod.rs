//! `agaa-bench report`: speed against error for every mode, measured side
//! by side in one run, with the error split into what the sample count
//! costs and what aggregation costs, and how time grows with samples,
//! lights and resolution.
//!
//! Timing: GPU timestamps per pass (on a CPU device they measure CPU time
//! and carry the machine's noise), the median of `runs` runs after a
//! warm-up, modes interleaved (ABAB…) so drift spreads evenly, the spread
//! given as the interquartile range. Error: FLIP and PSNR of the displayed
//! image against the 64-sample reference ([`crate::measure`]).

pub mod kernels;
pub mod plot;

use crate::gpu::Gpu;
use crate::measure::{display, flip, psnr, temporal_std};
use crate::output::Image;
use crate::pipeline::PipelineError;
use crate::pipeline::frame::Pipeline;
use crate::pipeline::mode::{Method, Mode, Output};
use crate::scene::Scene;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use glam::{Vec2, Vec3};
use plot::{Marker, Plot, Series, fit_line};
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

/// One mode's measurements.
#[derive(Debug, Clone)]
pub struct ModeRow {
    /// The mode.
    pub mode: Mode,
    /// Whether sample-level pre-filtering was on.
    pub prefilter: bool,
    /// Lighting pass (aggregation included) ms: median, first and third quartile.
    pub light_ms: [f64; 3],
    /// Clustering pass ms, median (0 for SSAA).
    pub cluster_ms: f64,
    /// The lighting pass with no point lights (aggregation and the sun only), median ms.
    pub light_ms_no_points: f64,
    /// Whole frame (every pass) ms, median.
    pub frame_ms: f64,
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
    /// Extra bytes per pixel after the G-buffer.
    pub bytes: i64,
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

/// One method's scaling: name, points `(x, median light ms)`, fitted `(intercept, slope)`.
pub type Fitted = (String, Vec<(f64, f64)>, (f64, f64));

/// A fitted scaling measurement.
#[derive(Debug, Clone)]
pub struct Scaling {
    /// What varies (`samples`, `lights`, `megapixels`).
    pub variable: &'static str,
    /// Per method.
    pub series: Vec<Fitted>,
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
    /// The adapter, for the record.
    pub adapter: String,
}

fn quartiles(mut v: Vec<f64>) -> [f64; 3] {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| if v.is_empty() { 0.0 } else { v[((v.len() - 1) as f64 * q).round() as usize] };
    [at(0.5), at(0.25), at(0.75)]
}

/// The modes of the grid: SSAA at every count, AGAA at every count ≥ 2 with
/// every NDF, fixed and adaptive; then the headline modes (4×, 8× SSAA and
/// AGAA SGGX adaptive) without pre-filtering.
pub fn mode_grid(samples: &[u32]) -> Vec<(Mode, bool)> {
    let mut out: Vec<(Mode, bool)> = samples.iter().map(|&n| (Mode::ssaa(n), true)).collect();
    for &n in samples.iter().filter(|&&n| n >= 2) {
        for ndf in [NdfMode::None, NdfMode::Toksvig, NdfMode::Sggx] {
            for fixed in [false, true] {
                out.push((Mode::agaa(n, ndf, fixed), true));
            }
        }
    }
    for n in [4, 8].into_iter().filter(|n| samples.contains(n)) {
        out.push((Mode::ssaa(n), false));
        out.push((Mode::agaa(n, NdfMode::Sggx, false), false));
    }
    out
}

fn headline(mode: &Mode) -> bool {
    (mode.samples == 4 || mode.samples == 8)
        && matches!(mode.method, Method::Ssaa | Method::Agaa { ndf: NdfMode::Sggx, fixed: false })
        && mode.output == Output::Samples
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
    let prefilter = |on: bool| if on { Prefilter::ON } else { Prefilter::OFF };
    // Warm-up, then interleaved timed runs.
    let mut times: Vec<BTreeMap<&'static str, Vec<f64>>> = vec![BTreeMap::new(); grid.len()];
    let mut frames = Vec::with_capacity(grid.len());
    for &(mode, on) in &grid {
        progress(&format!("warm-up {}", mode.name()));
        frames.push(pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?);
    }
    for run in 0..options.runs {
        for (k, &(mode, on)) in grid.iter().enumerate() {
            progress(&format!("run {}/{} {}", run + 1, options.runs, mode.name()));
            let f = pipeline.render(gpu, mode, prefilter(on), Vec2::ZERO)?;
            for (pass, ms) in &f.pass_ms {
                times[k].entry(pass).or_default().push(*ms);
            }
            times[k].entry("frame").or_default().push(f.pass_ms.values().sum());
        }
    }
    // The lighting pass without point lights: aggregation and the sun alone.
    let bare = pipeline_with_lights(gpu, &scene, w, h, 0)?;
    let mut no_points = vec![0.0; grid.len()];
    for (k, &(mode, on)) in grid.iter().enumerate() {
        progress(&format!("no point lights {}", mode.name()));
        let v: Vec<f64> = (0..options.runs.div_ceil(2))
            .map(|_| bare.render(gpu, mode, prefilter(on), Vec2::ZERO).map(|f| f.ms("light")))
            .collect::<Result<_, _>>()?;
        no_points[k] = quartiles(v)[0];
    }
    let mut rows = Vec::new();
    for (k, (&(mode, on), f)) in grid.iter().zip(frames).enumerate() {
        let d = display(&f.image);
        let (fl, _) = flip(&reference_display, &d, w, h);
        let t = &times[k];
        let med = |p: &str| t.get(p).map_or(0.0, |v| quartiles(v.clone())[0]);
        rows.push(ModeRow {
            mode,
            prefilter: on,
            light_ms: t.get("light").map_or([0.0; 3], |v| quartiles(v.clone())),
            cluster_ms: med("cluster"),
            light_ms_no_points: no_points[k],
            frame_ms: med("frame"),
            points_lit: f.points_lit,
            pixels_lit_once: f.pixels_lit_once,
            flip: fl,
            psnr: psnr(&reference_display, &d),
            temporal: None,
            bytes: mode.extra_bytes(),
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
    Ok(Report {
        options: options.clone(),
        reference_ms: reference.ms("light"),
        reference_temporal,
        rows,
        decompositions,
        scaling,
        adapter: gpu.describe(),
    })
}

fn pipeline_with_lights(gpu: &Gpu, scene: &Scene, w: u32, h: u32, lights: usize) -> Result<Pipeline, PipelineError> {
    let mut p = Pipeline::new(gpu, scene, w, h)?;
    p.use_lights(lights);
    Ok(p)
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
    for row in rows.iter().filter(|r| matches!(r.mode.method, Method::Agaa { .. }) && r.prefilter) {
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

fn scale(
    gpu: &Gpu,
    o: &ReportOptions,
    scene: &Scene,
    rows: &[ModeRow],
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Scaling>, PipelineError> {
    let agaa = |n| Mode::agaa(n, NdfMode::Sggx, false);
    let ms_of = |mode: Mode| rows.iter().find(|r| r.mode == mode && r.prefilter).map(|r| r.light_ms[0]);
    let fit = |name: &str, pts: Vec<(f64, f64)>| {
        let f = fit_line(&pts);
        (name.to_string(), pts, f)
    };
    let ssaa_n: Vec<(f64, f64)> =
        o.samples.iter().filter_map(|&n| ms_of(Mode::ssaa(n)).map(|t| (n as f64, t))).collect();
    let agaa_n: Vec<(f64, f64)> =
        o.samples.iter().filter(|&&n| n >= 2).filter_map(|&n| ms_of(agaa(n)).map(|t| (n as f64, t))).collect();
    let by_samples = Scaling { variable: "samples", series: vec![fit("SSAA", ssaa_n), fit("AGAA sggx", agaa_n)] };
    // Lights: a scene with the most lights, lit by its first k.
    let most = o.light_counts.iter().copied().max().unwrap_or(1).min(crate::pipeline::frame::MAX_LIGHTS);
    let many = Scene::default_scene(most, o.seed);
    let (w, h) = o.size;
    let mut p = Pipeline::new(gpu, &many, w, h)?;
    let runs = o.runs.div_ceil(2).max(1);
    let mut time = |p: &Pipeline, mode: Mode, label: &str| -> Result<f64, PipelineError> {
        progress(label);
        let v: Vec<f64> = (0..runs)
            .map(|_| p.render(gpu, mode, Prefilter::ON, Vec2::ZERO).map(|f| f.ms("light")))
            .collect::<Result<_, _>>()?;
        Ok(quartiles(v)[0])
    };
    let (mut sl, mut al) = (Vec::new(), Vec::new());
    for &k in &o.light_counts {
        let k = p.use_lights(k) as f64;
        sl.push((k, time(&p, Mode::ssaa(4), &format!("lights {k} ssaa4"))?));
        al.push((k, time(&p, agaa(4), &format!("lights {k} agaa4"))?));
    }
    let by_lights = Scaling { variable: "lights", series: vec![fit("SSAA 4x", sl), fit("AGAA 4x sggx", al)] };
    let (mut sr, mut ar) = (Vec::new(), Vec::new());
    for &(sw, sh) in &o.sizes {
        let p = Pipeline::new(gpu, scene, sw, sh)?;
        let mp = (sw * sh) as f64 / 1.0e6;
        sr.push((mp, time(&p, Mode::ssaa(4), &format!("{sw}x{sh} ssaa4"))?));
        ar.push((mp, time(&p, agaa(4), &format!("{sw}x{sh} agaa4"))?));
    }
    let by_size = Scaling { variable: "megapixels", series: vec![fit("SSAA 4x", sr), fit("AGAA 4x sggx", ar)] };
    Ok(vec![by_samples, by_lights, by_size])
}

const RED: [u8; 3] = [200, 50, 40];
const BLUE: [u8; 3] = [40, 90, 200];
const GREEN: [u8; 3] = [30, 150, 60];
const GREY: [u8; 3] = [120, 120, 120];
const ORANGE: [u8; 3] = [220, 130, 20];

impl Report {
    /// The row of `mode` with pre-filtering `on`.
    pub fn row(&self, mode: Mode, on: bool) -> Option<&ModeRow> {
        self.rows.iter().find(|r| r.mode == mode && r.prefilter == on)
    }

    /// Lighting ms of SSAA at `n` (pre-filtered), for ratios.
    fn ssaa_ms(&self, n: u32, on: bool) -> Option<f64> {
        self.row(Mode::ssaa(n), on).map(|r| r.light_ms[0]).filter(|t| *t > 0.0)
    }

    /// The speed-up of a row over SSAA at its sample count (same pre-filtering).
    pub fn ratio(&self, row: &ModeRow) -> Option<f64> {
        self.ssaa_ms(row.mode.samples, row.prefilter).map(|t| t / row.light_ms[0].max(1e-9))
    }

    /// The ideal speed-up of a row: samples lit by SSAA over points lit.
    pub fn ideal(&self, row: &ModeRow) -> f64 {
        let pixels = (self.options.size.0 * self.options.size.1) as f64;
        pixels * row.mode.samples as f64 / row.points_lit.max(1) as f64
    }

    /// The table as CSV (one row per mode).
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "mode,samples,method,ndf,fixed,prefilter,light_ms,light_ms_q1,light_ms_q3,cluster_ms,light_ms_no_point_lights,frame_ms,ratio_vs_ssaa,ideal_ratio,lit_once,flip,psnr_db,temporal_minus_reference,extra_bytes_per_pixel\n",
        );
        let pixels = (self.options.size.0 * self.options.size.1) as f64;
        for r in &self.rows {
            let (method, ndf, fixed) = match r.mode.method {
                Method::Ssaa => ("ssaa", "-".to_string(), "-".to_string()),
                Method::Agaa { ndf, fixed } => ("agaa", format!("{ndf:?}").to_lowercase(), fixed.to_string()),
            };
            s.push_str(&format!(
                "{},{},{method},{ndf},{fixed},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{},{:.4},{:.4},{:.6},{:.3},{},{}\n",
                r.name(),
                r.mode.samples,
                r.prefilter,
                r.light_ms[0],
                r.light_ms[1],
                r.light_ms[2],
                r.cluster_ms,
                r.light_ms_no_points,
                r.frame_ms,
                self.ratio(r).map_or(String::new(), |v| format!("{v:.4}")),
                self.ideal(r),
                r.pixels_lit_once as f64 / pixels,
                r.flip,
                r.psnr,
                r.temporal.map_or(String::new(), |v| format!("{v:.6}")),
                r.bytes
            ));
        }
        s
    }

    /// The headline table (4× and 8×) in Markdown.
    pub fn headline_table(&self) -> String {
        let mut s = String::from(
            "| mode | lighting ms (IQR) | vs SSAA same N | ideal | lit once | FLIP | PSNR dB | extra B/px |\n|---|---:|---:|---:|---:|---:|---:|---:|\n",
        );
        let pixels = (self.options.size.0 * self.options.size.1) as f64;
        for r in self.rows.iter().filter(|r| headline(&r.mode) && r.prefilter) {
            s.push_str(&format!(
                "| {} | {:.1} ({:.1}–{:.1}) | {} | {:.2}x | {:.1}% | {:.4} | {:.2} | {} |\n",
                r.name(),
                r.light_ms[0],
                r.light_ms[1],
                r.light_ms[2],
                self.ratio(r).map_or("-".into(), |v| format!("{v:.2}x")),
                self.ideal(r),
                100.0 * r.pixels_lit_once as f64 / pixels,
                r.flip,
                r.psnr,
                r.bytes
            ));
        }
        s
    }

    /// The whole report in Markdown (plots referenced by file name).
    pub fn markdown(&self, command: &str, machine: &str, commit: &str) -> String {
        let o = &self.options;
        let pixels = (o.size.0 * o.size.1) as f64;
        let mut s = format!(
            "# agaa report\n\n{}×{}, {} point lights and the shadowed sun, {} timed runs per mode (median; IQR in brackets), \
             seed {:#x}.\n\n- command: `{command}`\n- commit: {commit}\n- machine: {machine}\n- adapter: {}\n\n",
            o.size.0, o.size.1, o.lights, o.runs, o.seed, self.adapter
        );
        s.push_str("## Headline (4× and 8×)\n\n");
        s.push_str(&self.headline_table());
        s.push_str(
            "\nThe seed's anchors (UE4, GTX 1080, 1080p): 4× AGAA lighting 1.65× faster than 4× SSAA, 8× 2.6×, 26 extra bytes per \
             pixel at 4×. *Ideal* is samples lit by SSAA over points lit by AGAA in the same frame (2× and 4× with two \
             aggregates; adaptive aggregates go past it).\n\n![Pareto](pareto.png)\n\n",
        );
        s.push_str("## Every mode\n\n| mode | light ms (IQR) | cluster ms | light ms, no point lights | frame ms | vs SSAA | ideal | lit once | FLIP | PSNR dB | temporal σ − ref | B/px |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | {:.1} ({:.1}–{:.1}) | {:.1} | {:.1} | {:.1} | {} | {:.2}x | {:.1}% | {:.4} | {:.2} | {} | {} |\n",
                r.name(),
                r.light_ms[0],
                r.light_ms[1],
                r.light_ms[2],
                r.cluster_ms,
                r.light_ms_no_points,
                r.frame_ms,
                self.ratio(r).map_or("-".into(), |v| format!("{v:.2}x")),
                self.ideal(r),
                100.0 * r.pixels_lit_once as f64 / pixels,
                r.flip,
                r.psnr,
                r.temporal.map_or("-".into(), |t| format!("{t:.5}")),
                r.bytes
            ));
        }
        s.push_str(&format!(
            "\n*light ms, no point lights* is the lighting pass with the sun only: the cost of loading the samples and \
             aggregating them, which the point lights' cost comes on top of. *Temporal σ − ref* is temporal instability along \
             a {}-frame sub-pixel camera path: the mean over pixels and channels of each pixel's standard deviation across the \
             frames (displayed sRGB values), minus the reference's ({:.5}) on the same path, which moves too; what remains is \
             flicker. The reference (64 stratified samples) took {:.0} ms of lighting.\n\n",
            o.frames, self.reference_temporal, self.reference_ms
        ));
        s.push_str("## Error decomposed\n\nFLIP means: *total* AGAA N against the reference, *sampling* SSAA N against the reference (what the sample count costs), *aggregation* AGAA N against SSAA N (what aggregating costs).\n\n| mode | region | total | sampling | aggregation |\n|---|---|---:|---:|---:|\n");
        for d in &self.decompositions {
            for (region, v) in &d.regions {
                s.push_str(&format!("| {} | {region} | {:.4} | {:.4} | {:.4} |\n", d.mode, v[0], v[1], v[2]));
            }
        }
        s.push_str("\n## Scaling\n\n");
        for sc in &self.scaling {
            for (name, _, (a, b)) in &sc.series {
                s.push_str(&format!("- {name} against {}: {b:.3} ms per unit (intercept {a:.2} ms)\n", sc.variable));
            }
        }
        s.push_str(
            "\n![samples](scaling_samples.png)\n![lights](scaling_lights.png)\n![resolution](scaling_resolution.png)\n",
        );
        s
    }

    /// FLIP against lighting time, every mode a point; the seed's ratios and
    /// the ideal ratio marked for the headline AGAA modes.
    pub fn pareto(&self) -> Result<Image, String> {
        let mut series = Vec::new();
        let pick = |f: &dyn Fn(&ModeRow) -> bool| -> (Vec<(f64, f64)>, Vec<String>) {
            let rows: Vec<&ModeRow> = self.rows.iter().filter(|r| f(r)).collect();
            (rows.iter().map(|r| (r.light_ms[0], r.flip)).collect(), rows.iter().map(|r| r.name()).collect())
        };
        let (p, l) = pick(&|r| r.prefilter && matches!(r.mode.method, Method::Ssaa));
        series.push(Series { name: "SSAA".into(), color: RED, points: p, line: true, point_labels: l });
        let (p, l) = pick(&|r| r.prefilter && matches!(r.mode.method, Method::Agaa { fixed: false, .. }));
        series.push(Series {
            name: "AGAA adaptive".into(),
            color: BLUE,
            points: p,
            line: false,
            point_labels: l.iter().map(|n| n.trim_start_matches("agaa").to_string()).collect(),
        });
        let (p, _) = pick(&|r| r.prefilter && matches!(r.mode.method, Method::Agaa { fixed: true, .. }));
        series.push(Series {
            name: "AGAA fixed".into(),
            color: GREY,
            points: p,
            line: false,
            point_labels: Vec::new(),
        });
        let (p, l) = pick(&|r| !r.prefilter);
        series.push(Series {
            name: "pre-filtering off".into(),
            color: ORANGE,
            points: p,
            line: false,
            point_labels: l,
        });
        let mut markers = Vec::new();
        let mut ideal = Vec::new();
        for (n, seed) in [(4u32, 1.65), (8, 2.6)] {
            if let (Some(t), Some(r)) = (self.ssaa_ms(n, true), self.row(Mode::agaa(n, NdfMode::Sggx, false), true)) {
                markers.push(Marker { x: t / seed, label: format!("seed {n}x: SSAA/{seed}"), color: GREEN });
                ideal.push((t / self.ideal(r), r.flip));
            }
        }
        series.push(Series {
            name: "ideal ratio (AGAA sggx)".into(),
            color: GREEN,
            points: ideal,
            line: false,
            point_labels: Vec::new(),
        });
        Plot {
            title: "FLIP against lighting time".into(),
            x_label: "lighting pass ms (median)".into(),
            y_label: "FLIP mean".into(),
            log_x: true,
            log_y: true,
            series,
            markers,
        }
        .draw()
    }

    /// The scaling plots: `(file name, image)`.
    pub fn scaling_plots(&self) -> Result<Vec<(String, Image)>, String> {
        let mut out = Vec::new();
        for sc in &self.scaling {
            let (file, title, xl, log_x) = match sc.variable {
                "samples" => {
                    ("scaling_samples.png", "Lighting time against samples per pixel", "samples per pixel", true)
                }
                "lights" => ("scaling_lights.png", "Lighting time against point lights (4x)", "point lights", true),
                _ => ("scaling_resolution.png", "Lighting time against resolution (4x)", "megapixels", false),
            };
            let series = sc
                .series
                .iter()
                .zip([RED, BLUE])
                .map(|((name, pts, (_, b)), color)| Series {
                    name: format!("{name}: {b:.3} ms/unit"),
                    color,
                    points: pts.clone(),
                    line: true,
                    point_labels: Vec::new(),
                })
                .collect();
            let plot = Plot {
                title: title.into(),
                x_label: xl.into(),
                y_label: "light ms".into(),
                log_x,
                log_y: false,
                series,
                markers: Vec::new(),
            };
            out.push((file.to_string(), plot.draw()?));
        }
        Ok(out)
    }
}
