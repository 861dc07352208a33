//! The lobe fidelity study (`agaa-bench lobes`): how well one aggregate's
//! lobe stands for its samples, in linear radiance, before any resolve,
//! tone map or FLIP.
//!
//! On a real frame's G-buffer (the GPU's fill, read back) each pixel is
//! clustered by the twin, and each aggregate is shaded twice: as AGAA
//! shades it (`aggregate_samples` at the pixel centre, then `shade`) and as
//! the mean of its members shaded one by one at their own positions
//! (`sample_point`, as SSAA does). Their difference is the aggregation's
//! error alone. The diffuse and specular terms are shaded apart (a point
//! with its specular colour zero has no specular, and one with its diffuse
//! colour zero no diffuse, so the two add to the whole), for every NDF mode
//! and widening scale, per crop.

use crate::gpu::Gpu;
use crate::pipeline::renderer::Renderer;
use crate::report::regions;
use crate::scene::Scene;
use crate::scene::raycast::Prefilter;
use agaa_math::aggregate::NdfMode;
use agaa_math::cluster::assign_clusters_with_margin;
use agaa_math::stages::{ShadePoint, StageSample, StageSun, aggregate_samples, aggregation_error, sample_point, shade};
use agaa_math::tonemap::tonemap_karis;
use agaa_wgpu::{Error, Mode};
use glam::{Vec2, Vec3};

mod rates;
pub use rates::{RATE_SHARES, RatePoint, rates, rates_markdown};

/// The widening scales the study sweeps for the filtering modes: none,
/// the calibrated default's, half, and the filters' own.
pub const SPREADS: [f32; 4] = [0.0, agaa_wgpu::AGGREGATE_SPREAD_SCALE, 0.5, 1.0];

/// Rec. 709 luminance, the weight of a radiance's channels.
fn luminance(c: Vec3) -> f64 {
    (0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z) as f64
}

/// Sums over a crop's aggregates of one term: AGAA's radiance and the
/// samples' mean, and the squared difference (luminance).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TermSums {
    /// Aggregates summed.
    pub count: usize,
    /// Σ of the aggregate's radiance.
    pub aggregate: f64,
    /// Σ of its members' mean radiance.
    pub samples: f64,
    /// Σ of the squared difference.
    pub squared: f64,
}

impl TermSums {
    fn add(&mut self, aggregate: f64, samples: f64) {
        self.count += 1;
        self.aggregate += aggregate;
        self.samples += samples;
        self.squared += (aggregate - samples) * (aggregate - samples);
    }

    /// Relative bias, `Σ aggregate / Σ samples − 1` (0 with no radiance).
    pub fn bias(&self) -> f64 {
        if self.samples > 0.0 { self.aggregate / self.samples - 1.0 } else { 0.0 }
    }

    /// RMS difference relative to the mean radiance (0 with no radiance).
    pub fn relative_rms(&self) -> f64 {
        if self.samples > 0.0 {
            (self.squared / self.count as f64).sqrt() / (self.samples / self.count as f64)
        } else {
            0.0
        }
    }
}

/// One NDF mode and widening scale over one crop.
#[derive(Debug, Clone, PartialEq)]
pub struct LobeRow {
    /// The aggregate NDF.
    pub ndf: NdfMode,
    /// Its widening scale (1 for [`NdfMode::None`], which has none).
    pub spread: f32,
    /// The crop (`all`, or a scene region).
    pub crop: String,
    /// The diffuse term.
    pub diffuse: TermSums,
    /// The specular term.
    pub specular: TermSums,
}

/// The modes and scales the study compares: the unfiltered lobe once, each
/// filter at every [`SPREADS`] scale.
pub fn configurations() -> Vec<(NdfMode, f32)> {
    let mut out = vec![(NdfMode::None, 1.0)];
    for ndf in [NdfMode::Toksvig, NdfMode::Sggx, NdfMode::SggxAniso] {
        out.extend(SPREADS.iter().map(|&k| (ndf, k)));
    }
    out
}

/// `p` with only its diffuse term, and with only its specular term.
pub fn terms(p: &ShadePoint) -> [ShadePoint; 2] {
    [ShadePoint { specular_color: Vec3::ZERO, ..*p }, ShadePoint { diffuse_color: Vec3::ZERO, ..*p }]
}

