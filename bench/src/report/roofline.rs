//! Each shading pass against the bytes it must move: the bytes a pass
//! reads and writes per frame, counted from the layouts the library
//! allocates (the G-buffer's [`BYTES_PER_SAMPLE`], [`Mode::allocation`]'s
//! per-pixel buffers, the resolved image), over the adapter's own copy
//! bandwidth, measured in the same run: a plain storage-to-storage copy
//! kernel and `copy_buffer_to_buffer`. A pass's time over that floor says
//! how far it is from what the device can move; lighting is ALU work on
//! top of it, so the unlit pass is beside it.
//!
//! The bytes are compulsory traffic: each texel and each output once.
//! A pass that loads a texel twice (AGAA's aggregation reloads each
//! sample's material texel, which the clustering read for its model)
//! counts it once: a second load that misses the
//! caches is the pass's cost above the floor, not the floor.

use super::timings::{Timings, after_warm_up, quartiles};
use crate::gpu::Gpu;
use agaa_wgpu::{BYTES_PER_SAMPLE, Error, Mode, Output, wgpu};

/// Bytes per pixel of the resolved image: one `vec4<f32>`.
pub const RESOLVED_BYTES: u64 = 16;

/// The size of each copy: 64 MiB, past the caches of the CPUs Mesa runs on
/// and of most GPUs' last level, so the copy measures memory, not cache.
pub const COPY_BYTES: u64 = 64 << 20;

/// Invocations per workgroup of the copy kernel (its `GROUP`).
const COPY_WORKGROUP: u32 = 256;

/// The 16-byte words each invocation of the copy kernel moves, tried in
/// turn: one word each is 16384 workgroups for 64 MiB, whose dispatch
/// overhead llvmpipe pays per workgroup; more words amortize it, as a pass
/// that handles a pixel's N samples does.
pub const COPY_WORDS: [u32; 4] = [1, 4, 16, 64];

/// The copy kernel: `WORDS` 16-byte words per invocation, each a stride of
/// the whole grid apart, so a workgroup's invocations touch adjacent words.
const COPY_KERNEL: &str = "
override WORDS: u32 = 1u;
override GROUP: u32 = 64u;
@group(0) @binding(0) var<storage, read> src: array<vec4<u32>>;
@group(0) @binding(1) var<storage, read_write> dst: array<vec4<u32>>;
@compute @workgroup_size(GROUP)
fn main(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let stride = groups.x * GROUP;
    for (var k = 0u; k < WORDS; k++) {
        dst[id.x + k * stride] = src[id.x + k * stride];
    }
}
";

/// The adapter's measured copy bandwidth, bytes moved (read plus written)
/// per second, median of the runs, each timed by the wall clock around its
/// submission and completion (an upper bound on its time: the submission's
/// overhead is in it).
#[derive(Debug, Clone)]
pub struct Bandwidth {
    /// The storage-to-storage copy kernel, its fastest of [`COPY_WORDS`].
    pub kernel: f64,
    /// The words per invocation that gave it.
    pub kernel_words: u32,
    /// Every [`COPY_WORDS`] and its bandwidth.
    pub kernels: Vec<(u32, f64)>,
    /// `copy_buffer_to_buffer`.
    pub copy: f64,
}

/// Measures [`Bandwidth`] over [`COPY_BYTES`], `runs` times after a warm-up.
pub fn measure_bandwidth(gpu: &Gpu, runs: u32) -> Result<Bandwidth, Error> {
    let device = &gpu.device;
    let buffer = |label, usage| {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: COPY_BYTES,
            usage,
            mapped_at_creation: false,
        })
    };
    let src = buffer("roofline source", wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC);
    let dst = buffer("roofline destination", wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("roofline copy"),
        source: wgpu::ShaderSource::Wgsl(COPY_KERNEL.into()),
    });
    let pipeline = |words: u32| {
        device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("roofline copy"),
            layout: None,
            module: &module,
            entry_point: Some("main"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &[("WORDS", words as f64), ("GROUP", COPY_WORKGROUP as f64)],
                ..Default::default()
            },
            cache: None,
        })
    };
    // The wall clock around one submission and its completion, both ways:
    // lavapipe's timestamps read short (the kernel's read 1000× the
    // memory's speed), and a copy has no timestamps outside a pass.
    let timed = |record: &dyn Fn(&mut wgpu::CommandEncoder)| -> Result<f64, Error> {
        let mut encoder = device.create_command_encoder(&Default::default());
        record(&mut encoder);
        gpu.submit_timed(encoder)
            .map_err(|e| Error::Device { what: "the roofline's copy".into(), message: e.to_string() })
    };
    let copy_all = |encoder: &mut wgpu::CommandEncoder| encoder.copy_buffer_to_buffer(&src, 0, &dst, 0, COPY_BYTES);
    let mut kernels = Vec::new();
    for words in COPY_WORDS {
        let pipeline = pipeline(words);
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("roofline copy"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: src.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: dst.as_entire_binding() },
            ],
        });
        let workgroups = (COPY_BYTES / 16).div_ceil(COPY_WORKGROUP as u64 * words as u64) as u32;
        let dispatch = |encoder: &mut wgpu::CommandEncoder| {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.dispatch_workgroups(workgroups, 1, 1);
        };
        kernels.push((words, after_warm_up(runs, || timed(&dispatch))?));
    }
    let copy = after_warm_up(runs, || timed(&copy_all))?;
    let rate = |v: Vec<f64>| 2.0 * COPY_BYTES as f64 / (quartiles(v)[0] * 1.0e-3);
    let kernel: Vec<(u32, f64)> = kernels.into_iter().map(|(w, ms)| (w, rate(ms))).collect();
    let best = kernel.iter().copied().fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    Ok(Bandwidth { kernel: best.1, kernel_words: best.0, kernels: kernel, copy: rate(copy) })
}

