//! A mode's timings over a report's runs: the quartiles of each pass's
//! times, and the warm-up every timed measurement throws away.

use crate::pipeline::frame::Frame;
use std::collections::BTreeMap;

/// `runs` results of `time` after one it throws away (the warm-up: the
/// first run pays for first touches of its memory).
pub(super) fn after_warm_up<E>(runs: u32, mut time: impl FnMut() -> Result<f64, E>) -> Result<Vec<f64>, E> {
    time()?;
    (0..runs).map(|_| time()).collect()
}

/// Median, first and third quartile of `v` (zeros when empty).
pub fn quartiles(mut v: Vec<f64>) -> [f64; 3] {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| if v.is_empty() { 0.0 } else { v[((v.len() - 1) as f64 * q).round() as usize] };
    [at(0.5), at(0.25), at(0.75)]
}

/// One mode's timings: per pass and whole, over the timed runs.
#[derive(Debug, Clone, Default)]
pub struct Timings {
    /// Median ms per pass (`fill`, `light`, `merge`, `resolve`).
    pub pass_ms: BTreeMap<&'static str, f64>,
    /// Shading ms (every pass after the fill): median, first and third quartile.
    pub shading_ms: [f64; 3],
    /// The lighting pass alone: median, first and third quartile.
    pub light_ms: [f64; 3],
    /// The lighting pass unlit (its lighting compiled out), median ms.
    pub unlit_ms: f64,
    /// The lighting pass unlit and unclustered, median ms (AGAA; the same
    /// as unlit for SSAA): unlit minus this is what the clustering costs.
    pub unclustered_ms: f64,
    /// Every pass, fill included, median ms.
    pub frame_ms: f64,
}

impl Timings {
    pub(super) fn of(frames: &[Frame], unlit: &[Frame], unclustered: &[Frame]) -> Timings {
        let mut per_pass: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
        for f in frames {
            for (p, ms) in &f.pass_ms {
                per_pass.entry(p).or_default().push(*ms);
            }
        }
        Timings {
            pass_ms: per_pass.into_iter().map(|(p, v)| (p, quartiles(v)[0])).collect(),
            shading_ms: quartiles(frames.iter().map(Frame::shading_ms).collect()),
            light_ms: quartiles(frames.iter().map(|f| f.ms("light")).collect()),
            unlit_ms: quartiles(unlit.iter().map(|f| f.ms("light")).collect())[0],
            unclustered_ms: quartiles(unclustered.iter().map(|f| f.ms("light")).collect())[0],
            frame_ms: quartiles(frames.iter().map(|f| f.pass_ms.values().sum()).collect())[0],
        }
    }
}
