//! The registry's own plumbing against what its docs say: types, slot
//! names, WGSL names, lookups, the bound's formula, the flat rows of the
//! texel functions, and the robustness contract rejecting what it must.
//! (cargo-mutants runs only agaa-math's tests, so the registry's code is
//! checked here, not only by the crates that read it.)

use agaa_math::registry::{
    BIT_DECODERS, Basis, Bound, CONSTANTS, CONTRACT_MAX, CONTRACT_MIN, GGX_ANISO, GGX_LOBE, GSAMPLE, GTEXELS, SGGX, Ty,
    WGSL_PREFIX, contract_violation, find, registry, wgsl_constant_name,
};

#[test]
fn types_have_their_wgsl_spelling_width_and_slots() {
    let cases: [(Ty, &str, usize); 10] = [
        (Ty::F32, "f32", 1),
        (Ty::U32, "u32", 1),
        (Ty::Vec2, "vec2<f32>", 2),
        (Ty::Vec3, "vec3<f32>", 3),
        (Ty::UVec4, "vec4<u32>", 4),
        (SGGX, "AgaaSggx", 6),
        (GGX_LOBE, "AgaaGgxLobe", 4),
        (GGX_ANISO, "AgaaGgxAniso", 8),
        (GSAMPLE, "AgaaGSample", 16),
        (GTEXELS, "AgaaGTexels", 8),
    ];
    for (ty, wgsl, width) in cases {
        assert_eq!((ty.wgsl(), ty.width()), (wgsl, width));
        assert_eq!(ty.slot_names("v").len(), width, "{wgsl}");
        assert_eq!(ty.slot_is_u32().len(), width, "{wgsl}");
    }
    assert_eq!(Ty::F32.slot_names("a2"), ["a2"]);
    assert_eq!(Ty::Vec2.slot_names("e"), ["e.x", "e.y"]);
    assert_eq!(Ty::UVec4.slot_names("t"), ["t.x", "t.y", "t.z", "t.w"]);
    assert_eq!(SGGX.slot_names("s"), ["s.diag.x", "s.diag.y", "s.diag.z", "s.off.x", "s.off.y", "s.off.z"]);
    assert_eq!(GGX_LOBE.slot_names("out")[3], "out.a2_iso");
    assert_eq!(Ty::U32.slot_is_u32(), [true]);
    assert_eq!(Ty::F32.slot_is_u32(), [false]);
    assert_eq!(Ty::UVec4.slot_is_u32(), [true; 4]);
    assert_eq!(Ty::Vec3.slot_is_u32(), [false; 3]);
    let mut model = vec![false; 16];
    model[14] = true;
    model[15] = true;
    assert_eq!(GSAMPLE.slot_is_u32(), model, "shading_model and _pad are u32");
    assert_eq!(GTEXELS.slot_is_u32(), [true; 8]);
}

#[test]
fn entries_name_their_wgsl_twins_and_slots() {
    assert_eq!(WGSL_PREFIX, "agaa_");
    assert_eq!(wgsl_constant_name("MIN_A2"), "AGAA_MIN_A2");
    let e = find("d_ggx_vec").unwrap();
    assert_eq!((e.name, e.module, e.wgsl_name()), ("d_ggx_vec", "brdf", "agaa_d_ggx_vec".to_string()));
    assert_eq!((e.input_width(), e.output_width()), (7, 1));
    assert_eq!(e.input_names(), ["a2", "n.x", "n.y", "n.z", "h.x", "h.y", "h.z"]);
    assert_eq!(e.output_names(), ["out"]);
    assert_eq!(e.input_is_u32(), [false; 7]);
    let m = find("quad_mean_step").unwrap();
    assert_eq!(m.input_is_u32(), [false, false, false, false, false, false, true]);
    assert_eq!(find("sggx_to_ggx").unwrap().output_names()[3], "out.a2_iso");
    assert!(find("no_such_function").is_none());
    let names: Vec<&str> = registry().iter().map(|e| e.name).collect();
    let mut unique = names.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "one entry per name");
    assert!(registry().iter().all(|e| find(e.name).is_some_and(|f| std::ptr::eq(f, e))));
    assert_eq!(
        find("d_ggx").unwrap().domain_doc(),
        "The registry's error bound holds for `a2` in [1.0842021724855044e-19, 1] (log-uniform), `n_dot_h` = 1 − δ, δ in [6e-8, 1.05] (log-uniform)."
    );
    assert!(CONSTANTS.iter().any(|&(n, v)| n == "MIN_A2" && v == agaa_math::brdf::MIN_A2));
}

