//! Clustering a pixel's samples into at most two aggregates, and the metadata.
//!
//! The seed gives the goal (separate shading models; "maximize spatial
//! locality while avoiding aggregating together very divergent normal
//! directions") but not the metric. Ours:
//!
//! `d(a, b) = Δz_rel / CLUSTER_DEPTH_TOL + (|n_a − n_b|/2) / CLUSTER_NORMAL_TOL`,
//! `Δz_rel = min(1, |z_a − z_b| / max(|z_a|, |z_b|))`,
//!
//! and `CLUSTER_INCOMPATIBLE` between different shading models. Relative
//! depth is the perspective-invariant measure of a silhouette (what is
//! behind is farther in proportion to its distance); the chord
//! `|n_a − n_b|/2 = sin(θ/2)` measures how far apart two lobes point. With
//! the tolerances `d ≤ 1` means "one surface": samples of a plane tilted
//! 80° at 1080p and 60° fov differ by about 0.006 of their depth across a
//! pixel (tan 80° times the pixel's 2 tan 30°/1080); normals within 25.8°
//! (cos θ = 0.9).
//!
//! `d` is a metric: the truncated relative difference `min(1, |a − b| /
//! max(|a|, |b|))` satisfies the triangle inequality on the reals (for
//! `0 < a ≤ b ≤ c`, `(1 − a/b) + (1 − b/c) − (1 − a/c) = (1 − a/b)(1 − b/c)
//! ≥ 0`; pairs of opposite sign are at the cap), the chord is half a
//! Euclidean distance, a weighted sum of metrics is one, and
//! `CLUSTER_INCOMPATIBLE` exceeds twice any compatible distance
//! (`math/tests/all/cluster.rs` checks the inequality on hostile triples).
//! The squared chord `(1 − cos θ)/2` used before is not (0°, 45°, 90°:
//! 0.146 + 0.146 < 0.5).
//!
//! [`assign_clusters`] seeds the two aggregates in O(N) with two
//! farthest-point sweeps (`a` farthest from sample 0, `b` farthest from
//! `a`) and gives each sample to its nearer seed. The second seed is the
//! sample farthest from the first, so this is Gonzalez's farthest-point
//! heuristic for the 2-centre problem (started from `a`) and, because `d`
//! is a metric, a 2-approximation of the smallest possible largest
//! in-aggregate distance (the sample `p` farthest from both seeds is at
//! least its distance `r` from each, and `d(a, b) ≥ d(a, p) ≥ r`; two of
//! the three share an optimal aggregate, so `r` is at most the optimal
//! diameter and every aggregate's diameter at most `2r`; checked by brute
//! force in `math/tests/all/cluster.rs`). It replaced the farthest pair
//! over all N(N − 1)/2 pairs, which gives the same guarantee at O(N²):
//! the clustering is now a phase of the lighting pass, and as its own pass
//! the quadratic search cost more than the lighting it fed
//! (`bench/docs/performance.md`, the experiments not kept).
//! When the seeds are within `split_threshold` of each other (`d(a, b)`
//! lies between half the pixel's diameter and the diameter; default 0:
//! only when the samples are identical) the pixel gets a single aggregate
//! and is lit once.
//!
//! What it optimizes, measured by `math/tests/all/cluster_study.rs`, which
//! writes its table to `math/src/cluster/study.md` (the test fails
//! when the file is not what the study computes): the shading error of
//! lighting aggregates instead of samples,
//! `|Σ_k (n_k/N) T(lit(aggregate_k)) − Σ_i T(lit(sample_i))/N|` (largest
//! channel, Karis-tone-mapped, so in display units of [0, 1)), over random
//! pixels (silhouettes with depth gaps, normal-mapped bumps, creases,
//! shading-model boundaries) under a directional and three point lights,
//! SGGX lobes.
//!
//! The study's table, which chose this metric, is in `math/src/cluster/study.md`.
//!
//! What the table says (its ratios are the last lines): the threshold, not
//! the metric's shape, is what costs error. Lighting "one surface" pixels
//! once (threshold 1) lit creases under 25.8° and gentle bumps as one lobe
//! and cost an order of magnitude more on creases; with threshold 0 the
//! squared chord and the chord agree at every N (the chord is kept for the
//! guarantee above), and edges, creases and model boundaries are at the
//! floor. What remains against the best per-pixel partition is normal-mapped
//! bumps: two lobes cannot hold a pixel's whole NDF, and the best split
//! depends on the lights. A roughness-scaled normal term (not a metric)
//! changes little. The two sweeps are no worse than the farthest pair at any
//! N, mean and p99 (the study asserts it), and better on bumps at N ≥ 8,
//! the only kind where the two differ. Lloyd (k-means) steps after the
//! seeding lower the mean a little at N = 8 and 16 (nothing at N ≤ 4) and
//! leave the p99 where it is; not adopted, for more passes over the samples
//! and the loss of the factor-2 guarantee. Of the adaptive rules, the lobe criterion
//! ([`SplitCriterion::Lobe`], κ = 0.5) errs less than the distance
//! threshold 1 at every N while lighting about as many pixels once (the
//! study asserts the first).
//!
//! Metadata, as the seed's `R16_UINT` for N ≤ 8: bits 0..8 one bit per
//! sample (its aggregate), bits 8..12 and 12..16 the two aggregates' shading
//! models. For N = 16 a `u32`: bits 0..16, 16..24, 24..32.
//!
//! WGSL twin: `wgsl/cluster.wgsl` (the metric and the metadata); the
//! assignment is the first phase of the lighting pass,
//! `wgsl/wgpu/src/light.wgsl`.