/// One lit aggregate of the default mode (`DEFAULT_NDF` at the default
/// widening), what a per-pixel shading rate is chosen from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AggregateRecord {
    /// Its pixel, `y · width + x`.
    pub pixel: u32,
    /// Bit k set when the pixel is in crop k (the rows' crop order).
    pub crops: u32,
    /// Its lit members (the shades a sample rate costs it).
    pub members: u32,
    /// Its predicted aggregation error (`agaa_math::stages::aggregation_error`,
    /// its share of the pixel's samples included: a pixel's is the sum of
    /// its aggregates').
    pub score: f64,
    /// Its share of its pixel's displayed error: the luminance of its
    /// members' tone-mapped colours (`T(c + emissive)`, the seed's resolve)
    /// as AGAA lights them less as SSAA does, over the pixel's samples.
    pub display: f64,
}

/// The study on `scene` at `size`, the default AGAA clustering at `samples`:
/// its rows, and the default mode's lit aggregates.
pub fn study(
    gpu: &Gpu,
    scene: &Scene,
    size: (u32, u32),
    samples: u32,
) -> Result<(Vec<LobeRow>, Vec<AggregateRecord>), Error> {
    let (w, h) = size;
    let renderer = Renderer::new(gpu, scene, w, h)?;
    // Aggregated: the study measures every aggregate, the ones the rate
    // lights sample by sample too.
    let mode = Mode::default_agaa(samples).aggregated();
    let (_, buffers) = renderer.render_buffers(gpu, mode, Prefilter::DEFAULT, Vec2::ZERO)?;
    let inputs = renderer.twin_inputs();
    let sun = StageSun { direction: inputs.lights.sun_direction, illuminance: inputs.lights.sun_illuminance };
    let lights = &inputs.lights.points;
    // default_agaa's clustering.
    let params = agaa_wgpu::DEFAULT_SPLIT.params();
    let crops = regions(scene, w, h);
    let configs = configurations();
    let mut sums = vec![vec![[TermSums::default(); 2]; crops.len()]; configs.len()];
    let default = (agaa_wgpu::DEFAULT_NDF, agaa_wgpu::AGGREGATE_SPREAD_SCALE);
    let mut records = Vec::new();
    let shade_terms = |p: &ShadePoint| terms(p).map(|t| shade(&t, sun, lights));
    let display = |c: Vec3| luminance(tonemap_karis(c));
    for y in 0..h {
        for x in 0..w {
            let px = buffers.gbuffer.pixel(x, y);
            let stage: Vec<StageSample> = px.iter().map(StageSample::from).collect();
            let (clusters, _) = assign_clusters_with_margin(px, params).map_err(|e| Error::BadInput(e.to_string()))?;
            let mask = clusters.mask;
            let inside: Vec<usize> = crops
                .iter()
                .enumerate()
                .filter(|(_, (_, rect))| rect.is_none_or(|(x0, y0, c)| x >= x0 && x < x0 + c && y >= y0 && y < y0 + c))
                .map(|(k, _)| k)
                .collect();
            for which in 0..2u32 {
                let model = clusters.models[which as usize];
                let members: Vec<usize> = (0..stage.len()).filter(|&i| (mask >> i) & 1 == which).collect();
                if members.is_empty() || model == agaa_math::stages::MODEL_UNLIT {
                    continue;
                }
                let mut mean = [0.0f64; 2];
                // Each member's displayed value as SSAA resolves it, T(c + emissive).
                let mut shown = 0.0;
                for &i in &members {
                    let ndc = crate::pipeline::twin::ndc(w, h, x, y, buffers.offsets[i]);
                    let t = shade_terms(&sample_point(&stage[i], ndc, inputs.tan_half_fov));
                    mean = [mean[0] + luminance(t[0]), mean[1] + luminance(t[1])];
                    shown += display(t[0] + t[1] + stage[i].emissive);
                }
                let mean = mean.map(|m| m / members.len() as f64);
                let crop_bits = inside.iter().fold(0u32, |b, &k| b | 1 << k);
                let centre = crate::pipeline::twin::ndc(w, h, x, y, Vec2::ZERO);
                // The diffuse term lights the normalized mean normal in every
                // mode, which the spread does not move: shaded once, from the
                // first configuration's point.
                let mut diffuse = None;
                for (c, &(ndf, spread)) in configs.iter().enumerate() {
                    let Some(point) =
                        aggregate_samples(&stage, mask, which, model, ndf, spread, centre, inputs.tan_half_fov)
                    else {
                        continue;
                    };
                    let [d, s] = terms(&point);
                    let d = *diffuse.get_or_insert_with(|| shade(&d, sun, lights));
                    let s = shade(&s, sun, lights);
                    for &k in &inside {
                        sums[c][k][0].add(luminance(d), mean[0]);
                        sums[c][k][1].add(luminance(s), mean[1]);
                    }
                    if (ndf, spread) == default {
                        let share = members.len() as f32 * (1.0 / stage.len() as f32);
                        // The merge gives each member the aggregate's colour
                        // plus its own emissive; the resolve weighs it 1/N.
                        let agaa: f64 = members.iter().map(|&i| display(d + s + stage[i].emissive)).sum();
                        records.push(AggregateRecord {
                            pixel: y * w + x,
                            crops: crop_bits,
                            members: members.len() as u32,
                            score: aggregation_error(&point, share, sun, lights) as f64,
                            display: (agaa - shown) / stage.len() as f64,
                        });
                    }
                }
            }
        }
    }
    let mut rows = Vec::new();
    for (c, &(ndf, spread)) in configs.iter().enumerate() {
        for (k, (name, _)) in crops.iter().enumerate() {
            let [diffuse, specular] = sums[c][k];
            rows.push(LobeRow { ndf, spread, crop: name.clone(), diffuse, specular });
        }
    }
    Ok((rows, records))
}

