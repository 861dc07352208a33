//! The clustering metric measured on what it is for: the error of lighting
//! an aggregate instead of its samples.
//!
//! Rerun and print the table with
//! `cargo test -p agaa-math --test all cluster_study -- --nocapture`. The
//! test also checks that `math/src/cluster/study.md`, the table
//! `math/src/cluster.rs`'s docs point to, is what this run writes;
//! `AGAA_BLESS=1 cargo test -p agaa-math --test all cluster_study` writes
//! it after a change.
//!
//! Random pixels (1080p, 60° vertical field of view) of four kinds, N ∈ {2,
//! 4, 8, 16} jittered samples each:
//! - `edge`: two planes at a depth gap (2% to 300%), a silhouette line through
//!   the pixel, independent normals and materials;
//! - `bump`: one plane with a normal map (sinusoidal bumps up to 35°, 0.3 to 2
//!   periods per pixel), one material;
//! - `crease`: two planes through one line across the pixel, normals 10° to
//!   120° apart, depth continuous, one material;
//! - `models`: one plane, two materials of different shading models split by
//!   a line (a decal).
//!
//! Each pixel is lit by one directional light and three point lights (inverse
//! square falloff, 5% to 200% of the view depth from the surface), one at a
//! time. The SSAA reference shades every sample (its own position, normal,
//! material) and resolves the tone-mapped mean `Σ T(cᵢ)/N` (Karis; the
//! seed's resolve); AGAA shades each aggregate once (`aggregate`, SGGX
//! lobes, position rebuilt at the pixel centre) and resolves `Σ_k (n_k/N)
//! T(c_k)`. The error is the largest channel of |AGAA − SSAA|, on
//! display-referred values in [0, 1): what the viewer sees, bounded, and not
//! dominated by the HDR peaks of glossy highlights that the tone map and the
//! seed's resolve compress anyway.
//!
//! Partitions compared per pixel: the library's `assign_clusters` (two
//! farthest-point sweeps); the farthest of all pairs as seeds, under the
//! library's metric and alternatives; Lloyd refinements; and, for N ≤ 8,
//! the best of all 2^(N−1) partitions for that pixel and light (an oracle
//! that knows the lights, the floor any metric can reach).

use agaa_math::aggregate::{NdfMode, PixelCentre, aggregate};
use agaa_math::brdf::standard_shading;
use agaa_math::cluster::{ClusterParams, Clusters, SplitCriterion, assign_clusters, cluster_distance};
use agaa_math::gbuffer::GSample;
use agaa_math::tonemap::tonemap_karis;
use agaa_math::view::view_position;
use glam::{DVec3, Vec2, Vec3};

use super::support::SplitMix;

const WIDTH: f64 = 1920.0;
const HEIGHT: f64 = 1080.0;
/// Exposure applied before the tone map: a lit white Lambert surface under
/// unit irradiance maps to T(2/π) ≈ 0.39.
const EXPOSURE: f32 = 2.0;

/// One pixel: its centre, its samples and their view-space positions.
struct Pixel {
    kind: &'static str,
    centre: PixelCentre,
    samples: Vec<GSample>,
    positions: Vec<Vec3>,
}

/// A light: a direction toward it (directional) or a position (point).
#[derive(Clone, Copy)]
enum Light {
    Directional(Vec3),
    Point(Vec3, f32),
}

impl Light {
    /// Direction toward the light from `p` and the irradiance there.
    fn at(self, p: Vec3) -> (Vec3, f32) {
        match self {
            Light::Directional(l) => (l, 1.0),
            Light::Point(q, intensity) => {
                let d = q - p;
                (d.normalize(), intensity / d.length_squared())
            }
        }
    }
}

fn tan_half_fov() -> Vec2 {
    let ty = (30.0f64).to_radians().tan();
    Vec2::new((ty * WIDTH / HEIGHT) as f32, ty as f32)
}

