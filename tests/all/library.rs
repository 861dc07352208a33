//! The renderer-facing API (`agaa_wgpu`) on a G-buffer the test writes
//! itself, into textures it owns: frames whose resolved colors follow in
//! closed form from the samples (emissive only, a wrapped-diffuse plane
//! facing the sun, the same wall lit by point lights where the camera puts
//! each sample), on every target and for every output; every mismatched
//! input an error that records nothing; a shader error as such.

use agaa_math::gbuffer::{GSample, gbuffer_encode};
use agaa_math::light::light_falloff;
use agaa_math::stages::WRAP;
use agaa_tests::gpu_harnesses;
use agaa_wgpu::Split;
use agaa_wgpu::wgpu;
use agaa_wgpu::{
    Agaa, Camera, Error, FrameInputs, GBUFFER_FORMAT, GBuffer, GpuLight, Lights, MAX_LIGHTS, Mode, Output, Outputs,
    Sun, Timestamps, Variant, meta_of, meta_words, read_buffer, shader_module, standard_pattern,
};
use glam::{Vec2, Vec3};

const W: u32 = 16;
const H: u32 = 8;
const N: u32 = 4;
/// Shading models (`agaa_math::stages`): wrapped diffuse, unlit.
const WRAPPED: u32 = 1;
const UNLIT: u32 = 2;

/// Karis' tone map, written out here: `c / (1 + max(c))`.
fn karis(c: Vec3) -> Vec3 {
    c / (1.0 + c.max_element())
}

/// A G-buffer in textures the test owns (only the usages a renderer's
/// fill-by-copy needs), every sample `sample(x, y, layer)`.
fn gbuffer(gpu: &agaa_bench::gpu::Gpu, sample: impl Fn(u32, u32, u32) -> GSample) -> GBuffer {
    let texture = |label| {
        gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d { width: W, height: H, depth_or_array_layers: N },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: GBUFFER_FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        })
    };
    let (surface, material) = (texture("test surface"), texture("test material"));
    let (mut s, mut m) = (Vec::new(), Vec::new());
    for l in 0..N {
        for y in 0..H {
            for x in 0..W {
                let t = gbuffer_encode(sample(x, y, l), 1);
                s.push(t.surface.to_array());
                m.push(t.material.to_array());
            }
        }
    }
    for (t, data) in [(&surface, &s), (&material, &m)] {
        gpu.queue.write_texture(
            t.as_image_copy(),
            bytemuck::cast_slice(data),
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(W * 16), rows_per_image: Some(H) },
            t.size(),
        );
    }
    GBuffer::from_textures(surface, material).expect("the test's textures are a G-buffer")
}

/// Renders `mode` from `gbuffer` lit by `lights` and returns the resolved RGB.
fn render(gpu: &agaa_bench::gpu::Gpu, gbuffer: &GBuffer, lights: &Lights, mode: Mode) -> Vec<Vec3> {
    let agaa = Agaa::new(&gpu.device).unwrap();
    let outputs = Outputs::new(&gpu.device, W, H, N, mode.output).unwrap();
    let offsets = standard_pattern(N).unwrap();
    let inputs = FrameInputs::new(gbuffer, lights, Camera::perspective(1.0, W, H), &offsets);
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    agaa.record(&gpu.device, &mut encoder, &inputs, &outputs, mode, None).unwrap();
    gpu.queue.submit([encoder.finish()]);
    outputs.read_resolved(&gpu.device, &gpu.queue).unwrap().iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect()
}

/// Every mode's writing of the resolved image, and SSAA's.
fn modes() -> Vec<Mode> {
    let agaa = Mode::default_agaa(N);
    let mut out = vec![Mode::ssaa(N), Mode::ssaa(N).with_output(Output::Resolved)];
    out.extend([agaa, agaa.aggregated().with_output(Output::Aggregates), agaa.with_output(Output::Resolved)]);
    out
}

fn assert_close(got: &[Vec3], want: impl Fn(u32, u32) -> Vec3, tol: f32, what: &str) {
    for y in 0..H {
        for x in 0..W {
            let (g, w) = (got[(y * W + x) as usize], want(x, y));
            assert!((g - w).abs().max_element() <= tol, "{what}: pixel ({x}, {y}): {g} against {w}");
        }
    }
}

