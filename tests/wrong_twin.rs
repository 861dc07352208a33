//! The diff catches a WGSL twin that drifted from its Rust function.
//!
//! The test-only module is `wgsl/brdf.wgsl` with `d_ggx` written in UE4's
//! original form `((n·h α² − n·h) n·h + 1)`, which cancels near n·h = 1: a
//! realistic drift (the same formula on paper) that the harness must see.

use agaa_bench::cases::{hard_rows, random_rows};
use agaa_bench::compare::compare;
use agaa_math::registry::find;
use agaa_tests::gpu_harnesses;
use agaa_wgsl::{Composed, Module, compose};

fn library_with_drifted_d_ggx() -> Composed {
    let good = "    let d = (1.0 - c) * (1.0 + c) + c * c * a;";
    let drifted = "    let d = (c * a - c) * c + 1.0;";
    let brdf = Module::Brdf.source();
    assert!(brdf.contains(good), "the test's anchor line moved: update it");
    let mut c = compose(&[]);
    for m in Module::ALL {
        let src = if m == Module::Brdf { brdf.replace(good, drifted) } else { m.source().to_string() };
        c = c.with(m.path(), &src);
    }
    c
}

#[test]
fn a_drifted_twin_is_caught_on_every_target() {
    let e = find("d_ggx").unwrap();
    let lib = library_with_drifted_d_ggx();
    let mut rows = random_rows(e, 4096, 7);
    rows.extend(hard_rows(e, true));
    let reference: Vec<Vec<f64>> = rows.iter().map(|r| (e.reference)(r)).collect();
    let cpu: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
    for h in gpu_harnesses() {
        let good = h.run(&agaa_wgsl::library(), &e.wgsl_name(), &rows).unwrap();
        assert!(compare(e, h.gpu().target, &rows, &good, &reference, Some(&cpu)).pass(), "the real twin passes");
        let bad = h.run(&lib, &e.wgsl_name(), &rows).unwrap();
        let s = compare(e, h.gpu().target, &rows, &bad, &reference, Some(&cpu));
        assert!(!s.pass(), "{}: the drifted d_ggx passed", h.gpu().target);
        let first = &s.examples[0];
        assert!(first.starts_with(&format!("d_ggx on {}", h.gpu().target)) && first.contains("a2=0x"), "{first}");
        eprintln!("caught: {first}");
    }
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
