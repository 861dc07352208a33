//! Host code of the AGAA passes, one file per pass, on a [`crate::gpu::Gpu`].

pub mod check;
pub mod frame;
pub mod gbuffer;
pub mod mode;
pub mod passes;
pub mod reference;
pub mod timer;

use agaa_wgsl::{Composed, ShaderError};
use core::fmt;

/// Why a pass could not be built or run.
#[derive(Debug, Clone)]
pub enum PipelineError {
    /// A pass did not validate (naga's located message).
    Shader(ShaderError),
    /// The device refused something.
    Gpu(String),
    /// The request does not fit the device or the pipeline's limits.
    Limit(String),
}

impl fmt::Display for PipelineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PipelineError::Shader(e) => write!(f, "{e}"),
            PipelineError::Gpu(e) | PipelineError::Limit(e) => f.write_str(e),
        }
    }
}

impl std::error::Error for PipelineError {}

/// A shader module from a composed pass, validated by naga first so that an
/// error names the file and line.
pub(crate) fn shader(device: &wgpu::Device, label: &str, c: &Composed) -> Result<wgpu::ShaderModule, PipelineError> {
    agaa_wgsl::validate(c).map_err(PipelineError::Shader)?;
    Ok(device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(c.source().into()),
    }))
}

/// Runs `f` inside error scopes for validation, out-of-memory and internal
/// errors, and turns a wgpu error into a [`PipelineError`] naming `what`.
pub(crate) fn checked<T>(device: &wgpu::Device, what: &str, f: impl FnOnce() -> T) -> Result<T, PipelineError> {
    let scopes = [wgpu::ErrorFilter::Internal, wgpu::ErrorFilter::OutOfMemory, wgpu::ErrorFilter::Validation]
        .map(|filter| device.push_error_scope(filter));
    let out = f();
    // Popped innermost first; the first error found is the one reported.
    let mut first = None;
    for scope in scopes.into_iter().rev() {
        if let Some(e) = pollster::block_on(scope.pop()) {
            first.get_or_insert(e);
        }
    }
    match first {
        Some(wgpu::Error::OutOfMemory { .. }) => {
            Err(PipelineError::Limit(format!("{what}: the device is out of memory: lower --size or --samples")))
        }
        Some(e) => Err(PipelineError::Gpu(format!("{what}: {e}"))),
        None => Ok(out),
    }
}

/// Copies `size` bytes of `buffer` back to the host.
pub(crate) fn read_buffer(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    buffer: &wgpu::Buffer,
    size: u64,
) -> Result<Vec<u8>, PipelineError> {
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("agaa read-back"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut enc = device.create_command_encoder(&Default::default());
    enc.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
    queue.submit([enc.finish()]);
    map_read(device, &staging)
}

/// Maps a `MAP_READ` buffer and copies it out.
pub(crate) fn map_read(device: &wgpu::Device, staging: &wgpu::Buffer) -> Result<Vec<u8>, PipelineError> {
    let slice = staging.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| PipelineError::Gpu(format!("poll: {e}")))?;
    rx.recv()
        .map_err(|e| PipelineError::Gpu(format!("map: {e}")))?
        .map_err(|e| PipelineError::Gpu(format!("map: {e}")))?;
    let data = slice.get_mapped_range().map_err(|e| PipelineError::Gpu(format!("map range: {e}")))?.to_vec();
    staging.unmap();
    Ok(data)
}

/// Runs one compute entry point of `source` once over `groups × 64`
/// invocations with a read-only storage `input` (binding 0) and a zeroed
/// read-write storage output of `output_bytes` (binding 1), and returns the
/// output. A probe for layout and pass tests.
pub fn run_compute_once(
    gpu: &crate::gpu::Gpu,
    source: &Composed,
    entry: &str,
    input: &[u8],
    output_bytes: usize,
    invocations: u32,
) -> Result<Vec<u8>, PipelineError> {
    use wgpu::util::DeviceExt;
    let device = &gpu.device;
    let module = shader(device, entry, source)?;
    let pipeline = checked(device, entry, || {
        device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(entry),
            layout: None,
            module: &module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        })
    })?;
    let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("probe input"),
        contents: input,
        usage: wgpu::BufferUsages::STORAGE,
    });
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("probe output"),
        size: output_bytes as u64,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(entry),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: input.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 1, resource: output.as_entire_binding() },
        ],
    });
    let mut enc = device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(invocations.div_ceil(64), 1, 1);
    }
    gpu.queue.submit([enc.finish()]);
    read_buffer(device, &gpu.queue, &output, output_bytes as u64)
}