#[test]
fn emissive_samples_resolve_to_the_mean_of_their_tone_mapped_emissive() {
    // Powers of two: exact in the G-buffer's f16 and the colors' R11G11B10F.
    let (e1, e2) = (Vec3::new(2.0, 1.0, 0.5), Vec3::new(0.25, 0.5, 1.0));
    // Left half: every sample e1; right half: two samples each (two
    // aggregates under AGAA, each sample keeping its own emissive).
    let emissive = |x: u32, l: u32| if x < W / 2 || l < 2 { e1 } else { e2 };
    let want = |x: u32, _y: u32| if x < W / 2 { karis(e1) } else { (karis(e1) + karis(e2)) * 0.5 };
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let g = gbuffer(gpu, |x, _, l| GSample::new(Vec3::Z, 5.0, 0.25, UNLIT).with_emissive(emissive(x, l)));
        let lights = Lights::new(&gpu.device);
        for mode in modes() {
            let got = render(gpu, &g, &lights, mode);
            assert_close(&got, want, 1.0e-6, &format!("{} {}", gpu.target, mode.name()));
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_wrapped_plane_facing_the_sun_resolves_to_its_tone_mapped_albedo() {
    // Wrapped diffuse (c/π) saturate((n·l + w)/(1 + w)) with n = l = +Z
    // (view space) is c/π per unit illuminance: under π it is c. The base
    // color is stored as 8-bit unorm: k/255 round-trips.
    let c = Vec3::new(204.0, 102.0, 51.0) / 255.0;
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let g = gbuffer(gpu, |_, _, _| GSample::new(Vec3::Z, 5.0, 0.25, WRAPPED).with_material(c, 0.0, 0.5));
        let mut lights = Lights::new(&gpu.device);
        let sun = Sun { direction: Vec3::Z, illuminance: Vec3::splat(core::f32::consts::PI) };
        lights.set(&gpu.queue, sun, &[]).unwrap();
        // The fused resolve: no R11G11B10F rounding between light and resolve.
        for mode in [Mode::ssaa(N), Mode::default_agaa(N)].map(|m| m.with_output(Output::Resolved)) {
            let got = render(gpu, &g, &lights, mode);
            assert_close(&got, |_, _| karis(c), 1.0e-6, &format!("{} {}", gpu.target, mode.name()));
        }
        // The unlit variant (the report's accounting of what a mode costs
        // before any light) scales the light by LIGHT_UNLIT_SCALE (7.9e-31):
        // the same plane, black to 1e-20 where it is lit to karis(c).
        let agaa = Agaa::new(&gpu.device).unwrap();
        let outputs = Outputs::new(&gpu.device, W, H, N, Output::Resolved).unwrap();
        let offsets = standard_pattern(N).unwrap();
        for mode in [Mode::ssaa(N), Mode::default_agaa(N)].map(|m| m.with_output(Output::Resolved)) {
            let inputs = FrameInputs {
                variant: Variant::UNLIT,
                ..FrameInputs::new(&g, &lights, Camera::perspective(1.0, W, H), &offsets)
            };
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            agaa.record(&gpu.device, &mut encoder, &inputs, &outputs, mode, None).unwrap();
            gpu.queue.submit([encoder.finish()]);
            let bytes = read_buffer(&gpu.device, &gpu.queue, outputs.resolved(), W as u64 * H as u64 * 16).unwrap();
            let got: Vec<Vec3> = bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&bytes)
                .iter()
                .map(|p| Vec3::new(p[0], p[1], p[2]))
                .collect();
            assert_close(&got, |_, _| Vec3::ZERO, 1.0e-20, &format!("{} {} unlit", gpu.target, mode.name()));
        }
        // Turned away from the sun past the wrap (n·l = −1): black.
        let g = gbuffer(gpu, |_, _, _| GSample::new(-Vec3::Z, 5.0, 0.25, WRAPPED).with_material(c, 0.0, 0.5));
        let got = render(gpu, &g, &lights, Mode::default_agaa(N).with_output(Output::Resolved));
        assert_close(&got, |_, _| Vec3::ZERO, 0.0, &format!("{} facing away", gpu.target));
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn only_the_always_split_parts_samples_a_third_of_a_unit_apart() {
    // Sample i at depth 4 (1 + 0.001 i), one normal: the farthest pair is
    // 0.3% apart, 0.3 units of cluster distance (a unit is 1% of depth).
    // The distance split (above 1 unit) and the lobe split (1% of depth
    // or half a lobe width) keep one aggregate; always splitting parts
    // them: some samples, not all, in the second (the metadata's mask).
    let mask_bits = (1u32 << N) - 1;
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let device = &gpu.device;
        let g = gbuffer(gpu, |_, _, i| GSample::new(Vec3::Z, 4.0 * (1.0 + 0.001 * i as f32), 0.25, WRAPPED));
        let lights = Lights::new(device);
        let agaa = Agaa::new(device).unwrap();
        let outputs = Outputs::new(device, W, H, N, Output::Samples).unwrap();
        let offsets = standard_pattern(N).unwrap();
        let inputs = FrameInputs::new(&g, &lights, Camera::perspective(1.0, W, H), &offsets);
        for split in [Split::Fixed, Split::Distance, Split::Lobe] {
            let mode = Mode::agaa(N, agaa_wgpu::DEFAULT_NDF, split);
            let mut encoder = device.create_command_encoder(&Default::default());
            agaa.record(device, &mut encoder, &inputs, &outputs, mode, None).unwrap();
            gpu.queue.submit([encoder.finish()]);
            let words = read_buffer(device, &gpu.queue, outputs.metadata(), 4 * meta_words(W, H, N)).unwrap();
            let words: Vec<u32> = bytemuck::pod_collect_to_vec(&words);
            for (x, y) in (0..H).flat_map(|y| (0..W).map(move |x| (x, y))) {
                let mask = meta_of(&words, W, N, x, y) & mask_bits;
                let parted = mask != 0 && mask != mask_bits;
                assert_eq!(parted, split == Split::Fixed, "{} {}: ({x}, {y}) mask {mask:#b}", gpu.target, mode.name());
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn the_rate_bits_read_back_say_which_pixels_were_lit_sample_by_sample() {
    // The left half's samples tilt ±0.02 rad about +Z (one lobe: no split,
    // but Toksvig widens their aggregate, and the sun lights them), the
    // right half's are identical (no spread, no predicted error): at
    // threshold 0 the rate lights the left half sample by sample. SSAA
    // lights every pixel so, the aggregated AGAA none.
    let tilt =
        |x: u32, i: u32| -> f32 { if x < W / 2 { 0.02 * if i.is_multiple_of(2) { 1.0 } else { -1.0 } } else { 0.0 } };
    let sun = Sun { direction: Vec3::new(0.3, 0.4, 0.9).normalize(), illuminance: Vec3::splat(3.0) };
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let device = &gpu.device;
        let g = gbuffer(gpu, |x, _, i| {
            let n = Vec3::new(tilt(x, i).sin(), 0.0, tilt(x, i).cos());
            GSample::new(n, 4.0, 0.25, 0).with_material(Vec3::splat(0.5), 0.0, 0.5).with_shadow(1.0)
        });
        let mut lights = Lights::new(device);
        lights.set(&gpu.queue, sun, &[]).unwrap();
        let agaa = Agaa::new(device).unwrap();
        let outputs = Outputs::new(device, W, H, N, Output::Samples).unwrap();
        let offsets = standard_pattern(N).unwrap();
        let inputs = FrameInputs::new(&g, &lights, Camera::perspective(1.0, W, H), &offsets);
        let rated = Mode::default_agaa(N).with_rate(0.0);
        for (mode, lit) in [(Mode::ssaa(N), W), (rated.aggregated(), 0), (rated, W / 2)] {
            let mut encoder = device.create_command_encoder(&Default::default());
            agaa.record(device, &mut encoder, &inputs, &outputs, mode, None).unwrap();
            gpu.queue.submit([encoder.finish()]);
            let rates = outputs.read_rates(device, &gpu.queue).unwrap();
            assert_eq!(rates.len(), (W * H) as usize);
            for (p, rate) in rates.iter().enumerate() {
                let x = p as u32 % W;
                assert_eq!(*rate, x < lit, "{} {}: pixel ({x}, {})", gpu.target, mode.name(), p as u32 / W);
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn point_lights_light_each_sample_where_the_camera_puts_it() {
    // A wrapped-diffuse wall facing the camera at view depth 4 (exact in
    // f16) and two point lights in front of it: each sample's color
    // depends on its position, rebuilt here from the pixel, the layer's
    // offset and the field of view alone, so a wrong aspect, pixel scale
    // or light count moves the image.
    let c = Vec3::new(204.0, 153.0, 102.0) / 255.0;
    let (depth, fov_y) = (4.0f32, 1.2f32);
    let points = [
        GpuLight::new(Vec3::new(0.6, -0.3, -3.0), Vec3::new(3.0, 2.0, 1.0), 4.0),
        GpuLight::new(Vec3::new(-1.5, 0.8, -3.5), Vec3::new(0.5, 1.0, 2.0), 3.0),
    ];
    let t = (0.5 * fov_y).tan();
    let tan_half_fov = Vec2::new(t * W as f32 / H as f32, t);
    let offsets = standard_pattern(N).unwrap();
    // Wrapped diffuse (c/π) saturate((n·l + w)/(1 + w)), n = +Z, and the
    // library's falloff of each light.
    let lit = |x: u32, y: u32, o: Vec2| -> Vec3 {
        let pixel = Vec2::new(x as f32 + 0.5 + o.x, y as f32 + 0.5 + o.y);
        let ndc = Vec2::new(2.0 * pixel.x / W as f32 - 1.0, 1.0 - 2.0 * pixel.y / H as f32);
        let p = (ndc * tan_half_fov * depth).extend(-depth);
        let mut sum = Vec3::ZERO;
        for l in &points {
            let d = Vec3::from(l.position) - p;
            let wrap = ((d.normalize().z + WRAP) / (1.0 + WRAP)).clamp(0.0, 1.0);
            sum += c / core::f32::consts::PI * wrap * Vec3::from(l.intensity) * light_falloff(d.dot(d), l.inv_radius);
        }
        sum
    };
    let want = |x, y| offsets.iter().map(|&o| karis(lit(x, y, o))).sum::<Vec3>() / N as f32;
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let g = gbuffer(gpu, |_, _, _| GSample::new(Vec3::Z, depth, 0.25, WRAPPED).with_material(c, 0.0, 0.5));
        let mut lights = Lights::new(&gpu.device);
        lights.set(&gpu.queue, Sun { direction: Vec3::Z, illuminance: Vec3::ZERO }, &points).unwrap();
        let agaa = Agaa::new(&gpu.device).unwrap();
        let mode = Mode::ssaa(N).with_output(Output::Resolved);
        let outputs = Outputs::new(&gpu.device, W, H, N, mode.output).unwrap();
        // A spread scale of 0 (no widening; SSAA has none) is a valid one.
        let inputs = FrameInputs {
            spread_scale: 0.0,
            ..FrameInputs::new(&g, &lights, Camera::perspective(fov_y, W, H), &offsets)
        };
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        agaa.record(&gpu.device, &mut encoder, &inputs, &outputs, mode, None).unwrap();
        gpu.queue.submit([encoder.finish()]);
        let bytes = read_buffer(&gpu.device, &gpu.queue, outputs.resolved(), W as u64 * H as u64 * 16).unwrap();
        let got: Vec<Vec3> =
            bytemuck::pod_collect_to_vec::<u8, [f32; 4]>(&bytes).iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect();
        // f32 arithmetic in another order on both sides, colors about 0.1:
        // a few ulps of 1, far below what a moved sample changes (> 1e-3).
        assert_close(&got, want, 2.0e-6, &format!("{} two point lights", gpu.target));
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_shader_error_is_not_a_limit_and_names_its_file() {
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let broken = agaa_wgsl::compose(&[agaa_wgsl::Module::Gbuffer]).with("tests/broken.wgsl", "fn broken( {");
        match shader_module(&gpu.device, "broken", &broken) {
            Err(e @ Error::Shader(_)) => {
                assert!(!e.is_limit() && !e.is_bad_input(), "{e}");
                let source = std::error::Error::source(&e).expect("a shader error has its source");
                assert!(source.to_string().contains("tests/broken.wgsl"), "{source}");
            }
            other => panic!("{}: not a shader error: {other:?}", gpu.target),
        }
    }
}

fn invalid<T: core::fmt::Debug>(r: Result<T, Error>, what: &str) {
    match r {
        Err(e @ Error::BadInput(_)) => assert!(e.is_bad_input() && !e.is_limit(), "{what}: {e}"),
        other => panic!("{what}: not an invalid-input error: {other:?}"),
    }
}

#[test]
fn mismatched_inputs_are_errors_that_record_nothing() {
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let device = &gpu.device;
        let agaa = Agaa::new(device).unwrap();
        let lights = Lights::new(device);
        let g = GBuffer::new(device, W, H, N).unwrap();
        let outputs = Outputs::new(device, W, H, N, Output::Samples).unwrap();
        let offsets = standard_pattern(N).unwrap();
        let camera = Camera::perspective(1.0, W, H);
        let inputs = FrameInputs::new(&g, &lights, camera, &offsets);
        let mut encoder = device.create_command_encoder(&Default::default());
        let mut record = |inputs: &FrameInputs<'_>, outputs: &Outputs, mode: Mode| {
            agaa.record(device, &mut encoder, inputs, outputs, mode, None)
        };
        invalid(record(&inputs, &outputs, Mode::default_agaa(8)), "8 samples on outputs of 4");
        let merged = Mode::default_agaa(N).aggregated().with_output(Output::Aggregates);
        invalid(record(&inputs, &outputs, merged), "no aggregates");
        let three = &offsets[..3];
        invalid(record(&FrameInputs { offsets: three, ..inputs }, &outputs, Mode::ssaa(N)), "3 offsets");
        let small = Outputs::new(device, W / 2, H, N, Output::Samples).unwrap();
        invalid(record(&inputs, &small, Mode::ssaa(N)), "a G-buffer of another size");
        let two = GBuffer::new(device, W, H, 2).unwrap();
        invalid(record(&FrameInputs { gbuffer: &two, ..inputs }, &outputs, Mode::ssaa(N)), "2 layers for 4 samples");
        let far = [Vec2::new(f32::NAN, 0.0); N as usize];
        invalid(record(&FrameInputs { offsets: &far, ..inputs }, &outputs, Mode::ssaa(N)), "a NaN offset");
        invalid(record(&FrameInputs { spread_scale: f32::NAN, ..inputs }, &outputs, Mode::ssaa(N)), "a NaN spread");
        invalid(record(&FrameInputs { spread_scale: -0.5, ..inputs }, &outputs, Mode::ssaa(N)), "a negative spread");
        let nan = Camera { tan_half_fov: Vec2::new(f32::NAN, 1.0) };
        invalid(record(&FrameInputs { camera: nan, ..inputs }, &outputs, Mode::ssaa(N)), "a NaN camera");
        invalid(
            record(&FrameInputs { weight: Some(f32::INFINITY), ..inputs }, &outputs, Mode::ssaa(N)),
            "an infinite weight",
        );
        let aggregates = Outputs::new(device, W, H, N, Output::Aggregates).unwrap();
        invalid(record(&inputs, &aggregates, Mode::ssaa(N).with_output(Output::Aggregates)), "SSAA aggregates");
        invalid(agaa.prepare(device, Mode::ssaa(N).with_output(Output::Aggregates)), "preparing SSAA aggregates");
        invalid(record(&inputs, &outputs, Mode::default_agaa(N).with_rate(f32::NAN)), "a NaN rate threshold");
        invalid(record(&inputs, &outputs, Mode::default_agaa(N).with_rate(-1.0)), "a negative rate threshold");
        invalid(agaa.prepare(device, Mode::ssaa(N).with_rate(1.0)), "SSAA at a per-pixel rate");
        agaa.prepare(device, Mode::default_agaa(N).with_rate(0.0)).expect("a threshold of 0 is valid");
        let resolved = Mode::default_agaa(N).with_output(Output::Resolved).with_rate(1.0);
        agaa.prepare(device, resolved).expect("a per-pixel rate resolved tone-mapped in the lighting pass is valid");
        let linear = resolved.with_resolve(agaa_wgpu::Resolve::Linear);
        invalid(agaa.prepare(device, linear), "a per-pixel rate resolved linearly in the lighting pass");
        let seed = Mode::default_agaa(N).with_output(Output::Aggregates).with_rate(1.0);
        invalid(agaa.prepare(device, seed), "a per-pixel rate with the seed's merge pass");
        // The default's rate too: the refusal names the way out.
        match agaa.prepare(device, Mode::default_agaa(N).with_output(Output::Aggregates)) {
            Err(agaa_wgpu::Error::BadInput(m)) => assert!(m.contains("Mode::aggregated"), "{m}"),
            other => panic!("the default rate with the seed's merge pass: {other:?}"),
        }
        // Too little room for the frame's passes (SSAA: light and resolve;
        // AGAA's aggregates: light, merge and resolve): refused before
        // any pass takes a timestamp.
        for (room, outputs, mode) in [(1, &outputs, Mode::ssaa(N)), (2, &aggregates, merged)] {
            let mut t = Timestamps::new(device, room, true);
            if t.is_timed() {
                let r = agaa.record(device, &mut encoder, &inputs, outputs, mode, Some(&mut t));
                invalid(r, &format!("timestamps for {room} passes, {}", mode.name()));
                assert_eq!(t.room(), room, "{}: a refused frame took timestamps", mode.name());
                // Resolving none is a valid (empty) command.
                t.resolve(&mut encoder);
            }
        }
        gpu.queue.submit([encoder.finish()]);

        invalid(Outputs::new(device, W, H, 3, Output::Samples), "3 samples");
        let other = |format, layers| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d { width: W, height: H, depth_or_array_layers: layers },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            })
        };
        let rgba8 = wgpu::TextureFormat::Rgba8Unorm;
        invalid(GBuffer::from_textures(other(rgba8, N), other(GBUFFER_FORMAT, N)), "an Rgba8Unorm surface");
        invalid(GBuffer::from_textures(other(GBUFFER_FORMAT, N - 1), g.material().clone()), "arrays of other layers");
        let mut lights = Lights::new(device);
        let sun = Sun { direction: Vec3::Z, illuminance: Vec3::ONE };
        let light = GpuLight::new(Vec3::ZERO, Vec3::ONE, 1.0);
        invalid(lights.set(&gpu.queue, sun, &vec![light; MAX_LIGHTS + 1]), "257 lights");
        invalid(lights.set(&gpu.queue, sun, &[GpuLight::new(Vec3::ZERO, Vec3::ONE, 0.0)]), "a light of radius 0");
        let nan = Vec3::new(f32::NAN, 0.0, 1.0);
        invalid(lights.set(&gpu.queue, Sun { direction: nan, ..sun }, &[]), "a NaN sun direction");
        invalid(lights.set(&gpu.queue, Sun { illuminance: nan, ..sun }, &[]), "a NaN sun illuminance");
        lights.set(&gpu.queue, sun, &vec![light; MAX_LIGHTS]).unwrap();
        assert_eq!((lights.use_first(300), lights.use_first(3)), (MAX_LIGHTS as u32, 3));
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn timestamps_time_each_pass_a_frame_records() {
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let device = &gpu.device;
        if !gpu.has_timestamps() {
            eprintln!("{}: no timestamp queries; nothing to time", gpu.target);
            continue;
        }
        let agaa = Agaa::new(device).unwrap();
        let lights = Lights::new(device);
        let g = GBuffer::new(device, W, H, N).unwrap();
        let outputs = Outputs::new(device, W, H, N, Output::Aggregates).unwrap();
        let offsets = standard_pattern(N).unwrap();
        let inputs = FrameInputs::new(&g, &lights, Camera::perspective(1.0, W, H), &offsets);
        let cases: [(Mode, bool, &[&str]); 4] = [
            (Mode::ssaa(N), true, &["light", "resolve"]),
            (Mode::default_agaa(N).aggregated().with_output(Output::Aggregates), true, &["light", "merge", "resolve"]),
            (Mode::default_agaa(N).with_output(Output::Resolved), true, &["light"]),
            (Mode::default_agaa(N), false, &[]),
        ];
        for (mode, timed, labels) in cases {
            let mut t = Timestamps::new(device, 3, timed);
            let mut encoder = device.create_command_encoder(&Default::default());
            agaa.record(device, &mut encoder, &inputs, &outputs, mode, Some(&mut t)).unwrap();
            t.resolve(&mut encoder);
            gpu.queue.submit([encoder.finish()]);
            let ms = t.read(device, &gpu.queue).unwrap();
            assert_eq!(ms.keys().copied().collect::<Vec<_>>(), labels, "{} {}", gpu.target, mode.name());
            assert!(ms.values().all(|&v| v > 0.0 && v < 1.0e4), "{} {}: {ms:?}", gpu.target, mode.name());
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}
