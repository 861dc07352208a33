//! Plots as PNG: plotters draws the axes, grid, lines and points into an
//! RGB buffer; the labels are drawn with the 5×7 bitmap font
//! ([`crate::output::font`]), since CI machines have no font files.

use crate::output::Image;
use crate::output::font::{HEIGHT, text_width};
use plotters::prelude::*;

/// One series of a plot.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// RGB color.
    pub color: [u8; 3],
    /// `(x, y)` points.
    pub points: Vec<(f64, f64)>,
    /// Join the points with a line (else points only).
    pub line: bool,
    /// Label each point with this text (same length as `points`), or none.
    pub point_labels: Vec<String>,
}

/// A vertical marker at `x`, labelled.
#[derive(Debug, Clone)]
pub struct Marker {
    /// Where.
    pub x: f64,
    /// Its label.
    pub label: String,
    /// RGB color.
    pub color: [u8; 3],
}

/// A plot's description.
#[derive(Debug, Clone)]
pub struct Plot {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// Logarithmic x axis (base 2 ticks).
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// The series.
    pub series: Vec<Series>,
    /// Vertical markers.
    pub markers: Vec<Marker>,
}

const W: u32 = 760;
const H: u32 = 460;
const LEFT: u32 = 70;
const RIGHT: u32 = 20;
const TOP: u32 = 36;
const BOTTOM: u32 = 50;

fn ticks(lo: f64, hi: f64, log: bool) -> Vec<f64> {
    if log {
        let (a, b) = (lo.log2().floor() as i32, hi.log2().ceil() as i32);
        let step = ((b - a) / 8).max(1);
        (a..=b).step_by(step as usize).map(|e| 2f64.powi(e)).filter(|v| *v >= lo * 0.999 && *v <= hi * 1.001).collect()
    } else {
        let span = (hi - lo).max(1e-12);
        let raw = span / 6.0;
        let mag = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
        let first = (lo / step).ceil() * step;
        (0..=12).map(|k| first + k as f64 * step).filter(|v| *v <= hi + 1e-9 * span).collect()
    }
}

fn fmt(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else if v.abs() >= 1.0 {
        format!("{v:.1}").trim_end_matches(".0").to_string()
    } else if v.abs() >= 0.01 {
        format!("{v:.3}").trim_end_matches('0').to_string()
    } else {
        format!("{v:.1e}")
    }
}

