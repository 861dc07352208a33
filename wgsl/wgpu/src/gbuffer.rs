//! The supersampled G-buffer the passes read: two `Rgba32Uint` texture
//! arrays, one layer per sample, each texel half of a sample's
//! [`GTexels`] (32 bytes).
//!
//! The renderer fills it: one render pass per layer, its fragment shader
//! writing `agaa_gbuffer_encode(sample, object)`'s `surface` to the first
//! color attachment and `material` to the second (`gbuffer.wgsl` in
//! `agaa-wgsl`), layer `i` rendered with the projection jittered by the
//! frame's `offsets[i]`. Why layers and not MSAA: lavapipe offers 1 and 4
//! samples only and llvmpipe (GL) renders nothing at 4×, so N jittered
//! passes are what runs everywhere, and they take any sample pattern.

use crate::Error;
use crate::error::checked;
use crate::read::map_read;
use agaa_math::gbuffer::{GSample, GTexels, gbuffer_decode, gbuffer_object};
use glam::UVec4;

/// Bytes one sample occupies in the G-buffer.
pub const BYTES_PER_SAMPLE: usize = core::mem::size_of::<GTexels>();
/// Texel format of both G-buffer arrays.
pub const GBUFFER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Uint;
/// Fewest array layers a G-buffer's textures have, whatever its sample
/// count: wgpu's GL backend creates a texture of one layer as a plain
/// `TEXTURE_2D`, which the passes cannot bind as the `texture_2d_array`
/// they read (wgpu issues 1574 and 1614; on llvmpipe the reads return 0),
/// so a 1-sample G-buffer allocates a second, unused layer.
pub const MIN_LAYERS: u32 = 2;
/// The usages [`GBuffer::new`] gives both arrays: a fill's render
/// attachment, the passes' texture binding, copies both ways.
pub const GBUFFER_USAGES: wgpu::TextureUsages = wgpu::TextureUsages::RENDER_ATTACHMENT
    .union(wgpu::TextureUsages::TEXTURE_BINDING)
    .union(wgpu::TextureUsages::COPY_SRC)
    .union(wgpu::TextureUsages::COPY_DST);

/// The two arrays of a G-buffer: `layers` samples per pixel.
#[derive(Debug, Clone)]
pub struct GBuffer {
    layers: u32,
    surface: wgpu::Texture,
    material: wgpu::Texture,
    surface_view: wgpu::TextureView,
    material_view: wgpu::TextureView,
    /// Each layer's surface and material views: a fill pass's attachments.
    layer_views: Vec<[wgpu::TextureView; 2]>,
}