/// A unit vector within `max_angle` of `axis`, uniform in solid angle.
fn within(rng: &mut SplitMix, axis: DVec3, max_angle: f64) -> DVec3 {
    let z = rng.range(max_angle.cos(), 1.0);
    let phi = rng.range(0.0, core::f64::consts::TAU);
    let t = axis.any_orthonormal_vector();
    let b = axis.cross(t);
    let r = (1.0 - z * z).max(0.0).sqrt();
    (axis * z + (t * phi.cos() + b * phi.sin()) * r).normalize()
}

/// A random material: base color, metallic, roughness R (α² = R⁴).
fn material(rng: &mut SplitMix, model: u32) -> GSample {
    let base = Vec3::new(rng.range(0.05, 1.0) as f32, rng.range(0.05, 1.0) as f32, rng.range(0.05, 1.0) as f32);
    let metallic = if rng.uniform() < 0.3 { 1.0 } else { 0.0 };
    let r = rng.range(0.15, 1.0);
    GSample::new(Vec3::Z, 1.0, r.powi(4) as f32, model).with_material(base, metallic, 0.5)
}

/// Depth along the ray through `ndc` to the plane through `p0` with normal `n`.
fn depth_on_plane(ndc: Vec2, tan: Vec2, p0: DVec3, n: DVec3) -> f64 {
    let d = DVec3::new(ndc.x as f64 * tan.x as f64, ndc.y as f64 * tan.y as f64, -1.0);
    n.dot(p0) / n.dot(d)
}

fn random_pixel(rng: &mut SplitMix, kind: &'static str, n: usize) -> Pixel {
    let tan = tan_half_fov();
    let ndc = Vec2::new(rng.range(-0.9, 0.9) as f32, rng.range(-0.9, 0.9) as f32);
    let centre = PixelCentre { ndc, tan_half_fov: tan };
    let pixel = Vec2::new((2.0 / WIDTH) as f32, (2.0 / HEIGHT) as f32);
    let z0 = rng.log_range(0.5, 50.0);
    let p0 = view_position(ndc, z0 as f32, tan).as_dvec3();
    let to_eye = (-p0).normalize();
    // Sample positions: uniform jitter in the pixel.
    let offsets: Vec<Vec2> =
        (0..n).map(|_| Vec2::new(rng.range(-0.5, 0.5) as f32, rng.range(-0.5, 0.5) as f32)).collect();
    // A line through the pixel for the two-surface kinds.
    let angle = rng.range(0.0, core::f64::consts::PI);
    let line = Vec2::new(angle.cos() as f32, angle.sin() as f32);
    let shift = rng.range(-0.35, 0.35) as f32;
    let side = |o: Vec2| o.dot(line) > shift;
    let mut samples = Vec::with_capacity(n);
    let mut positions = Vec::with_capacity(n);
    let mat_a = material(rng, 0);
    let mat_b = material(rng, if kind == "models" { 1 } else { 0 });
    let n_a = within(rng, to_eye, 70f64.to_radians());
    let (n_b, p_b) = match kind {
        "edge" => (within(rng, to_eye, 70f64.to_radians()), p0 * (1.0 + rng.log_range(0.02, 3.0))),
        "crease" => {
            // Rotate n_a about an axis in its plane by 10° to 120°, clamped to face the eye.
            let axis = n_a.any_orthonormal_vector();
            let turn = rng.range(10.0, 120.0).to_radians();
            let nb = (n_a * turn.cos() + axis.cross(n_a) * turn.sin()).normalize();
            let nb = if nb.dot(to_eye) < 0.1 { (nb + to_eye * (0.1 - nb.dot(to_eye))).normalize() } else { nb };
            (nb, p0)
        }
        _ => (n_a, p0),
    };
    // The crease line is the planes' intersection through p0: a sample is on
    // plane A when its ray passes on n_a's side of the plane (eye, p0, line).
    let crease_normal = p0.cross(n_a.cross(n_b));
    let bump_freq = rng.range(0.3, 2.0) * core::f64::consts::TAU;
    let bump_amp = rng.range(5.0, 35.0).to_radians();
    let bump_phase = (rng.range(0.0, 6.3), rng.range(0.0, 6.3));
    let bump_dir = Vec2::new(rng.range(-1.0, 1.0) as f32, rng.range(-1.0, 1.0) as f32).normalize_or(Vec2::X);
    for o in &offsets {
        let s_ndc = ndc + *o * pixel;
        let ray = DVec3::new(s_ndc.x as f64 * tan.x as f64, s_ndc.y as f64 * tan.y as f64, -1.0);
        let on_b = match kind {
            "crease" => ray.dot(crease_normal) * n_b.dot(crease_normal.cross(p0)).signum() < 0.0,
            "edge" | "models" => side(*o),
            _ => false,
        };
        let (mat, normal, plane_p, plane_n) = if on_b { (mat_b, n_b, p_b, n_b) } else { (mat_a, n_a, p0, n_a) };
        let depth = depth_on_plane(s_ndc, tan, plane_p, plane_n);
        let normal = if kind == "bump" {
            // A normal map: tilt by amp·sin along one direction, cos along the other.
            let t = normal.any_orthonormal_vector();
            let b = normal.cross(t);
            let u = (o.dot(bump_dir) as f64) * bump_freq;
            let v = (o.perp_dot(bump_dir) as f64) * bump_freq;
            let tilt =
                DVec3::ZERO + t * (bump_amp * (u + bump_phase.0).sin()) + b * (bump_amp * (v + bump_phase.1).cos());
            (normal + tilt).normalize()
        } else {
            normal
        };
        let mut s = mat;
        s.normal = normal.as_vec3();
        s.depth = depth as f32;
        samples.push(s);
        positions.push(view_position(s_ndc, depth as f32, tan));
    }
    Pixel { kind, centre, samples, positions }
}

