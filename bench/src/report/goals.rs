//! The claims the project makes about AGAA against SSAA, checked on a
//! report's own numbers: speed counted whole (issue 16's goals), error
//! against the ground truth and on the validation view (issue 17's).

use super::{ModeRow, Report, default_agaa};
use agaa_math::aggregate::NdfMode;
use agaa_wgpu::{DEFAULT_SPLIT, Method, Mode, Output};

/// FLIP of SSAA's line (log-log, through SSAA's points) at `ms`; `None`
/// outside its range.
fn ssaa_line(points: &[(f64, f64)], ms: f64) -> Option<f64> {
    points.windows(2).find(|w| w[0].0 <= ms && ms <= w[1].0).map(|w| {
        let t = (ms.ln() - w[0].0.ln()) / (w[1].0.ln() - w[0].0.ln()).max(1e-12);
        (w[0].1.ln() + t * (w[1].1.ln() - w[0].1.ln())).exp()
    })
}

impl Report {
    /// The smallest FLIP of any mode against the truth (what the truth's
    /// convergence is compared with).
    pub fn smallest_error(&self) -> f64 {
        self.rows.iter().map(|r| r.flip).fold(f64::INFINITY, f64::min)
    }

    /// The AGAA mode at `n` samples (per-sample colors, pre-filtered) with
    /// the smallest FLIP × shading ms: the best error per millisecond.
    pub fn best_agaa(&self, n: u32) -> Option<&ModeRow> {
        self.rows
            .iter()
            .filter(|r| r.mode.is_agaa() && r.mode.samples == n && r.prefilter && r.mode.output == Output::Samples)
            .min_by(|a, b| (a.flip * a.time.shading_ms[0]).total_cmp(&(b.flip * b.time.shading_ms[0])))
    }

    fn main(&self, mode: Mode) -> Option<&ModeRow> {
        self.row(mode, true)
    }

