//! A small deferred renderer on agaa-wgpu, sharing nothing with the bench:
//! its own geometry (a normal-mapped floor, a row of boxes), its own fill
//! pass (Toksvig from its normal map's mips, Kaplanyan from its
//! derivatives, written with `agaa_gbuffer_encode`), 240 point lights and a
//! sun; SSAA and AGAA at 4× and 8× lit from the same G-buffer, written as
//! PNGs presented from the renderer's own texture, with their pass times
//! and their distance from SSAA.
//!
//! ```text
//! cargo run --release -p agaa-wgpu --example renderer -- [--size 640x360] [--out DIR]
//! ```
//!
//! Exit 0 when every frame rendered and AGAA stayed close to SSAA; 1
//! otherwise, saying why; 2 on bad arguments.

use agaa_wgpu::agaa_math::gbuffer::{GSample, gbuffer_encode};
use agaa_wgpu::agaa_wgsl::{Module, compose};
use agaa_wgpu::glam::{Mat4, Vec2, Vec3};
use agaa_wgpu::wgpu::{self, util::DeviceExt};
use agaa_wgpu::{
    Agaa, Camera, Error, FrameParams, GBUFFER_FORMAT, GBuffer, GpuLight, Mode, Output, Sun, Timestamps, View,
    standard_pattern,
};
use bytemuck::{Pod, Zeroable};
use std::path::{Path, PathBuf};

