//! The reference frame: SSAA over a stratified `REFERENCE_SIDE²` pattern,
//! filled and lit `REFERENCE_BATCH` layers at a time, the tone-mapped
//! samples accumulated across batches.

use super::frame::{FLAG_ACCUMULATE, Frame, Pipeline, TILE, read_image, res, storage, tex};
use super::gbuffer::GBuffer;
use super::mode::{Mode, Output};
use super::passes::Entry;
use super::timer::Timer;
use super::{PipelineError, checked};
use crate::gpu::Gpu;
use crate::scene::camera::stratified_pattern;
use crate::scene::raycast::Prefilter;
use glam::Vec2;
use std::collections::BTreeMap;

/// Layers per batch of the reference (and the most a G-buffer binding needs
/// at 640×360: 8 layers are 59 MB, under the 128 MiB storage-binding limit).
pub const REFERENCE_BATCH: u32 = 8;
/// Side of the reference's stratified pattern: 8² = 64 samples per pixel.
pub const REFERENCE_SIDE: u32 = 8;

impl Pipeline {
    /// The reference: SSAA over a stratified `REFERENCE_SIDE²` pattern (64
    /// samples), filled and lit `REFERENCE_BATCH` layers at a time, the
    /// tone-mapped samples accumulated across batches; `shift` as in
    /// [`Pipeline::render`].
    pub fn reference(&self, gpu: &Gpu, prefilter: Prefilter, shift: Vec2) -> Result<Frame, PipelineError> {
        let pattern: Vec<Vec2> = stratified_pattern(REFERENCE_SIDE, self.seed).into_iter().map(|o| o + shift).collect();
        let total = pattern.len() as u32;
        let (w, h) = (self.width, self.height);
        let pixels = w as u64 * h as u64;
        let gb = GBuffer::new(gpu, w, h, REFERENCE_BATCH)?;
        let (v0, v1) = (gb.array_view(0), gb.array_view(1));
        let unused = storage(gpu, "unused binding", 4);
        let resolved = storage(gpu, "resolved", pixels * 4);
        // SSAA resolving in the lighting pass: no per-sample buffer.
        let mode = Mode::ssaa(REFERENCE_BATCH).with_output(Output::Resolved);
        let light = self.passes.pipeline(gpu, Entry::Light, mode, true)?;
        let mut pass_ms = BTreeMap::new();
        for (b, batch) in pattern.chunks(REFERENCE_BATCH as usize).enumerate() {
            if batch.len() as u32 != REFERENCE_BATCH {
                return Err(PipelineError::Limit(format!("a reference batch of {} layers", batch.len())));
            }
            let flags = if b > 0 { FLAG_ACCUMULATE } else { 0 };
            let uniform = self.frame_uniform(gpu, batch, flags, 0.0, 1.0 / total as f32);
            let mut timer = Timer::new(gpu, true)?;
            let mut enc = gpu.device.create_command_encoder(&Default::default());
            checked(&gpu.device, "reference batch", || -> Result<(), PipelineError> {
                self.fill.record(gpu, &mut enc, &gb, batch, prefilter.for_samples(total), &mut timer)?;
                let groups = (w.div_ceil(TILE), h.div_ceil(TILE));
                let l =
                    [res(&uniform), res(&self.lights), tex(&v0), tex(&v1), res(&unused), res(&unused), res(&resolved)];
                light.dispatch(gpu, &mut enc, &l, groups, &mut timer, "light");
                Ok(())
            })??;
            for (k, v) in timer.submit(gpu, enc)? {
                *pass_ms.entry(k).or_insert(0.0) += v;
            }
        }
        let image = read_image(gpu, &resolved, pixels)?;
        Ok(Frame { width: w, height: h, image, pass_ms, points_lit: pixels * total as u64, pixels_lit_once: 0 })
    }
}