fn random_lights(rng: &mut SplitMix, px: &Pixel) -> Vec<Light> {
    let p0 = px.positions[0].as_dvec3();
    let facing = px.samples[0].normal.as_dvec3();
    let mut lights = vec![Light::Directional(within(rng, facing, 80f64.to_radians()).as_vec3())];
    for _ in 0..3 {
        let dist = rng.log_range(0.05, 2.0) * (-p0.z);
        let dir = within(rng, facing, 80f64.to_radians());
        // Unit irradiance at the first sample.
        lights.push(Light::Point((p0 + dir * dist).as_vec3(), (dist * dist) as f32));
    }
    lights
}

/// Radiance of a surface point lit by `light`, exposed.
fn lit(dc: Vec3, sc: Vec3, a2: f32, n: Vec3, p: Vec3, light: Light) -> Vec3 {
    let v = (-p).normalize();
    let (l, e) = light.at(p);
    standard_shading(dc, sc, a2, n, v, l) * (e * EXPOSURE)
}

/// The SSAA reference: the tone-mapped mean over samples.
fn ssaa(px: &Pixel, light: Light) -> Vec3 {
    let sum: Vec3 = px
        .samples
        .iter()
        .zip(&px.positions)
        .map(|(s, p)| {
            let dc = agaa_math::brdf::diffuse_color(s.base_color, s.metallic);
            let sc = agaa_math::brdf::specular_color(s.base_color, s.metallic, s.specular);
            tonemap_karis(lit(dc, sc, s.a2_widened, s.normal, *p, light))
        })
        .sum();
    sum / px.samples.len() as f32
}