#[test]
fn a_bound_describes_itself_and_where_it_comes_from() {
    let b = Bound::ulp(4.0, 9.0, "why");
    assert_eq!((b.describe(false), b.describe(true)), ("4 ULP".to_string(), "9 ULP".to_string()));
    let b = b.backward(2.0);
    assert_eq!(
        (b.describe(false), b.describe(true)),
        ("4 ULP over inputs ± 2 ULP".into(), "9 ULP over inputs ± 2 ULP".into())
    );
    let b = b.gpu_abs(4.0e-6);
    assert_eq!(b.describe(false), "4 ULP over inputs ± 2 ULP", "the GPU's term is the GPU's");
    assert_eq!(b.describe(true), "9 ULP over inputs ± 2 ULP + 4.0e-6 on directions");
    assert_eq!((b.reason, b.basis, b.slack, b.gpu_slack), ("why", Basis::Derived, "", ""));
    assert_eq!(b.raised("6 → 8").basis, Basis::Raised("6 → 8"));
    assert_eq!(b.measured("3×").basis, Basis::Measured("3×"));
    assert_eq!((b.slack("s").slack, b.gpu_slack("g").gpu_slack), ("s", "g"));
    assert_eq!(Basis::Derived.describe(), "derived");
    assert_eq!(Basis::Raised("x").describe(), "raised: x");
    assert_eq!(Basis::Measured("y").describe(), "measured: y");
    // The table says where its numbers came from: what the issue named.
    assert!(matches!(find("f_schlick").unwrap().bound.basis, Basis::Raised(_)));
    assert!(matches!(find("sggx_to_ggx_aniso").unwrap().bound.basis, Basis::Measured(_)));
}

/// gbuffer_decode's reference takes the normal from the f64 oct_decode of
/// the texel's code, everything else from the f32 decode (exact there):
/// the two differ in the normal only, by rounding.
#[test]
fn gbuffer_decode_s_reference_is_the_f64_octahedral_normal() {
    let e = find("gbuffer_decode").unwrap();
    let mut differ = 0;
    for row in e.hard_cases.iter().map(|r| r.to_vec()).chain((0..64).map(|i| {
        let code = glam::Vec2::new(0.37 - 0.011 * i as f32, -0.21 + 0.013 * i as f32);
        vec![
            3.0f32.to_bits() as f64,
            code.x.to_bits() as f64,
            code.y.to_bits() as f64,
            0.25f32.to_bits() as f64,
            0.0,
            0.0,
            0.0,
            0.0,
        ]
    })) {
        let (cpu, reference) = ((e.cpu)(&row), (e.reference)(&row));
        let code = glam::DVec2::new(f32::from_bits(row[1] as u32) as f64, f32::from_bits(row[2] as u32) as f64);
        let n = agaa_math::packing::reference::oct_decode(code);
        assert_eq!(reference[..3], n.to_array(), "{row:?}");
        assert_eq!(reference[3..], cpu[3..], "{row:?}");
        differ += (reference[..3] != cpu[..3]) as usize;
    }
    assert!(differ > 0, "the f64 normal is not the f32 one");
}

