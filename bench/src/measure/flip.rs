//! LDR-FLIP on float images, written here because `nv-flip`'s binding takes
//! 8-bit images only.
//!
//! A display image rounded to 8 bits carries a quantization floor: two
//! images a tenth of a step apart round to the same bytes in most pixels and
//! to bytes a whole step apart in the rest, and FLIP sees only the bytes.
//! This module computes FLIP (Andersson et al. 2020, "FLIP: A Difference
//! Evaluator for Alternating Images", HPG, §3–4) from the sRGB values in
//! `[0, 1]` before rounding, so that a mode's error can be read without that
//! floor. It follows the published algorithm step for step, in `f32` as
//! NVIDIA's implementation does, with its filters separated as that
//! implementation separates them, so that on 8-bit inputs it agrees with
//! `nv-flip` (`tests::matches_nv_flip_on_8_bit_inputs`), the oracle it is
//! checked against.
//!
//! The steps, for a reference and a test image:
//! 1. sRGB → linear RGB → XYZ (D65) → YCxCz, the opponent space FLIP
//!    filters in.
//! 2. Each channel convolved with the contrast sensitivity function of its
//!    channel (sums of Gaussians in visual degrees, FLIP's Table 1), the
//!    result clamped to the sRGB gamut, taken to CIELab, its chroma scaled by
//!    the Hunt effect (`0.01 L`) and the two images compared with HyAB.
//! 3. That colour difference raised to `q_c = 0.7` and mapped to `[0, 1]`
//!    piecewise at `p_c = 0.4` of the largest difference (green to blue),
//!    which maps to `p_t = 0.95`.
//! 4. Edges and points of the achromatic channel (`(Y + 16) / 116`): first
//!    and second derivatives of a Gaussian of standard deviation
//!    `0.5 w ppd` (`w = 0.082°`), their magnitudes compared, the larger
//!    difference over `√2` raised to `q_f = 0.5`.
//! 5. The error `ΔE_c^(1 − ΔE_f)`.
//!
//! Pixels outside the image are its nearest edge pixel (clamp to edge).

use glam::Vec3;

/// FLIP's colour exponent `q_c`.
const GQC: f32 = 0.7;
/// FLIP's colour breakpoint `p_c`, a share of the largest difference.
const GPC: f32 = 0.4;
/// FLIP's value `p_t` at that breakpoint.
const GPT: f32 = 0.95;
/// FLIP's feature width `w` in visual degrees.
const GW: f32 = 0.082;
/// FLIP's feature exponent `q_f`.
const GQF: f32 = 0.5;

/// The contrast sensitivity functions, one per YCxCz channel, each
/// `a₁ √(π/b₁) e^(−π² x²/b₁) + a₂ √(π/b₂) e^(−π² x²/b₂)` with `x` in
/// degrees (FLIP's Table 1; only the blue–yellow channel has a second
/// Gaussian).
const A1: [f32; 3] = [1.0, 1.0, 34.1];
const B1: [f32; 3] = [0.0047, 0.0053, 0.04];
const A2: f32 = 13.5;
const B2: f32 = 0.025;
/// The second Gaussian's width in the channels that have none: it enters
/// only the filter's radius (FLIP takes the largest `b` of all six).
const B2_UNUSED: f32 = 1.0e-5;

/// D65's white in XYZ and its inverse, the reference white of CIELab and
/// YCxCz (the values NVIDIA's implementation uses).
const WHITE: [f32; 3] = [0.950_428_55, 1.0, 1.088_900_4];
const INV_WHITE: [f32; 3] = [1.052_156_9, 1.0, 0.918_357_7];

fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

fn linear_to_xyz(c: [f32; 3]) -> [f32; 3] {
    // The sRGB primaries with D65 white, in the exact rational form.
    let m = [
        [10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0],
        [2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0],
        [1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0],
    ];
    m.map(|r: [f32; 3]| r[0] * c[0] + r[1] * c[1] + r[2] * c[2])
}

