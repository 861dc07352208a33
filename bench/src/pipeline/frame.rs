//! The AGAA pipeline a renderer calls: built once for a device, a scene and
//! a size, then `render(mode)` → a resolved [`Frame`] with GPU timestamps per
//! pass.
//!
//! Passes, in order (the seed's, `wgsl/passes/`): G-buffer fill (N jittered
//! layers) → clustering (AGAA) → tiled aggregation + lighting (AGAA: at
//! most two aggregates per pixel; SSAA: every sample) → merge (each
//! sample's color plus its own emissive, R11G11B10F per sample) → resolve
//! (the mean of tone-mapped samples), or merge and resolve fused.
//! The reference is SSAA over a stratified 8×8 pattern, 8 layers at a time.

use super::gbuffer::{BYTES_PER_SAMPLE, GBuffer, GBufferData, GBufferFill};
use super::timer::Timer;
use super::{PipelineError, checked, read_buffer, shader};
use crate::gpu::Gpu;
use crate::scene::Scene;
use crate::scene::camera::{standard_pattern, stratified_pattern};
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_wgsl::passes::Pass;
use bytemuck::{Pod, Zeroable};
use glam::{Vec2, Vec3};
use std::collections::BTreeMap;
use wgpu::util::DeviceExt;

/// Point lights the light uniform holds (`FRAME_MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 256;
/// Layers per batch of the reference (and the most a G-buffer binding needs
/// at 640×360: 8 layers are 59 MB, under the 128 MiB storage-binding limit).
pub const REFERENCE_BATCH: u32 = 8;
/// Side of the reference's stratified pattern: 8² = 64 samples per pixel.
pub const REFERENCE_SIDE: u32 = 8;
/// Tile side of the lighting pass (its workgroup is one tile).
pub const TILE: u32 = 8;

/// The adaptive mode's split threshold: pixels whose samples are all
/// within [`cluster_distance`](agaa_math::cluster::cluster_distance) 1 of
/// each other ("one surface": relative depths within
/// `CLUSTER_DEPTH_TOL`, normals within 25.8°) are lit once.
///
/// Not the library's default ([`ClusterParams::default`](agaa_math::cluster::ClusterParams::default), 0: split whenever
/// the samples differ): that one is chosen on shading error alone, where
/// `math/tests/all/cluster_study.rs` measures a threshold of 1 costing up to
/// 10× the error on creases under 25.8°. This one buys speed with it, and
/// `agaa-bench report` measures both sides of the trade, fixed and adaptive,
/// in the same run.
pub const ADAPTIVE_SPLIT_THRESHOLD: f32 = 1.0;

/// How a frame is anti-aliased.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Every sample lit on its own.
    Ssaa,
    /// At most two aggregates per pixel, each lit once.
    Agaa {
        /// How each aggregate's NDF is built.
        ndf: NdfMode,
        /// Always two aggregates (the I3D paper's), or one where every
        /// pair of samples is within [`ADAPTIVE_SPLIT_THRESHOLD`] (adaptive).
        fixed: bool,
    },
}

/// An anti-aliasing mode: a sample count and a method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Mode {
    /// Samples per pixel (1, 2, 4, 8, 16).
    pub samples: u32,
    /// SSAA or AGAA.
    pub method: Method,
    /// Merge and resolve in one pass, without the per-sample color buffer
    /// (for pipelines with no sample-rate post-processing).
    pub fused: bool,
}

impl Mode {
    /// SSAA at `samples`.
    pub const fn ssaa(samples: u32) -> Mode {
        Mode { samples, method: Method::Ssaa, fused: false }
    }

    /// AGAA at `samples`.
    pub const fn agaa(samples: u32, ndf: NdfMode, fixed: bool) -> Mode {
        Mode { samples, method: Method::Agaa { ndf, fixed }, fused: false }
    }

    /// A short name: `ssaa4`, `agaa4-sggx`, `agaa8-toksvig-fixed`, with `-fused`.
    pub fn name(&self) -> String {
        let base = match self.method {
            Method::Ssaa => format!("ssaa{}", self.samples),
            Method::Agaa { ndf, fixed } => {
                let ndf = match ndf {
                    NdfMode::None => "none",
                    NdfMode::Toksvig => "toksvig",
                    NdfMode::Sggx => "sggx",
                };
                format!("agaa{}-{ndf}{}", self.samples, if fixed { "-fixed" } else { "" })
            }
        };
        if self.fused { format!("{base}-fused") } else { base }
    }

