//! The G-buffer fill against its analytic twin, on every GPU target: every
//! sample of a 160×90, 4× G-buffer against the ray-cast sample at the same
//! position, disagreements classified by cause and bounded; the sample
//! layout read back bit for bit; pre-filtering switches.

use agaa_bench::pipeline::gbuffer::GBufferFill;
use agaa_bench::scene::Scene;
use agaa_bench::scene::agreement::{A2_TOL, compare};
use agaa_bench::scene::raycast::Prefilter;
use agaa_math::gbuffer::{GSample, GTexels, gbuffer_decode, gbuffer_encode};
use agaa_tests::gpu_harnesses;
use agaa_wgpu::standard_pattern;
use agaa_wgpu::{GBuffer, GBufferData};
use glam::Vec2;

const W: u32 = 160;
const H: u32 = 90;

/// Fills `n` layers with `prefilter` over an `n`-sample footprint; returns
/// the read-back and the offsets (compare with the same footprint).
fn fill(h: &agaa_bench::Harness, scene: &Scene, n: u32, prefilter: Prefilter) -> (GBufferData, Vec<Vec2>) {
    let gpu = h.gpu();
    let prefilter = prefilter.for_samples(n);
    let offsets = standard_pattern(n).unwrap();
    let fill = GBufferFill::new(gpu, scene).unwrap_or_else(|e| panic!("{}: {e}", gpu.target));
    let gb = GBuffer::new(&gpu.device, W, H, n).unwrap();
    fill.fill(gpu, &gb, &offsets, prefilter).unwrap();
    (gb.read_back(&gpu.device, &gpu.queue).unwrap(), offsets)
}

#[test]
fn the_fill_agrees_with_the_ray_caster() {
    let scene = Scene::default_scene(64, agaa_bench::scene::DEFAULT_SEED);
    for h in gpu_harnesses() {
        let (data, offsets) = fill(&h, &scene, 4, Prefilter::TALK);
        let a = compare(&scene, &data, &offsets, Prefilter::TALK.for_samples(4));
        eprintln!("{}: {}", h.gpu().target, a.summary());
        assert_eq!(a.samples, (W * H * 4) as usize);
        assert!(a.geometry_share() >= 0.99, "{}: {}", h.gpu().target, a.summary());
        assert_eq!(a.count("unexplained"), 0, "{}: {}", h.gpu().target, a.summary());
        // Each explained cause stays small: edges and tessellation are
        // coverage of thin objects, shadow edges the PCF penumbra.
        let share = |c: &str| a.count(c) as f64 / a.samples as f64;
        assert!(
            share("edge") <= 0.002 && share("tessellation") <= 0.005 && share("silhouette") <= 0.005,
            "{}",
            a.summary()
        );
        assert!(share("shadow edge") <= 0.01, "{}", a.summary());
        assert!(a.agree as f64 >= 0.98 * a.samples as f64, "{}", a.summary());
        // Toksvig on the door is compared on its smooth quads.
        assert!(a.a2_compared > a.samples / 2 && a.a2_worst <= A2_TOL, "{}", a.summary());
    }
}

/// Kaplanyan's filter where the surface is smooth at the pixel scale: a
/// 1.5 m drum, where the GPU's helper-lane derivatives of facet normals and
/// the exact curvature agree to first order.
#[test]
fn kaplanyan_agrees_on_smooth_curvature() {
    let scene = Scene::curvature_probe(1);
    let drum = scene.object("drum").unwrap() as u32;
    for h in gpu_harnesses() {
        let (data, offsets) = fill(&h, &scene, 4, Prefilter::TALK);
        let a = compare(&scene, &data, &offsets, Prefilter::TALK.for_samples(4));
        eprintln!("{}: {}", h.gpu().target, a.summary());
        assert_eq!(a.count("unexplained"), 0, "{}", a.summary());
        assert!(a.a2_worst <= A2_TOL, "{}", a.summary());
        // The filter did something: the drum's α² exceeds its material's R⁴.
        let r4 = 0.1f32.powi(4);
        let widened =
            data.samples.iter().zip(&data.objects).filter(|(s, o)| **o == drum && s.a2_widened > 2.0 * r4).count();
        assert!(widened > 1000, "{widened} drum samples widened");
    }
}

#[test]
fn prefiltering_off_leaves_the_material_roughness() {
    let scene = Scene::default_scene(0, agaa_bench::scene::DEFAULT_SEED);
    for h in gpu_harnesses() {
        let (off, offsets) = fill(&h, &scene, 1, Prefilter::OFF);
        let a = compare(&scene, &off, &offsets, Prefilter::OFF.for_samples(1));
        assert_eq!(a.count("unexplained"), 0, "{}", a.summary());
        for (s, &o) in off.samples.iter().zip(&off.objects) {
            if let Some(obj) = scene.objects.get(o as usize) {
                let r = obj.material.roughness;
                let r2 = r * r;
                assert_eq!(s.a2_widened, agaa_math::brdf::clamp_a2(r2 * r2), "{}", obj.name);
            }
        }
        let (on, _) = fill(&h, &scene, 1, Prefilter::TALK);
        let door = scene.object("door").unwrap() as u32;
        let pipe = scene.object("pipe").unwrap() as u32;
        for (object, what) in [(door, "Toksvig"), (pipe, "Kaplanyan")] {
            let wider = on
                .samples
                .iter()
                .zip(&off.samples)
                .zip(&on.objects)
                .filter(|((a, b), o)| **o == object && a.a2_widened > b.a2_widened)
                .count();
            assert!(wider > 10, "{what} widened {wider} samples of {}", scene.objects[object as usize].name);
        }
    }
}

