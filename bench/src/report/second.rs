//! The headline modes on a second target (by default the other Mesa
//! driver) in the same run: their stages and their roofline against that
//! adapter's own copy bandwidth, so a gain that is one driver's quirk shows
//! as such. No truth and no error here: the images are the first target's
//! (`tests/all/mirror.rs` and the pass checks hold the two targets to the
//! same Rust twins).

use super::markdown::{stage_cells, stage_header};
use super::roofline::{Bandwidth, measure_bandwidth, roofline_rows};
use super::{ReportOptions, Timings, headline_modes, time_modes};
use crate::gpu::Gpu;
use crate::pipeline::renderer::Renderer;
use agaa_wgpu::{Error, Mode};

/// What the second target measured.
#[derive(Debug, Clone)]
pub struct SecondTarget {
    /// Its adapter, for the record.
    pub adapter: String,
    /// Its copy bandwidth.
    pub bandwidth: Bandwidth,
    /// SSAA and the default AGAA at the headline counts, timed.
    pub rows: Vec<(Mode, Timings)>,
}

/// Times the headline modes on `gpu` with `options`' scene, size and half
/// its runs (as the report's other side measurements).
pub fn measure(gpu: &Gpu, options: &ReportOptions, progress: &mut dyn FnMut(&str)) -> Result<SecondTarget, Error> {
    let (w, h) = options.size;
    let scene = options.main_scene();
    let pipeline = Renderer::new(gpu, &scene, w, h)?;
    progress("second target: copy bandwidth");
    let bandwidth = measure_bandwidth(gpu, options.runs)?;
    let modes = headline_modes(&options.samples);
    let timed = time_modes(gpu, &pipeline, &modes, options.runs.div_ceil(2), "second target ", progress)?;
    let rows = modes.iter().zip(timed).map(|(&(m, _), (_, t))| (m, t)).collect();
    Ok(SecondTarget { adapter: gpu.describe(), bandwidth, rows })
}

impl SecondTarget {
    /// Its section of the report: the stage table and the roofline.
    pub fn markdown(&self, size: (u32, u32)) -> String {
        let mut s = format!("Adapter: {}.\n\n{}", self.adapter, stage_header());
        for (mode, t) in &self.rows {
            let ssaa = self.rows.iter().find(|(m, _)| *m == Mode::ssaa(mode.samples)).map(|(_, t)| t.shading_ms[0]);
            s.push_str(&stage_cells(&mode.name(), t, ssaa.map(|b| b / t.shading_ms[0].max(1e-9))));
        }
        s.push('\n');
        let rows: Vec<(String, Mode, &Timings)> = self.rows.iter().map(|(m, t)| (m.name(), *m, t)).collect();
        s.push_str(&roofline_rows(&self.bandwidth, size.0 as u64 * size.1 as u64, &rows));
        s
    }
}
