// The lighting pass's second stage (light.wgsl has the pass): each
// aggregate's attributes averaged once and its lobe built.
// Rust twin: math/src/stages/formulas.rs aggregate_samples

// The two aggregates' sums, in the order of aggregate_samples.
struct LightSums {
    normal: array<vec3<f32>, 2>,
    a2: array<f32, 2>,
    diffuse: array<vec3<f32>, 2>,
    f0: array<vec3<f32>, 2>,
    depth: array<f32, 2>,
    shadow: array<f32, 2>,
    sg: array<AgaaSggx, 2>,
}

// Samples first .. first + LIGHT_CHUNK of light_aggregate_samples, added
// to `sums`; w0 and w1 the aggregates' weights (1 / members).
fn light_aggregate_chunk(xy: vec2<u32>, s: ptr<function, LightSamples>, mask: u32, first: u32, w0: f32, w1: f32, sums: ptr<function, LightSums>) {
    for (var j = 0u; j < min(SAMPLES, LIGHT_CHUNK); j++) {
        let i = first + j;
        // The surface fields come from the samples (the decode's are unused).
        let g = agaa_gbuffer_decode(textureLoad(g0, xy, i, 0), textureLoad(g1, xy, i, 0));
        let dc = agaa_diffuse_color(g.base_color, g.metallic);
        let f0 = agaa_specular_color(g.base_color, g.metallic, g.specular);
        let in1 = ((mask >> i) & 1u) == 1u;
        (*sums).normal[0] += select((*s).normal[i], vec3<f32>(0.0), in1);
        (*sums).normal[1] += select(vec3<f32>(0.0), (*s).normal[i], in1);
        (*sums).a2[0] += select((*s).a2[i], 0.0, in1);
        (*sums).a2[1] += select(0.0, (*s).a2[i], in1);
        (*sums).diffuse[0] += select(dc, vec3<f32>(0.0), in1);
        (*sums).diffuse[1] += select(vec3<f32>(0.0), dc, in1);
        (*sums).f0[0] += select(f0, vec3<f32>(0.0), in1);
        (*sums).f0[1] += select(vec3<f32>(0.0), f0, in1);
        (*sums).depth[0] += select((*s).depth[i], 0.0, in1);
        (*sums).depth[1] += select(0.0, (*s).depth[i], in1);
        (*sums).shadow[0] += select(g.shadow, 0.0, in1);
        (*sums).shadow[1] += select(0.0, g.shadow, in1);
        if NDF == NDF_SGGX || NDF == NDF_SGGX_ANISO {
            let t = agaa_sggx_from_normal((*s).normal[i], (*s).a2[i]);
            (*sums).sg[0] = agaa_sggx_add((*sums).sg[0], t, select(w0, 0.0, in1));
            (*sums).sg[1] = agaa_sggx_add((*sums).sg[1], t, select(0.0, w1, in1));
        }
    }
}

// Aggregation: every member's attributes in the format used for shading,
// summed per aggregate in sample order (the twin's order; a non-member
// adds an exact zero), then each aggregate built from its means. The
// material is loaded again rather than kept from light_load_samples:
// measured no slower, and that keeps 6 words per sample instead of 13.
// Rust twin: stages aggregate_samples, for aggregates 0 and 1
fn light_aggregate_samples(xy: vec2<u32>, s: ptr<function, LightSamples>, c: LightClusters) -> array<LightPoint, 2> {
    let count1 = countOneBits(c.mask);
    let w0 = 1.0 / f32(max(SAMPLES - count1, 1u));
    let w1 = 1.0 / f32(max(count1, 1u));
    var sums: LightSums;
    light_aggregate_chunk(xy, s, c.mask, 0u, w0, w1, &sums);
    if SAMPLES > 4u {
        light_aggregate_chunk(xy, s, c.mask, 4u, w0, w1, &sums);
    }
    if SAMPLES > 8u {
        light_aggregate_chunk(xy, s, c.mask, 8u, w0, w1, &sums);
        light_aggregate_chunk(xy, s, c.mask, 12u, w0, w1, &sums);
    }
    let ndc = frame_ndc(frame, xy, vec2<f32>(0.0));
    return array<LightPoint, 2>(
        light_aggregate_point(sums.normal[0] * w0, sums.a2[0] * w0, sums.sg[0], sums.diffuse[0] * w0, sums.f0[0] * w0,
            sums.depth[0] * w0, sums.shadow[0] * w0, c.models.x, ndc),
        light_aggregate_point(sums.normal[1] * w1, sums.a2[1] * w1, sums.sg[1], sums.diffuse[1] * w1, sums.f0[1] * w1,
            sums.depth[1] * w1, sums.shadow[1] * w1, c.models.y, ndc),
    );
}

