//! Properties of `agaa_math::cluster`: shading models never mix, the
//! partition depends on which sample is first (the sweeps start there) and
//! on nothing else of the order, metadata round-trips, bad input errors.

use agaa_math::cluster::{
    CLUSTER_INCOMPATIBLE, ClusterError, ClusterParams, SAMPLE_COUNTS, assign_clusters, assign_clusters_with_margin,
    cluster_distance, meta_aggregate, meta_model, meta_pack,
};
use agaa_math::gbuffer::GSample;
use agaa_math::strategies::{gsample, pixel};
use glam::Vec3;
use proptest::prelude::*;
use std::collections::BTreeSet;

/// The partition as a set of sets of sample bit patterns (labels forgotten).
fn partition(samples: &[GSample], mask: u32) -> BTreeSet<Vec<Vec<u8>>> {
    let mut groups = [Vec::new(), Vec::new()];
    for (i, s) in samples.iter().enumerate() {
        groups[((mask >> i) & 1) as usize].push(bytemuck::bytes_of(s).to_vec());
    }
    groups
        .iter_mut()
        .map(|g| {
            g.sort();
            g.clone()
        })
        .filter(|g| !g.is_empty())
        .collect()
}

fn counts() -> impl Strategy<Value = usize> {
    proptest::sample::select(&SAMPLE_COUNTS[..])
}

proptest! {
    #[test]
    fn shading_models_never_share_an_aggregate(px in counts().prop_flat_map(|n| pixel(n, 2)), t in 0.0f32..10.0) {
        let c = assign_clusters(&px, ClusterParams { split_threshold: t, ..Default::default() }).unwrap();
        for (i, s) in px.iter().enumerate() {
            prop_assert_eq!(s.shading_model, c.models[c.aggregate_of(i)]);
        }
        prop_assert_eq!(c.demoted, 0);
        prop_assert_eq!(c.counts[0] + c.counts[1], px.len() as u32);
        // The packed metadata says the same.
        let meta = c.meta();
        for i in 0..px.len() {
            prop_assert_eq!(meta_aggregate(meta, i as u32) as usize, c.aggregate_of(i));
        }
        prop_assert_eq!([meta_model(meta, c.sample_count, 0), meta_model(meta, c.sample_count, 1)], c.models);
        prop_assert_eq!(c.meta16().is_some(), px.len() <= 8);
    }

    #[test]
    fn permuting_all_but_the_first_sample_permutes_the_mask_only(
        px in counts().prop_flat_map(|n| pixel(n, 3)),
        seed in any::<u64>(),
    ) {
        // The sweeps start at sample 0; the rest of the order only breaks
        // exact ties, which random samples do not have.
        let c = assign_clusters(&px, ClusterParams::default()).unwrap();
        let mut order: Vec<usize> = (0..px.len()).collect();
        // Fisher-Yates from the seed, over indices 1..n.
        let mut x = seed | 1;
        for i in (2..order.len()).rev() {
            x ^= x << 13; x ^= x >> 7; x ^= x << 17;
            order.swap(i, 1 + (x % i as u64) as usize);
        }
        let shuffled: Vec<GSample> = order.iter().map(|&i| px[i]).collect();
        let d = assign_clusters(&shuffled, ClusterParams::default()).unwrap();
        prop_assert_eq!(partition(&px, c.mask), partition(&shuffled, d.mask));
        prop_assert_eq!(c.models, d.models);
        prop_assert_eq!(c.demoted, d.demoted);
        // One model: aggregate 0 is the one holding sample 0.
        if px.iter().all(|s| s.shading_model == px[0].shading_model) {
            prop_assert_eq!(c.mask & 1, 0);
        }
    }

    #[test]
    fn one_surface_stays_one_aggregate(s in gsample(1), n in counts()) {
        let c = assign_clusters(&vec![s; n], ClusterParams::default()).unwrap();
        prop_assert_eq!(c.mask, 0);
        prop_assert_eq!(c.counts, [n as u32, 0]);
    }

    #[test]
    fn a_silhouette_splits(s in gsample(1), n in proptest::sample::select(&SAMPLE_COUNTS[1..])) {
        // Half the samples 50% farther away: a depth discontinuity.
        let mut px = vec![s; n];
        px[n / 2..].iter_mut().for_each(|t| t.depth *= 1.5);
        let c = assign_clusters(&px, ClusterParams::default()).unwrap();
        prop_assert_eq!(c.counts, [n as u32 / 2, n as u32 / 2]);
        for i in 0..n {
            prop_assert_eq!(c.aggregate_of(i), c.aggregate_of(if i < n / 2 { 0 } else { n - 1 }));
        }
    }

    #[test]
    fn metadata_round_trips(n in counts(), mask in any::<u32>(), m0 in 0u32..256, m1 in 0u32..256) {
        let (mask, m0, m1) = if n <= 8 { (mask & ((1 << n) - 1), m0 & 15, m1 & 15) } else { (mask & ((1 << n) - 1), m0, m1) };
        let meta = meta_pack(n as u32, mask, m0, m1);
        if n <= 8 {
            prop_assert!(meta <= u16::MAX as u32, "fits R16_UINT");
        }
        for i in 0..n as u32 {
            prop_assert_eq!(meta_aggregate(meta, i), (mask >> i) & 1);
        }
        prop_assert_eq!(meta_model(meta, n as u32, 0), m0);
        prop_assert_eq!(meta_model(meta, n as u32, 1), m1);
    }

    #[test]
    fn distance_is_symmetric_and_zero_on_itself(a in gsample(2), b in gsample(2)) {
        let d = |x: &GSample, y: &GSample| cluster_distance(x.shading_model, x.depth, x.normal, y.shading_model, y.depth, y.normal);
        prop_assert_eq!(d(&a, &b), d(&b, &a));
        prop_assert_eq!(d(&a, &a), 0.0);
        if a.shading_model != b.shading_model {
            prop_assert_eq!(d(&a, &b), CLUSTER_INCOMPATIBLE);
        } else {
            prop_assert!(d(&a, &b) <= 100.0 + 20f32.sqrt() * (1.0 + f32::EPSILON));
        }
    }
}

