//! The AGAA pipeline a renderer calls: built once for a device, a scene and
//! a size, then `render(mode)` → a resolved [`Frame`] with GPU timestamps per
//! pass.
//!
//! Passes, in order (`wgsl/passes/`): G-buffer fill (N jittered layers) →
//! tiled lighting (AGAA: clustering, at most two aggregates per pixel, each
//! lit once, the metadata, and the merge: each sample's aggregate color plus
//! its own emissive; SSAA: every sample lit, its emissive added), writing
//! the per-sample colors (R11G11B10F) → resolve (the mean of tone-mapped
//! samples). Or, [`Output`], the seed's layout: AGAA's two lit colors per
//! pixel, then a merge pass; or the resolve in the lighting pass. A mode's
//! *shading* time is every pass after the fill ([`Frame::shading_ms`]). The
//! reference (`reference.rs`) is SSAA over a stratified 8×8 pattern, 8 layers
//! at a time.

use super::gbuffer::{BYTES_PER_SAMPLE, GBuffer, GBufferData, GBufferFill};
use super::mode::{Method, Mode, Output, Resolve, Split};
use super::passes::{Entry, LightBinding, Passes, Variant};
use super::timer::Timer;
use super::{PipelineError, checked, read_buffer};
use crate::gpu::Gpu;
use crate::scene::Scene;
use crate::scene::camera::standard_pattern;
use crate::scene::raycast::Prefilter;
use bytemuck::{Pod, Zeroable};
use glam::{Vec2, Vec3};
use std::collections::BTreeMap;
use wgpu::util::DeviceExt;

/// Point lights the light uniform holds (`FRAME_MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 256;
/// Tile side of the lighting pass (its workgroup is one tile).
pub const TILE: u32 = 8;
/// Bit of [`GpuFrame`]'s flags: the resolve adds to the resolved image
/// instead of replacing it (a reference's batches after the first).
pub(crate) const FLAG_ACCUMULATE: u32 = 16;

/// A resolved frame and what it cost.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The resolved image: per pixel the mean of tone-mapped samples, linear
    /// display values in `[0, 1)`, row-major.
    pub image: Vec<Vec3>,
    /// GPU milliseconds per pass (`fill`, `light`, `merge`, `resolve`);
    /// empty without timestamps.
    pub pass_ms: BTreeMap<&'static str, f64>,
    /// Lighting evaluations (aggregates or samples lit) in the frame.
    pub points_lit: u64,
    /// Pixels lit exactly once (AGAA adaptive with one aggregate).
    pub pixels_lit_once: u64,
}

/// The passes after the G-buffer fill: a mode's shading cost.
pub const SHADING_PASSES: [&str; 3] = ["light", "merge", "resolve"];

impl Frame {
    /// Milliseconds of one pass, 0 if untimed.
    pub fn ms(&self, pass: &str) -> f64 {
        self.pass_ms.get(pass).copied().unwrap_or(0.0)
    }

    /// Milliseconds of every pass between the filled G-buffer and the
    /// resolved image ([`SHADING_PASSES`]): the cost a mode is compared on.
    pub fn shading_ms(&self) -> f64 {
        SHADING_PASSES.iter().map(|p| self.ms(p)).sum()
    }

    /// The resolved pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> Vec3 {
        self.image[(y * self.width + x) as usize]
    }
}

/// A frame's intermediate buffers, read back for the pass-level harness.
#[derive(Debug, Clone)]
pub struct FrameBuffers {
    /// The G-buffer.
    pub gbuffer: GBufferData,
    /// Offsets the layers were filled at (pixels).
    pub offsets: Vec<Vec2>,
    /// Packed metadata words ([`meta_word`]); empty for SSAA.
    pub meta: Vec<u32>,
    /// AGAA's two lit colors per pixel, R11G11B10F ([`Output::Aggregates`]
    /// only; empty otherwise).
    pub aggregates: Vec<u32>,
    /// The per-sample colors, R11G11B10F, `N` per pixel; empty when the
    /// lighting pass resolved.
    pub samples: Vec<u32>,
}

