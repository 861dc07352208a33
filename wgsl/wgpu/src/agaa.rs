//! [`Agaa`]: the passes built once per device, and the frame they record
//! into a renderer's command encoder.

#[cfg(feature = "diagnostics")]
use crate::FrameInputs;
use crate::mode::{Mode, Output};
use crate::params::FrameParams;
#[cfg(feature = "diagnostics")]
use crate::params::{check, frame_uniform};
use crate::passes::{Entry, PassPipeline, Passes};
use crate::present::{Present, Presents};
use crate::variant::{LightBinding, Variant};
use crate::{Error, GBuffer, Lights, Outputs, Timestamps};
use std::sync::Arc;

/// Tile side of the lighting pass (its workgroup is one tile).
pub const TILE: u32 = 8;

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
        Agaa::bound(device, LightBinding::Uniform)
    }

    /// [`Agaa::new`] with the point lights bound as `binding`.
    #[cfg(feature = "diagnostics")]
    pub fn with_light_binding(device: &wgpu::Device, binding: LightBinding) -> Result<Agaa, Error> {
        Agaa::bound(device, binding)
    }

    fn bound(device: &wgpu::Device, binding: LightBinding) -> Result<Agaa, Error> {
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
    #[cfg(feature = "diagnostics")]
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
            return Err(Error::BadInput(format!("the weight {:?} must be finite", inputs.weight)));
        }
        let (w, h) = outputs.size();
        use wgpu::util::DeviceExt;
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
        let (light, merge, resolve) = self.pipelines(device, mode, params.variant())?;
        let passes = 1 + merge.is_some() as u32 + resolve.is_some() as u32;
        if let Some(room) = timestamps.as_deref().map(Timestamps::room).filter(|&r| r < passes) {
            return Err(Error::BadInput(format!("{passes} passes; the timestamps have room for {room}")));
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