    /// Each claim, and whether this run's numbers bear it out.
    pub fn goals(&self) -> Vec<(String, bool)> {
        let mut out = Vec::new();
        let mut claim = |text: String, holds: Option<bool>| out.push((text, holds.unwrap_or(false)));
        // The aggregated mode's speed, clustering and unlit pass (issue 26:
        // the passes' own floor, no pixel lit sample by sample).
        for (n, goal) in [(4u32, 1.9), (8, 3.5), (16, 6.0)] {
            let r = self.main(default_agaa(n).aggregated());
            let ratio = r.and_then(|r| self.ratio(r));
            claim(
                format!(
                    "{} shading is ≥ {goal}× faster than SSAA {n}×, counted whole (measured {})",
                    default_agaa(n).aggregated().name(),
                    ratio.map_or("-".into(), |v| format!("{v:.2}×"))
                ),
                ratio.map(|v| v >= goal),
            );
        }
        for n in [8u32, 16] {
            let Some(r) = self.main(default_agaa(n).aggregated()) else { continue };
            // A difference below zero is the two medians' noise, not a
            // clustering that costs nothing: the claim is then unmeasured,
            // and does not hold.
            let c = r.time.unlit_ms - r.time.unclustered_ms;
            let share = c / r.time.shading_ms[0].max(1e-9);
            claim(
                format!(
                    "{}: the clustering is ≤ 10% of its shading time (unlit against unlit and unclustered: {c:.1} of {:.1} ms, {:.0}%{})",
                    r.name(),
                    r.time.shading_ms[0],
                    100.0 * share,
                    if c < 0.0 { "; below zero, so unmeasured: noise" } else { "" }
                ),
                Some((0.0..=0.10).contains(&share)),
            );
            if let Some(s) = self.main(Mode::ssaa(n)) {
                claim(
                    format!(
                        "{}: its lighting pass without the lighting is ≤ 1.1 × SSAA {n}×'s ({:.1} vs {:.1} ms)",
                        r.name(),
                        r.time.unlit_ms,
                        s.time.unlit_ms
                    ),
                    Some(r.time.unlit_ms <= 1.1 * s.time.unlit_ms),
                );
            }
        }
        let (agaa8, ssaa8, ssaa4) = (self.main(default_agaa(8)), self.main(Mode::ssaa(8)), self.main(Mode::ssaa(4)));
        if let (Some(a), Some(s8), Some(s4)) = (agaa8, ssaa8, ssaa4) {
            claim(
                format!("{}: FLIP ≤ 1.1 × SSAA 8×'s ({:.4} vs {:.4})", a.name(), a.flip, s8.flip),
                Some(a.flip <= 1.1 * s8.flip),
            );
            claim(
                format!("{}: FLIP below SSAA 4×'s ({:.4} vs {:.4})", a.name(), a.flip, s4.flip),
                Some(a.flip < s4.flip),
            );
            claim(
                format!(
                    "{}: shading cheaper than SSAA 4×'s ({:.1} vs {:.1} ms)",
                    a.name(),
                    a.time.shading_ms[0],
                    s4.time.shading_ms[0]
                ),
                Some(a.time.shading_ms[0] < s4.time.shading_ms[0]),
            );
            claim(
                format!("{}: flicker ≤ SSAA 8×'s ({:.5} vs {:.5})", a.name(), a.flicker, s8.flicker),
                Some(a.flicker <= s8.flicker),
            );
            // Issue 24's.
            claim(
                format!(
                    "{}: FLIP ≤ 1.2 × SSAA 8×'s ({:.4} vs {:.4}; before 8-bit rounding {:.4} vs {:.4})",
                    a.name(),
                    a.flip,
                    s8.flip,
                    a.flip_float,
                    s8.flip_float
                ),
                Some(a.flip <= 1.2 * s8.flip),
            );
            claim(
                format!(
                    "{}: shading ≤ 0.75 × SSAA 4×'s ({:.1} vs {:.1} ms)",
                    a.name(),
                    a.time.shading_ms[0],
                    s4.time.shading_ms[0]
                ),
                Some(a.time.shading_ms[0] <= 0.75 * s4.time.shading_ms[0]),
            );
            claim(
                format!("{}: flicker ≤ 1.2 × SSAA 8×'s ({:.5} vs {:.5})", a.name(), a.flicker, s8.flicker),
                Some(a.flicker <= 1.2 * s8.flicker),
            );
        }
        if let (Some(a), Some(s)) = (self.main(default_agaa(16)), self.main(Mode::ssaa(16))) {
            claim(
                format!(
                    "{}: FLIP ≤ 1.2 × SSAA 16×'s ({:.4} vs {:.4}; before 8-bit rounding {:.4} vs {:.4})",
                    a.name(),
                    a.flip,
                    s.flip,
                    a.flip_float,
                    s.flip_float
                ),
                Some(a.flip <= 1.2 * s.flip),
            );
        }
        // Per crop: the mode's FLIP (.0) and SSAA's at the same N (.1).
        let crop = |mode: Mode, name: &str| {
            self.decompositions
                .iter()
                .find(|d| d.mode == mode.name())
                .and_then(|d| d.regions.iter().find(|r| r.0 == name).map(|r| (r.2, r.3)))
        };
        // Issue 24's per crop: the door and pipe within 1.25 × SSAA 8×, the
        // thin crop at or below SSAA 4×.
        if let (Some(door), Some(pipe), Some(thin), Some(thin4)) = (
            crop(default_agaa(8), "door"),
            crop(default_agaa(8), "pipe"),
            crop(default_agaa(8), "thin"),
            crop(default_agaa(4), "thin"),
        ) {
            claim(
                format!(
                    "{}: door and pipe FLIP ≤ 1.25 × SSAA 8×'s ({:.4} vs {:.4}, {:.4} vs {:.4})",
                    default_agaa(8).name(),
                    door.0,
                    door.1,
                    pipe.0,
                    pipe.1
                ),
                Some(door.0 <= 1.25 * door.1 && pipe.0 <= 1.25 * pipe.1),
            );
            claim(
                format!("{}: thin crop FLIP ≤ SSAA 4×'s ({:.4} vs {:.4})", default_agaa(8).name(), thin.0, thin4.1),
                Some(thin.0 <= thin4.1),
            );
        }
        // NDF filtering against none on the door and the pipe, at 8×.
        let region = |mode: Mode, name: &str| crop(mode, name).map(|r| r.0);
        let none = Mode::agaa(8, NdfMode::None, DEFAULT_SPLIT);
        for ndf in [NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
            let m = Mode::agaa(8, ndf, DEFAULT_SPLIT);
            for crop in ["door", "pipe"] {
                let (f, b) = (region(m, crop), region(none, crop));
                claim(
                    format!(
                        "{}: lower FLIP than {} on the {crop} ({} vs {})",
                        m.name(),
                        none.name(),
                        f.map_or("-".into(), |v| format!("{v:.4}")),
                        b.map_or("-".into(), |v| format!("{v:.4}"))
                    ),
                    f.zip(b).map(|(f, b)| f < b),
                );
            }
        }
        // Every default AGAA point below SSAA's line, and at N ≥ 4 at least
        // 25% below it (issue 24).
        let mut ssaa: Vec<(f64, f64)> = self
            .rows
            .iter()
            .filter(|r| r.prefilter && r.mode == Mode::ssaa(r.mode.samples))
            .map(|r| (r.time.shading_ms[0], r.flip))
            .collect();
        ssaa.sort_by(|a, b| a.0.total_cmp(&b.0));
        for r in self.rows.iter().filter(|r| r.prefilter && r.mode == default_agaa(r.mode.samples)) {
            let line = ssaa_line(&ssaa, r.time.shading_ms[0]);
            claim(
                format!(
                    "{} lies below SSAA's line on the Pareto plot (FLIP {:.4}, SSAA's at {:.1} ms: {})",
                    r.name(),
                    r.flip,
                    r.time.shading_ms[0],
                    line.map_or("out of its range".into(), |v| format!("{v:.4}"))
                ),
                line.map(|v| r.flip < v),
            );
            if r.mode.samples >= 4 {
                claim(
                    format!(
                        "{} lies ≥ 25% below SSAA's line ({})",
                        r.name(),
                        line.map_or("out of its range".into(), |v| format!("{:.0}% below", 100.0 * (1.0 - r.flip / v)))
                    ),
                    line.map(|v| r.flip <= 0.75 * v),
                );
            }
        }
        if let Some(best) = self.best_agaa(8) {
            claim(
                format!("the default AGAA mode is the best per shading ms at 8× (best: {})", best.name()),
                Some(best.mode == default_agaa(8)),
            );
        }
        out.extend(self.validation_goals());
        out
    }

