//! The scene's G-buffer fill, as a renderer's own fill writes an
//! [`agaa_wgpu::GBuffer`]: the sun's shadow map, then one jittered
//! 1-sample render pass per layer into its two `Rgba32Uint` arrays
//! (measured, wgpu 30, Mesa 22.3: lavapipe offers 1 and 4 samples only and
//! llvmpipe renders nothing at 4×, so every N is N jittered passes).
//! Shaders (beside this file): `shadow_depth.wgsl`; `fill_common.wgsl`
//! with `gbuffer_fill.wgsl` for the procedural scene, or with
//! `asset_fill.wgsl` (materials and textures from `asset_fill.rs`, one
//! draw per material) for a glTF scene.

use super::asset_fill::{AssetFill, asset_fill_source};
use super::procedural::procedural_materials;
use super::raster::vertex_layout;
use crate::gpu::Gpu;
use crate::scene::raycast::{Prefilter, SKY, SKY_OBJECT};
use crate::scene::{SHADOW_MAP_SIZE, Scene, model};
use agaa_math::gbuffer::GSample;
use agaa_wgpu::{Error, GBuffer, Timestamps, checked, shader_module};
use agaa_wgsl::{Composed, Module, compose};
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec2, Vec3};
use wgpu::util::DeviceExt;

/// The fill pass composed with the library it calls (Toksvig and
/// Kaplanyan from the normal map's mips and the fine derivatives, the
/// G-buffer encoding): `gbuffer_fill.wgsl` beside this file.
pub fn fill_source() -> Composed {
    compose(&[Module::Kaplanyan, Module::Toksvig, Module::Gbuffer, Module::Material])
        .with("bench/src/pipeline/fill_common.wgsl", include_str!("fill_common.wgsl"))
        .with("bench/src/pipeline/gbuffer_fill.wgsl", include_str!("gbuffer_fill.wgsl"))
}

/// Uniform stride per layer (wgpu's minimum uniform offset alignment).
const UNIFORM_STRIDE: u64 = 256;

/// The fill pass's uniforms (`FillUniforms`, 256 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct FillUniforms {
    view_proj: [[f32; 4]; 4],
    view: [[f32; 4]; 4],
    light_view_proj: [[f32; 4]; 4],
    sun_direction: [f32; 3],
    flags: u32,
    normal_tile: f32,
    shadow_texel_world: f32,
    shadow_texel_uv: f32,
    shadow_depth_bias: f32,
    footprint: f32,
    lod_bias: f32,
    toksvig_scale: f32,
    kaplanyan_boost: f32,
    kaplanyan_max_footprint: f32,
    _pad: [f32; 3],
}

/// Constant depth bias of the shadow test, in shadow-map depth (its range is
/// the ~30 m the scene spans along the light: 10⁻⁴ is 3 mm); the normal
/// offset of 1.5 texels does the rest.
const SHADOW_DEPTH_BIAS: f32 = 1.0e-4;

/// The sample a pixel holds where no geometry covers it: the sky, unlit.
pub fn sky_sample() -> GSample {
    GSample::new(Vec3::Z, crate::scene::camera::FAR, 1.0, model::UNLIT).with_emissive(SKY)
}

/// The fill pass and the scene's GPU resources (geometry, materials, normal
/// map, shadow map), built once per scene.
pub struct GBufferFill {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    vertices: wgpu::Buffer,
    vertex_count: u32,
    materials: wgpu::Buffer,
    /// The procedural scene's normal map (bindings 2 and 3); `None` for an asset.
    normal: Option<(wgpu::TextureView, wgpu::Sampler)>,
    /// An asset's textures per material and its draws.
    asset: Option<AssetFill>,
    shadow_view: wgpu::TextureView,
    shadow_sampler: wgpu::Sampler,
    light_view_proj: Mat4,
    shadow_texel_world: f32,
    normal_tile: f32,
    sun_direction: Vec3,
    camera: crate::scene::camera::Camera,
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 5] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x2, 4 => Uint32];

