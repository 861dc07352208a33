//! The pass-level harness: every pass of a GPU frame against its Rust twin
//! (`agaa_math::stages`, `agaa_math::cluster`), on the frame's own
//! read-back buffers.
//!
//! Each pass is checked on the *GPU's* inputs (the lighting twin aggregates
//! with the GPU's metadata, the merge twin adds emissive to the GPU's lit
//! colors, ...), so a disagreement points at one pass. Discrete outputs
//! carry a decision margin: a clustering that differs from the twin's is
//! accepted only where the twin's closest decision was within what the two
//! sides' rounding of the distances allows ([`TIE_MARGIN`]); every other
//! difference is a failure, printed as a replayable case (the pixel's
//! texels in hex, the twin's and the GPU's results).

use super::frame::{Frame, FrameBuffers};
use super::twin::{TwinInputs, pack_samples, pixel_colors, resolve, sample_ranks};
use agaa_math::cluster::{assign_clusters_with_margin, meta_aggregate, meta_model};
use agaa_math::gbuffer::{GSample, gbuffer_encode};
use agaa_math::packing::{B10_MAX, R11_MAX, UFLOAT_MIN_NORMAL, pack_r11g11b10, unpack_r11g11b10};
use agaa_wgpu::{Method, Mode, Output, Split};
use glam::Vec3;

/// Relative decision margin below which GPU and twin may cluster a pixel
/// differently: `cluster_distance` is good to 10 ULP on the GPU targets
/// (its registry bound), a decision compares two distances, and the GPU's
/// normals differ from the twin's decode by up to `oct_decode`'s 10 ULP,
/// which the normal term (÷ its tolerance 0.05) amplifies 20×: about
/// 2·(10 + 20·10)·2⁻²³ ≈ 5·10⁻⁵ of the largest distance ([`CLUSTER_RANGE`]);
/// 10⁻⁴ with room.
pub const TIE_MARGIN: f32 = 1.0e-4;

/// The largest distance between samples of one shading model,
/// `1/CLUSTER_DEPTH_TOL + 1/CLUSTER_NORMAL_TOL` (`agaa_math::cluster`): the
/// scale [`TIE_MARGIN`] is relative to.
pub const CLUSTER_RANGE: f32 =
    1.0 / agaa_math::cluster::CLUSTER_DEPTH_TOL + 1.0 / agaa_math::cluster::CLUSTER_NORMAL_TOL;

/// One lit color differs from the twin's by at most this many R11G11B10F
/// codes per channel: the two f32 sums differ by the functions' rounding
/// (≲ 10⁻⁴ relative, far below a code's 2⁻⁷), so they round to the same or
/// to adjacent codes.
pub const LIT_CODES: u32 = 1;

/// The twins' lit colors differ by at most this much relative to the color
/// ([`LIT_CODES`]' rounding, ≲ 10⁻⁴): the slack of the dither's bound on a
/// member mean against the twin's color, a fifth of the smallest bound it
/// is added to (a step over 32 at 16 members, 2⁻¹¹ relative).
pub const DITHER_TWIN_REL: f32 = 1.0e-4;

/// Largest |Δ| per channel of a resolved pixel against the twin's resolve
/// of the same per-sample colors: the tone map's division (2.5 ULP on a GPU)
/// and the sum of ≤ 16 terms below 1: 2⁻¹⁸.
pub const RESOLVE_TOL: f32 = 1.0 / 262_144.0;

/// Largest |Δ| per channel of a pixel resolved in the lighting pass against
/// the twin's resolve of its own lit colors. The lit colors differ by the
/// functions' rounding, ≲ δ = 10⁻⁴ relative per channel ([`LIT_CODES`]);
/// Karis' map `Tᵢ = cᵢ/(1 + m)`, `m = max c`, moves by at most
/// `δ (cᵢ/(1 + m)) (1 + m/(1 + m)) ≤ δ m(1 + 2m)/(1 + m)² < 2δ` under such a
/// perturbation, which the mean over samples keeps: 2·10⁻⁴, plus the
/// resolve's own [`RESOLVE_TOL`].
pub const RESOLVED_TOL: f32 = 2.0e-4 + RESOLVE_TOL;