/// AGAA with the partition `mask` (bit i: sample i in aggregate 1).
fn agaa(px: &Pixel, mask: u32, lights: &[Light]) -> Vec<Vec3> {
    let n = px.samples.len() as u32;
    let ones = mask.count_ones();
    let model_of =
        |k: u32| px.samples.iter().enumerate().find(|(i, _)| (mask >> i) & 1 == k).map_or(0, |(_, s)| s.shading_model);
    let clusters =
        Clusters { sample_count: n, mask, models: [model_of(0), model_of(1)], counts: [n - ones, ones], demoted: 0 };
    let aggs: Vec<_> = (0..2).filter_map(|k| aggregate(&px.samples, &clusters, k, NdfMode::Sggx, px.centre)).collect();
    lights
        .iter()
        .map(|&light| {
            aggs.iter()
                .map(|a| {
                    let c = lit(a.diffuse_color, a.specular_color, a.lobe.a2_iso, a.lobe.normal, a.position, light);
                    tonemap_karis(c) * (a.sample_count as f32 / n as f32)
                })
                .sum()
        })
        .collect()
}

fn error(a: Vec3, b: Vec3) -> f64 {
    (a - b).abs().max_element() as f64
}

/// The library's farthest-pair rule with another metric: one model per
/// aggregate; one aggregate if every pair is within `threshold`; otherwise
/// the farthest pair seeds the two and each sample joins its nearer seed.
fn farthest_pair(px: &Pixel, dist: &dyn Fn(&GSample, &GSample) -> f32, threshold: f32) -> u32 {
    let s = &px.samples;
    let m0 = s[0].shading_model;
    if s.iter().any(|x| x.shading_model != m0) {
        return s.iter().enumerate().filter(|(_, x)| x.shading_model != m0).fold(0, |m, (i, _)| m | 1 << i);
    }
    let mut best = (0, 0, -1.0f32);
    for i in 0..s.len() {
        for j in i + 1..s.len() {
            let d = dist(&s[i], &s[j]);
            if d > best.2 {
                best = (i, j, d);
            }
        }
    }
    if best.2 <= threshold {
        return 0;
    }
    let (a, b) = (best.0, best.1);
    s.iter().enumerate().filter(|(_, x)| dist(x, &s[b]) < dist(x, &s[a])).fold(0, |m, (i, _)| m | 1 << i)
}

/// The library's `assign_clusters` with an adaptive rule.
fn assign(px: &Pixel, split_threshold: f32, criterion: SplitCriterion) -> u32 {
    assign_clusters(&px.samples, ClusterParams { split_threshold, criterion }).unwrap().mask
}

/// Refines a 2-partition by Lloyd (k-means) steps: each aggregate's centre
/// is its mean depth and normalized mean normal, each sample joins the
/// nearer centre by the library's metric.
fn lloyd(px: &Pixel, mut mask: u32, steps: usize) -> u32 {
    let s = &px.samples;
    if mask == 0 || s.iter().any(|x| x.shading_model != s[0].shading_model) {
        return mask;
    }
    let d = |a: &GSample, b: &GSample| {
        cluster_distance(a.shading_model, a.depth, a.normal, b.shading_model, b.depth, b.normal)
    };
    for _ in 0..steps {
        let centre = |k: u32| {
            let m: Vec<&GSample> = s.iter().enumerate().filter(|(i, _)| (mask >> i) & 1 == k).map(|(_, x)| x).collect();
            let mut c = *m[0];
            c.depth = m.iter().map(|x| x.depth).sum::<f32>() / m.len() as f32;
            c.normal = m.iter().map(|x| x.normal).sum::<Vec3>().normalize_or(Vec3::Z);
            c
        };
        let (c0, c1) = (centre(0), centre(1));
        let next = s.iter().enumerate().filter(|(_, x)| d(x, &c1) < d(x, &c0)).fold(0u32, |m, (i, _)| m | 1 << i);
        if next == 0 || next.count_ones() == s.len() as u32 || next == mask {
            break;
        }
        mask = next;
    }
    mask
}