/// The fill's group 0: its uniform (0), its materials (1), the procedural
/// scene's normal map and sampler (2, 3) where `normal_map`, the shadow map
/// and its comparison sampler (4, 5).
fn group0_entries(normal_map: bool) -> Vec<wgpu::BindGroupLayoutEntry> {
    let fragment =
        |binding, ty| wgpu::BindGroupLayoutEntry { binding, visibility: wgpu::ShaderStages::FRAGMENT, ty, count: None };
    let texture = |sample_type| wgpu::BindingType::Texture {
        sample_type,
        view_dimension: wgpu::TextureViewDimension::D2,
        multisampled: false,
    };
    let mut entries = vec![
        wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: true,
                min_binding_size: wgpu::BufferSize::new(core::mem::size_of::<FillUniforms>() as u64),
            },
            count: None,
        },
        fragment(
            1,
            wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only: true },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
        ),
        fragment(4, texture(wgpu::TextureSampleType::Depth)),
        fragment(5, wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison)),
    ];
    if normal_map {
        entries.push(fragment(2, texture(wgpu::TextureSampleType::Float { filterable: true })));
        entries.push(fragment(3, wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering)));
    }
    entries
}

impl GBufferFill {
    /// Uploads `scene` and renders its shadow map.
    pub fn new(gpu: &Gpu, scene: &Scene) -> Result<GBufferFill, Error> {
        let device = &gpu.device;
        let verts = scene.vertices();
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("scene vertices"),
            contents: bytemuck::cast_slice(&verts),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let (materials, normal, asset) = match &scene.asset {
            Some(a) => {
                let fill = AssetFill::new(gpu, &a.0)?;
                (fill.materials.clone(), None, Some(fill))
            }
            None => {
                let (materials, normal) = procedural_materials(gpu, scene);
                (materials, Some(normal), None)
            }
        };
        let (light_view_proj, shadow_texel_world) = scene.shadow_view_proj();
        let shadow_view = super::shadow::render_shadow_map(gpu, &vertices, verts.len() as u32, light_view_proj)?;
        let shadow_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow map"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let (source, entry) =
            if asset.is_some() { (asset_fill_source(), "asset_fs") } else { (fill_source(), "fill_fs") };
        let module = shader_module(device, "gbuffer fill", &source)?;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("gbuffer fill"),
            entries: &group0_entries(normal.is_some()),
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("gbuffer fill"),
            bind_group_layouts: &[Some(&layout), asset.as_ref().map(|a| &a.layout)],
            immediate_size: 0,
        });
        let buffers = [Some(vertex_layout(&VERTEX_ATTRIBUTES))];
        let pipeline = agaa_wgpu::fill_pipeline(
            device,
            &module,
            [Some("fill_vs"), Some(entry)],
            Some(&pipeline_layout),
            &buffers,
        )?;
        Ok(GBufferFill {
            pipeline,
            layout,
            vertices,
            vertex_count: verts.len() as u32,
            materials,
            normal,
            asset,
            shadow_view,
            shadow_sampler,
            light_view_proj,
            shadow_texel_world,
            normal_tile: scene.normal_map.tile,
            sun_direction: scene.sun.direction,
            camera: scene.camera,
        })
    }

    /// Records the fill of `target`'s layers `0..offsets.len()`, layer `i`
    /// jittered by `offsets[i]` pixels, into `encoder`.
    pub fn record(
        &self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &GBuffer,
        offsets: &[Vec2],
        prefilter: Prefilter,
        mut timer: Option<&mut Timestamps>,
    ) -> Result<(), Error> {
        if offsets.len() as u32 > target.layers() {
            return Err(Error::BadInput(format!("{} offsets for {} layers", offsets.len(), target.layers())));
        }
        let device = &gpu.device;
        let (w, h) = (target.width(), target.height());
        let flags = prefilter.toksvig as u32
            | (prefilter.kaplanyan as u32) << 1
            | (prefilter.kaplanyan_on_roughness as u32) << 2
            | (prefilter.finest as u32) << 3;
        let view = self.camera.view();
        let mut bytes = vec![0u8; UNIFORM_STRIDE as usize * offsets.len().max(1)];
        for (i, &o) in offsets.iter().enumerate() {
            let u = FillUniforms {
                view_proj: (self.camera.projection(w, h, o) * view).to_cols_array_2d(),
                view: view.to_cols_array_2d(),
                light_view_proj: self.light_view_proj.to_cols_array_2d(),
                sun_direction: self.sun_direction.to_array(),
                flags,
                normal_tile: self.normal_tile,
                shadow_texel_world: self.shadow_texel_world,
                shadow_texel_uv: 1.0 / SHADOW_MAP_SIZE as f32,
                shadow_depth_bias: SHADOW_DEPTH_BIAS,
                footprint: prefilter.footprint,
                lod_bias: prefilter.footprint.log2(),
                toksvig_scale: prefilter.toksvig_scale,
                kaplanyan_boost: prefilter.kaplanyan_boost,
                kaplanyan_max_footprint: prefilter.kaplanyan_max_footprint,
                _pad: [0.0; 3],
            };
            let at = i * UNIFORM_STRIDE as usize;
            bytes[at..at + core::mem::size_of::<FillUniforms>()].copy_from_slice(bytemuck::bytes_of(&u));
        }
        let uniforms = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("gbuffer fill uniforms"),
            contents: &bytes,
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("gbuffer fill"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &uniforms,
                        offset: 0,
                        size: wgpu::BufferSize::new(core::mem::size_of::<FillUniforms>() as u64),
                    }),
                },
                wgpu::BindGroupEntry { binding: 1, resource: self.materials.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 4, resource: wgpu::BindingResource::TextureView(&self.shadow_view) },
                wgpu::BindGroupEntry { binding: 5, resource: wgpu::BindingResource::Sampler(&self.shadow_sampler) },
            ]
            .into_iter()
            .chain(self.normal.iter().flat_map(|(v, s)| {
                [
                    wgpu::BindGroupEntry { binding: 2, resource: wgpu::BindingResource::TextureView(v) },
                    wgpu::BindGroupEntry { binding: 3, resource: wgpu::BindingResource::Sampler(s) },
                ]
            }))
            .collect::<Vec<_>>(),
        });
        let sky = agaa_wgpu::backdrop_clear(sky_sample(), SKY_OBJECT);
        let depth = checked(device, "gbuffer depth", || {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("gbuffer depth"),
                size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Depth32Float,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
        })?;
        let depth_view = depth.create_view(&Default::default());
        for (i, _) in offsets.iter().enumerate() {
            let timestamp_writes = match timer.as_deref_mut() {
                Some(t) => t.render_pass("fill")?,
                None => None,
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("gbuffer fill"),
                color_attachments: &target.layer_attachments(i as u32, sky)?,
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth_view,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind, &[(i as u64 * UNIFORM_STRIDE) as u32]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            match &self.asset {
                None => pass.draw(0..self.vertex_count, 0..1),
                Some(a) => {
                    for (group, range) in a.groups.iter().zip(&a.draws).filter(|(_, r)| !r.is_empty()) {
                        pass.set_bind_group(1, group, &[]);
                        pass.draw(range.clone(), 0..1);
                    }
                }
            }
        }
        Ok(())
    }

    /// Fills `target` (layer `i` at `offsets[i]`) and waits for the device.
    pub fn fill(&self, gpu: &Gpu, target: &GBuffer, offsets: &[Vec2], prefilter: Prefilter) -> Result<(), Error> {
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        checked(&gpu.device, "gbuffer fill", || self.record(gpu, &mut enc, target, offsets, prefilter, None))??;
        gpu.queue.submit([enc.finish()]);
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| Error::Device { what: "gbuffer fill".into(), message: e.to_string() })?;
        Ok(())
    }
}
