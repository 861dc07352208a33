//! The procedural scene on the device, for the G-buffer fill: its
//! materials (`FillMaterial`) and its normal map.

use super::asset_fill::upload;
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
    let levels: Vec<(u32, u32, Vec<u8>)> = (0..map.levels.len())
        .map(|l| (map.levels[l].0, map.levels[l].0, bytemuck::cast_slice(&map.level_rgba16(l)).to_vec()))
        .collect();
    upload(gpu, "normal map", wgpu::TextureFormat::Rgba16Float, &levels)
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
