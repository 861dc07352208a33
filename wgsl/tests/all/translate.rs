//! `translate`: real outputs (SPIR-V words that naga's SPIR-V front end reads
//! back, text for the others), the requested versions, real binding slots,
//! and library-only translation where the backend has it.

use agaa_wgsl::translate::{GlslVersion, ShaderModel};
use agaa_wgsl::wrapper::{ENTRY_POINT, compute_wrapper};
use agaa_wgsl::{Options, Output, Target, library, translate, validate, validate_source};
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// The library with the compute wrapper of `function` appended, validated.
fn wrapped(function: &str) -> (naga::Module, naga::valid::ModuleInfo) {
    let (lib, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let w = compute_wrapper(&lib, function).unwrap_or_else(|e| panic!("{function}: {e}"));
    validate(&library().with("<wrapper>", &w.source)).unwrap_or_else(|e| panic!("{e}"))
}

fn library_ir() -> (naga::Module, naga::valid::ModuleInfo) {
    validate(&library()).unwrap_or_else(|e| panic!("{e}"))
}

fn function_names(m: &naga::Module) -> Vec<String> {
    m.functions.iter().filter_map(|(_, f)| f.name.clone()).collect()
}

/// Reads SPIR-V back with naga's front end and validates it.
fn spv_back(words: &[u32]) -> naga::Module {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    let m = naga::front::spv::parse_u8_slice(&bytes, &naga::front::spv::Options::default())
        .unwrap_or_else(|e| panic!("naga's SPIR-V front end rejects the output: {e:?}"));
    Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&m)
        .unwrap_or_else(|e| panic!("the SPIR-V read back does not validate: {e:?}"));
    m
}