/// Field values of a sample in declaration order, as bits.
fn fields(s: &GSample) -> [u32; 16] {
    let f = |x: f32| x.to_bits();
    [
        f(s.normal.x),
        f(s.normal.y),
        f(s.normal.z),
        f(s.depth),
        f(s.base_color.x),
        f(s.base_color.y),
        f(s.base_color.z),
        f(s.metallic),
        f(s.emissive.x),
        f(s.emissive.y),
        f(s.emissive.z),
        f(s.specular),
        f(s.a2_widened),
        f(s.shadow),
        s.shading_model,
        0,
    ]
}

fn probe_samples() -> Vec<GSample> {
    (0..256)
        .map(|i| {
            let t = i as f32 / 255.0;
            GSample::new(Vec2::new(t * 2.0 - 1.0, 0.3).extend(0.5).normalize(), 0.1 + 40.0 * t, 1.0e-4 + t * t, i % 3)
                .with_material(glam::Vec3::new(t, 1.0 - t, 0.5), t, 0.5)
                .with_emissive(glam::Vec3::new(100.0 * t, 0.0, 1.0e-3))
                .with_shadow(1.0 - t)
        })
        .collect()
}

/// The sample struct's layout, both ways: Rust `GSample`s read by WGSL as
/// `array<AgaaGSample>` and written out field by field, and WGSL structs
/// built from field words read back as Rust `GSample`s, bit for bit.
#[test]
fn samples_cross_the_bus_bit_for_bit() {
    let samples = probe_samples();
    let words: Vec<[u32; 16]> = samples.iter().map(fields).collect();
    let read = "
@group(0) @binding(0) var<storage, read> samples: array<AgaaGSample>;
@group(0) @binding(1) var<storage, read_write> words: array<u32>;
@compute @workgroup_size(64)
fn read_fields(@builtin(global_invocation_id) id: vec3<u32>) {
    let s = samples[id.x];
    let f = array<u32, 16>(
        bitcast<u32>(s.normal.x), bitcast<u32>(s.normal.y), bitcast<u32>(s.normal.z), bitcast<u32>(s.depth),
        bitcast<u32>(s.base_color.x), bitcast<u32>(s.base_color.y), bitcast<u32>(s.base_color.z), bitcast<u32>(s.metallic),
        bitcast<u32>(s.emissive.x), bitcast<u32>(s.emissive.y), bitcast<u32>(s.emissive.z), bitcast<u32>(s.specular),
        bitcast<u32>(s.a2_widened), bitcast<u32>(s.shadow), s.shading_model, s._pad);
    for (var k = 0u; k < 16u; k++) {
        words[id.x * 16u + k] = f[k];
    }
}
";
    let write = "
@group(0) @binding(0) var<storage, read> words: array<u32>;
@group(0) @binding(1) var<storage, read_write> samples: array<AgaaGSample>;
@compute @workgroup_size(64)
fn write_fields(@builtin(global_invocation_id) id: vec3<u32>) {
    let b = id.x * 16u;
    samples[id.x] = AgaaGSample(
        vec3<f32>(bitcast<f32>(words[b]), bitcast<f32>(words[b + 1u]), bitcast<f32>(words[b + 2u])), bitcast<f32>(words[b + 3u]),
        vec3<f32>(bitcast<f32>(words[b + 4u]), bitcast<f32>(words[b + 5u]), bitcast<f32>(words[b + 6u])), bitcast<f32>(words[b + 7u]),
        vec3<f32>(bitcast<f32>(words[b + 8u]), bitcast<f32>(words[b + 9u]), bitcast<f32>(words[b + 10u])), bitcast<f32>(words[b + 11u]),
        bitcast<f32>(words[b + 12u]), bitcast<f32>(words[b + 13u]), words[b + 14u], words[b + 15u]);
}
";
    let library = || agaa_wgsl::compose(&[agaa_wgsl::Module::Gbuffer]);
    let n = samples.len() as u32;
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let out = agaa_bench::pipeline::run_compute_once(
            gpu,
            &library().with("read_fields.wgsl", read),
            "read_fields",
            bytemuck::cast_slice(&samples),
            words.len() * 64,
            n,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", gpu.target));
        let got: Vec<[u32; 16]> = bytemuck::pod_collect_to_vec(&out);
        assert_eq!(got, words, "{}: WGSL reads the Rust layout", gpu.target);
        let out = agaa_bench::pipeline::run_compute_once(
            gpu,
            &library().with("write_fields.wgsl", write),
            "write_fields",
            bytemuck::cast_slice(&words),
            samples.len() * 64,
            n,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", gpu.target));
        let got: Vec<GSample> = bytemuck::pod_collect_to_vec(&out);
        assert_eq!(got, samples, "{}: Rust reads the WGSL layout", gpu.target);
        assert_eq!(bytemuck::cast_slice::<GSample, u8>(&got), bytemuck::cast_slice::<GSample, u8>(&samples));
    }
}

/// The texels the fill writes decode on the GPU as in Rust: every field bit
/// for bit but the normal, whose normalization may round differently
/// (within `oct_decode`'s registry bound).
#[test]
fn texels_decode_alike_on_both_sides() {
    let texels: Vec<GTexels> = probe_samples().iter().enumerate().map(|(i, s)| gbuffer_encode(*s, i as u32)).collect();
    let want: Vec<GSample> = texels.iter().map(|t| gbuffer_decode(t.surface, t.material)).collect();
    let pass = "
@group(0) @binding(0) var<storage, read> texels: array<AgaaGTexels>;
@group(0) @binding(1) var<storage, read_write> decoded: array<AgaaGSample>;
@compute @workgroup_size(64)
fn decode_all(@builtin(global_invocation_id) id: vec3<u32>) {
    let t = texels[id.x];
    decoded[id.x] = agaa_gbuffer_decode(t.surface, t.material);
}
";
    let composed = agaa_wgsl::compose(&[agaa_wgsl::Module::Gbuffer]).with("decode_probe.wgsl", pass);
    let bound = agaa_math::registry::find("oct_decode").unwrap().bound;
    for h in gpu_harnesses() {
        let out = agaa_bench::pipeline::run_compute_once(
            h.gpu(),
            &composed,
            "decode_all",
            bytemuck::cast_slice(&texels),
            want.len() * 64,
            want.len() as u32,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", h.gpu().target));
        let got: Vec<GSample> = bytemuck::pod_collect_to_vec(&out);
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            let (fg, fw) = (fields(g), fields(w));
            assert_eq!(fg[3..], fw[3..], "{}: sample {i}", h.gpu().target);
            for k in 0..3 {
                let (a, b) = (g.normal[k] as f64, w.normal[k] as f64);
                // The GPU's expectation for oct_decode against the Rust result,
                // or off Mesa both bounds (the triangle through f64).
                let u = agaa_math::registry::ulp_distance(a, b);
                let ok = match agaa_bench::expect::expected("oct_decode", h.gpu().target, &h.gpu().info.name) {
                    Some(x) => x.admits(u, f64::INFINITY),
                    None => u <= bound.gpu_ulp + bound.cpu_ulp,
                };
                assert!(ok, "{}: sample {i} normal {k}: {a} vs {b}", h.gpu().target);
            }
        }
    }
}

/// A fill pass that draws nothing leaves every sample of each layer as its
/// backdrop: `layer_attachments` clears layer `i` to `backdrop_clear` of
/// its own sample, which reads back as the CPU's round trip of it.
#[test]
fn a_layer_cleared_to_a_backdrop_reads_back_as_it() {
    use agaa_wgpu::{backdrop_clear, wgpu};
    let backdrops = [
        GSample::new(glam::Vec3::Z, 99.0, 1.0, 2).with_emissive(glam::Vec3::new(0.3, 0.45, 0.8)),
        GSample::new(glam::Vec3::new(0.6, 0.0, -0.8), 0.5, 1.0e-4, 1).with_material(glam::Vec3::splat(0.25), 1.0, 0.5),
    ];
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let gb = GBuffer::new(&gpu.device, 5, 3, 2).unwrap();
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        for (i, s) in backdrops.iter().enumerate() {
            let attachments = gb.layer_attachments(i as u32, backdrop_clear(*s, 7 + i as u32)).unwrap();
            drop(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                color_attachments: &attachments,
                ..Default::default()
            }));
        }
        gpu.queue.submit([encoder.finish()]);
        let data = gb.read_back(&gpu.device, &gpu.queue).unwrap();
        for (i, s) in backdrops.iter().enumerate() {
            let t = gbuffer_encode(*s, 7 + i as u32);
            let want = (gbuffer_decode(t.surface, t.material), 7 + i as u32);
            for p in 0..15 {
                let got = (data.samples[p * 2 + i], data.objects[p * 2 + i]);
                assert_eq!(got, want, "{}: layer {i}, pixel {p}", gpu.target);
            }
        }
        let past = gb.layer_attachments(2, backdrop_clear(backdrops[0], 0)).map(|_| ()).unwrap_err();
        assert!(past.is_bad_input() && past.to_string().contains("layer 2"), "{past}");
        // One sample: its textures' second layer (MIN_LAYERS) is no layer to fill.
        let one = GBuffer::new(&gpu.device, 5, 3, 1).unwrap();
        assert!(one.layer_attachments(0, backdrop_clear(backdrops[0], 0)).is_ok());
        assert!(one.layer_attachments(1, backdrop_clear(backdrops[0], 0)).map(|_| ()).unwrap_err().is_bad_input());
    }
}
