//! The error by region: each region's crop, FLIP over it, and the mean
//! squared error split into sampling, aggregation and their cross term.

use super::{Decomposition, ModeRow, Region};
use crate::measure::error_split;
use crate::scene::Scene;
use agaa_wgpu::{Mode, Output};
use glam::Vec3;

/// The crop rectangle of a region, as the render command's contact sheet
/// takes it (a sixteenth of the width, centred on the region's point).
pub fn crop_rect(scene: &Scene, w: u32, h: u32, at: Vec3) -> (u32, u32, u32) {
    let crop = (w / 16).max(8).min(w).min(h);
    let c = scene.camera.project(w, h, at);
    let x = (c.x as i64 - crop as i64 / 2).clamp(0, (w - crop) as i64) as u32;
    let y = (c.y as i64 - crop as i64 / 2).clamp(0, (h - crop) as i64) as u32;
    (x, y, crop)
}

/// FLIP's per-pixel error map of `test` against `reference`.
pub(super) fn flip_map(reference: &[Vec3], test: &[Vec3], w: u32, h: u32) -> Vec<f32> {
    let r = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(reference));
    let t = nv_flip::FlipImageRgb8::with_data(w, h, &crate::measure::to_rgb8(test));
    nv_flip::flip(r, t, crate::measure::PIXELS_PER_DEGREE).to_vec()
}

/// The mean of a per-pixel map over a crop (the whole image for `None`).
pub(super) fn mean_over(map: &[f32], w: u32, rect: Option<(u32, u32, u32)>) -> f64 {
    match rect {
        None => map.iter().map(|v| *v as f64).sum::<f64>() / map.len().max(1) as f64,
        Some((x0, y0, c)) => {
            let mut s = 0.0;
            for y in y0..y0 + c {
                for x in x0..x0 + c {
                    s += map[(y * w + x) as usize] as f64;
                }
            }
            s / (c * c) as f64
        }
    }
}

/// The whole image (`all`, no rectangle), then each of the scene's regions
/// and its crop rectangle.
pub fn regions(scene: &Scene, w: u32, h: u32) -> Vec<Region> {
    let mut regions: Vec<Region> = vec![("all".into(), None)];
    regions.extend(scene.regions.iter().map(|r| (r.name.to_string(), Some(crop_rect(scene, w, h, r.at)))));
    regions
}

pub(super) fn decompose(scene: &Scene, w: u32, h: u32, truth: &[Vec3], rows: &[ModeRow]) -> Vec<Decomposition> {
    let regions = regions(scene, w, h);
    let mut out = Vec::new();
    for row in rows.iter().filter(|r| r.mode.is_agaa() && r.prefilter && r.mode.output == Output::Samples) {
        let Some(ssaa) = rows.iter().find(|r| r.mode == Mode::ssaa(row.mode.samples) && r.prefilter) else { continue };
        let total = flip_map(truth, &row.display, w, h);
        let sampling = flip_map(truth, &ssaa.display, w, h);
        out.push(Decomposition {
            mode: row.name(),
            regions: regions
                .iter()
                .map(|(name, rect)| {
                    let r = rect.map_or((0, 0, w, h), |(x, y, c)| (x, y, c, c));
                    let split = error_split(truth, &ssaa.display, &row.display, w, r);
                    (name.clone(), split, mean_over(&total, w, *rect), mean_over(&sampling, w, *rect))
                })
                .collect(),
        });
    }
    out
}
