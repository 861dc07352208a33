// Clustering: per pixel, the N samples' model, depth and normal → the
// aggregate of each sample and the aggregates' models, packed in the seed's
// 16-bit layout for N ≤ 8 (two pixels per u32 word, since GL cannot store
// to R16Uint textures and one layout serves both targets) and 32-bit for N = 16.
// Rust twin: math/src/cluster.rs assign_clusters_with_margin.

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var g0: texture_2d_array<u32>;
@group(0) @binding(2) var g1: texture_2d_array<u32>;
@group(0) @binding(3) var<storage, read_write> meta_words: array<atomic<u32>>;

// Total order of f32 bits (negative below positive), for the tie keys.
fn order_key(x: f32) -> u32 {
    let b = bitcast<u32>(x);
    return select(b | 0x80000000u, ~b, (b >> 31u) == 1u);
}

@compute @workgroup_size(8, 8)
fn cluster_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    if gid.x >= frame.size.x || gid.y >= frame.size.y {
        return;
    }
    let n = frame.samples;
    var depth: array<f32, 16>;
    var normal: array<vec3<f32>, 16>;
    var model: array<u32, 16>;
    var keys: array<array<u32, 5>, 16>;
    for (var i = 0u; i < n; i++) {
        let t0 = textureLoad(g0, gid.xy, i, 0);
        let t1 = textureLoad(g1, gid.xy, i, 0);
        depth[i] = bitcast<f32>(t0.x);
        normal[i] = agaa_oct_decode(vec2<f32>(bitcast<f32>(t0.y), bitcast<f32>(t0.z)));
        model[i] = (t1.w >> 16u) & 0xffu;
        keys[i] = array<u32, 5>(model[i], order_key(depth[i]), order_key(normal[i].x), order_key(normal[i].y), order_key(normal[i].z));
    }
    // Distinct models and their counts, in order of first appearance.
    var ids: array<u32, 16>;
    var counts: array<u32, 16>;
    var models = 0u;
    for (var i = 0u; i < n; i++) {
        var found = false;
        for (var k = 0u; k < models; k++) {
            if ids[k] == model[i] {
                counts[k] += 1u;
                found = true;
            }
        }
        if !found {
            ids[models] = model[i];
            counts[models] = 1u;
            models += 1u;
        }
    }
    var mask = 0u;
    var pair = vec2<u32>(ids[0], ids[0]);
    if models == 1u {
        // The farthest pair, ties broken by the samples' keys.
        var best_a = 0u;
        var best_b = 0u;
        var best_d = -1.0;
        for (var i = 0u; i < n; i++) {
            for (var j = i + 1u; j < n; j++) {
                let d = agaa_cluster_distance(model[i], depth[i], normal[i], model[j], depth[j], normal[j]);
                var a = i;
                var b = j;
                if key_less(keys[j], keys[i]) {
                    a = j;
                    b = i;
                }
                var better = d > best_d;
                if d == best_d {
                    better = key_less(keys[a], keys[best_a]) || (keys_equal(keys[a], keys[best_a]) && key_less(keys[b], keys[best_b]));
                }
                if better {
                    best_a = a;
                    best_b = b;
                    best_d = d;
                }
            }
        }
        if n > 1u && best_d > frame.split_threshold {
            for (var i = 0u; i < n; i++) {
                let to_b = agaa_cluster_distance(model[i], depth[i], normal[i], model[best_b], depth[best_b], normal[best_b]);
                let to_a = agaa_cluster_distance(model[i], depth[i], normal[i], model[best_a], depth[best_a], normal[best_a]);
                if to_b < to_a {
                    mask |= 1u << i;
                }
            }
        }
    } else {
        // The two most frequent models (ties: the smaller id) get the aggregates.
        var first = 0u;
        for (var k = 1u; k < models; k++) {
            if counts[k] > counts[first] || (counts[k] == counts[first] && ids[k] < ids[first]) {
                first = k;
            }
        }
        var second = select(0u, 1u, first == 0u);
        for (var k = 0u; k < models; k++) {
            if k != first && (counts[k] > counts[second] || (counts[k] == counts[second] && ids[k] < ids[second])) {
                second = k;
            }
        }
        pair = vec2<u32>(min(ids[first], ids[second]), max(ids[first], ids[second]));
        for (var i = 0u; i < n; i++) {
            if model[i] == pair.y {
                mask |= 1u << i;
            }
        }
        // The rest join the aggregate holding their nearest sample.
        for (var i = 0u; i < n; i++) {
            if model[i] != pair.x && model[i] != pair.y {
                var near0 = 3.4e38;
                var near1 = 3.4e38;
                for (var j = 0u; j < n; j++) {
                    let d = agaa_cluster_distance(0u, depth[i], normal[i], 0u, depth[j], normal[j]);
                    if model[j] == pair.x {
                        near0 = min(near0, d);
                    }
                    if model[j] == pair.y {
                        near1 = min(near1, d);
                    }
                }
                if near1 < near0 {
                    mask |= 1u << i;
                }
            }
        }
    }
    let packed = agaa_meta_pack(n, mask, pair.x, pair.y);
    let pixel = gid.y * frame.size.x + gid.x;
    if n <= 8u {
        atomicOr(&meta_words[pixel >> 1u], packed << (16u * (pixel & 1u)));
    } else {
        atomicStore(&meta_words[pixel], packed);
    }
}

// Lexicographic order of two tie keys.
fn key_less(a: array<u32, 5>, b: array<u32, 5>) -> bool {
    for (var k = 0u; k < 5u; k++) {
        if a[k] != b[k] {
            return a[k] < b[k];
        }
    }
    return false;
}

fn keys_equal(a: array<u32, 5>, b: array<u32, 5>) -> bool {
    return !key_less(a, b) && !key_less(b, a);
}
