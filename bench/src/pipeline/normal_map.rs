//! The scene's normal map on the device, for the G-buffer fill.

use crate::gpu::Gpu;
use crate::scene::Scene;

/// Uploads the normal map's f16 mip chain as an `Rgba16Float` texture.
pub(super) fn upload_normal_map(gpu: &Gpu, scene: &Scene) -> wgpu::TextureView {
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