    /// Extra memory per pixel of the buffers after the G-buffer, by buffer:
    /// metadata (2 B for N ≤ 8, 4 B for 16), per-aggregate lit colors
    /// (2 × R11G11B10F), per-sample merged colors (N × R11G11B10F, not when
    /// fused); SSAA's per-sample lit colors instead of the first two.
    pub fn bytes_per_pixel(&self) -> Vec<(&'static str, u32)> {
        let n = self.samples;
        let mut out = match self.method {
            Method::Agaa { .. } => vec![("metadata", if n > 8 { 4 } else { 2 }), ("aggregate colors", 8)],
            Method::Ssaa => vec![("sample colors", 4 * n)],
        };
        if !self.fused {
            out.push(("merged colors", 4 * n));
        }
        out
    }
}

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
    /// GPU milliseconds per pass (`fill`, `cluster`, `light`, `merge`,
    /// `resolve`, `merge+resolve`); empty without timestamps.
    pub pass_ms: BTreeMap<&'static str, f64>,
    /// Lighting evaluations (aggregates or samples lit) in the frame.
    pub points_lit: u64,
    /// Pixels lit exactly once (AGAA adaptive with one aggregate).
    pub pixels_lit_once: u64,
}

impl Frame {
    /// Milliseconds of one pass, 0 if untimed.
    pub fn ms(&self, pass: &str) -> f64 {
        self.pass_ms.get(pass).copied().unwrap_or(0.0)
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
    /// Packed metadata words (two pixels per word for N ≤ 8); empty for SSAA.
    pub meta: Vec<u32>,
    /// Lit colors, R11G11B10F: two per pixel (AGAA) or N per pixel (SSAA).
    pub lit: Vec<u32>,
    /// Merged per-sample colors, R11G11B10F; empty when fused.
    pub merged: Vec<u32>,
}

impl FrameBuffers {
    /// The metadata of pixel `p` (row-major index).
    pub fn meta_of(&self, p: usize) -> u32 {
        if self.gbuffer.layers > 8 { self.meta[p] } else { (self.meta[p >> 1] >> (16 * (p & 1))) & 0xffff }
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
    pad: [f32; 3],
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

struct Passes {
    cluster: (wgpu::ComputePipeline, wgpu::BindGroupLayout),
    light: (wgpu::ComputePipeline, wgpu::BindGroupLayout),
    merge: (wgpu::ComputePipeline, wgpu::BindGroupLayout),
    resolve: (wgpu::ComputePipeline, wgpu::BindGroupLayout),
    merge_resolve: (wgpu::ComputePipeline, wgpu::BindGroupLayout),
}

/// A binding of a pass, in binding order (explicit layouts: an entry point
/// may leave some of its pass's bindings unused).
#[derive(Debug, Clone, Copy)]
enum Slot {
    Uniform,
    Texels,
    Read,
    Write,
}

const CLUSTER_SLOTS: &[Slot] = &[Slot::Uniform, Slot::Texels, Slot::Texels, Slot::Write];
const LIGHT_SLOTS: &[Slot] = &[Slot::Uniform, Slot::Uniform, Slot::Texels, Slot::Texels, Slot::Read, Slot::Write];
const RESOLVE_SLOTS: &[Slot] = &[Slot::Uniform, Slot::Texels, Slot::Read, Slot::Read, Slot::Write, Slot::Write];

/// The pipeline for one scene and size on one device.
pub struct Pipeline {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    fill: GBufferFill,
    passes: Passes,
    lights: wgpu::Buffer,
    view_lights: ViewLights,
    tan_half_fov: Vec2,
    seed: u64,
    light_count: u32,
}

/// Where the lighting pass reads the point lights from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightBinding {
    /// A uniform buffer (the default: ~20% faster on lavapipe).
    Uniform,
    /// A read-only storage buffer.
    Storage,
}

fn compute(
    gpu: &Gpu,
    pass: Pass,
    entry: &str,
    slots: &[Slot],
) -> Result<(wgpu::ComputePipeline, wgpu::BindGroupLayout), PipelineError> {
    compute_source(gpu, &pass.composed(), entry, slots)
}

fn compute_source(
    gpu: &Gpu,
    source: &agaa_wgsl::Composed,
    entry: &str,
    slots: &[Slot],
) -> Result<(wgpu::ComputePipeline, wgpu::BindGroupLayout), PipelineError> {
    let device = &gpu.device;
    let module = shader(device, entry, source)?;
    let entries: Vec<wgpu::BindGroupLayoutEntry> = slots
        .iter()
        .enumerate()
        .map(|(i, slot)| wgpu::BindGroupLayoutEntry {
            binding: i as u32,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: match slot {
                Slot::Uniform => wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                Slot::Texels => wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Uint,
                    view_dimension: wgpu::TextureViewDimension::D2Array,
                    multisampled: false,
                },
                Slot::Read | Slot::Write => wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: matches!(slot, Slot::Read) },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            },
            count: None,
        })
        .collect();
    let layout =
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(entry), entries: &entries });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(entry),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = checked(device, entry, || {
        device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(entry),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        })
    })?;
    Ok((pipeline, layout))
}