fn xyz_to_linear(c: [f32; 3]) -> [f32; 3] {
    let m = [
        [3.241_003_3, -1.537_398_9, -0.498_615_87],
        [-0.969_224_36, 1.875_930_1, 0.041_554_224],
        [0.055_639_423, -0.204_011_2, 1.057_148_9],
    ];
    m.map(|r: [f32; 3]| r[0] * c[0] + r[1] * c[1] + r[2] * c[2])
}

fn xyz_to_ycxcz(c: [f32; 3]) -> [f32; 3] {
    let (x, y, z) = (c[0] * INV_WHITE[0], c[1] * INV_WHITE[1], c[2] * INV_WHITE[2]);
    [116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)]
}

fn ycxcz_to_xyz(c: [f32; 3]) -> [f32; 3] {
    let y = (c[0] + 16.0) / 116.0;
    [(y + c[1] / 500.0) * WHITE[0], y * WHITE[1], (y - c[2] / 200.0) * WHITE[2]]
}

/// CIELab of an XYZ colour; its `a` and `b` scaled by the Hunt effect
/// (`0.01 L`), as FLIP compares them.
fn xyz_to_lab_hunt(c: [f32; 3]) -> [f32; 3] {
    let delta = 6.0_f32 / 29.0;
    let factor = 1.0 / (3.0 * delta * delta);
    let f = |t: f32| if t > delta * delta * delta { t.powf(1.0 / 3.0) } else { factor * t + 4.0 / 29.0 };
    let (x, y, z) = (f(c[0] * INV_WHITE[0]), f(c[1] * INV_WHITE[1]), f(c[2] * INV_WHITE[2]));
    let l = 116.0 * y - 16.0;
    [l, 0.01 * l * (500.0 * (x - y)), 0.01 * l * (200.0 * (y - z))]
}

/// HyAB: city-block in lightness, Euclidean in chroma.
fn hyab(a: [f32; 3], b: [f32; 3]) -> f32 {
    (a[0] - b[0]).abs() + ((a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])).sqrt()
}

/// The largest colour difference FLIP maps: green against blue, raised to
/// `q_c`.
fn max_difference() -> f32 {
    let lab = |c| xyz_to_lab_hunt(linear_to_xyz(c));
    hyab(lab([0.0, 1.0, 0.0]), lab([0.0, 0.0, 1.0])).powf(GQC)
}

/// The spatial filters, separated: columns 0 and 1 the luminance and
/// red–green channels' Gaussians (each normalized to sum 1), columns 2 and 3
/// the square roots of the blue–yellow channel's two Gaussians, normalized
/// together, so that the 2D filter of each is the outer product of its 1D
/// one and the blue–yellow filter the sum of two such products.
fn spatial_filters(ppd: f32) -> Vec<[f32; 4]> {
    let pi = std::f32::consts::PI;
    let b_max = B1.iter().chain(&[B2_UNUSED, B2_UNUSED, B2]).fold(0.0_f32, |m, b| m.max(*b));
    let radius = (3.0 * (b_max / (2.0 * pi * pi)).sqrt() * ppd).ceil() as i32;
    let g = |x2: f32, a: f32, b: f32| a * (pi / b).sqrt() * (-pi * pi * x2 / b).exp();
    let g_sqrt = |x2: f32, a: f32, b: f32| (a * (pi / b).sqrt()).sqrt() * (-pi * pi * x2 / b).exp();
    let mut taps: Vec<[f32; 4]> = (-radius..=radius)
        .map(|i| {
            let x = i as f32 / ppd;
            let x2 = x * x;
            [g(x2, A1[0], B1[0]), g(x2, A1[1], B1[1]), g_sqrt(x2, A1[2], B1[2]), g_sqrt(x2, A2, B2)]
        })
        .collect();
    let sum = taps.iter().fold([0.0_f32; 4], |s, t| [s[0] + t[0], s[1] + t[1], s[2] + t[2], s[3] + t[3]]);
    let cz = 1.0 / (sum[2] * sum[2] + sum[3] * sum[3]).sqrt();
    for t in &mut taps {
        *t = [t[0] / sum[0], t[1] / sum[1], t[2] * cz, t[3] * cz];
    }
    taps
}

