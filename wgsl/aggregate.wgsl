// Per-aggregate lobes from the samples' averaged attributes.
// Mirror: math/src/aggregate.rs (the loop over samples is the pass's).

// Toksvig lobe: normalized mean normal, α² widened by |N̄|.
// Mirror: math/src/aggregate.rs aggregate_lobe_toksvig
fn aggregate_lobe_toksvig(mean_normal: vec3<f32>, mean_a2: f32) -> GgxLobe {
    return GgxLobe(normalize_or(mean_normal, vec3<f32>(0.0, 0.0, 1.0)), toksvig_a2(mean_a2, length(mean_normal)));
}

// SGGX lobe: the mean matrix projected back to GGX.
// Mirror: math/src/aggregate.rs aggregate_lobe_sggx
fn aggregate_lobe_sggx(s: Sggx, mean_normal: vec3<f32>) -> GgxLobe {
    return sggx_to_ggx(s, mean_normal);
}