#[test]
fn three_models_demote_the_rarest() {
    let s = |model: u32, depth: f32| GSample::new(Vec3::Z, depth, 0.1, model);
    let px = [s(1, 1.0), s(1, 1.0), s(2, 5.0), s(2, 5.0), s(3, 4.9), s(1, 1.0), s(2, 5.0), s(1, 1.0)];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    assert_eq!(c.models, [1, 2]);
    assert_eq!(c.demoted, 1);
    assert_eq!(c.aggregate_of(4), 1, "depth 4.9 joins the depth-5 aggregate");
}

#[test]
fn bad_pixels_are_errors() {
    let s = GSample::default();
    assert_eq!(assign_clusters(&[s; 3], ClusterParams::default()), Err(ClusterError::SampleCount(3)));
    assert_eq!(assign_clusters(&[], ClusterParams::default()), Err(ClusterError::SampleCount(0)));
    let bad = GSample::new(Vec3::Z, 1.0, 0.1, 16);
    assert_eq!(
        assign_clusters(&[bad; 4], ClusterParams::default()),
        Err(ClusterError::ShadingModel { model: 16, limit: 16 })
    );
    assert!(assign_clusters(&[bad; 16], ClusterParams::default()).is_ok(), "16 samples have 8-bit model ids");
}

