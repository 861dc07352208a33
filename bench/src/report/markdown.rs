//! The report's tables: the headline, the per-stage table, every mode, the
//! error split, the scaling fits and the lights-heavy variant, in Markdown,
//! and every mode as CSV.

use super::alu::{ALU_REPEATS, DISTANCES_PER_SAMPLE};
use super::roofline::{is_roofline_mode, roofline_rows};
use super::{HEADLINE_SAMPLES, ModeRow, Report, Timings, headline};
use crate::pipeline::frame::SHADING_PASSES;
use agaa_wgpu::{Method, Mode, Output, Rate};

fn ratio_cell(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.2}x"))
}

fn output_name(o: Output) -> &'static str {
    match o {
        Output::Samples => "samples",
        Output::Aggregates => "aggregates",
        Output::Resolved => "resolved",
    }
}

impl Report {
    fn lit_once(&self, r: &ModeRow) -> f64 {
        100.0 * r.pixels_lit_once as f64 / (self.options.size.0 * self.options.size.1) as f64
    }

    /// The table as CSV (one row per mode).
    pub fn csv(&self) -> String {
        let mut s = String::from(
            "mode,samples,method,ndf,split,output,prefilter,shading_ms,shading_ms_q1,shading_ms_q3,fill_ms,light_ms,light_ms_q1,light_ms_q3,light_unlit_ms,merge_ms,resolve_ms,frame_ms,ratio_vs_ssaa,ideal_ratio,points_ratio,lit_once,flip,flip_float,psnr_db,flicker,extra_bytes_per_pixel,talk_bytes_per_pixel,rate_threshold,lit_per_sample\n",
        );
        for r in &self.rows {
            let (method, ndf, split) = match r.mode.method {
                Method::Ssaa => ("ssaa", "-".to_string(), "-".to_string()),
                Method::Agaa { ndf, split } => {
                    ("agaa", format!("{ndf:?}").to_lowercase(), format!("{split:?}").to_lowercase())
                }
            };
            let t = &r.time;
            let pass = |p: &str| t.pass_ms.get(p).copied().unwrap_or(0.0);
            s.push_str(&format!(
                "{},{},{method},{ndf},{split},{},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{},{},{:.4},{:.4},{:.6},{:.6},{:.3},{:.6},{},{},{},{:.4}\n",
                r.name(),
                r.mode.samples,
                output_name(r.mode.output),
                r.prefilter,
                t.shading_ms[0],
                t.shading_ms[1],
                t.shading_ms[2],
                pass("fill"),
                t.light_ms[0],
                t.light_ms[1],
                t.light_ms[2],
                t.unlit_ms,
                pass("merge"),
                pass("resolve"),
                t.frame_ms,
                self.ratio(r).map_or(String::new(), |v| format!("{v:.4}")),
                self.ideal(r).map_or(String::new(), |v| format!("{v:.4}")),
                self.points_ratio(r),
                self.lit_once(r) / 100.0,
                r.flip,
                r.flip_float,
                r.psnr,
                r.flicker,
                r.mode.extra_bytes(),
                r.mode.talk_bytes().map_or(String::new(), |b| b.to_string()),
                match r.mode.rate {
                    Rate::Aggregated => String::new(),
                    Rate::Above(t) => t.get().to_string(),
                },
                r.pixels_per_sample as f64 / (self.options.size.0 * self.options.size.1) as f64,
            ));
        }
        s
    }

