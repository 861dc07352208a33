//! What a renderer does with agaa: its own buffers, bind groups and entry
//! point, composing the library's WGSL three ways (plain concatenation,
//! naga_oil, WESL), run on a wgpu device and compared with the Rust
//! functions it mirrors.
//!
//! The pass shades a buffer of `GSample`s (agaa-math's `Pod` type, WGSL's
//! `AgaaGSample`) with UE4's standard shading model and writes one
//! `GgxLobe` per sample (also `Pod`, read back as is). Exits 1 when a result
//! is farther from Rust's than the registry allows, 2 when no device or a
//! dialect fails to compose.
//!
//! ```sh
//! cargo run -p agaa-bench --example consumer            # Vulkan (lavapipe here)
//! AGAA_BACKEND=gl cargo run -p agaa-bench --example consumer
//! ```

use agaa_math::brdf::{diffuse_color, specular_color, standard_shading};
use agaa_math::bytemuck::{self, Pod, Zeroable};
use agaa_math::gbuffer::GSample;
use agaa_math::glam::Vec3;
use agaa_math::registry::{find, ulp_distance};
use agaa_math::sggx::GgxLobe;
use agaa_wgsl::{Dialect, Module};
use std::borrow::Cow;
use wgpu::util::DeviceExt;

/// The renderer's per-frame uniform.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Frame {
    view: [f32; 4],
    light: [f32; 4],
    count: [u32; 4],
}

/// The renderer's pass, after whatever import lines its dialect needs.
const PASS: &str = "
struct Frame { view: vec4<f32>, light: vec4<f32>, count: vec4<u32> }

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<storage, read> samples: array<AgaaGSample>;
@group(1) @binding(0) var<storage, read_write> radiance: array<vec4<f32>>;
@group(1) @binding(1) var<storage, read_write> lobes: array<AgaaGgxLobe>;

@compute @workgroup_size(64)
fn shade(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= frame.count.x {
        return;
    }
    let s = samples[i];
    let dc = agaa_diffuse_color(s.base_color, s.metallic);
    let sc = agaa_specular_color(s.base_color, s.metallic, s.specular);
    radiance[i] = vec4<f32>(agaa_standard_shading(dc, sc, s.a2_widened, s.normal, frame.view.xyz, frame.light.xyz), 1.0);
    lobes[i] = agaa_aggregate_lobe_toksvig(s.normal * 0.75, s.a2_widened);
}
";

/// What the pass names, by module.
const USES: &[(Module, &[&str])] = &[
    (Module::Brdf, &["agaa_diffuse_color", "agaa_specular_color", "agaa_standard_shading"]),
    (Module::Gbuffer, &["AgaaGSample"]),
    (Module::Sggx, &["AgaaGgxLobe"]),
    (Module::Aggregate, &["agaa_aggregate_lobe_toksvig"]),
];

/// The pass composed under `dialect`: WGSL for wgpu, or naga's IR.
fn shader(dialect: Dialect) -> Result<wgpu::ShaderSource<'static>, String> {
    match dialect {
        Dialect::Plain => {
            let modules: Vec<Module> = USES.iter().map(|(m, _)| *m).collect();
            let composed = agaa_wgsl::compose(&modules).with("consumer.wgsl", PASS);
            agaa_wgsl::validate(&composed).map_err(|e| e.to_string())?;
            Ok(wgpu::ShaderSource::Wgsl(Cow::Owned(composed.source().to_string())))
        }
        Dialect::NagaOil => {
            use naga_oil::compose::{ComposableModuleDescriptor, Composer, NagaModuleDescriptor};
            let mut composer = Composer::default();
            for m in Module::ALL {
                let source = m.source_in(dialect).map_err(|e| e.to_string())?;
                let file_path = m.file_name(dialect);
                let added = composer.add_composable_module(ComposableModuleDescriptor {
                    source: &source,
                    file_path: &file_path,
                    ..Default::default()
                });
                if let Err(e) = added {
                    return Err(e.emit_to_string(&composer));
                }
            }
            let imports: String = USES
                .iter()
                .map(|(m, names)| format!("#import {}::{{{}}}\n", m.naga_oil_path(), names.join(", ")))
                .collect();
            let source = format!("{imports}{PASS}");
            let module = composer
                .make_naga_module(NagaModuleDescriptor {
                    source: &source,
                    file_path: "consumer.wgsl",
                    ..Default::default()
                })
                .map_err(|e| e.emit_to_string(&composer))?;
            Ok(wgpu::ShaderSource::Naga(Cow::Owned(module)))
        }
        Dialect::Wesl => {
            // The library's files in the renderer's package under shaders/agaa/.
            let mut resolver = wesl::VirtualResolver::new();
            for m in Module::ALL {
                let path = format!("package::shaders::agaa::{}", m.name()).parse().map_err(|e| format!("{e:?}"))?;
                resolver.add_module(path, m.source_in(dialect).map_err(|e| e.to_string())?.into());
            }
            let imports: String = USES
                .iter()
                .map(|(m, names)| format!("import package::shaders::agaa::{}::{{{}}};\n", m.name(), names.join(", ")))
                .collect();
            resolver.add_module(
                "package::consumer".parse().map_err(|e| format!("{e:?}"))?,
                format!("{imports}{PASS}").into(),
            );
            let root = "package::consumer".parse().map_err(|e| format!("{e:?}"))?;
            let wgsl = wesl::Wesl::new("").set_custom_resolver(resolver).compile(&root).map_err(|e| e.to_string())?;
            Ok(wgpu::ShaderSource::Wgsl(Cow::Owned(wgsl.to_string())))
        }
    }
}

