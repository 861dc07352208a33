//! A bench frame as it comes back: the resolved image and what each pass
//! cost ([`Frame`]), the intermediate buffers the pass checks read
//! ([`FrameBuffers`]), and the scene's lights as both the passes and their
//! twins read them ([`ViewLights`]). The renderer that makes them is
//! `renderer.rs`.

use crate::gpu::Gpu;
use crate::scene::Scene;
use agaa_wgpu::{Error, GBufferData, Resolve, meta_of, read_buffer};
use glam::{Vec2, Vec3};
use std::collections::BTreeMap;

/// Passes a frame's timestamps hold: 16 fill layers, light, merge, resolve.
pub(crate) const TIMED_PASSES: u32 = 19;

/// A resolved frame and what it cost.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The resolved image: per pixel the mean of tone-mapped samples, linear
    /// display values in `[0, 1)`, row-major.
    pub image: Vec<Vec3>,
    /// GPU milliseconds per pass (`fill`, `light`, `merge`, `resolve`);
    /// empty without timestamps.
    pub pass_ms: BTreeMap<&'static str, f64>,
    /// Lighting evaluations (aggregates or samples lit) in the frame.
    pub points_lit: u64,
    /// Pixels lit exactly once (AGAA adaptive with one aggregate, not lit
    /// sample by sample).
    pub pixels_lit_once: u64,
    /// Pixels an AGAA [`agaa_wgpu::Rate`] lit sample by sample, as its twin
    /// decides (counted, and their samples in `points_lit`, only when the
    /// frame's buffers are kept: [`Renderer::render_buffers`]).
    pub pixels_per_sample: u64,
}

/// The passes after the G-buffer fill: a mode's shading cost.
pub const SHADING_PASSES: [&str; 3] = ["light", "merge", "resolve"];

impl Frame {
    /// Milliseconds of one pass, 0 if untimed.
    pub fn ms(&self, pass: &str) -> f64 {
        self.pass_ms.get(pass).copied().unwrap_or(0.0)
    }

    /// Milliseconds of every pass between the filled G-buffer and the
    /// resolved image ([`SHADING_PASSES`]): the cost a mode is compared on.
    pub fn shading_ms(&self) -> f64 {
        SHADING_PASSES.iter().map(|p| self.ms(p)).sum()
    }

    /// The resolved pixel `(x, y)`.
    pub fn pixel(&self, x: u32, y: u32) -> Vec3 {
        self.image[(y * self.width + x) as usize]
    }
}

/// A frame's intermediate buffers, read back for the pass-level harness.
#[derive(Debug, Clone)]
pub struct FrameBuffers {
    /// The G-buffer.
    pub gbuffer: GBufferData,
    /// Offsets the layers were filled at (pixels).
    pub offsets: Vec<Vec2>,
    /// Packed metadata words ([`agaa_wgpu::meta_word`]; left over from an
    /// earlier frame for SSAA).
    pub meta: Vec<u32>,
    /// AGAA's two lit colors per pixel, R11G11B10F ([`Output::Aggregates`]
    /// only; empty otherwise).
    pub aggregates: Vec<u32>,
    /// The per-sample colors, R11G11B10F, `N` per pixel; empty when the
    /// lighting pass resolved.
    pub samples: Vec<u32>,
    /// Per pixel (row-major), whether the lighting pass lit it sample by
    /// sample, its rate bit ([`agaa_wgpu::Outputs::read_rates`]): every pixel under
    /// SSAA, those above the threshold under an AGAA [`agaa_wgpu::Rate`].
    pub per_sample: Vec<bool>,
}

impl FrameBuffers {
    /// The metadata of pixel `(x, y)`.
    pub fn meta_of(&self, x: u32, y: u32) -> u32 {
        meta_of(&self.meta, self.gbuffer.width, self.gbuffer.layers, x, y)
    }
}

/// The scene's lights as both the passes and their twins read them: view
/// space, f32 (one transform on the host).
#[derive(Debug, Clone)]
pub struct ViewLights {
    /// Unit direction toward the sun, view space.
    pub sun_direction: Vec3,
    /// Sun illuminance.
    pub sun_illuminance: Vec3,
    /// Point lights, view space.
    pub points: Vec<agaa_math::stages::StageLight>,
    /// Their radii.
    pub radii: Vec<f32>,
}

impl ViewLights {
    /// The lights of `scene` in its camera's view space.
    pub fn of(scene: &Scene) -> ViewLights {
        let view = scene.camera.view();
        ViewLights {
            sun_direction: view.transform_vector3(scene.sun.direction).normalize(),
            sun_illuminance: scene.sun.illuminance,
            points: scene
                .lights
                .iter()
                .map(|l| agaa_math::stages::StageLight {
                    position: view.transform_point3(l.position),
                    inv_radius: 1.0 / l.radius,
                    intensity: l.intensity,
                })
                .collect(),
            radii: scene.lights.iter().map(|l| l.radius).collect(),
        }
    }
}

/// The resolved image read back; a linear resolve's means tone-mapped here,
/// as [`agaa_math::stages::resolve_colors_linear`] does.
pub(crate) fn read_image(
    gpu: &Gpu,
    resolved: &wgpu::Buffer,
    pixels: u64,
    resolve: Resolve,
) -> Result<Vec<Vec3>, Error> {
    let data = read_buffer(&gpu.device, &gpu.queue, resolved, pixels * 16)?;
    let v: Vec<[f32; 4]> = bytemuck::pod_collect_to_vec(&data);
    let map = |c: Vec3| if resolve == Resolve::Linear { agaa_math::tonemap::tonemap_karis(c) } else { c };
    Ok(v.iter().map(|p| map(Vec3::new(p[0], p[1], p[2]))).collect())
}
