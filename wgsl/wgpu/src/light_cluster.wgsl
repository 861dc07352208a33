// The lighting pass's first stage (light.wgsl has the pass): each pixel's
// samples loaded and clustered into at most two aggregates.
// Rust twin: math/src/cluster.rs assign_clusters_with_margin

// Whether two seeds split under the lobe criterion.
// Rust twin: math/src/cluster.rs lobe_split
fn light_lobe_split(depth_a: f32, normal_a: vec3<f32>, a2_a: f32, depth_b: f32, normal_b: vec3<f32>, a2_b: f32, kappa: f32) -> bool {
    let scale = max(max(abs(depth_a), abs(depth_b)), AGAA_MIN_CLUSTER_DEPTH);
    let dz = saturate(abs(depth_a - depth_b) / scale);
    let dn = normal_a - normal_b;
    let chord = saturate(0.5 * sqrt(dot(dn, dn)));
    let width = kappa * 0.5 * (sqrt(agaa_clamp_a2(a2_a)) + sqrt(agaa_clamp_a2(a2_b)));
    return dz > AGAA_CLUSTER_DEPTH_TOL || chord > width;
}

// Whether (count, id) ranks before (other_count, other_id): more samples first, then the smaller id.
fn light_ranks_before(count: u32, id: u32, other_count: u32, other_id: u32) -> bool {
    return count > other_count || (count == other_count && id < other_id);
}

// The depth bounds of a pixel's lit samples: near > far while it has none.
struct LightBounds {
    near: f32,
    far: f32,
}

fn light_bounds_add(b: LightBounds, depth: f32, model: u32) -> LightBounds {
    if model == MODEL_UNLIT {
        return b;
    }
    return LightBounds(min(b.near, depth), max(b.far, depth));
}

// A pixel's samples as clustering reads them (the fields of the twin's
// GSample it uses), decoded once, with what the pass keeps from the load.
struct LightSamples {
    normal: array<vec3<f32>, 16>,
    depth: array<f32, 16>,
    a2: array<f32, 16>,
    model: array<u32, 16>,
    // Bit i set when sample i has model[0] (all SAMPLES bits: one model).
    same0: u32,
    // Bit i set when sample i has an emissive (gbuffer_emissive_bits not
    // 0): the merge reloads only those samples' emissive.
    emissive_mask: u32,
    bounds: LightBounds,
}

// Samples per chunk of a per-sample loop with a long body. NIR unrolls a
// loop only while its trip count times its body's size stays under a
// limit, and a loop left rolled indexes the per-sample arrays at run time,
// which puts them in memory: with 16-sample loops AGAA 16×'s pass without
// its lighting took 1.9× SSAA's, and the aggregation at 8× was rolled too.
// So such a loop runs over one chunk per call, each call at a constant
// offset: `first` 0, then 4 where SAMPLES > 4, then 8 and 12 where
// SAMPLES > 8 (the calls' guards fold, SAMPLES being set per pipeline).
const LIGHT_CHUNK: u32 = 4u;

// Samples first .. first + LIGHT_CHUNK of light_load_samples.
fn light_load_chunk(xy: vec2<u32>, first: u32, s: ptr<function, LightSamples>) {
    for (var j = 0u; j < min(SAMPLES, LIGHT_CHUNK); j++) {
        let i = first + j;
        let surface = textureLoad(g0, xy, i, 0);
        let material = textureLoad(g1, xy, i, 0);
        (*s).normal[i] = agaa_gbuffer_normal(surface);
        (*s).depth[i] = agaa_gbuffer_depth(surface);
        (*s).a2[i] = agaa_gbuffer_a2_widened(surface);
        (*s).model[i] = agaa_gbuffer_shading_model(material);
        (*s).emissive_mask |= select(0u, 1u << i, agaa_gbuffer_emissive_bits(material) != 0u);
        (*s).same0 |= select(0u, 1u << i, (*s).model[i] == (*s).model[0]);
        (*s).bounds = light_bounds_add((*s).bounds, (*s).depth[i], (*s).model[i]);
    }
}

// A pixel's samples loaded, decoded, and their bounds and masks.
fn light_load_samples(xy: vec2<u32>) -> LightSamples {
    var s: LightSamples;
    s.same0 = 0u;
    s.emissive_mask = 0u;
    s.bounds = LightBounds(3.4e38, 0.0);
    light_load_chunk(xy, 0u, &s);
    if SAMPLES > 4u {
        light_load_chunk(xy, 4u, &s);
    }
    if SAMPLES > 8u {
        light_load_chunk(xy, 8u, &s);
        light_load_chunk(xy, 12u, &s);
    }
    return s;
}