/// The packed layouts of the module docs, bit by bit, from hand-written
/// constants: bits 0..8 the mask, 8..12 and 12..16 the models for N ≤ 8;
/// 0..16, 16..24, 24..32 for N = 16.
#[test]
fn metadata_layouts_are_the_documented_bits() {
    assert_eq!(meta_pack(4, 0b1010, 3, 5), 0x530A);
    assert_eq!(meta_pack(4, 0xFF, 3, 5), 0x530F, "mask bits past the sample count dropped");
    assert_eq!(meta_pack(2, 0, 0x13, 0x2F), 0xF300, "model bits past 4 dropped");
    assert_eq!(meta_pack(8, 0x1A5, 0xF, 0x1), 0x1FA5, "N = 8 is the 16-bit layout");
    assert_eq!(meta_pack(16, 0x1_BEEF, 0x12, 0x134), 0x3412_BEEF);
    assert_eq!(meta_pack(9, 0x1FF, 0xAB, 0xCD), 0xCDAB_01FF, "N > 8 is the 32-bit layout");
    assert_eq!(meta_pack(32, u32::MAX, 0, 0), 0xFFFF, "at most 16 mask bits");
    for (i, bit) in [0, 1, 0, 1, 0, 0, 0, 0].iter().enumerate() {
        assert_eq!(meta_aggregate(0x530A, i as u32), *bit);
    }
    assert_eq!(meta_aggregate(0x8000_0000, 31), 1);
    assert_eq!(meta_aggregate(0x2, 33), 1, "index taken mod 32");
    assert_eq!([meta_model(0x530A, 4, 0), meta_model(0x530A, 4, 1)], [3, 5]);
    assert_eq!([meta_model(0x3412_BEEF, 16, 0), meta_model(0x3412_BEEF, 16, 1)], [0x12, 0x34]);
    assert_eq!(meta_model(0x530A, 4, 3), 5, "which taken mod 2");
    assert_eq!(meta_model(0xCDAB_01FF, 9, 1), 0xCD);
}

/// The metric at the values its docs give, computed by hand: the depth term
/// is the relative gap over 1%, the normal term the chord sin(θ/2) over
/// √0.05 (one unit at cos θ = 0.9, 25.84°).
#[test]
fn distance_at_documented_values() {
    use agaa_math::cluster::{CLUSTER_DEPTH_TOL, CLUSTER_NORMAL_TOL};
    let d = |za: f32, na: Vec3, zb: f32, nb: Vec3| cluster_distance(0, za, na, 0, zb, nb);
    assert_eq!(CLUSTER_DEPTH_TOL, 0.01);
    assert_eq!(CLUSTER_NORMAL_TOL, 0.05f32.sqrt());
    assert_eq!(d(2.0, Vec3::Z, 2.0, Vec3::Z), 0.0);
    // Perpendicular normals: sin 45° / √0.05 = √10; opposite: 1 / √0.05 = √20.
    assert!((d(2.0, Vec3::Z, 2.0, Vec3::X) as f64 - 10f64.sqrt()).abs() < 1.0e-5, "{}", d(2.0, Vec3::Z, 2.0, Vec3::X));
    assert!((d(2.0, Vec3::Z, 2.0, -Vec3::Z) as f64 - 20f64.sqrt()).abs() < 1.0e-5);
    // The ~25° claim: sin(θ/2) = √0.05 at cos θ = 0.9, θ = 25.84°.
    let theta = 0.9f64.acos();
    assert!((theta.to_degrees() - 25.84).abs() < 0.01);
    let tilted = Vec3::new(theta.sin() as f32, 0.0, theta.cos() as f32);
    assert!((d(2.0, Vec3::Z, 2.0, tilted) - 1.0).abs() < 1.0e-5, "{}", d(2.0, Vec3::Z, 2.0, tilted));
    // Small angles count linearly (the squared chord made a 5° bump 0.04 units).
    let five = 5f64.to_radians();
    let n5 = Vec3::new(five.sin() as f32, 0.0, five.cos() as f32);
    assert!((d(2.0, Vec3::Z, 2.0, n5) as f64 - (five / 2.0).sin() / 0.05f64.sqrt()).abs() < 1.0e-5);
    // 1% of depth is one unit, whatever the distance (perspective invariance).
    for z in [0.01f32, 1.0, 300.0] {
        assert!((d(z, Vec3::Z, 0.99 * z, Vec3::Z) - 1.0).abs() < 1.0e-4, "z {z}");
        assert!((d(-z, Vec3::Z, -0.99 * z, Vec3::Z) - 1.0).abs() < 1.0e-4, "negative z {z}");
    }
    // Depths of opposite sign are as far apart as depths can be: 1/0.01.
    assert_eq!(d(1.0, Vec3::Z, -1.0, Vec3::Z), 100.0);
    assert_eq!(d(-3.0, Vec3::Z, 0.5, Vec3::Z), 100.0);
    // Different shading models never aggregate.
    assert_eq!(cluster_distance(0, 1.0, Vec3::Z, 1, 1.0, Vec3::Z), CLUSTER_INCOMPATIBLE);
}

