//! naga on every module: parse and validate each module with its
//! dependencies and all together, and report broken sources with their
//! file and line. (Translation: translate.rs.)

use agaa_wgsl::{Module, compose, library, validate, validate_source};

#[test]
fn each_module_validates_with_its_dependencies() {
    for m in Module::ALL {
        let c = compose(&[m]);
        assert_eq!(c.labels().last(), Some(m.path()), "{m:?} comes last, after its dependencies");
        if let Err(e) = validate(&c) {
            panic!("{}: {e}", m.path());
        }
    }
}

#[test]
fn the_whole_library_validates() {
    let (module, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    assert!(module.functions.len() >= 30, "{} functions", module.functions.len());
}

#[test]
fn dependencies_are_declared_not_guessed() {
    // Each module alone, without its declared dependencies, must fail to
    // validate where it has any: proof that deps() is the real graph.
    for m in Module::ALL.into_iter().filter(|m| !m.deps().is_empty()) {
        let alone = validate_source(m.path(), m.source());
        assert!(alone.is_err(), "{} validates without {:?}: drop them from deps()", m.path(), m.deps());
    }
}

#[test]
fn a_syntax_error_names_the_file_and_line() {
    let broken = "fn ok(x: f32) -> f32 {\n    return x;\n}\n\nfn broken(x: f32) -> f32 {\n    return x +;\n}\n";
    let err = validate_source("wgsl/broken.wgsl", broken).unwrap_err();
    assert_eq!(err.stage, "parse");
    assert_eq!(err.path.as_deref(), Some("wgsl/broken.wgsl"));
    assert_eq!(err.line, 6, "{err}");
    assert!(err.to_string().starts_with("wgsl/broken.wgsl:6:"), "{err}");
}

#[test]
fn a_type_error_in_a_composed_module_names_its_file() {
    // Appended after the real library: the error must point into the appended
    // file, not at a line of the composed whole.
    let bad = "// a wrong twin\nfn wrong(a2: f32) -> f32 {\n    return agaa_d_ggx(a2, vec3<f32>(1.0));\n}\n";
    let err = validate(&library().with("wgsl/wrong.wgsl", bad)).unwrap_err();
    assert_eq!(err.path.as_deref(), Some("wgsl/wrong.wgsl"), "{err}");
    assert_eq!(err.line, 3, "{err}");
    assert!(err.message.contains("d_ggx") || err.message.to_lowercase().contains("type"), "{err}");
}
