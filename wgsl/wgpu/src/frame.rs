//! [`Agaa`]: the passes built once per device, and the frame they record
//! into a renderer's command encoder.

use crate::mode::{AGGREGATE_SPREAD_SCALE, Method, Mode, Output};
use crate::passes::{Entry, LightBinding, PassPipeline, Passes, Variant};
use crate::present::{Present, Presents};
use crate::{Error, GBuffer, Lights, Outputs, Timestamps};
use bytemuck::{Pod, Zeroable};
use glam::Vec2;
use std::sync::Arc;
use wgpu::util::DeviceExt;

/// Tile side of the lighting pass (its workgroup is one tile).
pub const TILE: u32 = 8;
/// Bit of [`GpuFrame`]'s flags: the resolve adds to the resolved image
/// instead of replacing it (`FRAME_ACCUMULATE`).
const FLAG_ACCUMULATE: u32 = 16;

/// The camera the G-buffer was filled with: a symmetric perspective
/// projection, view space +X right, +Y up, looking down −Z. The passes
/// rebuild each sample's view-space position from its pixel, its layer's
/// offset and its view depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// `(tan(fov_x/2), tan(fov_y/2))`.
    pub tan_half_fov: Vec2,
}

impl Camera {
    /// A camera of vertical field of view `fov_y` (radians) for a
    /// `width × height` image (square pixels).
    pub fn perspective(fov_y: f32, width: u32, height: u32) -> Camera {
        let ty = (0.5 * fov_y).tan();
        Camera { tan_half_fov: Vec2::new(ty * width as f32 / height as f32, ty) }
    }
}

/// What one frame is drawn from, besides the mode.
#[derive(Debug, Clone, Copy)]
pub struct FrameInputs<'a> {
    /// The filled G-buffer: at least the mode's samples in layers.
    pub gbuffer: &'a GBuffer,
    /// The lights, view space.
    pub lights: &'a Lights,
    /// The camera the G-buffer was filled with.
    pub camera: Camera,
    /// Sub-pixel offset of each layer the G-buffer was filled at, in
    /// pixels from the pixel's centre, +Y down: one per sample (the bench
    /// uses the D3D standard patterns).
    pub offsets: &'a [Vec2],
    /// The share of an aggregate NDF filter's widening applied:
    /// `α² = ᾱ² + k (α²_filter − ᾱ²)`; default
    /// [`AGGREGATE_SPREAD_SCALE`].
    pub spread_scale: f32,
    /// Each sample's weight in the resolved image: `None` for `1/N`; for a
    /// frame accumulated over batches, `1/total`.
    pub weight: Option<f32>,
    /// Add the resolve into the resolved image instead of replacing it (a
    /// frame accumulated over batches, after the first).
    pub accumulate: bool,
    /// What the lighting pass runs: [`Variant::FULL`]; the others are for
    /// measuring what each part of it costs.
    pub variant: Variant,
}

/// What one frame of a [`crate::View`] is drawn with, besides its lights.
#[derive(Debug, Clone, Copy)]
pub struct FrameParams<'a> {
    /// How the frame is anti-aliased and what it writes.
    pub mode: Mode,
    /// The camera the G-buffer was filled with.
    pub camera: Camera,
    /// Sub-pixel offset of each layer the G-buffer was filled at, in
    /// pixels from the pixel's centre, +Y down: one per sample
    /// ([`crate::standard_pattern`], shifted per frame for a temporal jitter).
    pub offsets: &'a [Vec2],
    /// The share of an aggregate NDF filter's widening applied:
    /// `α² = ᾱ² + k (α²_filter − ᾱ²)`; default [`AGGREGATE_SPREAD_SCALE`].
    pub spread_scale: f32,
    /// What the lighting pass runs: [`Variant::FULL`]; the others are for
    /// measuring what each part of it costs.
    pub variant: Variant,
}

impl<'a> FrameParams<'a> {
    /// A frame of `mode` filled with `camera` at `offsets`: the defaults for the rest.
    pub fn new(mode: Mode, camera: Camera, offsets: &'a [Vec2]) -> FrameParams<'a> {
        FrameParams { mode, camera, offsets, spread_scale: AGGREGATE_SPREAD_SCALE, variant: Variant::FULL }
    }
}

impl<'a> FrameInputs<'a> {
    fn params(&self, mode: Mode) -> FrameParams<'a> {
        FrameParams {
            spread_scale: self.spread_scale,
            variant: self.variant,
            ..FrameParams::new(mode, self.camera, self.offsets)
        }
    }

