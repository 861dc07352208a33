//! `agaa-bench render`: the main job. The default scene's ground truth
//! (256 samples per pixel, no pre-filtering, cached under
//! `target/agaa/truth/`), SSAA and AGAA at the same sample counts; one PNG
//! per mode, a contact sheet of the seed's problem cases, FLIP error maps
//! against the truth, and a table of shading time, speed-up, FLIP, PSNR and
//! memory.

use super::{Failure, GpuTarget, PrefilterArg, bad, check_samples, environment, parse_size};
use crate::gpu::Gpu;
use crate::measure::{display, flicker, flip, flip_unrounded, psnr, temporal_std, truth};
use crate::output::font::HEIGHT;
use crate::output::{Image, OutputDir};
use crate::pipeline::frame::{Frame, Renderer};
use crate::pipeline::reference::TRUTH_SIDE;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use crate::scene::{DEFAULT_LIGHTS, DEFAULT_SEED, Scene};
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::{Mode, Output, Rate, Resolve, Split};
use clap::{Args, ValueEnum};
use glam::{Vec2, Vec3};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::time::Instant;

use super::sheet::{contact_sheet, table};

/// An anti-aliasing method on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MethodArg {
    /// Supersampling: every sample lit.
    Ssaa,
    /// Aggregate G-buffer anti-aliasing at the default per-pixel rate: at most two aggregates lit per pixel, the pixels of any predicted aggregation error lit sample by sample (with --output aggregates, whose two colors per pixel cannot hold those, as agaa-aggregated).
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
    size: (u32, u32),
    /// Sample counts to render each method at (comma-separated: 1, 2, 4, 8, 16).
    #[arg(long, value_delimiter = ',', default_values_t = [4, 8])]
    samples: Vec<u32>,
    /// Methods (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [MethodArg::Ssaa, MethodArg::AgaaAggregated, MethodArg::Agaa])]
    modes: Vec<MethodArg>,
    /// AGAA's normal distribution per aggregate.
    #[arg(long, value_enum, default_value_t = NdfArg::Sggx)]
    ndf: NdfArg,
    /// When AGAA lights a pixel as two aggregates: always (the I3D paper's), or adaptively by distance or by lobe width.
    #[arg(long, value_enum, default_value_t = SplitArg::Lobe)]
    split: SplitArg,
    /// What the lighting pass writes: the per-sample colors, a resolve pass after; AGAA's two lit colors per pixel, a merge pass and the resolve after (the talk's layout; SSAA writes the per-sample colors); or the resolved image (no per-sample color buffer, for pipelines with no sample-rate post-processing).
    #[arg(long, value_enum, default_value_t = OutputArg::Samples)]
    output: OutputArg,
    /// AGAA also at each of these per-pixel rate thresholds (comma-separated, each finite and ≥ 0): the pixels with an aggregate whose predicted aggregation error is above it lit sample by sample, the rest as their aggregates; writes each one's rate map (white: lit sample by sample). Needs --output samples or resolved.
    #[arg(long, value_delimiter = ',')]
    rates: Vec<f32>,
    /// Point lights (at most 256).
    #[arg(long, default_value_t = DEFAULT_LIGHTS)]
    lights: usize,
    /// The G-buffer's sample-level pre-filter.
    #[arg(long, value_enum, default_value_t = PrefilterArg::Calibrated)]
    prefilter: PrefilterArg,
    /// Frames along the sub-pixel camera path (0: a still frame only); writes them and a temporal-instability figure.
    #[arg(long, default_value_t = 0)]
    frames: u32,
    /// Timed runs per mode, after one warm-up run each; the table gives the median times.
    #[arg(long, default_value_t = 3)]
    runs: u32,
    /// Output folder (must not exist or be empty, unless --force).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Replace the output folder if it is not empty.
    #[arg(long)]
    force: bool,
    /// Seed of the scene (lights, bump phases, reference pattern).
    #[arg(long, value_parser = super::parse_seed, default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// The device.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    target: GpuTarget,
}