/// The triangle inequality, which the farthest-pair seeding's factor 2
/// needs (module docs), on random triples: hostile ones (depths of both
/// signs and zero, opposite normals, mixed models) and near-collinear ones.
/// f32 rounding: each distance is good to a few ε relative, so the slack
/// is 16ε of the larger side.
#[test]
fn distance_is_a_metric() {
    let mut x = 0x7E1A_4612u32;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f32 / u32::MAX as f32
    };
    let unit = |u: &mut dyn FnMut() -> f32| {
        let z = 2.0 * u() - 1.0;
        let phi = core::f32::consts::TAU * u();
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    };
    let depths = [0.0f32, 1.0, -1.0, 0.5, 2.0, -3.0, 100.0, 1.0e-30];
    for i in 0..200_000 {
        let sample = |u: &mut dyn FnMut() -> f32| {
            let depth = if i % 3 == 0 {
                depths[(u() * 7.99) as usize]
            } else {
                (u() * 8.0).exp() * if u() < 0.1 { -1.0 } else { 1.0 }
            };
            let model = if i % 5 == 0 { (u() * 1.99) as u32 } else { 0 };
            (model, depth, unit(u))
        };
        let (a, b, c) = (sample(&mut u), sample(&mut u), sample(&mut u));
        // Near-collinear normals: b between a and c.
        let b = if i % 4 == 1 { (b.0, b.1, (a.2 + c.2).normalize_or(a.2)) } else { b };
        let d = |p: (u32, f32, Vec3), q: (u32, f32, Vec3)| cluster_distance(p.0, p.1, p.2, q.0, q.1, q.2);
        let (ab, bc, ac) = (d(a, b), d(b, c), d(a, c));
        assert!(ac <= (ab + bc) * (1.0 + 16.0 * f32::EPSILON), "{a:?} {b:?} {c:?}: {ac} > {ab} + {bc}");
        assert_eq!(ab, d(b, a));
    }
    // The squared chord it replaced fails at 0°, 45°, 90°: 0.146 + 0.146 < 0.5.
    let sq = |t: f32| (1.0 - t.to_radians().cos()) / 2.0;
    assert!(sq(90.0) > sq(45.0) + sq(45.0));
}

/// With a metric, the farthest-point sweeps are Gonzalez's 2-centre
/// heuristic: the largest in-aggregate distance is at most twice the
/// smallest any 2-partition achieves (brute force over all of them).
#[test]
fn the_split_is_within_twice_the_best_diameter() {
    let mut x = 0x2A99_0011u32;
    let mut u = move || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        x as f32 / u32::MAX as f32
    };
    for i in 0..3000 {
        let n = [2usize, 4, 8][i % 3];
        let axis = Vec3::new(u() - 0.5, u() - 0.5, 1.0).normalize();
        let spread = 2.0 * u();
        let px: Vec<GSample> = (0..n)
            .map(|_| {
                let normal = (axis + Vec3::new(u() - 0.5, u() - 0.5, u() - 0.5) * spread).normalize();
                let depth = 2.0 * (1.0 + 0.2 * u() * u());
                GSample::new(normal, depth, 0.1, 0)
            })
            .collect();
        let d = |a: &GSample, b: &GSample| cluster_distance(0, a.depth, a.normal, 0, b.depth, b.normal);
        let diameter = |mask: u32| {
            let mut worst = 0.0f32;
            for i in 0..n {
                for j in i + 1..n {
                    if (mask >> i) & 1 == (mask >> j) & 1 {
                        worst = worst.max(d(&px[i], &px[j]));
                    }
                }
            }
            worst
        };
        let best = (0..1u32 << (n - 1)).map(|m| diameter(m << 1)).fold(f32::INFINITY, f32::min);
        let got = diameter(assign_clusters(&px, ClusterParams::default()).unwrap().mask);
        assert!(got <= 2.0 * best * (1.0 + 16.0 * f32::EPSILON), "N {n}: diameter {got} > 2 × best {best}");
    }
}