    /// The inputs of a plain frame: the defaults for the rest.
    pub fn new(gbuffer: &'a GBuffer, lights: &'a Lights, camera: Camera, offsets: &'a [Vec2]) -> FrameInputs<'a> {
        FrameInputs {
            gbuffer,
            lights,
            camera,
            offsets,
            spread_scale: AGGREGATE_SPREAD_SCALE,
            weight: None,
            accumulate: false,
            variant: Variant::FULL,
        }
    }
}

/// The uniforms every pass of a frame reads (`Frame` in `wgsl/passes/frame.wgsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct GpuFrame {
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

/// The AGAA passes on one device: shader modules and layouts built once,
/// and a pipeline per mode built on its first frame and kept. Holds no
/// size: one `Agaa` serves every size, sample count and mode, and its
/// clones share what it has built.
#[derive(Debug, Clone)]
pub struct Agaa {
    passes: Arc<Passes>,
    presents: Arc<Presents>,
}

/// The bind groups of a frame's passes over one set of buffers.
#[derive(Debug)]
pub(crate) struct FrameGroups {
    /// The lighting pass writing the per-sample colors.
    light: wgpu::BindGroup,
    /// The lighting pass writing the aggregates, and the merge pass
    /// ([`Output::Aggregates`] outputs only).
    aggregates: Option<(wgpu::BindGroup, wgpu::BindGroup)>,
    /// The resolve pass.
    resolve: wgpu::BindGroup,
}

impl Agaa {
    /// Validates and builds the passes, the point lights bound as a uniform.
    pub fn new(device: &wgpu::Device) -> Result<Agaa, Error> {
        Agaa::with_light_binding(device, LightBinding::Uniform)
    }

    /// [`Agaa::new`] with the point lights bound as `binding`.
    pub fn with_light_binding(device: &wgpu::Device, binding: LightBinding) -> Result<Agaa, Error> {
        Ok(Agaa { passes: Arc::new(Passes::new(device, binding)?), presents: Arc::default() })
    }

    /// Builds the pipelines of `mode` now rather than at its first frame
    /// (they compile for the mode's sample count and method).
    pub fn prepare(&self, device: &wgpu::Device, mode: Mode) -> Result<(), Error> {
        self.pipelines(device, mode, Variant::FULL).map(|_| ())
    }

    /// The present pass into a `format` target, built on its first use.
    pub(crate) fn present(&self, device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Present, Error> {
        self.presents.get(device, format)
    }

    fn pipelines(
        &self,
        device: &wgpu::Device,
        mode: Mode,
        variant: Variant,
    ) -> Result<(PassPipeline, Option<PassPipeline>, Option<PassPipeline>), Error> {
        let light = self.passes.pipeline(device, Entry::Light, mode, variant)?;
        let merge = match mode.output {
            Output::Aggregates => Some(self.passes.pipeline(device, Entry::Merge, mode, Variant::FULL)?),
            _ => None,
        };
        let resolve = match mode.output {
            Output::Resolved => None,
            _ => Some(self.passes.pipeline(device, Entry::Resolve, mode, Variant::FULL)?),
        };
        Ok((light, merge, resolve))
    }

    /// The bind groups of frames that read `uniform`, `lights` and
    /// `gbuffer` and write `outputs`.
    pub(crate) fn groups(
        &self,
        device: &wgpu::Device,
        uniform: &wgpu::Buffer,
        lights: &Lights,
        gbuffer: &GBuffer,
        outputs: &Outputs,
    ) -> FrameGroups {
        let [v0, v1] = gbuffer.array_views().map(wgpu::BindingResource::TextureView);
        fn res(b: &wgpu::Buffer) -> wgpu::BindingResource<'_> {
            b.as_entire_binding()
        }
        let light = |out: &wgpu::Buffer| {
            let l = [
                res(uniform),
                res(lights.buffer()),
                v0.clone(),
                v1.clone(),
                res(outputs.metadata()),
                res(out),
                res(outputs.resolved()),
            ];
            self.passes.bind_group(device, Entry::Light, &l)
        };
        let unused = outputs.unused();
        let aggregates = outputs.has_aggregates().then(|| {
            let m = [
                res(uniform),
                v1.clone(),
                res(outputs.metadata()),
                res(outputs.aggregates()),
                res(outputs.sample_colors()),
                res(unused),
            ];
            (light(outputs.aggregates()), self.passes.bind_group(device, Entry::Merge, &m))
        });
        let r =
            [res(uniform), v1.clone(), res(unused), res(unused), res(outputs.sample_colors()), res(outputs.resolved())];
        FrameGroups {
            light: light(outputs.sample_colors()),
            aggregates,
            resolve: self.passes.bind_group(device, Entry::Resolve, &r),
        }
    }

    /// Records the frame of `mode` from `inputs` into `encoder`, writing
    /// `outputs`: the lighting pass (AGAA: clustering, at most two
    /// aggregates per pixel each lit once, the merge; SSAA: every sample
    /// lit), then the merge pass ([`Output::Aggregates`]) and the resolve
    /// (unless [`Output::Resolved`]), timed under `light`, `merge` and
    /// `resolve` by `timestamps` if given. Checks that the inputs fit each
    /// other first; records nothing when they do not.
    ///
    /// Each call creates the frame's uniform buffer and bind groups: a
    /// renderer drawing every frame uses a [`crate::View`], which creates
    /// them once.
    pub fn record(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        inputs: &FrameInputs<'_>,
        outputs: &Outputs,
        mode: Mode,
        timestamps: Option<&mut Timestamps>,
    ) -> Result<(), Error> {
        let params = inputs.params(mode);
        check(&params, outputs, inputs.gbuffer)?;
        if !inputs.weight.is_none_or(f32::is_finite) {
            return Err(Error::Invalid(format!("the weight {:?} must be finite", inputs.weight)));
        }
        let (w, h) = outputs.size();
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("agaa frame"),
            contents: bytemuck::bytes_of(&frame_uniform(
                &params,
                inputs.lights,
                (w, h),
                inputs.weight,
                inputs.accumulate,
            )),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let groups = self.groups(device, &uniform, inputs.lights, inputs.gbuffer, outputs);
        self.encode(device, encoder, &params, &groups, (w, h), timestamps)
    }

