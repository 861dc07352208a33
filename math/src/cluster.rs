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
//! 80° at 1080p and 60° fov differ by ~0.6% in depth across a pixel;
//! normals within 25.8° (cos θ = 0.9).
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
//! [`assign_clusters`] seeds the two aggregates with the farthest pair of
//! samples and gives each sample to its nearer seed. The second seed is the
//! sample farthest from the first, so this is Gonzalez's farthest-point
//! heuristic for the 2-centre problem and, because `d` is a metric, a
//! 2-approximation of the smallest possible largest in-aggregate distance
//! (the third point farthest from both seeds is at least that far from
//! each, two of the three share an optimal aggregate; checked by brute
//! force in `math/tests/all/cluster.rs`). When all pairs are within
//! `split_threshold` (default 0: only when the samples are identical) the
//! pixel gets a single aggregate and is lit once.
//!
//! What it optimizes, measured by `math/tests/all/cluster_study.rs`, which
//! writes the table below to `math/src/cluster/study.md` (the test fails
//! when the file is not what the study computes): the shading error of
//! lighting aggregates instead of samples,
//! `|Σ_k (n_k/N) T(lit(aggregate_k)) − Σ_i T(lit(sample_i))/N|` (largest
//! channel, Karis-tone-mapped, so in display units of [0, 1)), over random
//! pixels (silhouettes with depth gaps, normal-mapped bumps, creases,
//! shading-model boundaries) under a directional and three point lights,
//! SGGX lobes.
//!
#![doc = include_str!("cluster/study.md")]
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
//! changes little. Three Lloyd (k-means) steps after the seeding lower the
//! mean and the p99 at N = 8 and 16 (nothing at N ≤ 4); not adopted, for
//! three more passes over the samples and the loss of the factor-2
//! guarantee.
//!
//! Metadata, as the seed's `R16_UINT` for N ≤ 8: bits 0..8 one bit per
//! sample (its aggregate), bits 8..12 and 12..16 the two aggregates' shading
//! models. For N = 16 a `u32`: bits 0..16, 16..24, 24..32.
//!
//! WGSL twin: `wgsl/cluster.wgsl`.

use crate::gbuffer::GSample;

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

/// Tuning of [`assign_clusters`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClusterParams {
    /// Largest [`cluster_distance`] between any two samples for which the
    /// pixel keeps a single aggregate (lit once). 0 splits every pixel whose
    /// samples differ; `f32::INFINITY` never splits a one-model pixel.
    pub split_threshold: f32,
}

impl Default for ClusterParams {
    /// `split_threshold = 0`: two aggregates whenever the samples differ, as
    /// the seed lights two per pixel. A threshold of 1 ("one surface") lights
    /// creases under 25.8° once and costs 2× to 20× their shading error
    /// (module docs).
    fn default() -> Self {
        ClusterParams { split_threshold: 0.0 }
    }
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

/// Total order on samples used only to break ties, so that the result does
/// not depend on the order the samples come in.
fn tie_key(s: &GSample) -> [u32; 5] {
    let ord = |x: f32| {
        let b = x.to_bits();
        if b >> 31 == 1 { !b } else { b | 0x8000_0000 }
    };
    [s.shading_model, ord(s.depth), ord(s.normal.x), ord(s.normal.y), ord(s.normal.z)]
}

fn distance(a: &GSample, b: &GSample) -> f32 {
    cluster_distance(a.shading_model, a.depth, a.normal, b.shading_model, b.depth, b.normal)
}

/// Assigns `samples` (one pixel) to at most two aggregates.
///
/// Rules, in order: (1) different shading models never share an aggregate
/// while a pixel has at most two; aggregate 0 takes the smaller id. (2) With
/// one model, if every pair is within `params.split_threshold` all samples
/// form aggregate 0; otherwise the farthest pair seeds the two aggregates and
/// each sample joins its nearer seed (module docs): aggregate 0 holds the
/// seed that comes first in the samples' value order (shading model, depth,
/// normal x, y, z, numerically) and the samples as near to it as to the other
/// seed; among equally far pairs the one whose samples come first in that
/// order seeds. (3) With more than two models the two most frequent (ties:
/// smaller id) get the aggregates and the rest join the aggregate holding
/// their nearest sample by the depth-normal metric (ties: aggregate 0); they
/// are counted in `demoted`. Ties are broken by the samples' values, never
/// their order, so permuting the input permutes the mask bits and nothing
/// else.
pub fn assign_clusters(samples: &[GSample], params: ClusterParams) -> Result<Clusters, ClusterError> {
    assign_clusters_with_margin(samples, params).map(|(c, _)| c)
}

/// [`assign_clusters`], and the decision margin: how far the closest of its
/// decisions was from a tie, in units of [`cluster_distance`].
///
/// The decisions are the split (the largest pair distance against
/// `split_threshold`), the choice of the farthest pair (its distance against
/// the next pair's), each sample's nearer seed, and, with more than two
/// models, each demoted sample's nearer aggregate. Where another
/// implementation (the GPU pass) rounds the distances differently, it can
/// only decide otherwise where the margin is below twice its distances'
/// error: the pass harness accepts a disagreement there and nowhere else.
/// `f32::INFINITY` when no decision was taken (one sample, identical
/// samples under an infinite threshold).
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
        let keys: Vec<[u32; 5]> = samples.iter().map(tie_key).collect();
        let mut seeds: Option<(usize, usize, f32)> = None;
        let mut runner_up = f32::NEG_INFINITY;
        for i in 0..n {
            for j in i + 1..n {
                let d = distance(&samples[i], &samples[j]);
                let (a, b) = if keys[i] <= keys[j] { (i, j) } else { (j, i) };
                let better = match seeds {
                    None => true,
                    Some((sa, sb, sd)) => d > sd || (d == sd && (keys[a], keys[b]) < (keys[sa], keys[sb])),
                };
                if better {
                    if let Some((_, _, sd)) = seeds {
                        runner_up = runner_up.max(sd);
                    }
                    seeds = Some((a, b, d));
                } else {
                    runner_up = runner_up.max(d);
                }
            }
        }
        if let Some((a, b, d)) = seeds {
            margin = margin.min((d - params.split_threshold).abs());
            if d > params.split_threshold {
                // A runner-up pair at the same distance is a tie the keys
                // break alike everywhere only if both sides see it exactly.
                margin = margin.min(d - runner_up);
                for (i, s) in samples.iter().enumerate() {
                    let (to_b, to_a) = (distance(s, &samples[b]), distance(s, &samples[a]));
                    if i != a && i != b {
                        margin = margin.min((to_b - to_a).abs());
                    }
                    if to_b < to_a {
                        mask |= 1 << i;
                    }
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