/// Ties, where the sample index decides. Four normals on the corners of a
/// square about +Z: from sample 0, (−s, 0, c), the farthest is (s, 0, c),
/// sample 2, the first seed; from it the farthest is sample 0, the second.
/// Samples 1 and 3 are as near to either and join the first seed's
/// aggregate; sample 0 is alone, and its aggregate is 0. Then two samples
/// equally far from sample 0: the smaller index seeds, whichever it is.
#[test]
fn ties_are_broken_by_sample_index() {
    let (s, c) = (0.6f32, 0.8f32);
    let n = |x: f32, y: f32| GSample::new(Vec3::new(x, y, c), 2.0, 0.1, 0);
    let px = [n(-s, 0.0), n(0.0, -s), n(s, 0.0), n(0.0, s)];
    assert_eq!(assign_clusters(&px, ClusterParams::default()).unwrap().mask, 0b1110);
    // Rotated by one: sample 0 is (0, −s), its farthest (0, s); again the
    // first sample is alone.
    let px = [n(0.0, -s), n(s, 0.0), n(0.0, s), n(-s, 0.0)];
    assert_eq!(assign_clusters(&px, ClusterParams::default()).unwrap().mask, 0b1110);
    // (s, 0, c) and (−s, 0, c) are as far from +Z: the one at index 1 seeds,
    // the other is the farthest from it and alone; the two +Z samples are as
    // near to both seeds and join the first.
    let z = GSample::new(Vec3::Z, 2.0, 0.1, 0);
    for (first, second) in [(n(s, 0.0), n(-s, 0.0)), (n(-s, 0.0), n(s, 0.0))] {
        let cl = assign_clusters(&[z, first, second, z], ClusterParams::default()).unwrap();
        assert_eq!(cl.mask, 0b0100, "{first:?} at index 1");
    }
    // Opposite signs of one component are distinct samples, not a tie.
    let px = [n(-s, 0.0), n(s, 0.0)];
    let cl = assign_clusters(&px, ClusterParams::default()).unwrap();
    assert_eq!(cl.mask, 0b10);
}

/// Aggregate 0 is the one holding sample 0 also when it holds others: two
/// samples about +Z (0 and 1) and two tilted 59° away (2 and 3). The first
/// seed is one of the tilted pair (the farthest from sample 0), the second
/// sample 0 (from the tilted pair it is farther than sample 1, which leans
/// toward them); the sweep puts 0 and 1 with the second seed, so the labels
/// are swapped: aggregate 0 is {0, 1}, the mask 0b1100.
#[test]
fn sample_0s_aggregate_is_aggregate_0_when_it_holds_others_too() {
    let g = |x: f32, y: f32, z: f32| GSample::new(Vec3::new(x, y, z).normalize(), 2.0, 0.1, 0);
    let px = [g(0.0, 0.0, 1.0), g(0.05, 0.0, 1.0), g(1.0, 0.0, 0.6), g(1.0, 0.05, 0.6)];
    assert_eq!(assign_clusters(&px, ClusterParams::default()).unwrap().mask, 0b1100);
}

