//! GPU timestamps around passes, summed per label.
//!
//! Both Mesa adapters support timestamp queries (1 ns period) and on a CPU
//! device they measure CPU time spent in the pass, so they carry the
//! machine's noise: callers that report times take medians of repeated runs.

use super::{PipelineError, map_read};
use crate::gpu::Gpu;
use std::collections::BTreeMap;

/// Timestamp pairs recorded into one command encoder.
pub struct Timer {
    set: Option<wgpu::QuerySet>,
    capacity: u32,
    labels: Vec<&'static str>,
}

impl Timer {
    /// Room for `passes` timed passes; inert when the device has no timestamps.
    pub fn new(gpu: &Gpu, passes: u32) -> Timer {
        let set = (gpu.has_timestamps() && passes > 0).then(|| {
            gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("pass timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: 2 * passes,
            })
        });
        Timer { set, capacity: passes, labels: Vec::new() }
    }

    fn next(&mut self, label: &'static str) -> Option<(&wgpu::QuerySet, u32)> {
        if self.labels.len() as u32 >= self.capacity {
            return None;
        }
        let set = self.set.as_ref()?;
        self.labels.push(label);
        Some((set, 2 * (self.labels.len() as u32 - 1)))
    }

    /// Timestamp writes for a compute pass labelled `label`.
    pub fn compute(&mut self, label: &'static str) -> Option<wgpu::ComputePassTimestampWrites<'_>> {
        self.next(label).map(|(set, i)| wgpu::ComputePassTimestampWrites {
            query_set: set,
            beginning_of_pass_write_index: Some(i),
            end_of_pass_write_index: Some(i + 1),
        })
    }

    /// Timestamp writes for a render pass labelled `label`.
    pub fn render(&mut self, label: &'static str) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
        self.next(label).map(|(set, i)| wgpu::RenderPassTimestampWrites {
            query_set: set,
            beginning_of_pass_write_index: Some(i),
            end_of_pass_write_index: Some(i + 1),
        })
    }

    /// Resolves the timestamps after `encoder`'s passes, submits it, and
    /// returns milliseconds per label (summed over passes of one label);
    /// empty without timestamps.
    pub fn submit(
        self,
        gpu: &Gpu,
        mut encoder: wgpu::CommandEncoder,
    ) -> Result<BTreeMap<&'static str, f64>, PipelineError> {
        let Some(set) = self.set.as_ref().filter(|_| !self.labels.is_empty()) else {
            gpu.queue.submit([encoder.finish()]);
            gpu.device
                .poll(wgpu::PollType::wait_indefinitely())
                .map_err(|e| PipelineError::Gpu(format!("poll: {e}")))?;
            return Ok(BTreeMap::new());
        };
        let count = 2 * self.labels.len() as u32;
        let bytes = count as u64 * 8;
        let resolve = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamps"),
            size: bytes,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamps read-back"),
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        encoder.resolve_query_set(set, 0..count, &resolve, 0);
        encoder.copy_buffer_to_buffer(&resolve, 0, &staging, 0, bytes);
        gpu.queue.submit([encoder.finish()]);
        let data = map_read(&gpu.device, &staging)?;
        let ticks: &[u64] = bytemuck::cast_slice(&data);
        let period_ms = gpu.queue.get_timestamp_period() as f64 * 1e-6;
        let mut out = BTreeMap::new();
        for (k, label) in self.labels.iter().enumerate() {
            let dt = ticks[2 * k + 1].saturating_sub(ticks[2 * k]) as f64 * period_ms;
            *out.entry(*label).or_insert(0.0) += dt;
        }
        Ok(out)
    }
}
