//! Every AGAA pass against its Rust twin on every GPU target, 160×90 at 4×
//! and 8×: clustering identical except accepted ties, lit colors within one
//! R11G11B10F code and each aggregate's dithered codes averaging to within
//! step/(2·members) of its color, merged colors bit for bit, the resolve within 2⁻¹⁸, the
//! whole frame within a stated tolerance of the Rust pipeline; AGAA of
//! identical samples is SSAA; shading models never mix.

use agaa_bench::pipeline::check::check_frame;
use agaa_bench::pipeline::renderer::Renderer;
use agaa_bench::pipeline::twin::twin_frame;
use agaa_bench::scene::Scene;
use agaa_bench::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_tests::gpu_harnesses;
use agaa_wgpu::{Mode, Output, Rate, Resolve, Split};
use glam::Vec2;

const W: u32 = 160;
const H: u32 = 90;

/// Largest |Δ| per channel between the GPU frame and the Rust pipeline run
/// from the same G-buffer: where both cluster alike, their lit colors are
/// within one R11G11B10F code (2⁻⁶ relative), which the tone map
/// T(c) = c/(1 + max c) turns into at most 2⁻⁶·T(1 − T) ≤ 2⁻⁸ per sample.
const FRAME_TOL: f32 = 1.0 / 256.0;

#[test]
fn every_pass_matches_its_twin() {
    let scene = Scene::default_scene(16, agaa_bench::scene::DEFAULT_SEED);
    // Every method, NDF, split rule, output and resolve at least once.
    let modes = [
        Mode::ssaa(4),
        Mode::default_agaa(4),
        Mode::agaa(4, NdfMode::Sggx, Split::Distance),
        Mode::agaa(4, NdfMode::Toksvig, Split::Fixed),
        Mode::agaa(8, NdfMode::SggxAniso, Split::Fixed).with_output(Output::Resolved),
        Mode::agaa(4, NdfMode::Sggx, Split::Lobe).with_output(Output::Aggregates),
        Mode::ssaa(4).with_output(Output::Resolved).with_resolve(Resolve::Linear),
        Mode::default_agaa(8).with_resolve(Resolve::Linear),
        Mode::agaa(8, NdfMode::None, Split::Distance),
        Mode::ssaa(8),
        // A threshold inside the scene's predicted errors with the talk's
        // pre-filter: some pixels above it, and some of positive error below.
        Mode::default_agaa(8).with_rate(0.003),
        Mode::default_agaa(8).with_output(Output::Resolved).with_rate(0.003),
        // Below four samples a pixel's colors are stored, merged and
        // resolved word by word, not four to a vec4.
        Mode::ssaa(1),
        Mode::default_agaa(2),
        Mode::agaa(2, NdfMode::Sggx, Split::Lobe).with_output(Output::Aggregates),
    ];
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let mut pipeline = Renderer::new(gpu, &scene, W, H).unwrap_or_else(|e| panic!("{}: {e}", gpu.target));
        for mode in modes {
            matches_its_twin(gpu, &pipeline, mode);
        }
        // Past k = ½ the anisotropic widening leaves the straight line
        // (agaa_math::stages::sggx_widened): its other branch, at k = 1.
        pipeline.set_spread_scale(1.0);
        matches_its_twin(gpu, &pipeline, Mode::agaa(8, NdfMode::SggxAniso, Split::Lobe));
    }
}

/// One frame of `mode` against its Rust twin, pass by pass and whole.
fn matches_its_twin(gpu: &agaa_bench::gpu::Gpu, pipeline: &Renderer, mode: Mode) {
    let inputs = pipeline.twin_inputs();
    let (frame, buffers) = pipeline.render_buffers(gpu, mode, Prefilter::TALK, Vec2::ZERO).unwrap();
    let check = check_frame(mode, &frame, &buffers, &inputs);
    let name = format!("{} {} k {}", gpu.target, mode.name(), inputs.spread_scale);
    eprintln!("{name}: {}", check.summary());
    assert!(check.pass(), "{name}: {}", check.failures.join("\n"));
    assert_eq!(check.rate_bits_compared, (W * H) as usize, "{name}: every pixel's rate bit");
    if let Rate::Above(_) = mode.rate {
        assert!(check.pixels_per_sample > 0, "{name}: no pixel lit sample by sample");
    }
    // Every per-sample or per-aggregate color is compared, unless the
    // lighting pass resolved (then the resolve is what is compared).
    let written = if mode.output == Output::Resolved { 0 } else { (W * H) as usize };
    assert!(check.lit_compared >= written && check.lit_exact * 10 >= check.lit_compared * 9, "{}", check.summary());
    let twin = twin_frame(mode, &buffers, &inputs);
    let worst = twin.iter().zip(&frame.image).map(|(a, b)| (*a - *b).abs().max_element()).fold(0.0f32, f32::max);
    let mean = twin.iter().zip(&frame.image).map(|(a, b)| (*a - *b).abs().element_sum() as f64).sum::<f64>()
        / (3 * W * H) as f64;
    eprintln!("{name}: against the Rust pipeline worst {worst:.2e}, mean {mean:.2e}");
    assert!(worst <= FRAME_TOL && mean <= 1.0e-5, "{name}: worst {worst}, mean {mean}");
}

