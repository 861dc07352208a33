//! What a renderer's G-buffer fill needs from the host besides its own
//! geometry: each layer's jittered projection, the clear that leaves every
//! sample no geometry covers as a backdrop, and the pipeline whose outputs
//! are the G-buffer's attachments. The shader side is `agaa-wgsl`'s
//! `material` and `gbuffer` modules ([`agaa_wgsl::Module`]).

use crate::Error;
use crate::error::checked;
use agaa_math::gbuffer::{GSample, gbuffer_encode};
use glam::{Mat4, UVec4, Vec2, Vec3};

/// `projection` (the fill's, clip space with wgpu's conventions) shifted
/// so that layer `i`, filled with it at `offset = offsets[i]` (pixels from
/// the pixel's centre, +Y down, as [`crate::FrameParams`] takes them),
/// puts at each pixel's centre what lies `offset` from it: NDC moves by
/// `(−2 offset.x / width, 2 offset.y / height)`, a clip-space translation
/// scaled by `w`, so it holds for every depth.
pub fn jittered_projection(projection: Mat4, width: u32, height: u32, offset: Vec2) -> Mat4 {
    let shift = Vec3::new(-2.0 * offset.x / width as f32, 2.0 * offset.y / height as f32, 0.0);
    Mat4::from_translation(shift) * projection
}

/// The clear values of a fill's two color attachments (surface, material)
/// that leave every sample the fill does not cover as `backdrop` with
/// object id `object`: its two texels (`gbuffer_encode`) as
/// [`crate::GBUFFER_FORMAT`] clear colors, whose channels wgpu takes as
/// integers (an f64 holds every `u32`). A sky: `GSample::new(Vec3::Z, far,
/// 1.0, 2)` (unlit, model 2) with its radiance as emissive.
pub fn backdrop_clear(backdrop: GSample, object: u32) -> [wgpu::Color; 2] {
    let t = gbuffer_encode(backdrop, object);
    let color = |v: UVec4| wgpu::Color { r: v.x as f64, g: v.y as f64, b: v.z as f64, a: v.w as f64 };
    [color(t.surface), color(t.material)]
}

/// The depth format of a fill's depth test: [`fill_pipeline`]'s, and of
/// the `depth` view [`crate::GBuffer::begin_layer_pass`] clears.
pub const FILL_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A fill's render pipeline: `module`'s vertex and fragment entry points
/// (`entry_points`; `None` for a module's only one of that stage) drawing
/// `vertex_buffers` as triangle lists, no culling; the fragment's outputs
/// 0 and 1 into the G-buffer's two [`crate::GBUFFER_FORMAT`] attachments
/// (`agaa_gbuffer_encode`'s `surface` and `material`), nearest first
/// ([`FILL_DEPTH_FORMAT`], less, written). `layout` is the renderer's, or
/// `None` for wgpu's from the module. A validation error is
/// [`Error::Device`] naming it.
pub fn fill_pipeline(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    entry_points: [Option<&str>; 2],
    layout: Option<&wgpu::PipelineLayout>,
    vertex_buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
) -> Result<wgpu::RenderPipeline, Error> {
    let targets = [Some(crate::GBUFFER_FORMAT.into()), Some(crate::GBUFFER_FORMAT.into())];
    let depth_stencil = wgpu::DepthStencilState {
        format: FILL_DEPTH_FORMAT,
        depth_write_enabled: Some(true),
        depth_compare: Some(wgpu::CompareFunction::Less),
        stencil: Default::default(),
        bias: Default::default(),
    };
    checked(device, "fill pipeline", || {
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("agaa fill"),
            layout,
            vertex: wgpu::VertexState {
                module,
                entry_point: entry_points[0],
                buffers: vertex_buffers,
                compilation_options: Default::default(),
            },
            // Triangle lists, counter-clockwise front faces, no culling.
            primitive: Default::default(),
            depth_stencil: Some(depth_stencil),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: entry_points[1],
                targets: &targets,
                compilation_options: Default::default(),
            }),
            multiview_mask: None,
            cache: None,
        })
    })
}
