//! The bench's frame: built once for a device, a scene and a size, then
//! `render(mode)` → a resolved [`Frame`] with GPU timestamps per pass. It
//! fills the scene's G-buffer ([`GBufferFill`]) and records the AGAA passes
//! through the renderer-facing [`View`], as a renderer would.
//!
//! Passes, in order (this folder's shaders, then agaa-wgpu's): G-buffer fill (N jittered layers) →
//! tiled lighting (AGAA: clustering, at most two aggregates per pixel, each
//! lit once, the metadata, and the merge: each sample's aggregate color plus
//! its own emissive; SSAA: every sample lit, its emissive added), writing
//! the per-sample colors (R11G11B10F) → resolve (the mean of tone-mapped
//! samples). Or, [`Output`], the seed's layout: AGAA's two lit colors per
//! pixel, then a merge pass; or the resolve in the lighting pass. A mode's
//! *shading* time is every pass after the fill ([`Frame::shading_ms`]). The
//! reference (`reference.rs`) is SSAA over a stratified 8×8 pattern, 8 layers
//! at a time.

use super::frame::{Frame, FrameBuffers, TIMED_PASSES, ViewLights, read_image};
use super::gbuffer::GBufferFill;
use super::twin::TwinInputs;
use super::upload::{Source, upload};
use crate::gpu::Gpu;
use crate::scene::Scene;
use crate::scene::raycast::Prefilter;
use agaa_wgpu::{
    Agaa, Camera, Error, FrameInputs, FrameParams, GBuffer, GBufferData, GpuLight, LightBinding, Lights, MAX_LIGHTS,
    Sun, Timestamps, Variant, View, checked, meta_of, read_buffer,
};
use agaa_wgpu::{Method, Mode, Output, Rate, Split};
use glam::Vec2;

/// The bench's renderer of one scene at one size on one device: its
/// G-buffer fill, shadow map and lights, and the AGAA passes a view per
/// frame records (not a wgpu pipeline: it holds several).
pub struct Renderer {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    pub(crate) fill: GBufferFill,
    pub(crate) agaa: Agaa,
    pub(crate) lights: Lights,
    /// The point lights [`Renderer::lights`] holds, for each frame's view.
    points: Vec<GpuLight>,
    view_lights: ViewLights,
    pub(crate) camera: Camera,
    pub(crate) seed: u64,
    spread_scale: f32,
}

impl Renderer {
    /// Builds every pass and uploads `scene` for `width × height`, the point
    /// lights in a uniform buffer.
    pub fn new(gpu: &Gpu, scene: &Scene, width: u32, height: u32) -> Result<Renderer, Error> {
        Renderer::with_light_binding(gpu, scene, width, height, LightBinding::Uniform)
    }

    /// [`Renderer::new`] with the point lights bound as `binding`.
    pub fn with_light_binding(
        gpu: &Gpu,
        scene: &Scene,
        width: u32,
        height: u32,
        binding: LightBinding,
    ) -> Result<Renderer, Error> {
        if scene.lights.len() > MAX_LIGHTS {
            return Err(Error::BadInput(format!(
                "{} point lights; the light uniform holds {MAX_LIGHTS}",
                scene.lights.len()
            )));
        }
        let fill = GBufferFill::new(gpu, scene)?;
        let agaa = Agaa::with_light_binding(&gpu.device, binding)?;
        let view_lights = ViewLights::of(scene);
        let points: Vec<GpuLight> = view_lights
            .points
            .iter()
            .zip(&view_lights.radii)
            .map(|(l, r)| GpuLight {
                position: l.position.to_array(),
                inv_radius: l.inv_radius,
                intensity: l.intensity.to_array(),
                radius: *r,
            })
            .collect();
        let mut lights = Lights::new(&gpu.device);
        let sun = Sun { direction: view_lights.sun_direction, illuminance: view_lights.sun_illuminance };
        lights.set(&gpu.queue, sun, &points)?;
        Ok(Renderer {
            width,
            height,
            fill,
            agaa,
            lights,
            points,
            camera: Camera { tan_half_fov: scene.camera.tan_half_fov(width, height) },
            view_lights,
            seed: crate::scene::DEFAULT_SEED,
            spread_scale: agaa_wgpu::AGGREGATE_SPREAD_SCALE,
        })
    }

    /// The lights as the passes read them (view space).
    pub fn view_lights(&self) -> &ViewLights {
        &self.view_lights
    }

    /// Lights only the scene's first `k` point lights (clamped to the
    /// scene's count) from now on: the scaling measurements vary the light
    /// count without rebuilding the scene. Returns the count in use.
    pub fn use_lights(&mut self, k: usize) -> u32 {
        self.lights.use_first(k)
    }