/// A per-pixel rate lights its pixels as SSAA does and the others as AGAA
/// does, bit for bit, each against its own pipeline's frame: at a
/// threshold of 0 every pixel whose aggregates have any predicted error
/// (the twin's decision, `per_sample_pixels`) has SSAA 8×'s eight colors,
/// every other pixel default AGAA 8×'s.
#[test]
fn a_pixel_lit_sample_by_sample_is_ssaa_and_the_rest_agaa() {
    let scene = Scene::default_scene(16, agaa_bench::scene::DEFAULT_SEED);
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let pipeline = Renderer::new(gpu, &scene, W, H).unwrap();
        let inputs = pipeline.twin_inputs();
        let render = |mode| pipeline.render_buffers(gpu, mode, Prefilter::TALK, Vec2::ZERO).unwrap().1;
        let (rated, aggregated) = (Mode::default_agaa(8).with_rate(0.0), Mode::default_agaa(8).aggregated());
        let (mixed, ssaa, agaa) = (render(rated), render(Mode::ssaa(8)), render(aggregated));
        let per_sample = agaa_bench::pipeline::twin::per_sample_pixels(rated, &mixed, &inputs);
        let count = per_sample.iter().filter(|&&p| p).count();
        assert!(count > 0 && count < per_sample.len() / 2, "{}: {count} pixels per sample", gpu.target);
        for (p, &flagged) in per_sample.iter().enumerate() {
            let want = if flagged { &ssaa } else { &agaa };
            let slots = p * 8..p * 8 + 8;
            assert_eq!(
                mixed.samples[slots.clone()],
                want.samples[slots],
                "{}: pixel {p} ({}) against {}",
                gpu.target,
                p as u32 % W,
                if flagged { "SSAA" } else { "AGAA" }
            );
        }
        // Resolved in the lighting pass: the other pixels AGAA's to the bit;
        // the rate's from its fixed-point sums, each sample within 2⁻²⁵ of
        // SSAA's float sum (its mean ≤ 2⁻²⁵ off), plus the float sum's own
        // rounding (2⁻²⁰ for 8 terms below 1).
        let image = |mode: Mode| pipeline.render(gpu, mode.with_output(Output::Resolved), Prefilter::TALK, Vec2::ZERO);
        let (mixed, ssaa, agaa) = (image(rated).unwrap(), image(Mode::ssaa(8)).unwrap(), image(aggregated).unwrap());
        for (p, &flagged) in per_sample.iter().enumerate() {
            let (got, want) = (mixed.image[p], if flagged { ssaa.image[p] } else { agaa.image[p] });
            let tol = if flagged { 1.0 / 1048576.0 } else { 0.0 };
            assert!((got - want).abs().max_element() <= tol, "{}: resolved pixel {p}: {got} vs {want}", gpu.target);
        }
    }
}

/// A G-buffer whose N layers are the same sample (every layer at the pixel
/// centre): AGAA without NDF filtering is SSAA, bit for bit; with SGGX the
/// eigen-decomposition rounds, within one code.
#[test]
fn agaa_of_identical_samples_is_ssaa() {
    let scene = Scene::default_scene(8, agaa_bench::scene::DEFAULT_SEED);
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let pipeline = Renderer::new(gpu, &scene, W, H).unwrap();
        let same = vec![Vec2::ZERO; 4];
        let ssaa = pipeline.render_at(gpu, Mode::ssaa(4), Prefilter::TALK, &same).unwrap();
        let none =
            pipeline.render_at(gpu, Mode::agaa(4, NdfMode::None, Split::Distance), Prefilter::TALK, &same).unwrap();
        assert_eq!(none.pixels_lit_once, (W * H) as u64, "identical samples form one aggregate");
        assert_eq!(none.image, ssaa.image, "{}: AGAA (no NDF filter) of identical samples", gpu.target);
        let sggx =
            pipeline.render_at(gpu, Mode::agaa(4, NdfMode::Sggx, Split::Distance), Prefilter::TALK, &same).unwrap();
        let worst =
            sggx.image.iter().zip(&ssaa.image).map(|(a, b)| (*a - *b).abs().max_element()).fold(0.0f32, f32::max);
        assert!(worst <= FRAME_TOL, "{}: SGGX of identical samples differs by {worst}", gpu.target);
    }
}

