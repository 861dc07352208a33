//! Anti-aliasing modes, and what each one allocates after the G-buffer.

use agaa_math::aggregate::NdfMode;
use agaa_math::cluster::{ClusterParams, SplitCriterion};

/// The adaptive mode's split threshold: pixels whose two clustering seeds
/// are within [`cluster_distance`](agaa_math::cluster::cluster_distance) 1
/// of each other ("one surface": relative depths within
/// `CLUSTER_DEPTH_TOL`, normals within 25.8°) are lit once. It buys speed
/// with error on shallow creases, which the library's default (0: split
/// whenever the samples differ) does not: `math/tests/all/cluster_study.rs`
/// measures that error, `agaa-bench report` both sides of the trade.
pub const ADAPTIVE_SPLIT_THRESHOLD: f32 = 1.0;

/// The lobe criterion's threshold ([`SplitCriterion::Lobe`]): a pixel
/// splits where its seeds' normal chord exceeds this many of their lobes'
/// mean GGX α (or their relative depths differ by more than `CLUSTER_DEPTH_TOL`). Chosen by
/// `math/tests/all/cluster_study.rs` (module docs of `agaa_math::cluster`)
/// as the κ that lights about as many pixels once as the distance
/// threshold 1 with less error.
pub const LOBE_SPLIT_KAPPA: f32 = 0.5;

/// The share of the aggregate NDF filters' widening the pipeline applies
/// ([`crate::FrameParams::spread_scale`]): what `agaa-bench calibrate`
/// chooses against the truth on the default view, summed over AGAA 4× and
/// 8× under the seed's tone-mapped resolve. Below the filters' own
/// widening (1) because the tone map compresses the samples' separate
/// highlights more than one widened lobe; the figures, and the linear
/// resolve's different optimum, are in `bench/docs/accuracy.md` and
/// `bench/docs/report.md`.
pub const AGGREGATE_SPREAD_SCALE: f32 = 0.2;

/// AGAA's default NDF: the mean SGGX matrix read back as an isotropic
/// lobe. The report (`bench/docs/report.md`, "the default AGAA mode is the
/// best per shading ms") finds the three isotropic NDFs' errors alike at 8×
/// and their times within the runs' quartiles; the SGGX lobe keeps the
/// matrix that [`NdfMode::SggxAniso`] (less error, more shading) shades
/// with, one switch away.
pub const DEFAULT_NDF: NdfMode = NdfMode::Sggx;

/// AGAA's default split rule: by lobe width ([`LOBE_SPLIT_KAPPA`]).
pub const DEFAULT_SPLIT: Split = Split::Lobe;

/// The default per-pixel rate's threshold on a pixel's predicted
/// aggregation error (`agaa_math::stages::aggregation_error`, a linear
/// radiance: the specular the members' normals' spread moves, for the
/// lights that reach the pixel, times the aggregate's share of it).
///
/// An operating point on the rate's trade, chosen as `agaa-bench
/// calibrate` chooses: the largest threshold of those swept (10⁻⁵, 3·10⁻⁵,
/// 10⁻⁴, 3·10⁻⁴, 10⁻³, 3·10⁻³) whose AGAA 8× FLIP stays within SSAA 8×'s
/// plus a tenth on the calibration views (the default view, and
/// DamagedHelmet seen from its side), then judged on views nothing was
/// chosen on (DamagedHelmet's own framing and two other cameras, the
/// default scene's validation view). The margin below the goal's fifth is
/// for views not seen: with a fifth on the calibration views the choice
/// was 10⁻⁴, and a view from behind, judged after, sat at the fifth
/// exactly. The sweeps and their figures are in `bench/docs/accuracy.md`.
/// It is a tenth of the smallest step an 8-bit sRGB display shows
/// (`1/(255 · 12.92)` in linear light, at black, where the encoding is
/// steepest): a pixel whose predicted error is below it could not change
/// a displayed code by itself.
pub const DEFAULT_RATE_THRESHOLD: f32 = 3.0e-5;

/// AGAA's default per-pixel rate: every pixel whose predicted aggregation
/// error is above [`DEFAULT_RATE_THRESHOLD`] lit sample by sample, the rest
/// as their aggregates. The seed's merge pass ([`Output::Aggregates`]) and a
/// linear fused resolve cannot hold a pixel lit sample by sample: with
/// them, [`Mode::aggregated`].
pub const DEFAULT_RATE: Rate = Rate::Above(Threshold::new(DEFAULT_RATE_THRESHOLD));

/// When AGAA lights a pixel's samples as two aggregates rather than one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Split {
    /// A fixed two (the I3D paper's), lit even when one is empty.
    Fixed,
    /// When the clustering's seeds are farther apart than
    /// [`ADAPTIVE_SPLIT_THRESHOLD`] in `cluster_distance`.
    Distance,
    /// When the seeds' relative depths differ by more than `CLUSTER_DEPTH_TOL`
    /// or their normals by more than [`LOBE_SPLIT_KAPPA`] lobe widths.
    Lobe,
}

