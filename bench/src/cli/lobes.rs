//! `agaa-bench lobes`: the lobe fidelity study ([`crate::lobes`]) on one
//! frame of the default scene, the validation view or a glTF scene
//! (`--scene`); prints its tables.

use super::scene_args::SceneArgs;
use super::{Failure, GpuTarget, bad, check_samples, environment, parse_size};
use crate::gpu::Gpu;
use crate::scene::{DEFAULT_LIGHTS, DEFAULT_SEED, Scene};
use clap::Args;
use std::io::Write;
use std::time::Instant;

/// Arguments of `lobes`.
#[derive(Args, Debug)]
pub struct LobesArgs {
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "640x360", value_parser = parse_size)]
    size: (u32, u32),
    /// Samples per pixel (1, 2, 4, 8, 16), clustered as the default AGAA mode does.
    #[arg(long, default_value_t = 8)]
    samples: u32,
    /// Point lights (at most 256).
    #[arg(long, default_value_t = DEFAULT_LIGHTS)]
    lights: usize,
    /// Seed of the scene.
    #[arg(long, default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// The validation view (the calibration's second view) instead of the default scene.
    #[arg(long, conflicts_with_all = ["scene", "look_from", "look_at", "fov"])]
    validation: bool,
    #[command(flatten)]
    scene: SceneArgs,
    /// The device that fills the G-buffer.
    #[arg(long, value_enum, default_value_t = GpuTarget::Vulkan)]
    target: GpuTarget,
}

/// Runs `lobes`.
pub fn run(args: LobesArgs, out: &mut dyn Write, log: &mut dyn Write) -> Result<(), Failure> {
    if args.lights > agaa_wgpu::MAX_LIGHTS {
        return Err(bad(format!("--lights {}: at most {}", args.lights, agaa_wgpu::MAX_LIGHTS)));
    }
    check_samples(args.samples, args.size)?;
    let start = Instant::now();
    let scene =
        if args.validation { Scene::validation(args.lights) } else { args.scene.scene(args.lights, args.seed)? };
    let gpu = Gpu::open(args.target.target()).map_err(|e| environment(e.to_string()))?;
    let _ = writeln!(log, "adapter {}", gpu.describe());
    let (rows, records) =
        crate::lobes::study(&gpu, &scene, args.size, args.samples).map_err(|e| environment(e.to_string()))?;
    super::device_ok(&gpu)?;
    let _ = write!(out, "{}", crate::lobes::markdown(&rows));
    let mut crops: Vec<String> = Vec::new();
    for r in &rows {
        if !crops.contains(&r.crop) {
            crops.push(r.crop.clone());
        }
    }
    let rates = crate::lobes::rates(&records, crops.len());
    let _ = write!(out, "\n{}", crate::lobes::rates_markdown(&rates, &crops));
    let _ = writeln!(
        out,
        "\n{}x{}, {} samples, {} lights ({:.0} s)",
        args.size.0,
        args.size.1,
        args.samples,
        args.lights,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
