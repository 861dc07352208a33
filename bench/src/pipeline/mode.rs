//! Anti-aliasing modes, and what each one allocates after the G-buffer.

use agaa_math::aggregate::NdfMode;

/// The adaptive mode's split threshold: pixels whose two clustering seeds
/// are within [`cluster_distance`](agaa_math::cluster::cluster_distance) 1
/// of each other ("one surface": relative depths within
/// `CLUSTER_DEPTH_TOL`, normals within 25.8°) are lit once.
///
/// Not the library's default ([`ClusterParams::default`](agaa_math::cluster::ClusterParams::default), 0: split whenever
/// the samples differ): that one is chosen on shading error alone, where
/// `math/tests/all/cluster_study.rs` measures a threshold of 1 costing up to
/// 10× the error on creases under 25.8°. This one buys speed with it, and
/// `agaa-bench report` measures both sides of the trade, fixed and adaptive,
/// in the same run.
pub const ADAPTIVE_SPLIT_THRESHOLD: f32 = 1.0;

/// How a frame is anti-aliased.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Every sample lit on its own.
    Ssaa,
    /// At most two aggregates per pixel, each lit once.
    Agaa {
        /// How each aggregate's NDF is built.
        ndf: NdfMode,
        /// Always two aggregates (the I3D paper's), or one where the
        /// clustering's seeds are within [`ADAPTIVE_SPLIT_THRESHOLD`] (adaptive).
        fixed: bool,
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

/// An anti-aliasing mode: a sample count, a method and what the lighting
/// pass writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Mode {
    /// Samples per pixel (1, 2, 4, 8, 16).
    pub samples: u32,
    /// SSAA or AGAA.
    pub method: Method,
    /// What the lighting pass writes ([`Output::Aggregates`] is AGAA's only).
    pub output: Output,
}

/// Bytes per pixel of the AGAA metadata at `samples` as allocated: 16 bits
/// for N ≤ 8 (the seed's `R16_UINT`, two pixels of a row per word), 32 for 16.
pub const fn metadata_bytes(samples: u32) -> u32 {
    if samples > 8 { 4 } else { 2 }
}

impl Mode {
    /// SSAA at `samples`.
    pub const fn ssaa(samples: u32) -> Mode {
        Mode { samples, method: Method::Ssaa, output: Output::Samples }
    }

    /// AGAA at `samples`.
    pub const fn agaa(samples: u32, ndf: NdfMode, fixed: bool) -> Mode {
        Mode { samples, method: Method::Agaa { ndf, fixed }, output: Output::Samples }
    }

    /// Whether this is an AGAA mode.
    pub const fn is_agaa(&self) -> bool {
        matches!(self.method, Method::Agaa { .. })
    }

    /// The same mode writing `output`.
    pub const fn with_output(self, output: Output) -> Mode {
        Mode { output, ..self }
    }

    /// A short name: `ssaa4`, `agaa4-sggx`, `agaa8-toksvig-fixed`, with
    /// `-merge` for the seed's separate merge pass and `-fused` for the
    /// resolve in the lighting pass.
    pub fn name(&self) -> String {
        let base = match self.method {
            Method::Ssaa => format!("ssaa{}", self.samples),
            Method::Agaa { ndf, fixed } => {
                let ndf = match ndf {
                    NdfMode::None => "none",
                    NdfMode::Toksvig => "toksvig",
                    NdfMode::Sggx => "sggx",
                };
                format!("agaa{}-{ndf}{}", self.samples, if fixed { "-fixed" } else { "" })
            }
        };
        match self.output {
            Output::Samples => base,
            Output::Aggregates => format!("{base}-merge"),
            Output::Resolved => format!("{base}-fused"),
        }
    }

    /// The buffers the mode allocates after the G-buffer, bytes per pixel
    /// each: the N per-sample R11G11B10F colors (unless resolved in the
    /// lighting pass); AGAA's metadata ([`metadata_bytes`]) and, with the
    /// seed's merge pass, its two R11G11B10F aggregate colors. The resolved
    /// image, the same for every mode, is left out.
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
    pub fn extra_bytes(&self) -> i64 {
        let total = |m: &Mode| m.allocation().iter().map(|(_, b)| *b as i64).sum::<i64>();
        let output = if self.output == Output::Resolved { Output::Resolved } else { Output::Samples };
        total(self) - total(&Mode::ssaa(self.samples).with_output(output))
    }

    /// The seed's accounting of AGAA's video-memory overhead (its table for
    /// 4×: metadata, per-aggregate lit colors and the per-sample merged
    /// colors, 2 + 8 + 16 = 26 B/px), which counts the merged colors as
    /// overhead; `None` for SSAA. 42 at 8×, 76 at 16×.
    pub fn seed_bytes(&self) -> Option<u32> {
        self.is_agaa().then(|| metadata_bytes(self.samples) + 8 + 4 * self.samples)
    }
}
