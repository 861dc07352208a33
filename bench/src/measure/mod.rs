//! Image error against the reference, and temporal instability.
//!
//! Everything is measured on what a display shows: the resolved,
//! tone-mapped image encoded to sRGB. FLIP (Andersson et al. 2020, "FLIP: A
//! Difference Evaluator for Alternating Images", HPG; the `nv-flip` binding
//! of NVIDIA's implementation) takes it as 8-bit sRGB; [`flip_unrounded`]
//! (this crate's [`flip::flip_float`]) takes the sRGB values before
//! rounding; PSNR takes the sRGB values in `[0, 1]`.

pub mod flip;
pub mod truth;

use crate::output::{Image, srgb_encode};
use glam::Vec3;

/// FLIP's default observer: a 0.7 m viewing distance from a 0.7 m wide
/// 3840-pixel monitor (67 pixels per degree), the value FLIP's authors
/// recommend when nothing else is known.
pub const PIXELS_PER_DEGREE: f32 = 67.0;

/// An image as a display shows it: sRGB values in `[0, 1]`, row-major.
pub fn display(image: &[Vec3]) -> Vec<Vec3> {
    image.iter().map(|c| Vec3::new(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z))).collect()
}

/// 8-bit sRGB bytes of a display image.
pub fn to_rgb8(display: &[Vec3]) -> Vec<u8> {
    display.iter().flat_map(|c| c.to_array().map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)).collect()
}

/// FLIP between `test` and `reference` (display images of `width × height`):
/// the mean error and the error map, colored with FLIP's magma LUT.
pub fn flip(reference: &[Vec3], test: &[Vec3], width: u32, height: u32) -> (f64, Image) {
    let r = nv_flip::FlipImageRgb8::with_data(width, height, &to_rgb8(reference));
    let t = nv_flip::FlipImageRgb8::with_data(width, height, &to_rgb8(test));
    let map = nv_flip::flip(r, t, PIXELS_PER_DEGREE);
    let mean = nv_flip::FlipPool::from_image(&map).mean() as f64;
    let colored = map.apply_color_lut(&nv_flip::magma_lut());
    (mean, Image { width, height, rgb: colored.to_vec() })
}

/// FLIP's mean of `test` against `reference` (display images) before 8-bit
/// rounding ([`flip::flip_float`]): the error without the quantization
/// floor that [`flip`]'s bytes carry.
pub fn flip_unrounded(reference: &[Vec3], test: &[Vec3], width: u32, height: u32) -> f64 {
    let map = flip::flip_float(reference, test, width, height, PIXELS_PER_DEGREE);
    map.iter().map(|v| *v as f64).sum::<f64>() / map.len().max(1) as f64
}

/// PSNR in dB of `test` against `reference` (display images, peak 1);
/// `f64::INFINITY` when they are identical.
pub fn psnr(reference: &[Vec3], test: &[Vec3]) -> f64 {
    let mse = reference.iter().zip(test).map(|(a, b)| (*a - *b).as_dvec3().length_squared()).sum::<f64>()
        / (3 * reference.len().max(1)) as f64;
    if mse == 0.0 { f64::INFINITY } else { -10.0 * mse.log10() }
}

/// Temporal instability of a sequence of display frames: the mean over
/// pixels and channels of the per-pixel standard deviation across frames.
/// A mode's instability is reported minus the reference's along the same
/// camera path, which moves too: what remains is flicker.
pub fn temporal_std(frames: &[Vec<Vec3>]) -> (f64, Vec<f64>) {
    let k = frames.len().max(1) as f64;
    let pixels = frames.first().map_or(0, |f| f.len());
    let mut per_pixel = vec![0.0; pixels];
    for (p, out) in per_pixel.iter_mut().enumerate() {
        let mean = frames.iter().map(|f| f[p].as_dvec3()).sum::<glam::DVec3>() / k;
        let var = frames.iter().map(|f| (f[p].as_dvec3() - mean).powf(2.0)).sum::<glam::DVec3>() / k;
        *out = (var.x.sqrt() + var.y.sqrt() + var.z.sqrt()) / 3.0;
    }
    let mean = per_pixel.iter().sum::<f64>() / pixels.max(1) as f64;
    (mean, per_pixel)
}

/// Flicker of a mode along a camera path against the ground truth along the
/// same path: the mean over pixels and channels of the per-pixel standard
/// deviation across frames of `mode − truth` (display values). The truth
/// moves too; what its difference from the mode does across frames is the
/// mode's own instability. 0 for a mode equal to the truth up to a constant.
pub fn flicker(mode: &[Vec<Vec3>], truth: &[Vec<Vec3>]) -> f64 {
    let diff: Vec<Vec<Vec3>> =
        mode.iter().zip(truth).map(|(m, t)| m.iter().zip(t).map(|(a, b)| *a - *b).collect()).collect();
    temporal_std(&diff).0
}

/// The mean squared error of AGAA against the truth split so that it adds
/// up: with `A` the AGAA image, `S` SSAA at the same N and `G` the truth
/// (display values), `|A − G|² = |S − G|² + |A − S|² + 2 (A − S)·(S − G)`
/// per pixel, each term's mean over pixels and channels.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ErrorSplit {
    /// `|A − G|²`: the mode's error.
    pub total: f64,
    /// `|S − G|²`: what the sample count costs.
    pub sampling: f64,
    /// `|A − S|²`: what aggregating costs.
    pub aggregation: f64,
    /// `2 (A − S)·(S − G)`: negative where aggregating moves toward the truth.
    pub cross: f64,
}

/// The [`ErrorSplit`] of `agaa` against `truth` through `ssaa`, over the
/// pixels `(x, y)` with `x0 ≤ x < x0 + w`, `y0 ≤ y < y0 + h` of images
/// `width` wide.
pub fn error_split(truth: &[Vec3], ssaa: &[Vec3], agaa: &[Vec3], width: u32, rect: (u32, u32, u32, u32)) -> ErrorSplit {
    let (x0, y0, w, h) = rect;
    let mut e = ErrorSplit::default();
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            let p = (y * width + x) as usize;
            let (g, s, a) = (truth[p].as_dvec3(), ssaa[p].as_dvec3(), agaa[p].as_dvec3());
            e.total += (a - g).length_squared();
            e.sampling += (s - g).length_squared();
            e.aggregation += (a - s).length_squared();
            e.cross += 2.0 * (a - s).dot(s - g);
        }
    }
    let n = (3 * w * h).max(1) as f64;
    ErrorSplit { total: e.total / n, sampling: e.sampling / n, aggregation: e.aggregation / n, cross: e.cross / n }
}
