//! The sun's shadow map: one depth-only pass over the scene's geometry from
//! the light (`shadow_depth.wgsl`), rendered once per scene and
//! read by the G-buffer fill's filtered shadow test.

use super::raster::{depth_less, vertex_layout};
use crate::gpu::Gpu;
use crate::scene::SHADOW_MAP_SIZE;
use agaa_wgpu::{Error, checked, shader_module};
use glam::Mat4;
use wgpu::util::DeviceExt;

/// Renders the sun's shadow map (`Depth32Float`, [`SHADOW_MAP_SIZE`]²).
pub(super) fn render_shadow_map(
    gpu: &Gpu,
    vertices: &wgpu::Buffer,
    count: u32,
    view_proj: Mat4,
) -> Result<wgpu::TextureView, Error> {
    let device = &gpu.device;
    let tex = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("shadow map"),
        size: wgpu::Extent3d { width: SHADOW_MAP_SIZE, height: SHADOW_MAP_SIZE, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Depth32Float,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let view = tex.create_view(&Default::default());
    let source =
        agaa_wgsl::compose(&[]).with("bench/src/pipeline/shadow_depth.wgsl", include_str!("shadow_depth.wgsl"));
    let module = shader_module(device, "shadow depth", &source)?;
    let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("shadow view_proj"),
        contents: bytemuck::bytes_of(&view_proj.to_cols_array_2d()),
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let position_only =
        [wgpu::VertexAttribute { format: wgpu::VertexFormat::Float32x3, offset: 0, shader_location: 0 }];
    let pipeline = checked(device, "shadow pipeline", || {
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("shadow depth"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("shadow_vs"),
                buffers: &[Some(vertex_layout(&position_only))],
                compilation_options: Default::default(),
            },
            primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
            depth_stencil: Some(depth_less()),
            multisample: Default::default(),
            fragment: None,
            multiview_mask: None,
            cache: None,
        })
    })?;
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("shadow"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[wgpu::BindGroupEntry { binding: 0, resource: uniform.as_entire_binding() }],
    });
    let mut enc = device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("shadow depth"),
            color_attachments: &[],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.draw(0..count, 0..1);
    }
    gpu.queue.submit([enc.finish()]);
    Ok(view)
}
