//! The library's names cannot collide with a renderer's: every top-level
//! name it defines carries its prefix, and a user pass that defines the
//! usual suspects (`PI`, `pow5`, `saturate_`, `Light`) and calls the library
//! validates under each dialect.

use agaa_wgsl::{Dialect, Module, compose, library, validate};

/// A user's pass: its own `PI`, `pow5`, `saturate_` and `Light`, the same
/// names the library uses unprefixed in Rust, and calls into brdf and sggx.
const BODY: &str = "
const PI: f32 = 3.14159;
const MIN_A2: f32 = 0.001;
struct Light { direction: vec3<f32>, color: vec3<f32> }
struct Sggx { xx: f32 }
fn pow5(x: f32) -> f32 { return x * x * x * x * x; }
fn saturate_(x: f32) -> f32 { return clamp(x, 0.0, 1.0); }
fn d_ggx(a2: f32, c: f32) -> f32 { return a2 * c / PI; }

@group(0) @binding(0) var<storage, read_write> out: array<f32>;

@compute @workgroup_size(1)
fn main() {
    let light = Light(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(1.0));
    let n = vec3<f32>(0.0, 0.0, 1.0);
    let v = normalize(vec3<f32>(0.0, 0.6, 0.8));
    let lit = agaa_standard_shading(vec3<f32>(0.5), vec3<f32>(0.04), MIN_A2, n, v, light.direction);
    let s = agaa_sggx_from_normal(n, saturate_(pow5(0.5)));
    out[0] = lit.x * light.color.x + agaa_sggx_d(s, n) + d_ggx(0.5, 0.5) + PI + f32(Sggx(1.0).xx);
}
";

#[test]
fn every_library_name_is_prefixed() {
    let (m, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let mut bad = Vec::new();
    bad.extend(m.functions.iter().filter_map(|(_, f)| f.name.clone()).filter(|n| !n.starts_with("agaa_")));
    bad.extend(m.constants.iter().filter_map(|(_, c)| c.name.clone()).filter(|n| !n.starts_with("AGAA_")));
    bad.extend(m.types.iter().filter_map(|(_, t)| t.name.clone()).filter(|n| !n.starts_with("Agaa")));
    bad.extend(m.global_variables.iter().filter_map(|(_, g)| g.name.clone()));
    assert!(bad.is_empty(), "unprefixed library names: {bad:?}");
}

#[test]
fn a_user_pass_with_common_names_composes_by_concatenation() {
    let shader = compose(&[Module::Brdf, Module::Sggx]).with("user_pass.wgsl", BODY);
    validate(&shader).unwrap_or_else(|e| panic!("{e}"));
    // and with the whole library before it
    validate(&library().with("user_pass.wgsl", BODY)).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn the_same_pass_composes_under_naga_oil() {
    use naga_oil::compose::{ComposableModuleDescriptor, Composer, NagaModuleDescriptor};
    let mut composer = Composer::default();
    for m in Module::ALL {
        let source = m.source_in(Dialect::NagaOil).unwrap();
        let file_path = m.file_name(Dialect::NagaOil);
        if let Err(e) = composer.add_composable_module(ComposableModuleDescriptor {
            source: &source,
            file_path: &file_path,
            ..Default::default()
        }) {
            panic!("{}", e.emit_to_string(&composer));
        }
    }
    let source = format!(
        "#import agaa::brdf::{{agaa_standard_shading}}\n#import agaa::sggx::{{agaa_sggx_from_normal, agaa_sggx_d}}\n{BODY}"
    );
    let module = composer
        .make_naga_module(NagaModuleDescriptor { source: &source, file_path: "user_pass.wgsl", ..Default::default() })
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&composer)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .unwrap();
}

#[test]
fn the_same_pass_composes_under_wesl_from_a_subdirectory() {
    let mut resolver = wesl::VirtualResolver::new();
    for m in Module::ALL {
        let path = format!("package::shaders::agaa::{}", m.name()).parse().unwrap();
        resolver.add_module(path, m.source_in(Dialect::Wesl).unwrap().into());
    }
    let source = format!(
        "import package::shaders::agaa::brdf::agaa_standard_shading;\n\
         import package::shaders::agaa::sggx::{{agaa_sggx_from_normal, agaa_sggx_d}};\n{BODY}"
    );
    resolver.add_module("package::user_pass".parse().unwrap(), source.into());
    let wgsl = wesl::Wesl::new("")
        .set_custom_resolver(resolver)
        .compile(&"package::user_pass".parse().unwrap())
        .unwrap_or_else(|e| panic!("{e}"))
        .to_string();
    agaa_wgsl::validate_source("user_pass (WESL output)", &wgsl).unwrap_or_else(|e| panic!("{e}\n{wgsl}"));
    assert!(wgsl.contains("const PI: f32 = 3.14159"), "the user's PI stays the user's:\n{wgsl}");
}