/// The threshold is exclusive: a pixel whose farthest pair is exactly at
/// `split_threshold` keeps one aggregate, one ULP below it splits.
#[test]
fn split_threshold_is_exclusive() {
    let a = GSample::new(Vec3::Z, 2.0, 0.1, 0);
    let b = GSample::new(Vec3::new(0.6, 0.0, 0.8), 2.5, 0.1, 0);
    let d = cluster_distance(0, a.depth, a.normal, 0, b.depth, b.normal);
    assert_eq!(assign_clusters(&[a, b], ClusterParams { split_threshold: d, ..Default::default() }).unwrap().mask, 0);
    let below = f32::from_bits(d.to_bits() - 1);
    assert_eq!(
        assign_clusters(&[a, b], ClusterParams { split_threshold: below, ..Default::default() }).unwrap().mask,
        0b10
    );
    // Identical samples never split, even at a negative threshold.
    assert_eq!(
        assign_clusters(&[a; 4], ClusterParams { split_threshold: -1.0, ..Default::default() }).unwrap().mask,
        0
    );
}

/// With three models the two most frequent get aggregates even when they
/// are not the smallest ids; a demoted sample as near to both goes to 0.
#[test]
fn three_models_keep_the_most_frequent_and_demote_ties_to_aggregate_0() {
    let s = |model: u32, depth: f32| GSample::new(Vec3::Z, depth, 0.1, model);
    let px = [s(3, 1.0), s(3, 1.0), s(3, 1.0), s(1, 4.0), s(1, 4.0), s(2, 1.5), s(3, 1.0), s(3, 1.0)];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    assert_eq!(c.models, [1, 3], "model 3 (5 samples) and 1 (2) beat 2 (1)");
    assert_eq!(c.counts, [2, 6]);
    assert_eq!((c.aggregate_of(5), c.demoted), (1, 1), "depth 1.5 is nearer depth 1 (model 3, ⅓) than 4 (⅝)");
    // Equidistant demotion: depth 2 between 1 and 4 in relative terms is
    // |2 − 1|/2 = ½ and |2 − 4|/4 = ½.
    let px = [s(3, 1.0), s(3, 1.0), s(3, 1.0), s(1, 4.0), s(1, 4.0), s(2, 2.0), s(1, 4.0), s(3, 1.0)];
    let c = assign_clusters(&px, ClusterParams::default()).unwrap();
    assert_eq!(c.models, [1, 3]);
    assert_eq!(c.aggregate_of(5), 0, "a tie joins aggregate 0");
}

#[test]
fn eight_samples_use_the_16_bit_metadata_and_its_4_bit_models() {
    let bad = GSample::new(Vec3::Z, 1.0, 0.1, 16);
    assert_eq!(
        assign_clusters(&[bad; 8], ClusterParams::default()),
        Err(ClusterError::ShadingModel { model: 16, limit: 16 })
    );
    let bad = GSample::new(Vec3::Z, 1.0, 0.1, 256);
    assert_eq!(
        assign_clusters(&[bad; 16], ClusterParams::default()),
        Err(ClusterError::ShadingModel { model: 256, limit: 256 })
    );
    assert_eq!(ClusterError::SampleCount(3).to_string(), "3 samples per pixel; supported: 1, 2, 4, 8, 16");
    assert_eq!(
        ClusterError::ShadingModel { model: 16, limit: 16 }.to_string(),
        "shading model 16 does not fit the metadata (ids below 16)"
    );
}

