//! Speed of the per-pixel work AGAA adds on the CPU, read against one
//! lighting evaluation from the same run: clustering N samples into at
//! most two aggregates, then one aggregate's attributes and lobe per NDF
//! mode (the mean lobe, Toksvig, SGGX), against `standard_shading` once.
//! The seed's point is that this is paid once per pixel while lighting is
//! paid per light, so the ratio to one light's shading is the figure to read.
//! Inputs: fixed-seed pixels with a depth edge and a normal-mapped bump,
//! behind `black_box`.

use agaa_math::brdf::standard_shading;
use agaa_math::cluster::assign_clusters;
use agaa_math::{ClusterParams, GSample, NdfMode, PixelCentre, aggregate::aggregate};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{Vec2, Vec3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::hint::black_box;

const PIXELS: usize = 1024;

/// `PIXELS` pixels of `n` samples: half on a near surface, half on a far
/// one behind an edge, normals tilted up to ~25° around +Z.
fn pixels(n: usize) -> Vec<Vec<GSample>> {
    let mut rng = StdRng::seed_from_u64(0xA66 + n as u64);
    (0..PIXELS)
        .map(|_| {
            let edge = rng.random_range(0..=n);
            (0..n)
                .map(|i| {
                    let tilt = Vec3::new(rng.random_range(-0.45..0.45), rng.random_range(-0.45..0.45), 1.0);
                    let depth = if i < edge { 2.0 } else { 9.0 };
                    GSample::new(tilt.normalize(), depth, rng.random_range(1.0e-3..0.3), 0)
                })
                .collect()
        })
        .collect()
}

fn per_pixel(c: &mut Criterion) {
    let centre = PixelCentre { ndc: Vec2::new(0.1, -0.2), tan_half_fov: Vec2::new(0.7, 0.4) };
    for n in [4usize, 8] {
        let px = pixels(n);
        let clusters: Vec<_> = px.iter().map(|p| assign_clusters(p, ClusterParams::default()).unwrap()).collect();
        let mut g = c.benchmark_group(format!("aggregate_{n}x"));
        g.throughput(Throughput::Elements(PIXELS as u64));
        g.bench_function("assign_clusters", |b| {
            b.iter(|| {
                black_box(&px).iter().map(|p| assign_clusters(p, ClusterParams::default()).unwrap().mask).sum::<u32>()
            })
        });
        for (name, mode) in [
            ("aggregate none", NdfMode::None),
            ("aggregate toksvig", NdfMode::Toksvig),
            ("aggregate sggx", NdfMode::Sggx),
        ] {
            g.bench_function(name, |b| {
                b.iter(|| {
                    black_box(&px)
                        .iter()
                        .zip(&clusters)
                        .filter_map(|(p, cl)| aggregate(p, cl, 0, mode, centre))
                        .map(|a| a.lobe.a2_iso)
                        .sum::<f32>()
                })
            });
        }
        let (v, l) = (Vec3::new(0.3, 0.2, 0.93).normalize(), Vec3::new(-0.4, 0.1, 0.91).normalize());
        g.bench_function("standard_shading once", |b| {
            b.iter(|| {
                black_box(&px)
                    .iter()
                    .map(|p| {
                        standard_shading(Vec3::splat(0.5), Vec3::splat(0.04), p[0].a2_widened, p[0].normal, v, l).x
                    })
                    .sum::<f32>()
            })
        });
        g.finish();
    }
}

criterion_group!(benches, per_pixel);
criterion_main!(benches);
