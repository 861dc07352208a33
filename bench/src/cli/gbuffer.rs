//! `agaa-bench gbuffer`: the supersampled G-buffer of the default scene,
//! one PNG per attribute, for sample 0 and for the per-pixel mean.

use super::{Failure, GpuTarget, PrefilterArg, bad, check_samples, environment, parse_size};
use crate::gpu::Gpu;
use crate::output::{Image, OutputDir};
use crate::pipeline::gbuffer::GBufferFill;
use crate::scene::agreement::compare;
use crate::scene::{DEFAULT_LIGHTS, DEFAULT_SEED, Scene};
use agaa_math::gbuffer::GSample;
use agaa_math::tonemap::tonemap_karis;
use agaa_wgpu::standard_pattern;
use agaa_wgpu::{GBuffer, GBufferData};
use clap::Args;
use glam::Vec3;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `gbuffer`.
#[derive(Args, Debug)]
pub struct GbufferArgs {
    /// Samples per pixel: 1, 2, 4, 8 or 16 (D3D standard patterns).
    #[arg(long, default_value_t = 4)]
    samples: u32,
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x360", value_parser = parse_size)]
    size: (u32, u32),
    /// Output folder (must not exist or be empty, unless --force).
    #[arg(long, default_value = "out/gbuffer")]
    out: PathBuf,
    /// Replace the output folder if it is not empty.
    #[arg(long)]
    force: bool,
    /// The sample-level pre-filter.
    #[arg(long, value_enum, default_value_t = PrefilterArg::Calibrated)]
    prefilter: PrefilterArg,
    /// The device.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    target: GpuTarget,
    /// Seed of the scene.
    #[arg(long, value_parser = super::parse_seed, default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// Also compare every sample with the analytic ray caster and print the tally.
    #[arg(long)]
    check: bool,
}

/// Runs `gbuffer`.
pub fn run(args: GbufferArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    let (w, h) = args.size;
    check_samples(args.samples, args.size)?;
    let dir = OutputDir::create(&args.out, args.force).map_err(bad)?;
    let start = Instant::now();
    let gpu = Gpu::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let scene = Scene::default_scene(DEFAULT_LIGHTS, args.seed);
    let prefilter = args.prefilter.prefilter().for_samples(args.samples);
    let offsets = standard_pattern(args.samples).expect("checked sample count");
    let fill = GBufferFill::new(&gpu, &scene)?;
    let gb = GBuffer::new(&gpu.device, w, h, args.samples)?;
    let t_fill = Instant::now();
    fill.fill(&gpu, &gb, &offsets, prefilter)?;
    let data = gb.read_back(&gpu.device, &gpu.queue)?;
    let fill_ms = t_fill.elapsed().as_secs_f64() * 1e3;
    let images = attribute_images(&data);
    for (name, img) in &images {
        img.write_png(&dir.path(&format!("{name}.png"))).map_err(environment)?;
    }
    super::device_ok(&gpu)?;
    let target = dir.commit().map_err(environment)?;
    let _ = writeln!(
        out,
        "{w}x{h}, {} samples per pixel ({} B each, {:.1} MiB): filled and read back in {fill_ms:.0} ms; {} PNGs in {} ({:.1} s in all)",
        args.samples,
        agaa_wgpu::BYTES_PER_SAMPLE,
        gb.bytes() as f64 / (1 << 20) as f64,
        images.len(),
        target.display(),
        start.elapsed().as_secs_f64()
    );
    if args.check {
        let a = compare(&scene, &data, &offsets, prefilter);
        let _ = write!(out, "against the ray caster: {}", a.summary());
    }
    Ok(())
}

/// An attribute image: name, the value of a sample, whether it is linear
/// (sRGB-encoded for display) or already a display value.
type Attribute = (&'static str, fn(&GSample) -> Vec3, bool);

/// One image per attribute, for sample 0 and for the per-pixel mean.
fn attribute_images(data: &GBufferData) -> Vec<(String, Image)> {
    let (w, h) = (data.width, data.height);
    let attributes: [Attribute; 6] = [
        ("normal", |s| s.normal * 0.5 + Vec3::splat(0.5), false),
        ("base_color", |s| s.base_color, true),
        // α = √α², the GGX roughness, shown linearly.
        ("roughness", |s| Vec3::splat(s.a2_widened.sqrt()), false),
        ("model", |s| model_color(s.shading_model), false),
        ("emissive", |s| tonemap_karis(s.emissive), true),
        ("shadow", |s| Vec3::splat(s.shadow), false),
    ];
    let mut out = Vec::new();
    for (name, f, linear) in attributes {
        let first = |x: u32, y: u32| f(&data.pixel(x, y)[0]);
        let mean = |x: u32, y: u32| {
            let px = data.pixel(x, y);
            px.iter().map(f).sum::<Vec3>() / px.len() as f32
        };
        let make = |g: &dyn Fn(u32, u32) -> Vec3| {
            if linear { Image::from_linear(w, h, g) } else { Image::from_display(w, h, g) }
        };
        out.push((format!("{name}_sample0"), make(&first)));
        out.push((format!("{name}_mean"), make(&mean)));
    }
    out
}

/// A color per shading model: standard grey, wrapped red, unlit blue.
fn model_color(model: u32) -> Vec3 {
    match model {
        0 => Vec3::splat(0.5),
        1 => Vec3::new(0.9, 0.2, 0.1),
        2 => Vec3::new(0.2, 0.3, 0.9),
        _ => Vec3::new(1.0, 1.0, 0.0),
    }
}
