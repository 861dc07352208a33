//! The per-sample ALU work of the lighting pass's decode and clustering,
//! measured alone: each library function evaluated many times per
//! invocation on inputs built in registers, so no case pays a storage
//! load or store (the kernel table's cases do, which makes them a measure
//! of the harness's traffic, not of the function). A baseline kernel
//! builds and sums the same inputs without the function, and its time is
//! taken off.

use crate::gpu::Gpu;
use agaa_wgpu::{Error, wgpu};

/// Invocations per dispatch: 4096 workgroups of [`WORKGROUP`].
const INVOCATIONS: u32 = 1 << 18;

/// Invocations per workgroup of every ALU kernel.
const WORKGROUP: u32 = 64;

/// Evaluations per invocation of the timed dispatch; the other runs one,
/// and the difference over `ALU_REPEATS − 1` evaluations is the figure, so
/// a dispatch's fixed cost (submission, launch, the store) cancels.
pub const ALU_REPEATS: u32 = 513;

/// The kernels' shared functions: iteration `k`'s inputs, built from the
/// invocation and `k` so that none is hoisted out of the loop.
const ALU_INPUTS: &str = "
override REPEATS: u32 = 1u;
@group(0) @binding(0) var<storage, read_write> alu_out: array<f32>;

fn alu_texels(id: u32, k: u32) -> array<vec4<u32>, 2> {
    let w = (id * 2654435761u) ^ (k * 40503u);
    return array<vec4<u32>, 2>(vec4<u32>(0x3f800000u | (w & 0x7fffffu), w, w ^ 0x9e3779b9u, w + k), vec4<u32>(~w, w >> 3u, w << 5u, k));
}

fn alu_distance_inputs(id: u32, k: u32) -> vec4<f32> {
    return vec4<f32>(f32(id) * 1.0e-6, f32(k) * 1.0e-3, 1.0, 0.5);
}

// Four values in [0.01, 1): the variants' α², cosines, x and lobe inputs.
fn alu_unit_inputs(id: u32, k: u32) -> vec4<f32> {
    let w = vec4<f32>(f32(id), f32(k), f32(id ^ k), f32(id + k));
    return 0.01 + 0.99 * fract(w * vec4<f32>(0.618034, 0.754878, 0.569840, 0.873580));
}
";

/// The ALU kernels: name, the loop body's statements (on `t`, a sample's
/// two texels, or `x`, four distance inputs) and the value it adds to the
/// invocation's sum, so that nothing is dead. The two baselines come first
/// and sum their inputs alone; `alu_decode` sums the fields the aggregation
/// reads from the decode (the material's unorm fields: the compiler drops
/// the rest, as it does in the pass).
pub const ALU_KERNELS: [(&str, &str, &str); 12] = [
    (
        "alu_none_texels",
        "let t = alu_texels(id.x, k);",
        "f32(t[0].x ^ t[0].y ^ t[0].z ^ t[0].w ^ t[1].x ^ t[1].y ^ t[1].z ^ t[1].w)",
    ),
    ("alu_none_distance", "let x = alu_distance_inputs(id.x, k);", "x.x + x.y + x.w"),
    (
        "alu_load",
        "let t = alu_texels(id.x, k); let n = agaa_gbuffer_normal(t[0]);",
        "agaa_gbuffer_depth(t[0]) + n.x + n.y + n.z + agaa_gbuffer_a2_widened(t[0]) \
         + f32(agaa_gbuffer_shading_model(t[1]) ^ agaa_gbuffer_emissive_bits(t[1]))",
    ),
    (
        "alu_decode",
        "let t = alu_texels(id.x, k); let s = agaa_gbuffer_decode(t[0], t[1]);",
        "dot(s.base_color, vec3<f32>(1.0)) + s.metallic + s.specular + s.shadow",
    ),
    (
        "alu_distance",
        "let x = alu_distance_inputs(id.x, k);",
        "agaa_cluster_distance(0u, x.z + x.x, vec3<f32>(x.x, x.y, x.z), 0u, x.z + x.y, vec3<f32>(x.y, x.w, x.z))",
    ),
    // The faster variants and the exact functions they replace (the kernel
    // table's pairs), on `u`, four values in [0.01, 1), after their baseline.
    // Each adds the inputs its function does not take, so that it builds
    // all four, as the baseline does (the compiler drops an unused one).
    // The SGGX matrix is not a lobe's: the Mesa targets have no branches, so
    // the time does not depend on the values.
    ("alu_none_unit", "let u = alu_unit_inputs(id.x, k);", "u.x + u.y + u.z + u.w"),
    ("alu_vis_smith", "let u = alu_unit_inputs(id.x, k);", "agaa_vis_smith(u.x, u.y, u.z) + u.w"),
    (
        "alu_vis_smith_joint_approx",
        "let u = alu_unit_inputs(id.x, k);",
        "agaa_vis_smith_joint_approx(u.x, u.y, u.z) + u.w",
    ),
    ("alu_pow5", "let u = alu_unit_inputs(id.x, k);", "agaa_pow5(u.x) + u.y + u.z + u.w"),
    ("alu_pow_builtin", "let u = alu_unit_inputs(id.x, k);", "pow(u.x, 5.0) + u.y + u.z + u.w"),
    (
        "alu_lobe_sggx",
        "let u = alu_unit_inputs(id.x, k); let l = agaa_aggregate_lobe_sggx(AgaaSggx(u.xyz, u.wxy), u.xyz, u.w);",
        "l.a2_iso + l.normal.x + l.normal.y + l.normal.z",
    ),
    (
        "alu_lobe_toksvig",
        "let u = alu_unit_inputs(id.x, k); let l = agaa_aggregate_lobe_toksvig(u.xyz, u.w);",
        "l.a2_iso + l.normal.x + l.normal.y + l.normal.z",
    ),
];