/// The tally of one frame's checks.
#[derive(Debug, Clone, Default)]
pub struct PassCheck {
    /// Pixels whose clustering was compared (AGAA).
    pub pixels: usize,
    /// Pixels clustered differently where the margin allowed it.
    pub accepted_ties: usize,
    /// Lit colors compared (aggregates or samples).
    pub lit_compared: usize,
    /// Lit colors bit-identical to the twin's.
    pub lit_exact: usize,
    /// Largest code difference of a lit color channel.
    pub lit_worst_codes: u32,
    /// Merged colors compared / bit-identical.
    pub merged_compared: usize,
    /// Merged colors bit-identical to the twin's.
    pub merged_exact: usize,
    /// Largest |Δ| of a resolved channel against the twin's resolve.
    pub resolve_worst: f32,
    /// Aggregate channels whose members' dithered codes were averaged
    /// against the twin's color ([`DITHER_TWIN_REL`]).
    pub dither_compared: usize,
    /// Largest |mean of the codes − the twin's color| over its bound.
    pub dither_worst: f32,
    /// Pixels the twin lights sample by sample ([`Rate::Above`]).
    pub pixels_per_sample: usize,
    /// Pixels whose rate bit (the lighting pass's, [`agaa_wgpu::rate_of`])
    /// was compared with the twin's decision: set under SSAA, the rate's
    /// decision under AGAA (either on a rate tie).
    pub rate_bits_compared: usize,
    /// Pixels whose predicted error is within [`RATE_TIE`](super::twin::RATE_TIE) of the
    /// threshold, compared with the twin's decision the GPU's colors are
    /// nearer.
    pub rate_ties: usize,
    /// Failures, each a replayable case.
    pub failures: Vec<String>,
}

impl PassCheck {
    /// Whether nothing failed.
    pub fn pass(&self) -> bool {
        self.failures.is_empty()
    }

    /// A one-paragraph summary.
    pub fn summary(&self) -> String {
        format!(
            "clustering: {} pixels, {} accepted ties; per sample: {} pixels, {} rate bits, {} rate ties; lit: {}/{} bit-exact, worst {} codes; dither: {} channels, worst {:.2} of the bound; merged: {}/{} bit-exact; resolve: worst {:.2e}; {} failures{}",
            self.pixels,
            self.accepted_ties,
            self.pixels_per_sample,
            self.rate_bits_compared,
            self.rate_ties,
            self.lit_exact,
            self.lit_compared,
            self.lit_worst_codes,
            self.dither_compared,
            self.dither_worst,
            self.merged_exact,
            self.merged_compared,
            self.resolve_worst,
            self.failures.len(),
            self.failures.first().map(|f| format!("; first: {f}")).unwrap_or_default()
        )
    }

    fn fail(&mut self, what: String) {
        if self.failures.len() < 20 {
            self.failures.push(what);
        }
    }
}

fn replay(px: &[GSample], x: u32, y: u32) -> String {
    let texels: Vec<String> = px
        .iter()
        .map(|s| {
            let t = gbuffer_encode(*s, 0);
            format!(
                "[{:#010x},{:#010x},{:#010x},{:#010x} | {:#010x},{:#010x},{:#010x},{:#010x}]",
                t.surface.x,
                t.surface.y,
                t.surface.z,
                t.surface.w,
                t.material.x,
                t.material.y,
                t.material.z,
                t.material.w
            )
        })
        .collect();
    format!("pixel ({x}, {y}) texels {}", texels.join(" "))
}

/// The largest difference, in codes, between two R11G11B10F colors' channels.
fn code_diff(a: u32, b: u32) -> u32 {
    let channel = |v: u32, shift: u32, bits: u32| (v >> shift) & ((1 << bits) - 1);
    [(0, 11), (11, 11), (22, 10)].iter().map(|&(s, k)| channel(a, s, k).abs_diff(channel(b, s, k))).max().unwrap_or(0)
}