#[test]
fn every_function_translates_for_every_target() {
    let (lib, _) = library_ir();
    let mut failures = Vec::new();
    for f in function_names(&lib) {
        let (m, info) = wrapped(&f);
        for t in Target::ALL {
            match translate(&m, &info, t, &Options::entry_point(ENTRY_POINT)) {
                Ok(Output::SpirV(w)) => assert!(w.len() > 5 && w[0] == 0x0723_0203, "{f}: not SPIR-V"),
                Ok(Output::Text(s)) => {
                    // GLSL names its one entry point `main`
                    let ep = if t.name() == "glsl" { "void main()" } else { ENTRY_POINT };
                    assert!(s.contains(ep), "{f} → {}: no `{ep}` in\n{s}", t.name())
                }
                Err(e) => failures.push(format!("{f} → {}: {e}", t.name())),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn spirv_is_words_that_naga_reads_back() {
    let (m, info) = wrapped("agaa_standard_shading");
    let out = translate(&m, &info, Target::SPIRV, &Options::entry_point(ENTRY_POINT)).unwrap();
    let words = out.words().expect("SPIR-V is words");
    assert_eq!(words[0], 0x0723_0203, "the SPIR-V magic number");
    assert_eq!(words[1], 0x0001_0000, "version 1.0 in the header");
    let back = spv_back(words);
    assert_eq!(back.entry_points.len(), 1);
    assert_eq!(back.entry_points[0].name, ENTRY_POINT);
    assert_eq!(back.entry_points[0].workgroup_size, [64, 1, 1]);
    let names = function_names(&back);
    for callee in ["agaa_standard_shading", "agaa_d_ggx_vec", "agaa_vis_smith", "agaa_f_schlick", "agaa_pow5"] {
        assert!(names.iter().any(|n| n == callee), "{callee} missing from {names:?}");
    }
    assert_eq!(out.to_bytes().len(), 4 * words.len());
}

#[test]
fn spirv_version_is_the_requested_one() {
    let (m, info) = wrapped("agaa_d_ggx");
    for (major, minor) in [(1, 0), (1, 3), (1, 5)] {
        let out = translate(&m, &info, Target::SpirV { version: (major, minor) }, &Options::entry_point(ENTRY_POINT));
        let words = out.unwrap_or_else(|e| panic!("{e}")).words().unwrap().to_vec();
        assert_eq!(words[1], ((major as u32) << 16) | ((minor as u32) << 8));
        spv_back(&words);
    }
}

/// The instructions of a SPIR-V module: (opcode, operands).
fn instructions(words: &[u32]) -> Vec<(u32, &[u32])> {
    let mut out = Vec::new();
    let mut at = 5;
    while at < words.len() {
        let (count, opcode) = ((words[at] >> 16) as usize, words[at] & 0xffff);
        assert!(count > 0 && at + count <= words.len(), "a malformed instruction at word {at}");
        out.push((opcode, &words[at + 1..at + count]));
        at += count;
    }
    out
}

/// A SPIR-V literal string.
fn literal(words: &[u32]) -> String {
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).take_while(|b| *b != 0).collect();
    String::from_utf8(bytes).expect("UTF-8")
}

#[test]
fn spirv_of_the_library_keeps_every_function_and_declares_linkage() {
    // naga's SPIR-V front end does not read Linkage modules, so this reads
    // the words directly: OpCapability (17) Linkage (5), no OpEntryPoint
    // (15), and an OpFunction (54) named (OpName, 5) for each function.
    const OP_NAME: u32 = 5;
    const OP_CAPABILITY: u32 = 17;
    const OP_ENTRY_POINT: u32 = 15;
    const OP_FUNCTION: u32 = 54;
    const LINKAGE: u32 = 5;
    let (lib, info) = library_ir();
    let out = translate(&lib, &info, Target::SPIRV, &Options::default()).unwrap();
    let ins = instructions(out.words().unwrap());
    assert!(ins.iter().any(|(op, w)| *op == OP_CAPABILITY && w == &[LINKAGE]), "Linkage capability");
    assert!(!ins.iter().any(|(op, _)| *op == OP_ENTRY_POINT), "no entry point");
    let names: std::collections::BTreeMap<u32, String> =
        ins.iter().filter(|(op, _)| *op == OP_NAME).map(|(_, w)| (w[0], literal(&w[1..]))).collect();
    let mut got: Vec<String> = ins
        .iter()
        .filter(|(op, _)| *op == OP_FUNCTION)
        .map(|(_, w)| names.get(&w[1]).cloned().unwrap_or_default())
        .collect();
    let mut want = function_names(&lib);
    got.sort();
    want.sort();
    assert_eq!(got, want, "every library function, by its name");
}

/// Whether `text` defines the function `name` (naga's namer appends `_` to
/// names ending in a digit).
fn defines(text: &str, name: &str) -> bool {
    text.contains(&format!(" {name}(")) || text.contains(&format!(" {name}_("))
}

#[test]
fn hlsl_and_msl_of_the_library_keep_every_function() {
    let (lib, info) = library_ir();
    for t in [Target::HLSL, Target::MSL] {
        assert!(t.supports_library());
        let text = translate(&lib, &info, t, &Options::default()).unwrap_or_else(|e| panic!("{e}"));
        let text = text.text().expect("text");
        let missing: Vec<String> = function_names(&lib).into_iter().filter(|f| !defines(text, f)).collect();
        assert!(missing.is_empty(), "{}: {missing:?} not in\n{text}", t.name());
    }
}

#[test]
fn glsl_of_a_library_is_refused_with_the_reason() {
    let (lib, info) = library_ir();
    assert!(!Target::GLSL.supports_library());
    let err = translate(&lib, &info, Target::GLSL, &Options::default()).unwrap_err();
    assert_eq!(err.stage, "glsl");
    assert!(err.message.contains("entry point"), "{err}");
}

#[test]
fn a_missing_entry_point_is_an_error_for_every_target() {
    let (m, info) = wrapped("agaa_pow5");
    for t in Target::ALL {
        let err = translate(&m, &info, t, &Options::entry_point("no_such_entry")).unwrap_err();
        assert!(err.to_string().contains("no_such_entry"), "{}: {err}", t.name());
    }
}

#[test]
fn msl_declares_the_requested_version_and_real_buffer_indices() {
    let (m, info) = wrapped("agaa_d_ggx");
    for (major, minor) in [(2, 0), (2, 1), (2, 4)] {
        let options = Options::entry_point(ENTRY_POINT).bind(0, 0, 3).bind(0, 1, 7);
        let out = translate(&m, &info, Target::Msl { version: (major, minor) }, &options).unwrap();
        let text = out.text().unwrap();
        assert!(text.contains(&format!("metal{major}.{minor}")), "MSL {major}.{minor} not declared:\n{text}");
        assert!(text.contains("[[buffer(3)]]") && text.contains("[[buffer(7)]]"), "the requested slots:\n{text}");
        // the uniform at binding 2 has no slot given: the next free buffer index
        assert!(text.contains("[[buffer(0)]]"), "binding 2 takes the first free index:\n{text}");
        assert!(!text.contains("fake"), "no placeholder bindings:\n{text}");
    }
}

#[test]
fn msl_without_slots_numbers_buffers_in_binding_order() {
    let (m, info) = wrapped("agaa_d_ggx");
    let text = translate(&m, &info, Target::MSL, &Options::entry_point(ENTRY_POINT)).unwrap();
    let text = text.text().unwrap();
    let at = |needle: &str| text.find(needle).unwrap_or_else(|| panic!("{needle} not in\n{text}"));
    assert!(at("agaa_in [[buffer(0)]]") < at("agaa_out [[buffer(1)]]"));
    assert!(text.contains("agaa_count [[buffer(2)]]"), "{text}");
}

#[test]
fn hlsl_registers_follow_the_slots_and_the_shader_model_is_passed() {
    let (m, info) = wrapped("agaa_d_ggx");
    let options = Options::entry_point(ENTRY_POINT).bind(0, 1, 5);
    let text = translate(&m, &info, Target::HLSL, &options).unwrap();
    let text = text.text().unwrap();
    assert!(text.contains("agaa_out : register(u5)"), "agaa_out at u5:\n{text}");
    assert!(text.contains("agaa_in : register(t0)"), "agaa_in keeps register = binding:\n{text}");
    let src = "@group(2) @binding(1) var<storage, read_write> o: array<u32>;\n\
               @compute @workgroup_size(1) fn main() { o[0] = 1u; }\n";
    let (m, info) = validate_source("probe.wgsl", src).unwrap();
    let text = translate(&m, &info, Target::HLSL, &Options::entry_point("main").bind(2, 1, 9)).unwrap();
    assert!(text.text().unwrap().contains("register(u9, space2)"), "space = group:\n{text:?}");
    // The shader model reaches naga's writer: SM 6.4 has the packed dot
    // product as an intrinsic, earlier models get naga's polyfill.
    let src = "@group(0) @binding(0) var<storage, read_write> o: array<u32>;\n\
               @compute @workgroup_size(1) fn main() { o[0] = dot4U8Packed(o[1], o[2]); }\n";
    let (m, info) = validate_source("probe.wgsl", src).unwrap();
    for (sm, native) in [(ShaderModel::V5_1, false), (ShaderModel::V6_0, false), (ShaderModel::V6_4, true)] {
        let out = translate(&m, &info, Target::Hlsl { shader_model: sm }, &Options::entry_point("main"));
        let text = out.unwrap_or_else(|e| panic!("{sm:?}: {e}"));
        assert_eq!(text.text().unwrap().contains("dot4add_u8packed("), native, "{sm:?}");
    }
}

#[test]
fn glsl_declares_the_requested_version_and_binding_points() {
    let (m, info) = wrapped("agaa_d_ggx");
    for (version, header) in [
        (GlslVersion::Embedded { version: 310, is_webgl: false }, "#version 310 es"),
        (GlslVersion::Embedded { version: 320, is_webgl: false }, "#version 320 es"),
        (GlslVersion::Desktop(450), "#version 450"),
    ] {
        let options = Options::entry_point(ENTRY_POINT).bind(0, 0, 4);
        let text = translate(&m, &info, Target::Glsl { version }, &options).unwrap_or_else(|e| panic!("{e}"));
        let text = text.text().unwrap();
        assert!(text.starts_with(header), "{header}:\n{text}");
        assert!(text.contains("binding = 4"), "agaa_in at binding point 4:\n{text}");
        assert!(text.contains("binding = 0"), "agaa_out, the first free storage binding point:\n{text}");
    }
}
