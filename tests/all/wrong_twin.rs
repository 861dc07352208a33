//! The mirror diff catches WGSL twins that drifted from their Rust
//! functions: hand mutants of the real sources, one or more per function
//! family, each required to be caught on every GPU target.
//!
//! WGSL has no mutation tool, so this is the list (math/MUTANTS.md has
//! cargo-mutants' results for the Rust side). Each mutant replaces one
//! anchor, which must occur exactly once in its module, and is caught when
//! the mirror diff of its function fails: a result outside the registry's
//! bound against f64, or a GPU result that leaves its measured agreement
//! with the Rust f32 result. The second check exists because the f64 bound
//! of a function allows for every rounding WGSL permits, while Mesa's
//! lavapipe and llvmpipe, the CI targets, return the Rust result bit for bit
//! on most functions (`agaa_bench::expect`): a drift to an equivalent-looking formula
//! that rounds differently, or that departs only a few ULP, passes the first
//! check and fails the second. Where a mutant hides where no random case
//! goes, the registry carries a hard case that reaches it (the rows
//! commented in `math/src/registry/table.rs`).

use agaa_bench::Harness;
use agaa_bench::cases::{hard_rows, random_rows};
use agaa_bench::compare::compare;
use agaa_bench::expect::expected;
use agaa_math::registry::{Entry, find, ulp_distance};
use agaa_tests::gpu_harnesses;
use agaa_wgsl::{Composed, Module, compose};

/// One hand mutant of a WGSL twin.
struct HandMutant {
    /// The module whose source is edited.
    module: Module,
    /// The registry function whose mirror diff must catch it.
    function: &'static str,
    /// The line (or part of one) replaced; it must occur exactly once.
    anchor: &'static str,
    /// What replaces it.
    mutant: &'static str,
    /// The drift it stands for.
    what: &'static str,
}

const fn m(
    module: Module,
    function: &'static str,
    anchor: &'static str,
    mutant: &'static str,
    what: &'static str,
) -> HandMutant {
    HandMutant { module, function, anchor, mutant, what }
}

use Module::{Aggregate, Brdf, Cluster, Guard, Kaplanyan, Sggx, Toksvig, Tonemap, View};

