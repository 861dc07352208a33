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
        pass_bytes(Mode::default_agaa(4).aggregated().with_output(Output::Aggregates), 1),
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
    // The faster variants and the exact functions, one each; pow(x, 5.0) is
    // a builtin, so its kernel calls none, as its baseline.
    assert!(calls("alu_none_unit").is_empty() && calls("alu_pow_builtin").is_empty());
    for (kernel, function) in [
        ("alu_vis_smith", "agaa_vis_smith"),
        ("alu_vis_smith_joint_approx", "agaa_vis_smith_joint_approx"),
        ("alu_pow5", "agaa_pow5"),
        ("alu_lobe_sggx", "agaa_aggregate_lobe_sggx"),
        ("alu_lobe_toksvig", "agaa_aggregate_lobe_toksvig"),
    ] {
        assert_eq!(calls(kernel), [function], "{kernel}");
    }
    // Every variant priced is a kernel, after its baseline.
    let unit = entries.iter().position(|e| *e == "alu_none_unit").unwrap();
    for v in agaa_bench::report::alu::ALU_VARIANTS {
        assert!(entries.iter().position(|e| *e == v).is_some_and(|i| i > unit), "{v}");
    }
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

#[test]
fn the_faster_variants_table_prices_each_pair_alone() {
    use agaa_bench::report::alu::Alu;
    use agaa_bench::report::kernels::{Kernels, Pair};
    let pair = |what: &str, alu: [&'static str; 2]| Pair {
        what: what.into(),
        exact: ("exact".into(), 20.0),
        fast: ("fast".into(), 21.0),
        error: "e".into(),
        alu,
    };
    let kernels = Kernels {
        pairs: vec![
            pair("priced", ["alu_a", "alu_b"]),
            pair("noise", ["alu_a", "alu_c"]),
            pair("none", ["alu_a", "alu_x"]),
        ],
        ..Default::default()
    };
    let alu = Alu { variants: vec![("alu_a", 0.4), ("alu_b", 0.1), ("alu_c", -0.05)], ..Default::default() };
    let md = kernels.markdown(&alu);
    let row = |what: &str| md.lines().find(|l| l.starts_with(&format!("| {what} |"))).unwrap().to_string();
    // The harness's figure, then the one alone; the ratio is fast / exact alone.
    assert_eq!(row("priced"), "| priced | exact (20.00; 0.400) | fast (21.00; 0.100) | 0.25 | e |");
    // A figure at or below zero is noise, and so is a ratio with it.
    assert_eq!(row("noise"), "| noise | exact (20.00; 0.400) | fast (21.00; below resolution) | – | e |");
    assert_eq!(row("none"), "| none | exact (20.00; 0.400) | fast (21.00; unmeasured) | – | e |");
}