/// What one pass of a mode moves per frame at `pixels` pixels: bytes read
/// and bytes written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PassBytes {
    /// The pass, as its timestamps name it (`light`, `merge`, `resolve`).
    pub pass: &'static str,
    pub read: u64,
    pub written: u64,
}

/// The shading passes `mode` runs and the bytes each must move at `pixels`:
/// - `light` reads every sample's two texels and writes AGAA's metadata
///   and its output (the per-sample colors, the two aggregate colors, or
///   the resolved image);
/// - `merge` (the aggregates' output) reads the metadata, the two aggregate
///   colors and every sample's material texel (its emissive), and writes
///   the per-sample colors;
/// - `resolve` (unless the lighting pass resolved) reads the per-sample
///   colors and writes the resolved image.
pub fn pass_bytes(mode: Mode, pixels: u64) -> Vec<PassBytes> {
    let allocated = |name: &str| mode.allocation().iter().find(|(n, _)| *n == name).map_or(0, |(_, b)| *b as u64);
    let (metadata, aggregates, samples) =
        (allocated("metadata"), allocated("aggregate colors"), allocated("sample colors"));
    let gbuffer = mode.samples as u64 * BYTES_PER_SAMPLE as u64;
    let per_pixel = |pass, read, written| PassBytes { pass, read: read * pixels, written: written * pixels };
    match mode.output {
        Output::Samples => {
            vec![per_pixel("light", gbuffer, metadata + samples), per_pixel("resolve", samples, RESOLVED_BYTES)]
        }
        Output::Aggregates => vec![
            per_pixel("light", gbuffer, metadata + aggregates),
            per_pixel("merge", metadata + aggregates + gbuffer / 2, samples),
            per_pixel("resolve", samples, RESOLVED_BYTES),
        ],
        Output::Resolved => vec![per_pixel("light", gbuffer, metadata + RESOLVED_BYTES)],
    }
}

/// SSAA, the default AGAA and its aggregated twin at the headline counts,
/// with each output.
pub fn is_roofline_mode(mode: &Mode) -> bool {
    let (n, base) = (mode.samples, mode.with_output(Output::Samples));
    let default = super::default_agaa(n);
    super::HEADLINE_SAMPLES.contains(&n) && (base == Mode::ssaa(n) || base == default || base == default.aggregated())
}

/// The roofline's text and table for `rows` (name, mode, timings) at
/// `pixels` pixels against bandwidth `b`.
pub fn roofline_rows(b: &Bandwidth, pixels: u64, rows: &[(String, Mode, &Timings)]) -> String {
    let tried: Vec<String> = b.kernels.iter().map(|(w, r)| format!("{w}: {:.2}", r / 1.0e9)).collect();
    let mut s = format!(
        "The copy kernel moved {:.2} GB/s at its fastest, {} words of 16 B per invocation (GB/s by words: {}; read plus \
         written, {} MiB each way), `copy_buffer_to_buffer` {:.2} GB/s, each timed by the wall clock around its submission \
         and completion. A pass's *floor* is its bytes at the copy kernel's rate; *× floor* is its median time over that, \
         and *unlit × floor* the lighting pass's with its lighting compiled out.\n\n\
         | mode | pass | MB read | MB written | floor ms | ms | × floor | unlit × floor |\n\
         |---|---|---:|---:|---:|---:|---:|---:|\n",
        b.kernel / 1.0e9,
        b.kernel_words,
        tried.join(", "),
        COPY_BYTES >> 20,
        b.copy / 1.0e9
    );
    for (name, mode, t) in rows {
        for p in pass_bytes(*mode, pixels) {
            let floor = (p.read + p.written) as f64 / b.kernel * 1.0e3;
            let ms = t.pass_ms.get(p.pass).copied().unwrap_or(f64::NAN);
            let unlit = if p.pass == "light" { format!("{:.1}", t.unlit_ms / floor) } else { "-".into() };
            s.push_str(&format!(
                "| {name} | {} | {:.1} | {:.1} | {:.2} | {:.1} | {:.1} | {unlit} |\n",
                p.pass,
                p.read as f64 / 1.0e6,
                p.written as f64 / 1.0e6,
                floor,
                ms,
                ms / floor
            ));
        }
    }
    s
}