const MUTANTS: &[HandMutant] = &[
    m(
        Brdf,
        "d_ggx",
        "let d = (1.0 - c) * (1.0 + c) + c * c * a;",
        "let d = (c * a - c) * c + 1.0;",
        "UE4's form of the denominator, which cancels near n·h = 1",
    ),
    m(
        Brdf,
        "f_schlick",
        "saturate(50.0 * specular_color.y)",
        "saturate(50.0 * specular_color.x)",
        "the occlusion term read from red instead of green",
    ),
    m(
        Brdf,
        "standard_shading",
        "saturate(abs(dot(n, v)) + AGAA_N_DOT_V_BIAS)",
        "saturate(dot(n, v) + AGAA_N_DOT_V_BIAS)",
        "back-facing normals shaded black (|n·v| lost)",
    ),
    m(
        Brdf,
        "half_vector",
        "return s * (1.0 / sqrt(max(dot(s, s), AGAA_MIN_LEN2)));",
        "return s * 0.5;",
        "the half vector not normalized",
    ),
    m(
        Brdf,
        "d_ggx_vec",
        "let d = max(sin2 + c * c * a, a);",
        "let d = sin2 + c * c * a;",
        "the denominator floor dropped (a short h)",
    ),
    m(Guard, "pow5", "return x2 * x2 * x;", "return x2 * x2;", "x⁴ for x⁵"),
    m(
        Guard,
        "orthonormal_tangent",
        "let s = select(-1.0, 1.0, n.z >= 0.0);",
        "let s = select(-1.0, 1.0, n.z > 0.0);",
        "sign(0) = −1 (n.z = 0 exactly)",
    ),
    m(
        Guard,
        "normalize_or",
        "if l2 >= AGAA_MIN_LEN2 {",
        "if l2 > AGAA_MIN_LEN2 {",
        "the guard's edge moved by one (|v|² = MIN_LEN2)",
    ),
    m(
        Toksvig,
        "toksvig_a2",
        "l0 >= 1.0 - AGAA_TOKSVIG_LENGTH_SLACK",
        "l0 > 1.0 - AGAA_TOKSVIG_LENGTH_SLACK",
        "the length slack's edge excluded",
    ),
    m(
        Toksvig,
        "toksvig_a2",
        "let num = a * len2 + (1.0 - a) * ((1.0 - len) * (1.0 + len));",
        "let num = a * len2 + (1.0 - len) * (1.0 + len);",
        "the (1 − α²) weight of the spread dropped",
    ),
    m(
        Sggx,
        "sggx_d",
        "vec3<f32>(dot(m, t), dot(m, b), dot(m, n))",
        "vec3<f32>(dot(m, b), dot(m, t), dot(m, n))",
        "the eigen frame's tangents swapped",
    ),
    m(
        Sggx,
        "sggx_d_adjugate",
        "+ 2.0 * (a_xy * m.x * m.y",
        "+ (a_xy * m.x * m.y",
        "the adjugate's off-diagonal terms counted once",
    ),
    m(
        Sggx,
        "sggx_to_ggx_aniso",
        "angle = 0.5 * atan2(-off, -h);",
        "angle = 0.5 * atan2(off, -h);",
        "the tangent block's angle mirrored",
    ),
    m(
        Sggx,
        "sggx_quad",
        "+ 2.0 * (s.off.x * w.x * w.y",
        "+ (s.off.x * w.x * w.y",
        "the quadratic form's off-diagonal terms counted once",
    ),
    m(
        Sggx,
        "sggx_from_normal",
        "vec3<f32>(a) + n * n * k",
        "vec3<f32>(a) + n * n - n * n * a",
        "the same matrix rounded differently (within the f64 bound)",
    ),
    m(
        Sggx,
        "sggx_specular",
        "(n_dot_v + agaa_sggx_sigma(s, v))",
        "(n_dot_v + agaa_sggx_sigma(s, l))",
        "σ of the light in the view's masking term",
    ),
    m(
        Kaplanyan,
        "kaplanyan_hpp",
        "let frame_t = cross(frame_n, frame_s);",
        "let frame_t = cross(frame_s, frame_n);",
        "the bitangent's sign flipped",
    ),
    m(
        Kaplanyan,
        "kaplanyan_hpp",
        "let frame_n = agaa_normalize_or(normal, vec3<f32>(0.0, 0.0, 1.0));",
        "let frame_n = normal;",
        "an interpolated normal not normalized",
    ),
    m(
        Kaplanyan,
        "kaplanyan_rect",
        "let r = (abs(dhpp_dx) + abs(dhpp_dy)) * 0.5;",
        "let r = abs(dhpp_dx + dhpp_dy) * 0.5;",
        "|a + b| for |a| + |b|",
    ),
    m(
        Kaplanyan,
        "quad_mean_step",
        "let offset = f32(pixel & 1u) - 0.5;",
        "let offset = 0.5 - f32(pixel & 1u);",
        "the step toward the wrong neighbour",
    ),
    m(Kaplanyan, "kaplanyan_a2", "max(cov.x, cov.y)", "min(cov.x, cov.y)", "the shorter edge of the rectangle"),
    m(
        Cluster,
        "cluster_distance",
        "max(max(abs(depth_a), abs(depth_b)), AGAA_MIN_CLUSTER_DEPTH)",
        "max(max(depth_a, depth_b), AGAA_MIN_CLUSTER_DEPTH)",
        "depths assumed positive",
    ),
    m(
        Cluster,
        "cluster_distance",
        "let dn = saturate(0.5 * sqrt(dot(dn_v, dn_v)));",
        "let dn = saturate(0.25 * dot(dn_v, dn_v));",
        "the squared chord (the previous, non-metric term)",
    ),
    m(Cluster, "meta_pack", "let keep = (1u << n) - 1u;", "let keep = 1u << n;", "the sample mask off by one bit"),
    m(
        Aggregate,
        "aggregate_lobe_sggx",
        "max((trace - q) / q - mean, mean)",
        "max(0.5 * (trace - q) / q, mean)",
        "Heitz's ratio alone (the spread counted once)",
    ),
    m(
        Aggregate,
        "aggregate_lobe_toksvig",
        "agaa_toksvig_a2(mean_a2, length(mean_normal))",
        "agaa_toksvig_a2(mean_a2, dot(mean_normal, mean_normal))",
        "|N̄|² for |N̄|",
    ),
    m(
        Tonemap,
        "tonemap_karis",
        "cc / (1.0 + max(max(cc.x, cc.y), cc.z))",
        "cc / (1.0 + max(cc.x, cc.y))",
        "blue left out of the max",
    ),
    m(
        Tonemap,
        "tonemap_karis_inv",
        "(1.0 - max(max(tt.x, tt.y), tt.z))",
        "(1.0 - max(tt.x, tt.y))",
        "blue left out of the inverse's max",
    ),
    m(
        View,
        "view_position",
        "vec3<f32>(xy.x, xy.y, -view_depth)",
        "vec3<f32>(xy.x, xy.y, view_depth)",
        "view space looking down +Z",
    ),
    m(
        View,
        "view_position",
        "let xy = ndc * tan_half_fov * view_depth;",
        "let xy = ndc * tan_half_fov;",
        "the ray not scaled by depth",
    ),
];

/// The library with `anchor` replaced by `mutant` in `module`.
fn mutated_library(module: Module, anchor: &str, mutant: &str) -> Composed {
    let src = module.source();
    let count = src.matches(anchor).count();
    assert_eq!(count, 1, "anchor `{anchor}` occurs {count} times in {}: update it", module.path());
    let mut c = compose(&[]);
    for m in Module::ALL {
        let s = if m == module { src.replace(anchor, mutant) } else { m.source().to_string() };
        c = c.with(m.path(), &s);
    }
    c
}