/// The decision margin from its definition (`assign_clusters_with_margin`'s
/// docs), by brute force: one model: each sweep's farthest sample (sorted,
/// ties to the smaller index) against the runner-up, `d(a, b)` against the
/// threshold and, if it splits, each other sample's two seed distances
/// against each other, nothing where the samples are identical; several
/// models: each demoted sample's two nearest-model distances.
fn margin_by_definition(px: &[GSample], t: f32) -> f32 {
    let d = |a: &GSample, b: &GSample| cluster_distance(0, a.depth, a.normal, 0, b.depth, b.normal);
    let mut models: Vec<u32> = px.iter().map(|s| s.shading_model).collect();
    models.sort();
    models.dedup();
    let mut margin = f32::INFINITY;
    if models.len() == 1 {
        if px.len() == 1 {
            return margin;
        }
        let sweep = |from: usize| {
            let mut cand: Vec<(f32, usize)> =
                (0..px.len()).filter(|&j| j != from).map(|j| (d(&px[from], &px[j]), j)).collect();
            cand.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
            let gap = match cand.get(1) {
                Some(next) if cand[0].0 > 0.0 => cand[0].0 - next.0,
                _ => f32::INFINITY,
            };
            (cand[0].1, cand[0].0, gap)
        };
        let (a, _, gap_a) = sweep(0);
        let (b, top, gap_b) = sweep(a);
        if top > 0.0 {
            margin = gap_a.min(gap_b).min((top - t).abs());
            if top > t {
                for s in px.iter().enumerate().filter(|&(i, _)| i != a && i != b).map(|(_, s)| s) {
                    margin = margin.min((d(s, &px[b]) - d(s, &px[a])).abs());
                }
            }
        }
    } else {
        let mut counts: Vec<(u32, usize)> =
            models.iter().map(|&m| (m, px.iter().filter(|s| s.shading_model == m).count())).collect();
        counts.sort_by(|x, y| y.1.cmp(&x.1).then(x.0.cmp(&y.0)));
        let kept = [counts[0].0, counts[1].0];
        for s in px.iter().filter(|s| !kept.contains(&s.shading_model)) {
            let nearest =
                |m: u32| px.iter().filter(|o| o.shading_model == m).map(|o| d(s, o)).fold(f32::INFINITY, f32::min);
            margin = margin.min((nearest(kept[0]) - nearest(kept[1])).abs());
        }
    }
    margin
}

proptest! {
    #[test]
    fn the_decision_margin_is_its_definition(
        px in counts().prop_flat_map(|n| pixel(n, 1)),
        mixed in counts().prop_flat_map(|n| pixel(n, 4)),
        t in -2.0f32..3.0,
    ) {
        for p in [&px, &mixed] {
            let (c, margin) = assign_clusters_with_margin(p, ClusterParams { split_threshold: t, ..Default::default() }).unwrap();
            prop_assert_eq!(c, assign_clusters(p, ClusterParams { split_threshold: t, ..Default::default() }).unwrap());
            prop_assert_eq!(margin, margin_by_definition(p, t), "{} samples", p.len());
        }
    }
}

