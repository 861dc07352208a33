//! GPU timestamps around passes, summed per label, through `wgpu-profiler`
//! (pass timestamp writes: no `TIMESTAMP_QUERY_INSIDE_ENCODERS` needed).
//!
//! Both Mesa adapters support timestamp queries (1 ns period) and on a CPU
//! device they measure CPU time spent in the pass, so they carry the
//! machine's noise: callers that report times take medians of repeated runs.

use super::PipelineError;
use crate::gpu::Gpu;
use std::collections::BTreeMap;
use wgpu_profiler::{GpuProfiler, GpuProfilerQuery, GpuProfilerSettings};

/// The timed passes of one command encoder: a profiler frame.
pub struct Timer {
    profiler: GpuProfiler,
    queries: Vec<GpuProfilerQuery>,
    labels: Vec<&'static str>,
}

impl Timer {
    /// A timer that times when `timed` and the device has timestamps, and
    /// is inert otherwise.
    pub fn new(gpu: &Gpu, timed: bool) -> Result<Timer, PipelineError> {
        let settings =
            GpuProfilerSettings { enable_timer_queries: timed && gpu.has_timestamps(), ..Default::default() };
        let profiler =
            GpuProfiler::new(&gpu.device, settings).map_err(|e| PipelineError::Gpu(format!("profiler: {e}")))?;
        Ok(Timer { profiler, queries: Vec::new(), labels: Vec::new() })
    }

    /// Opens the query of a pass labelled `label` recorded into `encoder`:
    /// give the pass its [`GpuProfilerQuery::compute_pass_timestamp_writes`]
    /// (or render), then hand the query back with [`Timer::end`].
    pub fn begin(&mut self, label: &'static str, encoder: &mut wgpu::CommandEncoder) -> GpuProfilerQuery {
        if !self.labels.contains(&label) {
            self.labels.push(label);
        }
        self.profiler.begin_pass_query(label, encoder)
    }

    /// Takes back a query whose pass has been recorded.
    pub fn end(&mut self, query: GpuProfilerQuery) {
        self.queries.push(query);
    }

    /// Closes the queries, resolves them into `encoder`, submits it, waits
    /// for the device, and returns milliseconds per label (summed over the
    /// passes of one label); empty when inert.
    pub fn submit(
        mut self,
        gpu: &Gpu,
        mut encoder: wgpu::CommandEncoder,
    ) -> Result<BTreeMap<&'static str, f64>, PipelineError> {
        for q in self.queries.drain(..) {
            self.profiler.end_query(&mut encoder, q);
        }
        self.profiler.resolve_queries(&mut encoder);
        gpu.queue.submit([encoder.finish()]);
        self.profiler.end_frame().map_err(|e| PipelineError::Gpu(format!("profiler: {e}")))?;
        gpu.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| PipelineError::Gpu(format!("poll: {e}")))?;
        let results = self.profiler.process_finished_frame(gpu.queue.get_timestamp_period()).unwrap_or_default();
        let mut out = BTreeMap::new();
        for r in results {
            let (Some(t), Some(label)) = (r.time, self.labels.iter().find(|l| **l == r.label)) else { continue };
            *out.entry(*label).or_insert(0.0) += (t.end - t.start) * 1.0e3;
        }
        Ok(out)
    }
}
