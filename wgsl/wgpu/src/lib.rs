//! # agaa-wgpu
//!
//! Aggregate G-buffer anti-aliasing (Crassin et al. 2015; the UE4 version
//! of Bavoil and Crassin, SIGGRAPH 2016) as passes a wgpu renderer records
//! into its own command encoder, from its own supersampled G-buffer.
//!
//! **What it takes over:** the deferred lighting of UE4's standard shading
//! model (Lambert + GGX, wrapped diffuse, unlit) from an N-sample G-buffer
//! to a resolved, tone-mapped image: each pixel's samples clustered into at
//! most two aggregates whose normal distributions are filtered, each
//! aggregate lit once by a sun and up to [`MAX_LIGHTS`] point lights (or
//! every sample lit: SSAA, the same passes), the samples' emissive merged,
//! the mean resolved into a texture of the renderer's.
//!
//! **What it leaves to the renderer:** the device, queue, encoder and
//! submission; the G-buffer fill (its geometry and materials, one jittered
//! pass per sample layer, written with `agaa_gbuffer_encode`); shadows;
//! post-processing and presentation of the texture it resolved into.
//!
//! A [`View`] is what one view draws with: built per size and sample
//! count, it owns the G-buffer, the outputs, the lights, the frame's
//! uniform and its bind groups, so that a frame allocates nothing. [`Agaa`]
//! holds the passes of one device, shared by every view.
//!
//! ```
//! use agaa_wgpu::glam::Vec3;
//! use agaa_wgpu::{Agaa, Camera, FrameParams, GpuLight, Mode, Output, Sun, View, standard_pattern, wgpu};
//!
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
//!     let adapter = pollster::block_on(instance.request_adapter(&Default::default()))?;
//!     let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))?;
//!     let (size, n) = ((320, 180), 8);
//!
//!     // Once per device, then once per view size and sample count.
//!     let agaa = Agaa::new(&device)?;
//!     let mut view = View::new(&device, &agaa, size, n, Output::Samples)?;
//!     let sun = Sun { direction: Vec3::new(0.3, 0.9, 0.3).normalize(), illuminance: Vec3::splat(2.0) };
//!     let lamp = GpuLight::new(Vec3::new(0.0, 1.0, -4.0), Vec3::splat(5.0), 3.0);
//!     view.lights_mut().set(&queue, sun, &[lamp])?;
//!     let target = device.create_texture(&wgpu::TextureDescriptor {
//!         label: Some("resolved"),
//!         size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
//!         mip_level_count: 1,
//!         sample_count: 1,
//!         dimension: wgpu::TextureDimension::D2,
//!         format: wgpu::TextureFormat::Rgba8Unorm, // one of agaa_wgpu::TARGET_FORMATS
//!         usage: wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::TEXTURE_BINDING,
//!         view_formats: &[],
//!     });
//!     let target = target.create_view(&Default::default());
//!     let offsets = standard_pattern(n).expect("8 is a standard count");
//!     let camera = Camera::perspective(60f32.to_radians(), size.0, size.1);
//!
//!     // Every frame.
//!     let mut encoder = device.create_command_encoder(&Default::default());
//!     // ... the renderer's fill: layer i of view.gbuffer(), jittered by offsets[i] ...
//!     view.render(&device, &queue, &mut encoder, &FrameParams::new(Mode::default_agaa(n), camera, &offsets), &target)?;
//!     queue.submit([encoder.finish()]);
//!     // ... the renderer's post-processing of `target`, its presentation ...
//!     Ok(())
//! }
//! ```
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
//!
//! Outputs::resolved ──► present (View::present) ──► the renderer's texture
//! ```
//!
//! 1. **G-buffer** ([`GBuffer`]): the renderer fills layer `i` of two
//!    `Rgba32Uint` arrays with its geometry jittered by `offsets[i]`
//!    pixels, writing each sample as `agaa_gbuffer_encode(sample, object)`
//!    (`gbuffer.wgsl` of [`agaa_wgsl`]). A sample
//!    ([`agaa_math::gbuffer::GSample`], `AgaaGSample`) holds: the unit
//!    shading normal in **view space** (the space of the lights), the
//!    positive view depth, the linear base color, metallic, UE4 specular,
//!    HDR emissive, GGX α², the shadow of the sun in `[0, 1]` and the
//!    shading model (0 standard, 1 wrapped diffuse, 2 unlit). [The
//!    fill](#the-fill) says what each takes and which helpers compute it.
//! 2. **Lights** ([`Lights`]): the sun and up to [`MAX_LIGHTS`] point lights
//!    ([`GpuLight`], a documented 32-byte Pod), view space.
//! 3. **Camera** ([`Camera`]): the fill's symmetric perspective, as
//!    `tan(fov/2)` per axis; with the offsets, the passes rebuild each
//!    sample's view-space position from its depth.
//! 4. **Outputs** ([`Outputs`], [`View::outputs`]): the per-sample colors
//!    (R11G11B10F, for post-processing at sample rate), the resolved image
//!    (`vec4<f32>` per pixel), AGAA's metadata and every frame's rate
//!    decision (which pixels were lit sample by sample: [`rate_of`], laid
//!    out by [`rate_bit`]); storage buffers the renderer may bind next.
//!    [`View::present`] writes the resolved image into the renderer's
//!    texture.
//!
//! ## The fill
//!
//! One render pass per layer `i < N` of [`View::gbuffer`], everything the
//! renderer draws with its projection jittered by `offsets[i]` (the same
//! offsets the frame's [`FrameParams`] gets):
//!
//! | step | host helper |
//! |---|---|
//! | layer `i`'s projection | [`Camera::projection`]`(near, far)` (the [`Camera`] the frame gets), then [`jittered_projection`]`(projection, width, height, offsets[i])` |
//! | the pipeline | [`fill_pipeline`]: the fragment's outputs 0 and 1 are the two texels, depth test [`FILL_DEPTH_FORMAT`] |
//! | the pass | [`GBuffer::begin_layer_pass`]`(encoder, i, backdrop_clear(sky, id), Some(&depth))`; [`GBuffer::layer_attachments`] for a pass of the renderer's own |
//! | where nothing is drawn | [`backdrop_clear`]: a sample to clear to, e.g. `GSample::new(Vec3::Z, far, 1.0, 2)` (unlit) with the sky's radiance as emissive |
//!
//! The shader composes [`agaa_wgsl::compose`]`(&[Module::Material])` (it
//! brings `gbuffer`, `toksvig`, `kaplanyan`, `guard`) before its own source,
//! and per fragment returns `agaa_gbuffer_encode(s, object)`'s `surface`
//! and `material` as outputs 0 and 1, `s` from
//!
//! ```text
//! fn agaa_material_sample(base_color: vec3<f32>, metallic: f32, roughness: f32, specular: f32,
//!     emissive: vec3<f32>, tangent_normal: vec3<f32>, normal: vec3<f32>, tangent: vec3<f32>,
//!     sign: f32, depth: f32, shadow: f32, shading_model: u32) -> AgaaGSample
//! fn agaa_gbuffer_encode(s: AgaaGSample, object: u32) -> AgaaGTexels  // .surface, .material
//! ```
//!
//! | argument | what, in what units | stored as |
//! |---|---|---|
//! | `base_color` | linear RGB in `[0, 1]`: an sRGB texture read through an `*Srgb` format, times its factor | unorm8 |
//! | `metallic` | `[0, 1]` | unorm8 |
//! | `roughness` | perceptual R in `[0, 1]` (glTF's, UE4's): α = R², α² = R⁴ | α² as f32 |
//! | `specular` | UE4's, `[0, 1]`: 0.5 gives a dielectric F0 of 0.04 (glTF's) | unorm16 |
//! | `emissive` | linear HDR radiance, ≤ 65504 | f16 |
//! | `tangent_normal` | the normal map's texel decoded to `2t − 1`, x and y times its scale, any length; `vec3(0, 0, 1)` without a map | the normal, octahedral in 2 × f32 |
//! | `normal`, `tangent`, `sign` | the interpolated geometric normal and tangent in **view space** (any length), and the bitangent's sign (glTF's `TANGENT.w`: `B = sign · N × T`); a tangent along the normal is replaced (`agaa_orthonormal_tangent`) | |
//! | `depth` | positive view depth, `−z` in view space | f32 |
//! | `shadow` | the sun's visibility, `[0, 1]` | unorm16 |
//! | `shading_model` | 0 standard (Lambert + GGX), 1 wrapped diffuse, 2 unlit | 8 bits |
//! | `object` | the renderer's id, `[0, 255]`; the passes do not read it | 8 bits |
//!
//! Sample every texture at its finest level (`textureSampleLevel(t, s, uv,
//! 0.0)`): the N samples are the filter. The Rust twins are
//! [`agaa_math::material`]'s (`material_sample` and the two it calls),
//! checked against the WGSL on every target.
//!
//! **No sample-level filter, by default.** Toksvig (α² widened by the
//! normal map's filtered length) and Kaplanyan (by the curvature over the
//! sample's footprint) make SSAA's own image worse against a converged
//! reference and do not lower its flicker at 4× and 8×: they widen lobes
//! for the spread of normals the N samples already resolve. On
//! DamagedHelmet at 640×360 each filter doubled SSAA 8×'s FLIP against
//! the 256-sample truth or more, and raised its flicker along the
//! sub-pixel camera path (`bench/docs/accuracy.md`, "The sample-level
//! filters on real content", has the command, the commit and the table).
//! A fill that filters anyway replaces `s.a2_widened` with
//! `agaa_material_a2(roughness, length(n̄), rect, AGAA_KAPLANYAN_BOOST)`:
//! `n̄` the normal map's unnormalized mean at the sample's footprint (the
//! mips of [`NormalMips`] in `Rgba32Float`, whose linear filtering needs
//! wgpu's `FLOAT32_FILTERABLE`: f16 rounds the length Toksvig reads),
//! sampled with LOD bias `log2(1/√N)`, and `rect` from the geometric
//! normal `n` (view space) and its fine derivatives, in uniform control
//! flow, the footprint `1/√N` a sample's share of the pixel:
//!
//! ```text
//! fn agaa_material_a2(roughness: f32, normal_length: f32, rect: vec2<f32>, boost: f32) -> f32
//! let n_x = agaa_quad_mean_step(n, dpdxFine(n), u32(clip.x));
//! let n_q = agaa_quad_mean_step(n_x, dpdyFine(n_x), u32(clip.y));  // the quad's mean normal
//! let hpp = agaa_kaplanyan_hpp(n, tangent, n_q);
//! let rect = agaa_kaplanyan_rect(dpdxFine(hpp) * footprint, dpdyFine(hpp) * footprint, AGAA_KAPLANYAN_MAX_FOOTPRINT);
//! ```
//!
//! A complete fill, validated as the doctest runs it:
//!
//! ```
//! use agaa_wgpu::agaa_wgsl::{Module, compose, validate};
//!
//! const FILL: &str = r#"
//! struct Fill { view: mat4x4<f32>, layer: mat4x4<f32> }
//! @group(0) @binding(0) var<uniform> fill: Fill;
//! @group(1) @binding(0) var base_map: texture_2d<f32>;
//! @group(1) @binding(1) var normal_map: texture_2d<f32>;
//! @group(1) @binding(2) var linear: sampler;
//! struct V { @builtin(position) clip: vec4<f32>, @location(0) at: vec3<f32>,
//!     @location(1) n: vec3<f32>, @location(2) t: vec4<f32>, @location(3) uv: vec2<f32> }
//! struct Texels { @location(0) surface: vec4<u32>, @location(1) material: vec4<u32> }
//! @vertex
//! fn vs(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>, @location(2) t: vec4<f32>,
//!       @location(3) uv: vec2<f32>) -> V {
//!     let to_view = fill.view * vec4<f32>(t.xyz, 0.0);
//!     return V(fill.layer * vec4<f32>(p, 1.0), (fill.view * vec4<f32>(p, 1.0)).xyz,
//!              (fill.view * vec4<f32>(n, 0.0)).xyz, vec4<f32>(to_view.xyz, t.w), uv);
//! }
//! @fragment
//! fn fs(in: V) -> Texels {
//!     let base = textureSampleLevel(base_map, linear, in.uv, 0.0).rgb;
//!     let nt = textureSampleLevel(normal_map, linear, in.uv, 0.0).xyz * 2.0 - 1.0;
//!     let s = agaa_material_sample(base, 0.0, 0.5, 0.5, vec3<f32>(0.0), nt, in.n, in.t.xyz, in.t.w,
//!                                  -in.at.z, 1.0, 0u);
//!     let t = agaa_gbuffer_encode(s, 0u);
//!     return Texels(t.surface, t.material);
//! }
//! "#;
//! let source = compose(&[Module::Material]).with("fill.wgsl", FILL);
//! validate(&source).expect("the fill validates");
//! ```
//!
//! ## Memory per pixel
//!
//! | buffer | bytes per pixel |
//! |---|---|
//! | G-buffer | 32 × N (at least 2 layers: [`MIN_LAYERS`]) |
//! | per-sample colors (unless [`Output::Resolved`]) | 4 × N |
//! | metadata | 2 (N ≤ 8), 4 (N = 16), and a rate bit ([`rate_words`]) |
//! | aggregate colors ([`Output::Aggregates`] only) | 8 |
//! | resolved image | 16 |
//!
//! [`frame_bytes`] is the whole: 36 N + 28 at most for N ≥ 2, the rate bits
//! (an eighth of a byte per pixel of whole [`TILE`]-sided tiles), and at most 36 B
//! a frame of rounding each buffer up to whole 16-byte `vec4<u32>`s (1280×720 at
//! 8× is 291 MB). Each buffer is checked against the device's storage-binding
//! limit before it is created ([`Error::BufferTooLarge`]).
//!
//! ## What is built when
//!
//! [`Agaa::new`] validates and loads the passes once per device; a mode's
//! pipelines compile at its first frame (or [`Agaa::prepare`]) and are
//! kept, as is the present pass of each target format. [`View::new`] and
//! [`View::resize`] allocate the G-buffer, the outputs and the bind
//! groups; changing the mode at the same sample count rebuilds nothing.
//! A frame ([`View::record`], [`View::present`], [`View::render`]) writes
//! its uniform with `Queue::write_buffer` and creates nothing; a target's
//! bind group is built the first time it is presented into and kept
//! ([`TARGETS_KEPT`]). [`Lights::set`] writes the lights in place.
//!
//! With the `diagnostics` feature (the bench's), `Agaa::record` draws a
//! frame from buffers the caller holds ([`GBuffer`], [`Outputs`],
//! [`Lights`]), creating its uniform and bind groups each call: for frames
//! that change their buffers every call (the bench's reference,
//! accumulated over batches, with the lighting pass's measuring variants).
//!
//! This crate's `examples/renderer.rs` is a complete renderer of a glTF
//! file on these helpers (`cargo run --release -p agaa-wgpu --example
//! renderer -- FILE.gltf`): its loading, the fill above, SSAA and AGAA at
//! 4× and 8×, PNGs and the rate map.
//!
//! ## Errors
//!
//! Every fallible call returns [`Error`]; nothing panics on a device's
//! limits. [`Error::is_limit`] tells a request that could fit smaller (a
//! buffer past the binding limit, a texture past the size limit, out of
//! memory) from a bad input ([`Error::is_bad_input`]: inputs that do not
//! fit each other or the library, whatever the device) and from a device
//! or shader failure.

