//! The bench's frame on the renderer-facing API ([`agaa_wgpu`]): its
//! scene's G-buffer fill (`gbuffer.rs`) and shadow map (`shadow.rs`), a
//! [`renderer::Renderer`] that fills, records the AGAA passes through
//! [`agaa_wgpu::Agaa`] and reads the frame back ([`frame`]), the supersampled
//! reference (`reference.rs`), the frame's Rust twin (`twin.rs`) and the
//! pass-level checks against it (`check.rs`).

mod asset_fill;
pub mod check;
pub mod frame;
pub mod gbuffer;
pub use asset_fill::asset_fill_source;
pub use gbuffer::fill_source;
mod procedural;
mod raster;
pub mod reference;
pub mod renderer;
mod shadow;
pub mod tiles;
pub mod twin;
mod upload;

use agaa_wgpu::{Error, checked, read_buffer, shader_module};
use agaa_wgsl::Composed;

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
) -> Result<Vec<u8>, Error> {
    use wgpu::util::DeviceExt;
    let device = &gpu.device;
    let module = shader_module(device, entry, source)?;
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