impl Split {
    /// The clustering's parameters for this rule.
    pub const fn params(self) -> ClusterParams {
        match self {
            Split::Fixed => ClusterParams { split_threshold: -1.0, criterion: SplitCriterion::Distance },
            Split::Distance => {
                ClusterParams { split_threshold: ADAPTIVE_SPLIT_THRESHOLD, criterion: SplitCriterion::Distance }
            }
            Split::Lobe => ClusterParams { split_threshold: LOBE_SPLIT_KAPPA, criterion: SplitCriterion::Lobe },
        }
    }
}

/// How a frame is anti-aliased.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Every sample lit on its own.
    Ssaa,
    /// At most two aggregates per pixel, each lit once.
    Agaa {
        /// How each aggregate's NDF is built.
        ndf: NdfMode,
        /// When a pixel gets two aggregates.
        split: Split,
    },
}

/// What the lighting pass writes, and so which passes follow it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Output {
    /// Per-sample colors (each sample's lit color plus its own emissive,
    /// R11G11B10F) for post-processing at sample rate, then a resolve pass.
    /// AGAA merges in the lighting pass, where its aggregates' colors are.
    Samples,
    /// AGAA only, the seed's layout: two R11G11B10F lit colors per pixel,
    /// then a merge pass (per-sample colors), then the resolve pass.
    Aggregates,
    /// The resolved pixel, in the lighting pass: for pipelines with no
    /// sample-rate post-processing; no per-sample buffer and no other pass.
    Resolved,
}

/// How a pixel's samples are resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Resolve {
    /// The mean of the tone-mapped samples `Σ T(cᵢ)/N` (Karis 2014; the
    /// seed's: "always resolving tone-mapped colors").
    Tonemapped,
    /// The mean of the linear samples, tone-mapped after: `T(Σ cᵢ/N)`; for
    /// the study of what the tone-mapped resolve changes.
    Linear,
}

/// Which of an AGAA mode's pixels are lit sample by sample, as SSAA lights
/// them, rather than as their aggregates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rate {
    /// None: every pixel as its aggregates (the seed's AGAA).
    Aggregated,
    /// The pixels whose predicted aggregation error (the sum of their lit
    /// aggregates' `agaa_math::stages::aggregation_error`) is above the
    /// threshold.
    Above(Threshold),
}

/// A [`Rate::Above`] threshold: an `f32`, kept as its bits so that a mode
/// can be a key (`Eq`, `Hash`). A frame needs it finite and ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Threshold(u32);

impl Threshold {
    /// The threshold `t`.
    pub const fn new(t: f32) -> Threshold {
        Threshold(t.to_bits())
    }

    /// Its value.
    pub const fn get(self) -> f32 {
        f32::from_bits(self.0)
    }
}

/// An anti-aliasing mode: a sample count, a method, what the lighting
/// pass writes and how the samples are resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Mode {
    /// Samples per pixel (1, 2, 4, 8, 16).
    pub samples: u32,
    /// SSAA or AGAA.
    pub method: Method,
    /// What the lighting pass writes ([`Output::Aggregates`] is AGAA's only).
    pub output: Output,
    /// How the samples are resolved.
    pub resolve: Resolve,
    /// AGAA's pixels lit sample by sample ([`Rate::Above`] needs
    /// [`Output::Samples`], or [`Output::Resolved`] with
    /// [`Resolve::Tonemapped`]); SSAA's is [`Rate::Aggregated`].
    pub rate: Rate,
}

/// Bytes per pixel of the AGAA metadata at `samples` as allocated: 16 bits
/// for N ≤ 8 (the seed's `R16_UINT`, two pixels of a row per word), 32 for 16.
pub const fn metadata_bytes(samples: u32) -> u32 {
    if samples > 8 { 4 } else { 2 }
}

impl Mode {
    /// SSAA at `samples`.
    pub const fn ssaa(samples: u32) -> Mode {
        Mode {
            samples,
            method: Method::Ssaa,
            output: Output::Samples,
            resolve: Resolve::Tonemapped,
            rate: Rate::Aggregated,
        }
    }

    /// AGAA at `samples` with the default NDF, split rule and per-pixel
    /// rate ([`DEFAULT_NDF`], [`DEFAULT_SPLIT`], [`DEFAULT_RATE`]).
    pub const fn default_agaa(samples: u32) -> Mode {
        Mode { rate: DEFAULT_RATE, ..Mode::agaa(samples, DEFAULT_NDF, DEFAULT_SPLIT) }
    }

    /// AGAA at `samples` as the seed builds it: every pixel lit as its
    /// aggregates ([`Rate::Aggregated`]).
    pub const fn agaa(samples: u32, ndf: NdfMode, split: Split) -> Mode {
        Mode {
            samples,
            method: Method::Agaa { ndf, split },
            output: Output::Samples,
            resolve: Resolve::Tonemapped,
            rate: Rate::Aggregated,
        }
    }

    /// Whether this is an AGAA mode.
    pub const fn is_agaa(&self) -> bool {
        matches!(self.method, Method::Agaa { .. })
    }

    /// The same mode writing `output`.
    pub const fn with_output(self, output: Output) -> Mode {
        Mode { output, ..self }
    }