/// The previous metric: the squared chord (1 − cos θ)/2 = |n_a − n_b|²/4
/// over 0.05 (also one unit at 25.8°), with a split threshold of 1. Not a
/// metric: at 0°, 45°, 90° the squared chords are 0.146 + 0.146 < 0.5.
fn squared_chord_distance(a: &GSample, b: &GSample) -> f32 {
    if a.shading_model != b.shading_model {
        return agaa_math::cluster::CLUSTER_INCOMPATIBLE;
    }
    let scale = a.depth.abs().max(b.depth.abs()).max(f32::MIN_POSITIVE);
    let dz = ((a.depth - b.depth).abs() / scale).clamp(0.0, 1.0);
    let dn = (0.25 * (a.normal - b.normal).length_squared()).clamp(0.0, 1.0);
    dz / 0.01 + dn / 0.05
}

/// The chosen metric written out here (the library's `cluster_distance`):
/// the chord |n_a − n_b|/2 = sin(θ/2) over √0.05.
fn chord_distance(a: &GSample, b: &GSample) -> f32 {
    if a.shading_model != b.shading_model {
        return agaa_math::cluster::CLUSTER_INCOMPATIBLE;
    }
    let scale = a.depth.abs().max(b.depth.abs()).max(f32::MIN_POSITIVE);
    let dz = ((a.depth - b.depth).abs() / scale).clamp(0.0, 1.0);
    let dn = (0.5 * (a.normal - b.normal).length()).clamp(0.0, 1.0);
    dz / 0.01 + dn / 0.05f32.sqrt()
}

/// Alternative metric: the chord over the lobes' width, so that rough
/// samples tolerate more normal spread (not a metric: the scale depends on
/// the pair).
fn rough_distance(a: &GSample, b: &GSample) -> f32 {
    if a.shading_model != b.shading_model {
        return agaa_math::cluster::CLUSTER_INCOMPATIBLE;
    }
    let scale = a.depth.abs().max(b.depth.abs()).max(f32::MIN_POSITIVE);
    let dz = ((a.depth - b.depth).abs() / scale).clamp(0.0, 1.0);
    let width = 0.5 * (a.a2_widened.sqrt().sqrt() + b.a2_widened.sqrt().sqrt());
    let dn = (0.5 * (a.normal - b.normal).length()).clamp(0.0, 1.0) / (0.1 + width);
    dz / 0.01 + dn / (0.05f32.sqrt() / 0.6)
}

struct Row {
    n: usize,
    /// Per method, per (pixel, light).
    errors: Vec<Vec<f64>>,
    /// The kind of each (pixel, light).
    kinds: Vec<&'static str>,
    /// Share of pixels each heuristic lights once (one aggregate).
    lit_once: [f64; 12],
}

/// The partitions compared, in table order.
const METHODS: [&str; 14] = [
    "previous",
    "sq. chord t=0",
    "chord t=1",
    "farthest pair",
    "assign_clusters",
    "rough t=0",
    "+1 Lloyd",
    "+3 Lloyd",
    "sweeps t=1",
    "lobe k=0.5",
    "lobe k=1",
    "lobe k=2",
    "best per pixel",
    "best per light",
];
/// Column of the library's `assign_clusters`, of the previous heuristics
/// (the squared chord at threshold 1; the farthest of all pairs, O(N²),
/// that the two O(N) sweeps replaced) and of the floor.
const CHOSEN: usize = 4;
const PREVIOUS: usize = 0;
const FARTHEST_PAIR: usize = 3;
const BEST_PER_PIXEL: usize = 12;
/// Columns of the adaptive rules: the sweeps with the distance threshold 1
/// (the pipeline's `Split::Distance`) and with the lobe criterion at
/// κ = 0.5 (its `Split::Lobe`), 1, 2.
const DISTANCE: usize = 8;
const LOBE: usize = 9;

