//! Calibrating the pre-filters' free parameters against the ground truth
//! (`agaa-bench calibrate`): each parameter swept on its own around the
//! defaults, at the level it acts, on the calibration view (the default
//! scene) and judged on the validation view ([`Scene::validation`]), both
//! against their own ground truth ([`crate::measure::truth`]).
//!
//! Sample level (the G-buffer fill: SSAA and AGAA alike): the share of
//! Toksvig's widening, Kaplanyan's boost and largest footprint, and whether
//! the seed's `sqrt(R² + v)` acts on perceptual roughness R or on α.
//! Aggregate level (the lighting pass: AGAA only): the share of each NDF
//! filter's widening ([`crate::pipeline::renderer::Renderer::set_spread_scale`]).
//! The error is FLIP of the displayed image over the whole frame and over
//! the crops of the door (the normal map, Toksvig's case) and the pipe (the
//! curvature, Kaplanyan's).

use crate::gpu::Gpu;
use crate::measure::truth::truth;
use crate::measure::{display, flip};
use crate::pipeline::reference::TRUTH_SIDE;
use crate::pipeline::renderer::Renderer;
use crate::report::{crop_rect, default_agaa};
use crate::scene::Scene;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::Error;
use agaa_wgpu::{DEFAULT_SPLIT, Mode, Resolve};
use glam::{Vec2, Vec3};

/// One setting's errors: FLIP over the frame, the door and the pipe, on the
/// calibration and the validation view.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// The parameter and its value, as printed.
    pub setting: String,
    /// The mode measured.
    pub mode: Mode,
    /// `[frame, door, pipe]` FLIP on the calibration view.
    pub calibration: [f64; 3],
    /// The same on the validation view.
    pub validation: [f64; 3],
}

/// A parameter's sweep: its settings' errors, and which it chose.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// What is swept.
    pub parameter: &'static str,
    /// Every setting, for every mode measured.
    pub rows: Vec<Measured>,
}

impl Sweep {
    /// The setting with the smallest calibration-view FLIP over the frame,
    /// summed over the modes measured.
    pub fn best(&self) -> Option<&str> {
        let mut settings: Vec<&str> = self.rows.iter().map(|r| r.setting.as_str()).collect();
        settings.dedup();
        settings.into_iter().min_by(|a, b| {
            let total = |s: &str| self.rows.iter().filter(|r| r.setting == s).map(|r| r.calibration[0]).sum::<f64>();
            total(a).total_cmp(&total(b))
        })
    }
}

/// A view: its scene, pipeline and displayed ground truth.
struct View {
    scene: Scene,
    pipeline: Renderer,
    truth: Vec<Vec3>,
    resolve: Resolve,
}

impl View {
    fn new(gpu: &Gpu, scene: Scene, size: (u32, u32), resolve: Resolve) -> Result<View, Error> {
        let pipeline = Renderer::new(gpu, &scene, size.0, size.1)?;
        let truth = display(&truth(gpu, &scene, &pipeline, TRUTH_SIDE, Vec2::ZERO, resolve)?.0);
        Ok(View { scene, pipeline, truth, resolve })
    }

    /// FLIP over the frame, the door and the pipe.
    fn error(&self, gpu: &Gpu, mode: Mode, prefilter: Prefilter) -> Result<[f64; 3], Error> {
        let (w, h) = (self.pipeline.width, self.pipeline.height);
        let mode = mode.with_resolve(self.resolve);
        let image = display(&self.pipeline.render(gpu, mode, prefilter, Vec2::ZERO)?.image);
        let (whole, _) = flip(&self.truth, &image, w, h);
        let crop = |name: &str| -> f64 {
            let Some(region) = self.scene.regions.iter().find(|r| r.name == name) else { return 0.0 };
            let (x0, y0, c) = crop_rect(&self.scene, w, h, region.at);
            let pick = |img: &[Vec3]| -> Vec<Vec3> {
                (y0..y0 + c).flat_map(|y| (x0..x0 + c).map(move |x| img[(y * w + x) as usize])).collect()
            };
            flip(&pick(&self.truth), &pick(&image), c, c).0
        };
        Ok([whole, crop("door"), crop("pipe")])
    }
}