/// The metadata word of pixel `(x, y)` in a `width`-wide frame and the
/// shift of its 16 bits: for N ≤ 8 two pixels of a row per `u32` (rows
/// padded to an even width; GL cannot store to `R16Uint` textures), for
/// N = 16 a word per pixel. WGSL twin: `frame_meta_word` in
/// `wgsl/passes/frame.wgsl`.
pub fn meta_word(width: u32, samples: u32, x: u32, y: u32) -> (usize, u32) {
    if samples > 8 { ((y * width + x) as usize, 0) } else { ((y * width.div_ceil(2) + x / 2) as usize, 16 * (x & 1)) }
}

/// Words of AGAA metadata a `width × height` frame of `samples` allocates.
pub fn meta_words(width: u32, height: u32, samples: u32) -> u64 {
    if samples > 8 { width as u64 * height as u64 } else { width.div_ceil(2) as u64 * height as u64 }
}

impl FrameBuffers {
    /// The metadata of pixel `(x, y)`.
    pub fn meta_of(&self, x: u32, y: u32) -> u32 {
        let n = self.gbuffer.layers;
        let (word, shift) = meta_word(self.gbuffer.width, n, x, y);
        if n > 8 { self.meta[word] } else { (self.meta[word] >> shift) & 0xffff }
    }
}

/// The uniforms every pass of a frame reads (`Frame` in `wgsl/passes/frame.wgsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct GpuFrame {
    size: [u32; 2],
    samples: u32,
    light_count: u32,
    ndc_scale: [f32; 2],
    tan_half_fov: [f32; 2],
    sun_direction: [f32; 3],
    split_threshold: f32,
    sun_illuminance: [f32; 3],
    flags: u32,
    resolve_scale: f32,
    spread_scale: f32,
    pad: [f32; 2],
    offsets: [[f32; 4]; 16],
}

/// A point light as the light uniform holds it (`PassLight`, 32 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct GpuLight {
    position: [f32; 3],
    inv_radius: f32,
    intensity: [f32; 3],
    radius: f32,
}

/// The scene's lights as both the passes and their twins read them: view
/// space, f32 (one transform on the host).
#[derive(Debug, Clone)]
pub struct ViewLights {
    /// Unit direction toward the sun, view space.
    pub sun_direction: Vec3,
    /// Sun illuminance.
    pub sun_illuminance: Vec3,
    /// Point lights, view space.
    pub points: Vec<agaa_math::stages::StageLight>,
    /// Their radii.
    pub radii: Vec<f32>,
}

impl ViewLights {
    /// The lights of `scene` in its camera's view space.
    pub fn of(scene: &Scene) -> ViewLights {
        let view = scene.camera.view();
        ViewLights {
            sun_direction: view.transform_vector3(scene.sun.direction).normalize(),
            sun_illuminance: scene.sun.illuminance,
            points: scene
                .lights
                .iter()
                .map(|l| agaa_math::stages::StageLight {
                    position: view.transform_point3(l.position),
                    inv_radius: 1.0 / l.radius,
                    intensity: l.intensity,
                })
                .collect(),
            radii: scene.lights.iter().map(|l| l.radius).collect(),
        }
    }
}

/// The pipeline for one scene and size on one device.
pub struct Pipeline {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    pub(crate) fill: GBufferFill,
    pub(crate) passes: Passes,
    pub(crate) lights: wgpu::Buffer,
    view_lights: ViewLights,
    tan_half_fov: Vec2,
    pub(crate) seed: u64,
    light_count: u32,
    spread_scale: f32,
}

/// Bytes a `w`×`h` frame at `samples` per pixel allocates on the device, at
/// most: per sample the G-buffer's [`BYTES_PER_SAMPLE`] and a color (4 B);
/// per pixel two aggregate colors (8 B), the resolved image (16 B) and the
/// metadata (at most 4 B), as [`Pipeline::render`] allocates them.
pub fn frame_bytes(w: u32, h: u32, samples: u32) -> u64 {
    let per_sample = BYTES_PER_SAMPLE as u64 + 4;
    w as u64 * h as u64 * (samples as u64 * per_sample + 8 + 16 + 4)
}