/// The fill pass: one jittered layer of the G-buffer, in view space.
const FILL: &str = include_str!("renderer_fill.wgsl");

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Vertex {
    position: [f32; 3],
    normal: [f32; 3],
    tangent: [f32; 3],
    uv: [f32; 2],
    material: u32,
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Material {
    base_color: [f32; 3],
    metallic: f32,
    emissive: [f32; 3],
    roughness: f32,
    specular: f32,
    model: u32,
    normal_mapped: u32,
    pad: u32,
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct FillUniforms {
    view_proj: [[f32; 4]; 4],
    view: [[f32; 4]; 4],
    footprint: f32,
    lod_bias: f32,
    pad: [f32; 2],
}

/// Uniform stride per layer (wgpu's minimum uniform offset alignment).
const STRIDE: usize = 256;
/// Side of the normal map; its mips go down to 1×1.
const NORMAL_MAP_SIZE: u32 = 128;
/// Largest mean |AGAA − SSAA| per channel (display values) the run accepts:
/// about eight times what AGAA's aggregation costs on this scene (measured
/// 0.0009 to 0.0013 at 160×90 and 640×360, lavapipe) and a twenty-sixth of
/// the image's mean (0.26), the distance of a black or unlit frame.
const MAX_MEAN_DIFFERENCE: f32 = 0.01;
/// Smallest mean display value of the SSAA image: a fifth of the measured 0.26.
const MIN_MEAN: f32 = 0.05;

fn main() {
    // Headless, Mesa's implicit Vulkan layer VK_LAYER_MESA_device_select
    // looks for a Wayland display and libwayland prints `error:
    // XDG_RUNTIME_DIR is invalid ...`, though nothing failed; with no
    // display there is no display GPU for it to prefer, so it is switched
    // off by its manifest's variable (as agaa-bench does, bench/src/main.rs).
    let display = ["WAYLAND_DISPLAY", "DISPLAY"].iter().any(|v| std::env::var_os(v).is_some());
    if !display && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: main's first statement: no other thread reads the environment yet.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
    match run() {
        Ok(()) => {}
        Err(Failure::Usage(m)) => {
            eprintln!("renderer: {m}\nusage: renderer [--size WIDTHxHEIGHT] [--out DIR]");
            std::process::exit(2);
        }
        Err(Failure::Run(m)) => {
            eprintln!("renderer: {m}");
            std::process::exit(1);
        }
    }
}

enum Failure {
    Usage(String),
    Run(String),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Failure {
        Failure::Run(e.to_string())
    }
}

fn run() -> Result<(), Failure> {
    let (size, out) = parse_args()?;
    let (w, h) = size;
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
        .map_err(|e| Failure::Run(format!("no adapter ({e}): install Mesa's lavapipe (mesa-vulkan-drivers)")))?;
    let features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
    let (device, queue) = pollster::block_on(
        adapter.request_device(&wgpu::DeviceDescriptor { required_features: features, ..Default::default() }),
    )
    .map_err(|e| Failure::Run(format!("no device: {e}")))?;
    println!("{} ({:?}), {w}x{h}", adapter.get_info().name, adapter.get_info().backend);

    let scene = Scene::new(&device, &queue)?;
    let camera_view =
        agaa_wgpu::glam::camera::rh::view::look_at_mat4(Vec3::new(0.0, 2.2, 7.5), Vec3::new(0.0, 0.6, 0.0), Vec3::Y);
    let fov_y = 45f32.to_radians();
    let sun = Sun {
        direction: camera_view.transform_vector3(Vec3::new(0.4, 0.8, 0.45).normalize()),
        illuminance: Vec3::new(0.9, 0.85, 0.8),
    };
    let points = point_lights(camera_view);
    let agaa = Agaa::new(&device)?;
    // The renderer's own texture, presented into by every frame (8-bit:
    // the view writes it sRGB-encoded) and copied out as the PNG.
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("renderer target"),
        size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let target_view = target.create_view(&Default::default());
    // One query set for every frame, reset before each.
    let mut timestamps = Timestamps::new(&device, 3, true);
    std::fs::create_dir_all(&out).map_err(|e| Failure::Run(format!("{}: {e}", out.display())))?;

    println!("| mode | light + resolve ms | mean | mean |Δ| to SSAA |");
    println!("|---|---:|---:|---:|");
    for n in [4, 8] {
        // Per sample count a view: its G-buffer, outputs and lights.
        let mut view = View::new(&device, &agaa, (w, h), n, Output::Samples)?;
        view.lights_mut().set(&queue, sun, &points)?;
        let offsets = standard_pattern(n).ok_or_else(|| Failure::Run(format!("no pattern of {n}")))?;
        let mut ssaa = Vec::new();
        for mode in [Mode::ssaa(n), Mode::default_agaa(n)] {
            let params = FrameParams::new(mode, Camera::perspective(fov_y, w, h), &offsets);
            timestamps.reset();
            // A frame, one submission: the fill, AGAA's passes, the present.
            // (With the fill in an earlier submission, llvmpipe timed the
            // light pass at 0.02–0.3 ms of a 29 ms wall-clock frame.)
            let mut encoder = device.create_command_encoder(&Default::default());
            scene.fill(&device, &mut encoder, view.gbuffer(), camera_view, fov_y, &offsets);
            view.record(&device, &queue, &mut encoder, &params, Some(&mut timestamps))?;
            view.present(&device, &mut encoder, &target_view)?;
            timestamps.resolve(&mut encoder);
            queue.submit([encoder.finish()]);
            let ms: f64 = timestamps.read(&device, &queue)?.values().sum();
            let bytes = read_back(&device, &queue, view.outputs().resolved())?;
            let image: Vec<[f32; 4]> = bytemuck::pod_collect_to_vec(&bytes);
            let difference = if ssaa.is_empty() { 0.0 } else { mean_difference(&image, &ssaa) };
            let lit = image.iter().map(|p| p[0] + p[1] + p[2]).sum::<f32>() / (3 * image.len()) as f32;
            println!("| {} | {ms:.1} | {lit:.3} | {difference:.4} |", mode.name());
            write_png(&out.join(format!("{}.png", mode.name())), &read_target(&device, &queue, &target)?)?;
            if !mode.is_agaa() {
                if lit.is_nan() || lit <= MIN_MEAN {
                    return Err(Failure::Run(format!("{}: the image is black (mean {lit})", mode.name())));
                }
                ssaa = image;
            } else if difference.is_nan() || difference >= MAX_MEAN_DIFFERENCE {
                return Err(Failure::Run(format!(
                    "{}: mean |Δ| {difference} to SSAA, above {MAX_MEAN_DIFFERENCE}",
                    mode.name()
                )));
            }
        }
    }
    println!("pictures in {}", out.display());
    Ok(())
}

fn parse_args() -> Result<((u32, u32), PathBuf), Failure> {
    let (mut size, mut out) = ((640, 360), PathBuf::from("target/agaa-renderer"));
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| Failure::Usage(format!("{arg} takes a value")));
        match arg.as_str() {
            "--size" => {
                let v = value()?;
                size = v
                    .split_once('x')
                    .and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
                    .filter(|&(a, b): &(u32, u32)| (1..=4096).contains(&a) && (1..=4096).contains(&b))
                    .ok_or_else(|| Failure::Usage(format!("--size {v}: WIDTHxHEIGHT, 1 to 4096 each")))?;
            }
            "--out" => out = PathBuf::from(value()?),
            _ => return Err(Failure::Usage(format!("unknown argument {arg}"))),
        }
    }
    Ok((size, out))
}