/// A sample exactly as far from both seeds joins the first sweep's seed a,
/// as `assign_clusters`' strict `to_b < to_a` decides. The twin check
/// accepts either side at a tie (its margin is 0), so the mask is checked
/// against one derived by hand. One normal and depths 1, 2, 4, 1: the
/// sweep from sample 0 finds a = 2 (relative depth ¾, 75 units), the sweep
/// from a finds b = 0 (75 units, the tie with 3 to the smaller index), and
/// sample 1 is ½ relative depth (50 units) from either, exactly on every
/// target (1/2 and 2/4). Nearer b: 0 and 3, mask 0b1001, relabelled so
/// that aggregate 0 holds sample 0: 0b0110.
#[test]
fn a_sample_equidistant_from_both_seeds_joins_the_first_seed() {
    use agaa_math::cluster::assign_clusters;
    use agaa_math::stages::MODEL_STANDARD;
    let (w, h) = (16, 8);
    let normal = glam::Vec3::new(0.2, -0.1, 1.0).normalize();
    let pixel: Vec<_> = [1.0, 2.0, 4.0, 1.0]
        .map(|depth| agaa_math::gbuffer::GSample::new(normal, depth, 0.04, MODEL_STANDARD))
        .to_vec();
    let mode = Mode::default_agaa(4).aggregated();
    assert_eq!(assign_clusters(&pixel, agaa_wgpu::DEFAULT_SPLIT.params()).unwrap().mask, 0b0110, "the Rust twin");
    let data = agaa_wgpu::GBufferData {
        width: w,
        height: h,
        layers: 4,
        samples: pixel.iter().copied().cycle().take((w * h * 4) as usize).collect(),
        objects: Vec::new(),
    };
    let scene = Scene::default_scene(4, agaa_bench::scene::DEFAULT_SEED);
    for h_ in gpu_harnesses() {
        let gpu = h_.gpu();
        let pipeline = Renderer::new(gpu, &scene, w, h).unwrap();
        let (_, buffers) = pipeline.render_gbuffer(gpu, mode, &data).unwrap();
        for (x, y) in (0..h).flat_map(|y| (0..w).map(move |x| (x, y))) {
            assert_eq!(buffers.meta_of(x, y) & 0xf, 0b0110, "{}: pixel ({x}, {y})", gpu.target);
        }
    }
}

/// Relative difference allowed between two views of one point's color:
/// the fused resolve rounds nothing to R11G11B10F, so what differs is the
/// point rebuilt from another depth and pixel position (a few ULP each)
/// and the shadow map read at it: measured 1.1·10⁻⁷ on both targets.
/// 10⁻⁴ leaves room for that and is 200 times below what a normal in the
/// wrong space costs here (2.1%, world-space normals lit by view-space
/// lights, the fault this test was written against).
const VIEW_TOL: f32 = 1.0e-4;

/// An independent oracle for the spaces the passes shade in: a wrapped
/// diffuse surface's color (the rug: no view vector in its model) is the
/// same from every camera that sees it. Two cameras at one place, looking
/// 13° apart, sample the same rug point (a one-sample pattern whose offset
/// puts the sample on its projection) and must agree.
#[test]
fn a_diffuse_point_has_one_color_from_every_camera() {
    let base = Scene::default_scene(16, agaa_bench::scene::DEFAULT_SEED);
    let point = glam::Vec3::new(-0.7, 0.002, 1.0);
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let mut colors = Vec::new();
        for turn in [glam::Vec3::ZERO, glam::Vec3::new(1.5, -0.5, 0.0)] {
            let mut scene = base.clone();
            scene.camera.target += turn;
            let pipeline = Renderer::new(gpu, &scene, W, H).unwrap();
            let at = scene.camera.project(W, H, point);
            let pixel = at.floor();
            let offset = at - pixel - Vec2::splat(0.5);
            let mode = Mode::ssaa(1).with_output(Output::Resolved);
            let frame = pipeline.render_at(gpu, mode, Prefilter::TALK, &[offset]).unwrap();
            colors.push(frame.pixel(pixel.x as u32, pixel.y as u32));
        }
        let (a, b) = (colors[0], colors[1]);
        assert!(a.min_element() > 0.01, "{}: the rug point is dark: {a}", gpu.target);
        let worst = ((a - b).abs() / a.max(b)).max_element();
        assert!(worst <= VIEW_TOL, "{}: {a} from one camera, {b} from the other ({worst:.4})", gpu.target);
        eprintln!("{}: the rug point from two cameras {a} and {b}: {worst:.2e} apart", gpu.target);
    }
}