use crate::brdf::clamp_a2;
use crate::gbuffer::GSample;
use crate::guard::saturate;

use crate::twin::prelude32 as precision;

#[path = "cluster/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("cluster/formulas.rs");

/// Sample counts per pixel the pipeline supports.
pub const SAMPLE_COUNTS: [usize; 5] = [1, 2, 4, 8, 16];

/// Shading-model ids that fit the 16-bit metadata (4 bits).
pub const MAX_SHADING_MODELS16: u32 = 16;
/// Shading-model ids that fit the 32-bit metadata (8 bits).
pub const MAX_SHADING_MODELS32: u32 = 256;

/// When a one-model pixel's two seeds `a`, `b` become two aggregates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SplitCriterion {
    /// `d(a, b) > split_threshold` ([`cluster_distance`] units).
    Distance,
    /// In units the shading sees: the seeds' relative depths differ by more
    /// than [`CLUSTER_DEPTH_TOL`] (a silhouette), or their normals' chord
    /// `sin(θ/2)` exceeds `split_threshold` times their mean GGX α (the
    /// lobes' width: two glossy lobes 5° apart are two highlights, two
    /// rough ones are one lobe).
    Lobe,
}

/// Tuning of [`assign_clusters`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClusterParams {
    /// The criterion's threshold: the largest [`cluster_distance`] between
    /// the seeds for which the pixel keeps a single aggregate (lit once),
    /// or, for [`SplitCriterion::Lobe`], the largest normal chord in lobe
    /// widths. 0 splits every pixel whose samples differ; `f32::INFINITY`
    /// never splits a one-model pixel (a negative one always does).
    pub split_threshold: f32,
    /// What the threshold measures.
    pub criterion: SplitCriterion,
}

impl Default for ClusterParams {
    /// `split_threshold = 0` by distance: two aggregates whenever the
    /// samples differ, as the seed lights two per pixel. A threshold of 1
    /// ("one surface") lights creases under 25.8° once and costs them an
    /// order of magnitude more shading error (module docs).
    fn default() -> Self {
        ClusterParams { split_threshold: 0.0, criterion: SplitCriterion::Distance }
    }
}

/// Whether seeds `a` and `b` split under the lobe criterion, and the
/// decision's margin in [`cluster_distance`] units (each test's distance
/// from its threshold over that term's tolerance).
fn lobe_split(a: &GSample, b: &GSample, kappa: f32) -> (bool, f32) {
    let scale = a.depth.abs().max(b.depth.abs()).max(MIN_CLUSTER_DEPTH);
    let dz = saturate((a.depth - b.depth).abs() / scale);
    let chord = saturate(0.5 * (a.normal - b.normal).length());
    let width = kappa * 0.5 * (clamp_a2(a.a2_widened).sqrt() + clamp_a2(b.a2_widened).sqrt());
    let margin = ((dz - CLUSTER_DEPTH_TOL).abs() / CLUSTER_DEPTH_TOL).min((chord - width).abs() / CLUSTER_NORMAL_TOL);
    (dz > CLUSTER_DEPTH_TOL || chord > width, margin)
}