fn study(n: usize, pixels_per_kind: usize, seed: u64) -> Row {
    let mut rng = SplitMix(seed ^ n as u64);
    let mut errors = vec![Vec::new(); METHODS.len()];
    let mut kinds = Vec::new();
    let (mut lit_once, mut pixels) = ([0usize; 12], 0usize);
    for kind in ["edge", "bump", "crease", "models"] {
        for _ in 0..pixels_per_kind {
            let px = random_pixel(&mut rng, kind, n);
            let lights = random_lights(&mut rng, &px);
            let reference: Vec<Vec3> = lights.iter().map(|&l| ssaa(&px, l)).collect();
            kinds.extend(lights.iter().map(|_| px.kind));
            let masks = [
                farthest_pair(&px, &squared_chord_distance, 1.0),
                farthest_pair(&px, &squared_chord_distance, 0.0),
                farthest_pair(&px, &chord_distance, 1.0),
                farthest_pair(&px, &chord_distance, 0.0),
                assign_clusters(&px.samples, ClusterParams::default()).unwrap().mask,
                farthest_pair(&px, &rough_distance, 0.0),
                lloyd(&px, assign_clusters(&px.samples, ClusterParams::default()).unwrap().mask, 1),
                lloyd(&px, assign_clusters(&px.samples, ClusterParams::default()).unwrap().mask, 3),
                assign(&px, 1.0, SplitCriterion::Distance),
                assign(&px, 0.5, SplitCriterion::Lobe),
                assign(&px, 1.0, SplitCriterion::Lobe),
                assign(&px, 2.0, SplitCriterion::Lobe),
            ];
            for (k, &mask) in masks.iter().enumerate() {
                lit_once[k] += (mask == 0) as usize;
            }
            pixels += 1;
            for (k, &mask) in masks.iter().enumerate() {
                let got = agaa(&px, mask, &lights);
                errors[k].extend(got.iter().zip(&reference).map(|(g, r)| error(*g, *r)));
            }
            if n <= 8 {
                // The best partition per light, and the best one partition for
                // all four lights of the pixel (sample 0 in aggregate 0; mask 0
                // is one aggregate).
                let mut best = vec![f64::INFINITY; lights.len()];
                let mut best_pixel = (f64::INFINITY, Vec::new());
                for mask in 0..1u32 << (n - 1) {
                    let mask = mask << 1;
                    let mixes = px.samples.iter().enumerate().any(|(i, s)| {
                        px.samples
                            .iter()
                            .enumerate()
                            .any(|(j, t)| (mask >> i) & 1 == (mask >> j) & 1 && s.shading_model != t.shading_model)
                    });
                    if mixes {
                        continue;
                    }
                    let e: Vec<f64> =
                        agaa(&px, mask, &lights).iter().zip(&reference).map(|(g, r)| error(*g, *r)).collect();
                    for (b, x) in best.iter_mut().zip(&e) {
                        *b = b.min(*x);
                    }
                    let total: f64 = e.iter().sum();
                    if total < best_pixel.0 {
                        best_pixel = (total, e);
                    }
                }
                errors[BEST_PER_PIXEL].extend(best_pixel.1);
                errors[BEST_PER_PIXEL + 1].extend(best);
            }
        }
    }
    Row { n, errors, kinds, lit_once: lit_once.map(|c| c as f64 / pixels as f64) }
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

fn p99(x: &[f64]) -> f64 {
    let mut v = x.to_vec();
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * 0.99) as usize]
}

/// Where the study's table goes: `math/src/cluster.rs`'s docs point to it.
const STUDY_MD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src/cluster/study.md");