/// Every sweep at `size`, the truth and the modes resolved as `resolve`.
/// `progress` is told each step's name.
pub fn calibrate(
    gpu: &Gpu,
    size: (u32, u32),
    lights: usize,
    resolve: Resolve,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Sweep>, Error> {
    progress("ground truths");
    let mut views = [
        View::new(gpu, Scene::default_scene(lights, crate::scene::DEFAULT_SEED), size, resolve)?,
        View::new(gpu, Scene::validation(lights), size, resolve)?,
    ];
    // AGAA aggregated: the pre-filter is calibrated for what aggregating
    // does, which the per-pixel rate would hide.
    let sample_modes = [Mode::ssaa(4), default_agaa(4).aggregated(), Mode::ssaa(8), default_agaa(8).aggregated()];
    let mut measure = |views: &mut [View; 2], setting: String, mode: Mode, prefilter: Prefilter, spread: f32| {
        progress(&format!("{setting} {}", mode.name()));
        for v in views.iter_mut() {
            v.pipeline.set_spread_scale(spread);
        }
        let row = Measured {
            setting,
            mode,
            calibration: views[0].error(gpu, mode, prefilter)?,
            validation: views[1].error(gpu, mode, prefilter)?,
        };
        Ok::<_, Error>(row)
    };
    let mut sweeps = Vec::new();
    let on = Prefilter::TALK;
    let sample_sweeps: [(&'static str, Vec<(String, Prefilter)>); 5] = [
        (
            "Toksvig's share (sample level)",
            [0.0f32, 0.25, 0.5, 1.0, 2.0]
                .iter()
                .map(|&s| (format!("{s}"), Prefilter { toksvig_scale: s, ..on }))
                .collect(),
        ),
        (
            "Kaplanyan's boost",
            [0.0f32, 0.5, 1.0, 2.0, 4.0]
                .iter()
                .map(|&b| (format!("{b}"), Prefilter { kaplanyan_boost: b, ..on }))
                .collect(),
        ),
        (
            "Kaplanyan's largest footprint",
            [0.1f32, 0.3, 1.0]
                .iter()
                .map(|&f| (format!("{f}"), Prefilter { kaplanyan_max_footprint: f, ..on }))
                .collect(),
        ),
        (
            "Kaplanyan's sqrt(R² + v) on",
            vec![
                ("α".to_string(), on),
                ("R".to_string(), Prefilter { kaplanyan_on_roughness: true, ..on }),
                ("off".to_string(), Prefilter { kaplanyan: false, ..on }),
            ],
        ),
        (
            "the normal map's level",
            vec![
                ("mip at the sample's footprint".to_string(), on),
                ("finest".to_string(), Prefilter { finest: true, ..on }),
            ],
        ),
    ];
    for (parameter, settings) in sample_sweeps {
        let mut rows = Vec::new();
        for (setting, prefilter) in settings {
            for mode in sample_modes {
                rows.push(measure(&mut views, setting.clone(), mode, prefilter, 1.0)?);
            }
        }
        sweeps.push(Sweep { parameter, rows });
    }
    // The aggregate level on top of the sample level as calibrated, and on
    // top of none (the samples unfiltered, the spread only the aggregate's).
    let chosen = chosen_prefilter(&sweeps);
    let mut levels = vec![("aggregate NDF widening share, samples pre-filtered as chosen", chosen)];
    if chosen.toksvig || chosen.kaplanyan || chosen.finest {
        levels.push(("aggregate NDF widening share, samples unfiltered", Prefilter::OFF));
    }
    for (parameter, prefilter) in levels {
        let mut rows = Vec::new();
        for k in [0.0f32, 0.1, 0.2, 0.3, 0.5, 1.0] {
            for mode in [
                Mode::agaa(8, NdfMode::Toksvig, DEFAULT_SPLIT),
                Mode::agaa(8, NdfMode::Sggx, DEFAULT_SPLIT),
                Mode::agaa(8, NdfMode::SggxAniso, DEFAULT_SPLIT),
                Mode::agaa(4, NdfMode::SggxAniso, DEFAULT_SPLIT),
            ] {
                rows.push(measure(&mut views, format!("{k}"), mode, prefilter, k)?);
            }
        }
        sweeps.push(Sweep { parameter, rows });
    }
    Ok(sweeps)
}

/// The sample-level pre-filter the first four sweeps choose, each parameter
/// at its best setting.
pub fn chosen_prefilter(sweeps: &[Sweep]) -> Prefilter {
    let mut p = Prefilter::TALK;
    let best = |i: usize| sweeps.get(i).and_then(|s| s.best()).unwrap_or("");
    if let Ok(v) = best(0).parse() {
        p.toksvig_scale = v;
    }
    if let Ok(v) = best(1).parse() {
        p.kaplanyan_boost = v;
    }
    if let Ok(v) = best(2).parse() {
        p.kaplanyan_max_footprint = v;
    }
    match best(3) {
        "R" => p.kaplanyan_on_roughness = true,
        "off" => p.kaplanyan = false,
        _ => {}
    }
    p.finest = best(4) == "finest";
    p.toksvig = p.toksvig_scale != 0.0;
    p
}

/// The sweeps as Markdown.
pub fn markdown(sweeps: &[Sweep], size: (u32, u32), resolve: Resolve) -> String {
    let mut s = format!(
        "# agaa calibration\n\n{}×{}, {resolve:?} resolve (truth and modes), each parameter swept alone around the defaults, FLIP against the ground truth (frame / door / pipe), on the calibration view (the default scene) and the validation view (`Scene::validation`: another seed and camera). *Chosen* is the setting with the smallest calibration-view FLIP over the frame, summed over the modes.\n\n",
        size.0, size.1
    );
    for sw in sweeps {
        s.push_str(&format!(
            "## {}\n\nchosen: **{}**\n\n| setting | mode | calibration | validation |\n|---|---|---|---|\n",
            sw.parameter,
            sw.best().unwrap_or("-")
        ));
        for r in &sw.rows {
            let cell = |e: [f64; 3]| format!("{:.4} / {:.4} / {:.4}", e[0], e[1], e[2]);
            s.push_str(&format!(
                "| {} | {} | {} | {} |\n",
                r.setting,
                r.mode.name(),
                cell(r.calibration),
                cell(r.validation)
            ));
        }
        s.push('\n');
    }
    s
}