/// The dither's promise on the GPU's per-sample codes, against an oracle
/// the pass did not compute (the twin's aggregate colors): per channel, the
/// members of an aggregate average to within step/(2·members) of its color
/// (`pack_r11g11b10_dithered`; half a step for one member), plus
/// [`DITHER_TWIN_REL`] of it. The per-code comparison allows a code either
/// way, so this is what sees a member's rounding decided for the wrong
/// count or rank. Aggregates with an emissive member (its color is its
/// own) and channels in the denormal codes (rounded to nearest) or at the
/// format's largest finite value are left out.
fn check_dither(
    out: &mut PassCheck,
    agg: &[Option<Vec3>; 2],
    px: &[GSample],
    meta: u32,
    codes: &[u32],
    at: (u32, u32),
) {
    for (k, c) in agg.iter().enumerate() {
        let Some(c) = c else { continue };
        let members: Vec<usize> = (0..codes.len()).filter(|&i| meta_aggregate(meta, i as u32) as usize == k).collect();
        if members.is_empty() || members.iter().any(|&i| px[i].emissive != Vec3::ZERO) {
            continue;
        }
        let count = members.len() as f32;
        let mean = members.iter().map(|&i| unpack_r11g11b10(codes[i])).sum::<Vec3>() / count;
        for (ch, mantissa_bits, max) in [(0, 6, R11_MAX), (1, 6, R11_MAX), (2, 5, B10_MAX)] {
            let x = c[ch];
            if !(UFLOAT_MIN_NORMAL..max).contains(&x) {
                continue;
            }
            // The code's step: x's binade (its exponent bits, exact where
            // log2 could round up to the next one) over the kept mantissa.
            let step = 2f32.powi(((x.to_bits() >> 23) as i32 - 127) - mantissa_bits);
            let bound = step / (2.0 * count) + DITHER_TWIN_REL * x;
            let off = (mean[ch] - x).abs();
            out.dither_compared += 1;
            out.dither_worst = out.dither_worst.max(off / bound);
            if off > bound {
                out.fail(format!(
                    "pixel {at:?} aggregate {k} channel {ch}: its {} members' codes average {} against the twin's {x} (bound {bound:e})",
                    members.len(),
                    mean[ch]
                ));
            }
        }
    }
}

