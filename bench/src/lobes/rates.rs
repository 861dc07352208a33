//! The per-pixel shading rate's trade, from the study's lit aggregates
//! ([`AggregateRecord`]): the pixels of the highest predicted (or, for the
//! oracle, actual) aggregation error lit sample by sample, the rest as
//! their aggregates, and how much of the displayed error that keeps.

use super::AggregateRecord;

/// The pixels' shares lit sample by sample that [`rates`] tabulates.
pub const RATE_SHARES: [f64; 8] = [0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0];

/// One point of the per-pixel rate's trade: the pixels of the highest
/// predicted (or, for the oracle, actual) aggregation error lit sample by
/// sample, the rest as their aggregates.
#[derive(Debug, Clone, PartialEq)]
pub struct RatePoint {
    /// Whether the pixels are ranked by their actual error (the best any
    /// predictor could do) rather than by their predicted one (`aggregation_error`).
    pub oracle: bool,
    /// Whether the pixels are those a rate threshold of 0 lights (every one
    /// with a positive predicted error) rather than a share asked for.
    pub above_zero: bool,
    /// The share of lit pixels asked for, or lit at the threshold of 0.
    pub share: f64,
    /// Shades per lit pixel: a sample-rate pixel's lit members, an
    /// aggregated one's lit aggregates.
    pub shades: f64,
    /// Per crop, the share of the pixels' squared displayed error
    /// ([`AggregateRecord::display`], summed per pixel) the aggregated
    /// pixels keep.
    pub kept: Vec<f64>,
    /// Per crop, that error's mean over the crop's lit pixels.
    pub mse: Vec<f64>,
    /// The smallest ranking key among the pixels lit sample by sample (for
    /// the predictor, a threshold just below it lights them); +∞ for none.
    pub cut: f64,
}

/// The trade of a per-pixel rate over `records` (`crops` named in the rows'
/// order): at each of [`RATE_SHARES`], the pixels ranked by their largest
/// aggregates' summed predicted aggregation error (`aggregation_error`, as the
/// lighting pass sums it), and by their actual squared displayed error.
pub fn rates(records: &[AggregateRecord], crops: usize) -> Vec<RatePoint> {
    // Per pixel: its score, its displayed error, its shades aggregated and per sample, its crops.
    let mut pixels: Vec<(u32, f64, f64, u32, u32, u32)> = Vec::new();
    for r in records {
        match pixels.last_mut() {
            Some(p) if p.0 == r.pixel => {
                p.1 += r.score;
                p.2 += r.display;
                p.3 += 1;
                p.4 += r.members;
            }
            _ => pixels.push((r.pixel, r.score, r.display, 1, r.members, r.crops)),
        }
    }
    for p in &mut pixels {
        p.2 *= p.2;
    }
    let total: Vec<f64> = (0..crops).map(|k| pixels.iter().filter(|p| p.5 >> k & 1 == 1).map(|p| p.2).sum()).collect();
    let count: Vec<usize> = (0..crops).map(|k| pixels.iter().filter(|p| p.5 >> k & 1 == 1).count()).collect();
    let mut out = Vec::new();
    for oracle in [false, true] {
        let mut order: Vec<usize> = (0..pixels.len()).collect();
        let key = |i: usize| if oracle { pixels[i].2 } else { pixels[i].1 };
        order.sort_by(|&a, &b| key(b).total_cmp(&key(a)).then(a.cmp(&b)));
        // The shares asked for, and for the predictor the pixels a rate
        // threshold of 0 lights (every one with a positive predicted error).
        let mut points: Vec<(f64, bool)> = RATE_SHARES.iter().map(|&s| (s, false)).collect();
        if !oracle {
            let positive = order.iter().take_while(|&&i| key(i) > 0.0).count();
            points.push((positive as f64 / pixels.len().max(1) as f64, true));
        }
        for (share, above_zero) in points {
            let flagged = (share * pixels.len() as f64).round() as usize;
            let mut shades = 0u64;
            let mut kept = vec![0.0; crops];
            let cut = if flagged == 0 { f64::INFINITY } else { key(order[flagged - 1]) };
            for (rank, &i) in order.iter().enumerate() {
                let p = pixels[i];
                if rank < flagged {
                    shades += p.4 as u64;
                } else {
                    shades += p.3 as u64;
                    for (k, e) in kept.iter_mut().enumerate() {
                        if p.5 >> k & 1 == 1 {
                            *e += p.2;
                        }
                    }
                }
            }
            let mse = kept.iter().zip(&count).map(|(e, n)| e / (*n).max(1) as f64).collect();
            let kept = kept.iter().zip(&total).map(|(e, t)| if *t > 0.0 { e / t } else { 0.0 }).collect();
            let shades = shades as f64 / pixels.len().max(1) as f64;
            out.push(RatePoint { oracle, above_zero, share, shades, kept, mse, cut });
        }
    }
    out
}

/// [`rates`]' table in Markdown, `crops` its crop names.
pub fn rates_markdown(points: &[RatePoint], crops: &[String]) -> String {
    let mut s = String::from(
        "Per-pixel rate, the default mode: the share of lit pixels lit sample by sample (those of the largest \
         predicted error, `aggregation_error`, or of the largest actual error, the oracle), the least of their \
         ranking keys (for the predictor, the `Rate::Above` threshold that lights them), the shades per lit pixel, \
         and the share of the pixels' squared displayed error (the luminance of the tone-mapped resolve) left \
         per crop.\n\n\
         | ranked by | sample-rate pixels | their least key | shades / pixel |",
    );
    for c in crops {
        s.push_str(&format!(" left {c} |"));
    }
    s.push_str(&format!("\n|---|---:|---:|---:|{}\n", "---:|".repeat(crops.len())));
    for p in points {
        s.push_str(&format!(
            "| {} | {:.1}% | {} | {:.2} |",
            match (p.oracle, p.above_zero) {
                (true, _) => "oracle",
                (false, false) => "aggregation_error",
                (false, true) => "aggregation_error > 0",
            },
            100.0 * p.share,
            if p.cut.is_finite() { format!("{:.3e}", p.cut) } else { "–".into() },
            p.shades
        ));
        for k in &p.kept {
            s.push_str(&format!(" {:.1}% |", 100.0 * k));
        }
        s.push('\n');
    }
    if let Some(first) = points.first() {
        s.push_str("\nAlways aggregated, that error's mean per lit pixel:");
        for (c, m) in crops.iter().zip(&first.mse) {
            s.push_str(&format!(" {c} {m:.2e};"));
        }
        s.pop();
        s.push_str(".\n");
    }
    s
}
