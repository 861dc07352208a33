//! The frame's Rust twin, pixel by pixel, on the frame's read-back buffers
//! (`agaa_math::stages`, `agaa_math::cluster`): each pixel's aggregates, its
//! [`Rate`] decision, its lit and rounded colors, its resolve; and the whole
//! frame from the G-buffer alone ([`twin_frame`]). The pass checks
//! (`check.rs`) compare the GPU's passes with it.

use super::frame::{FrameBuffers, ViewLights};
use agaa_math::cluster::{assign_clusters_with_margin, meta_aggregate, meta_model};
use agaa_math::gbuffer::GSample;
use agaa_math::packing::{pack_r11g11b10, pack_r11g11b10_dithered, unpack_r11g11b10};
use agaa_math::stages::{
    MODEL_UNLIT, ShadePoint, StageSample, StageSun, aggregate_samples, aggregation_error, aggregation_error_scale,
    resolve_colors, resolve_colors_linear, sample_point, shade,
};
use agaa_wgpu::{Method, Mode, Output, Rate, Resolve};
use glam::{Vec2, Vec3};

/// The twin's inputs for a frame: what the host uploaded.
pub struct TwinInputs<'a> {
    /// The lights in view space.
    pub lights: &'a ViewLights,
    /// `(tan(fov_x/2), tan(fov_y/2))`.
    pub tan_half_fov: Vec2,
    /// The aggregate NDF filters' widening scale.
    pub spread_scale: f32,
}

pub(crate) fn ndc(w: u32, h: u32, x: u32, y: u32, offset: Vec2) -> Vec2 {
    // As the passes compute it: a product with 2/W, 2/H.
    let p = Vec2::new(x as f32 + 0.5 + offset.x, y as f32 + 0.5 + offset.y);
    Vec2::new(p.x * (2.0 / w as f32) - 1.0, 1.0 - p.y * (2.0 / h as f32))
}

/// The resolve of `mode` over one pixel's per-sample colors.
pub(super) fn resolve(mode: Mode, colors: &[Vec3]) -> Vec3 {
    match mode.resolve {
        Resolve::Tonemapped => resolve_colors(colors),
        Resolve::Linear => resolve_colors_linear(colors),
    }
}

/// Relative distance from a [`Rate::Above`] threshold within which a
/// pixel's predicted aggregation error decides either way, relative to the
/// larger of the threshold and the error's rounding scale
/// ([`aggregation_error_scale`]: the difference of two lobes' specular
/// terms cancels, so it rounds like their sum): each term is products,
/// a square root and divisions, correctly rounded on the CPU and within a
/// few ULP on the GPU (lavapipe's sqrt and division); 2⁻¹⁶ is 128 ULP of f32.
pub const RATE_TIE: f32 = 1.0 / 65536.0;

/// Distance of an aggregate's mean normal length from Toksvig's snap
/// (`1 − TOKSVIG_LENGTH_SLACK`, where its widened lobe, and so its
/// predicted error, jumps from the unwidened one's) within which the GPU's
/// length, a few ULP from the CPU's, may fall on the other side: 2⁻²¹, 8
/// ULP of a length near 1.
pub const RATE_TIE_LENGTH: f32 = 1.0 / 2097152.0;

/// Each lit aggregate's share of the pixel's `n` samples (its members
/// over n, as the pass computes it: times 1/n, exact for n a power of two).
fn shares(mask: u32, n: u32) -> [f32; 2] {
    let in1 = (mask & ((1u64 << n) - 1) as u32).count_ones() as f32;
    let n = n as f32;
    [(n - in1) * (1.0 / n), in1 * (1.0 / n)]
}