/// Checks every pass of a frame rendered in `mode` against the twins.
pub fn check_frame(mode: Mode, frame: &Frame, buffers: &FrameBuffers, inputs: &TwinInputs<'_>) -> PassCheck {
    let g = &buffers.gbuffer;
    let (w, h, n) = (g.width, g.height, g.layers);
    let mut out = PassCheck::default();
    let compare_lit = |out: &mut PassCheck, slot: usize, twin: u32, gpu: u32, px: &[GSample], x: u32, y: u32| {
        out.lit_compared += 1;
        let d = code_diff(twin, gpu);
        out.lit_worst_codes = out.lit_worst_codes.max(d);
        if d == 0 {
            out.lit_exact += 1;
        } else if d > LIT_CODES {
            out.fail(format!(
                "lit slot {slot}: {} → twin {:?} ({twin:#010x}), GPU {:?} ({gpu:#010x})",
                replay(px, x, y),
                unpack_r11g11b10(twin),
                unpack_r11g11b10(gpu)
            ));
        }
    };
    for y in 0..h {
        for x in 0..w {
            let p = (y * w + x) as usize;
            let px = g.pixel(x, y);
            let meta = if mode.is_agaa() { buffers.meta_of(x, y) } else { 0 };
            if let Method::Agaa { split, .. } = mode.method {
                out.pixels += 1;
                check_clustering(&mut out, px, meta, split, x, y);
            }
            let (mut colors, agg, (per_sample, tie)) =
                pixel_colors(mode, px, meta, (w, h, x, y), buffers, inputs, None);
            if per_sample {
                out.pixels_per_sample += 1;
            }
            out.rate_bits_compared += 1;
            let (bit, twin) = (buffers.per_sample[p], !mode.is_agaa() || per_sample);
            if bit != twin && !tie {
                out.fail(format!("rate bit: {} → twin {twin}, GPU {bit}", replay(px, x, y)));
            }
            let mut lit_per_sample = per_sample;
            if tie && mode.output == Output::Samples {
                // Either decision: the one the GPU's colors are nearer.
                let other = pixel_colors(mode, px, meta, (w, h, x, y), buffers, inputs, Some(!per_sample)).0;
                let off = |c: &[Vec3], per_sample: bool| {
                    pack_samples(c, &sample_ranks(mode, meta, per_sample, n))
                        .iter()
                        .enumerate()
                        .map(|(i, code)| code_diff(*code, buffers.samples[p * n as usize + i]))
                        .sum::<u32>()
                };
                if off(&other, !per_sample) < off(&colors, per_sample) {
                    colors = other;
                    lit_per_sample = !per_sample;
                }
                out.rate_ties += 1;
            }
            let resolved_twin = match mode.output {
                Output::Resolved => resolve(mode, &colors),
                Output::Samples => {
                    let codes = pack_samples(&colors, &sample_ranks(mode, meta, lit_per_sample, n));
                    for (i, code) in codes.into_iter().enumerate() {
                        let slot = p * n as usize + i;
                        compare_lit(&mut out, slot, code, buffers.samples[slot], px, x, y);
                    }
                    if mode.is_agaa() && !lit_per_sample {
                        let gpu = &buffers.samples[p * n as usize..(p + 1) * n as usize];
                        check_dither(&mut out, &agg, px, meta, gpu, (x, y));
                    }
                    let gpu: Vec<Vec3> =
                        (0..n as usize).map(|i| unpack_r11g11b10(buffers.samples[p * n as usize + i])).collect();
                    resolve(mode, &gpu)
                }
                Output::Aggregates => {
                    // An empty aggregate (fixed mode, identical samples) is lit
                    // by the GPU but read by no sample: not compared.
                    for (which, c) in agg.iter().enumerate() {
                        if let Some(c) = c {
                            let slot = p * 2 + which;
                            compare_lit(&mut out, slot, pack_r11g11b10(*c), buffers.aggregates[slot], px, x, y);
                        }
                    }
                    // The merge on the GPU's lit colors, bit for bit.
                    for i in 0..n as usize {
                        let slot = p * 2 + meta_aggregate(meta, i as u32) as usize;
                        let twin = pack_r11g11b10(unpack_r11g11b10(buffers.aggregates[slot]) + px[i].emissive);
                        let gpu = buffers.samples[p * n as usize + i];
                        out.merged_compared += 1;
                        if twin == gpu {
                            out.merged_exact += 1;
                        } else {
                            out.fail(format!(
                                "merged sample {i}: {} → twin {twin:#010x}, GPU {gpu:#010x}",
                                replay(px, x, y)
                            ));
                        }
                    }
                    let gpu: Vec<Vec3> =
                        (0..n as usize).map(|i| unpack_r11g11b10(buffers.samples[p * n as usize + i])).collect();
                    resolve(mode, &gpu)
                }
            };
            let tol = if mode.output == Output::Resolved { RESOLVED_TOL } else { RESOLVE_TOL };
            let d = (resolved_twin - frame.image[p]).abs().max_element();
            out.resolve_worst = out.resolve_worst.max(d);
            if d > tol {
                out.fail(format!("resolve: {} → twin {resolved_twin:?}, GPU {:?}", replay(px, x, y), frame.image[p]));
            }
        }
    }
    out
}

/// The GPU's clustering of one pixel (`meta`) against the twin's: identical,
/// or different only where the twin's margin allows it; models never mixed.
fn check_clustering(out: &mut PassCheck, px: &[GSample], meta: u32, split: Split, x: u32, y: u32) {
    let n = px.len() as u32;
    match assign_clusters_with_margin(px, split.params()) {
        Ok((c, margin)) => {
            if c.meta() != meta {
                if margin <= TIE_MARGIN * CLUSTER_RANGE {
                    out.accepted_ties += 1;
                } else {
                    out.fail(format!(
                        "clustering: {} → twin {:#06x}, GPU {meta:#06x}, margin {margin:e}",
                        replay(px, x, y),
                        c.meta()
                    ));
                }
            }
            // Models never mix: each aggregate's samples share its model.
            for (i, s) in px.iter().enumerate() {
                let which = meta_aggregate(meta, i as u32);
                if c.demoted == 0 && meta_model(meta, n, which) != s.shading_model {
                    out.fail(format!(
                        "models mixed: {} sample {i} model {} in aggregate {which} of model {}",
                        replay(px, x, y),
                        s.shading_model,
                        meta_model(meta, n, which)
                    ));
                }
            }
        }
        Err(e) => out.fail(format!("clustering refused {}: {e}", replay(px, x, y))),
    }
}
