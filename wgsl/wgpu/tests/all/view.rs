//! The per-view object (`agaa_wgpu::View`), as a renderer uses it: frames
//! into its own G-buffer and outputs whose resolved colors follow in closed
//! form from the samples, presented into a texture of every target format;
//! a hundred frames after the first create no object on the device
//! (counted by wgpu's own counters); every target or frame it cannot draw
//! an error that records nothing; a resize that draws at the new size, or
//! fails and leaves the view as it was.

use crate::support::{Gpu, gpus, read_buffer};
use agaa_wgpu::agaa_math::gbuffer::{GSample, gbuffer_encode};
use agaa_wgpu::wgpu;
use agaa_wgpu::{
    Agaa, Camera, Error, FrameParams, GBuffer, Mode, Output, TARGET_FORMATS, TARGETS_KEPT, View, srgb_encode,
    standard_pattern,
};
use glam::{Vec2, Vec3};

/// 64 pixels of 4 bytes: a row of the 8-bit target is one 256-byte copy row.
const W: u32 = 64;
const H: u32 = 8;
const N: u32 = 4;
/// The unlit shading model (`agaa_math::stages`).
const UNLIT: u32 = 2;

/// Pixel `(x, y)`'s emissive: multiples of 1/16 below 8, exact in the
/// G-buffer's f16.
fn emissive(x: u32, y: u32) -> Vec3 {
    Vec3::new(x as f32 / 16.0, y as f32 / 8.0, (x + y) as f32 / 32.0)
}

/// The resolved color of pixel `(x, y)`: every sample unlit with the same
/// emissive, so its mean tone-mapped color is Karis' `c / (1 + max(c))`.
fn want(x: u32, y: u32) -> Vec3 {
    let c = emissive(x, y);
    c / (1.0 + c.max_element())
}

/// Writes every sample of `gbuffer` as an unlit sample of [`emissive`].
fn fill(gpu: &Gpu, gbuffer: &GBuffer) {
    let (w, h) = (gbuffer.width(), gbuffer.height());
    let (mut s, mut m) = (Vec::new(), Vec::new());
    for _ in 0..gbuffer.surface().depth_or_array_layers() {
        for y in 0..h {
            for x in 0..w {
                let t = gbuffer_encode(GSample::new(Vec3::Z, 5.0, 0.25, UNLIT).with_emissive(emissive(x, y)), 1);
                s.push(t.surface.to_array());
                m.push(t.material.to_array());
            }
        }
    }
    for (t, data) in [(gbuffer.surface(), &s), (gbuffer.material(), &m)] {
        gpu.queue.write_texture(
            t.as_image_copy(),
            bytemuck::cast_slice(data),
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * 16), rows_per_image: Some(h) },
            t.size(),
        );
    }
}

fn target(gpu: &Gpu, format: wgpu::TextureFormat, (w, h): (u32, u32), usage: wgpu::TextureUsages) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("test target"),
        size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

const TARGET_USAGES: wgpu::TextureUsages = wgpu::TextureUsages::STORAGE_BINDING.union(wgpu::TextureUsages::COPY_SRC);

/// The texels of a `W`-wide texture, each `bytes` bytes, row-major.
fn read_texture(gpu: &Gpu, texture: &wgpu::Texture, bytes: u32) -> Vec<u8> {
    let (w, h) = (texture.width(), texture.height());
    assert_eq!((w * bytes) % wgpu::COPY_BYTES_PER_ROW_ALIGNMENT, 0, "rows must need no padding");
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("test copy"),
        size: (w * h * bytes) as u64,
        usage: wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * bytes), rows_per_image: Some(h) },
        },
        texture.size(),
    );
    gpu.queue.submit([encoder.finish()]);
    read_buffer(gpu, &buffer, (w * h * bytes) as u64)
}

fn resolved(gpu: &Gpu, view: &View) -> Vec<Vec3> {
    let (w, h) = view.size();
    let bytes = read_buffer(gpu, view.outputs().resolved(), w as u64 * h as u64 * 16);
    bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&bytes).iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect()
}

/// An f16 ULP relative to `v` (10 fraction bits): how far a normal value
/// may move into an `Rgba16Float` texel. Vulkan leaves the rounding of a
/// conversion to a 16-bit float to the implementation (to nearest or toward
/// zero); lavapipe truncates (0.54285717 is stored as 0.54248047).
fn f16_ulp(v: f32) -> f32 {
    v.abs() * 2f32.powi(-10)
}