impl GBuffer {
    /// Allocates a G-buffer of `layers` samples per pixel (textures of at
    /// least [`MIN_LAYERS`] layers), [`GBUFFER_USAGES`].
    pub fn new(device: &wgpu::Device, width: u32, height: u32, layers: u32) -> Result<GBuffer, Error> {
        let limits = device.limits();
        let side = limits.max_texture_dimension_2d;
        if width == 0 || height == 0 || layers == 0 {
            return Err(Error::BadInput(format!("a {width}×{height} G-buffer of {layers} layers is empty")));
        }
        if width > side || height > side || layers > limits.max_texture_array_layers {
            return Err(Error::TextureTooLarge {
                size: [width, height, layers],
                limit: [side, limits.max_texture_array_layers],
            });
        }
        let array = |label: &str| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: layers.max(MIN_LAYERS) },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: GBUFFER_FORMAT,
                usage: GBUFFER_USAGES,
                view_formats: &[],
            })
        };
        let (surface, material) =
            checked(device, "G-buffer", || (array("gbuffer surface"), array("gbuffer material")))?;
        Ok(GBuffer { layers, ..GBuffer::from_textures(surface, material)? })
    }

    /// A G-buffer of the renderer's own textures: two 2D [`GBUFFER_FORMAT`]
    /// textures of one size and layer count (at least [`MIN_LAYERS`]: for
    /// one sample, give two layers), one mip, one sample, with
    /// `TEXTURE_BINDING` usage; as many samples per pixel as layers.
    pub fn from_textures(surface: wgpu::Texture, material: wgpu::Texture) -> Result<GBuffer, Error> {
        for (name, t) in [("surface", &surface), ("material", &material)] {
            if t.format() != GBUFFER_FORMAT
                || t.dimension() != wgpu::TextureDimension::D2
                || t.mip_level_count() != 1
                || t.sample_count() != 1
                || t.depth_or_array_layers() < MIN_LAYERS
                || !t.usage().contains(wgpu::TextureUsages::TEXTURE_BINDING)
            {
                return Err(Error::BadInput(format!(
                    "the G-buffer's {name} texture is {:?} {:?} with {} layers, {} mips, {} samples, {:?}: \
                     it must be D2 {GBUFFER_FORMAT:?}, at least {MIN_LAYERS} layers, 1 mip, 1 sample, \
                     with TEXTURE_BINDING",
                    t.dimension(),
                    t.format(),
                    t.depth_or_array_layers(),
                    t.mip_level_count(),
                    t.sample_count(),
                    t.usage()
                )));
            }
        }
        if surface.size() != material.size() {
            return Err(Error::BadInput(format!(
                "the G-buffer's surface texture is {:?} and its material texture {:?}",
                surface.size(),
                material.size()
            )));
        }
        let view = |t: &wgpu::Texture| {
            t.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2Array),
                ..Default::default()
            })
        };
        let mut g = GBuffer {
            layers: surface.depth_or_array_layers(),
            surface_view: view(&surface),
            material_view: view(&material),
            layer_views: Vec::new(),
            surface,
            material,
        };
        g.layer_views = (0..g.layers).map(|i| [g.layer_view(0, i), g.layer_view(1, i)]).collect();
        Ok(g)
    }

    /// The `surface` texels of every sample (normal, depth, roughness,
    /// model): the fill's first color attachment, layer by layer.
    pub fn surface(&self) -> &wgpu::Texture {
        &self.surface
    }

    /// The `material` texels (base color, metallic, specular, emissive,
    /// object): the fill's second color attachment.
    pub fn material(&self) -> &wgpu::Texture {
        &self.material
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.surface.width()
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.surface.height()
    }

    /// Samples (layers) per pixel.
    pub fn layers(&self) -> u32 {
        self.layers
    }

    /// Bytes the two arrays allocate.
    pub fn bytes(&self) -> u64 {
        let layers = self.surface.depth_or_array_layers() as u64;
        self.width() as u64 * self.height() as u64 * layers * BYTES_PER_SAMPLE as u64
    }

    /// The views the passes bind: both arrays, every layer.
    pub fn array_views(&self) -> [&wgpu::TextureView; 2] {
        [&self.surface_view, &self.material_view]
    }

    /// A view of layer `layer` of the surface array (`which` 0) or the
    /// material array (1): a fill pass's color attachments.
    pub fn layer_view(&self, which: u32, layer: u32) -> wgpu::TextureView {
        let t = if which == 0 { &self.surface } else { &self.material };
        t.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2),
            base_array_layer: layer,
            array_layer_count: Some(1),
            ..Default::default()
        })
    }

    /// The fill's two color attachments of layer `layer` (the surface
    /// texels, then the material's), cleared to `clear`
    /// ([`crate::backdrop_clear`]) and stored: a render pass's
    /// `color_attachments`, written by a fragment shader whose outputs 0 and
    /// 1 are `agaa_gbuffer_encode`'s `surface` and `material`.
    pub fn layer_attachments(
        &self,
        layer: u32,
        clear: [wgpu::Color; 2],
    ) -> Result<[Option<wgpu::RenderPassColorAttachment<'_>>; 2], Error> {
        let views = self.layer_views.get(layer as usize).filter(|_| layer < self.layers).ok_or_else(|| {
            Error::BadInput(format!("layer {layer} of a G-buffer of {} samples per pixel", self.layers))
        })?;
        Ok([0, 1].map(|k| {
            Some(wgpu::RenderPassColorAttachment {
                view: &views[k],
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear[k]), store: wgpu::StoreOp::Store },
            })
        }))
    }

    /// Begins layer `layer`'s fill pass on `encoder`: its
    /// [`GBuffer::layer_attachments`] cleared to `clear`, and `depth` (a
    /// [`crate::FILL_DEPTH_FORMAT`] view of the G-buffer's size, for
    /// [`crate::fill_pipeline`]'s depth test) cleared to 1 and discarded.
    pub fn begin_layer_pass<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        layer: u32,
        clear: [wgpu::Color; 2],
        depth: Option<&wgpu::TextureView>,
    ) -> Result<wgpu::RenderPass<'e>, Error> {
        let color_attachments = self.layer_attachments(layer, clear)?;
        let depth_ops = Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard });
        let depth_stencil_attachment =
            depth.map(|view| wgpu::RenderPassDepthStencilAttachment { view, depth_ops, stencil_ops: None });
        Ok(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("agaa fill layer"),
            color_attachments: &color_attachments,
            depth_stencil_attachment,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        }))
    }

    /// Reads every sample back (the textures need `COPY_SRC`), decoded:
    /// pixel-major, `samples[(y·W + x)·N + i]`. Blocks until the device is done.
    pub fn read_back(&self, device: &wgpu::Device, queue: &wgpu::Queue) -> Result<GBufferData, Error> {
        let (width, height, layers) = (self.width(), self.height(), self.layers());
        let row = (width as u64 * 16).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as u64)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as u64;
        let layer_bytes = row * height as u64;
        let size = layer_bytes * layers as u64;
        let staging = |label: &str| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let (b0, b1) = (staging("gbuffer surface read-back"), staging("gbuffer material read-back"));
        let mut enc = device.create_command_encoder(&Default::default());
        for (t, b) in [(&self.surface, &b0), (&self.material, &b1)] {
            enc.copy_texture_to_buffer(
                t.as_image_copy(),
                wgpu::TexelCopyBufferInfo {
                    buffer: b,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(row as u32),
                        rows_per_image: Some(height),
                    },
                },
                // The G-buffer's layers, not the texture's: one sample has two.
                wgpu::Extent3d { depth_or_array_layers: layers, ..self.surface.size() },
            );
        }
        queue.submit([enc.finish()]);
        let (d0, d1) = (map_read(device, &b0)?, map_read(device, &b1)?);
        let texel = |d: &[u8], x: u32, y: u32, l: u32| {
            let at = (l as u64 * layer_bytes + y as u64 * row + x as u64 * 16) as usize;
            UVec4::from_array(bytemuck::pod_read_unaligned::<[u32; 4]>(&d[at..at + 16]))
        };
        let (mut samples, mut objects) = (Vec::new(), Vec::new());
        for y in 0..height {
            for x in 0..width {
                for l in 0..layers {
                    let (t0, t1) = (texel(&d0, x, y, l), texel(&d1, x, y, l));
                    samples.push(gbuffer_decode(t0, t1));
                    objects.push(gbuffer_object(t1));
                }
            }
        }
        Ok(GBufferData { width, height, layers, samples, objects })
    }
}

/// A G-buffer read back to the host.
#[derive(Debug, Clone, PartialEq)]
pub struct GBufferData {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Samples per pixel.
    pub layers: u32,
    /// Pixel-major samples: `samples[(y·W + x)·N + i]`.
    pub samples: Vec<GSample>,
    /// The object id the fill encoded with each sample.
    pub objects: Vec<u32>,
}

impl GBufferData {
    /// The samples of pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> &[GSample] {
        let n = self.layers as usize;
        let at = (y as usize * self.width as usize + x as usize) * n;
        &self.samples[at..at + n]
    }
}
