//! The procedural scene on the device, for the G-buffer fill: its
//! materials (`FillMaterial`) and its normal map.

use crate::gpu::Gpu;
use crate::scene::Scene;
use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt;

/// A material as the fill pass reads it (`FillMaterial`, 48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct GpuMaterial {
    base_color: [f32; 3],
    metallic: f32,
    emissive: [f32; 3],
    specular: f32,
    roughness: f32,
    shading_model: u32,
    normal_mapped: u32,
    _pad: u32,
}

/// Uploads the normal map's f16 mip chain as an `Rgba16Float` texture.
fn upload_normal_map(gpu: &Gpu, scene: &Scene) -> wgpu::TextureView {
    let map = &scene.normal_map;
    let tex = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("normal map"),
        size: wgpu::Extent3d { width: map.size, height: map.size, depth_or_array_layers: 1 },
        mip_level_count: map.levels.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba16Float,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (l, (side, _)) in map.levels.iter().enumerate() {
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &tex,
                mip_level: l as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(&map.level_rgba16(l)),
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(side * 8), rows_per_image: Some(*side) },
            wgpu::Extent3d { width: *side, height: *side, depth_or_array_layers: 1 },
        );
    }
    tex.create_view(&Default::default())
}

/// The procedural scene's materials (binding 1) and normal map (2, 3).
pub(super) fn procedural_materials(gpu: &Gpu, scene: &Scene) -> (wgpu::Buffer, (wgpu::TextureView, wgpu::Sampler)) {
    let device = &gpu.device;
    let mats: Vec<GpuMaterial> = scene
        .objects
        .iter()
        .map(|o| {
            let m = o.material;
            GpuMaterial {
                base_color: m.base_color.to_array(),
                metallic: m.metallic,
                emissive: m.emissive.to_array(),
                specular: m.specular,
                roughness: m.roughness,
                shading_model: m.model,
                normal_mapped: m.normal_mapped as u32,
                _pad: 0,
            }
        })
        .collect();
    let materials = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("scene materials"),
        contents: bytemuck::cast_slice(&mats),
        usage: wgpu::BufferUsages::STORAGE,
    });
    let normal_view = upload_normal_map(gpu, scene);
    let normal_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("normal map"),
        address_mode_u: wgpu::AddressMode::Repeat,
        address_mode_v: wgpu::AddressMode::Repeat,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        mipmap_filter: wgpu::MipmapFilterMode::Linear,
        ..Default::default()
    });
    (materials, (normal_view, normal_sampler))
}