/// The assignment of one pixel's samples to aggregates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Clusters {
    /// Number of samples.
    pub sample_count: u32,
    /// Bit `i` is the aggregate of sample `i`.
    pub mask: u32,
    /// Shading model of each aggregate (equal when aggregate 1 is empty).
    pub models: [u32; 2],
    /// Samples in each aggregate.
    pub counts: [u32; 2],
    /// Samples whose shading model matches neither aggregate: only when a
    /// pixel holds more than two models (the seed: "untested"); they join
    /// the nearer aggregate and are shaded with its model.
    pub demoted: u32,
}

impl Clusters {
    /// The aggregate of `sample`.
    pub fn aggregate_of(&self, sample: usize) -> usize {
        ((self.mask >> sample) & 1) as usize
    }

    /// Packed metadata (see [`meta_pack`]), the 32-bit layout for N = 16.
    pub fn meta(&self) -> u32 {
        meta_pack(self.sample_count, self.mask, self.models[0], self.models[1])
    }

    /// The seed's `R16_UINT` metadata, for N ≤ 8; `None` for 16 samples.
    pub fn meta16(&self) -> Option<u16> {
        (self.sample_count <= 8).then(|| self.meta() as u16)
    }
}

/// Why a pixel's samples could not be clustered.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ClusterError {
    /// The sample count is not one of [`SAMPLE_COUNTS`].
    SampleCount(usize),
    /// A shading model does not fit the metadata for this sample count.
    ShadingModel {
        /// The offending id.
        model: u32,
        /// The exclusive limit for this sample count.
        limit: u32,
    },
}

impl core::fmt::Display for ClusterError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ClusterError::SampleCount(n) => write!(f, "{n} samples per pixel; supported: 1, 2, 4, 8, 16"),
            ClusterError::ShadingModel { model, limit } => {
                write!(f, "shading model {model} does not fit the metadata (ids below {limit})")
            }
        }
    }
}

impl std::error::Error for ClusterError {}

fn distance(a: &GSample, b: &GSample) -> f32 {
    cluster_distance(a.shading_model, a.depth, a.normal, b.shading_model, b.depth, b.normal)
}

/// The sample farthest from `samples[from]` (ties: the smaller index), its
/// distance, and how far the runner-up is below it (0 at a tie; the gap is
/// `f32::INFINITY` when every sample but the winner is at distance exactly 0
/// from `from`, a tie every target computes exactly).
fn farthest_from(samples: &[GSample], from: usize) -> (usize, f32, f32) {
    let (mut best, mut best_d, mut runner_up) = (from, f32::NEG_INFINITY, f32::NEG_INFINITY);
    for (j, s) in samples.iter().enumerate().filter(|&(j, _)| j != from) {
        let d = distance(&samples[from], s);
        if d > best_d {
            runner_up = runner_up.max(best_d);
            (best, best_d) = (j, d);
        } else {
            runner_up = runner_up.max(d);
        }
    }
    let gap = if best_d <= 0.0 || runner_up == f32::NEG_INFINITY { f32::INFINITY } else { best_d - runner_up };
    (best, best_d.max(0.0), gap)
}

/// Assigns `samples` (one pixel) to at most two aggregates.
///
/// Rules, in order: (1) different shading models never share an aggregate
/// while a pixel has at most two; aggregate 0 takes the smaller id. (2) With
/// one model the aggregates are seeded in O(N) by two farthest-point
/// sweeps: `a` is the sample farthest from sample 0 and `b` the sample
/// farthest from `a` (ties: the smaller index). If `params` does not split
/// them ([`SplitCriterion`]: by default `d(a, b) ≤ split_threshold`), or
/// the samples are identical, all of them form aggregate 0; otherwise each
/// sample joins its nearer seed (a sample as near to both joins `a`), and
/// aggregate 0 is the one holding sample 0.
/// (3) With more
/// than two models the two most frequent (ties: smaller id) get the
/// aggregates and the rest join the aggregate holding their nearest sample
/// by the depth-normal metric (ties: aggregate 0); they are counted in
/// `demoted`. Ties are broken by sample index, as the pass breaks them.
pub fn assign_clusters(samples: &[GSample], params: ClusterParams) -> Result<Clusters, ClusterError> {
    assign_clusters_with_margin(samples, params).map(|(c, _)| c)
}