impl Plot {
    /// Draws the plot.
    pub fn draw(&self) -> Result<Image, String> {
        let all: Vec<(f64, f64)> = self.series.iter().flat_map(|s| s.points.iter().copied()).collect();
        if all.is_empty() {
            return Err(format!("{}: nothing to plot", self.title));
        }
        let pos = |v: f64, log: bool| if log { v > 0.0 } else { v.is_finite() };
        let xs: Vec<f64> =
            all.iter().map(|p| p.0).chain(self.markers.iter().map(|m| m.x)).filter(|v| pos(*v, self.log_x)).collect();
        let ys: Vec<f64> = all.iter().map(|p| p.1).filter(|v| pos(*v, self.log_y)).collect();
        let range = |v: &[f64], log: bool| {
            let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
            if log {
                (lo / 1.25, hi * 1.25)
            } else {
                let pad = ((hi - lo) * 0.08).max(hi.abs() * 0.05).max(1e-9);
                ((lo - pad).min(if lo >= 0.0 { 0.0 } else { lo - pad }), hi + pad)
            }
        };
        let (x0, x1) = range(&xs, self.log_x);
        let (y0, y1) = range(&ys, self.log_y);
        let mut img = Image { width: W, height: H, rgb: vec![255; (W * H * 3) as usize] };
        let mut pixel_of = Vec::new();
        {
            let root = BitMapBackend::with_buffer(&mut img.rgb, (W, H)).into_drawing_area();
            let area = root.margin(TOP, BOTTOM, LEFT, RIGHT);
            let (lx, ly) = (self.log_x, self.log_y);
            macro_rules! draw {
                ($xr:expr, $yr:expr) => {{
                    let mut chart = ChartBuilder::on(&area).build_cartesian_2d($xr, $yr).map_err(|e| e.to_string())?;
                    chart
                        .configure_mesh()
                        .x_labels(0)
                        .y_labels(0)
                        .light_line_style(RGBColor(235, 235, 235))
                        .bold_line_style(RGBColor(210, 210, 210))
                        .axis_style(RGBColor(90, 90, 90))
                        .draw()
                        .map_err(|e| e.to_string())?;
                    for m in &self.markers {
                        let c = RGBColor(m.color[0], m.color[1], m.color[2]);
                        chart
                            .draw_series(LineSeries::new([(m.x, y0), (m.x, y1)], c.stroke_width(1)))
                            .map_err(|e| e.to_string())?;
                    }
                    for s in &self.series {
                        let c = RGBColor(s.color[0], s.color[1], s.color[2]);
                        let pts: Vec<(f64, f64)> =
                            s.points.iter().copied().filter(|p| pos(p.0, lx) && pos(p.1, ly)).collect();
                        if s.line {
                            chart
                                .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                                .map_err(|e| e.to_string())?;
                        }
                        chart
                            .draw_series(pts.iter().map(|p| Circle::new(*p, 4, c.filled())))
                            .map_err(|e| e.to_string())?;
                    }
                    let at = |x: f64, y: f64| chart.backend_coord(&(x, y));
                    for t in ticks(x0, x1, lx) {
                        pixel_of.push(('x', t, at(t, y0)));
                    }
                    for t in ticks(y0, y1, ly) {
                        pixel_of.push(('y', t, at(x0, t)));
                    }
                    for m in &self.markers {
                        pixel_of.push(('m', m.x, at(m.x, y1)));
                    }
                    for (k, s) in self.series.iter().enumerate() {
                        for (i, p) in s.points.iter().enumerate() {
                            if pos(p.0, lx) && pos(p.1, ly) {
                                pixel_of.push(('p', (k * 10_000 + i) as f64, at(p.0, p.1)));
                            }
                        }
                    }
                }};
            }
            match (lx, ly) {
                (false, false) => draw!(x0..x1, y0..y1),
                (true, false) => draw!((x0..x1).log_scale(), y0..y1),
                (false, true) => draw!(x0..x1, (y0..y1).log_scale()),
                (true, true) => draw!((x0..x1).log_scale(), (y0..y1).log_scale()),
            }
            root.present().map_err(|e| e.to_string())?;
        }
        let grey = [70, 70, 70];
        img.text(LEFT as i32, 8, &self.title, 2, [20, 20, 20]);
        let xl = text_width(&self.x_label, 1);
        img.text(((W - xl) / 2) as i32, (H - 16) as i32, &self.x_label, 1, grey);
        img.text(4, (TOP - 12) as i32, &self.y_label, 1, grey);
        // Whatever a point label must not cover: the title, the legend,
        // the markers' labels (pushed as they are drawn) and the points.
        let legend_width = self.series.iter().map(|s| text_width(&s.name, 1)).max().unwrap_or(0) as i32;
        let mut taken = vec![
            Rect::at(LEFT as i32, 8, text_width(&self.title, 2) as i32, 2 * HEIGHT as i32),
            Rect::at(
                W as i32 - RIGHT as i32 - 22 - legend_width,
                TOP as i32 + 4,
                legend_width + 22,
                10 * self.series.len() as i32 + 2,
            ),
        ];
        let (mut anchors, mut points) = (Vec::new(), Vec::new());
        let mut marker_row = 0;
        for (kind, v, (px, py)) in pixel_of {
            match kind {
                'x' => {
                    let s = fmt(v);
                    img.text(px - text_width(&s, 1) as i32 / 2, py + 6, &s, 1, grey);
                }
                'y' => {
                    let s = fmt(v);
                    img.text(px - text_width(&s, 1) as i32 - 6, py - HEIGHT as i32 / 2, &s, 1, grey);
                }
                'm' => {
                    if let Some(m) = self.markers.iter().find(|m| m.x == v) {
                        let y = py + 2 + 9 * marker_row;
                        img.text(px + 3, y, &m.label, 1, m.color);
                        taken.push(Rect::at(px + 3, y, text_width(&m.label, 1) as i32, HEIGHT as i32));
                        marker_row = (marker_row + 1) % 4;
                    }
                }
                _ => {
                    let (k, i) = (v as usize / 10_000, v as usize % 10_000);
                    points.push((px, py));
                    if let Some(l) = self.series[k].point_labels.get(i).filter(|l| !l.is_empty()) {
                        anchors.push((px, py, l.as_str(), self.series[k].color));
                    }
                }
            }
        }
        let bounds = Rect::at(0, 0, W as i32, H as i32 - BOTTOM as i32 + 18);
        let sizes: Vec<(i32, i32)> = anchors.iter().map(|a| (text_width(a.2, 1) as i32, HEIGHT as i32)).collect();
        let at: Vec<(i32, i32)> = anchors.iter().map(|a| (a.0, a.1)).collect();
        let dots: Vec<Rect> = points.iter().map(|&(x, y)| Rect::at(x - 4, y - 4, 9, 9)).collect();
        for (a, r) in anchors.iter().zip(place_labels(&at, &sizes, &taken, &dots, bounds)) {
            if let Some(r) = r {
                img.text(r.x0, r.y0, a.2, 1, a.3);
            }
        }
        // Legend, top right.
        for (k, s) in self.series.iter().enumerate() {
            let y = TOP as i32 + 6 + 10 * k as i32;
            let x = (W - RIGHT - 10 - text_width(&s.name, 1)) as i32;
            for dy in 0..5 {
                for dx in 0..8 {
                    img.set((x - 12 + dx) as u32, (y + 1 + dy) as u32, s.color);
                }
            }
            img.text(x, y, &s.name, 1, s.color);
        }
        Ok(img)
    }
}