    /// The error orderings again on the validation view.
    fn validation_goals(&self) -> Vec<(String, bool)> {
        let v = |m: Mode| self.validation.iter().find(|r| r.mode == m);
        let mut out = Vec::new();
        let (Some(a), Some(s8), Some(s4)) = (v(default_agaa(8)), v(Mode::ssaa(8)), v(Mode::ssaa(4))) else {
            return out;
        };
        let name = a.mode.name();
        out.push((
            format!("validation: {name} FLIP ≤ 1.1 × SSAA 8×'s ({:.4} vs {:.4})", a.flip[0], s8.flip[0]),
            a.flip[0] <= 1.1 * s8.flip[0],
        ));
        out.push((
            format!("validation: {name} FLIP below SSAA 4×'s ({:.4} vs {:.4})", a.flip[0], s4.flip[0]),
            a.flip[0] < s4.flip[0],
        ));
        out.push((
            format!("validation: {name} flicker ≤ SSAA 8×'s ({:.5} vs {:.5})", a.flicker, s8.flicker),
            a.flicker <= s8.flicker,
        ));
        out.push((
            format!("validation: {name} FLIP ≤ 1.2 × SSAA 8×'s ({:.4} vs {:.4})", a.flip[0], s8.flip[0]),
            a.flip[0] <= 1.2 * s8.flip[0],
        ));
        out.push((
            format!("validation: {name} flicker ≤ 1.2 × SSAA 8×'s ({:.5} vs {:.5})", a.flicker, s8.flicker),
            a.flicker <= 1.2 * s8.flicker,
        ));
        let door_pipe = |r: &super::ValidationRow| [r.flip[1], r.flip[2]];
        let ([ad, ap], [sd, sp]) = (door_pipe(a), door_pipe(s8));
        out.push((
            format!(
                "validation: {name} door and pipe FLIP ≤ 1.25 × SSAA 8×'s ({ad:.4} vs {sd:.4}, {ap:.4} vs {sp:.4})"
            ),
            ad <= 1.25 * sd && ap <= 1.25 * sp,
        ));
        if let Some(none) = v(Mode::agaa(8, NdfMode::None, DEFAULT_SPLIT)) {
            for r in self.validation.iter().filter(|r| {
                r.mode.samples == 8 && matches!(r.mode.method, Method::Agaa { ndf, .. } if ndf != NdfMode::None)
            }) {
                let better = |k: usize| r.flip[k] < none.flip[k];
                out.push((
                    format!(
                        "validation: {} lower FLIP than {} on the door ({:.4} vs {:.4}) and the pipe ({:.4} vs {:.4})",
                        r.mode.name(),
                        none.mode.name(),
                        r.flip[1],
                        none.flip[1],
                        r.flip[2],
                        none.flip[2]
                    ),
                    better(1) && better(2),
                ));
            }
        }
        out
    }
}
