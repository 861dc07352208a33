//! A glTF asset's G-buffer fill (`asset_fill.wgsl`): its materials'
//! factors, their textures with full mip chains, and one bind group of
//! textures per material, drawn one material at a time. Colour textures
//! are `Rgba8UnormSrgb`, their mips averaged in linear light; the normal
//! map's mips are the unnormalized means of its unit texel normals
//! ([`NormalMips`], `Rgba16Float`), the chain Toksvig reads |N̄| from, as
//! the procedural scene's normal map is.

use crate::gpu::Gpu;
use crate::scene::gltf::{Asset, AssetImage, AssetMaterial};
use crate::scene::model;
use agaa_math::packing::f16_bits;
use agaa_math::toksvig::NormalMips;
use agaa_wgpu::Error;
use agaa_wgsl::{Composed, Module, compose};
use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use std::collections::HashMap;
use std::ops::Range;
use wgpu::util::DeviceExt;

/// The asset fill composed with the library it calls: `fill_common.wgsl`
/// and `asset_fill.wgsl` beside this file.
pub fn asset_fill_source() -> Composed {
    compose(&[Module::Kaplanyan, Module::Toksvig, Module::Gbuffer, Module::Material])
        .with("bench/src/pipeline/fill_common.wgsl", include_str!("fill_common.wgsl"))
        .with("bench/src/pipeline/asset_fill.wgsl", include_str!("asset_fill.wgsl"))
}

/// A material as the asset fill reads it (`AssetMaterial`, 64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct AssetGpuMaterial {
    base_color: [f32; 4],
    emissive: [f32; 3],
    normal_scale: f32,
    metallic: f32,
    roughness: f32,
    alpha_cutoff: f32,
    flags: u32,
    model: u32,
    _pad: [u32; 3],
}

impl AssetGpuMaterial {
    fn of(m: &AssetMaterial) -> AssetGpuMaterial {
        AssetGpuMaterial {
            base_color: m.base_color_factor.to_array(),
            emissive: m.emissive_factor.to_array(),
            normal_scale: m.normal_scale,
            metallic: m.metallic_factor,
            roughness: m.roughness_factor,
            alpha_cutoff: m.alpha_cutoff.unwrap_or(-1.0),
            flags: m.double_sided as u32,
            model: model::STANDARD,
            _pad: [0; 3],
        }
    }
}

/// How a texture's texels are read: its format and its mip rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Role {
    /// sRGB-encoded colour (base color, emissive).
    Srgb,
    /// Linear data (metallic-roughness).
    Linear,
    /// A tangent-space normal map, `(2c − 1)` per channel.
    Normal,
}

/// The asset's fill resources: what [`super::gbuffer::GBufferFill`] binds
/// and draws besides its own.
pub(super) struct AssetFill {
    /// Group 0 binding 1: every material's factors.
    pub(super) materials: wgpu::Buffer,
    /// Group 1, per material: its four textures and the sampler.
    pub(super) layout: wgpu::BindGroupLayout,
    pub(super) groups: Vec<wgpu::BindGroup>,
    /// Per material, its vertices' range (`Asset::draws`).
    pub(super) draws: Vec<Range<u32>>,
}

/// sRGB's decoding of an 8-bit code to linear (IEC 61966-2-1).
fn srgb_to_linear(c: u8) -> f32 {
    let v = c as f32 / 255.0;
    if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
}

/// sRGB's encoding of a linear value to the nearest 8-bit code.
fn linear_to_srgb(v: f32) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let e = if v <= 0.003_130_8 { v * 12.92 } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 };
    (e * 255.0).round() as u8
}

/// The next mip of a `w × h` level of `channels` per texel: each texel the
/// mean of the up to 2×2 it covers (an odd edge's last row or column joins
/// the texel before it, as [`NormalMips`] does).
fn halve(w: u32, h: u32, texels: &[[f32; 4]]) -> (u32, u32, Vec<[f32; 4]>) {
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut sum = vec![[0.0f32; 4]; (nw * nh) as usize];
    let mut count = vec![0u32; sum.len()];
    for y in 0..h {
        for x in 0..w {
            let d = ((y / 2).min(nh - 1) * nw + (x / 2).min(nw - 1)) as usize;
            for c in 0..4 {
                sum[d][c] += texels[(y * w + x) as usize][c];
            }
            count[d] += 1;
        }
    }
    let out = sum.iter().zip(&count).map(|(s, &k)| s.map(|v| v / k as f32)).collect();
    (nw, nh, out)
}