/// 240 point lights on a 16 × 15 grid just above the floor, view space.
fn point_lights(view: Mat4) -> Vec<GpuLight> {
    (0..240)
        .map(|k| {
            let (i, j) = ((k % 16) as f32, (k / 16) as f32);
            let world = Vec3::new(-7.5 + i, 0.35 + 0.25 * ((k * 7) % 3) as f32, -9.0 + 0.9 * j);
            let hue = k as f32 * 2.4;
            let color = Vec3::new(hue.sin(), (hue + 2.1).sin(), (hue + 4.2).sin()) * 0.5 + Vec3::splat(0.5);
            GpuLight::new(view.transform_point3(world), color * 1.5, 1.6)
        })
        .collect()
}

fn mean_difference(a: &[[f32; 4]], b: &[[f32; 4]]) -> f32 {
    let sum: f32 = a.iter().zip(b).map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).abs()).sum::<f32>()).sum();
    sum / (3 * a.len()) as f32
}

/// An 8-bit RGBA texture, row by row (each row copied out padded to
/// wgpu's 256-byte alignment).
struct Rgba8 {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

/// The bytes of `buffer` (a `COPY_SRC` buffer), copied into a mappable
/// one and mapped: blocks until the device is done.
fn read_back(device: &wgpu::Device, queue: &wgpu::Queue, buffer: &wgpu::Buffer) -> Result<Vec<u8>, Failure> {
    let staging = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("renderer staging"),
        size: buffer.size(),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, buffer.size());
    queue.submit([encoder.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    staging.slice(..).map_async(wgpu::MapMode::Read, move |r| drop(tx.send(r)));
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Failure::Run(format!("read-back: {e}")))?;
    rx.recv()
        .map_err(|e| Failure::Run(format!("read-back: {e}")))?
        .map_err(|e| Failure::Run(format!("read-back: {e}")))?;
    let bytes = staging.slice(..).get_mapped_range().map_err(|e| Failure::Run(format!("read-back: {e}")))?.to_vec();
    Ok(bytes)
}

/// The renderer's target as the view presented it (sRGB-encoded).
fn read_target(device: &wgpu::Device, queue: &wgpu::Queue, target: &wgpu::Texture) -> Result<Rgba8, Failure> {
    let (w, h) = (target.width(), target.height());
    let row = (w * 4).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("renderer read-back"),
        size: (row * h) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        target.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row), rows_per_image: Some(h) },
        },
        target.size(),
    );
    queue.submit([encoder.finish()]);
    let padded = read_back(device, queue, &buffer)?;
    let rgba = padded.chunks(row as usize).flat_map(|r| &r[..(w * 4) as usize]).copied().collect();
    Ok(Rgba8 { width: w, height: h, rgba })
}

/// Writes `image` as a PNG, whole or not at all (a temporary file renamed
/// into place).
fn write_png(path: &Path, image: &Rgba8) -> Result<(), Failure> {
    let tmp = path.with_extension("png.tmp");
    let fail = |e: &dyn std::fmt::Display| Failure::Run(format!("{}: {e}", path.display()));
    let file = std::fs::File::create(&tmp).map_err(|e| fail(&e))?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), image.width, image.height);
    encoder.set_color(png::ColorType::Rgba);
    let mut writer = encoder.write_header().map_err(|e| fail(&e))?;
    writer.write_image_data(&image.rgba).map_err(|e| fail(&e))?;
    writer.finish().map_err(|e| fail(&e))?;
    std::fs::rename(&tmp, path).map_err(|e| fail(&e))
}

/// The scene on the device and its fill pipeline.
struct Scene {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    vertices: wgpu::Buffer,
    count: u32,
    materials: wgpu::Buffer,
    normal_map: wgpu::TextureView,
    sampler: wgpu::Sampler,
}