// An aggregate from its members' means (the NDF of NDF), the filter's
// widening scaled by frame.spread_scale, and the α² of its unwidened and
// fully Toksvig-widened lobes (spread_a2, what its predicted aggregation
// error compares). Rust twin: the end of stages aggregate_samples
fn light_aggregate_point(normal: vec3<f32>, a2: f32, sg: AgaaSggx, diffuse: vec3<f32>, f0: vec3<f32>, depth: f32, shadow: f32, model: u32, ndc: vec2<f32>) -> LightPoint {
    var lobe = agaa_aggregate_lobe_mean(normal, a2);
    var widened = sg;
    var basis = LightSggxFrame(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), sg);
    if NDF == NDF_TOKSVIG {
        lobe = agaa_aggregate_lobe_toksvig(normal, a2);
    } else if NDF == NDF_SGGX {
        lobe = agaa_aggregate_lobe_sggx(sg, normal, a2);
    } else if NDF == NDF_SGGX_ANISO {
        widened = light_sggx_widened(sg, lobe);
        basis = light_sggx_frame(widened);
    }
    // The members' mean α², clamped: the widening's base and the unwidened
    // spread lobe.
    let m = agaa_clamp_a2(a2);
    let k = frame.spread_scale;
    if k != 1.0 && (NDF == NDF_TOKSVIG || NDF == NDF_SGGX) {
        lobe.a2_iso = agaa_clamp_a2(m + k * (lobe.a2_iso - m));
    }
    let spread_a2 = vec2<f32>(m, agaa_aggregate_lobe_toksvig(normal, m).a2_iso);
    return LightPoint(lobe, widened, basis, diffuse, f0, agaa_view_position(ndc, depth, frame.tan_half_fov), shadow, model, spread_a2);
}

// The aggregate's mean SGGX matrix with its spread over the mean lobe's
// doubled (the convention of agaa_aggregate_lobe_sggx: the normals' slope
// variance σ² enters the mean matrix once, a lobe's α² holds 2σ²) and
// scaled by frame.spread_scale k: with t = 2k, S₀ the mean lobe's
// surface-like matrix, D = S − S₀, T = I − n̄n̄ᵀ, S' = S₀ + t D up to t = 1
// (S itself), then S + (t − 1) T D T, which stays positive definite where
// the straight line does not; t < 0 as 0. Rust twin: stages sggx_widened
fn light_sggx_widened(s: AgaaSggx, mean: AgaaGgxLobe) -> AgaaSggx {
    let s0 = agaa_sggx_from_normal(mean.normal, mean.a2_iso);
    let t = max(2.0 * frame.spread_scale, 0.0);
    let d = AgaaSggx(s.diag - s0.diag, s.off - s0.off);
    if t <= 1.0 {
        return AgaaSggx(s0.diag + d.diag * t, s0.off + d.off * t);
    }
    // T D T = D − n uᵀ − u nᵀ + (nᵀ D n) n nᵀ, u = D n.
    let n = mean.normal;
    let u = agaa_sggx_mul(d, n);
    let q = dot(n, u);
    let diag = d.diag - n * u * 2.0 + n * n * q;
    let cross = vec3<f32>(n.x * u.y + u.x * n.y, n.x * u.z + u.x * n.z, n.y * u.z + u.y * n.z);
    let off = d.off - cross + vec3<f32>(n.x * n.y, n.x * n.z, n.y * n.z) * q;
    let e = t - 1.0;
    return AgaaSggx(s.diag + diag * e, s.off + off * e);
}