// SSAA loads only the depth bounds before the barriers.
fn light_depth_bounds(xy: vec2<u32>) -> LightBounds {
    var b = LightBounds(3.4e38, 0.0);
    for (var i = 0u; i < SAMPLES; i++) {
        b = light_bounds_add(b, agaa_gbuffer_depth(textureLoad(g0, xy, i, 0)), agaa_gbuffer_shading_model(textureLoad(g1, xy, i, 0)));
    }
    return b;
}

// A sweep's farthest sample and its fields, kept as it is found (the
// samples are indexed by loop counters only, so they stay registers).
struct LightSeed {
    index: u32,
    distance: f32,
    depth: f32,
    normal: vec3<f32>,
    a2: f32,
}

// Samples first .. first + LIGHT_CHUNK of light_farthest_from.
fn light_farthest_chunk(s: ptr<function, LightSamples>, seed: LightSeed, first: u32, distances: ptr<function, array<f32, 16>>, best: ptr<function, LightSeed>) {
    for (var k = 0u; k < min(SAMPLES, LIGHT_CHUNK); k++) {
        let j = first + k;
        let d = agaa_cluster_distance((*s).model[0], seed.depth, seed.normal, (*s).model[0], (*s).depth[j], (*s).normal[j]);
        (*distances)[j] = d;
        if j != seed.index && d > (*best).distance {
            *best = LightSeed(j, d, (*s).depth[j], (*s).normal[j], (*s).a2[j]);
        }
    }
}

// The sample farthest from `seed` (ties: the smaller index), skipping
// seed.index; the seed itself when there is none. Each sample's distance
// from the seed is kept in `distances` (the assignment's distances to its
// first seed: cluster_distance is symmetric to the bit). Rust twin: cluster.rs farthest_from
fn light_farthest_from(s: ptr<function, LightSamples>, seed: LightSeed, distances: ptr<function, array<f32, 16>>) -> LightSeed {
    var best = LightSeed(seed.index, -1.0, seed.depth, seed.normal, seed.a2);
    light_farthest_chunk(s, seed, 0u, distances, &best);
    if SAMPLES > 4u {
        light_farthest_chunk(s, seed, 4u, distances, &best);
    }
    if SAMPLES > 8u {
        light_farthest_chunk(s, seed, 8u, distances, &best);
        light_farthest_chunk(s, seed, 12u, distances, &best);
    }
    return best;
}

// The assignment of a pixel's samples: bit i the aggregate of sample i,
// and the aggregates' models. Rust twin: cluster.rs Clusters
struct LightClusters {
    mask: u32,
    models: vec2<u32>,
}

// One model's seeds: two farthest-point sweeps (`to_a` keeps each sample's
// distance to the second sweep's seed a), and whether they split by the
// distance or the lobe criterion.
struct LightSeeds {
    b: LightSeed,
    split: bool,
}

// Rust twin: the sweeps and the split of the one-model branch of
// cluster.rs assign_clusters_with_margin
fn light_seeds(s: ptr<function, LightSamples>, to_a: ptr<function, array<f32, 16>>) -> LightSeeds {
    var to_0: array<f32, 16>;
    let a = light_farthest_from(s, LightSeed(0u, 0.0, (*s).depth[0], (*s).normal[0], (*s).a2[0]), &to_0);
    let b = light_farthest_from(s, a, to_a);
    let t = frame.split_threshold;
    var split = b.distance > t;
    if LOBE_SPLIT {
        split = b.distance > 0.0 && (t < 0.0 || light_lobe_split(a.depth, a.normal, a.a2, b.depth, b.normal, b.a2, t));
    }
    return LightSeeds(b, SAMPLES > 1u && split);
}

// The samples whose model is `model`, one bit each.
fn light_model_mask(s: ptr<function, LightSamples>, model: u32) -> u32 {
    var mask = 0u;
    for (var j = 0u; j < SAMPLES; j++) {
        mask |= select(0u, 1u << j, (*s).model[j] == model);
    }
    return mask;
}

// Several models: the two most frequent get the aggregates, the smaller id
// aggregate 0 (in0 and in1 their samples). The loop runs once per
// distinct model after model[0], whose samples the load marked (same0),
// so where a driver runs both sides of every branch (lavapipe and llvmpipe
// mask them) a pixel of one model pays one masked pass, O(N), not the
// O(N²) of a pair loop. Each model's mask is kept with its rank, so the
// pair's masks are not counted again. Sample k's model is decoded again
// from its texel (the same function on the same bits as the load's), a
// fetch that costs less than a select over the samples (a run-time index
// into them would put them in memory).
// Rust twin: the model ranking of cluster.rs assign_clusters_with_margin
struct LightModels {
    pair: vec2<u32>,
    in0: u32,
    in1: u32,
}

