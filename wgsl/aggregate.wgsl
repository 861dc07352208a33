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

// SGGX lobe: the mean matrix projected back to GGX, the spread counted as in
// Toksvig's convention: α² = 2 α̃² − ᾱ² (α̃² from sggx_to_ggx), floored at ᾱ².
// Mirror: math/src/aggregate.rs aggregate_lobe_sggx
fn agaa_aggregate_lobe_sggx(s: AgaaSggx, mean_normal: vec3<f32>, mean_a2: f32) -> AgaaGgxLobe {
    let lobe = agaa_sggx_to_ggx(s, mean_normal);
    let mean = agaa_clamp_a2(mean_a2);
    return AgaaGgxLobe(lobe.normal, agaa_clamp_a2(max(2.0 * lobe.a2_iso - mean, mean)));
}
