//! A deferred renderer of a glTF 2.0 file on agaa-wgpu and its fill
//! helpers: every triangle mesh under its node transform, metallic-roughness
//! materials (base color, metallic-roughness, normal and emissive textures
//! with their factors, alpha MASK), the file's first camera or a framing of
//! its bounds, a sun and 16 point lights around the bounds; SSAA and the
//! default AGAA at 4× and 8× from the same G-buffer, written as PNGs with
//! AGAA's rate map (white: lit sample by sample), and a table of their
//! light-pass times, share of pixels lit sample by sample and mean |Δ| to
//! SSAA.
//!
//! ```text
//! cargo run --release -p agaa-wgpu --example renderer -- FILE.gltf|FILE.glb [--size 640x360] [--out DIR]
//! ```
//!
//! Its fill is the library's: `agaa_material_sample` and
//! `agaa_gbuffer_encode` in the shader (`renderer_fill.wgsl`),
//! `Camera::projection` jittered per layer by `jittered_projection`, each
//! layer cleared to a sky by `GBuffer::layer_attachments` and
//! `backdrop_clear`; what it shows comes from `Outputs::read_resolved` and
//! `Outputs::read_rates`. Buffers are the GLB's or files beside the
//! `.gltf`, images PNG or JPEG, sampled at their finest level (the crate
//! docs' fill: no sample-level filter); a primitive without TANGENT gets
//! the library's fallback frame. Exit 0 when every frame rendered and is
//! not black, 1 otherwise, 2 on bad arguments or a file it cannot load;
//! each failure one line.

use agaa_wgpu::agaa_math::gbuffer::GSample;
use agaa_wgpu::agaa_wgsl::{Module, compose};
use agaa_wgpu::glam::{Mat3, Mat4, Vec3, Vec4};
use agaa_wgpu::wgpu::{self, BindingResource, BufferUsages, Device, Extent3d, Queue};
use agaa_wgpu::wgpu::{TextureDescriptor, TextureFormat, TextureUsages, util::DeviceExt};
use agaa_wgpu::{Agaa, Camera, FILL_DEPTH_FORMAT, FrameParams, GpuLight, Mode, Output, Sun, Timestamps, View};
use agaa_wgpu::{backdrop_clear, fill_pipeline, jittered_projection, srgb_encode, standard_pattern};
use bytemuck::{Pod, Zeroable};
use std::error::Error;
use std::path::{Path, PathBuf};

const FILL: &str = include_str!("renderer_fill.wgsl");

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Vertex {
    p: [f32; 3],
    n: [f32; 3],
    t: [f32; 4],
    uv: [f32; 2],
}

/// A material's factors as `Material` in `renderer_fill.wgsl` lays them
/// out: base color (4), emissive (3), normal scale, metallic, roughness,
/// alpha cutoff (negative: opaque), padding; and its maps' images (base
/// color, metallic-roughness, normal, emissive).
type Material = ([f32; 12], [Option<usize>; 4]);
/// An 8-bit RGBA image: width, height, texels.
type Image = (u32, u32, Vec<u8>);
/// World-space triangles of one material: vertices, indices, material.
type Draw = (Vec<Vertex>, Vec<u32>, usize);

/// What the renderer draws: its triangles, materials, images and camera
/// (world → view, vertical field of view).
struct Asset {
    draws: Vec<Draw>,
    materials: Vec<Material>,
    images: Vec<Image>,
    camera: Option<(Mat4, f32)>,
}