/// A zeroed storage buffer of `words` 32-bit words (at least one), named
/// `label` for the device's errors. Checked against the adapter's largest
/// buffer and storage binding first, so that a frame too large for the
/// device is an error naming the buffer, its size and the limit, not a
/// validation failure at the first dispatch that binds it.
pub(crate) fn storage(gpu: &Gpu, label: &str, words: u64) -> Result<wgpu::Buffer, PipelineError> {
    let size = words.max(1).checked_mul(4).ok_or_else(|| PipelineError::Limit(format!("{label}: {words} words")))?;
    let limits = gpu.device.limits();
    let limit = limits.max_buffer_size.min(limits.max_storage_buffer_binding_size);
    if size > limit {
        return Err(PipelineError::Limit(format!(
            "the {label} buffer would be {} MiB; this adapter binds at most {} MiB per storage buffer \
             (max_storage_buffer_binding_size): lower --size or --samples",
            size.div_ceil(1 << 20),
            limit >> 20
        )));
    }
    checked(&gpu.device, label, || {
        gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    })
}

impl Pipeline {
    /// Builds every pass and uploads `scene` for `width × height`, the point
    /// lights in a uniform buffer.
    pub fn new(gpu: &Gpu, scene: &Scene, width: u32, height: u32) -> Result<Pipeline, PipelineError> {
        Pipeline::with_light_binding(gpu, scene, width, height, LightBinding::Uniform)
    }