fn light_model_pair(xy: vec2<u32>, s: ptr<function, LightSamples>) -> LightModels {
    let all = (1u << SAMPLES) - 1u;
    var first_id = (*s).model[0];
    var first_mask = (*s).same0;
    var second_id = 0u;
    var second_mask = 0u;
    var rest = all & ~first_mask;
    while rest != 0u {
        let k = firstTrailingBit(rest);
        let model = agaa_gbuffer_shading_model(textureLoad(g1, xy, k, 0));
        let same = light_model_mask(s, model);
        rest &= ~same;
        let count = countOneBits(same);
        if light_ranks_before(count, model, countOneBits(first_mask), first_id) {
            second_id = first_id;
            second_mask = first_mask;
            first_id = model;
            first_mask = same;
        } else if second_mask == 0u || light_ranks_before(count, model, countOneBits(second_mask), second_id) {
            second_id = model;
            second_mask = same;
        }
    }
    let pair = vec2<u32>(min(first_id, second_id), max(first_id, second_id));
    return LightModels(pair, select(second_mask, first_mask, pair.x == first_id), select(second_mask, first_mask, pair.y == first_id));
}

// A reference's distances to the samples, as the assignment reads them:
// the nearest of aggregate 0's and of aggregate 1's samples (several
// models), and the samples nearer to it than to seed a (one model).
struct LightNear {
    to0: f32,
    to1: f32,
    closer: u32,
}

// Samples first .. first + LIGHT_CHUNK of the reference's distances.
fn light_near_chunk(s: ptr<function, LightSamples>, depth: f32, normal: vec3<f32>, m: LightModels, to_a: ptr<function, array<f32, 16>>, first: u32, near: ptr<function, LightNear>) {
    for (var k = 0u; k < min(SAMPLES, LIGHT_CHUNK); k++) {
        let j = first + k;
        let d = agaa_cluster_distance(0u, depth, normal, 0u, (*s).depth[j], (*s).normal[j]);
        (*near).to0 = select((*near).to0, min((*near).to0, d), ((m.in0 >> j) & 1u) == 1u);
        (*near).to1 = select((*near).to1, min((*near).to1, d), ((m.in1 >> j) & 1u) == 1u);
        (*near).closer |= select(0u, 1u << j, d < (*to_a)[j]);
    }
}

// Clustering. One model: each sample joins the nearer of the seeds a and b
// (where they split); several models: a sample of a third model joins the
// aggregate holding its nearest sample. Both are a reference's distances
// to every sample (b's, or each third-model sample's; cluster_distance is
// symmetric to the bit), so one loop serves both: the Mesa targets run
// both branches and every loop at least once, and one loop of distances
// costs a vector of lanes one reference's where two loops cost two. A
// third-model reference is decoded again from its texel, as
// light_model_pair reads a model.
// Rust twin: math/src/cluster.rs assign_clusters
fn light_assign_clusters(xy: vec2<u32>, s: ptr<function, LightSamples>) -> LightClusters {
    if !CLUSTER {
        // One aggregate whatever the samples (a measurement variant).
        return LightClusters(0u, vec2<u32>((*s).model[0]));
    }
    var to_a: array<f32, 16>;
    let seeds = light_seeds(s, &to_a);
    let m = light_model_pair(xy, s);
    let all = (1u << SAMPLES) - 1u;
    let one = (*s).same0 == all;
    var pending = select(all & ~(m.in0 | m.in1), select(0u, 1u, seeds.split), one);
    var mask = select(m.in1, 0u, one);
    while pending != 0u {
        let k = firstTrailingBit(pending);
        pending &= pending - 1u;
        let surface = textureLoad(g0, xy, k, 0);
        let depth = select(agaa_gbuffer_depth(surface), seeds.b.depth, one);
        let normal = select(agaa_gbuffer_normal(surface), seeds.b.normal, one);
        var near = LightNear(3.4e38, 3.4e38, 0u);
        light_near_chunk(s, depth, normal, m, &to_a, 0u, &near);
        if SAMPLES > 4u {
            light_near_chunk(s, depth, normal, m, &to_a, 4u, &near);
        }
        if SAMPLES > 8u {
            light_near_chunk(s, depth, normal, m, &to_a, 8u, &near);
            light_near_chunk(s, depth, normal, m, &to_a, 12u, &near);
        }
        if one {
            // Labels: aggregate 0 is the one holding sample 0.
            mask = select(near.closer, near.closer ^ all, (near.closer & 1u) == 1u);
        } else if near.to1 < near.to0 {
            mask |= 1u << k;
        }
    }
    return LightClusters(mask, select(m.pair, vec2<u32>((*s).model[0]), one));
}
