//! Speed of the BRDF terms on the CPU, each pair in one group so their
//! ratio is read from one run: the exact separable Smith against UE4's
//! joint approximation; GGX from a cosine (`d_ggx` of `n·h`, the dot
//! product included) against GGX from the vectors (`d_ggx_vec`, |n × h|²).
//! Inputs: a fixed-seed batch, behind `black_box`.

use agaa_math::brdf::{d_ggx, d_ggx_vec, standard_shading, vis_smith, vis_smith_joint_approx};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::hint::black_box;

const N: usize = 4096;

fn inputs() -> Vec<(f32, f32, f32)> {
    let mut rng = StdRng::seed_from_u64(0xA6AA);
    (0..N)
        .map(|_| (rng.random_range(1.0e-4f32..1.0), rng.random_range(0.0f32..1.0), rng.random_range(0.0f32..1.0)))
        .collect()
}

fn unit(rng: &mut StdRng) -> Vec3 {
    let z: f32 = rng.random_range(-1.0..1.0);
    let phi: f32 = rng.random_range(0.0..core::f32::consts::TAU);
    let r = (1.0 - z * z).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

fn visibility(c: &mut Criterion) {
    let xs = inputs();
    let mut g = c.benchmark_group("visibility");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("vis_smith", |b| {
        b.iter(|| black_box(&xs).iter().map(|&(a2, nv, nl)| vis_smith(a2, nv, nl)).sum::<f32>())
    });
    g.bench_function("vis_smith_joint_approx", |b| {
        b.iter(|| black_box(&xs).iter().map(|&(a2, nv, nl)| vis_smith_joint_approx(a2, nv, nl)).sum::<f32>())
    });
    g.finish();
}

fn distribution(c: &mut Criterion) {
    let xs = inputs();
    let mut rng = StdRng::seed_from_u64(0xD66);
    let pairs: Vec<(Vec3, Vec3)> = (0..N).map(|_| (unit(&mut rng), unit(&mut rng))).collect();
    let mut g = c.benchmark_group("ggx");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("d_ggx(a2, n.dot(h))", |b| {
        b.iter(|| black_box(&pairs).iter().zip(&xs).map(|(&(n, h), &(a2, _, _))| d_ggx(a2, n.dot(h))).sum::<f32>())
    });
    g.bench_function("d_ggx_vec(a2, n, h)", |b| {
        b.iter(|| black_box(&pairs).iter().zip(&xs).map(|(&(n, h), &(a2, _, _))| d_ggx_vec(a2, n, h)).sum::<f32>())
    });
    g.finish();
}

fn shading(c: &mut Criterion) {
    let xs = inputs();
    let mut rng = StdRng::seed_from_u64(0x5EED);
    let dirs: Vec<(Vec3, Vec3, Vec3)> = (0..N).map(|_| (unit(&mut rng), unit(&mut rng), unit(&mut rng))).collect();
    let mut g = c.benchmark_group("shading");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("d_ggx", |b| b.iter(|| black_box(&xs).iter().map(|&(a2, nh, _)| d_ggx(a2, nh)).sum::<f32>()));
    g.bench_function("standard_shading", |b| {
        b.iter(|| {
            black_box(&dirs)
                .iter()
                .zip(&xs)
                .map(|(&(n, v, l), &(a2, _, _))| standard_shading(Vec3::splat(0.5), Vec3::splat(0.04), a2, n, v, l))
                .sum::<Vec3>()
        })
    });
    g.finish();
}

criterion_group!(benches, visibility, distribution, shading);
criterion_main!(benches);