    /// Records the passes of `params.mode` over `groups` for a `size`
    /// image (the inputs checked, the uniform written).
    pub(crate) fn encode(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        params: &FrameParams<'_>,
        groups: &FrameGroups,
        (w, h): (u32, u32),
        mut timestamps: Option<&mut Timestamps>,
    ) -> Result<(), Error> {
        let mode = params.mode;
        let (light, merge, resolve) = self.pipelines(device, mode, params.variant)?;
        let passes = 1 + merge.is_some() as u32 + resolve.is_some() as u32;
        if let Some(room) = timestamps.as_deref().map(Timestamps::room).filter(|&r| r < passes) {
            return Err(Error::Invalid(format!("{passes} passes; the timestamps have room for {room}")));
        }
        let tiles = (w.div_ceil(TILE), h.div_ceil(TILE));
        let aggregates = groups.aggregates.as_ref().filter(|_| mode.output == Output::Aggregates);
        let light_group = aggregates.map_or(&groups.light, |(l, _)| l);
        light.dispatch(encoder, light_group, tiles, timestamps.as_deref_mut(), "light")?;
        if let (Some(p), Some((_, m))) = (merge, aggregates) {
            p.dispatch(encoder, m, tiles, timestamps.as_deref_mut(), "merge")?;
        }
        if let Some(p) = resolve {
            p.dispatch(encoder, &groups.resolve, tiles, timestamps, "resolve")?;
        }
        Ok(())
    }
}

/// Whether a frame of `params` can read `gbuffer` and write `outputs`.
pub(crate) fn check(params: &FrameParams<'_>, outputs: &Outputs, g: &GBuffer) -> Result<(), Error> {
    let mode = params.mode;
    let n = mode.samples;
    let (w, h) = outputs.size();
    if !outputs.serves(mode) {
        return Err(Error::Invalid(format!(
            "{}: outputs for {} samples do not serve it",
            mode.name(),
            outputs.samples()
        )));
    }
    if (g.width(), g.height()) != (w, h) || g.layers() < n {
        return Err(Error::Invalid(format!(
            "a {}×{} G-buffer of {} layers for {w}×{h} outputs at {n} samples",
            g.width(),
            g.height(),
            g.layers()
        )));
    }
    if params.offsets.len() != n as usize {
        return Err(Error::Invalid(format!("{} offsets for {n} samples", params.offsets.len())));
    }
    let tan = params.camera.tan_half_fov;
    if !tan.is_finite()
        || tan.cmple(Vec2::ZERO).any()
        || !params.offsets.iter().all(|o| o.is_finite())
        || !params.spread_scale.is_finite()
    {
        return Err(Error::Invalid(format!(
            "the camera {:?}, offsets and spread scale {} must be finite, the field of view positive",
            params.camera, params.spread_scale
        )));
    }
    Ok(())
}

/// The frame's uniform for `params` over `lights` at `w × h`: each
/// sample weighted `weight` (default `1/N`), added to the resolved image
/// when `accumulate`.
pub(crate) fn frame_uniform(
    params: &FrameParams<'_>,
    lights: &Lights,
    (w, h): (u32, u32),
    weight: Option<f32>,
    accumulate: bool,
) -> GpuFrame {
    let mode = params.mode;
    let mut offsets = [[0.0f32; 4]; 16];
    for (k, v) in params.offsets.iter().enumerate().take(16) {
        offsets[k] = [v.x, v.y, 0.0, 0.0];
    }
    let split_threshold = match mode.method {
        Method::Agaa { split, .. } => split.params().split_threshold,
        Method::Ssaa => 0.0,
    };
    let sun = lights.sun();
    GpuFrame {
        size: [w, h],
        samples: params.offsets.len() as u32,
        light_count: lights.count(),
        ndc_scale: [2.0 / w as f32, 2.0 / h as f32],
        tan_half_fov: params.camera.tan_half_fov.to_array(),
        sun_direction: sun.direction.to_array(),
        split_threshold,
        sun_illuminance: sun.illuminance.to_array(),
        flags: if accumulate { FLAG_ACCUMULATE } else { 0 },
        resolve_scale: weight.unwrap_or(1.0 / mode.samples as f32),
        spread_scale: params.spread_scale,
        pad: [0.0; 2],
        offsets,
    }
}
