//! The report's plots: error against shading time (Pareto) and shading time
//! against samples, lights and resolution.

use super::Report;
use super::plot::{Marker, Plot, Series};
use crate::output::Image;
use agaa_wgpu::{Method, Mode, Output, Rate, Split};

const RED: [u8; 3] = [200, 50, 40];
const BLUE: [u8; 3] = [40, 90, 200];
const GREEN: [u8; 3] = [30, 150, 60];
const GREY: [u8; 3] = [120, 120, 120];
const ORANGE: [u8; 3] = [220, 130, 20];
const PURPLE: [u8; 3] = [130, 50, 170];
const TEAL: [u8; 3] = [60, 175, 185];
const PINK: [u8; 3] = [225, 110, 185];

impl Report {
    /// FLIP against shading time, every mode with per-sample colors a
    /// point; the seed's ratios and the ideal ratio marked for the default
    /// AGAA modes.
    pub fn pareto(&self) -> Result<Image, String> {
        // One series per family, the legend naming it; labels only on the
        // points the docs discuss (SSAA and the two default AGAA modes at
        // each count), the sample count alone: the series' colour says which.
        let rows = |f: &dyn Fn(&super::ModeRow) -> bool| -> Vec<&super::ModeRow> {
            self.rows.iter().filter(|r| r.mode.output == Output::Samples && f(r)).collect()
        };
        let family = |name: &str, color: [u8; 3], rows: Vec<&super::ModeRow>, labelled: bool, line: bool| Series {
            name: name.into(),
            color,
            points: rows.iter().map(|r| (r.time.shading_ms[0], r.flip)).collect(),
            line,
            point_labels: if labelled {
                rows.iter().map(|r| format!("{}x", r.mode.samples)).collect()
            } else {
                Vec::new()
            },
        };
        let is_default = |r: &super::ModeRow| r.mode == super::default_agaa(r.mode.samples);
        let is_aggregated_default = |r: &super::ModeRow| r.mode == super::default_agaa(r.mode.samples).aggregated();
        let fixed = |r: &super::ModeRow| matches!(r.mode.method, Method::Agaa { split: Split::Fixed, .. });
        let mut series = vec![
            family("SSAA", RED, rows(&|r| r.prefilter && r.mode.method == Method::Ssaa), true, true),
            family("AGAA default", PURPLE, rows(&|r| r.prefilter && is_default(r)), true, false),
            family(
                "AGAA aggregated, default NDF and split",
                BLUE,
                rows(&|r| r.prefilter && is_aggregated_default(r)),
                true,
                false,
            ),
            family(
                "AGAA aggregated, other NDFs and splits",
                TEAL,
                rows(&|r| {
                    r.prefilter
                        && r.mode.is_agaa()
                        && r.mode.rate == Rate::Aggregated
                        && !is_aggregated_default(r)
                        && !fixed(r)
                }),
                false,
                false,
            ),
            family("AGAA fixed two aggregates", GREY, rows(&|r| r.prefilter && fixed(r)), false, false),
            family(
                "AGAA other rate thresholds",
                PINK,
                rows(&|r| r.mode.rate != Rate::Aggregated && !is_default(r)),
                false,
                false,
            ),
            family("the sample-level pre-filter of the talk", ORANGE, rows(&|r| !r.prefilter), false, false),
        ];
        let mut markers = Vec::new();
        let mut ideal = Vec::new();
        for (n, seed) in [(4u32, 1.65), (8, 2.6)] {
            if let (Some(s), Some(r)) = (self.row(Mode::ssaa(n), true), self.row(super::default_agaa(n), true)) {
                let t = s.time.shading_ms[0];
                markers.push(Marker { x: t / seed, label: format!("seed {n}x: SSAA/{seed}"), color: GREEN });
                if let Some(i) = self.ideal(r) {
                    ideal.push((t / i, r.flip));
                }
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
            title: "FLIP against shading time".into(),
            x_label: "shading ms, every pass after the fill (median)".into(),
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
                    ("scaling_samples.png", "Shading time against samples per pixel", "samples per pixel", true)
                }
                "lights" => ("scaling_lights.png", "Shading time against point lights", "point lights", true),
                _ => ("scaling_resolution.png", "Shading time against resolution", "megapixels", false),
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
                y_label: "shading ms".into(),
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