/// Whether a pixel of `mode` with the aggregates `points` of `stage`
/// clustered by `mask` is lit sample by sample (the sum of its lit
/// aggregates' [`aggregation_error`] above the threshold), and whether the
/// GPU may have decided the other way: that sum within [`RATE_TIE`] of the
/// threshold, or an aggregate's mean normal within [`RATE_TIE_LENGTH`] of
/// Toksvig's snap.
fn rate_decision(
    mode: Mode,
    points: &[Option<ShadePoint>; 2],
    stage: &[StageSample],
    mask: u32,
    inputs: &TwinInputs<'_>,
) -> (bool, bool) {
    let Rate::Above(t) = mode.rate else { return (false, false) };
    let t = t.get();
    let sun = StageSun { direction: inputs.lights.sun_direction, illuminance: inputs.lights.sun_illuminance };
    let lights = &inputs.lights.points;
    let share = shares(mask, stage.len() as u32);
    let lit = |which: usize| points[which].filter(|p| p.model != MODEL_UNLIT);
    let (mut error, mut scale) = (0.0f32, 0.0f32);
    // The pass adds the two aggregates' errors in this order.
    for (which, share) in share.into_iter().enumerate() {
        if let Some(p) = lit(which) {
            error += aggregation_error(&p, share, sun, lights);
            scale += aggregation_error_scale(&p, share, sun, lights);
        }
    }
    let snap = 1.0 - agaa_math::toksvig::TOKSVIG_LENGTH_SLACK;
    let near_snap = (0..2).filter(|&k| lit(k).is_some()).any(|which| {
        // The mean normal as aggregate_samples sums it, in sample order.
        let members = (0..stage.len()).filter(|&i| (mask >> i) & 1 == which as u32);
        let (sum, count) = members.fold((Vec3::ZERO, 0u32), |(s, c), i| (s + stage[i].normal, c + 1));
        ((sum * (1.0 / count as f32)).length() - snap).abs() <= RATE_TIE_LENGTH
    });
    // Strict, so that an error of exactly 0 against a threshold of 0 (both
    // sides compute it exactly) is no tie.
    (error > t, (error - t).abs() < RATE_TIE * scale.max(t) || near_snap)
}

/// The two aggregates of one AGAA pixel of `mode` clustered as `meta`, at
/// `at = (w, h, x, y)` (`None` when empty); none for SSAA.
fn aggregate_points(
    mode: Mode,
    stage: &[StageSample],
    meta: u32,
    at: (u32, u32, u32, u32),
    inputs: &TwinInputs<'_>,
) -> [Option<ShadePoint>; 2] {
    let Method::Agaa { ndf, .. } = mode.method else { return [None, None] };
    let (w, h, x, y) = at;
    let n = stage.len() as u32;
    let mask = meta & if n > 8 { 0xffff } else { 0xff };
    [0u32, 1].map(|which| {
        let model = meta_model(meta, n, which);
        let centre = ndc(w, h, x, y, Vec2::ZERO);
        aggregate_samples(stage, mask, which, model, ndf, inputs.spread_scale, centre, inputs.tan_half_fov)
    })
}

/// Which pixels of a frame of `mode` (row-major) its [`Rate`] lights
/// sample by sample, as the twin decides from the GPU's clustering.
pub fn per_sample_pixels(mode: Mode, buffers: &FrameBuffers, inputs: &TwinInputs<'_>) -> Vec<bool> {
    let g = &buffers.gbuffer;
    let mut out = Vec::with_capacity((g.width * g.height) as usize);
    for y in 0..g.height {
        for x in 0..g.width {
            let stage: Vec<StageSample> = g.pixel(x, y).iter().map(StageSample::from).collect();
            let meta = if mode.is_agaa() { buffers.meta_of(x, y) } else { 0 };
            let points = aggregate_points(mode, &stage, meta, (g.width, g.height, x, y), inputs);
            out.push(rate_decision(mode, &points, &stage, meta, inputs).0);
        }
    }
    out
}

/// Each sample's rank among the samples whose color is written as one
/// value, and their count, for the per-sample colors' dithered rounding
/// ([`pack_r11g11b10_dithered`]): an aggregate's members (`meta`'s bit for
/// the sample) for AGAA, every sample for SSAA and for a pixel lit sample
/// by sample. WGSL twin: `light_sample_rank` (`wgsl/wgpu/src/light.wgsl`).
pub fn sample_ranks(mode: Mode, meta: u32, per_sample: bool, n: u32) -> Vec<(u32, u32)> {
    if !mode.is_agaa() || per_sample {
        return (0..n).map(|i| (i, n)).collect();
    }
    (0..n)
        .map(|i| {
            let members: Vec<u32> = (0..n).filter(|&j| meta_aggregate(meta, j) == meta_aggregate(meta, i)).collect();
            (members.iter().filter(|&&j| j < i).count() as u32, members.len() as u32)
        })
        .collect()
}