impl Scene {
    fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Scene, Error> {
        let verts = geometry();
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("vertices"),
            contents: bytemuck::cast_slice(&verts),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let material = |base: [f32; 3], metallic, roughness, model, normal_mapped, emissive: [f32; 3]| Material {
            base_color: base,
            metallic,
            emissive,
            roughness,
            specular: 0.5,
            model,
            normal_mapped,
            pad: 0,
        };
        let mats = [
            material([0.5, 0.47, 0.42], 0.0, 0.3, 0, 1, [0.0; 3]), // tiled floor
            material([1.0, 0.78, 0.34], 1.0, 0.25, 0, 0, [0.0; 3]), // gold
            material([0.15, 0.25, 0.6], 0.0, 0.6, 1, 0, [0.0; 3]), // cloth, wrapped diffuse
            material([0.0; 3], 0.0, 1.0, 0, 0, [6.0, 4.5, 2.5]),   // lamp
        ];
        let materials = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("materials"),
            contents: bytemuck::cast_slice(&mats),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let source =
            compose(&[Module::Gbuffer, Module::Toksvig, Module::Kaplanyan]).with("examples/renderer_fill.wgsl", FILL);
        let module = agaa_wgpu::shader_module(device, "renderer fill", &source)?;
        let entry = |binding, visibility, ty| wgpu::BindGroupLayoutEntry { binding, visibility, ty, count: None };
        let uniform = |dynamic| wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: dynamic,
            min_binding_size: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("fill"),
            entries: &[
                entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT, uniform(true)),
                entry(1, wgpu::ShaderStages::FRAGMENT, uniform(false)),
                entry(
                    2,
                    wgpu::ShaderStages::FRAGMENT,
                    wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                ),
                entry(3, wgpu::ShaderStages::FRAGMENT, wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering)),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("fill"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let attributes =
            wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32x2, 4 => Uint32];
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("fill"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs"),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &attributes,
                })],
                compilation_options: Default::default(),
            },
            primitive: Default::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                targets: &[Some(GBUFFER_FORMAT.into()), Some(GBUFFER_FORMAT.into())],
                compilation_options: Default::default(),
            }),
            multiview_mask: None,
            cache: None,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Device { what: "fill pipeline".into(), message: e.to_string() });
        }
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        Ok(Scene {
            pipeline,
            layout,
            count: verts.len() as u32,
            vertices,
            materials,
            normal_map: normal_map(device, queue),
            sampler,
        })
    }

    /// Records the fill of every layer of `target`, layer `i` jittered by
    /// `offsets[i]` pixels.
    fn fill(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        target: &GBuffer,
        view: Mat4,
        fov_y: f32,
        offsets: &[Vec2],
    ) {
        let (w, h) = (target.width() as f32, target.height() as f32);
        let projection = agaa_wgpu::glam::camera::rh::proj::directx::perspective(fov_y, w / h, 0.1, 100.0);
        let footprint = 1.0 / (offsets.len() as f32).sqrt();
        let mut bytes = vec![0u8; STRIDE * offsets.len()];
        for (i, o) in offsets.iter().enumerate() {
            // The layer's sample lands at the pixel centre: shift the image by −offset.
            let shift = Mat4::from_translation(Vec3::new(-2.0 * o.x / w, 2.0 * o.y / h, 0.0));
            let u = FillUniforms {
                view_proj: (shift * projection * view).to_cols_array_2d(),
                view: view.to_cols_array_2d(),
                footprint,
                lod_bias: footprint.log2(),
                pad: [0.0; 2],
            };
            bytes[i * STRIDE..i * STRIDE + size_of::<FillUniforms>()].copy_from_slice(bytemuck::bytes_of(&u));
        }
        let uniforms = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("fill uniforms"),
            contents: &bytes,
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let resource = |binding, resource| wgpu::BindGroupEntry { binding, resource };
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("fill"),
            layout: &self.layout,
            entries: &[
                resource(
                    0,
                    wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &uniforms,
                        offset: 0,
                        size: wgpu::BufferSize::new(size_of::<FillUniforms>() as u64),
                    }),
                ),
                resource(1, self.materials.as_entire_binding()),
                resource(2, wgpu::BindingResource::TextureView(&self.normal_map)),
                resource(3, wgpu::BindingResource::Sampler(&self.sampler)),
            ],
        });
        let depth = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("fill depth"),
            size: wgpu::Extent3d { width: target.width(), height: target.height(), depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Depth32Float,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let depth = depth.create_view(&Default::default());
        // Where no geometry is: the sky, unlit, far away.
        let sky = gbuffer_encode(GSample::new(Vec3::Z, 99.0, 1.0, 2).with_emissive(Vec3::new(0.3, 0.45, 0.8)), 255);
        let clear =
            |t: agaa_wgpu::glam::UVec4| wgpu::Color { r: t.x as f64, g: t.y as f64, b: t.z as f64, a: t.w as f64 };
        for i in 0..offsets.len() as u32 {
            let (surface, material) = (target.layer_view(0, i), target.layer_view(1, i));
            let attach = |view, texel| {
                Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear(texel)), store: wgpu::StoreOp::Store },
                })
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("fill"),
                color_attachments: &[attach(&surface, sky.surface), attach(&material, sky.material)],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind, &[i * STRIDE as u32]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.draw(0..self.count, 0..1);
        }
    }
}