    /// The per-pixel rate's curve in Markdown: at each count the default
    /// AGAA mode aggregated and at each rate threshold, against SSAA at the
    /// same count.
    pub fn rate_table(&self) -> String {
        let mut s = String::from(
            "The default AGAA mode with the pixels whose predicted aggregation error (`agaa_math::stages::aggregation_error`) \
             is above a threshold lit sample by sample (`Mode::with_rate`; – is always aggregated), against SSAA at the same \
             count.\n\n| mode | threshold | lit per sample | shading ms | vs SSAA same N | FLIP | FLIP / SSAA same N | FLIP float | float / SSAA same N | flicker |\n\
             |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        );
        let pixels = (self.options.size.0 * self.options.size.1) as f64;
        for &n in &self.options.samples {
            let ssaa = self.row(Mode::ssaa(n), true);
            for r in self.rows.iter().filter(|r| {
                r.prefilter
                    && r.mode.samples == n
                    && (r.mode == super::default_agaa(n).aggregated() || r.mode.rate != Rate::Aggregated)
            }) {
                let (threshold, share) = match r.mode.rate {
                    Rate::Aggregated => ("–".to_string(), "0.0%".to_string()),
                    Rate::Above(t) => {
                        (format!("{}", t.get()), format!("{:.1}%", 100.0 * r.pixels_per_sample as f64 / pixels))
                    }
                };
                s.push_str(&format!(
                    "| {} | {threshold} | {share} | {:.1} | {} | {:.4} | {} | {:.4} | {} | {:.5} |\n",
                    r.name(),
                    r.time.shading_ms[0],
                    ratio_cell(self.ratio(r)),
                    r.flip,
                    ssaa.map_or("–".into(), |q| format!("{:.2}", r.flip / q.flip)),
                    r.flip_float,
                    ssaa.map_or("–".into(), |q| format!("{:.2}", r.flip_float / q.flip_float)),
                    r.flicker
                ));
            }
        }
        s.push('\n');
        s
    }

    /// The headline table (4×, 8×, 16×) in Markdown.
    pub fn headline_table(&self) -> String {
        let mut s = String::from(
            "| mode | shading ms (IQR) | light pass ms | vs SSAA same N | ideal | lit once | FLIP | PSNR dB | extra B/px | talk's B/px |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        );
        for n in HEADLINE_SAMPLES {
            for r in self.rows.iter().filter(|r| r.mode.samples == n && headline(&r.mode) && r.prefilter) {
                let t = &r.time;
                s.push_str(&format!(
                    "| {} | {:.1} ({:.1}–{:.1}) | {:.1} | {} | {} | {:.1}% | {:.4} | {:.2} | {} | {} |\n",
                    r.name(),
                    t.shading_ms[0],
                    t.shading_ms[1],
                    t.shading_ms[2],
                    t.light_ms[0],
                    ratio_cell(self.ratio(r)),
                    ratio_cell(self.ideal(r)),
                    self.lit_once(r),
                    r.flip,
                    r.psnr,
                    r.mode.extra_bytes(),
                    r.mode.talk_bytes().map_or("-".into(), |b| b.to_string())
                ));
            }
        }
        s
    }

    /// Milliseconds per pass of SSAA and the default AGAA at the headline
    /// counts, with each output layout, in Markdown.
    pub fn stage_table(&self) -> String {
        let mut s = stage_header();
        for n in HEADLINE_SAMPLES {
            let modes = [
                Mode::ssaa(n),
                Mode::ssaa(n).with_output(Output::Resolved),
                super::default_agaa(n).aggregated(),
                super::default_agaa(n).aggregated().with_output(Output::Aggregates),
                super::default_agaa(n),
                super::default_agaa(n).with_output(Output::Resolved),
            ];
            for r in modes.iter().filter_map(|m| self.row(*m, true)) {
                s.push_str(&stage_cells(&r.name(), &r.time, self.ratio(r)));
            }
        }
        s
    }

    /// The lights-heavy variant's table in Markdown.
    pub fn heavy_table(&self) -> String {
        let h = &self.heavy;
        let mut s = format!(
            "{} point lights with 1.2× the radii (`Scene::lights_heavy`); each 8×8 tile's lighting pass sees {} to {} of them (median {}), counted by the culling's Rust twin on the G-buffer (`tile_light_counts`).\n\n{}",
            h.lights,
            h.tile_lights[0],
            h.tile_lights[2],
            h.tile_lights[1],
            stage_header()
        );
        for (mode, t, _) in &h.rows {
            let ssaa = h.rows.iter().find(|(m, _, _)| *m == Mode::ssaa(mode.samples)).map(|(_, t, _)| t.shading_ms[0]);
            let ratio = ssaa.map(|b| b / t.shading_ms[0].max(1e-9));
            s.push_str(&stage_cells(&mode.name(), t, ratio));
        }
        s
    }

    /// The main measurements' scene, as the report names it.
    pub fn scene_name(&self) -> String {
        match self.options.scene.as_ref().and_then(|s| s.asset.as_ref()) {
            Some(a) => format!("The glTF scene `{}` (content hash {:016x})", a.0.name, a.0.content_hash),
            None => "The default scene".into(),
        }
    }

    /// The whole report in Markdown (plots referenced by file name).
    pub fn markdown(&self, command: &str, machine: &str, commit: &str) -> String {
        let o = &self.options;
        let mut s = format!(
            "# agaa report\n\n{}, {}×{}, {} point lights and the shadowed sun, {} timed runs per mode (median; IQR in brackets), \
             seed {:#x}.\n\n- command: `{command}`\n- commit: {commit}\n- machine: {machine}\n- adapter: {}\n\n\
             Every error is against the ground truth: {}² samples per pixel, no sample-level pre-filtering, the normal map at its \
             finest level, the seed's tone-mapped resolve (`measure::truth`, cached under `target/agaa/truth/`). Converged: FLIP \
             against {}² samples is {:.4}, {:.2} of the smallest mode error it judges ({:.4}).\n\n",
            self.scene_name(),
            o.size.0,
            o.size.1,
            o.scene.as_ref().map_or(o.lights, |s| s.lights.len()),
            o.runs,
            o.seed,
            self.adapter,
            crate::pipeline::reference::TRUTH_SIDE,
            crate::pipeline::reference::CONVERGENCE_SIDE,
            self.convergence,
            self.convergence / self.smallest_error().max(1e-12),
            self.smallest_error()
        );
        s.push_str("## Headline (4×, 8×, 16×)\n\n");
        s.push_str(&self.headline_table());
        s.push_str(
            "\n*Shading* is every pass after the G-buffer fill: the lighting pass (AGAA's clustering, aggregation, lighting and \
             merge are all in it; SSAA lights every sample and adds its emissive) and the resolve. The ratio is SSAA's shading time \
             at the same N over the mode's, both from this run. *Ideal* is what that ratio would be if the mode cost SSAA's time \
             minus the lighting of the points it does not light (SSAA's lighting pass lit against unlit): the per-sample loading, \
             merging and resolving stay, so it is the most that lighting fewer points buys on this device. *Extra B/px* is what the \
             mode allocates beyond SSAA at the same N (AGAA: its metadata; with the talk's merge pass also its two aggregate colors); \
             *talk's B/px* is the talk's accounting of AGAA's overhead, which counts the per-sample merged colors too (26 at 4×). The \
             talk's anchors (UE4, GTX 1080, 1080p): 4× AGAA lighting 1.65× faster than 4× SSAA, 8× 2.6×.\n\n![Pareto](pareto.png)\n\n",
        );
        s.push_str("## Per stage\n\nMedian ms per pass. *samples*: the lighting pass writes the per-sample colors and the resolve pass resolves them (the default); *-aggregates*: the talk's layout, AGAA's lighting pass writes two colors per pixel and a merge pass the per-sample colors; *-resolved*: the lighting pass resolves, no per-sample buffer. *Light unlit* is the lighting pass with its lighting compiled out and everything it loads and builds kept.\n\n");
        s.push_str(&self.stage_table());
        s.push_str("\n## Roofline\n\n");
        s.push_str(&self.roofline_table());
        s.push_str("\n### Per-sample ALU\n\n");
        s.push_str(&self.alu_table());
        if let Some(second) = &self.second {
            s.push_str("\n## Second target\n\nThe headline modes' stages and roofline on the second adapter, in the same run.\n\n");
            s.push_str(&second.markdown(o.size));
        }
        s.push_str("\n## Every mode\n\n| mode | shading ms (IQR) | light pass ms | light unlit | frame ms | vs SSAA | ideal | points | lit once | FLIP | FLIP float | PSNR dB | flicker | extra B/px |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for r in &self.rows {
            let t = &r.time;
            s.push_str(&format!(
                "| {} | {:.1} ({:.1}–{:.1}) | {:.1} | {:.1} | {:.1} | {} | {} | {:.2}x | {:.1}% | {:.4} | {:.4} | {:.2} | {:.5} | {} |\n",
                r.name(),
                t.shading_ms[0],
                t.shading_ms[1],
                t.shading_ms[2],
                t.light_ms[0],
                t.unlit_ms,
                t.frame_ms,
                ratio_cell(self.ratio(r)),
                ratio_cell(self.ideal(r)),
                self.points_ratio(r),
                self.lit_once(r),
                r.flip,
                r.flip_float,
                r.psnr,
                r.flicker,
                r.mode.extra_bytes()
            ));
        }
        s.push_str(&format!(
            "\n*Points* is samples lit by SSAA over points lit by the mode. *Flicker* is the mean over pixels and channels of \
             each pixel's standard deviation, across the {} frames of a sub-pixel camera path, of the mode's displayed (sRGB) \
             image minus the ground truth's along the same path: the mode's own instability, the truth's motion taken out.\n\n",
            o.frames
        ));
        s.push_str("## Per-pixel rate\n\n");
        s.push_str(&self.rate_table());
        s.push_str("## Lights-heavy scene\n\n");
        s.push_str(&self.heavy_table());
        s.push_str("\n## Error decomposed\n\nMean squared error of the displayed image (sRGB, ×10⁴) against the truth, split so that it adds up: *total* = *sampling* (SSAA N against the truth: what the sample count costs) + *aggregation* (AGAA N against SSAA N: what aggregating costs) + *cross* (2 (A − S)·(S − G): negative where aggregating moves toward the truth); FLIP of the mode and of SSAA at the same N beside it.\n\n| mode | region | total | sampling | aggregation | cross | FLIP | SSAA same N FLIP |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
        for d in &self.decompositions {
            for (region, e, fl, ssaa) in &d.regions {
                s.push_str(&format!(
                    "| {} | {region} | {:.3} | {:.3} | {:.3} | {:.3} | {fl:.4} | {ssaa:.4} |\n",
                    d.mode,
                    1e4 * e.total,
                    1e4 * e.sampling,
                    1e4 * e.aggregation,
                    1e4 * e.cross
                ));
            }
        }
        s.push_str("\n## Validation view\n\nThe same measurements on `Scene::validation` (another seed's lights and bumps, another camera) against its own ground truth: nothing here was tuned on it.\n\n| mode | shading ms | FLIP | door | pipe | FLIP float | flicker |\n|---|---:|---:|---:|---:|---:|---:|\n");
        for v in &self.validation {
            s.push_str(&format!(
                "| {} | {:.1} | {:.4} | {:.4} | {:.4} | {:.4} | {:.5} |\n",
                v.mode.name(),
                v.shading_ms,
                v.flip[0],
                v.flip[1],
                v.flip[2],
                v.flip_float,
                v.flicker
            ));
        }
        s.push_str(
            "\n## Goals\n\nEach claim the project makes about AGAA against SSAA, checked on this run's numbers.\n\n",
        );
        for (claim, holds) in self.goals() {
            s.push_str(&format!("- {} {claim}\n", if holds { "holds:" } else { "**does not hold**:" }));
        }
        s.push_str("\n## Scaling (shading ms)\n\n");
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
}

/// The head of a stage table: the columns [`stage_cells`] fills.
pub(super) fn stage_header() -> String {
    format!(
        "| mode | fill | {} | shading | light unlit | lighting (light − unlit) | clustering (unlit − unclustered) | vs SSAA |\n|---|{}\n",
        SHADING_PASSES.join(" | "),
        "---:|".repeat(SHADING_PASSES.len() + 6)
    )
}

/// One row of a stage table.
pub(super) fn stage_cells(name: &str, t: &Timings, ratio: Option<f64>) -> String {
    let pass = |p: &str| t.pass_ms.get(p).map_or("-".into(), |v| format!("{v:.1}"));
    let passes: Vec<String> = SHADING_PASSES.iter().map(|p| pass(p)).collect();
    format!(
        "| {name} | {} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {} |\n",
        pass("fill"),
        passes.join(" | "),
        t.shading_ms[0],
        t.unlit_ms,
        t.light_ms[0] - t.unlit_ms,
        t.unlit_ms - t.unclustered_ms,
        ratio_cell(ratio)
    )
}

impl Report {
    /// The roofline table of the headline modes with each output: every
    /// pass's bytes, its floor at the copy kernel's bandwidth, its time and
    /// the ratio; the lighting pass unlit beside it.
    pub fn roofline_table(&self) -> String {
        let pixels = self.options.size.0 as u64 * self.options.size.1 as u64;
        let rows: Vec<(String, Mode, &Timings)> = self
            .rows
            .iter()
            .filter(|r| r.prefilter && is_roofline_mode(&r.mode))
            .map(|r| (r.name(), r.mode, &r.time))
            .collect();
        roofline_rows(&self.bandwidth, pixels, &rows)
    }
}

impl Report {
    /// The default AGAA mode's per-sample decode and clustering at 8× and
    /// 16× priced by [`Alu`], beside the measured stages.
    pub fn alu_table(&self) -> String {
        let a = &self.alu;
        let pixels = self.options.size.0 as f64 * self.options.size.1 as f64;
        let mut s = format!(
            "Per sample, measured alone ({} evaluations per invocation on inputs built in registers, a baseline that \
             builds and sums the same inputs taken off): the clustering's load of the fields it reads (depth, normal, α², model, emissive bits) {:.3} ns, \
             the aggregation's decode of the material fields it uses {:.3} ns, a `cluster_distance` {:.3} ns, of which the pass runs \
             {DISTANCES_PER_SAMPLE} per sample (two farthest-point sweeps, and one loop for the assignment and the \
             third-model join, which the Mesa targets run at least once for every pixel). *Clustering* is the pass unlit less unclustered; \
             *loads and sums* is the unclustered pass, what stays without any clustering.\n\n\
             | mode | samples per frame | decode ms (est.) | distances ms (est.) | clustering ms | loads and sums ms |\n\
             |---|---:|---:|---:|---:|---:|\n",
            ALU_REPEATS, a.load_ns, a.decode_ns, a.distance_ns
        );
        for n in [8u32, 16] {
            let Some(r) = self.row(super::default_agaa(n).aggregated(), true) else { continue };
            let samples = n as f64 * pixels;
            s.push_str(&format!(
                "| {} | {:.0} | {:.1} | {:.1} | {:.1} | {:.1} |\n",
                r.name(),
                samples,
                samples * (a.load_ns + a.decode_ns) * 1.0e-6,
                samples * DISTANCES_PER_SAMPLE as f64 * a.distance_ns * 1.0e-6,
                r.time.unlit_ms - r.time.unclustered_ms,
                r.time.unclustered_ms
            ));
        }
        s
    }
}