fn main() {
    // Headless, Mesa's device-select layer looks for a display and prints
    // `error: XDG_RUNTIME_DIR is invalid`: switched off when there is none.
    if ["WAYLAND_DISPLAY", "DISPLAY"].iter().all(|v| std::env::var_os(v).is_none()) {
        // SAFETY: main's first statement: no other thread reads the environment yet.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
    let (file, size, out) =
        parse_args().unwrap_or_else(|m| exit(2, &format!("{m} (usage: renderer FILE [--size WxH] [--out DIR])")));
    let asset = load(&file).unwrap_or_else(|m| exit(2, &format!("{}: {m}", file.display())));
    if let Err(e) = render(&asset, size, &out) {
        exit(1, &e.to_string())
    }
}

/// Says `message` on one line and exits with `code`.
fn exit(code: i32, message: &str) -> ! {
    eprintln!("renderer: {message}");
    std::process::exit(code)
}

fn render(asset: &Asset, (w, h): (u32, u32), out: &Path) -> Result<(), Box<dyn Error>> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))?;
    let required_features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
    let descriptor = wgpu::DeviceDescriptor { required_features, ..Default::default() };
    let (device, queue) = pollster::block_on(adapter.request_device(&descriptor))?;
    // The camera, and the lights around the bounds of what is drawn.
    let points = asset.draws.iter().flat_map(|d| d.0.iter().map(|v| Vec3::from(v.p)));
    let (lo, hi) = points.fold((Vec3::MAX, Vec3::MIN), |(lo, hi), p| (lo.min(p), hi.max(p)));
    let (centre, radius) = ((lo + hi) * 0.5, ((hi - lo).length() * 0.5).max(1.0e-3));
    let (view_m, fov_y) = asset.camera.unwrap_or_else(|| {
        let eye = centre + Vec3::new(0.35, 0.25, 1.0).normalize() * 2.4 * radius;
        (agaa_wgpu::glam::camera::rh::view::look_at_mat4(eye, centre, Vec3::Y), 45f32.to_radians())
    });
    let direction = view_m.transform_vector3(Vec3::new(0.4, 0.8, 0.45).normalize());
    let sun = Sun { direction, illuminance: Vec3::splat(2.0) };
    let light = |k: u32| {
        let a = k as f32 * std::f32::consts::FRAC_PI_8;
        let at = centre + Vec3::new(a.cos() * 1.2, 0.4 * (k % 3) as f32 - 0.2, a.sin() * 1.2) * radius;
        let color = Vec3::new(a.sin(), (a + 2.1).sin(), (a + 4.2).sin()) * 0.5 + Vec3::splat(0.5);
        GpuLight::new(view_m.transform_point3(at), color * 3.0 * radius * radius, 2.0 * radius)
    };
    let lights: Vec<GpuLight> = (0..16).map(light).collect();
    let camera = Camera::perspective(fov_y, w, h);
    let distance = view_m.transform_point3(centre).length();
    let projection = camera.projection((distance - radius).max(radius * 1.0e-3), distance + 2.0 * radius);
    let scene = Scene::new(&device, &queue, asset)?;
    let agaa = Agaa::new(&device)?;
    let mut timestamps = Timestamps::new(&device, 3, true);
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let info = adapter.get_info();
    println!("{} ({:?}), {w}x{h}", info.name, info.backend);
    println!("| mode | light ms | lit per sample | mean |Δ| to SSAA |\n|---|---:|---:|---:|");
    for n in [4, 8] {
        let mut view = View::new(&device, &agaa, (w, h), n, Output::Samples)?;
        view.lights_mut().set(&queue, sun, &lights)?;
        let offsets = standard_pattern(n).ok_or("no sample pattern")?;
        // The view, then each layer's jittered projection times it.
        let jittered = offsets.iter().map(|&o| jittered_projection(projection, w, h, o) * view_m);
        scene.fill(&device, &queue, &view, &[view_m].into_iter().chain(jittered).collect::<Vec<_>>())?;
        let mut ssaa: Vec<[f32; 4]> = Vec::new();
        for mode in [Mode::ssaa(n), Mode::default_agaa(n)] {
            timestamps.reset();
            let mut encoder = device.create_command_encoder(&Default::default());
            let params = FrameParams::new(mode, camera, &offsets);
            view.record(&device, &queue, &mut encoder, &params, Some(&mut timestamps))?;
            timestamps.resolve(&mut encoder);
            queue.submit([encoder.finish()]);
            let ms: f64 = timestamps.read(&device, &queue)?.values().sum();
            let image = view.outputs().read_resolved(&device, &queue)?;
            let rated = view.outputs().read_rates(&device, &queue)?;
            let mean = |f: &dyn Fn(usize, usize) -> f32| {
                (0..image.len() * 3).map(|k| f(k / 3, k % 3)).sum::<f32>() / (3 * image.len()) as f32
            };
            let lit = mean(&|p, c| image[p][c]);
            let difference = if ssaa.is_empty() { 0.0 } else { mean(&|p, c| (image[p][c] - ssaa[p][c]).abs()) };
            let share = 100.0 * rated.iter().filter(|&&r| r).count() as f32 / rated.len() as f32;
            println!("| {} | {ms:.1} | {share:.1}% | {difference:.4} |", mode.name());
            write_png(&out.join(format!("{}.png", mode.name())), w, h, |p| image[p])?;
            if mode.is_agaa() {
                let rate = |p: usize| if rated[p] { [1.0; 4] } else { image[p].map(|c| 0.25 * c) };
                write_png(&out.join(format!("{}_rate.png", mode.name())), w, h, rate)?;
            }
            if lit.is_nan() || lit <= 1.0e-3 {
                return Err(format!("{}: the image is black (mean {lit})", mode.name()).into());
            }
            ssaa = image;
        }
    }
    println!("pictures in {}", out.display());
    Ok(())
}

