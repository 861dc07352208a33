//! # agaa-wgpu
//!
//! Aggregate G-buffer anti-aliasing (Crassin et al. 2015; the UE4 version
//! of Bavoil and Crassin, SIGGRAPH 2016) as passes a wgpu renderer records
//! into its own command encoder, from its own supersampled G-buffer. It
//! owns no window, no surface and no queue submission: [`Agaa::record`]
//! records, the renderer submits.
//!
//! ## A frame's data flow
//!
//! ```text
//! renderer's fill ──► GBuffer (N layers) ──► light ──► [merge] ──► resolve ──► Outputs::resolved
//!   (its passes,        Rgba32Uint × 2        AGAA: cluster each pixel's       mean of the
//!    one per layer,                           samples into ≤ 2 aggregates,     tone-mapped
//!    agaa_gbuffer_encode)                     filter their NDFs, light each    samples
//!                                             once, merge: every sample its
//!                                             aggregate's color + its own
//!                                             emissive → Outputs::sample_colors
//!                                             SSAA: light every sample
//! ```
//!
//! 1. **G-buffer** ([`GBuffer`]): the renderer fills layer `i` of two
//!    `Rgba32Uint` arrays with its geometry jittered by `offsets[i]`
//!    pixels, writing each sample as `agaa_gbuffer_encode(sample, object)`
//!    (`gbuffer.wgsl` of [`agaa_wgsl`]). A sample
//!    ([`agaa_math::gbuffer::GSample`], `AgaaGSample`) holds: the unit
//!    shading normal in **view space** (the space of the lights), the
//!    positive view depth, the linear base color, metallic, UE4 specular,
//!    HDR emissive, GGX α² already widened at sample level, the shadow of
//!    the sun in `[0, 1]` and the shading model (0 standard, 1 wrapped
//!    diffuse, 2 unlit). The sample-level filters are library functions
//!    its fill shader calls: `agaa_toksvig_a2(a2, length(n̄))` from its
//!    normal map's filtered mips (`toksvig.wgsl`), and
//!    `agaa_quad_mean_step`, `agaa_kaplanyan_hpp`, `agaa_kaplanyan_rect`,
//!    `agaa_kaplanyan_a2` from its fine derivatives (`kaplanyan.wgsl`);
//!    compose them with [`agaa_wgsl::compose`]`(&[Module::Gbuffer,
//!    Module::Toksvig, Module::Kaplanyan])` before the fill's own source.
//! 2. **Lights** ([`Lights`]): the sun and up to [`MAX_LIGHTS`] point lights
//!    ([`GpuLight`], a documented 32-byte Pod), view space.
//! 3. **Camera** ([`Camera`]): the fill's symmetric perspective, as
//!    `tan(fov/2)` per axis; with the offsets, the passes rebuild each
//!    sample's view-space position from its depth.
//! 4. **Outputs** ([`Outputs`]): the per-sample colors (R11G11B10F, for
//!    post-processing at sample rate), the resolved image (`vec4<f32>` per
//!    pixel), AGAA's metadata; storage buffers the renderer binds next.
//!
//! ## Memory per pixel
//!
//! | buffer | bytes per pixel |
//! |---|---|
//! | G-buffer | 32 × N (at least 2 layers: [`MIN_LAYERS`]) |
//! | per-sample colors (unless [`Output::Resolved`]) | 4 × N |
//! | metadata | 2 (N ≤ 8), 4 (N = 16) |
//! | aggregate colors ([`Output::Aggregates`] only) | 8 |
//! | resolved image | 16 |
//!
//! [`frame_bytes`] is the whole: 36 N + 28 at most for N ≥ 2 (1280×720 at 8× is
//! 291 MB). Each buffer is checked against the device's storage-binding
//! limit before it is created ([`Error::BufferTooLarge`]).
//!
//! ## What is built when
//!
//! [`Agaa::new`] validates and loads the passes once per device; a mode's
//! pipelines compile at its first frame (or [`Agaa::prepare`]) and are
//! kept. [`GBuffer`] and [`Outputs`] are per size and sample count:
//! resizing or changing N rebuilds those two only; changing the mode at
//! the same N rebuilds nothing. [`Lights::set`] writes the lights in place.
//!
//! ## A frame
//!
//! ```no_run
//! use agaa_wgpu::glam::{Vec2, Vec3};
//! use agaa_wgpu::{Agaa, Camera, FrameInputs, GBuffer, GpuLight, Lights, Mode, Output, Outputs, Sun, Timestamps};
//!
//! fn frame(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<(), agaa_wgpu::Error> {
//!     let (w, h, n) = (1280, 720, 8);
//!     let agaa = Agaa::new(device)?;
//!     let gbuffer = GBuffer::new(device, w, h, n)?;
//!     let outputs = Outputs::new(device, w, h, n, Output::Samples)?;
//!     let mut lights = Lights::new(device);
//!     let sun = Sun { direction: Vec3::new(0.3, 0.9, 0.3).normalize(), illuminance: Vec3::splat(2.0) };
//!     lights.set(queue, sun, &[GpuLight::new(Vec3::new(0.0, 1.0, -4.0), Vec3::splat(5.0), 3.0)])?;
//!     let offsets: Vec<Vec2> = agaa_wgpu::standard_pattern(n).expect("8 is a standard count");
//!     let mut encoder = device.create_command_encoder(&Default::default());
//!     // ... the renderer's fill: layer i of gbuffer.layer_view(0 | 1, i), jittered by offsets[i] ...
//!     let camera = Camera::perspective(60f32.to_radians(), w, h);
//!     let inputs = FrameInputs::new(&gbuffer, &lights, camera, &offsets);
//!     let mut timestamps = Timestamps::new(device, 4, true);
//!     agaa.record(device, &mut encoder, &inputs, &outputs, Mode::default_agaa(n), Some(&mut timestamps))?;
//!     timestamps.resolve(&mut encoder);
//!     queue.submit([encoder.finish()]);
//!     // outputs.sample_colors(): post-process at sample rate; outputs.resolved(): the image.
//!     println!("{:?}", timestamps.read(device, queue)?);
//!     Ok(())
//! }
//! ```
//!
//! This crate's `examples/renderer.rs` is a complete one: its own
//! geometry, normal-mapped material and fill pass, a few hundred lights,
//! SSAA and AGAA at 4× and 8×, written as PNGs.
//!
//! ## Errors
//!
//! Every fallible call returns [`Error`]; nothing panics on a device's
//! limits. [`Error::is_limit`] tells a request that could fit smaller (a
//! buffer past the binding limit, out of memory, mismatched inputs) from a
//! device or shader failure.

pub mod error;
mod frame;
pub mod gbuffer;
mod lights;
pub mod mode;
mod outputs;
mod passes;
mod pattern;
mod read;
mod timestamps;

pub use agaa_math;
pub use agaa_wgsl;
pub use glam;
pub use wgpu;

pub use error::{Error, checked, shader_module};
pub use frame::{Agaa, Camera, FrameInputs, TILE};
pub use gbuffer::{BYTES_PER_SAMPLE, GBUFFER_FORMAT, GBUFFER_USAGES, GBuffer, GBufferData, MIN_LAYERS};
pub use lights::{GpuLight, Lights, MAX_LIGHTS, Sun};
pub use mode::{Method, Mode, Output, Resolve, Split};
pub use outputs::{Outputs, frame_bytes, meta_of, meta_word, meta_words};
pub use passes::{LightBinding, Variant};
pub use pattern::{STANDARD_COUNTS, standard_pattern};
pub use read::{map_read, read_buffer};
pub use timestamps::Timestamps;
