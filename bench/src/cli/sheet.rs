//! What `render` shows beside its images: the contact sheet of the seed's
//! problem cases and the table it prints.

use crate::output::Image;
use crate::output::font::{HEIGHT, text_width};
use crate::pipeline::frame::Frame;
use crate::scene::Scene;
use agaa_wgpu::{Method, Mode, Rate};
use glam::Vec3;

/// One rendered mode and its measurements.
pub(super) struct Rendered {
    pub(super) name: String,
    pub(super) mode: Option<Mode>,
    pub(super) frame: Frame,
    pub(super) display: Vec<Vec3>,
    /// Median shading ms (every pass after the fill).
    pub(super) shading_ms: f64,
    /// Median lighting-pass ms.
    pub(super) light_ms: f64,
    pub(super) flip: f64,
    /// FLIP before 8-bit rounding.
    pub(super) flip_float: f64,
    pub(super) psnr: f64,
    pub(super) temporal: Option<f64>,
}

/// Crops of the seed's problem cases (rows) in every mode (columns),
/// nearest-neighbour ×4, labelled.
pub(super) fn contact_sheet(scene: &Scene, w: u32, h: u32, rendered: &[Rendered]) -> Image {
    let crop = (w / 16).max(8);
    let zoom = 4;
    let cell = crop * zoom;
    let gap = 4;
    let header = HEIGHT * 2 + 6;
    let side = 70u32;
    let cols = rendered.len() as u32;
    let rows = scene.regions.len() as u32;
    let mut sheet = Image::new(side + cols * (cell + gap), header + rows * (cell + gap));
    for (c, r) in rendered.iter().enumerate() {
        let x0 = side + c as u32 * (cell + gap);
        // Names longer than the cell are cut to fit.
        let fits = (cell / text_width("m", 1)) as usize;
        let name: String = r.name.chars().take(fits).collect();
        sheet.text(x0 as i32, 2, &name, 1, [255, 255, 255]);
        if r.mode.is_some() {
            sheet.text(x0 as i32, 2 + HEIGHT as i32 + 2, &format!("flip {:.3}", r.flip), 1, [200, 200, 200]);
        }
    }
    for (row, region) in scene.regions.iter().enumerate() {
        let y0 = header + row as u32 * (cell + gap);
        sheet.text(2, (y0 + cell / 2) as i32, &region.name, 1, [255, 255, 255]);
        let centre = scene.camera.project(w, h, region.at);
        let cx = (centre.x as i64 - crop as i64 / 2).clamp(0, (w - crop.min(w)) as i64) as u32;
        let cy = (centre.y as i64 - crop as i64 / 2).clamp(0, (h - crop.min(h)) as i64) as u32;
        for (c, r) in rendered.iter().enumerate() {
            let x0 = side + c as u32 * (cell + gap);
            for y in 0..cell {
                for x in 0..cell {
                    let (sx, sy) = ((cx + x / zoom).min(w - 1), (cy + y / zoom).min(h - 1));
                    let v = r.display[(sy * w + sx) as usize];
                    sheet.set(x0 + x, y0 + y, v.to_array().map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8));
                }
            }
        }
    }
    sheet
}

/// The printed table (Markdown). *Shading ms* is every pass after the
/// G-buffer fill (AGAA's clustering is inside its lighting pass), the
/// speed-up is SSAA's shading time at the same N over the mode's; *extra
/// B/px* is what the mode allocates beyond SSAA at the same N, *talk B/px*
/// the seed's accounting of AGAA's overhead (26 at 4×).
pub(super) fn table(rendered: &[Rendered]) -> String {
    let ssaa_ms = |n: u32| {
        rendered
            .iter()
            .find(|r| matches!(r.mode, Some(Mode { method: Method::Ssaa, samples, .. }) if samples == n))
            .map(|r| r.shading_ms)
    };
    let temporal = rendered.iter().any(|r| r.temporal.is_some());
    // A rate mode's share of pixels lit sample by sample.
    let per_sample = |r: &Rendered| {
        let pixels = (r.frame.width * r.frame.height) as f64;
        r.mode.filter(|m| m.rate != Rate::Aggregated).map(|_| r.frame.pixels_per_sample as f64 / pixels)
    };
    let rates = rendered.iter().any(|r| per_sample(r).is_some());
    let mut s = String::from(
        "| mode | shading ms | light pass ms | vs SSAA same N | lit once | FLIP | FLIP float | PSNR dB | extra B/px | talk B/px |",
    );
    if rates {
        s.push_str(" lit per sample |");
    }
    if temporal {
        s.push_str(" flicker vs truth |");
    }
    s.push_str("\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    s.push_str(&"---:|".repeat(rates as usize + temporal as usize));
    s.push('\n');
    for r in rendered {
        let pixels = (r.frame.width * r.frame.height) as f64;
        let (ratio, extra, seed, once) = match r.mode {
            Some(m) => (
                ssaa_ms(m.samples)
                    .filter(|&t| r.shading_ms > 0.0 && t > 0.0)
                    .map_or("-".into(), |t| format!("{:.2}x", t / r.shading_ms)),
                m.extra_bytes().to_string(),
                m.talk_bytes().map_or("-".into(), |b| b.to_string()),
                format!("{:.1}%", 100.0 * r.frame.pixels_lit_once as f64 / pixels),
            ),
            None => ("-".into(), "-".into(), "-".into(), "-".into()),
        };
        let psnr = if r.psnr.is_finite() { format!("{:.2}", r.psnr) } else { "inf".into() };
        s.push_str(&format!(
            "| {} | {:.1} | {:.1} | {ratio} | {once} | {:.4} | {:.4} | {psnr} | {extra} | {seed} |",
            r.name, r.shading_ms, r.light_ms, r.flip, r.flip_float
        ));
        if rates {
            s.push_str(&per_sample(r).map_or(" - |".into(), |p| format!(" {:.1}% |", 100.0 * p)));
        }
        if temporal {
            s.push_str(&r.temporal.map_or(" - |".into(), |t| format!(" {t:.5} |")));
        }
        s.push('\n');
    }
    s
}