/// The robustness contract (`contract_violation`) rejects what it promises
/// against: NaN from finite input, ∞ where the exact result is a finite f32,
/// a finiteness class unlike the reference's for non-finite input, a bit
/// decoder's code decoded unlike the reference; and takes what it allows.
#[test]
fn the_contract_rejects_what_it_must() {
    let d = find("d_ggx").unwrap();
    let broken = |e, row: &[f64], got: &[f64]| contract_violation(e, row, got).is_some();
    assert!(broken(d, &[0.5, 0.5], &[f64::NAN]));
    assert!(broken(d, &[0.5, 0.5], &[f64::INFINITY]));
    assert!(!broken(d, &[0.5, 0.5], &[123.0]), "any finite value: accuracy is not the contract");
    assert!(broken(d, &[CONTRACT_MAX, 0.5], &[f64::NAN]), "2³² is covered");
    assert!(!broken(d, &[2.0 * CONTRACT_MAX, 0.5], &[f64::NAN]), "beyond 2³²: unspecified");
    assert!(!broken(d, &[0.5, -2.0 * CONTRACT_MAX], &[f64::NAN]), "either sign");
    // NaN α² is clamped to MIN_A2: the reference is finite, so must the result be.
    assert!(broken(d, &[f64::NAN, 0.5], &[f64::NAN]));
    assert!(broken(d, &[f64::NAN, 0.5], &[f64::INFINITY]));
    assert!(!broken(d, &[f64::NAN, 0.5], &[1.0]));
    // pow5 overflows f32 past 2^25.6: ∞ is then the right answer, NaN never.
    let p = find("pow5").unwrap();
    assert!(!broken(p, &[CONTRACT_MAX], &[f64::INFINITY]));
    assert!(broken(p, &[CONTRACT_MAX], &[f64::NAN]));
    // Non-finite input: the same class as the reference (NaN and ∞ alike).
    assert!(!broken(p, &[f64::INFINITY], &[f64::INFINITY]));
    assert!(!broken(p, &[f64::INFINITY], &[f64::NAN]));
    assert!(broken(p, &[f64::INFINITY], &[1.0]));
    // ±∞ is checked, beside inputs down to 2⁻³² (CONTRACT_MIN); beside a
    // smaller one (a subnormal) f32 underflows what f64 keeps: unspecified.
    assert!(broken(p, &[f64::NEG_INFINITY], &[0.5]));
    let s = find("sggx_sigma").unwrap();
    // Every term of wᵀSw is +∞ here (the off-diagonal products have the sign of w.z).
    let row = |w_y: f64| [0.5, 0.5, 1.0, 0.1, -0.2, -0.3, 0.6, w_y, f64::NEG_INFINITY];
    assert!(broken(s, &row(CONTRACT_MIN), &[0.0]), "the reference is ∞: a finite result breaks it");
    assert!(!broken(s, &row(0.5 * CONTRACT_MIN), &[0.0]));
    assert!(!broken(s, &row(1.0e-45), &[0.0]));
    assert!(broken(s, &row(0.0), &[f64::NAN]) == broken(s, &row(0.0), &[f64::INFINITY]), "NaN and ∞ are one class");
    // Bit decoders: a code that is ∞ or NaN decodes to exactly that.
    assert_eq!(
        BIT_DECODERS,
        ["f16_value", "gbuffer_decode", "gbuffer_depth", "gbuffer_normal", "gbuffer_a2_widened", "gbuffer_emissive"]
    );
    let h = find("f16_value").unwrap();
    assert!(!broken(h, &[31744.0], &[f64::INFINITY]));
    assert!(broken(h, &[31744.0], &[f64::NAN]));
    assert!(broken(h, &[31744.0], &[65504.0]));
    assert!(!broken(h, &[32256.0], &[f64::NAN]), "a NaN code decodes to a NaN");
    assert!(broken(h, &[32256.0], &[0.0]));
    // A non-bit-decoder whose exact result overflows: ∞ is allowed, a finite
    // value is not needed either (accuracy is not the contract).
    assert!(!broken(p, &[CONTRACT_MAX], &[1.0]));
    // Every output slot is checked, not only the first.
    let n = find("normalize_or").unwrap();
    assert!(broken(n, &[0.3, 0.4, 0.0, 0.0, 0.0, 1.0], &[0.6, 0.8, f64::NAN]));
    // u32 slots are not inputs that can be non-finite or out of range.
    let m = find("meta_pack").unwrap();
    assert!(!broken(m, &[16.0, 65535.0, 255.0, 4294967295.0], &[1.0]));
}