/// Deterministic samples over the registry's domains: unit normals near +Z,
/// α² log-spread over [10⁻², 1] (where standard_shading's bound holds),
/// metals and dielectrics.
/// What the registry allows between a GPU result and Rust's f32 one for
/// the function `name` at the flat input `row`, per output slot: the radii
/// of both sides' acceptance intervals at this case (the triangle through
/// the reference).
fn allowed(name: &str, row: &[f64]) -> Vec<f64> {
    let e = find(name).expect("registered");
    e.hulls(row).iter().map(|h| e.bound.accept(h, true).radius() + e.bound.accept(h, false).radius()).collect()
}

fn samples(count: usize) -> Vec<GSample> {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut u = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    (0..count)
        .map(|i| {
            let normal = Vec3::new(u() - 0.5, u() - 0.5, 1.0).normalize();
            let a2 = 10f32.powf(-2.0 * u());
            GSample::new(normal, 1.0 + 10.0 * u(), a2, (i % 3) as u32).with_material(
                Vec3::new(u(), u(), u()),
                if i % 2 == 0 { 1.0 } else { 0.0 },
                0.5,
            )
        })
        .collect()
}

struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    name: String,
}

fn open() -> Result<Gpu, String> {
    let backends = match std::env::var("AGAA_BACKEND").as_deref() {
        Ok("gl") => wgpu::Backends::GL,
        Ok("vulkan") | Err(_) => wgpu::Backends::VULKAN,
        Ok(other) => return Err(format!("AGAA_BACKEND={other}: use vulkan or gl")),
    };
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = backends;
    let instance = wgpu::Instance::new(desc);
    let adapter =
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default())).map_err(|e| {
            format!("no {backends:?} adapter ({e}); install Mesa: apt-get install mesa-vulkan-drivers libvulkan1")
        })?;
    let info = adapter.get_info();
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
        .map_err(|e| format!("{}: no device: {e}", info.name))?;
    Ok(Gpu { device, queue, name: format!("{} ({:?})", info.name, info.backend) })
}

/// Runs the pass built from `source` over `input`; returns radiance and lobes.
fn run(
    gpu: &Gpu,
    source: wgpu::ShaderSource<'static>,
    input: &[GSample],
    frame: Frame,
) -> Result<(Vec<[f32; 4]>, Vec<GgxLobe>), String> {
    let device = &gpu.device;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor { label: Some("consumer"), source });
    let storage = |read_only| wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Storage { read_only },
        has_dynamic_offset: false,
        min_binding_size: None,
    };
    let entry =
        |binding, ty| wgpu::BindGroupLayoutEntry { binding, visibility: wgpu::ShaderStages::COMPUTE, ty, count: None };
    let uniform = wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Uniform,
        has_dynamic_offset: false,
        min_binding_size: None,
    };
    let scene_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("scene"),
        entries: &[entry(0, uniform), entry(1, storage(true))],
    });
    let out_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("outputs"),
        entries: &[entry(0, storage(false)), entry(1, storage(false))],
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("consumer"),
        bind_group_layouts: &[Some(&scene_layout), Some(&out_layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("consumer"),
        layout: Some(&layout),
        module: &module,
        entry_point: Some("shade"),
        compilation_options: Default::default(),
        cache: None,
    });
    let buffer = |label, contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
    };
    let frame_buf = buffer("frame", bytemuck::bytes_of(&frame), wgpu::BufferUsages::UNIFORM);
    let sample_buf = buffer("samples", bytemuck::cast_slice(input), wgpu::BufferUsages::STORAGE);
    let out_usage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC;
    let radiance_buf = buffer("radiance", &vec![0u8; input.len() * 16], out_usage);
    let lobe_buf = buffer("lobes", &vec![0u8; input.len() * size_of::<GgxLobe>()], out_usage);
    let group = |layout, a: &wgpu::Buffer, b: &wgpu::Buffer| {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: a.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: b.as_entire_binding() },
            ],
        })
    };
    let scene = group(&scene_layout, &frame_buf, &sample_buf);
    let outputs = group(&out_layout, &radiance_buf, &lobe_buf);
    let read_size = radiance_buf.size() + lobe_buf.size();
    let read = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("read"),
        size: read_size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut enc = device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &scene, &[]);
        pass.set_bind_group(1, &outputs, &[]);
        pass.dispatch_workgroups((input.len() as u32).div_ceil(64), 1, 1);
    }
    enc.copy_buffer_to_buffer(&radiance_buf, 0, &read, 0, radiance_buf.size());
    enc.copy_buffer_to_buffer(&lobe_buf, 0, &read, radiance_buf.size(), lobe_buf.size());
    gpu.queue.submit([enc.finish()]);
    let slice = read.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| format!("poll: {e}"))?;
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(format!("wgpu: {e}"));
    }
    let data = slice.get_mapped_range().map_err(|e| format!("map: {e}"))?;
    let (r, l) = data.split_at(radiance_buf.size() as usize);
    Ok((bytemuck::pod_collect_to_vec(r), bytemuck::pod_collect_to_vec(l)))
}