/// The feature filter, separated: a Gaussian (summing to 1), its first
/// derivative and its second (positive and negative weights each summing
/// to ±1).
fn feature_filter(ppd: f32) -> Vec<[f32; 3]> {
    let sd = 0.5 * GW * ppd;
    let radius = (3.0 * sd).ceil() as i32;
    let taps: Vec<[f32; 3]> = (-radius..=radius)
        .map(|i| {
            let x = i as f32;
            let g = (-(x * x) / (2.0 * sd * sd)).exp();
            [g, -x * g, (x * x / (sd * sd) - 1.0) * g]
        })
        .collect();
    let (mut g, mut dp, mut dn, mut ddp, mut ddn) = (0.0_f32, 0.0_f32, 0.0_f32, 0.0_f32, 0.0_f32);
    for t in &taps {
        g += t[0];
        if t[1] > 0.0 {
            dp += t[1]
        } else {
            dn -= t[1]
        }
        if t[2] > 0.0 { ddp += t[2] } else { ddn -= t[2] }
    }
    taps.iter()
        .map(|t| [t[0] / g, t[1] / if t[1] > 0.0 { dp } else { dn }, t[2] / if t[2] > 0.0 { ddp } else { ddn }])
        .collect()
}

/// Convolves each row (`horizontal`) or each column of a `w × h` image of
/// `C` channels with `taps`, each tap's `K` weights applied to the channels
/// `pick` names, pixels outside taken from the nearest edge.
fn convolve<const C: usize, const T: usize, const K: usize>(
    image: &[[f32; C]],
    (w, h): (usize, usize),
    taps: &[[f32; T]],
    horizontal: bool,
    pick: impl Fn(&[f32; C], &[f32; T]) -> [f32; K],
) -> Vec<[f32; K]> {
    let r = (taps.len() / 2) as isize;
    let mut out = vec![[0.0_f32; K]; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0_f32; K];
            for (k, t) in taps.iter().enumerate() {
                let o = k as isize - r;
                let (xx, yy) = if horizontal {
                    ((x as isize + o).clamp(0, w as isize - 1) as usize, y)
                } else {
                    (x, (y as isize + o).clamp(0, h as isize - 1) as usize)
                };
                let v = pick(&image[yy * w + xx], t);
                for c in 0..K {
                    acc[c] += v[c];
                }
            }
            out[y * w + x] = acc;
        }
    }
    out
}