/// The study's tables in Markdown: the specular term's bias and RMS per
/// crop for every mode and scale, and the diffuse term's per crop (the same
/// for every mode: each lights the normalized mean normal).
pub fn markdown(rows: &[LobeRow]) -> String {
    let mut crops: Vec<&str> = Vec::new();
    for r in rows {
        if !crops.contains(&r.crop.as_str()) {
            crops.push(&r.crop);
        }
    }
    // A percentage, in exponent form where it is too large to read.
    let pct = |v: f64, sign: bool| match (v.abs() < 1.0e3, sign) {
        (true, true) => format!("{:+.1}%", 100.0 * v),
        (true, false) => format!("{:.1}%", 100.0 * v),
        (false, _) => format!("{:.1e}%", 100.0 * v),
    };
    let name = |ndf: NdfMode| match ndf {
        NdfMode::None => "none",
        NdfMode::Toksvig => "toksvig",
        NdfMode::Sggx => "sggx",
        NdfMode::SggxAniso => "sggx-aniso",
    };
    let mut s = String::from(
        "Specular term, AGAA's aggregate against the mean of its samples shaded one by one (luminance, linear): \
         bias `Σ aggregate / Σ samples − 1`, then the RMS difference over the mean, per crop.\n\n| ndf | spread |",
    );
    for c in &crops {
        s.push_str(&format!(" bias {c} |"));
    }
    for c in &crops {
        s.push_str(&format!(" RMS {c} |"));
    }
    s.push_str(&format!("\n|---|---:|{}\n", "---:|".repeat(2 * crops.len())));
    let mut configs: Vec<(NdfMode, f32)> = Vec::new();
    for r in rows {
        if !configs.contains(&(r.ndf, r.spread)) {
            configs.push((r.ndf, r.spread));
        }
    }
    let find = |cfg: (NdfMode, f32), crop: &str| rows.iter().find(|r| (r.ndf, r.spread) == cfg && r.crop == crop);
    for &cfg in &configs {
        s.push_str(&format!(
            "| {} | {} |",
            name(cfg.0),
            if cfg.0 == NdfMode::None { "–".into() } else { format!("{}", cfg.1) }
        ));
        for c in &crops {
            s.push_str(&find(cfg, c).map_or(" – |".into(), |r| format!(" {} |", pct(r.specular.bias(), true))));
        }
        for c in &crops {
            s.push_str(
                &find(cfg, c).map_or(" – |".into(), |r| format!(" {} |", pct(r.specular.relative_rms(), false))),
            );
        }
        s.push('\n');
    }
    s.push_str("\nDiffuse term, the same measures (every mode lights the same normal and colour).\n\n| crop | aggregates | bias | RMS |\n|---|---:|---:|---:|\n");
    if let Some(&first) = configs.first() {
        for c in &crops {
            if let Some(r) = find(first, c) {
                s.push_str(&format!(
                    "| {c} | {} | {:+.2}% | {:.2}% |\n",
                    r.diffuse.count,
                    100.0 * r.diffuse.bias(),
                    100.0 * r.diffuse.relative_rms()
                ));
            }
        }
    }
    s
}