mod agaa;
mod error;
mod fill;
mod gbuffer;
mod lights;
mod mode;
mod outputs;
mod params;
mod passes;
mod pattern;
mod present;
mod read;
mod shared;
mod timestamps;
mod variant;
mod view;

pub use agaa_math;
pub use agaa_wgsl;
pub use glam;
pub use wgpu;

pub use agaa::{Agaa, TILE};
pub use agaa_math::aggregate::NdfMode;
pub use agaa_math::toksvig::NormalMips;
#[cfg(feature = "diagnostics")]
pub use error::checked;
pub use error::{Error, shader_module};
pub use fill::{FILL_DEPTH_FORMAT, backdrop_clear, fill_pipeline, jittered_projection};
pub use gbuffer::{BYTES_PER_SAMPLE, GBUFFER_FORMAT, GBUFFER_USAGES, GBuffer, GBufferData, MIN_LAYERS};
pub use lights::{GpuLight, Lights, MAX_LIGHTS, Sun};
pub use mode::{
    ADAPTIVE_SPLIT_THRESHOLD, AGGREGATE_SPREAD_SCALE, DEFAULT_NDF, DEFAULT_RATE, DEFAULT_RATE_THRESHOLD, DEFAULT_SPLIT,
    LOBE_SPLIT_KAPPA, Method, Mode, Output, Rate, Resolve, Split, Threshold, metadata_bytes,
};
pub use outputs::{
    Outputs, RATE_WORDS_PER_TILE, frame_bytes, meta_of, meta_word, meta_words, rate_bit, rate_of, rate_words,
};
#[cfg(feature = "diagnostics")]
pub use params::FrameInputs;
pub use params::{Camera, FrameParams};
pub use pattern::{STANDARD_COUNTS, standard_pattern};
pub use present::{TARGET_FORMATS, srgb_encode};
pub use read::{map_read, read_buffer};
#[cfg(feature = "diagnostics")]
pub use shared::{composed_sources, constants as shared_constants, pass_sources};
pub use timestamps::Timestamps;
#[cfg(feature = "diagnostics")]
pub use variant::{LightBinding, Variant};
pub use view::{TARGETS_KEPT, View};
