//! glTF's metallic-roughness materials as [`AssetMaterial`]s: factors
//! checked into their ranges, textures as indices into the asset's images,
//! which hold only the images the materials use (occlusion maps are not
//! read).

use super::{AssetMaterial, MAX_MATERIALS};
use glam::{Vec3, Vec4};

/// glTF's default material (§3.9.6): base color 1, metallic 1, roughness 1,
/// opaque, single-sided, untextured.
pub fn default_material() -> AssetMaterial {
    AssetMaterial {
        name: "default".to_string(),
        base_color_factor: Vec4::ONE,
        metallic_factor: 1.0,
        roughness_factor: 1.0,
        emissive_factor: Vec3::ZERO,
        base_color: None,
        metallic_roughness: None,
        normal: None,
        normal_scale: 1.0,
        emissive: None,
        alpha_cutoff: None,
        double_sided: false,
    }
}

/// `x` clamped to [0, 1], or `default` where it is not finite.
fn unit_or(x: f32, default: f32) -> f32 {
    if x.is_finite() { x.clamp(0.0, 1.0) } else { default }
}

/// Every material of `doc`, in its order, and the glTF image index of
/// each of the asset's images (the order in which the materials first use
/// them). More than [`MAX_MATERIALS`] fails here, before any image is read.
pub fn convert(doc: &gltf::Document) -> Result<(Vec<AssetMaterial>, Vec<usize>), String> {
    let count = doc.materials().len();
    if count > MAX_MATERIALS {
        return Err(format!("{count} materials: at most {MAX_MATERIALS}"));
    }
    let mut images: Vec<usize> = Vec::new();
    let mut image = |texture: gltf::Texture| {
        let i = texture.source().index();
        Some(images.iter().position(|&j| j == i).unwrap_or_else(|| {
            images.push(i);
            images.len() - 1
        }))
    };
    let mut out = Vec::with_capacity(count);
    for (k, m) in doc.materials().enumerate() {
        let pbr = m.pbr_metallic_roughness();
        let c = pbr.base_color_factor();
        let base_color_factor = Vec4::from(c.map(|x| unit_or(x, 1.0)));
        let strength = m.emissive_strength().filter(|s| s.is_finite() && *s >= 0.0).unwrap_or(1.0);
        let e = Vec3::from(m.emissive_factor().map(|x| unit_or(x, 0.0))) * strength;
        let normal_texture = m.normal_texture();
        let normal_scale = normal_texture.as_ref().map_or(1.0, |n| n.scale());
        let alpha_cutoff = match m.alpha_mode() {
            gltf::material::AlphaMode::Mask => {
                Some(m.alpha_cutoff().filter(|c| c.is_finite() && *c >= 0.0).unwrap_or(0.5))
            }
            gltf::material::AlphaMode::Opaque | gltf::material::AlphaMode::Blend => None,
        };
        out.push(AssetMaterial {
            name: m.name().map_or_else(|| format!("material{k}"), str::to_string),
            base_color_factor,
            metallic_factor: unit_or(pbr.metallic_factor(), 1.0),
            roughness_factor: unit_or(pbr.roughness_factor(), 1.0),
            emissive_factor: e,
            base_color: pbr.base_color_texture().and_then(|t| image(t.texture())),
            metallic_roughness: pbr.metallic_roughness_texture().and_then(|t| image(t.texture())),
            normal: normal_texture.and_then(|t| image(t.texture())),
            normal_scale: if normal_scale.is_finite() { normal_scale } else { 1.0 },
            emissive: m.emissive_texture().and_then(|t| image(t.texture())),
            alpha_cutoff,
            double_sided: m.double_sided(),
        });
    }
    Ok((out, images))
}