/// One rendered mode and its measurements.
pub(super) struct Rendered {
    pub(super) name: String,
    pub(super) mode: Option<Mode>,
    pub(super) frame: Frame,
    pub(super) display: Vec<Vec3>,
    /// Median shading ms (every pass after the fill).
    pub(super) shading_ms: f64,
    /// Median lighting-pass ms.
    pub(super) light_ms: f64,
    pub(super) flip: f64,
    /// FLIP before 8-bit rounding.
    pub(super) flip_float: f64,
    pub(super) psnr: f64,
    pub(super) temporal: Option<f64>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

/// Runs `render`.
pub fn run(args: RenderArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let (w, h) = args.size;
    if args.samples.is_empty() || args.modes.is_empty() {
        return Err(bad("--samples and --modes need at least one value"));
    }
    for &n in &args.samples {
        check_samples(n, args.size)?;
    }
    super::check_truth_budget(args.size)?;
    if args.lights > agaa_wgpu::MAX_LIGHTS {
        return Err(bad(format!(
            "--lights {}: at most {} (the light uniform's capacity)",
            args.lights,
            agaa_wgpu::MAX_LIGHTS
        )));
    }
    if args.runs == 0 {
        return Err(bad("--runs must be at least 1"));
    }
    if args.frames > 64 {
        return Err(bad(format!("--frames {}: at most 64 frames along the sub-pixel path", args.frames)));
    }
    if let Some(t) = args.rates.iter().find(|t| !t.is_finite() || **t < 0.0) {
        return Err(bad(format!("--rates {t}: a threshold is finite and at least 0")));
    }
    if !args.rates.is_empty() && args.output == OutputArg::Aggregates {
        return Err(bad(
            "--rates lights pixels sample by sample, which the seed's two colors per pixel cannot hold: it needs \
             --output samples or resolved",
        ));
    }
    let dir = OutputDir::create(&args.out, args.force).map_err(bad)?;
    let start = Instant::now();
    let gpu = Gpu::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let scene = Scene::default_scene(args.lights, args.seed);
    let prefilter = args.prefilter.prefilter();
    let pipeline = Renderer::new(&gpu, &scene, w, h)?;
    let mut modes: Vec<Mode> = Vec::new();
    for &n in &args.samples {
        let aggregated = Mode::agaa(n, args.ndf.mode(), args.split.split()).with_output(args.output.agaa());
        let rated = if args.output == OutputArg::Aggregates {
            aggregated
        } else {
            Mode { rate: agaa_wgpu::DEFAULT_RATE, ..aggregated }
        };
        for &m in &args.modes {
            let mode = match m {
                MethodArg::Ssaa => Mode::ssaa(n).with_output(args.output.ssaa()),
                MethodArg::Agaa => rated,
                MethodArg::AgaaAggregated => aggregated,
            };
            let rates = args.rates.iter().map(|&t| aggregated.with_rate(t));
            let with_rates =
                if m == MethodArg::Ssaa { vec![mode] } else { std::iter::once(mode).chain(rates).collect() };
            for mode in with_rates {
                if !modes.contains(&mode) {
                    modes.push(mode);
                }
            }
        }
    }
    let steps = (1 + modes.len() as u64 * (1 + args.runs as u64)) + args.frames as u64 * (1 + modes.len() as u64);
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(steps)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_message("ground truth");
    let (truth, source) = truth::truth(&gpu, &scene, &pipeline, TRUTH_SIDE, Vec2::ZERO, Resolve::Tonemapped)?;
    if let truth::Source::Uncached(why) = &source {
        let _ = writeln!(log, "warning: the ground truth is not cached ({why})");
    }
    bar.inc(1);
    let reference_display = display(&truth);
    let pixels = w as u64 * h as u64;
    let mut rendered = vec![Rendered {
        name: "truth".into(),
        mode: None,
        shading_ms: 0.0,
        light_ms: 0.0,
        display: reference_display.clone(),
        frame: Frame {
            width: w,
            height: h,
            image: truth,
            pass_ms: Default::default(),
            points_lit: pixels * (TRUTH_SIDE * TRUTH_SIDE) as u64,
            pixels_lit_once: 0,
            pixels_per_sample: 0,
        },
        flip: 0.0,
        flip_float: 0.0,
        psnr: f64::INFINITY,
        temporal: None,
    }];
    // A warm-up run per mode (its pipelines are built on first use), then
    // the timed runs interleaved across modes (ABAB…), so the machine's
    // drift spreads evenly.
    // A rate mode's warm-up keeps its buffers: the twin's decision per
    // pixel is its rate map.
    let mut frames = Vec::with_capacity(modes.len());
    let mut per_sample = Vec::with_capacity(modes.len());
    for &mode in &modes {
        bar.set_message(format!("warm-up {}", mode.name()));
        if mode.rate == Rate::Aggregated {
            frames.push(pipeline.render(&gpu, mode, prefilter, Vec2::ZERO)?);
            per_sample.push(None);
        } else {
            let (frame, buffers) = pipeline.render_buffers(&gpu, mode, prefilter, Vec2::ZERO)?;
            frames.push(frame);
            per_sample.push(Some(buffers.per_sample));
        }
        bar.inc(1);
    }
    let mut times: Vec<(Vec<f64>, Vec<f64>)> = vec![(Vec::new(), Vec::new()); modes.len()];
    for _ in 0..args.runs {
        for (k, &mode) in modes.iter().enumerate() {
            bar.set_message(mode.name());
            let f = pipeline.render(&gpu, mode, prefilter, Vec2::ZERO)?;
            times[k].0.push(f.shading_ms());
            times[k].1.push(f.ms("light"));
            bar.inc(1);
        }
    }
    for (((mode, f), (shading, light)), rate) in modes.iter().zip(frames).zip(times).zip(per_sample) {
        let d = display(&f.image);
        let (fl, map) = flip(&reference_display, &d, w, h);
        map.write_png(&dir.path(&format!("{}_flip.png", mode.name()))).map_err(environment)?;
        if let Some(rate) = &rate {
            // White where lit sample by sample, the image at a quarter elsewhere.
            Image::from_display(w, h, |x, y| {
                let p = (y * w + x) as usize;
                if rate[p] { Vec3::ONE } else { d[p] * 0.25 }
            })
            .write_png(&dir.path(&format!("{}_rate.png", mode.name())))
            .map_err(environment)?;
        }
        rendered.push(Rendered {
            name: mode.name(),
            mode: Some(*mode),
            psnr: psnr(&reference_display, &d),
            flip_float: flip_unrounded(&reference_display, &d, w, h),
            display: d,
            frame: f,
            shading_ms: median(shading),
            light_ms: median(light),
            flip: fl,
            temporal: None,
        });
    }
    if args.frames > 0 {
        temporal(&args, &scene, &pipeline, &gpu, prefilter, &mut rendered, &dir, &bar)?;
    }
    bar.finish_and_clear();
    for r in &rendered {
        Image::from_display(w, h, |x, y| r.display[(y * w + x) as usize])
            .write_png(&dir.path(&format!("{}.png", r.name)))
            .map_err(environment)?;
    }
    contact_sheet(&scene, w, h, &rendered).write_png(&dir.path("contact_sheet.png")).map_err(environment)?;
    let table = table(&rendered);
    std::fs::write(dir.path("table.md"), &table).map_err(|e| environment(format!("cannot write table.md: {e}")))?;
    super::device_ok(&gpu)?;
    let target = dir.commit().map_err(environment)?;
    let _ = write!(out, "{table}");
    let _ = writeln!(
        out,
        "\n{w}x{h}, {} point lights, {}; pictures in {} ({:.1} s)",
        args.lights,
        args.prefilter.describe(),
        target.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The sub-pixel camera path: the ground truth and every mode rendered
/// with all samples shifted along it; the frames, each mode's flicker
/// against the truth along the same path ([`flicker`]), and the per-pixel
/// temporal standard deviation of each mode's difference from the truth
/// (of the truth itself in its column) as a figure.
#[allow(clippy::too_many_arguments)]
fn temporal(
    args: &RenderArgs,
    scene: &Scene,
    pipeline: &Renderer,
    gpu: &Gpu,
    prefilter: Prefilter,
    rendered: &mut [Rendered],
    dir: &OutputDir,
    bar: &indicatif::ProgressBar,
) -> Result<(), Failure> {
    let (w, h) = args.size;
    let path = subpixel_path(args.frames, args.seed);
    let frames_dir = dir.path("frames");
    std::fs::create_dir_all(&frames_dir)
        .map_err(|e| environment(format!("cannot create {}: {e}", frames_dir.display())))?;
    let mut truths = Vec::new();
    for &shift in &path {
        truths.push(display(&truth::truth(gpu, scene, pipeline, TRUTH_SIDE, shift, Resolve::Tonemapped)?.0));
    }
    let mut maps = Vec::new();
    for r in rendered.iter_mut() {
        let mut seq = Vec::new();
        for (k, &shift) in path.iter().enumerate() {
            let d = match r.mode {
                None => truths[k].clone(),
                Some(m) => display(&pipeline.render(gpu, m, prefilter, shift)?.image),
            };
            Image::from_display(w, h, |x, y| d[(y * w + x) as usize])
                .write_png(&frames_dir.join(format!("{}_{k:02}.png", r.name)))
                .map_err(environment)?;
            seq.push(d);
            bar.inc(1);
        }
        let per_pixel = if r.mode.is_some() {
            r.temporal = Some(flicker(&seq, &truths));
            let diff: Vec<Vec<Vec3>> =
                seq.iter().zip(&truths).map(|(m, t)| m.iter().zip(t).map(|(a, b)| *a - *b).collect()).collect();
            temporal_std(&diff).1
        } else {
            temporal_std(&seq).1
        };
        maps.push((r.name.clone(), per_pixel));
    }
    // The figure: each mode's per-pixel temporal σ (×8, clamped), side by side.
    let label = 2 * HEIGHT + 4;
    let mut fig = Image::new(w * maps.len() as u32, h + label);
    for (k, (name, map)) in maps.iter().enumerate() {
        for y in 0..h {
            for x in 0..w {
                let v = (map[(y * w + x) as usize] * 8.0).clamp(0.0, 1.0);
                fig.set(
                    k as u32 * w + x,
                    y + label,
                    [(255.0 * v) as u8, (255.0 * v * v) as u8, (80.0 * (1.0 - v)) as u8],
                );
            }
        }
        fig.text((k as u32 * w + 2) as i32, 2, &format!("{name} sigma x8"), 1, [255, 255, 255]);
    }
    fig.write_png(&dir.path("temporal.png")).map_err(environment)
}