    /// [`Pipeline::new`] with the point lights bound as `binding`.
    pub fn with_light_binding(
        gpu: &Gpu,
        scene: &Scene,
        width: u32,
        height: u32,
        binding: LightBinding,
    ) -> Result<Pipeline, PipelineError> {
        if scene.lights.len() > MAX_LIGHTS {
            return Err(PipelineError::Limit(format!(
                "{} point lights; the light uniform holds {MAX_LIGHTS}",
                scene.lights.len()
            )));
        }
        let fill = GBufferFill::new(gpu, scene)?;
        let passes = Passes::new(gpu, binding)?;
        let view_lights = ViewLights::of(scene);
        let mut items = vec![GpuLight::zeroed(); MAX_LIGHTS];
        for (k, (l, r)) in view_lights.points.iter().zip(&view_lights.radii).enumerate() {
            items[k] = GpuLight {
                position: l.position.to_array(),
                inv_radius: l.inv_radius,
                intensity: l.intensity.to_array(),
                radius: *r,
            };
        }
        let lights = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lights"),
            contents: bytemuck::cast_slice(&items),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::STORAGE,
        });
        Ok(Pipeline {
            width,
            height,
            fill,
            passes,
            lights,
            tan_half_fov: scene.camera.tan_half_fov(width, height),
            light_count: view_lights.points.len() as u32,
            view_lights,
            seed: crate::scene::DEFAULT_SEED,
            spread_scale: super::mode::AGGREGATE_SPREAD_SCALE,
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
        self.light_count = k.min(self.view_lights.points.len()) as u32;
        self.light_count
    }

    /// Scales the aggregate NDF filters' widening from now on: `α² = ᾱ² + k
    /// (α²_filter − ᾱ²)` (1: the filter's own; the SGGX anisotropic
    /// aggregate scales its matrix's spread alike; the default is the
    /// calibrated [`super::mode::AGGREGATE_SPREAD_SCALE`]).
    pub fn set_spread_scale(&mut self, k: f32) {
        self.spread_scale = k;
    }

    /// The aggregate NDF filters' widening scale ([`Pipeline::set_spread_scale`]).
    pub fn spread_scale(&self) -> f32 {
        self.spread_scale
    }

    /// `(tan(fov_x/2), tan(fov_y/2))` of the camera at this size.
    pub fn tan_half_fov(&self) -> Vec2 {
        self.tan_half_fov
    }

    pub(crate) fn frame_uniform(
        &self,
        gpu: &Gpu,
        offsets: &[Vec2],
        flags: u32,
        split_threshold: f32,
        resolve_scale: f32,
    ) -> wgpu::Buffer {
        let mut o = [[0.0f32; 4]; 16];
        for (k, v) in offsets.iter().enumerate().take(16) {
            o[k] = [v.x, v.y, 0.0, 0.0];
        }
        let frame = GpuFrame {
            size: [self.width, self.height],
            samples: offsets.len() as u32,
            light_count: self.light_count,
            ndc_scale: [2.0 / self.width as f32, 2.0 / self.height as f32],
            tan_half_fov: self.tan_half_fov.to_array(),
            sun_direction: self.view_lights.sun_direction.to_array(),
            split_threshold,
            sun_illuminance: self.view_lights.sun_illuminance.to_array(),
            flags,
            resolve_scale,
            spread_scale: self.spread_scale,
            pad: [0.0; 2],
            offsets: o,
        };
        gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("frame"),
            contents: bytemuck::bytes_of(&frame),
            usage: wgpu::BufferUsages::UNIFORM,
        })
    }

    /// Renders `mode`, every sample shifted by `shift` pixels (a frame of the
    /// sub-pixel camera path; zero for a still frame).
    pub fn render(&self, gpu: &Gpu, mode: Mode, prefilter: Prefilter, shift: Vec2) -> Result<Frame, PipelineError> {
        let offsets = Self::pattern(mode, shift)?;
        self.run(gpu, mode, prefilter, &offsets, Variant::FULL, false).map(|(f, _)| f)
    }

    /// [`Pipeline::render`] with the lighting pass as `variant`: unlit, it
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
    ) -> Result<Frame, PipelineError> {
        let offsets = Self::pattern(mode, Vec2::ZERO)?;
        self.run(gpu, mode, prefilter, &offsets, variant, false).map(|(f, _)| f)
    }

    /// [`Pipeline::render`], and every intermediate buffer read back.
    pub fn render_buffers(
        &self,
        gpu: &Gpu,
        mode: Mode,
        prefilter: Prefilter,
        shift: Vec2,
    ) -> Result<(Frame, FrameBuffers), PipelineError> {
        let offsets = Self::pattern(mode, shift)?;
        let (frame, buffers) = self.run(gpu, mode, prefilter, &offsets, Variant::FULL, true)?;
        let buffers = buffers.ok_or_else(|| PipelineError::Gpu("the frame's buffers were not read back".into()))?;
        Ok((frame, buffers))
    }

    /// [`Pipeline::render`] with the layers at `offsets` (one per sample)
    /// instead of the standard pattern: for tests and custom patterns.
    pub fn render_at(
        &self,
        gpu: &Gpu,
        mode: Mode,
        prefilter: Prefilter,
        offsets: &[Vec2],
    ) -> Result<Frame, PipelineError> {
        if offsets.len() as u32 != mode.samples {
            return Err(PipelineError::Limit(format!("{} offsets for {} samples", offsets.len(), mode.samples)));
        }
        self.run(gpu, mode, prefilter, offsets, Variant::FULL, false).map(|(f, _)| f)
    }

    fn pattern(mode: Mode, shift: Vec2) -> Result<Vec<Vec2>, PipelineError> {
        let n = mode.samples;
        Ok(standard_pattern(n)
            .ok_or_else(|| PipelineError::Limit(format!("{n} samples: supported 1, 2, 4, 8, 16")))?
            .into_iter()
            .map(|o| o + shift)
            .collect())
    }

    fn run(
        &self,
        gpu: &Gpu,
        mode: Mode,
        prefilter: Prefilter,
        offsets: &[Vec2],
        variant: Variant,
        keep: bool,
    ) -> Result<(Frame, Option<FrameBuffers>), PipelineError> {
        let n = mode.samples;
        let (w, h) = (self.width, self.height);
        let pixels = w as u64 * h as u64;
        let agaa = mode.is_agaa();
        // The buffers first: each is checked against the device's limits,
        // so a frame too large fails before the G-buffer is allocated.
        let meta = storage(gpu, "metadata", if agaa { meta_words(w, h, n) } else { 1 })?;
        let aggregates = mode.output == Output::Aggregates;
        let lit = storage(gpu, "aggregate colors", if aggregates { pixels * 2 } else { 1 })?;
        let samples =
            storage(gpu, "sample colors", if mode.output == Output::Resolved { 1 } else { pixels * n as u64 })?;
        let resolved = storage(gpu, "resolved", pixels * 4)?;
        let unused = storage(gpu, "unused binding", 4)?;
        let gb = GBuffer::new(gpu, w, h, n)?;
        let split = match mode.method {
            Method::Agaa { split, .. } => split.params().split_threshold,
            Method::Ssaa => 0.0,
        };
        let uniform = self.frame_uniform(gpu, offsets, 0, split, 1.0 / n as f32);
        let (v0, v1) = (gb.array_view(0), gb.array_view(1));
        let light = self.passes.pipeline(gpu, Entry::Light, mode, variant)?;
        let resolve = self.passes.pipeline(gpu, Entry::Resolve, mode, Variant::FULL)?;
        let mut timer = Timer::new(gpu, true)?;
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        checked(&gpu.device, "frame", || -> Result<(), PipelineError> {
            self.fill.record(gpu, &mut enc, &gb, offsets, prefilter.for_samples(n), &mut timer)?;
            let groups = (w.div_ceil(TILE), h.div_ceil(TILE));
            let out = if aggregates { &lit } else { &samples };
            let l = [res(&uniform), res(&self.lights), tex(&v0), tex(&v1), res(&meta), res(out), res(&resolved)];
            light.dispatch(gpu, &mut enc, &l, groups, &mut timer, "light");
            if aggregates {
                let m = [res(&uniform), tex(&v1), res(&meta), res(&lit), res(&samples), res(&unused)];
                let merge = self.passes.pipeline(gpu, Entry::Merge, mode, Variant::FULL)?;
                merge.dispatch(gpu, &mut enc, &m, groups, &mut timer, "merge");
            }
            if mode.output != Output::Resolved {
                let r = [res(&uniform), tex(&v1), res(&unused), res(&unused), res(&samples), res(&resolved)];
                resolve.dispatch(gpu, &mut enc, &r, groups, &mut timer, "resolve");
            }
            Ok(())
        })??;
        let pass_ms = timer.submit(gpu, enc)?;
        let image = read_image(gpu, &resolved, pixels, mode.resolve)?;
        let words = |b: &wgpu::Buffer, count: u64| -> Result<Vec<u32>, PipelineError> {
            Ok(bytemuck::pod_collect_to_vec(&read_buffer(&gpu.device, &gpu.queue, b, count.max(1) * 4)?))
        };
        let meta_words = if agaa { words(&meta, meta_words(w, h, n))? } else { Vec::new() };
        let (points_lit, pixels_lit_once) = match mode.method {
            Method::Ssaa => (pixels * n as u64, if n == 1 { pixels } else { 0 }),
            Method::Agaa { split: Split::Always, .. } => (pixels * 2, 0),
            Method::Agaa { .. } => {
                let all = (1u32 << n) - 1;
                let mut once = 0;
                for y in 0..h {
                    for x in 0..w {
                        let (word, shift) = meta_word(w, n, x, y);
                        let m = if n > 8 { meta_words[word] } else { (meta_words[word] >> shift) & 0xffff };
                        let mask = m & all & if n > 8 { 0xffff } else { 0xff };
                        once += (mask == 0 || mask == all) as u64;
                    }
                }
                (pixels * 2 - once, once)
            }
        };
        let frame = Frame { width: w, height: h, image, pass_ms, points_lit, pixels_lit_once };
        if !keep {
            return Ok((frame, None));
        }
        let buffers = FrameBuffers {
            gbuffer: gb.read_back(gpu)?,
            offsets: offsets.to_vec(),
            meta: meta_words,
            aggregates: if aggregates { words(&lit, pixels * 2)? } else { Vec::new() },
            samples: if mode.output == Output::Resolved { Vec::new() } else { words(&samples, pixels * n as u64)? },
        };
        Ok((frame, Some(buffers)))
    }
}

pub(crate) fn res(b: &wgpu::Buffer) -> wgpu::BindingResource<'_> {
    b.as_entire_binding()
}

pub(crate) fn tex(v: &wgpu::TextureView) -> wgpu::BindingResource<'_> {
    wgpu::BindingResource::TextureView(v)
}

/// The resolved image read back; a linear resolve's means tone-mapped here,
/// as [`agaa_math::stages::resolve_colors_linear`] does.
pub(crate) fn read_image(
    gpu: &Gpu,
    resolved: &wgpu::Buffer,
    pixels: u64,
    resolve: Resolve,
) -> Result<Vec<Vec3>, PipelineError> {
    let data = read_buffer(&gpu.device, &gpu.queue, resolved, pixels * 16)?;
    let v: &[[f32; 4]] = bytemuck::cast_slice(&data);
    let map = |c: Vec3| if resolve == Resolve::Linear { agaa_math::tonemap::tonemap_karis(c) } else { c };
    Ok(v.iter().map(|p| map(Vec3::new(p[0], p[1], p[2]))).collect())
}

/// Bytes of the G-buffer per pixel at `samples`.
pub fn gbuffer_bytes_per_pixel(samples: u32) -> u32 {
    samples * BYTES_PER_SAMPLE as u32
}