/// A `W × H` view at `N` samples writing per-sample colors, its G-buffer filled.
fn filled_view(gpu: &Gpu) -> View {
    let agaa = Agaa::new(&gpu.device).unwrap();
    let view = View::new(&gpu.device, &agaa, (W, H), N, Output::Samples).unwrap();
    fill(gpu, view.gbuffer());
    view
}

#[test]
fn a_view_draws_the_closed_form_frame_and_presents_it_in_every_target_format() {
    let offsets = standard_pattern(N).unwrap();
    for gpu in &gpus() {
        let mut view = filled_view(gpu);
        for mode in [Mode::ssaa(N), Mode::default_agaa(N)] {
            // The fused resolve: the colors reach the image unrounded.
            let params = FrameParams::new(mode.with_output(Output::Resolved), Camera::perspective(1.0, W, H), &offsets);
            for (format, _, srgb) in TARGET_FORMATS {
                let texture = target(gpu, format, (W, H), TARGET_USAGES);
                let mut encoder = gpu.device.create_command_encoder(&Default::default());
                view.render(&gpu.device, &gpu.queue, &mut encoder, &params, &texture.create_view(&Default::default()))
                    .unwrap();
                gpu.queue.submit([encoder.finish()]);
                let image = resolved(gpu, &view);
                let what = format!("{} {} {format:?}", gpu.target, mode.name());
                for (k, (got, w)) in image.iter().zip((0..H).flat_map(|y| (0..W).map(move |x| want(x, y)))).enumerate()
                {
                    assert!((*got - w).abs().max_element() <= 1.0e-6, "{what}: pixel {k}: {got} against {w}");
                }
                let texels: Vec<[f32; 3]> = match format {
                    wgpu::TextureFormat::Rgba8Unorm => read_texture(gpu, &texture, 4)
                        .chunks(4)
                        .map(|t| [t[0], t[1], t[2]].map(|b| b as f32 / 255.0))
                        .collect(),
                    wgpu::TextureFormat::Rgba16Float => {
                        bytemuck::pod_collect_to_vec::<u8, [u16; 4]>(&read_texture(gpu, &texture, 8))
                            .iter()
                            .map(|t| [t[0], t[1], t[2]].map(|h| agaa_wgpu::agaa_math::packing::f16_value(h as u32)))
                            .collect()
                    }
                    _ => bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&read_texture(gpu, &texture, 16))
                        .iter()
                        .map(|t| [t[0], t[1], t[2]])
                        .collect(),
                };
                for (k, (t, v)) in texels.iter().zip(&image).enumerate() {
                    for (got, v) in t.iter().zip(v.to_array()) {
                        let ok = match format {
                            // One 8-bit step: the encoding's pow is lavapipe's
                            // polynomial, and a value near a half step may round
                            // to either side of it.
                            wgpu::TextureFormat::Rgba8Unorm => (got - srgb_encode(v)).abs() <= 1.0 / 255.0,
                            wgpu::TextureFormat::Rgba16Float => (got - v).abs() <= f16_ulp(v),
                            _ => got.to_bits() == v.to_bits(),
                        };
                        assert!(ok, "{what}: texel {k}: {got} for {v} (sRGB {srgb})");
                    }
                }
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

/// The device objects alive now that a frame could create.
fn objects(device: &wgpu::Device) -> [(&'static str, isize); 7] {
    let c = device.get_internal_counters().hal;
    [
        ("buffers", c.buffers.read()),
        ("textures", c.textures.read()),
        ("texture views", c.texture_views.read()),
        ("bind groups", c.bind_groups.read()),
        ("bind group layouts", c.bind_group_layouts.read()),
        ("compute pipelines", c.compute_pipelines.read()),
        ("shader modules", c.shader_modules.read()),
    ]
}

#[test]
fn a_hundred_frames_after_the_first_create_no_device_object() {
    const FRAMES: usize = 100;
    let offsets = standard_pattern(N).unwrap();
    for gpu in &gpus() {
        let device = &gpu.device;
        let agaa = Agaa::new(device).unwrap();
        // A view builds its bind groups once: the lighting pass's and the
        // resolve's, and for the seed's layout the lighting pass's into the
        // aggregates and the merge's.
        let bind_groups = || device.get_internal_counters().hal.bind_groups.read();
        for (output, groups) in [(Output::Samples, 2), (Output::Aggregates, 4)] {
            let start = bind_groups();
            let view = View::new(device, &agaa, (W, H), N, output).unwrap();
            assert_eq!(bind_groups() - start, groups, "{}: a {output:?} view", gpu.target);
            drop(view);
        }
        let mut view = View::new(device, &agaa, (W, H), N, Output::Samples).unwrap();
        fill(gpu, view.gbuffer());
        let texture = target(gpu, wgpu::TextureFormat::Rgba8Unorm, (W, H), TARGET_USAGES);
        let target = texture.create_view(&Default::default());
        let params = FrameParams::new(Mode::default_agaa(N), Camera::perspective(1.0, W, H), &offsets);
        let frame = |view: &mut View, encoder: &mut wgpu::CommandEncoder| {
            view.render(device, &gpu.queue, encoder, &params, &target).unwrap();
        };
        // The first frame builds the mode's pipelines and the target's bind group.
        let mut encoder = device.create_command_encoder(&Default::default());
        frame(&mut view, &mut encoder);
        gpu.queue.submit([encoder.finish()]);
        device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        let before = objects(device);
        // A hundred frames into one encoder: nothing they create can be freed
        // before it is counted. Each writes the frame's uniform, which wgpu
        // stages in a buffer of its own until the submission; the same
        // hundred writes alone, counted the same way, are what that costs.
        let mut encoder = device.create_command_encoder(&Default::default());
        for _ in 0..FRAMES {
            frame(&mut view, &mut encoder);
        }
        let during = objects(device);
        gpu.queue.submit([encoder.finish()]);
        device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        let scratch = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("test uniform"),
            size: 256,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let writes_before = objects(device)[0].1;
        for _ in 0..FRAMES {
            gpu.queue.write_buffer(&scratch, 0, &[0u8; 256]);
        }
        let staged = objects(device)[0].1 - writes_before;
        gpu.queue.submit([]);
        device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        drop(scratch);
        device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
        let after = objects(device);
        for ((name, b), ((_, d), (_, a))) in before.iter().zip(during.iter().zip(&after)) {
            let expected = if *name == "buffers" { b + staged } else { *b };
            assert_eq!(*d, expected, "{}: {name} while {FRAMES} frames are recorded (before: {b})", gpu.target);
            assert_eq!(a, b, "{}: {name} once the frames are done", gpu.target);
        }
        // A bind group per target presented into, TARGETS_KEPT at most: the
        // first of TARGETS_KEPT new targets evicts none (the view holds one),
        // the last evicts the least recently used.
        let more: Vec<wgpu::Texture> = (0..TARGETS_KEPT)
            .map(|_| self::target(gpu, wgpu::TextureFormat::Rgba8Unorm, (W, H), TARGET_USAGES))
            .collect();
        let more: Vec<wgpu::TextureView> = more.iter().map(|t| t.create_view(&Default::default())).collect();
        let groups = || {
            device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
            device.get_internal_counters().hal.bind_groups.read()
        };
        let start = groups();
        let present = |view: &mut View, t: &wgpu::TextureView| {
            let mut encoder = device.create_command_encoder(&Default::default());
            view.present(device, &mut encoder, t).unwrap();
            gpu.queue.submit([encoder.finish()]);
        };
        for (k, t) in more.iter().enumerate() {
            present(&mut view, t);
            let kept = (k + 2).min(TARGETS_KEPT) as isize;
            assert_eq!(groups(), start + kept - 1, "{}: {} targets presented into", gpu.target, k + 2);
        }
        // A kept target builds nothing.
        present(&mut view, &more[TARGETS_KEPT - 1]);
        assert_eq!(groups(), start + TARGETS_KEPT as isize - 1, "{}: a kept target", gpu.target);
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_target_or_frame_the_view_cannot_draw_is_an_error_that_records_nothing() {
    let offsets = standard_pattern(N).unwrap();
    for gpu in &gpus() {
        let mut view = filled_view(gpu);
        let camera = Camera::perspective(1.0, W, H);
        let params = FrameParams::new(Mode::default_agaa(N), camera, &offsets);
        let good = target(gpu, wgpu::TextureFormat::Rgba8Unorm, (W, H), TARGET_USAGES);
        let targets = [
            ("another size", target(gpu, wgpu::TextureFormat::Rgba8Unorm, (W / 2, H), TARGET_USAGES)),
            ("no storage binding", target(gpu, wgpu::TextureFormat::Rgba8Unorm, (W, H), wgpu::TextureUsages::COPY_SRC)),
            ("another format", target(gpu, wgpu::TextureFormat::Rgba8Sint, (W, H), TARGET_USAGES)),
        ];
        let three = [Vec2::ZERO; 3];
        let nan = [Vec2::new(f32::NAN, 0.0); 4];
        let frames = [
            ("three offsets", FrameParams::new(Mode::default_agaa(N), camera, &three)),
            ("a NaN offset", FrameParams::new(Mode::default_agaa(N), camera, &nan)),
            ("another sample count", FrameParams::new(Mode::default_agaa(8), camera, &offsets)),
            ("a spread scale of infinity", FrameParams { spread_scale: f32::INFINITY, ..params }),
            (
                "aggregates the view has no buffer for",
                FrameParams::new(params.mode.with_output(Output::Aggregates), camera, &offsets),
            ),
        ];
        let mut bad: Vec<(String, Error)> = Vec::new();
        for (what, t) in &targets {
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            let e = view.render(&gpu.device, &gpu.queue, &mut encoder, &params, &t.create_view(&Default::default()));
            bad.push((what.to_string(), e.expect_err(what)));
            gpu.queue.submit([encoder.finish()]);
        }
        for (what, p) in &frames {
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            let e = view.render(&gpu.device, &gpu.queue, &mut encoder, p, &good.create_view(&Default::default()));
            bad.push((what.to_string(), e.expect_err(what)));
            gpu.queue.submit([encoder.finish()]);
        }
        for (what, e) in bad {
            assert!(matches!(e, Error::BadInput(_)), "{}: {what}: {e:?}", gpu.target);
        }
        // A frame drawn from the filled G-buffer would have written its emissive.
        let image = resolved(gpu, &view);
        assert!(image.iter().all(|c| *c == Vec3::ZERO), "{}: a refused frame wrote the image", gpu.target);
        assert!(
            read_texture(gpu, &good, 4).iter().all(|&b| b == 0),
            "{}: a refused frame wrote the target",
            gpu.target
        );
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_resized_view_draws_at_its_new_size_and_a_failed_resize_changes_nothing() {
    let (w2, h2, n2) = (W, 2 * H, 8);
    for gpu in &gpus() {
        let agaa = Agaa::new(&gpu.device).unwrap();
        let mut view = View::new(&gpu.device, &agaa, (W / 2, H), N, Output::Samples).unwrap();
        view.resize(&gpu.device, (w2, h2), n2).unwrap();
        assert_eq!((view.size(), view.samples(), view.gbuffer().layers()), ((w2, h2), n2, n2), "{}", gpu.target);
        let too_wide = gpu.device.limits().max_texture_dimension_2d + 1;
        let e = view.resize(&gpu.device, (too_wide, 1), N).expect_err("wider than the device");
        assert!(e.is_limit() && !e.is_bad_input(), "{}: {e:?}", gpu.target);
        assert!(view.resize(&gpu.device, (W, H), 3).is_err(), "{}: 3 samples", gpu.target);
        assert_eq!((view.size(), view.samples()), ((w2, h2), n2), "{}: a failed resize changed the view", gpu.target);
        fill(gpu, view.gbuffer());
        let offsets = standard_pattern(n2).unwrap();
        let params = FrameParams::new(
            Mode::default_agaa(n2).with_output(Output::Resolved),
            Camera::perspective(1.0, w2, h2),
            &offsets,
        );
        let texture = target(gpu, wgpu::TextureFormat::Rgba32Float, (w2, h2), TARGET_USAGES);
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        view.render(&gpu.device, &gpu.queue, &mut encoder, &params, &texture.create_view(&Default::default())).unwrap();
        gpu.queue.submit([encoder.finish()]);
        let texels = bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&read_texture(gpu, &texture, 16));
        for y in 0..h2 {
            for x in 0..w2 {
                let (got, w) = (Vec3::from_slice(&texels[(y * w2 + x) as usize][..3]), want(x, y));
                assert!((got - w).abs().max_element() <= 1.0e-6, "{}: pixel ({x}, {y}): {got} against {w}", gpu.target);
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}