/// The study as Markdown: every figure behind what `math/src/cluster.rs` concludes.
fn study_markdown(rows: &[Row]) -> String {
    let cell = |e: &[f64]| if e.is_empty() { "–".to_string() } else { format!("{:.5} / {:.4}", mean(e), p99(e)) };
    let mut s = String::from(
        "<!-- Written by math/tests/all/cluster_study.rs: `AGAA_BLESS=1 cargo test -p agaa-math --test all cluster_study`. Do not edit. -->\n\n",
    );
    s.push_str("Shading error |AGAA − SSAA| on tone-mapped values (largest channel), mean / p99 over 600 pixels × 4 lights per N (150 pixels of each kind). \"Best\" is brute force over every partition that keeps shading models apart, knowing the lights: a floor, not a heuristic (N ≤ 8).\n\n");
    s.push_str(&format!("| N | pixels | {} |\n|---|---|{}\n", METHODS.join(" | "), "---|".repeat(METHODS.len())));
    for r in rows {
        let all: Vec<String> = r.errors.iter().map(|e| cell(e)).collect();
        s.push_str(&format!("| {} | all | {} |\n", r.n, all.join(" | ")));
        for kind in ["edge", "bump", "crease", "models"] {
            let cells: Vec<String> = r
                .errors
                .iter()
                .map(|e| {
                    let e: Vec<f64> = e.iter().zip(&r.kinds).filter(|(_, k)| **k == kind).map(|(x, _)| *x).collect();
                    cell(&e)
                })
                .collect();
            s.push_str(&format!("| {} | {kind} | {} |\n", r.n, cells.join(" | ")));
        }
        let once: Vec<String> = r.lit_once.iter().map(|f| format!("{:.0}%", 100.0 * f)).collect();
        s.push_str(&format!("| {} | lit once | {} | – | – |\n", r.n, once.join(" | ")));
    }
    let ratio = |num: usize, den: usize, r: &Row, kind: Option<&str>, p: fn(&[f64]) -> f64| {
        let pick = |k: usize| -> Vec<f64> {
            r.errors[k].iter().zip(&r.kinds).filter(|(_, x)| kind.is_none_or(|kd| **x == kd)).map(|(e, _)| *e).collect()
        };
        format!("{:.2}", p(&pick(num)) / p(&pick(den)))
    };
    let line = |what: &str, num: usize, den: usize, kind: Option<&str>, p: fn(&[f64]) -> f64, upto: usize| {
        let cells: Vec<String> = rows
            .iter()
            .filter(|r| r.n <= upto)
            .map(|r| format!("{} at N = {}", ratio(num, den, r, kind, p), r.n))
            .collect();
        format!("- {what}: {}\n", cells.join(", "))
    };
    s.push_str("\nRatios of the means (and p99s) above:\n\n");
    s.push_str(&line(
        "`assign_clusters` over the best partition per pixel, mean",
        CHOSEN,
        BEST_PER_PIXEL,
        None,
        mean,
        8,
    ));
    s.push_str(&line(
        "the squared chord over the chord, farthest pair at threshold 0, mean",
        1,
        FARTHEST_PAIR,
        None,
        mean,
        16,
    ));
    s.push_str(&line(
        "threshold 1 over threshold 0 (chord) on creases, mean",
        2,
        FARTHEST_PAIR,
        Some("crease"),
        mean,
        16,
    ));
    s.push_str(&line(
        "`assign_clusters` (two sweeps) over the farthest pair, mean",
        CHOSEN,
        FARTHEST_PAIR,
        None,
        mean,
        16,
    ));
    s.push_str(&line(
        "`assign_clusters` (two sweeps) over the farthest pair, p99",
        CHOSEN,
        FARTHEST_PAIR,
        None,
        p99,
        16,
    ));
    s.push_str(&line("one Lloyd step over `assign_clusters`, mean", 6, CHOSEN, None, mean, 16));
    s.push_str(&line("three Lloyd steps over `assign_clusters`, mean", 7, CHOSEN, None, mean, 16));
    s.push_str(&line("three Lloyd steps over `assign_clusters`, p99", 7, CHOSEN, None, p99, 16));
    s.push_str(&line("the roughness-scaled normal term over the chord, mean", 5, FARTHEST_PAIR, None, mean, 16));
    s.push_str(&line(
        "the lobe criterion (κ = 0.5) over the distance threshold 1, mean",
        LOBE,
        DISTANCE,
        None,
        mean,
        16,
    ));
    s
}

