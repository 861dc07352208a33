//! The present pass (`present.wgsl`): a [`crate::View`]'s resolved image
//! into the renderer's own storage texture, one pipeline per format.

use crate::error::{checked, shader_module};
use crate::{Error, TILE, shared};
use std::collections::HashMap;
use std::sync::Mutex;

/// The formats a [`crate::View`] presents into, with the WGSL texel format
/// and whether the values are sRGB-encoded: the colour formats every
/// WebGPU device can bind as a write-only storage texture with four
/// channels. `Rgba8Unorm` receives the sRGB encoding of the display-linear
/// image (what an sRGB swapchain would have applied; storage textures
/// cannot be sRGB); the float formats receive the image as it is.
pub const TARGET_FORMATS: [(wgpu::TextureFormat, &str, bool); 3] = [
    (wgpu::TextureFormat::Rgba8Unorm, "rgba8unorm", true),
    (wgpu::TextureFormat::Rgba16Float, "rgba16float", false),
    (wgpu::TextureFormat::Rgba32Float, "rgba32float", false),
];

/// The sRGB transfer function (IEC 61966-2-1) of a linear value clamped to
/// `[0, 1]`: what the present pass writes into an `Rgba8Unorm` target.
/// WGSL twin: `present_srgb_encode` in `present.wgsl`.
pub fn srgb_encode(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}

const SOURCE: &str = include_str!("present.wgsl");
const PATH: &str = "wgsl/wgpu/src/present.wgsl";

/// The present pass of one format.
#[derive(Debug, Clone)]
pub(crate) struct Present {
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::ComputePipeline,
}

impl Present {
    /// The bind group that presents `resolved` into `target`.
    pub(crate) fn bind_group(
        &self,
        device: &wgpu::Device,
        resolved: &wgpu::Buffer,
        target: &wgpu::TextureView,
    ) -> Result<wgpu::BindGroup, Error> {
        checked(device, "present target", || {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("present"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: resolved.as_entire_binding() },
                    wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::TextureView(target) },
                ],
            })
        })
    }

    /// Records the pass over a `size` target bound by `bind`.
    pub(crate) fn dispatch(&self, encoder: &mut wgpu::CommandEncoder, bind: &wgpu::BindGroup, (w, h): (u32, u32)) {
        let mut c =
            encoder.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("present"), timestamp_writes: None });
        c.set_pipeline(&self.pipeline);
        c.set_bind_group(0, bind, &[]);
        c.dispatch_workgroups(w.div_ceil(TILE), h.div_ceil(TILE), 1);
    }
}

/// The present pass of every format used so far on one device.
#[derive(Debug, Default)]
pub(crate) struct Presents {
    built: Mutex<HashMap<wgpu::TextureFormat, Present>>,
}

impl Presents {
    /// The pass writing `format`, built on its first use.
    pub(crate) fn get(&self, device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Present, Error> {
        let Some(&(_, texel, srgb)) = TARGET_FORMATS.iter().find(|(f, _, _)| *f == format) else {
            let names: Vec<String> = TARGET_FORMATS.iter().map(|(f, _, _)| format!("{f:?}")).collect();
            return Err(Error::BadInput(format!("a {format:?} target: the present pass writes {}", names.join(", "))));
        };
        let mut built = self.built.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(p) = built.get(&format) {
            return Ok(p.clone());
        }
        // The shared constants (its workgroup is a TILE × TILE square, as
        // dispatched above), then the target's WGSL type from the table.
        let prelude = format!("{}alias PresentTarget = texture_storage_2d<{texel}, write>;\n", shared::prelude(None));
        let source = agaa_wgsl::compose(&[]).with("present target (agaa-wgpu)", &prelude).with(PATH, SOURCE);
        let module = shader_module(device, "present", &source)?;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("present"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::StorageTexture {
                        access: wgpu::StorageTextureAccess::WriteOnly,
                        format,
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("present"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = checked(device, "present", || {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some("present"),
                layout: Some(&pipeline_layout),
                module: &module,
                entry_point: Some("present_main"),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants: &[("SRGB", srgb as u8 as f64)],
                    zero_initialize_workgroup_memory: false,
                },
                cache: None,
            })
        })?;
        let present = Present { layout, pipeline };
        built.insert(format, present.clone());
        Ok(present)
    }
}

#[cfg(test)]
mod tests {
    use super::srgb_encode;

    #[test]
    fn srgb_encode_meets_the_standards_points() {
        // IEC 61966-2-1: the linear segment ends at 0.0031308 ↦ 0.04045
        // (12.92 × 0.0031308 = 0.040449936), the curve reaches 1 at 1; linear
        // mid-grey 0.5 ↦ 0.735357 and 0.18 ↦ 0.461356 (1.055·x^(1/2.4) − 0.055,
        // evaluated in f64).
        for (linear, encoded) in [(0.0, 0.0), (0.0031308, 0.040449936), (0.18, 0.461356), (0.5, 0.735357), (1.0, 1.0)] {
            assert!(
                (srgb_encode(linear) - encoded).abs() < 2e-6,
                "{linear}: {} against {encoded}",
                srgb_encode(linear)
            );
        }
        assert_eq!(srgb_encode(-1.0), 0.0);
        // Clamped above: 1.055 − 0.055 is 1 − 2⁻²⁴ in f32.
        assert_eq!(srgb_encode(7.0), srgb_encode(1.0));
        assert!((srgb_encode(0.001) - 0.01292).abs() < 1e-9, "the linear segment: 12.92 x");
    }
}