/// FLIP's per-pixel error map of `test` against `reference`, display images
/// (sRGB values, clamped to `[0, 1]` as FLIP's LDR input is) of
/// `width × height`, for an observer at `ppd` pixels per degree. Every value
/// is in `[0, 1]`.
pub fn flip_float(reference: &[Vec3], test: &[Vec3], width: u32, height: u32, ppd: f32) -> Vec<f32> {
    let size = (width as usize, height as usize);
    let ycxcz = |image: &[Vec3]| -> Vec<[f32; 3]> {
        image
            .iter()
            .map(|c| xyz_to_ycxcz(linear_to_xyz(c.clamp(Vec3::ZERO, Vec3::ONE).to_array().map(srgb_to_linear))))
            .collect()
    };
    let (r, t) = (ycxcz(reference), ycxcz(test));

    // Colour: the CSF filters separated (luminance, red–green, and the two
    // halves of blue–yellow), rows then columns.
    let spatial = spatial_filters(ppd);
    let filtered = |image: &[[f32; 3]]| -> Vec<[f32; 3]> {
        let rows = convolve(image, size, &spatial, true, |p, k: &[f32; 4]| {
            [k[0] * p[0], k[1] * p[1], k[2] * p[2], k[3] * p[2]]
        });
        convolve(&rows, size, &spatial, false, |p, k: &[f32; 4]| [k[0] * p[0], k[1] * p[1], k[2] * p[2], k[3] * p[3]])
            .iter()
            .map(|p| {
                let rgb = xyz_to_linear(ycxcz_to_xyz([p[0], p[1], p[2] + p[3]])).map(|v| v.clamp(0.0, 1.0));
                xyz_to_lab_hunt(linear_to_xyz(rgb))
            })
            .collect()
    };
    let cmax = max_difference();
    let pccmax = GPC * cmax;
    let color: Vec<f32> = filtered(&r)
        .iter()
        .zip(filtered(&t))
        .map(|(a, b)| {
            let d = hyab(*a, b).powf(GQC);
            if d < pccmax { d * (GPT / pccmax) } else { GPT + ((d - pccmax) / (cmax - pccmax)) * (1.0 - GPT) }
        })
        .collect();

    // Features of the achromatic channel: rows give (d/dx, d²/dx², G) of
    // each row, columns then G of the first two and (d/dy, d²/dy²) of the
    // third.
    let feature = feature_filter(ppd);
    let features = |image: &[[f32; 3]]| -> Vec<[f32; 2]> {
        let gray: Vec<[f32; 1]> = image.iter().map(|p| [p[0] * (1.0 / 116.0) + 16.0 / 116.0]).collect();
        let rows = convolve(&gray, size, &feature, true, |p, k| [k[1] * p[0], k[2] * p[0], k[0] * p[0]]);
        convolve(&rows, size, &feature, false, |p, k| [k[0] * p[0], k[1] * p[2], k[0] * p[1], k[2] * p[2]])
            .iter()
            .map(|p| [(p[0] * p[0] + p[1] * p[1]).sqrt(), (p[2] * p[2] + p[3] * p[3]).sqrt()])
            .collect()
    };
    features(&r)
        .iter()
        .zip(features(&t))
        .zip(color)
        .map(|((a, b), c)| {
            let f = (std::f32::consts::FRAC_1_SQRT_2 * (a[0] - b[0]).abs().max((a[1] - b[1]).abs())).powf(GQF);
            c.powf(1.0 - f)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{PIXELS_PER_DEGREE, to_rgb8};

    /// A test image with what FLIP responds to: smooth gradients, hard
    /// edges, isolated points and saturated colour.
    fn pattern(w: u32, h: u32, shift: f32) -> Vec<Vec3> {
        (0..w * h)
            .map(|i| {
                let (x, y) = ((i % w) as f32, (i / w) as f32);
                let smooth = Vec3::new(x / w as f32, y / h as f32, 0.5 + 0.5 * (0.3 * x + shift).sin());
                let edge = if (x + shift) as u32 % 17 < 8 { Vec3::new(0.9, 0.1, 0.2) } else { Vec3::ZERO };
                let point = if (i * 2654435761) % 97 == 0 { Vec3::ONE } else { Vec3::ZERO };
                (0.6 * smooth + 0.3 * edge + point).clamp(Vec3::ZERO, Vec3::ONE)
            })
            .collect()
    }

    fn quantized(image: &[Vec3]) -> Vec<Vec3> {
        to_rgb8(image).chunks(3).map(|c| Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) / 255.0).collect()
    }

    fn nv(reference: &[Vec3], test: &[Vec3], w: u32, h: u32) -> Vec<f32> {
        let r = nv_flip::FlipImageRgb8::with_data(w, h, &to_rgb8(reference));
        let t = nv_flip::FlipImageRgb8::with_data(w, h, &to_rgb8(test));
        nv_flip::flip(r, t, PIXELS_PER_DEGREE).to_vec()
    }

    /// On images already rounded to 8 bits, the float FLIP is NVIDIA's.
    /// The two sum the same terms in the same order in `f32`; what differs
    /// is the compiler's contraction and libm's last bit, each a few ULP of
    /// a filtered value, which the powers carry to about `1e-6` of an error
    /// in `[0, 1]`; the bound allows ten times that. A wrong constant, tap
    /// or step moves the map by far more (a 1% change of `w` by 7e-3).
    #[test]
    fn matches_nv_flip_on_8_bit_inputs() {
        let (w, h) = (96, 64);
        let r = quantized(&pattern(w, h, 0.0));
        let t = quantized(&pattern(w, h, 1.5));
        let ours = flip_float(&r, &t, w, h, PIXELS_PER_DEGREE);
        let theirs = nv(&r, &t, w, h);
        let worst = ours.iter().zip(&theirs).map(|(a, b)| (a - b).abs()).fold(0.0_f32, f32::max);
        let mean = theirs.iter().sum::<f32>() / theirs.len() as f32;
        assert!(mean > 0.05, "the pattern must differ visibly: mean {mean}");
        assert!(worst < 1e-5, "largest per-pixel difference from nv-flip {worst}");
    }

    /// Below half an 8-bit step the bytes do not change, so 8-bit FLIP sees
    /// nothing; the float FLIP sees the difference. On a flat grey the
    /// filters are the identity (each sums to 1), grey has no chroma and
    /// no features, so the error is the lightness difference alone,
    /// `(ΔL*)^q_c · p_t / (p_c · c_max)`, computed here in f64 from the CIE
    /// definitions (`c_max`, green against blue, from its own closed form).
    #[test]
    fn sees_what_8_bit_rounding_hides() {
        let (w, h) = (48, 32);
        let (a, b) = (100.0 / 255.0, 100.4 / 255.0);
        let r: Vec<Vec3> = vec![Vec3::splat(a); (w * h) as usize];
        let t: Vec<Vec3> = vec![Vec3::splat(b); (w * h) as usize];
        assert!(nv(&r, &t, w, h).iter().all(|v| *v == 0.0));

        let lin = |c: f64| ((c + 0.055) / 1.055).powf(2.4);
        // Grey's XYZ over the white's is its linear value: L* = 116 ∛Y − 16.
        let l = |c: f64| 116.0 * lin(c).cbrt() - 16.0;
        let lab = |rgb: [f64; 3]| {
            let xyz = [
                (0.4124564 * rgb[0] + 0.3575761 * rgb[1] + 0.1804375 * rgb[2]) / 0.95047,
                0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2],
                (0.0193339 * rgb[0] + 0.1191920 * rgb[1] + 0.9503041 * rgb[2]) / 1.08883,
            ]
            .map(f64::cbrt);
            let l = 116.0 * xyz[1] - 16.0;
            [l, 0.01 * l * 500.0 * (xyz[0] - xyz[1]), 0.01 * l * 200.0 * (xyz[1] - xyz[2])]
        };
        let (g, bl) = (lab([0.0, 1.0, 0.0]), lab([0.0, 0.0, 1.0]));
        let cmax = ((g[0] - bl[0]).abs() + ((g[1] - bl[1]).powi(2) + (g[2] - bl[2]).powi(2)).sqrt()).powf(0.7);
        let expected = (l(b as f64) - l(a as f64)).abs().powf(0.7) * 0.95 / (0.4 * cmax);

        // 1e-3 relative: ΔL* ≈ 0.08 is a difference of two L* ≈ 42 in f32
        // (1e-4 of it), and this f64 form takes the sRGB matrix to 7
        // digits where FLIP takes it as exact rationals (1e-4 in c_max).
        let ours = flip_float(&r, &t, w, h, PIXELS_PER_DEGREE);
        for v in &ours {
            assert!((*v as f64 - expected).abs() < 1e-3 * expected, "{v} against {expected}");
        }
        assert!(flip_float(&r, &r, w, h, PIXELS_PER_DEGREE).iter().all(|v| *v == 0.0));
    }
}
