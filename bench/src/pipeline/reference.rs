//! Supersampled frames: SSAA over a stratified `side²` pattern, filled and
//! lit [`SUPERSAMPLE_BATCH`] layers at a time and resolved in the lighting
//! pass, accumulated across batches. The ground truth is one of them
//! ([`Renderer::ground_truth`]): no sample-level pre-filtering, the normal
//! map at its finest level, [`TRUTH_SIDE`]² samples per pixel.

use super::frame::{Frame, TIMED_PASSES, read_image};
use super::renderer::Renderer;
use crate::gpu::Gpu;
use crate::scene::camera::stratified_pattern;
use crate::scene::raycast::Prefilter;
use agaa_wgpu::{Error, FrameInputs, GBuffer, Outputs, Timestamps, checked};
use agaa_wgpu::{Mode, Output, Resolve};
use glam::Vec2;
use std::collections::BTreeMap;

/// Layers per batch of a supersampled frame (and the most a G-buffer
/// binding needs at 640×360: 8 layers are 59 MB, under the 128 MiB
/// storage-binding limit).
pub const SUPERSAMPLE_BATCH: u32 = 8;
/// Side of the ground truth's stratified pattern: 16² = 256 samples per
/// pixel. `agaa-bench report` shows it converged: FLIP against 32² samples
/// is below a fifth of the smallest error it judges.
pub const TRUTH_SIDE: u32 = 16;
/// Side of the pattern the ground truth is checked against for convergence: 32² = 1024.
pub const CONVERGENCE_SIDE: u32 = 32;

impl Renderer {
    /// SSAA over a stratified `side²` pattern (`side²` a multiple of
    /// [`SUPERSAMPLE_BATCH`]), the G-buffer filled with `prefilter` at the
    /// footprint of one of `side²` samples, every sample shifted by
    /// `shift` pixels, resolved as `resolve`.
    pub fn supersample(
        &self,
        gpu: &Gpu,
        side: u32,
        prefilter: Prefilter,
        shift: Vec2,
        resolve: Resolve,
    ) -> Result<Frame, Error> {
        let pattern: Vec<Vec2> = stratified_pattern(side, self.seed).into_iter().map(|o| o + shift).collect();
        let total = pattern.len() as u32;
        if total == 0 || !total.is_multiple_of(SUPERSAMPLE_BATCH) {
            return Err(Error::BadInput(format!(
                "{side}² samples: a supersampled frame takes a multiple of {SUPERSAMPLE_BATCH}"
            )));
        }
        let (w, h) = (self.width, self.height);
        let pixels = w as u64 * h as u64;
        // SSAA resolving in the lighting pass: no per-sample buffer.
        let mode = Mode::ssaa(SUPERSAMPLE_BATCH).with_output(Output::Resolved).with_resolve(resolve);
        let outputs = Outputs::new(&gpu.device, w, h, SUPERSAMPLE_BATCH, Output::Resolved)?;
        let gb = GBuffer::new(&gpu.device, w, h, SUPERSAMPLE_BATCH)?;
        let mut pass_ms = BTreeMap::new();
        for (b, batch) in pattern.chunks(SUPERSAMPLE_BATCH as usize).enumerate() {
            let mut timer = Timestamps::new(&gpu.device, TIMED_PASSES, true);
            let mut enc = gpu.device.create_command_encoder(&Default::default());
            checked(&gpu.device, "supersampled batch", || -> Result<(), Error> {
                self.fill.record(gpu, &mut enc, &gb, batch, prefilter.for_samples(total), Some(&mut timer))?;
                let inputs =
                    FrameInputs { weight: Some(1.0 / total as f32), accumulate: b > 0, ..self.inputs(&gb, batch) };
                self.agaa.record(&gpu.device, &mut enc, &inputs, &outputs, mode, Some(&mut timer))
            })??;
            timer.resolve(&mut enc);
            gpu.queue.submit([enc.finish()]);
            for (k, v) in timer.read(&gpu.device, &gpu.queue)? {
                *pass_ms.entry(k).or_insert(0.0) += v;
            }
        }
        let image = read_image(gpu, outputs.resolved(), pixels, resolve)?;
        Ok(Frame {
            width: w,
            height: h,
            image,
            pass_ms,
            points_lit: pixels * total as u64,
            pixels_lit_once: 0,
            pixels_per_sample: 0,
        })
    }

    /// The ground truth: [`Renderer::supersample`] at `side²` samples (the
    /// default [`TRUTH_SIDE`]) with [`Prefilter::TRUTH`], no sample-level
    /// pre-filtering and the normal map's finest level, so that it carries
    /// none of the filters it judges. `measure::truth` caches it.
    pub fn ground_truth(&self, gpu: &Gpu, side: u32, shift: Vec2, resolve: Resolve) -> Result<Frame, Error> {
        self.supersample(gpu, side, Prefilter::TRUTH, shift, resolve)
    }
}