    /// The same mode resolved as `resolve`.
    pub const fn with_resolve(self, resolve: Resolve) -> Mode {
        Mode { resolve, ..self }
    }

    /// The same mode with the pixels whose predicted aggregation error is
    /// above `threshold` lit sample by sample ([`Rate::Above`]).
    pub const fn with_rate(self, threshold: f32) -> Mode {
        Mode { rate: Rate::Above(Threshold::new(threshold)), ..self }
    }

    /// The same mode with every pixel lit as its aggregates
    /// ([`Rate::Aggregated`]), as the seed's merge pass needs.
    pub const fn aggregated(self) -> Mode {
        Mode { rate: Rate::Aggregated, ..self }
    }

    /// A short name: the method and sample count (`ssaa4`, `agaa8`), then
    /// what differs from the defaults, each part named as the type's
    /// variant: the NDF (`-none`, `-toksvig`, `-sggx-aniso`; [`DEFAULT_NDF`]
    /// is unnamed), the split (`-distance`, `-fixed`; [`DEFAULT_SPLIT`] is
    /// unnamed), the output (`-aggregates`, `-resolved`), the resolve
    /// (`-linear`) and the rate (`-ssaa-above4` for [`Rate::Above`] 4; a rate
    /// is always named, [`DEFAULT_RATE`] too). So `agaa8` is AGAA with the
    /// default NDF and split, every pixel aggregated, the default AGAA mode is
    /// `agaa8-ssaa-above0.00003`, and `agaa8-toksvig-fixed-resolved` Toksvig's lobe,
    /// two aggregates always, resolved in the lighting pass.
    pub fn name(&self) -> String {
        let mut name = match self.method {
            Method::Ssaa => format!("ssaa{}", self.samples),
            Method::Agaa { ndf, split } => {
                let ndf = match ndf {
                    _ if ndf == DEFAULT_NDF => "",
                    NdfMode::None => "-none",
                    NdfMode::Toksvig => "-toksvig",
                    NdfMode::Sggx => "-sggx",
                    NdfMode::SggxAniso => "-sggx-aniso",
                };
                let split = match split {
                    _ if split == DEFAULT_SPLIT => "",
                    Split::Fixed => "-fixed",
                    Split::Distance => "-distance",
                    Split::Lobe => "-lobe",
                };
                format!("agaa{}{ndf}{split}", self.samples)
            }
        };
        name.push_str(match self.output {
            Output::Samples => "",
            Output::Aggregates => "-aggregates",
            Output::Resolved => "-resolved",
        });
        if self.resolve == Resolve::Linear {
            name.push_str("-linear");
        }
        if let Rate::Above(t) = self.rate {
            name.push_str(&format!("-ssaa-above{}", t.get()));
        }
        name
    }

    /// The buffers the mode allocates after the G-buffer, bytes per pixel
    /// each: the N per-sample R11G11B10F colors (unless resolved in the
    /// lighting pass); AGAA's metadata ([`metadata_bytes`]) and, with the
    /// seed's merge pass, its two R11G11B10F aggregate colors. The resolved
    /// image, the same for every mode, is left out.
    #[cfg(feature = "diagnostics")]
    pub fn allocation(&self) -> Vec<(&'static str, u32)> {
        let n = self.samples;
        let mut out = Vec::new();
        if self.is_agaa() {
            out.push(("metadata", metadata_bytes(n)));
        }
        if self.is_agaa() && self.output == Output::Aggregates {
            out.push(("aggregate colors", 8));
        }
        if self.output != Output::Resolved {
            out.push(("sample colors", 4 * n));
        }
        out
    }

    /// Bytes per pixel this mode allocates beyond what SSAA at the same N
    /// with the same kind of output does ([`Mode::allocation`] minus
    /// SSAA's): AGAA's metadata (2 B at N ≤ 8, 4 at 16) and, with the seed's
    /// merge pass, 8 B of aggregate colors. 0 for SSAA.
    #[cfg(feature = "diagnostics")]
    pub fn extra_bytes(&self) -> i64 {
        let total = |m: &Mode| m.allocation().iter().map(|(_, b)| *b as i64).sum::<i64>();
        total(self) - total(&self.baseline())
    }

    /// The SSAA mode this one is compared with: the same N and resolve,
    /// resolved in the lighting pass if this one is, else per-sample colors.
    pub fn baseline(&self) -> Mode {
        let output = if self.output == Output::Resolved { Output::Resolved } else { Output::Samples };
        Mode::ssaa(self.samples).with_output(output).with_resolve(self.resolve)
    }

    /// The talk's accounting of AGAA's video-memory overhead (its table for
    /// 4×: metadata, per-aggregate lit colors and the per-sample merged
    /// colors, 2 + 8 + 16 = 26 B/px), which counts the merged colors as
    /// overhead; `None` for SSAA. 42 at 8×, 76 at 16×.
    #[cfg(feature = "diagnostics")]
    pub fn talk_bytes(&self) -> Option<u32> {
        self.is_agaa().then(|| metadata_bytes(self.samples) + 8 + 4 * self.samples)
    }
}