/// The rows of the mirror diff: seeded random cases plus the hard cases.
fn rows(e: &Entry) -> Vec<Vec<f64>> {
    let mut rows = random_rows(e, 4096, 7);
    rows.extend(hard_rows(e, true));
    rows
}

/// The largest ULP distance from the CPU result over all slots (0 when
/// every slot is bit-identical).
fn disagreement(got: &[Vec<f64>], cpu: &[Vec<f64>]) -> f64 {
    got.iter().zip(cpu).flat_map(|(g, c)| g.iter().zip(c).map(|(&g, &c)| ulp_distance(g, c))).fold(0.0, f64::max)
}

/// The agreement with the CPU the target is expected to keep (`agaa_bench::expect`).
fn agreement(function: &str, h: &Harness) -> Option<agaa_bench::expect::Agreement> {
    expected(function, h.gpu().target, &h.gpu().info.name)
}

/// How `library` fares on `e` and `h`: `(within the f64 bound, disagreement
/// with the CPU in ULP)`, with the first failure when there is one.
fn diff(e: &'static Entry, h: &Harness, library: &Composed, rows: &[Vec<f64>]) -> (bool, f64, Option<String>) {
    let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    let got = h.run(library, &e.wgsl_name(), rows).unwrap_or_else(|err| panic!("{}: {err}", e.name));
    let s = compare(e, h.gpu().target, rows, &got, &reference, Some(&cpu), agreement(e.name, h));
    (s.pass(), disagreement(&got, &cpu), s.examples.first().cloned())
}

#[test]
fn every_hand_mutant_is_caught_on_every_target() {
    let harnesses = gpu_harnesses();
    let mut escaped = Vec::new();
    for h in &harnesses {
        let target = h.gpu().target;
        // The real twins pass both checks: otherwise catching means nothing.
        let mut functions: Vec<&str> = MUTANTS.iter().map(|mu| mu.function).collect();
        functions.dedup();
        for f in functions {
            let e = find(f).unwrap();
            let rows = rows(e);
            let (pass, worst, first) = diff(e, h, &agaa_wgsl::library(), &rows);
            assert!(pass, "{f} on {target}: the real twin fails its bound or its expectation: {first:?}");
            eprintln!("{f} on {target}: the real twin is {worst} ULP from the CPU");
        }
        for mu in MUTANTS {
            let e = find(mu.function).unwrap();
            let lib = mutated_library(mu.module, mu.anchor, mu.mutant);
            let rows = rows(e);
            let (pass, worst, first) = diff(e, h, &lib, &rows);
            // `compare` holds the GPU to the f64 bound and to its expectation.
            if pass {
                escaped.push(format!(
                    "{} on {target}: `{}` ({}) escaped, {worst} ULP from the CPU",
                    mu.function, mu.mutant, mu.what
                ));
                continue;
            }
            let by = format!("the f64 bound or the expectation ({})", first.unwrap_or_default());
            eprintln!("caught on {target}: {} / {}: {by}", mu.function, mu.what);
        }
    }
    assert!(escaped.is_empty(), "{}", escaped.join("\n"));
}

#[test]
fn an_unwritten_output_slot_is_an_error() {
    // A wrapper that skips case 1: its slots keep the sentinel.
    let lib = agaa_wgsl::library();
    let (module, _) = agaa_wgsl::validate(&lib).unwrap();
    let mut w = agaa_wgsl::wrapper::compute_wrapper(&module, "agaa_pow5").unwrap();
    let guard = "if i >= agaa_count.x {";
    assert!(w.source.contains(guard));
    w.source = w.source.replace(guard, "if i >= agaa_count.x || i == 1u {");
    for h in gpu_harnesses() {
        let err = h.run_wrapper(&lib, w.clone(), &[vec![0.5], vec![0.25], vec![1.0]]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "agaa_pow5: case 1 output slot 0 was never written by the shader",
            "{}",
            h.gpu().target
        );
    }
}

#[test]
fn rows_that_do_not_fit_the_signature_are_refused() {
    for h in gpu_harnesses() {
        let err = h.run(&agaa_wgsl::library(), "agaa_pow5", &[vec![0.5, 0.5]]).unwrap_err();
        assert!(err.to_string().contains("agaa_pow5: case 0 has 2 values, the signature takes 1"), "{err}");
        let err = h.run(&agaa_wgsl::library(), "agaa_pow5", &[vec![f64::NAN]]).unwrap_err();
        assert!(err.to_string().contains("not finite"), "{err}");
        let err = h.run(&agaa_wgsl::library(), "no_such_fn", &[vec![0.5]]).unwrap_err();
        assert!(err.to_string().contains("no WGSL function `no_such_fn`"), "{err}");
    }
}