fn parse_args() -> Result<(PathBuf, (u32, u32), PathBuf), String> {
    let (mut file, mut size, mut out) = (None, (640, 360), PathBuf::from("target/agaa-renderer"));
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{arg} takes a value"));
        match arg.as_str() {
            "--size" => {
                let v = value()?;
                let number = |s: &str| s.parse().map_err(|e| format!("--size {v}: {e}"));
                let (a, b) = v.split_once('x').ok_or("--size takes WIDTHxHEIGHT")?;
                size = (number(a)?, number(b)?);
            }
            "--out" => out = PathBuf::from(value()?),
            _ if file.is_none() && !arg.starts_with("--") => file = Some(PathBuf::from(arg)),
            _ => return Err(format!("unknown argument {arg}")),
        }
    }
    Ok((file.ok_or("no glTF file given")?, size, out))
}

fn load(path: &Path) -> Result<Asset, String> {
    let gltf = gltf::Gltf::open(path).map_err(|e| e.to_string())?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let read = |uri: &str| match uri.starts_with("data:") {
        true => Err("a data: URI (not read here)".to_string()),
        false => std::fs::read(dir.join(uri)).map_err(|e| format!("{uri}: {e}")),
    };
    let buffer = |b: gltf::Buffer| match b.source() {
        gltf::buffer::Source::Bin => gltf.blob.clone().ok_or_else(|| "no binary chunk".to_string()),
        gltf::buffer::Source::Uri(uri) => read(uri),
    };
    let buffers = gltf.buffers().map(buffer).collect::<Result<Vec<_>, _>>()?;
    let image = |i: gltf::Image| match i.source() {
        gltf::image::Source::View { view, .. } => {
            let bytes = buffers[view.buffer().index()].get(view.offset()..view.offset() + view.length());
            decode(bytes.ok_or_else(|| format!("image {} past its buffer", i.index()))?)
        }
        gltf::image::Source::Uri { uri, .. } => decode(&read(uri)?).map_err(|e| format!("{uri}: {e}")),
    };
    let images = gltf.images().map(image).collect::<Result<Vec<_>, _>>()?;
    let map = |t: Option<gltf::Texture>| t.map(|t| t.source().index());
    let material = |m: gltf::Material| -> Material {
        let pbr = m.pbr_metallic_roughness();
        let e = Vec3::from(m.emissive_factor()) * m.emissive_strength().unwrap_or(1.0);
        let mask = m.alpha_mode() == gltf::material::AlphaMode::Mask;
        let cutoff = if mask { m.alpha_cutoff().unwrap_or(0.5) } else { -1.0 };
        let (scale, f) = (m.normal_texture().map_or(1.0, |t| t.scale()), pbr.base_color_factor());
        let factors =
            [f[0], f[1], f[2], f[3], e.x, e.y, e.z, scale, pbr.metallic_factor(), pbr.roughness_factor(), cutoff, 0.0];
        let maps = [
            map(pbr.base_color_texture().map(|t| t.texture())),
            map(pbr.metallic_roughness_texture().map(|t| t.texture())),
            map(m.normal_texture().map(|t| t.texture())),
            map(m.emissive_texture().map(|t| t.texture())),
        ];
        (factors, maps)
    };
    let mut materials: Vec<Material> = gltf.materials().map(material).collect();
    // glTF's default material: white, fully metallic and rough.
    materials.push(([1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, -1.0, 0.0], [None; 4]));
    let scene = gltf.default_scene().or_else(|| gltf.scenes().next()).ok_or("no scene")?;
    let mut asset = Asset { draws: Vec::new(), materials, images, camera: None };
    let mut stack: Vec<(gltf::Node, Mat4)> = scene.nodes().map(|n| (n, Mat4::IDENTITY)).collect();
    while let Some((node, parent)) = stack.pop() {
        let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        stack.extend(node.children().map(|c| (c, world)));
        if let Some(gltf::camera::Projection::Perspective(p)) = node.camera().as_ref().map(gltf::Camera::projection) {
            asset.camera = asset.camera.or(Some((world.inverse(), p.yfov())));
        }
        let normal_m = Mat3::from_mat4(world).inverse().transpose();
        for prim in node.mesh().iter().flat_map(|m| m.primitives()).filter(|p| p.mode() == gltf::mesh::Mode::Triangles)
        {
            let r = prim.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
            let p: Vec<[f32; 3]> = r.read_positions().ok_or("a primitive without POSITION")?.collect();
            let n: Vec<[f32; 3]> = r.read_normals().ok_or("a primitive without NORMAL")?.collect();
            let t: Vec<[f32; 4]> = r.read_tangents().map_or(vec![[0.0, 0.0, 0.0, 1.0]; p.len()], Iterator::collect);
            let uv: Vec<[f32; 2]> = r.read_tex_coords(0).map_or(vec![[0.0; 2]; p.len()], |c| c.into_f32().collect());
            let indices: Vec<u32> = r.read_indices().map_or((0..p.len() as u32).collect(), |i| i.into_u32().collect());
            if [n.len(), t.len(), uv.len()].iter().any(|&l| l != p.len())
                || indices.iter().any(|&i| i as usize >= p.len())
            {
                return Err("a primitive whose attributes or indices do not fit".into());
            }
            let vertex = |k: usize| Vertex {
                p: world.transform_point3(p[k].into()).to_array(),
                n: (normal_m * Vec3::from(n[k])).normalize_or_zero().to_array(),
                t: world.transform_vector3(Vec4::from(t[k]).truncate()).extend(t[k][3]).to_array(),
                uv: uv[k],
            };
            let material = prim.material().index().unwrap_or(asset.materials.len() - 1);
            asset.draws.push(((0..p.len()).map(vertex).collect(), indices, material));
        }
    }
    Ok(asset)
}