/// A 24 × 24 m floor and seven boxes on it.
fn geometry() -> Vec<Vertex> {
    let mut v = Vec::new();
    quad(&mut v, Vec3::ZERO, Vec3::X * 12.0, Vec3::NEG_Z * 12.0, 12.0, 0);
    for k in 0..7 {
        let x = -4.5 + 1.5 * k as f32;
        let (half, yaw) = (Vec3::new(0.35, 0.3 + 0.15 * k as f32, 0.35), 0.3 * k as f32);
        cuboid(&mut v, Vec3::new(x, half.y, -1.0 - 0.4 * (k % 2) as f32), half, yaw, [1, 2, 3][k % 3]);
    }
    v
}

/// Two triangles around `centre`, spanned by `u` and `v` (half extents),
/// facing `u × v`, the normal map tiled `tiles` times across.
fn quad(out: &mut Vec<Vertex>, centre: Vec3, u: Vec3, v: Vec3, tiles: f32, material: u32) {
    let n = u.cross(v).normalize();
    let corner = |a: f32, b: f32| Vertex {
        position: (centre + u * a + v * b).to_array(),
        normal: n.to_array(),
        tangent: u.normalize().to_array(),
        uv: [(a + 1.0) * 0.5 * tiles, (b + 1.0) * 0.5 * tiles],
        material,
    };
    out.extend([
        corner(-1.0, -1.0),
        corner(1.0, -1.0),
        corner(1.0, 1.0),
        corner(-1.0, -1.0),
        corner(1.0, 1.0),
        corner(-1.0, 1.0),
    ]);
}

/// A box of half extents `half` turned by `yaw` about +Y.
fn cuboid(out: &mut Vec<Vertex>, centre: Vec3, half: Vec3, yaw: f32, material: u32) {
    let r = Mat4::from_rotation_y(yaw);
    let axes = [(r.transform_vector3(Vec3::X), half.x), (Vec3::Y, half.y), (r.transform_vector3(Vec3::Z), half.z)];
    for k in 0..3 {
        // (a, b, c) cyclic: b × c = a, so each face's quad faces outward.
        let ((a, ha), (b, hb), (c, hc)) = (axes[k], axes[(k + 1) % 3], axes[(k + 2) % 3]);
        for s in [1.0, -1.0] {
            quad(out, centre + a * (s * ha), b * (s * hb), c * hc, 1.0, material);
        }
    }
}

/// The floor's normal map: square tiles with bevelled grooves, as mean
/// normals per mip (unnormalized below level 0: their length is what
/// Toksvig reads), `Rgba8Snorm`, a full mip chain.
fn normal_map(device: &wgpu::Device, queue: &wgpu::Queue) -> wgpu::TextureView {
    let levels = NORMAL_MAP_SIZE.ilog2() + 1;
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("normal map"),
        size: wgpu::Extent3d { width: NORMAL_MAP_SIZE, height: NORMAL_MAP_SIZE, depth_or_array_layers: 1 },
        mip_level_count: levels,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Snorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let side = NORMAL_MAP_SIZE as usize;
    // Level 0: a groove 6 texels wide around each 64-texel tile, its walls
    // sloped 45°, with a fine ripple on the tiles.
    let mut level: Vec<Vec3> = (0..side * side)
        .map(|k| {
            let (x, y) = ((k % side) as f32 + 0.5, (k / side) as f32 + 0.5);
            let slope = |c: f32| {
                let t = c % 64.0;
                if t < 3.0 {
                    -1.0
                } else if t > 61.0 {
                    1.0
                } else {
                    0.15 * (c * 0.7).sin()
                }
            };
            Vec3::new(slope(x), slope(y), 1.0).normalize()
        })
        .collect();
    let mut s = side;
    for l in 0..levels {
        let texels: Vec<i8> = level
            .iter()
            .flat_map(|n| [n.x, n.y, n.z, 1.0].map(|c| (c.clamp(-1.0, 1.0) * 127.0).round() as i8))
            .collect();
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: l,
                origin: Default::default(),
                aspect: Default::default(),
            },
            bytemuck::cast_slice(&texels),
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(4 * s as u32), rows_per_image: None },
            wgpu::Extent3d { width: s as u32, height: s as u32, depth_or_array_layers: 1 },
        );
        if s > 1 {
            let half = s / 2;
            level = (0..half * half)
                .map(|k| {
                    let (x, y) = (2 * (k % half), 2 * (k / half));
                    (level[y * s + x] + level[y * s + x + 1] + level[(y + 1) * s + x] + level[(y + 1) * s + x + 1])
                        * 0.25
                })
                .collect();
            s = half;
        }
    }
    texture.create_view(&Default::default())
}
