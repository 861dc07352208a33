//! [`View`]: what one view of a renderer draws AGAA with, built per size
//! and sample count, so that a frame allocates nothing.

use crate::agaa::FrameGroups;
use crate::mode::Output;
use crate::params::{FrameParams, GpuFrame, check, frame_uniform};
use crate::present::Present;
use crate::{Agaa, Error, GBuffer, Lights, Outputs, Timestamps};

/// How many presentation targets a [`View`] keeps a bind group for: a
/// swapchain's images (at most three, triple buffering) and one offscreen
/// texture. A fifth target evicts the least recently used.
pub const TARGETS_KEPT: usize = 4;

/// One view's G-buffer, outputs, lights, frame uniform and bind groups at
/// one size and sample count.
///
/// [`View::new`] and [`View::resize`] allocate; [`View::record`],
/// [`View::present`] and [`View::render`] write the frame's uniform with
/// `Queue::write_buffer` and create nothing (a target's bind group is
/// built the first time it is presented into and kept, [`TARGETS_KEPT`]).
///
/// The uniform is written with the queue, so the frames recorded before a
/// submission all read the values of the last: record one frame per
/// submission, or one `View` per view.
#[derive(Debug)]
pub struct View {
    agaa: Agaa,
    output: Output,
    gbuffer: GBuffer,
    outputs: Outputs,
    lights: Lights,
    uniform: wgpu::Buffer,
    groups: FrameGroups,
    targets: Vec<(wgpu::TextureView, Present, wgpu::BindGroup)>,
}

impl View {
    /// A view of `width × height` pixels at `samples` per pixel (1, 2, 4, 8
    /// or 16) whose frames write `output`'s buffers, drawn with `agaa`'s
    /// passes; no light until [`View::lights_mut`] sets them.
    pub fn new(
        device: &wgpu::Device,
        agaa: &Agaa,
        (width, height): (u32, u32),
        samples: u32,
        output: Output,
    ) -> Result<View, Error> {
        // The outputs first: each is checked against the device's limits,
        // so a view too large fails before its G-buffer is allocated.
        let outputs = Outputs::new(device, width, height, samples, output)?;
        let gbuffer = GBuffer::new(device, width, height, samples)?;
        let lights = Lights::new(device);
        let uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("agaa frame"),
            size: core::mem::size_of::<GpuFrame>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let groups = agaa.groups(device, &uniform, &lights, &gbuffer, &outputs);
        Ok(View {
            agaa: agaa.clone(),
            output,
            gbuffer,
            outputs,
            lights,
            uniform,
            groups,
            targets: Vec::with_capacity(TARGETS_KEPT),
        })
    }

    /// Rebuilds the view at `width × height` and `samples` per pixel,
    /// keeping its lights and output; unchanged if it fails.
    pub fn resize(&mut self, device: &wgpu::Device, size: (u32, u32), samples: u32) -> Result<(), Error> {
        let outputs = Outputs::new(device, size.0, size.1, samples, self.output)?;
        let gbuffer = GBuffer::new(device, size.0, size.1, samples)?;
        self.groups = self.agaa.groups(device, &self.uniform, &self.lights, &gbuffer, &outputs);
        self.outputs = outputs;
        self.gbuffer = gbuffer;
        self.targets.clear();
        Ok(())
    }

    /// `(width, height)` in pixels.
    pub fn size(&self) -> (u32, u32) {
        self.outputs.size()
    }

    /// Samples per pixel.
    pub fn samples(&self) -> u32 {
        self.outputs.samples()
    }

    /// The G-buffer the renderer fills before each frame: layer `i` at
    /// [`FrameParams::offsets`]`[i]`.
    pub fn gbuffer(&self) -> &GBuffer {
        &self.gbuffer
    }

    /// The buffers a frame writes: the per-sample colors for sample-rate
    /// post-processing, the resolved image, AGAA's metadata.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The sun and point lights, view space, written in place ([`Lights::set`]).
    pub fn lights_mut(&mut self) -> &mut Lights {
        &mut self.lights
    }

    /// The lights.
    pub fn lights(&self) -> &Lights {
        &self.lights
    }

    /// Writes the frame's uniform and records the frame of `params` into
    /// `encoder` from the filled G-buffer into [`View::outputs`] (the
    /// lighting pass, then the merge and the resolve as the mode's output
    /// needs them, timed by `timestamps` if given).
    /// Checks the parameters first; records nothing when they do not fit.
    pub fn record(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        params: &FrameParams<'_>,
        timestamps: Option<&mut Timestamps>,
    ) -> Result<(), Error> {
        check(params, &self.outputs, &self.gbuffer)?;
        let size = self.outputs.size();
        let frame = frame_uniform(params, &self.lights, size, None, false);
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&frame));
        self.agaa.encode(device, encoder, params, &self.groups, size, timestamps)
    }

    /// Records the present pass: the resolved image of the frame recorded
    /// last into `target`, a 2D view of a texture of the view's size, one
    /// of [`crate::TARGET_FORMATS`], with `STORAGE_BINDING` usage (its
    /// first mip, its first layer).
    pub fn present(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
    ) -> Result<(), Error> {
        self.bind_target(device, target)?;
        self.dispatch_present(encoder);
        Ok(())
    }

    /// Checks `target` and makes its bind group the last of the kept ones.
    fn bind_target(&mut self, device: &wgpu::Device, target: &wgpu::TextureView) -> Result<(), Error> {
        if let Some(at) = self.targets.iter().position(|(t, _, _)| t == target) {
            let kept = self.targets.remove(at);
            self.targets.push(kept);
            return Ok(());
        }
        let texture = target.texture();
        let (w, h) = self.outputs.size();
        if (texture.width(), texture.height()) != (w, h)
            || !texture.usage().contains(wgpu::TextureUsages::STORAGE_BINDING)
            || texture.dimension() != wgpu::TextureDimension::D2
        {
            return Err(Error::BadInput(format!(
                "a {:?} {}×{} target with {:?}: a {w}×{h} view presents into a D2 texture of its size \
                 with STORAGE_BINDING",
                texture.dimension(),
                texture.width(),
                texture.height(),
                texture.usage()
            )));
        }
        let present = self.agaa.present(device, texture.format())?;
        let bind = present.bind_group(device, self.outputs.resolved(), target)?;
        if self.targets.len() == TARGETS_KEPT {
            self.targets.remove(0);
        }
        self.targets.push((target.clone(), present, bind));
        Ok(())
    }

    fn dispatch_present(&self, encoder: &mut wgpu::CommandEncoder) {
        if let Some((_, present, bind)) = self.targets.last() {
            present.dispatch(encoder, bind, self.outputs.size());
        }
    }

    /// [`View::record`] then [`View::present`]: the frame of `params`
    /// resolved into the renderer's `target`.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        params: &FrameParams<'_>,
        target: &wgpu::TextureView,
    ) -> Result<(), Error> {
        self.bind_target(device, target)?;
        self.record(device, queue, encoder, params, None)?;
        self.dispatch_present(encoder);
        Ok(())
    }
}
