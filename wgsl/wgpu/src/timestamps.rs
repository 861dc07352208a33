//! Optional GPU timestamps around passes (pass timestamp writes: no
//! `TIMESTAMP_QUERY_INSIDE_ENCODERS` needed), summed per label, that a
//! renderer hands to [`crate::View::record`] and may use for its own
//! passes too.
//!
//! On a CPU device (lavapipe, llvmpipe) they measure the CPU time spent in
//! the pass, so they carry the machine's noise: take medians of repeated
//! frames. On llvmpipe, record the fill in the same submission as the
//! passes it feeds: a light pass whose G-buffer was filled in an earlier
//! submission was timed at nearly nothing of its wall-clock time
//! (`examples/renderer.rs` says by how much).

use crate::Error;
use crate::read::map_read;
use std::collections::BTreeMap;

/// The timed passes of one command encoder: a query set of `2 × capacity`
/// timestamps and the buffers they resolve into. Inert (every pass
/// untimed, [`Timestamps::read`] empty) when the device lacks
/// `Features::TIMESTAMP_QUERY`.
#[derive(Debug)]
pub struct Timestamps {
    queries: Option<Queries>,
    labels: Vec<&'static str>,
    capacity: u32,
}

#[derive(Debug)]
struct Queries {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    staging: wgpu::Buffer,
}

impl Timestamps {
    /// Room for `capacity` passes, timed when `timed` and the device has
    /// timestamps.
    pub fn new(device: &wgpu::Device, capacity: u32, timed: bool) -> Timestamps {
        let on = timed && capacity > 0 && device.features().contains(wgpu::Features::TIMESTAMP_QUERY);
        let queries = on.then(|| {
            let bytes = 2 * capacity as u64 * wgpu::QUERY_SIZE as u64;
            let buffer = |label: &str, usage| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: bytes,
                    usage,
                    mapped_at_creation: false,
                })
            };
            Queries {
                set: device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("agaa timestamps"),
                    ty: wgpu::QueryType::Timestamp,
                    count: 2 * capacity,
                }),
                resolve: buffer("agaa timestamps", wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC),
                staging: buffer(
                    "agaa timestamps read-back",
                    wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                ),
            }
        });
        Timestamps { queries, labels: Vec::new(), capacity }
    }

    /// Passes that can still be timed (`u32::MAX` when inert: any number
    /// pass untimed).
    pub fn room(&self) -> u32 {
        if self.queries.is_some() { self.capacity - self.labels.len() as u32 } else { u32::MAX }
    }

    /// Whether passes are timed.
    pub fn is_timed(&self) -> bool {
        self.queries.is_some()
    }

    /// Forgets the timed passes, so that the next frame reuses the query
    /// set and its buffers: call it after [`Timestamps::read`] (or before
    /// recording a frame whose timings are not wanted).
    pub fn reset(&mut self) {
        self.labels.clear();
    }

    fn next(&mut self, label: &'static str) -> Result<Option<(&wgpu::QuerySet, u32)>, Error> {
        let Some(q) = &self.queries else { return Ok(None) };
        let k = self.labels.len() as u32;
        if k == self.capacity {
            return Err(Error::BadInput(format!("more than the {} passes these timestamps hold", self.capacity)));
        }
        self.labels.push(label);
        Ok(Some((&q.set, 2 * k)))
    }

    /// The timestamp writes of the next compute pass, labelled `label`
    /// (`None` when inert).
    pub fn compute_pass(&mut self, label: &'static str) -> Result<Option<wgpu::ComputePassTimestampWrites<'_>>, Error> {
        Ok(self.next(label)?.map(|(query_set, k)| wgpu::ComputePassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(k),
            end_of_pass_write_index: Some(k + 1),
        }))
    }

    /// The timestamp writes of the next render pass, labelled `label`
    /// (`None` when inert).
    pub fn render_pass(&mut self, label: &'static str) -> Result<Option<wgpu::RenderPassTimestampWrites<'_>>, Error> {
        Ok(self.next(label)?.map(|(query_set, k)| wgpu::RenderPassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(k),
            end_of_pass_write_index: Some(k + 1),
        }))
    }

    /// Records the resolve of the passes' timestamps into `encoder`, after
    /// its last timed pass.
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        let Some(q) = &self.queries else { return };
        // None timed is an empty resolve and copy: valid commands.
        let count = 2 * self.labels.len() as u32;
        encoder.resolve_query_set(&q.set, 0..count, &q.resolve, 0);
        encoder.copy_buffer_to_buffer(&q.resolve, 0, &q.staging, 0, count as u64 * wgpu::QUERY_SIZE as u64);
    }

    /// After the encoder [`Timestamps::resolve`] recorded into has been
    /// submitted: milliseconds per label, summed over the passes of one
    /// label (empty when inert). Blocks until the device is done.
    pub fn read(&self, device: &wgpu::Device, queue: &wgpu::Queue) -> Result<BTreeMap<&'static str, f64>, Error> {
        let mut out = BTreeMap::new();
        let Some(q) = &self.queries else { return Ok(out) };
        if self.labels.is_empty() {
            return Ok(out);
        }
        // Copied out, not cast: a byte vector need not be aligned for u64.
        let ticks: Vec<u64> = bytemuck::pod_collect_to_vec(&map_read(device, &q.staging)?);
        let ns_per_tick = queue.get_timestamp_period() as f64;
        for (k, label) in self.labels.iter().enumerate() {
            let (start, end) = (ticks[2 * k], ticks[2 * k + 1]);
            *out.entry(*label).or_insert(0.0) += milliseconds(start, end, ns_per_tick);
        }
        Ok(out)
    }
}

/// The milliseconds from tick `start` to tick `end` of a clock of
/// `ns_per_tick` nanoseconds (`Queue::get_timestamp_period`, which
/// differs between devices); 0 if the clock went backwards.
fn milliseconds(start: u64, end: u64, ns_per_tick: f64) -> f64 {
    end.saturating_sub(start) as f64 * ns_per_tick * 1.0e-6
}

#[cfg(test)]
mod tests {
    #[test]
    fn ticks_scale_by_the_period_into_milliseconds() {
        // 3·10^6 ticks of 2.5 ns are 7.5 ms; a clock that went back, none.
        assert!((super::milliseconds(1_000_000, 4_000_000, 2.5) - 7.5).abs() < 1.0e-12);
        assert_eq!(super::milliseconds(4, 3, 2.5), 0.0);
    }
}
