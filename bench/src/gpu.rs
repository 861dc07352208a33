//! A wgpu device on one backend, chosen by backend (and optionally name).

use crate::target::Target;
use core::fmt;
use std::sync::{Arc, Mutex, PoisonError};

/// Why no device could be had.
#[derive(Debug, Clone)]
pub struct DeviceError(pub String);

impl fmt::Display for DeviceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DeviceError {}

/// A device and queue on the adapter of one target.
pub struct Gpu {
    /// The target this device serves.
    pub target: Target,
    /// The adapter's information, logged once per run.
    pub info: wgpu::AdapterInfo,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The first device error no error scope caught ([`Gpu::uncaptured`]).
    uncaptured: Arc<Mutex<Option<String>>>,
}

fn install_hint(target: Target) -> &'static str {
    match target {
        Target::Gl => "install Mesa's GL stack: `apt-get install libegl1 libgl1-mesa-dri` (llvmpipe)",
        _ => "install Mesa's Vulkan stack: `apt-get install mesa-vulkan-drivers libvulkan1` (lavapipe)",
    }
}

impl Gpu {
    /// Opens the first adapter of `target`'s backend whose name contains
    /// `AGAA_ADAPTER` (if set). Both Mesa adapters are called "llvmpipe", so
    /// the backend is what tells them apart. Fails, saying what to install,
    /// when there is none.
    pub fn open(target: Target) -> Result<Gpu, DeviceError> {
        Gpu::open_with_limits(target, |limits| limits)
    }

    /// [`Gpu::open`] with the device's limits `limits(the adapter's)`: lower
    /// ones, to test what a smaller device refuses.
    pub fn open_with_limits(
        target: Target,
        limits: impl FnOnce(wgpu::Limits) -> wgpu::Limits,
    ) -> Result<Gpu, DeviceError> {
        let backends = match target {
            Target::Vulkan => wgpu::Backends::VULKAN,
            Target::Gl => wgpu::Backends::GL,
            _ => return Err(DeviceError(format!("target `{target}` does not run on a device"))),
        };
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = backends;
        let instance = wgpu::Instance::new(desc);
        let wanted = std::env::var("AGAA_ADAPTER").ok();
        let adapters = pollster::block_on(instance.enumerate_adapters(backends));
        let names: Vec<String> = adapters.iter().map(|a| a.get_info().name).collect();
        let adapter = adapters
            .into_iter()
            .find(|a| wanted.as_deref().is_none_or(|w| a.get_info().name.contains(w)))
            .ok_or_else(|| {
                let seen = if names.is_empty() { "none".to_string() } else { names.join(", ") };
                DeviceError(format!(
                    "no {target} adapter{} (adapters seen: {seen}); {}, or exclude the target with AGAA_SKIP_TARGETS={target}",
                    wanted.as_deref().map(|w| format!(" named like `{w}`")).unwrap_or_default(),
                    install_hint(target)
                ))
            })?;
        let info = adapter.get_info();
        let limits = limits(adapter.limits());
        // Pass timestamps where the adapter has them (both Mesa adapters do).
        let features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("agaa-bench"),
            required_features: features,
            required_limits: limits,
            ..Default::default()
        }))
        .map_err(|e| DeviceError(format!("{target}: {} refused a device: {e}", info.name)))?;
        // wgpu's default handler panics on an error outside every error
        // scope; this one keeps it for the command to report.
        let uncaptured = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            sink.lock().unwrap_or_else(PoisonError::into_inner).get_or_insert_with(|| e.to_string());
        }));
        Ok(Gpu { target, info, device, queue, uncaptured })
    }

    /// The first device error no error scope caught since the last call, if
    /// any (the rest are dropped: they follow from the first, as every use
    /// of an invalid resource is an error too).
    pub fn uncaptured(&self) -> Option<String> {
        self.uncaptured.lock().unwrap_or_else(PoisonError::into_inner).take()
    }

    /// Whether passes can carry GPU timestamps.
    pub fn has_timestamps(&self) -> bool {
        self.device.features().contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// Submits `encoder` alone and waits for it: the wall-clock
    /// milliseconds from submission to completion. lavapipe's timestamps
    /// around a compute pass read short once the process has rendered
    /// (16384 `cluster_distance` cases: 0.037 ms by them in a `report
    /// --quick --kernels`, 0.72 ms in a process that only ran kernels,
    /// 1.79 ms by the wall clock around the whole call), so the kernels
    /// that judge other passes are timed this way; the submission's
    /// overhead is in the figure.
    pub fn submit_timed(&self, encoder: wgpu::CommandEncoder) -> Result<f64, wgpu::PollError> {
        let start = std::time::Instant::now();
        self.queue.submit([encoder.finish()]);
        self.device.poll(wgpu::PollType::wait_indefinitely())?;
        Ok(start.elapsed().as_secs_f64() * 1.0e3)
    }

    /// One line describing the adapter, for logs.
    pub fn describe(&self) -> String {
        let i = &self.info;
        format!(
            "{}: {} ({:?}, {:?}), driver {} {}, vendor {:#06x} device {:#06x}",
            self.target, i.name, i.backend, i.device_type, i.driver, i.driver_info, i.vendor, i.device
        )
    }
}