/// A label's box in image pixels, `[x0, x1) × [y0, y1)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    /// The box of `w × h` pixels at `(x, y)`.
    pub fn at(x: i32, y: i32, w: i32, h: i32) -> Rect {
        Rect { x0: x, y0: y, x1: x + w, y1: y + h }
    }

    /// Whether the two boxes share a pixel, or come within [`LABEL_GAP`]
    /// of each other.
    pub fn touches(&self, o: &Rect) -> bool {
        self.x0 < o.x1 + LABEL_GAP
            && o.x0 < self.x1 + LABEL_GAP
            && self.y0 < o.y1 + LABEL_GAP
            && o.y0 < self.y1 + LABEL_GAP
    }

    fn inside(&self, o: &Rect) -> bool {
        self.x0 >= o.x0 && self.y0 >= o.y0 && self.x1 <= o.x1 && self.y1 <= o.y1
    }
}

/// Pixels kept clear around a label: one glyph column of the 5×7 font's
/// advance, so two labels never read as one word.
pub const LABEL_GAP: i32 = 1;

/// Where each point's label goes (`at` its point, `sizes` its box), in
/// order, so that no two labels touch and none touches `taken` (the
/// title, the legend, the markers' labels); a label first tries to keep off
/// every point's `dots` too. The candidates are to the right of the point,
/// left, above, below and the diagonals, then the same farther out; a
/// label that fits nowhere is `None` (not drawn: its series' legend still
/// names it).
pub fn place_labels(
    at: &[(i32, i32)],
    sizes: &[(i32, i32)],
    taken: &[Rect],
    dots: &[Rect],
    bounds: Rect,
) -> Vec<Option<Rect>> {
    let mut placed: Vec<Rect> = Vec::new();
    let mut out = Vec::with_capacity(at.len());
    for (&(x, y), &(w, h)) in at.iter().zip(sizes) {
        let mut candidates = Vec::new();
        for reach in [6, 14, 24, 36] {
            candidates.extend([
                (x + reach, y - h / 2),
                (x - reach - w, y - h / 2),
                (x - w / 2, y - reach - h),
                (x - w / 2, y + reach),
                (x + reach, y - reach - h),
                (x + reach, y + reach),
                (x - reach - w, y - reach - h),
                (x - reach - w, y + reach),
            ]);
        }
        let free = |r: &Rect, with_dots: bool| {
            r.inside(&bounds)
                && !placed.iter().chain(taken).any(|o| r.touches(o))
                && !(with_dots && dots.iter().any(|o| r.touches(o)))
        };
        let boxes: Vec<Rect> = candidates.iter().map(|&(cx, cy)| Rect::at(cx, cy, w, h)).collect();
        let chosen = boxes.iter().find(|r| free(r, true)).or_else(|| boxes.iter().find(|r| free(r, false))).copied();
        if let Some(r) = chosen {
            placed.push(r);
        }
        out.push(chosen);
    }
    out
}

/// The least-squares line `y = a + b x` through `points`: `(a, b)`.
pub fn fit_line(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    if n < 2.0 {
        return (points.first().map_or(0.0, |p| p.1), 0.0);
    }
    let (sx, sy) = points.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / n, sy / n);
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (my - b * mx, b)
}