#[test]
fn cluster_study_table() {
    let rows: Vec<Row> = [2usize, 4, 8, 16].iter().map(|&n| study(n, 150, 0xC1_0057)).collect();
    let md = study_markdown(&rows);
    if std::env::var_os("AGAA_BLESS").is_some() {
        std::fs::write(STUDY_MD, &md).unwrap_or_else(|e| panic!("{STUDY_MD}: {e}"));
    }
    let committed = std::fs::read_to_string(STUDY_MD).unwrap_or_default();
    assert!(committed == md, "{STUDY_MD} is not what the study writes (rerun with AGAA_BLESS=1 and commit it):\n{md}");
    println!(
        "shading error |AGAA − SSAA| on tone-mapped values (max channel), mean / p99, 600 pixels × 4 lights per N"
    );
    println!("{:>3}  {}", "N", METHODS.iter().map(|m| format!("{m:>18}")).collect::<String>());
    for r in &rows {
        let cells: String = r
            .errors
            .iter()
            .map(|e| if e.is_empty() { format!("{:>18}", "-") } else { format!("{:>9.5} / {:.4}", mean(e), p99(e)) })
            .collect();
        println!("{:>3}  {cells}", r.n);
        for kind in ["edge", "bump", "crease", "models"] {
            let cells: String = r
                .errors
                .iter()
                .map(|e| {
                    let e: Vec<f64> = e.iter().zip(&r.kinds).filter(|(_, k)| **k == kind).map(|(x, _)| *x).collect();
                    if e.is_empty() { format!("{:>18}", "-") } else { format!("{:>9.5} / {:.4}", mean(&e), p99(&e)) }
                })
                .collect();
            println!("  {kind:>6} {cells}");
        }
        let once: String = r.lit_once.iter().map(|f| format!("{:>17.0}%", 100.0 * f)).collect();
        println!("  lit once {once}");
    }
    for r in &rows {
        let chosen = &r.errors[CHOSEN];
        assert!(mean(chosen) <= mean(&r.errors[PREVIOUS]), "N {}: worse than the previous heuristic", r.n);
        // The sweeps seed with a pair at least half the diameter apart, not
        // the diameter itself; measured no worse at any N (mean 1.00, 0.99,
        // 0.96, 0.94 of the farthest pair's at N = 2, 4, 8, 16).
        // The lobe criterion at κ = 0.5 errs less than the distance
        // threshold 1 at every N while lighting about as many pixels once
        // (measured 54/25/15/8% against 56/27/13/9% at N = 2, 4, 8, 16):
        // creases under 25.8° of glossy lobes split by lobe width.
        assert!(
            mean(&r.errors[LOBE]) <= mean(&r.errors[DISTANCE]),
            "N {}: the lobe criterion errs more than the distance one",
            r.n
        );
        let pair = &r.errors[FARTHEST_PAIR];
        assert!(mean(chosen) <= mean(pair) && p99(chosen) <= p99(pair), "N {}: worse than the farthest pair", r.n);
        if r.n <= 8 {
            // Within 1.6× of the best partition a light-independent rule could
            // pick (measured 1.00, 1.27, 1.41 on the mean at N = 2, 4, 8: the
            // gap is normal-mapped bumps, where two lobes cannot hold the
            // pixel's NDF and the best split depends on the lights).
            let best = &r.errors[BEST_PER_PIXEL];
            assert!(mean(chosen) <= 1.6 * mean(best), "N {}: mean {} vs best {}", r.n, mean(chosen), mean(best));
            assert!(p99(chosen) <= 1.6 * p99(best), "N {}: p99 {} vs best {}", r.n, p99(chosen), p99(best));
        }
    }
}