fn main() {
    let gpu = open().unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2);
    });
    println!("device: {}", gpu.name);
    let input = samples(4096);
    let (view, light) = (Vec3::new(0.3, -0.2, 1.0).normalize(), Vec3::new(-0.4, 0.5, 1.0).normalize());
    let frame =
        Frame { view: view.extend(0.0).into(), light: light.extend(0.0).into(), count: [input.len() as u32, 0, 0, 0] };
    let mut failed = false;
    for dialect in Dialect::ALL {
        let source = shader(dialect).unwrap_or_else(|e| {
            eprintln!("error: {dialect}: {e}");
            std::process::exit(2);
        });
        let (radiance, lobes) = run(&gpu, source, &input, frame).unwrap_or_else(|e| {
            eprintln!("error: {dialect}: {e}");
            std::process::exit(2);
        });
        let (mut worst, mut exact, mut bad) = (0.0f64, 0usize, 0usize);
        for (i, s) in input.iter().enumerate() {
            let dc = diffuse_color(s.base_color, s.metallic);
            let sc = specular_color(s.base_color, s.metallic, s.specular);
            let want = standard_shading(dc, sc, s.a2_widened, s.normal, view, light);
            let lobe = agaa_math::aggregate::aggregate_lobe_toksvig(s.normal * 0.75, s.a2_widened);
            let flat = |v: Vec3| v.to_array().map(f64::from);
            let shade_row: Vec<f64> = [flat(dc), flat(sc)]
                .concat()
                .into_iter()
                .chain([s.a2_widened as f64])
                .chain([flat(s.normal), flat(view), flat(light)].concat())
                .collect();
            let lobe_row: Vec<f64> = flat(s.normal * 0.75).into_iter().chain([s.a2_widened as f64]).collect();
            let (shade_ok, lobe_ok) =
                (allowed("standard_shading", &shade_row), allowed("aggregate_lobe_toksvig", &lobe_row));
            let pairs = [
                (radiance[i][0], want.x, shade_ok[0]),
                (radiance[i][1], want.y, shade_ok[1]),
                (radiance[i][2], want.z, shade_ok[2]),
                (lobes[i].normal.x, lobe.normal.x, lobe_ok[0]),
                (lobes[i].normal.y, lobe.normal.y, lobe_ok[1]),
                (lobes[i].normal.z, lobe.normal.z, lobe_ok[2]),
                (lobes[i].a2_iso, lobe.a2_iso, lobe_ok[3]),
            ];
            let mut all_exact = true;
            for (got, want, allowed) in pairs {
                let d = ulp_distance(got as f64, want as f64);
                worst = worst.max(d);
                all_exact &= got.to_bits() == want.to_bits();
                if (got as f64 - want as f64).abs() > allowed {
                    bad += 1;
                    if bad <= 3 {
                        eprintln!(
                            "{dialect}: sample {i}: GPU {got:e}, Rust {want:e} ({d:.1} ULP, allowed {allowed:e})"
                        );
                    }
                }
            }
            exact += all_exact as usize;
        }
        println!(
            "{dialect:9} {} samples: {exact} bit-identical to Rust, worst {worst:.1} ULP, {bad} beyond the registry's bounds",
            input.len()
        );
        failed |= bad > 0;
    }
    if failed {
        std::process::exit(1);
    }
}
