//! `agaa-bench render`: the main job. The default scene's ground truth
//! (256 samples per pixel, no pre-filtering, cached under
//! `target/agaa/truth/`), SSAA and AGAA at the same sample counts; one PNG
//! per mode, a contact sheet of the seed's problem cases, FLIP error maps
//! against the truth, and a table of shading time, speed-up, FLIP, PSNR and
//! memory.

use super::{Failure, bad, environment};
use crate::gpu::Gpu;
use crate::measure::{display, flicker, flip, flip_unrounded, psnr, temporal_std, truth};
use crate::output::font::HEIGHT;
use crate::output::{Image, OutputDir};
use crate::pipeline::frame::Frame;
use crate::pipeline::reference::TRUTH_SIDE;
use crate::pipeline::renderer::Renderer;
use crate::scene::Scene;
use crate::scene::camera::subpixel_path;
use crate::scene::raycast::Prefilter;
use agaa_wgpu::{Rate, Resolve};
use glam::{Vec2, Vec3};
use std::io::{IsTerminal, Write};
use std::time::Instant;

use super::render_args::RenderArgs;
use super::sheet::{Rendered, contact_sheet, table};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

/// Runs `render`.
pub fn run(args: RenderArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let (w, h) = args.size;
    args.check()?;
    let scene = args.scene.scene(args.lights, args.seed)?;
    let dir = OutputDir::create(&args.out, args.force).map_err(bad)?;
    let start = Instant::now();
    let gpu = Gpu::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let prefilter = args.prefilter.prefilter();
    let pipeline = Renderer::new(&gpu, &scene, w, h)?;
    let modes = args.modes();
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
    // A rate mode's warm-up keeps its buffers: the lighting pass's rate
    // bits are its rate map.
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
