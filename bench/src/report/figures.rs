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

impl Report {
    /// FLIP against shading time, every mode with per-sample colors a
    /// point; the seed's ratios and the ideal ratio marked for the default
    /// AGAA modes.
    pub fn pareto(&self) -> Result<Image, String> {
        let mut series = Vec::new();
        let pick = |f: &dyn Fn(&super::ModeRow) -> bool| -> (Vec<(f64, f64)>, Vec<String>) {
            let rows: Vec<&super::ModeRow> =
                self.rows.iter().filter(|r| r.mode.output == Output::Samples && f(r)).collect();
            (rows.iter().map(|r| (r.time.shading_ms[0], r.flip)).collect(), rows.iter().map(|r| r.name()).collect())
        };
        let (p, l) = pick(&|r| r.prefilter && matches!(r.mode.method, Method::Ssaa));
        series.push(Series { name: "SSAA".into(), color: RED, points: p, line: true, point_labels: l });
        let aggregated = |r: &super::ModeRow| r.mode.rate == Rate::Aggregated;
        let (p, l) = pick(&|r| {
            r.prefilter && aggregated(r) && matches!(r.mode.method, Method::Agaa { split, .. } if split != Split::Fixed)
        });
        series.push(Series {
            name: "AGAA adaptive".into(),
            color: BLUE,
            points: p,
            line: false,
            point_labels: l.iter().map(|n| n.trim_start_matches("agaa").to_string()).collect(),
        });
        let (p, _) = pick(&|r| r.prefilter && matches!(r.mode.method, Method::Agaa { split: Split::Fixed, .. }));
        series.push(Series {
            name: "AGAA fixed".into(),
            color: GREY,
            points: p,
            line: false,
            point_labels: Vec::new(),
        });
        let (p, l) = pick(&|r| !aggregated(r));
        series.push(Series {
            name: "AGAA per-pixel rate".into(),
            color: PURPLE,
            points: p,
            line: false,
            point_labels: l.iter().map(|n| n.trim_start_matches("agaa").replace("-ssaa-above", " rate ")).collect(),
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