/// The lobe criterion from its definition: two samples at one depth whose
/// normals are θ apart split exactly when sin(θ/2) exceeds κ times their
/// GGX α (the lobe width), on both sides of it; a 1% relative depth gap
/// splits whatever the normals; the margin is the nearer test's distance
/// from its threshold in distance units.
#[test]
fn the_lobe_criterion_splits_at_kappa_lobe_widths() {
    use agaa_math::cluster::{CLUSTER_DEPTH_TOL, CLUSTER_NORMAL_TOL, SplitCriterion};
    let lobe = |kappa: f32| ClusterParams { split_threshold: kappa, criterion: SplitCriterion::Lobe };
    let at = |theta: f32, depth: f32, a2: f32| {
        [GSample::new(Vec3::Z, 2.0, a2, 0), GSample::new(Vec3::new(theta.sin(), 0.0, theta.cos()), depth, a2, 0)]
    };
    for (a2, kappa) in [(0.01f32, 0.5f32), (0.25, 0.5), (0.0016, 2.0)] {
        let alpha = a2.sqrt();
        let theta = 2.0 * (kappa * alpha).asin();
        let below = at(theta * 0.98, 2.0, a2);
        let above = at(theta * 1.02, 2.0, a2);
        assert_eq!(assign_clusters(&below, lobe(kappa)).unwrap().mask, 0, "α² {a2} κ {kappa}: inside the lobe");
        assert_eq!(assign_clusters(&above, lobe(kappa)).unwrap().mask, 0b10, "α² {a2} κ {kappa}: outside it");
        let (_, margin) = assign_clusters_with_margin(&above, lobe(kappa)).unwrap();
        let chord = (0.51 * theta).sin();
        // The depth test's margin is |0 − 1%| / 1% = 1.
        let want =
            ((chord - kappa * alpha) / CLUSTER_NORMAL_TOL).min((0.0 - CLUSTER_DEPTH_TOL).abs() / CLUSTER_DEPTH_TOL);
        assert!((margin - want).abs() <= 1e-3 * want.abs().max(1e-3), "α² {a2}: margin {margin} vs {want}");
    }
    // A rough pair 40° apart is one lobe at κ = 0.5 (α = 0.8): one aggregate;
    // the same pair 1.5% apart in depth splits.
    let rough = at(40f32.to_radians(), 2.0, 0.64);
    assert_eq!(assign_clusters(&rough, lobe(0.5)).unwrap().mask, 0);
    let behind = at(40f32.to_radians(), 2.0 / (1.0 - 0.015), 0.64);
    assert_eq!(assign_clusters(&behind, lobe(0.5)).unwrap().mask, 0b10);
    // A negative threshold always splits, as the distance criterion's does,
    // whatever the samples: no rounding can change that decision, so its
    // margin is infinite.
    let (c, margin) = assign_clusters_with_margin(&at(0.01, 2.0, 0.25), lobe(-1.0)).unwrap();
    assert_eq!((c.mask, margin), (0b10, f32::INFINITY));
    // The normal test is strict: opposite normals (chord |2z|/2 = 1) of α = 1
    // at κ = 1 (width 1·(1 + 1)/2 = 1, all exact in f32) are one lobe.
    let opposite = [GSample::new(Vec3::Z, 2.0, 1.0, 0), GSample::new(-Vec3::Z, 2.0, 1.0, 0)];
    assert_eq!(assign_clusters(&opposite, lobe(1.0)).unwrap().mask, 0);
    // Identical normals half a tolerance apart in depth: the depth test is
    // the nearer, |0.5% − 1%| / 1% = 0.5, against the normal test's
    // κα / CLUSTER_NORMAL_TOL = 0.25 / 0.2236 ≈ 1.12.
    let near = [GSample::new(Vec3::Z, 2.0, 0.25, 0), GSample::new(Vec3::Z, 2.0 / (1.0 - 0.005), 0.25, 0)];
    let (c, margin) = assign_clusters_with_margin(&near, lobe(0.5)).unwrap();
    assert_eq!(c.mask, 0);
    assert!((margin - 0.5).abs() <= 1e-4, "margin {margin}, want 0.5");
    // κ = 0 is not a negative threshold: a lobe of no width splits any two
    // normals apart, but identical normals within the depth tolerance stay
    // one aggregate.
    assert_eq!(assign_clusters(&near, lobe(0.0)).unwrap().mask, 0);
    assert_eq!(assign_clusters(&at(0.01, 2.0, 0.25), lobe(0.0)).unwrap().mask, 0b10);
}

proptest! {
    /// The lighting pass reuses its second sweep's distances from the first
    /// seed as the assignment's distances to it, and takes the second seed's
    /// distances to the samples for theirs to it (`light_assign_clusters`),
    /// which is exact only if the metric is symmetric to the bit: |a − b| and
    /// the normals' difference negated round alike, max commutes.
    #[test]
    fn cluster_distance_is_symmetric_to_the_bit(
        a in gsample(3),
        b in gsample(3),
        depths in proptest::array::uniform2(agaa_math::strategies::hard_f32()),
    ) {
        for (da, db) in [(a.depth, b.depth), (depths[0], depths[1])] {
            let ab = cluster_distance(a.shading_model, da, a.normal, b.shading_model, db, b.normal);
            let ba = cluster_distance(b.shading_model, db, b.normal, a.shading_model, da, a.normal);
            prop_assert_eq!(ab.to_bits(), ba.to_bits(), "{} {} → {} and {}", da, db, ab, ba);
        }
    }
}