fn storage(gpu: &Gpu, label: &str, words: u64) -> wgpu::Buffer {
    gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: words.max(1) * 4,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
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
        let passes = Passes {
            cluster: compute(gpu, Pass::Cluster, "cluster_main", CLUSTER_SLOTS)?,
            light: match binding {
                LightBinding::Uniform => compute(gpu, Pass::Light, "light_main", LIGHT_SLOTS)?,
                LightBinding::Storage => {
                    let uniform = "@group(0) @binding(1) var<uniform> lights: Lights;";
                    let storage = "@group(0) @binding(1) var<storage, read> lights: Lights;";
                    assert!(Pass::Light.source().contains(uniform), "the light pass declares its lights as expected");
                    let source = agaa_wgsl::compose(Pass::Light.modules())
                        .with(agaa_wgsl::passes::FRAME_PATH, agaa_wgsl::passes::FRAME_SOURCE)
                        .with(Pass::Light.path(), &Pass::Light.source().replace(uniform, storage));
                    let mut slots = LIGHT_SLOTS.to_vec();
                    slots[1] = Slot::Read;
                    compute_source(gpu, &source, "light_main", &slots)?
                }
            },
            merge: compute(gpu, Pass::Resolve, "merge_main", RESOLVE_SLOTS)?,
            resolve: compute(gpu, Pass::Resolve, "resolve_main", RESOLVE_SLOTS)?,
            merge_resolve: compute(gpu, Pass::Resolve, "merge_resolve_main", RESOLVE_SLOTS)?,
        };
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

    /// `(tan(fov_x/2), tan(fov_y/2))` of the camera at this size.
    pub fn tan_half_fov(&self) -> Vec2 {
        self.tan_half_fov
    }

    fn frame_uniform(
        &self,
        samples: u32,
        offsets: &[Vec2],
        flags: u32,
        split_threshold: f32,
        resolve_scale: f32,
    ) -> GpuFrame {
        let mut o = [[0.0f32; 4]; 16];
        for (k, v) in offsets.iter().enumerate().take(16) {
            o[k] = [v.x, v.y, 0.0, 0.0];
        }
        GpuFrame {
            size: [self.width, self.height],
            samples,
            light_count: self.light_count,
            ndc_scale: [2.0 / self.width as f32, 2.0 / self.height as f32],
            tan_half_fov: self.tan_half_fov.to_array(),
            sun_direction: self.view_lights.sun_direction.to_array(),
            split_threshold,
            sun_illuminance: self.view_lights.sun_illuminance.to_array(),
            flags,
            resolve_scale,
            pad: [0.0; 3],
            offsets: o,
        }
    }

    /// Renders `mode`, every sample shifted by `shift` pixels (a frame of the
    /// sub-pixel camera path; zero for a still frame).
    pub fn render(&self, gpu: &Gpu, mode: Mode, prefilter: Prefilter, shift: Vec2) -> Result<Frame, PipelineError> {
        let offsets = Self::pattern(mode, shift)?;
        self.run(gpu, mode, prefilter, &offsets, false).map(|(f, _)| f)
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
        self.run(gpu, mode, prefilter, &offsets, true).map(|(f, b)| (f, b.expect("requested")))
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
        self.run(gpu, mode, prefilter, offsets, false).map(|(f, _)| f)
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
        keep: bool,
    ) -> Result<(Frame, Option<FrameBuffers>), PipelineError> {
        let n = mode.samples;
        let offsets = offsets.to_vec();
        let (w, h) = (self.width, self.height);
        let pixels = w as u64 * h as u64;
        let gb = GBuffer::new(gpu, w, h, n)?;
        let (flags, split) = match mode.method {
            Method::Ssaa => (8, 0.0),
            Method::Agaa { ndf, fixed } => {
                let ndf = match ndf {
                    NdfMode::None => 0,
                    NdfMode::Toksvig => 1,
                    NdfMode::Sggx => 2,
                };
                (ndf | if fixed { 4 } else { 0 }, if fixed { -1.0 } else { ADAPTIVE_SPLIT_THRESHOLD })
            }
        };
        let agaa = matches!(mode.method, Method::Agaa { .. });
        let frame = self.frame_uniform(n, &offsets, flags, split, 1.0 / n as f32);
        let uniform = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("frame"),
            contents: bytemuck::bytes_of(&frame),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let meta = storage(gpu, "metadata", pixels);
        let lit = storage(gpu, "lit colors", pixels * if agaa { 2 } else { n as u64 });
        let merged = storage(gpu, "merged colors", if mode.fused { 1 } else { pixels * n as u64 });
        let resolved = storage(gpu, "resolved", pixels * 4);
        let (v0, v1) = (gb.array_view(0), gb.array_view(1));
        let mut timer = Timer::new(gpu, n + 4);
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        checked(&gpu.device, "frame", || -> Result<(), PipelineError> {
            self.fill.record(gpu, &mut enc, &gb, &offsets, prefilter.for_samples(n), &mut timer)?;
            let groups = (w.div_ceil(TILE), h.div_ceil(TILE));
            if agaa {
                enc.clear_buffer(&meta, 0, None);
                let bind = self.bind(gpu, &self.passes.cluster, &[res(&uniform), tex(&v0), tex(&v1), res(&meta)]);
                dispatch(&mut enc, &self.passes.cluster, &bind, groups, timer.compute("cluster"));
            }
            let bind = self.bind(
                gpu,
                &self.passes.light,
                &[res(&uniform), res(&self.lights), tex(&v0), tex(&v1), res(&meta), res(&lit)],
            );
            dispatch(&mut enc, &self.passes.light, &bind, groups, timer.compute("light"));
            if mode.fused {
                let p = &self.passes.merge_resolve;
                let bind =
                    self.bind(gpu, p, &[res(&uniform), tex(&v1), res(&meta), res(&lit), res(&merged), res(&resolved)]);
                dispatch(&mut enc, p, &bind, groups, timer.compute("merge+resolve"));
            } else {
                let p = &self.passes.merge;
                let bind =
                    self.bind(gpu, p, &[res(&uniform), tex(&v1), res(&meta), res(&lit), res(&merged), res(&resolved)]);
                dispatch(&mut enc, p, &bind, groups, timer.compute("merge"));
                let p = &self.passes.resolve;
                let bind =
                    self.bind(gpu, p, &[res(&uniform), tex(&v1), res(&meta), res(&lit), res(&merged), res(&resolved)]);
                dispatch(&mut enc, p, &bind, groups, timer.compute("resolve"));
            }
            Ok(())
        })??;
        let pass_ms = timer.submit(gpu, enc)?;
        let image = read_image(gpu, &resolved, pixels)?;
        let words = |b: &wgpu::Buffer, count: u64| -> Result<Vec<u32>, PipelineError> {
            Ok(bytemuck::pod_collect_to_vec(&read_buffer(&gpu.device, &gpu.queue, b, count.max(1) * 4)?))
        };
        let meta_words = if agaa { words(&meta, if n > 8 { pixels } else { pixels.div_ceil(2) })? } else { Vec::new() };
        let (points_lit, pixels_lit_once) = match mode.method {
            Method::Ssaa => (pixels * n as u64, if n == 1 { pixels } else { 0 }),
            Method::Agaa { fixed: true, .. } => (pixels * 2, 0),
            Method::Agaa { fixed: false, .. } => {
                let mut once = 0;
                for p in 0..pixels as usize {
                    let m = if n > 8 { meta_words[p] } else { (meta_words[p >> 1] >> (16 * (p & 1))) & 0xffff };
                    let mask = m & if n > 8 { 0xffff } else { 0xff } & ((1u32 << n) - 1);
                    if mask == 0 || mask == (1u32 << n) - 1 {
                        once += 1;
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
            offsets,
            meta: meta_words,
            lit: words(&lit, pixels * if agaa { 2 } else { n as u64 })?,
            merged: if mode.fused { Vec::new() } else { words(&merged, pixels * n as u64)? },
        };
        Ok((frame, Some(buffers)))
    }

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
        let meta = storage(gpu, "metadata", 1);
        let lit = storage(gpu, "lit colors", pixels * REFERENCE_BATCH as u64);
        let merged = storage(gpu, "merged colors", 1);
        let resolved = storage(gpu, "resolved", pixels * 4);
        let mut pass_ms = BTreeMap::new();
        for (b, batch) in pattern.chunks(REFERENCE_BATCH as usize).enumerate() {
            let flags = 8 | if b > 0 { 16 } else { 0 };
            let frame = self.frame_uniform(batch.len() as u32, batch, flags, 0.0, 1.0 / total as f32);
            let uniform = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("frame"),
                contents: bytemuck::bytes_of(&frame),
                usage: wgpu::BufferUsages::UNIFORM,
            });
            let mut timer = Timer::new(gpu, REFERENCE_BATCH + 2);
            let mut enc = gpu.device.create_command_encoder(&Default::default());
            checked(&gpu.device, "reference batch", || -> Result<(), PipelineError> {
                self.fill.record(gpu, &mut enc, &gb, batch, prefilter.for_samples(total), &mut timer)?;
                let groups = (w.div_ceil(TILE), h.div_ceil(TILE));
                let bind = self.bind(
                    gpu,
                    &self.passes.light,
                    &[res(&uniform), res(&self.lights), tex(&v0), tex(&v1), res(&meta), res(&lit)],
                );
                dispatch(&mut enc, &self.passes.light, &bind, groups, timer.compute("light"));
                let p = &self.passes.merge_resolve;
                let bind =
                    self.bind(gpu, p, &[res(&uniform), tex(&v1), res(&meta), res(&lit), res(&merged), res(&resolved)]);
                dispatch(&mut enc, p, &bind, groups, timer.compute("merge+resolve"));
                Ok(())
            })??;
            for (k, v) in timer.submit(gpu, enc)? {
                *pass_ms.entry(k).or_insert(0.0) += v;
            }
        }
        let image = read_image(gpu, &resolved, pixels)?;
        Ok(Frame { width: w, height: h, image, pass_ms, points_lit: pixels * total as u64, pixels_lit_once: 0 })
    }

    fn bind(
        &self,
        gpu: &Gpu,
        pass: &(wgpu::ComputePipeline, wgpu::BindGroupLayout),
        resources: &[wgpu::BindingResource<'_>],
    ) -> wgpu::BindGroup {
        let entries: Vec<wgpu::BindGroupEntry<'_>> = resources
            .iter()
            .enumerate()
            .map(|(i, r)| wgpu::BindGroupEntry { binding: i as u32, resource: r.clone() })
            .collect();
        gpu.device.create_bind_group(&wgpu::BindGroupDescriptor { label: None, layout: &pass.1, entries: &entries })
    }
}

fn res(b: &wgpu::Buffer) -> wgpu::BindingResource<'_> {
    b.as_entire_binding()
}

fn tex(v: &wgpu::TextureView) -> wgpu::BindingResource<'_> {
    wgpu::BindingResource::TextureView(v)
}

fn dispatch(
    enc: &mut wgpu::CommandEncoder,
    pass: &(wgpu::ComputePipeline, wgpu::BindGroupLayout),
    bind: &wgpu::BindGroup,
    groups: (u32, u32),
    timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
) {
    let mut c = enc.begin_compute_pass(&wgpu::ComputePassDescriptor { label: None, timestamp_writes: timestamps });
    c.set_pipeline(&pass.0);
    c.set_bind_group(0, bind, &[]);
    c.dispatch_workgroups(groups.0, groups.1, 1);
}

fn read_image(gpu: &Gpu, resolved: &wgpu::Buffer, pixels: u64) -> Result<Vec<Vec3>, PipelineError> {
    let data = read_buffer(&gpu.device, &gpu.queue, resolved, pixels * 16)?;
    let v: &[[f32; 4]] = bytemuck::cast_slice(&data);
    Ok(v.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect())
}

/// Bytes of the G-buffer per pixel at `samples`.
pub fn gbuffer_bytes_per_pixel(samples: u32) -> u32 {
    samples * BYTES_PER_SAMPLE as u32
}