/// An 8-bit RGBA image from a PNG or a JPEG (gray and RGB expanded).
fn decode(bytes: &[u8]) -> Result<Image, String> {
    let rgba = |c: &[u8]| match *c {
        [g] => [g, g, g, 255],
        [g, a] => [g, g, g, a],
        [r, g, b] => [r, g, b, 255],
        _ => [c[0], c[1], c[2], c[3]],
    };
    if bytes.starts_with(b"\x89PNG") {
        let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
        let mut buf = vec![0; reader.output_buffer_size().ok_or("a PNG too large")?];
        let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
        let texels = buf[..info.buffer_size()].chunks(info.color_type.samples()).flat_map(rgba).collect();
        return Ok((info.width, info.height, texels));
    }
    let mut decoder = jpeg_decoder::Decoder::new(bytes);
    let pixels = decoder.decode().map_err(|e| format!("neither PNG nor JPEG ({e})"))?;
    let info = decoder.info().ok_or("a JPEG without a header")?;
    let channels = if info.pixel_format == jpeg_decoder::PixelFormat::RGB24 { 3 } else { 1 };
    Ok((info.width as u32, info.height as u32, pixels.chunks(channels).flat_map(rgba).collect()))
}

/// Writes `width × height` display-linear pixels (`pixel(p)`, row-major)
/// sRGB-encoded as a PNG, whole or not at all (a temporary file renamed).
fn write_png(path: &Path, width: u32, height: u32, pixel: impl Fn(usize) -> [f32; 4]) -> Result<(), String> {
    let encode = |c: f32| (srgb_encode(c) * 255.0).round() as u8;
    let rgba: Vec<u8> = (0..(width * height) as usize).flat_map(|p| pixel(p).map(encode)).collect();
    let tmp = path.with_extension("png.tmp");
    let write = || -> Result<(), Box<dyn Error>> {
        let mut encoder = png::Encoder::new(std::io::BufWriter::new(std::fs::File::create(&tmp)?), width, height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.write_header()?.write_image_data(&rgba)?;
        Ok(std::fs::rename(&tmp, path)?)
    };
    write().map_err(|e| format!("{}: {e}", path.display()))
}

/// The asset on the device: its fill pipeline, each draw's vertex and
/// index buffers, each material's bind group, the layers' uniform (every
/// layer's matrix, then the view) and its bind group.
struct Scene {
    pipeline: wgpu::RenderPipeline,
    draws: Vec<(wgpu::Buffer, wgpu::Buffer, u32, usize)>,
    materials: Vec<wgpu::BindGroup>,
    uniform: wgpu::Buffer,
    frame: wgpu::BindGroup,
}

impl Scene {
    fn new(device: &Device, queue: &Queue, asset: &Asset) -> Result<Scene, Box<dyn Error>> {
        let source = compose(&[Module::Material]).with("examples/renderer_fill.wgsl", FILL);
        let module = agaa_wgpu::shader_module(device, "renderer fill", &source)?;
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x2];
        let (array_stride, step_mode) = (size_of::<Vertex>() as u64, wgpu::VertexStepMode::Vertex);
        let buffers = [Some(wgpu::VertexBufferLayout { array_stride, step_mode, attributes: &attributes })];
        let pipeline = fill_pipeline(device, &module, [None, None], None, &buffers)?;
        let buffer = |contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: None, contents, usage })
        };
        let (repeat, linear) = (wgpu::AddressMode::Repeat, wgpu::FilterMode::Linear);
        let (address_mode_u, address_mode_v, mag_filter, min_filter) = (repeat, repeat, linear, linear);
        let sampler =
            wgpu::SamplerDescriptor { address_mode_u, address_mode_v, mag_filter, min_filter, ..Default::default() };
        let sampler = device.create_sampler(&sampler);
        // Each map at its finest level: base color and emissive are sRGB (the
        // sampler returns linear), the others data; a missing map is white
        // (the normal map flat).
        let texture = |map: Option<usize>, k: usize| {
            let default = (1, 1, if k == 2 { vec![128, 128, 255, 255] } else { vec![255; 4] });
            let (width, height, texels) = map.and_then(|i| asset.images.get(i)).unwrap_or(&default);
            let srgb = k == 0 || k == 3;
            let format = if srgb { TextureFormat::Rgba8UnormSrgb } else { TextureFormat::Rgba8Unorm };
            let size = Extent3d { width: *width, height: *height, depth_or_array_layers: 1 };
            let descriptor = texture_descriptor(size, format, TextureUsages::TEXTURE_BINDING);
            device
                .create_texture_with_data(queue, &descriptor, Default::default(), texels)
                .create_view(&Default::default())
        };
        let layout = pipeline.get_bind_group_layout(1);
        let material = |(factors, maps): &Material| {
            let uniform = buffer(bytemuck::cast_slice(factors), BufferUsages::UNIFORM);
            let views: Vec<wgpu::TextureView> = maps.iter().enumerate().map(|(k, &map)| texture(map, k)).collect();
            let mut resources = vec![uniform.as_entire_binding()];
            resources.extend(views.iter().map(BindingResource::TextureView));
            resources.push(BindingResource::Sampler(&sampler));
            bind_group(device, &layout, resources)
        };
        let materials = asset.materials.iter().map(material).collect();
        let draw = |(v, i, m): &Draw| {
            let vertices = buffer(bytemuck::cast_slice(v), BufferUsages::VERTEX);
            (vertices, buffer(bytemuck::cast_slice(i), BufferUsages::INDEX), i.len() as u32, *m)
        };
        let draws = asset.draws.iter().map(draw).collect();
        let uniform = buffer(&[0; 17 * 64], BufferUsages::UNIFORM | BufferUsages::COPY_DST);
        let frame = bind_group(device, &pipeline.get_bind_group_layout(0), vec![uniform.as_entire_binding()]);
        Ok(Scene { pipeline, draws, materials, uniform, frame })
    }

    /// Fills every layer of `view`'s G-buffer with `matrices`: the world →
    /// view matrix, then each layer's jittered projection times it; layer
    /// `i` drawn as instance `i`.
    fn fill(&self, device: &Device, queue: &Queue, view: &View, matrices: &[Mat4]) -> Result<(), Box<dyn Error>> {
        queue.write_buffer(&self.uniform, 0, bytemuck::cast_slice(matrices));
        let g = view.gbuffer();
        let size = Extent3d { width: g.width(), height: g.height(), depth_or_array_layers: 1 };
        let depth = texture_descriptor(size, FILL_DEPTH_FORMAT, TextureUsages::RENDER_ATTACHMENT);
        let depth = device.create_texture(&depth).create_view(&Default::default());
        // Where no geometry is: a sky, unlit (model 2), far away.
        let sky = backdrop_clear(GSample::new(Vec3::Z, 1.0e4, 1.0, 2).with_emissive(Vec3::new(0.3, 0.45, 0.8)), 255);
        let mut encoder = device.create_command_encoder(&Default::default());
        for i in 0..matrices.len() as u32 - 1 {
            let mut pass = g.begin_layer_pass(&mut encoder, i, sky, Some(&depth))?;
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.frame, &[]);
            for (vertices, indices, count, material) in &self.draws {
                pass.set_bind_group(1, &self.materials[*material], &[]);
                pass.set_vertex_buffer(0, vertices.slice(..));
                pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..*count, 0, i..i + 1);
            }
        }
        queue.submit([encoder.finish()]);
        Ok(())
    }
}

fn texture_descriptor(size: Extent3d, format: TextureFormat, usage: TextureUsages) -> TextureDescriptor<'static> {
    let (dimension, view_formats) = (wgpu::TextureDimension::D2, &[][..]);
    TextureDescriptor { label: None, size, mip_level_count: 1, sample_count: 1, dimension, format, usage, view_formats }
}

fn bind_group(device: &Device, layout: &wgpu::BindGroupLayout, resources: Vec<BindingResource>) -> wgpu::BindGroup {
    let entries: Vec<_> = resources
        .into_iter()
        .enumerate()
        .map(|(k, resource)| wgpu::BindGroupEntry { binding: k as u32, resource })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor { label: None, layout, entries: &entries })
}
