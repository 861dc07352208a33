// Per-aggregate lobes from the samples' averaged attributes.
// Mirror: math/src/aggregate.rs (the loop over samples is the pass's).

// Plain lobe (NDF mode none): normalized mean normal, mean α².
// Mirror: math/src/aggregate.rs aggregate_lobe_mean
fn agaa_aggregate_lobe_mean(mean_normal: vec3<f32>, mean_a2: f32) -> AgaaGgxLobe {
    return AgaaGgxLobe(agaa_normalize_or(mean_normal, vec3<f32>(0.0, 0.0, 1.0)), agaa_clamp_a2(mean_a2));
}

// Toksvig lobe: normalized mean normal, α² widened by |N̄|.
// Mirror: math/src/aggregate.rs aggregate_lobe_toksvig
fn agaa_aggregate_lobe_toksvig(mean_normal: vec3<f32>, mean_a2: f32) -> AgaaGgxLobe {
    return AgaaGgxLobe(agaa_normalize_or(mean_normal, vec3<f32>(0.0, 0.0, 1.0)), agaa_toksvig_a2(mean_a2, length(mean_normal)));
}

// SGGX lobe: the mean matrix read about the mean normal n, q = nᵀSn,
// α̃² = (tr S − q)/(2q), α² = 2α̃² − ᾱ², floored at ᾱ².
// Mirror: math/src/aggregate/formulas.rs aggregate_lobe_sggx
fn agaa_aggregate_lobe_sggx(s: AgaaSggx, mean_normal: vec3<f32>, mean_a2: f32) -> AgaaGgxLobe {
    let n = agaa_normalize_or(mean_normal, vec3<f32>(0.0, 0.0, 1.0));
    let q = max(agaa_sggx_quad(s, n), AGAA_MIN_SGGX_DET);
    let trace = s.diag.x + s.diag.y + s.diag.z;
    let mean = agaa_clamp_a2(mean_a2);
    return AgaaGgxLobe(n, agaa_clamp_a2(max((trace - q) / q - mean, mean)));
}