/// The [`ALU_KERNELS`] that price a faster variant or the exact function it
/// replaces (after the `alu_none_unit` baseline), in their order.
pub const ALU_VARIANTS: [&str; 6] =
    ["alu_vis_smith", "alu_vis_smith_joint_approx", "alu_pow5", "alu_pow_builtin", "alu_lobe_sggx", "alu_lobe_toksvig"];

/// The library with the ALU kernels, each `REPEATS` evaluations per
/// invocation of its [`ALU_KERNELS`] body.
pub fn alu_source() -> agaa_wgsl::Composed {
    let mut src = ALU_INPUTS.to_string();
    for (name, body, value) in ALU_KERNELS {
        src.push_str(&format!(
            "\n@compute @workgroup_size({WORKGROUP})\nfn {name}(@builtin(global_invocation_id) id: vec3<u32>) {{\n    \
             var acc = 0.0;\n    for (var k = 0u; k < REPEATS; k++) {{\n        {body}\n        acc += {value};\n    }}\n    \
             alu_out[id.x] = acc;\n}}\n"
        ));
    }
    agaa_wgsl::library().with("alu.wgsl", &src)
}

/// Nanoseconds of device time per evaluation of each function (the
/// device's whole width working: on a CPU driver, all its cores' lanes),
/// the baseline taken off.
#[derive(Debug, Clone, Default)]
pub struct Alu {
    /// A sample's fields as the clustering's load reads them
    /// (`gbuffer_depth`, `_normal`, `_a2_widened`, `_shading_model`,
    /// `_emissive_bits`).
    pub load_ns: f64,
    /// `gbuffer_decode` as the aggregation uses it: the material's base
    /// colour, metallic, specular and shadow.
    pub decode_ns: f64,
    /// One `cluster_distance`.
    pub distance_ns: f64,
    /// Each of [`ALU_VARIANTS`], by kernel name.
    pub variants: Vec<(&'static str, f64)>,
}

impl Alu {
    /// ns per evaluation of the [`ALU_VARIANTS`] kernel `name`.
    pub fn variant_ns(&self, name: &str) -> Option<f64> {
        self.variants.iter().find(|v| v.0 == name).map(|v| v.1)
    }
}

/// Measures [`Alu`] on `gpu`: each kernel at 1 and [`ALU_REPEATS`]
/// evaluations, `runs` times after a warm-up, the fastest of each (noise
/// only adds to a dispatch that does fixed work), by the wall
/// clock from submission to completion (lavapipe's timestamps read short;
/// see `harness.rs`).
pub fn measure_alu(gpu: &Gpu, runs: u32) -> Result<Alu, Error> {
    let device = &gpu.device;
    let source = alu_source();
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("alu"),
        source: wgpu::ShaderSource::Wgsl(source.source().into()),
    });
    let out = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("alu out"),
        size: INVOCATIONS as u64 * 4,
        usage: wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    // ns per dispatch of `entry` at `repeats` evaluations, the fastest run.
    let ns = |entry: &str, repeats: u32| -> Result<f64, Error> {
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(entry),
            layout: None,
            module: &module,
            entry_point: Some(entry),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &[("REPEATS", repeats as f64)],
                ..Default::default()
            },
            cache: None,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(entry),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: out.as_entire_binding() }],
        });
        let ms = super::timings::after_warm_up(runs, || {
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = encoder.begin_compute_pass(&Default::default());
                pass.set_pipeline(&pipeline);
                pass.set_bind_group(0, &group, &[]);
                pass.dispatch_workgroups(INVOCATIONS / WORKGROUP, 1, 1);
            }
            gpu.submit_timed(encoder)
                .map_err(|e| Error::Device { what: "the ALU kernels".into(), message: e.to_string() })
        })?;
        Ok(ms.into_iter().fold(f64::INFINITY, f64::min) * 1.0e6)
    };
    // ns per evaluation: the difference of the two dispatches over the
    // evaluations it adds.
    let per = |entry: &str| -> Result<f64, Error> {
        Ok((ns(entry, ALU_REPEATS)? - ns(entry, 1)?) / ((ALU_REPEATS - 1) as f64 * INVOCATIONS as f64))
    };
    let [texels, inputs, load, decode, distance, unit, ..] = ALU_KERNELS.map(|k| k.0);
    let (texels, inputs, unit) = (per(texels)?, per(inputs)?, per(unit)?);
    Ok(Alu {
        load_ns: per(load)? - texels,
        decode_ns: per(decode)? - texels,
        distance_ns: per(distance)? - inputs,
        variants: ALU_VARIANTS.iter().map(|&v| Ok((v, per(v)? - unit))).collect::<Result<_, Error>>()?,
    })
}

/// `cluster_distance` evaluations per sample in a pixel of one shading
/// model: each of the two farthest-point sweeps, and one reference's
/// distances, which serve both the assignment to the second seed and the
/// several-model split's third-model join (`light_assign_clusters`), whose
/// loop the Mesa targets run at least once for every pixel (they run both
/// sides of every branch, and a loop until its last lane is done).
pub const DISTANCES_PER_SAMPLE: u32 = 3;
