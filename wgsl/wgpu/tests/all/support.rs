//! A device per Mesa target, opened through wgpu's public API only (what a
//! renderer has): agaa-wgpu's tests need neither the bench nor the
//! `diagnostics` feature.

use agaa_wgpu::wgpu;
use std::sync::{Arc, Mutex, PoisonError};

/// A device and queue on one backend's first adapter.
pub struct Gpu {
    /// `vulkan` or `gl`, for messages.
    pub target: &'static str,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// The first device error no error scope caught.
    uncaptured: Arc<Mutex<Option<String>>>,
}

impl Gpu {
    /// The first device error no error scope caught since the last call.
    pub fn uncaptured(&self) -> Option<String> {
        self.uncaptured.lock().unwrap_or_else(PoisonError::into_inner).take()
    }
}

/// Vulkan (lavapipe) and GL (llvmpipe), less the targets named in
/// `AGAA_SKIP_TARGETS` (comma-separated, as for the root tests; said
/// loudly). A target that is not skipped and has no adapter fails the test.
pub fn gpus() -> Vec<Gpu> {
    let skip = std::env::var("AGAA_SKIP_TARGETS").unwrap_or_default();
    let skip: Vec<&str> = skip.split(',').map(str::trim).filter(|t| !t.is_empty()).collect();
    let targets = [("vulkan", wgpu::Backends::VULKAN), ("gl", wgpu::Backends::GL)];
    for t in &skip {
        assert!(targets.iter().any(|(name, _)| name == t), "AGAA_SKIP_TARGETS: `{t}` is not vulkan or gl");
    }
    let mut out = Vec::new();
    for (target, backends) in targets {
        if skip.contains(&target) {
            eprintln!("WARNING: target {target} excluded by AGAA_SKIP_TARGETS; its checks do not run");
            continue;
        }
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = backends;
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
            .unwrap_or_else(|e| panic!("{target}: no adapter ({e}); install Mesa's lavapipe and llvmpipe"));
        let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))
            .unwrap_or_else(|e| panic!("{target}: no device: {e}"));
        let uncaptured = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            sink.lock().unwrap_or_else(PoisonError::into_inner).get_or_insert_with(|| e.to_string());
        }));
        out.push(Gpu { target, device, queue, uncaptured });
    }
    out
}

/// The first `size` bytes of `buffer` (a `COPY_SRC` buffer), copied out
/// once the queue's work is done.
pub fn read_buffer(gpu: &Gpu, buffer: &wgpu::Buffer, size: u64) -> Vec<u8> {
    let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("test staging"),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
    gpu.queue.submit([encoder.finish()]);
    let slice = staging.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("the read-back maps"));
    gpu.device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
    let bytes = slice.get_mapped_range().expect("the mapped read-back").to_vec();
    staging.unmap();
    bytes
}