/// A texture's mip levels as `(width, height, bytes)`, in its role's format.
fn levels(image: &AssetImage, role: Role) -> Vec<(u32, u32, Vec<u8>)> {
    let (w, h) = (image.width, image.height);
    if role == Role::Normal {
        let normals: Vec<Vec3> = image
            .rgba
            .chunks_exact(4)
            .map(|p| {
                let v = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) * (2.0 / 255.0) - Vec3::ONE;
                v.try_normalize().unwrap_or(Vec3::Z)
            })
            .collect();
        let Ok(mips) = NormalMips::build(w, h, normals) else { return Vec::new() };
        return (0..mips.level_count())
            .filter_map(|l| {
                let (lw, lh) = mips.size(l)?;
                let bytes = (0..lh)
                    .flat_map(|y| (0..lw).map(move |x| (x, y)))
                    .flat_map(|(x, y)| {
                        let n = mips.texel(l, x, y).unwrap_or(Vec3::Z);
                        [n.x, n.y, n.z, 0.0].map(|c| f16_bits(c) as u16)
                    })
                    .flat_map(u16::to_le_bytes)
                    .collect();
                Some((lw, lh, bytes))
            })
            .collect();
    }
    let decode = |c: u8, channel: usize| {
        if role == Role::Srgb && channel < 3 { srgb_to_linear(c) } else { c as f32 / 255.0 }
    };
    let encode = |v: f32, channel: usize| {
        if role == Role::Srgb && channel < 3 { linear_to_srgb(v) } else { (v.clamp(0.0, 1.0) * 255.0).round() as u8 }
    };
    let mut level: Vec<[f32; 4]> = image.rgba.chunks_exact(4).map(|p| [0, 1, 2, 3].map(|c| decode(p[c], c))).collect();
    let (mut lw, mut lh) = (w, h);
    let mut out = vec![(w, h, image.rgba.clone())];
    while lw > 1 || lh > 1 {
        (lw, lh, level) = halve(lw, lh, &level);
        out.push((lw, lh, level.iter().flat_map(|t| [0, 1, 2, 3].map(|c| encode(t[c], c))).collect()));
    }
    out
}

/// Uploads `levels` (`(width, height, bytes)` from level 0 down) as a
/// texture of `format` (8 bytes a texel for `Rgba16Float`, 4 otherwise).
pub(super) fn upload(
    gpu: &Gpu,
    label: &str,
    format: wgpu::TextureFormat,
    levels: &[(u32, u32, Vec<u8>)],
) -> wgpu::TextureView {
    let texel = if format == wgpu::TextureFormat::Rgba16Float { 8 } else { 4 };
    let (w, h) = (levels[0].0, levels[0].1);
    let tex = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
        mip_level_count: levels.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (l, (lw, lh, bytes)) in levels.iter().enumerate() {
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &tex,
                mip_level: l as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            bytes,
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(lw * texel), rows_per_image: Some(*lh) },
            wgpu::Extent3d { width: *lw, height: *lh, depth_or_array_layers: 1 },
        );
    }
    tex.create_view(&Default::default())
}

fn format(role: Role) -> wgpu::TextureFormat {
    match role {
        Role::Srgb => wgpu::TextureFormat::Rgba8UnormSrgb,
        Role::Linear => wgpu::TextureFormat::Rgba8Unorm,
        Role::Normal => wgpu::TextureFormat::Rgba16Float,
    }
}

/// The texture a material reads where it has none: white for a colour or
/// the metallic-roughness map (the factors alone), +Z for the normal map.
fn default_level(role: Role) -> Vec<(u32, u32, Vec<u8>)> {
    let bytes = match role {
        Role::Normal => {
            [0.0f32, 0.0, 1.0, 0.0].map(|c| f16_bits(c) as u16).iter().flat_map(|v| v.to_le_bytes()).collect()
        }
        _ => vec![255; 4],
    };
    vec![(1, 1, bytes)]
}

fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

impl AssetFill {
    /// Uploads `asset`'s materials and textures (each image once per role
    /// it is read in).
    pub(super) fn new(gpu: &Gpu, asset: &Asset) -> Result<AssetFill, Error> {
        let device = &gpu.device;
        let mats: Vec<AssetGpuMaterial> = asset.materials.iter().map(AssetGpuMaterial::of).collect();
        let materials = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("asset materials"),
            contents: bytemuck::cast_slice(&mats),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("asset material"),
            entries: &[
                texture_entry(0),
                texture_entry(1),
                texture_entry(2),
                texture_entry(3),
                wgpu::BindGroupLayoutEntry {
                    binding: 4,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("asset material"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        let mut views: HashMap<(Option<usize>, Role), wgpu::TextureView> = HashMap::new();
        let mut view = |image: Option<usize>, role: Role| -> Result<wgpu::TextureView, Error> {
            if let Some(v) = views.get(&(image, role)) {
                return Ok(v.clone());
            }
            let levels = match image.map(|i| asset.images.get(i).ok_or(i)) {
                Some(Ok(img)) => levels(img, role),
                Some(Err(i)) => return Err(Error::BadInput(format!("{}: no image {i}", asset.name))),
                None => default_level(role),
            };
            if levels.is_empty() {
                return Err(Error::BadInput(format!("{}: image {image:?} is empty", asset.name)));
            }
            let v = upload(gpu, "asset texture", format(role), &levels);
            views.insert((image, role), v.clone());
            Ok(v)
        };
        let mut groups = Vec::with_capacity(asset.materials.len());
        for m in &asset.materials {
            let textures = [
                view(m.base_color, Role::Srgb)?,
                view(m.metallic_roughness, Role::Linear)?,
                view(m.normal, Role::Normal)?,
                view(m.emissive, Role::Srgb)?,
            ];
            let mut entries: Vec<wgpu::BindGroupEntry> = textures
                .iter()
                .enumerate()
                .map(|(k, v)| wgpu::BindGroupEntry {
                    binding: k as u32,
                    resource: wgpu::BindingResource::TextureView(v),
                })
                .collect();
            entries.push(wgpu::BindGroupEntry { binding: 4, resource: wgpu::BindingResource::Sampler(&sampler) });
            groups.push(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("asset material"),
                layout: &layout,
                entries: &entries,
            }));
        }
        Ok(AssetFill { materials, layout, groups, draws: asset.draws.clone() })
    }
}
