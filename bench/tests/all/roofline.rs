//! The roofline's byte counts against the G-buffer's and the outputs'
//! layouts as documented (`agaa_math::gbuffer::GTexels`: two 16-byte texels
//! per sample; a color 4 B of R11G11B10F; the metadata 2 B per pixel up to
//! 8 samples and 4 at 16; the resolved image a vec4<f32>), worked by hand
//! here per pixel.

use agaa_bench::report::roofline::{PassBytes, pass_bytes};
use agaa_wgpu::{Mode, Output};

fn pass(pass: &'static str, read: u64, written: u64) -> PassBytes {
    PassBytes { pass, read, written }
}

#[test]
fn each_pass_moves_the_bytes_of_the_layouts_it_reads_and_writes() {
    // SSAA 8×: 8 × 32 B of G-buffer in, 8 colors out; the resolve reads
    // them and writes the pixel.
    assert_eq!(pass_bytes(Mode::ssaa(8), 1), [pass("light", 256, 32), pass("resolve", 32, 16)]);
    // AGAA 8× adds its 2 B of metadata.
    assert_eq!(pass_bytes(Mode::default_agaa(8), 1), [pass("light", 256, 34), pass("resolve", 32, 16)]);
    // At 16 samples the metadata is a word.
    assert_eq!(pass_bytes(Mode::default_agaa(16), 1), [pass("light", 512, 68), pass("resolve", 64, 16)]);
    // The talk's layout: two aggregate colors out of the lighting pass; the
    // merge reads them, the metadata and each sample's material texel.
    assert_eq!(
        pass_bytes(Mode::default_agaa(4).with_output(Output::Aggregates), 1),
        [pass("light", 128, 10), pass("merge", 2 + 8 + 64, 16), pass("resolve", 16, 16)]
    );
    // Resolved in the lighting pass: one pass, the pixel out.
    assert_eq!(pass_bytes(Mode::ssaa(4).with_output(Output::Resolved), 1), [pass("light", 128, 16)]);
    assert_eq!(pass_bytes(Mode::default_agaa(2).with_output(Output::Resolved), 1), [pass("light", 64, 18)]);
    // Per frame: every count times the pixels.
    let frame = pass_bytes(Mode::ssaa(8), 640 * 360);
    assert_eq!((frame[0].read, frame[0].written), (256 * 640 * 360, 32 * 640 * 360));
}

#[test]
fn the_alu_kernels_validate_and_call_the_functions_they_price() {
    use agaa_bench::report::alu::{ALU_KERNELS, alu_source};
    let (module, _) = agaa_wgsl::validate(&alu_source()).expect("the ALU kernels validate");
    let entries: Vec<&str> = module.entry_points.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(entries, ALU_KERNELS.map(|k| k.0));
    // Each priced kernel calls its library functions, and a baseline none.
    let calls = |entry: &str| -> Vec<String> {
        let e = module.entry_points.iter().find(|e| e.name == entry).unwrap();
        let mut out = Vec::new();
        called(&module, &e.function.body, &mut out);
        out.retain(|n| n.starts_with("agaa_"));
        out.sort();
        out
    };
    assert!(calls("alu_none_texels").is_empty() && calls("alu_none_distance").is_empty());
    assert_eq!(
        calls("alu_load"),
        [
            "agaa_gbuffer_a2_widened",
            "agaa_gbuffer_depth",
            "agaa_gbuffer_emissive_bits",
            "agaa_gbuffer_normal",
            "agaa_gbuffer_shading_model"
        ]
    );
    assert_eq!(calls("alu_decode"), ["agaa_gbuffer_decode"]);
    assert_eq!(calls("alu_distance"), ["agaa_cluster_distance"]);
}

/// The names of the functions `block` calls, nested statements included.
fn called(module: &naga::Module, block: &naga::Block, out: &mut Vec<String>) {
    for s in block.iter() {
        match s {
            naga::Statement::Call { function, .. } => out.extend(module.functions[*function].name.clone()),
            naga::Statement::Block(b) => called(module, b, out),
            naga::Statement::If { accept, reject, .. } => {
                called(module, accept, out);
                called(module, reject, out);
            }
            naga::Statement::Loop { body, continuing, .. } => {
                called(module, body, out);
                called(module, continuing, out);
            }
            _ => {}
        }
    }
}
