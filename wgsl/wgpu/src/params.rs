//! What a frame is drawn with besides its buffers: the camera, the
//! parameters, the uniform every pass reads, and the checks that they fit.

use crate::mode::{AGGREGATE_SPREAD_SCALE, Method, Mode};
use crate::shared::FLAG_ACCUMULATE;
use crate::variant::Variant;
use crate::{Error, GBuffer, Lights, Outputs};
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec2};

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

    /// The fill's projection for this camera: right-handed, looking down
    /// −Z, depth `near` → 0 and `far` → 1 (wgpu's clip space), view-space
    /// `(±tan_half_fov.x·z, ±tan_half_fov.y·z, −z)` at the image's edges.
    /// Jitter it per layer with [`crate::jittered_projection`].
    pub fn projection(&self, near: f32, far: f32) -> Mat4 {
        let (tx, ty) = (self.tan_half_fov.x, self.tan_half_fov.y);
        glam::camera::rh::proj::directx::perspective(2.0 * ty.atan(), tx / ty, near, far)
    }
}

/// What one frame is drawn from, besides the mode.
#[cfg(feature = "diagnostics")]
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
    /// The share of an aggregate NDF filter's widening applied, `k ≥ 0`:
    /// `α² = ᾱ² + k (α²_filter − ᾱ²)` (the anisotropic SGGX matrix:
    /// `agaa_math::stages::sggx_widened`); default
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
    /// The share of an aggregate NDF filter's widening applied, `k ≥ 0`:
    /// `α² = ᾱ² + k (α²_filter − ᾱ²)`; default [`AGGREGATE_SPREAD_SCALE`].
    pub spread_scale: f32,
    /// What the lighting pass runs: [`Variant::FULL`]; the others are for
    /// measuring what each part of it costs (`diagnostics` feature).
    #[cfg(feature = "diagnostics")]
    pub variant: Variant,
}

impl<'a> FrameParams<'a> {
    /// A frame of `mode` filled with `camera` at `offsets`: the defaults for the rest.
    pub fn new(mode: Mode, camera: Camera, offsets: &'a [Vec2]) -> FrameParams<'a> {
        FrameParams {
            mode,
            camera,
            offsets,
            spread_scale: AGGREGATE_SPREAD_SCALE,
            #[cfg(feature = "diagnostics")]
            variant: Variant::FULL,
        }
    }

    /// What the lighting pass runs.
    pub(crate) fn variant(&self) -> Variant {
        #[cfg(feature = "diagnostics")]
        return self.variant;
        #[cfg(not(feature = "diagnostics"))]
        Variant::FULL
    }
}

#[cfg(feature = "diagnostics")]
impl<'a> FrameInputs<'a> {
    pub(crate) fn params(&self, mode: Mode) -> FrameParams<'a> {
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

/// The uniforms every pass of a frame reads (`Frame` in `frame.wgsl`).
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

/// Whether a frame of `params` can read `gbuffer` and write `outputs`.
pub(crate) fn check(params: &FrameParams<'_>, outputs: &Outputs, g: &GBuffer) -> Result<(), Error> {
    let mode = params.mode;
    let n = mode.samples;
    let (w, h) = outputs.size();
    if !outputs.serves(mode) {
        return Err(Error::BadInput(format!(
            "{}: outputs for {} samples do not serve it",
            mode.name(),
            outputs.samples()
        )));
    }
    if (g.width(), g.height()) != (w, h) || g.layers() < n {
        return Err(Error::BadInput(format!(
            "a {}×{} G-buffer of {} layers for {w}×{h} outputs at {n} samples",
            g.width(),
            g.height(),
            g.layers()
        )));
    }
    if params.offsets.len() != n as usize {
        return Err(Error::BadInput(format!("{} offsets for {n} samples", params.offsets.len())));
    }
    let tan = params.camera.tan_half_fov;
    if !tan.is_finite()
        || tan.cmple(Vec2::ZERO).any()
        || !params.offsets.iter().all(|o| o.is_finite())
        || !params.spread_scale.is_finite()
        || params.spread_scale < 0.0
    {
        return Err(Error::BadInput(format!(
            "the camera {:?} and offsets must be finite, the field of view positive, the spread scale {} finite and ≥ 0",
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