/// [`assign_clusters`], and the decision margin: how far the closest of its
/// decisions was from a tie, in units of [`cluster_distance`].
///
/// The decisions are each sweep's farthest sample (its distance against the
/// runner-up's), the split (`d(a, b)` against `split_threshold`, or the
/// lobe criterion's two tests against theirs, in distance units), each
/// sample's nearer seed, and, with more than two models, each demoted
/// sample's nearer aggregate. Distances that are exactly 0 (identical
/// samples) are exact on every target and decide nothing. Where another
/// implementation (the GPU pass) rounds the distances differently, it can
/// only decide otherwise where the margin is below twice its distances'
/// error: the pass harness accepts a disagreement there and nowhere else.
/// `f32::INFINITY` when no decision was taken (one sample, identical
/// samples).
pub fn assign_clusters_with_margin(
    samples: &[GSample],
    params: ClusterParams,
) -> Result<(Clusters, f32), ClusterError> {
    let n = samples.len();
    if !SAMPLE_COUNTS.contains(&n) {
        return Err(ClusterError::SampleCount(n));
    }
    let limit = if n > 8 { MAX_SHADING_MODELS32 } else { MAX_SHADING_MODELS16 };
    if let Some(s) = samples.iter().find(|s| s.shading_model >= limit) {
        return Err(ClusterError::ShadingModel { model: s.shading_model, limit });
    }
    let mut models: Vec<(u32, u32)> = Vec::new(); // (model, count)
    for s in samples {
        match models.iter_mut().find(|(m, _)| *m == s.shading_model) {
            Some((_, c)) => *c += 1,
            None => models.push((s.shading_model, 1)),
        }
    }
    let mut mask = 0u32;
    let mut demoted = 0u32;
    let mut margin = f32::INFINITY;
    let pair: [u32; 2];
    if models.len() == 1 {
        let model = models[0].0;
        pair = [model, model];
        let (a, _, gap_a) = farthest_from(samples, 0);
        let (b, d, gap_b) = farthest_from(samples, a);
        if d > 0.0 {
            let (split, split_margin) = match params.criterion {
                SplitCriterion::Distance => (d > params.split_threshold, (d - params.split_threshold).abs()),
                SplitCriterion::Lobe if params.split_threshold < 0.0 => (true, f32::INFINITY),
                SplitCriterion::Lobe => lobe_split(&samples[a], &samples[b], params.split_threshold),
            };
            margin = margin.min(gap_a).min(gap_b).min(split_margin);
            if split {
                for (i, s) in samples.iter().enumerate() {
                    let (to_b, to_a) = (distance(s, &samples[b]), distance(s, &samples[a]));
                    if i != a && i != b {
                        margin = margin.min((to_b - to_a).abs());
                    }
                    if to_b < to_a {
                        mask |= 1 << i;
                    }
                }
                // Labels: aggregate 0 is the one holding sample 0.
                if mask & 1 == 1 {
                    mask ^= (1 << n) - 1;
                }
            }
        }
    } else {
        models.sort_by(|x, y| y.1.cmp(&x.1).then(x.0.cmp(&y.0)));
        pair = if models[0].0 < models[1].0 { [models[0].0, models[1].0] } else { [models[1].0, models[0].0] };
        for (i, s) in samples.iter().enumerate() {
            if s.shading_model == pair[1] {
                mask |= 1 << i;
            }
        }
        for (i, s) in samples.iter().enumerate() {
            if s.shading_model != pair[0] && s.shading_model != pair[1] {
                demoted += 1;
                let nearest = |m: u32| {
                    samples
                        .iter()
                        .filter(|o| o.shading_model == m)
                        .map(|o| cluster_distance(0, s.depth, s.normal, 0, o.depth, o.normal))
                        .fold(f32::INFINITY, f32::min)
                };
                let (to_1, to_0) = (nearest(pair[1]), nearest(pair[0]));
                margin = margin.min((to_1 - to_0).abs());
                if to_1 < to_0 {
                    mask |= 1 << i;
                }
            }
        }
    }
    let ones = mask.count_ones();
    Ok((Clusters { sample_count: n as u32, mask, models: pair, counts: [n as u32 - ones, ones], demoted }, margin))
}
