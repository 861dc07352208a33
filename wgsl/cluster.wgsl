// The sample metric and the per-pixel metadata (the seed's R16_UINT for N ≤ 8).
// Mirror: math/src/cluster.rs (the assignment loop is the clustering pass's).

// Mirror: math/src/cluster.rs CLUSTER_DEPTH_TOL, CLUSTER_NORMAL_TOL,
// CLUSTER_INCOMPATIBLE, MIN_CLUSTER_DEPTH
const AGAA_CLUSTER_DEPTH_TOL: f32 = 0.01;
const AGAA_CLUSTER_NORMAL_TOL: f32 = 0.2236068;
const AGAA_CLUSTER_INCOMPATIBLE: f32 = 1048576.0;
const AGAA_MIN_CLUSTER_DEPTH: f32 = 1.1754943508222875e-38; // 2⁻¹²⁶

// d = Δz_rel / CLUSTER_DEPTH_TOL + (|n_a − n_b|/2) / CLUSTER_NORMAL_TOL, a metric,
// CLUSTER_INCOMPATIBLE across shading models.
// Mirror: math/src/cluster.rs cluster_distance
fn agaa_cluster_distance(model_a: u32, depth_a: f32, normal_a: vec3<f32>, model_b: u32, depth_b: f32, normal_b: vec3<f32>) -> f32 {
    if model_a != model_b {
        return AGAA_CLUSTER_INCOMPATIBLE;
    }
    let scale = max(max(abs(depth_a), abs(depth_b)), AGAA_MIN_CLUSTER_DEPTH);
    let dz = saturate(abs(depth_a - depth_b) / scale);
    let dn_v = normal_a - normal_b;
    let dn = saturate(0.5 * sqrt(dot(dn_v, dn_v)));
    // The reciprocals fold to constants, as in the mirror.
    return dz * (1.0 / AGAA_CLUSTER_DEPTH_TOL) + dn * (1.0 / AGAA_CLUSTER_NORMAL_TOL);
}

// Bits 0..8 one bit per sample, 8..12 and 12..16 the models (N ≤ 8);
// 0..16, 16..24, 24..32 for N = 16.
// Mirror: math/src/cluster.rs meta_pack
fn agaa_meta_pack(sample_count: u32, mask: u32, model0: u32, model1: u32) -> u32 {
    let wide = sample_count > 8u;
    let mask_bits = select(8u, 16u, wide);
    let model_bits = select(4u, 8u, wide);
    let n = min(sample_count, mask_bits);
    let keep = (1u << n) - 1u;
    let model_mask = (1u << model_bits) - 1u;
    return (mask & keep) | ((model0 & model_mask) << mask_bits) | ((model1 & model_mask) << (mask_bits + model_bits));
}

// The aggregate (0 or 1) of sample sample_index.
// Mirror: math/src/cluster.rs meta_aggregate
fn agaa_meta_aggregate(packed: u32, sample_index: u32) -> u32 {
    return (packed >> (sample_index & 31u)) & 1u;
}

// The shading model of aggregate which (0 or 1).
// Mirror: math/src/cluster.rs meta_model
fn agaa_meta_model(packed: u32, sample_count: u32, which: u32) -> u32 {
    let wide = sample_count > 8u;
    let mask_bits = select(8u, 16u, wide);
    let model_bits = select(4u, 8u, wide);
    return (packed >> (mask_bits + model_bits * (which & 1u))) & ((1u << model_bits) - 1u);
}