    /// Scales the aggregate NDF filters' widening from now on: `α² = ᾱ² + k
    /// (α²_filter − ᾱ²)` (1: the filter's own; the SGGX anisotropic
    /// aggregate scales its matrix's spread alike; the default is the
    /// calibrated [`agaa_wgpu::AGGREGATE_SPREAD_SCALE`]).
    pub fn set_spread_scale(&mut self, k: f32) {
        self.spread_scale = k;
    }

    /// The aggregate NDF filters' widening scale ([`Renderer::set_spread_scale`]).
    pub fn spread_scale(&self) -> f32 {
        self.spread_scale
    }

    /// `(tan(fov_x/2), tan(fov_y/2))` of the camera at this size.
    pub fn tan_half_fov(&self) -> Vec2 {
        self.camera.tan_half_fov
    }

    /// The twin's inputs for this renderer's frames: what it uploaded.
    pub fn twin_inputs(&self) -> TwinInputs<'_> {
        TwinInputs { lights: self.view_lights(), tan_half_fov: self.tan_half_fov(), spread_scale: self.spread_scale() }
    }

    /// The inputs of a frame filled into `gbuffer` at `offsets`.
    pub(crate) fn inputs<'a>(&'a self, gbuffer: &'a GBuffer, offsets: &'a [Vec2]) -> FrameInputs<'a> {
        FrameInputs { spread_scale: self.spread_scale, ..FrameInputs::new(gbuffer, &self.lights, self.camera, offsets) }
    }

    /// Renders `mode`, every sample shifted by `shift` pixels (a frame of the
    /// sub-pixel camera path; zero for a still frame).
    pub fn render(&self, gpu: &Gpu, mode: Mode, prefilter: Prefilter, shift: Vec2) -> Result<Frame, Error> {
        let offsets = Self::pattern(mode, shift)?;
        self.run(gpu, mode, Source::Fill(prefilter), &offsets, Variant::FULL, false).map(|(f, _)| f)
    }

    /// [`Renderer::render`] with the lighting pass as `variant`: unlit, it
    /// writes (next to) black instead of shading (AGAA still clusters and
    /// aggregates, SSAA still loads every sample): what the mode costs
    /// before any light; unclustered too, what it costs without clustering.
    /// For the report's accounting.
    pub fn render_variant(
        &self,
        gpu: &Gpu,
        mode: Mode,
        prefilter: Prefilter,
        variant: Variant,
    ) -> Result<Frame, Error> {
        let offsets = Self::pattern(mode, Vec2::ZERO)?;
        self.run(gpu, mode, Source::Fill(prefilter), &offsets, variant, false).map(|(f, _)| f)
    }

    /// [`Renderer::render`], and every intermediate buffer read back.
    pub fn render_buffers(
        &self,
        gpu: &Gpu,
        mode: Mode,
        prefilter: Prefilter,
        shift: Vec2,
    ) -> Result<(Frame, FrameBuffers), Error> {
        let offsets = Self::pattern(mode, shift)?;
        let (frame, buffers) = self.run(gpu, mode, Source::Fill(prefilter), &offsets, Variant::FULL, true)?;
        let buffers = buffers.ok_or_else(|| Error::BadInput("the frame's buffers were not read back".into()))?;
        Ok((frame, buffers))
    }

    /// [`Renderer::render`] with the layers at `offsets` (one per sample)
    /// instead of the standard pattern: for tests and custom patterns.
    pub fn render_at(&self, gpu: &Gpu, mode: Mode, prefilter: Prefilter, offsets: &[Vec2]) -> Result<Frame, Error> {
        if offsets.len() as u32 != mode.samples {
            return Err(Error::BadInput(format!("{} offsets for {} samples", offsets.len(), mode.samples)));
        }
        self.run(gpu, mode, Source::Fill(prefilter), offsets, Variant::FULL, false).map(|(f, _)| f)
    }

    /// [`Renderer::render_buffers`] on the caller's G-buffer (`data`, this
    /// renderer's size, the mode's samples) instead of the fill's.
    pub fn render_gbuffer(&self, gpu: &Gpu, mode: Mode, data: &GBufferData) -> Result<(Frame, FrameBuffers), Error> {
        let offsets = Self::pattern(mode, Vec2::ZERO)?;
        let (frame, buffers) = self.run(gpu, mode, Source::Data(data), &offsets, Variant::FULL, true)?;
        Ok((frame, buffers.ok_or_else(|| Error::BadInput("the frame's buffers were not read back".into()))?))
    }

    fn pattern(mode: Mode, shift: Vec2) -> Result<Vec<Vec2>, Error> {
        let n = mode.samples;
        Ok(agaa_wgpu::standard_pattern(n)
            .ok_or_else(|| Error::BadInput(format!("{n} samples: supported 1, 2, 4, 8, 16")))?
            .into_iter()
            .map(|o| o + shift)
            .collect())
    }

    fn run(
        &self,
        gpu: &Gpu,
        mode: Mode,
        source: Source<'_>,
        offsets: &[Vec2],
        variant: Variant,
        keep: bool,
    ) -> Result<(Frame, Option<FrameBuffers>), Error> {
        let n = mode.samples;
        let (w, h) = (self.width, self.height);
        let pixels = w as u64 * h as u64;
        // A view per frame: the bench renders one frame of each mode, through
        // what a renderer draws every frame with.
        let mut view = View::new(&gpu.device, &self.agaa, (w, h), n, mode.output)?;
        view.lights_mut().set(&gpu.queue, self.lights.sun(), &self.points)?;
        view.lights_mut().use_first(self.lights.count() as usize);
        let mut timer = Timestamps::new(&gpu.device, TIMED_PASSES, true);
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        checked(&gpu.device, "frame", || -> Result<(), Error> {
            match source {
                Source::Fill(p) => {
                    self.fill.record(gpu, &mut enc, view.gbuffer(), offsets, p.for_samples(n), Some(&mut timer))?
                }
                Source::Data(d) => upload(gpu, view.gbuffer(), d)?,
            }
            let params = FrameParams {
                spread_scale: self.spread_scale,
                variant,
                ..FrameParams::new(mode, self.camera, offsets)
            };
            view.record(&gpu.device, &gpu.queue, &mut enc, &params, Some(&mut timer))
        })??;
        let (gb, outputs) = (view.gbuffer(), view.outputs());
        timer.resolve(&mut enc);
        gpu.queue.submit([enc.finish()]);
        let pass_ms = timer.read(&gpu.device, &gpu.queue)?;
        let image = read_image(gpu, outputs.resolved(), pixels, mode.resolve)?;
        let words = |b: &wgpu::Buffer, count: u64| -> Result<Vec<u32>, Error> {
            Ok(bytemuck::pod_collect_to_vec(&read_buffer(&gpu.device, &gpu.queue, b, count.max(1) * 4)?))
        };
        let meta_words = words(outputs.metadata(), agaa_wgpu::meta_words(w, h, n))?;
        let per_sample = outputs.read_rates(&gpu.device, &gpu.queue)?;
        let fixed = matches!(mode.method, Method::Agaa { split: Split::Fixed, .. });
        let all = (1u32 << n) - 1;
        // An AGAA pixel's lit aggregates: two in the fixed split, else one
        // where its mask (the bits below the shading models) is uniform.
        let aggregates = |meta: &[u32], x: u32, y: u32| {
            let mask = meta_of(meta, w, n, x, y) & all;
            if fixed || !(mask == 0 || mask == all) { 2u64 } else { 1 }
        };
        let (points_lit, pixels_lit_once) = match mode.method {
            Method::Ssaa => (pixels * n as u64, if n == 1 { pixels } else { 0 }),
            Method::Agaa { .. } => {
                let (mut points, mut once) = (0, 0);
                for y in 0..h {
                    for x in 0..w {
                        let a = aggregates(&meta_words, x, y);
                        points += a;
                        once += (a == 1) as u64;
                    }
                }
                (points, once)
            }
        };
        let mut frame =
            Frame { width: w, height: h, image, pass_ms, points_lit, pixels_lit_once, pixels_per_sample: 0 };
        if mode.rate != Rate::Aggregated {
            // Each such pixel lights its N samples instead of its aggregates.
            for (p, _) in per_sample.iter().enumerate().filter(|(_, f)| **f) {
                let a = aggregates(&meta_words, p as u32 % w, p as u32 / w);
                frame.points_lit += n as u64 - a;
                frame.pixels_lit_once -= (a == 1) as u64;
                frame.pixels_per_sample += 1;
            }
        }
        if !keep {
            return Ok((frame, None));
        }
        let buffers = FrameBuffers {
            gbuffer: gb.read_back(&gpu.device, &gpu.queue)?,
            offsets: offsets.to_vec(),
            meta: meta_words,
            aggregates: if mode.output == Output::Aggregates {
                words(outputs.aggregates(), pixels * 2)?
            } else {
                Vec::new()
            },
            samples: if mode.output == Output::Resolved {
                Vec::new()
            } else {
                words(outputs.sample_colors(), pixels * n as u64)?
            },
            per_sample,
        };
        Ok((frame, Some(buffers)))
    }
}
