//! A G-buffer written from the host: the caller's samples in place of the
//! fill's, for pixels no view of the scene holds often enough to test
//! (three shading models in one pixel, emissive on chosen samples).

use crate::gpu::Gpu;
use crate::scene::raycast::Prefilter;
use agaa_math::gbuffer::gbuffer_encode;
use agaa_wgpu::{Error, GBuffer, GBufferData};

/// What a frame's G-buffer holds: the scene filled at the frame's offsets
/// with a pre-filter, or the caller's samples.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Source<'a> {
    Fill(Prefilter),
    Data(&'a GBufferData),
}

/// Writes `data` into `gbuffer` (through the queue, so before the frame's
/// commands run). `data` must match its size and layers.
pub(crate) fn upload(gpu: &Gpu, gbuffer: &GBuffer, data: &GBufferData) -> Result<(), Error> {
    let (w, h, n) = (gbuffer.width(), gbuffer.height(), gbuffer.layers());
    if (data.width, data.height, data.layers) != (w, h, n) || data.samples.len() != (w * h * n) as usize {
        return Err(Error::BadInput(format!(
            "a {}×{}×{} G-buffer ({} samples) for a {w}×{h}×{n} frame",
            data.width,
            data.height,
            data.layers,
            data.samples.len()
        )));
    }
    // Layer-major rows of 16-byte texels, as the textures hold them.
    let (mut surface, mut material) = (Vec::new(), Vec::new());
    for l in 0..n {
        for y in 0..h {
            for x in 0..w {
                let at = ((y * w + x) * n + l) as usize;
                let t = gbuffer_encode(data.samples[at], data.objects.get(at).copied().unwrap_or(0));
                surface.extend(t.surface.to_array().map(u32::to_le_bytes).concat());
                material.extend(t.material.to_array().map(u32::to_le_bytes).concat());
            }
        }
    }
    for (texture, bytes) in [(gbuffer.surface(), &surface), (gbuffer.material(), &material)] {
        gpu.queue.write_texture(
            texture.as_image_copy(),
            bytes,
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * 16), rows_per_image: Some(h) },
            wgpu::Extent3d { width: w, height: h, depth_or_array_layers: n },
        );
    }
    Ok(())
}
