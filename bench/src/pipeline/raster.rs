//! What the scene's two raster passes, the G-buffer fill (`gbuffer.rs`) and
//! the sun's shadow map (`shadow.rs`), share: the vertex buffer's layout and
//! the depth test.

use crate::scene::geometry::Vertex;

/// The scene's vertex buffer ([`Vertex`]) with the `attributes` a pass reads.
pub(super) fn vertex_layout(attributes: &[wgpu::VertexAttribute]) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: core::mem::size_of::<Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes,
    }
}

/// The depth test both of the scene's raster passes use: nearest wins, written.
pub(super) fn depth_less() -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: wgpu::TextureFormat::Depth32Float,
        depth_write_enabled: Some(true),
        depth_compare: Some(wgpu::CompareFunction::Less),
        stencil: Default::default(),
        bias: Default::default(),
    }
}
