//! Speed of the SGGX routes on the CPU, each pair in one group so their
//! ratio is read from one run: the accurate eigen-frame `sggx_d` against
//! the cheap `sggx_d_adjugate`; the two ways to light an SGGX aggregate,
//! evaluating the matrix directly (`sggx_specular`) against projecting it
//! back to GGX once (`sggx_to_ggx`) and lighting that lobe; and the two NDF
//! builders of an aggregate (Toksvig against SGGX).

use agaa_math::aggregate::{aggregate_lobe_sggx, aggregate_lobe_toksvig};
use agaa_math::brdf::{d_ggx, f_schlick, half_vector, vis_smith};
use agaa_math::guard::orthonormal_tangent;
use agaa_math::sggx::{
    Sggx, sggx_add, sggx_d, sggx_d_adjugate, sggx_from_normal, sggx_in_frame, sggx_principal, sggx_specular,
    sggx_to_ggx,
};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::hint::black_box;

const N: usize = 4096;

fn unit_cap(rng: &mut StdRng) -> Vec3 {
    let z: f32 = rng.random_range(0.7..1.0);
    let phi: f32 = rng.random_range(0.0..core::f32::consts::TAU);
    let r = (1.0 - z * z).sqrt();
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Aggregates of four samples: their mean normal and mean SGGX matrix.
fn aggregates() -> Vec<(Vec3, f32, Sggx)> {
    let mut rng = StdRng::seed_from_u64(0xA66);
    (0..N)
        .map(|_| {
            let ns: Vec<Vec3> = (0..4).map(|_| unit_cap(&mut rng)).collect();
            let a2: f32 = rng.random_range(1.0e-3..0.5);
            let s = ns.iter().fold(Sggx::default(), |acc, &n| sggx_add(acc, sggx_from_normal(n, a2), 0.25));
            (ns.iter().sum::<Vec3>() * 0.25, a2, s)
        })
        .collect()
}

fn distribution(c: &mut Criterion) {
    let aggs = aggregates();
    let mut rng = StdRng::seed_from_u64(0xD15);
    let dirs: Vec<Vec3> = (0..N).map(|_| unit_cap(&mut rng)).collect();
    let mut g = c.benchmark_group("sggx_d");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("sggx_d (eigen frame)", |b| {
        b.iter(|| black_box(&aggs).iter().zip(&dirs).map(|((_, _, s), m)| sggx_d(*s, *m)).sum::<f32>())
    });
    g.bench_function("sggx_d_adjugate", |b| {
        b.iter(|| black_box(&aggs).iter().zip(&dirs).map(|((_, _, s), m)| sggx_d_adjugate(*s, *m)).sum::<f32>())
    });
    // sggx_d with its frame built once per aggregate (outside the loop, as a
    // pass lighting many lights would): the per-light cost of the accurate route.
    let frames: Vec<(Vec3, Vec3, Vec3, Sggx)> = aggs
        .iter()
        .map(|(_, _, s)| {
            let n = sggx_principal(*s, Vec3::Z);
            let t = orthonormal_tangent(n);
            let bt = n.cross(t);
            (t, bt, n, sggx_in_frame(*s, t, bt, n))
        })
        .collect();
    g.bench_function("sggx_d, frame once per aggregate", |b| {
        b.iter(|| {
            black_box(&frames)
                .iter()
                .zip(&dirs)
                .map(|((t, bt, n, local), m)| sggx_d_adjugate(*local, Vec3::new(m.dot(*t), m.dot(*bt), m.dot(*n))))
                .sum::<f32>()
        })
    });
    g.finish();
}

fn lighting(c: &mut Criterion) {
    let aggs = aggregates();
    let (v, l, f0) = (Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.3, -0.5, 0.812), Vec3::splat(0.04));
    let mut g = c.benchmark_group("sggx_lighting");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("sggx_specular (direct)", |b| {
        b.iter(|| black_box(&aggs).iter().map(|(n, _, s)| sggx_specular(*s, n.normalize(), v, l, f0)).sum::<Vec3>())
    });
    g.bench_function("sggx_to_ggx + GGX", |b| {
        b.iter(|| {
            black_box(&aggs)
                .iter()
                .map(|(n, _, s)| {
                    let lobe = sggx_to_ggx(*s, *n);
                    let h = half_vector(v, l);
                    let spec = d_ggx(lobe.a2_iso, lobe.normal.dot(h))
                        * vis_smith(lobe.a2_iso, lobe.normal.dot(v), lobe.normal.dot(l));
                    f_schlick(f0, v.dot(h)) * spec
                })
                .sum::<Vec3>()
        })
    });
    g.finish();
}

fn ndf_builders(c: &mut Criterion) {
    let aggs = aggregates();
    let mut g = c.benchmark_group("aggregate_ndf");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("toksvig", |b| {
        b.iter(|| black_box(&aggs).iter().map(|(n, a2, _)| aggregate_lobe_toksvig(*n, *a2).a2_iso).sum::<f32>())
    });
    g.bench_function("sggx", |b| {
        b.iter(|| black_box(&aggs).iter().map(|(n, a2, s)| aggregate_lobe_sggx(*s, *n, *a2).a2_iso).sum::<f32>())
    });
    g.finish();
}

criterion_group!(benches, distribution, lighting, ndf_builders);
criterion_main!(benches);