/// The per-sample colors as the lighting pass writes them: each rounded as
/// its rank of [`sample_ranks`].
pub fn pack_samples(colors: &[Vec3], ranks: &[(u32, u32)]) -> Vec<u32> {
    colors.iter().zip(ranks).map(|(c, &(r, k))| pack_r11g11b10_dithered(*c, r, k)).collect()
}

/// The lit color of each sample of one pixel, unrounded, as the twins
/// compute it: SSAA shades the sample and adds its emissive; AGAA shades
/// the aggregates of `mask` (the GPU's own clustering) and each sample
/// takes its aggregate's color, plus its emissive unless `emissive` is
/// false (the seed's merge adds it to the rounded color later), or, for a
/// pixel its [`Rate`] lights sample by sample, SSAA's colors (`per_sample`
/// overrides that decision). Also the AGAA aggregates' own colors (`None`
/// when empty) and the rate's decision and tie ([`rate_decision`]).
pub(super) fn pixel_colors(
    mode: Mode,
    px: &[GSample],
    meta: u32,
    at: (u32, u32, u32, u32),
    buffers: &FrameBuffers,
    inputs: &TwinInputs<'_>,
    per_sample: Option<bool>,
) -> (Vec<Vec3>, [Option<Vec3>; 2], (bool, bool)) {
    let (w, h, x, y) = at;
    let n = px.len() as u32;
    let sun = StageSun { direction: inputs.lights.sun_direction, illuminance: inputs.lights.sun_illuminance };
    let lights = &inputs.lights.points;
    let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
    let samples = || {
        (0..n as usize)
            .map(|i| {
                let point = sample_point(&stage[i], ndc(w, h, x, y, buffers.offsets[i]), inputs.tan_half_fov);
                shade(&point, sun, lights) + px[i].emissive
            })
            .collect()
    };
    match mode.method {
        Method::Ssaa => (samples(), [None, None], (false, false)),
        Method::Agaa { .. } => {
            let points = aggregate_points(mode, &stage, meta, at, inputs);
            let rate = rate_decision(mode, &points, &stage, meta, inputs);
            let agg = points.map(|p| p.map(|point| shade(&point, sun, lights)));
            if per_sample.unwrap_or(rate.0) {
                return (samples(), agg, rate);
            }
            let emissive = mode.output != Output::Aggregates;
            let colors = (0..n as usize)
                .map(|i| {
                    let c = agg[meta_aggregate(meta, i as u32) as usize].unwrap_or(Vec3::ZERO);
                    if emissive { c + px[i].emissive } else { c }
                })
                .collect();
            (colors, agg, rate)
        }
    }
}

/// The whole frame computed by the twins from the G-buffer alone (their own
/// clustering, aggregation, lighting, merge, resolve): the Rust pipeline.
pub fn twin_frame(mode: Mode, buffers: &FrameBuffers, inputs: &TwinInputs<'_>) -> Vec<Vec3> {
    let g = &buffers.gbuffer;
    let (w, h, n) = (g.width, g.height, g.layers);
    let round = |c: Vec3| unpack_r11g11b10(pack_r11g11b10(c));
    let mut image = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let px = g.pixel(x, y);
            let meta = match mode.method {
                Method::Ssaa => 0,
                Method::Agaa { split, .. } => assign_clusters_with_margin(px, split.params())
                    .map(|(c, _)| c.meta())
                    .unwrap_or_else(|e| panic!("{e}")),
            };
            let (colors, agg, (per_sample, _)) = pixel_colors(mode, px, meta, (w, h, x, y), buffers, inputs, None);
            let colors: Vec<Vec3> = match mode.output {
                Output::Resolved => colors,
                Output::Samples => pack_samples(&colors, &sample_ranks(mode, meta, per_sample, n))
                    .into_iter()
                    .map(unpack_r11g11b10)
                    .collect(),
                Output::Aggregates => (0..n as usize)
                    .map(|i| {
                        let c = agg[meta_aggregate(meta, i as u32) as usize].unwrap_or(Vec3::ZERO);
                        round(round(c) + px[i].emissive)
                    })
                    .collect(),
            };
            image.push(resolve(mode, &colors));
        }
    }
    image
}