/// Pixels the scene's views hold too rarely to test, written into the
/// G-buffer directly: per pixel one shading model split by depth, two
/// models, or three (the third joins the aggregate holding its nearest
/// sample), and emissive on about one sample in four; every model, normal
/// and depth drawn per sample.
fn crafted(w: u32, h: u32, n: u32) -> agaa_wgpu::GBufferData {
    use agaa_math::stages::{MODEL_STANDARD, MODEL_UNLIT, MODEL_WRAPPED};
    let mut r = agaa_bench::scene::unit_stream(0x9e37_79b9_7f4a_7c15u64 ^ n as u64);
    let mut samples = Vec::new();
    for p in 0..w * h {
        let models: &[u32] = match p % 3 {
            0 => &[MODEL_STANDARD],
            1 => &[MODEL_STANDARD, MODEL_WRAPPED],
            _ => &[MODEL_STANDARD, MODEL_WRAPPED, MODEL_UNLIT],
        };
        let base_depth = 2.0 + 10.0 * r();
        for _ in 0..n {
            let model = models[(r() * models.len() as f32) as usize % models.len()];
            let depth = base_depth * if r() < 0.5 { 1.0 } else { 1.5 };
            let normal = glam::Vec3::new(r() - 0.5, r() - 0.5, 0.3 + r()).normalize();
            let mut s = agaa_math::gbuffer::GSample::new(normal, depth, 0.01 + 0.5 * r(), model);
            s.base_color = glam::Vec3::new(r(), r(), r());
            s.metallic = if r() < 0.5 { 0.0 } else { 1.0 };
            s.specular = 0.5;
            s.shadow = r();
            if r() < 0.25 {
                s.emissive = glam::Vec3::new(0.5, 2.0, 0.25) * (1.0 + (r() * 4.0).floor());
            }
            samples.push(s);
        }
    }
    agaa_wgpu::GBufferData { width: w, height: h, layers: n, samples, objects: Vec::new() }
}

/// The crafted pixels through every AGAA sample count, both outputs that
/// write per-sample colors and the resolved one: clustering as the twin's
/// (the several-model branch and the third model's join included), lit and
/// merged colors, the resolve.
#[test]
fn crafted_pixels_cluster_light_and_merge_as_the_twins() {
    let (w, h) = (32, 16);
    let scene = Scene::default_scene(16, agaa_bench::scene::DEFAULT_SEED);
    for h_ in gpu_harnesses() {
        let gpu = h_.gpu();
        let pipeline = Renderer::new(gpu, &scene, w, h).unwrap();
        let inputs = pipeline.twin_inputs();
        let wrong = pipeline.render_gbuffer(gpu, Mode::default_agaa(4), &crafted(w, h + 1, 4));
        assert!(matches!(wrong, Err(agaa_wgpu::Error::BadInput(_))), "a G-buffer of another size: {wrong:?}");
        for n in [4, 8, 16] {
            let data = crafted(w, h, n);
            for mode in [
                Mode::default_agaa(n),
                Mode::default_agaa(n).aggregated().with_output(Output::Aggregates),
                Mode::default_agaa(n).with_output(Output::Resolved),
            ] {
                let (frame, buffers) = pipeline.render_gbuffer(gpu, mode, &data).unwrap();
                let check = check_frame(mode, &frame, &buffers, &inputs);
                eprintln!("{} {} crafted: {}", gpu.target, mode.name(), check.summary());
                assert!(check.pass(), "{} {}: {}", gpu.target, mode.name(), check.failures.join("\n"));
                assert_eq!(check.pixels, (w * h) as usize);
            }
        }
    }
}
