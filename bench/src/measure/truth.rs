//! The ground truth, cached: computing it takes `TRUTH_SIDE² / 8` fills and
//! lighting passes (17 s at 640×360 on two cores), so each one is kept under
//! [`TRUTH_DIR`], keyed by everything that makes it: the scene (its whole
//! description), the size, the sample pattern's side, the camera shift, the
//! resolve, the passes' and library's WGSL, this crate's version and the
//! adapter. A file that does not read back whole is recomputed; a file is
//! written whole or not at all (a temporary renamed into place).

use crate::gpu::Gpu;
use crate::pipeline::renderer::Renderer;
use crate::scene::Scene;
use agaa_wgpu::Error;
use agaa_wgpu::Resolve;
use glam::{Vec2, Vec3};
use std::path::PathBuf;

/// Where ground truths are cached, relative to the working directory (the
/// repository root under `cargo run`).
pub const TRUTH_DIR: &str = "target/agaa/truth";

/// The first bytes of a cached truth, with its format's version.
const MAGIC: &[u8; 8] = b"AGAAGT01";

/// FNV-1a over `bytes`: a hash that is the same on every run and toolchain.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// The cache key of a truth: a hash of everything it depends on.
pub fn key(gpu: &Gpu, scene: &Scene, pipeline: &Renderer, side: u32, shift: Vec2, resolve: Resolve) -> u64 {
    let passes: Vec<String> = agaa_wgpu::composed_sources().into_iter().map(|(_, source)| source).collect();
    let fill =
        if scene.asset.is_some() { crate::pipeline::asset_fill_source() } else { crate::pipeline::fill_source() };
    let sources = format!("{}{}", fill.source(), passes.concat());
    let text = format!(
        "{scene:?}|{}x{}|{side}|{:08x},{:08x}|{resolve:?}|{}|{}|{:?}|{}|{sources}",
        pipeline.width,
        pipeline.height,
        shift.x.to_bits(),
        shift.y.to_bits(),
        env!("CARGO_PKG_VERSION"),
        gpu.info.name,
        gpu.info.backend,
        gpu.info.driver_info,
    );
    fnv1a(text.as_bytes())
}

fn read(path: &PathBuf, pixels: usize) -> Option<Vec<Vec3>> {
    let bytes = std::fs::read(path).ok()?;
    if bytes.len() != MAGIC.len() + 12 * pixels || &bytes[..MAGIC.len()] != MAGIC {
        return None;
    }
    let floats: Vec<f32> =
        bytes[MAGIC.len()..].chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    Some(floats.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect())
}

fn write(path: &PathBuf, image: &[Vec3]) -> Result<(), String> {
    let dir = path.parent().ok_or("no cache folder")?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut bytes = MAGIC.to_vec();
    bytes.extend(image.iter().flat_map(|c| c.to_array()).flat_map(f32::to_le_bytes));
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, &bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Where a truth came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// Read from the cache.
    Cached,
    /// Rendered now and cached.
    Rendered,
    /// Rendered now; the cache could not be written (why).
    Uncached(String),
}

/// The ground truth of `scene` on `pipeline` ([`Renderer::ground_truth`]),
/// from the cache when it holds it, else rendered and cached, and where it
/// came from. A cached file that does not read back whole is recomputed.
pub fn truth(
    gpu: &Gpu,
    scene: &Scene,
    pipeline: &Renderer,
    side: u32,
    shift: Vec2,
    resolve: Resolve,
) -> Result<(Vec<Vec3>, Source), Error> {
    let path = PathBuf::from(TRUTH_DIR).join(format!("{:016x}.bin", key(gpu, scene, pipeline, side, shift, resolve)));
    let pixels = pipeline.width as usize * pipeline.height as usize;
    if let Some(image) = read(&path, pixels) {
        return Ok((image, Source::Cached));
    }
    let image = pipeline.ground_truth(gpu, side, shift, resolve)?.image;
    let source = match write(&path, &image) {
        Ok(()) => Source::Rendered,
        Err(e) => Source::Uncached(e),
    };
    Ok((image, source))
}
