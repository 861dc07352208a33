//! Image error against the reference, and temporal instability.
//!
//! Everything is measured on what a display shows: the resolved,
//! tone-mapped image encoded to sRGB. FLIP (Andersson et al. 2020, "FLIP: A
//! Difference Evaluator for Alternating Images", HPG; the `nv-flip` binding
//! of NVIDIA's implementation) takes it as 8-bit sRGB; PSNR takes the sRGB
//! values in `[0, 1]`.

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
