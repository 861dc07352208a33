//! glTF scenes end to end: part of the procedural scene exported by the
//! project itself (`scene::export`), loaded back and rendered through the
//! command line and the library, against the scene it came from; and the
//! files the loader cannot take, each refused in one line with exit 2.

use agaa_bench::Target;
use agaa_bench::gpu::Gpu;
use agaa_bench::measure::display;
use agaa_bench::pipeline::renderer::Renderer;
use agaa_bench::scene::Scene;
use agaa_bench::scene::loaded::ViewOverride;
use agaa_bench::scene::raycast::Prefilter;
use agaa_wgpu::Mode;
use glam::Vec2;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The objects exported: the normal-mapped door, the curved pipe, the
/// textured floor, the wall and the HDR emissive strip.
const EXPORTED: [&str; 5] = ["floor", "wall", "door", "pipe", "strip"];

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("agaa-scene-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The default scene with two point lights, and its export.
fn exported(name: &str) -> (Scene, PathBuf) {
    let scene = Scene::default_scene(2, agaa_bench::scene::DEFAULT_SEED);
    let path = agaa_bench::scene::export::export(&scene, &EXPORTED, &scratch(name), "room").unwrap();
    (scene, path)
}

fn vulkan_skipped() -> bool {
    let skipped = Target::skipped_by_env().unwrap().contains(&Target::Vulkan);
    if skipped {
        eprintln!("WARNING: vulkan excluded by AGAA_SKIP_TARGETS; not run");
    }
    skipped
}

#[test]
fn render_takes_a_scene_file_and_crops_its_materials() {
    if vulkan_skipped() {
        return;
    }
    let (_, file) = exported("render");
    let out = file.parent().unwrap().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_agaa-bench"))
        .args(["render", "--scene", file.to_str().unwrap(), "--size", "64x36", "--samples", "4", "--runs", "1"])
        .args(["--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let text = String::from_utf8_lossy(&o.stdout);
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| mode")).collect();
    let default = agaa_bench::report::default_agaa(4);
    for m in ["truth".to_string(), Mode::ssaa(4).name(), default.aggregated().name(), default.name()] {
        assert!(rows.iter().any(|r| r.starts_with(&format!("| {m} |"))), "{m} missing: {text}");
        assert!(out.join(format!("{m}.png")).is_file(), "{m}.png");
    }
    assert!(out.join("contact_sheet.png").is_file());
}

/// The scene the export came from, as far as the export goes: its
/// exported objects alone, under its camera and lights.
fn source_scene(scene: &Scene) -> Scene {
    let mut s = scene.clone();
    s.objects.retain(|o| EXPORTED.contains(&o.name.as_str()));
    s
}

/// SSAA 4×'s display image of `scene` at 160×90.
fn ssaa4(gpu: &Gpu, scene: &Scene) -> Vec<glam::Vec3> {
    let r = Renderer::new(gpu, scene, 160, 90).unwrap();
    display(&r.render(gpu, Mode::ssaa(4), Prefilter::DEFAULT, Vec2::ZERO).unwrap().image)
}

#[test]
fn an_exported_scene_renders_as_the_scene_it_came_from() {
    if vulkan_skipped() {
        return;
    }
    let gpu = Gpu::open(Target::Vulkan).unwrap();
    let (scene, file) = exported("twin");
    let asset = agaa_bench::scene::gltf::load(&file).unwrap();
    let loaded = Scene::from_asset(asset, 0, 1, ViewOverride::default()).unwrap();
    assert_eq!(loaded.lights.len(), scene.lights.len(), "the file's lights, not the default rig");
    let (a, b) = (ssaa4(&gpu, &source_scene(&scene)), ssaa4(&gpu, &loaded));
    let diff: Vec<f32> = a.iter().zip(&b).map(|(x, y)| (*x - *y).abs().max_element()).collect();
    let mean = diff.iter().sum::<f32>() / diff.len() as f32;
    let worst = diff.iter().copied().fold(0.0, f32::max);
    eprintln!("exported against source: mean {mean:.5}, largest {worst:.5} (display units)");
    assert!(mean < MEAN_DIFFERENCE && worst < LARGEST_DIFFERENCE, "mean {mean}, largest {worst}");
}

/// What the export changes, in display units: the normal map and the
/// floor's colour rounded to 8 bits (a normal's components by up to 1/255,
/// 0.2° at most; the floor's sRGB code by half a step), the normal map's
/// mips rebuilt from those 8-bit texels. Measured on lavapipe (the test
/// prints it): a mean of 6·10⁻⁴ and a largest of 7.5·10⁻³, two 8-bit codes,
/// on the door's bumps; the bounds are about 2.5 times that. A tangent
/// frame flipped, a colour read without its sRGB decode or a light placed
/// wrong moves whole surfaces by tens of codes.
const MEAN_DIFFERENCE: f32 = 1.5e-3;
const LARGEST_DIFFERENCE: f32 = 0.02;

/// Writes `json` as a `.gltf` beside the exported scene's files and
/// returns its path.
fn variant(dir: &Path, name: &str, json: &str) -> PathBuf {
    let p = dir.join(format!("{name}.gltf"));
    std::fs::write(&p, json).unwrap();
    p
}

/// `json` with its first primitive indexed by 0, 1 and 60000 (past its
/// vertices): a data-URI buffer of three u16s, its view and its accessor,
/// appended after the export's 20 accessors and 20 views.
fn bad_index(json: &str) -> String {
    assert_eq!(json.matches(r#""componentType":5126"#).count(), 4 * EXPORTED.len());
    json.replacen(r#""material":0}"#, r#""material":0,"indices":20}"#, 1)
        .replace(
            r#"],"bufferViews":["#,
            r#",{"bufferView":20,"componentType":5123,"count":3,"type":"SCALAR"}],"bufferViews":["#,
        )
        .replace(r#"],"buffers":["#, r#",{"buffer":1,"byteLength":6}],"buffers":["#)
        .replace(
            r#"],"textures":"#,
            r#",{"uri":"data:application/octet-stream;base64,AAABAGDq","byteLength":6}],"textures":"#,
        )
}

#[test]
fn files_it_cannot_load_fail_in_one_line_with_exit_2() {
    let (_, file) = exported("bad");
    let dir = file.parent().unwrap();
    let json = std::fs::read_to_string(&file).unwrap();
    std::fs::write(dir.join("fake.ktx2"), b"\xABKTX 20\xBB\r\n\x1A\n").unwrap();
    let cases = [
        (dir.join("absent.gltf"), "absent.gltf".to_string()),
        (
            variant(
                dir,
                "draco",
                &json.replace(r#""extensionsUsed":["#, r#""extensionsRequired":["KHR_draco_mesh_compression"],"extensionsUsed":["KHR_draco_mesh_compression","#),
            ),
            "KHR_draco_mesh_compression".into(),
        ),
        (variant(dir, "ktx2", &json.replace("room_normal.png", "fake.ktx2")), "KTX2".into()),
        (variant(dir, "missing", &json.replace("room_floor.png", "gone.png")), "gone.png".into()),
        (variant(dir, "notgltf", "this is not glTF"), "notgltf.gltf".into()),
        (variant(dir, "index", &bad_index(&json)), "index 60000".into()),
    ];
    for (path, needle) in cases {
        let out = dir.join("out");
        let o = Command::new(env!("CARGO_BIN_EXE_agaa-bench"))
            .args(["render", "--scene", path.to_str().unwrap(), "--size", "64x36", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{}: {err}", path.display());
        let lines: Vec<&str> = err.lines().collect();
        assert!(lines.len() == 1 && lines[0].starts_with("error: "), "{}: not one error line: {err}", path.display());
        let name = path.file_name().unwrap().to_str().unwrap();
        assert!(err.contains(name) && err.contains(&needle), "{}: `{needle}` not in {err}", path.display());
        assert!(!out.exists(), "{}: wrote {}", path.display(), out.display());
    }
}

/// agaa-wgpu's example renderer (`cargo build --release -p agaa-wgpu
/// --example renderer`, which `cargo test --workspace` builds with the
/// tests), beside this test's binary.
fn example_renderer() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let release = exe.parent().and_then(Path::parent).unwrap();
    let path = release.join("examples").join(format!("renderer{}", std::env::consts::EXE_SUFFIX));
    assert!(path.is_file(), "{} is not built: cargo build --release -p agaa-wgpu --example renderer", path.display());
    path
}

#[test]
fn the_library_example_renders_the_exported_scene_near_ssaa() {
    if vulkan_skipped() {
        return;
    }
    let (_, file) = exported("example");
    let out = file.parent().unwrap().join("out");
    let o = Command::new(example_renderer())
        .args([file.to_str().unwrap(), "--size", "160x90", "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    let (text, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "{err}\n{text}");
    eprintln!("{text}");
    for n in [4, 8] {
        let agaa = Mode::default_agaa(n).name();
        let row = text.lines().find(|l| l.starts_with(&format!("| {agaa} |"))).unwrap_or_else(|| panic!("{text}"));
        // | mode | light ms | lit per sample | mean |Δ| to SSAA |: AGAA within
        // MAX_EXAMPLE_DIFFERENCE of SSAA, and some pixels lit sample by sample.
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let (share, difference): (f32, f32) =
            (cells[3].trim_end_matches('%').parse().unwrap(), cells[4].parse().unwrap());
        assert!(difference < MAX_EXAMPLE_DIFFERENCE && share > 0.0 && share < 100.0, "{row}");
        for png in [format!("{agaa}.png"), format!("{agaa}_rate.png"), format!("{}.png", Mode::ssaa(n).name())] {
            assert!(out.join(&png).is_file(), "{png}");
        }
    }
    // A file it cannot read: one line, exit 2.
    let o = Command::new(example_renderer()).arg(file.with_extension("missing.gltf")).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && err.lines().count() == 1 && err.contains("missing.gltf"), "{err}");
}

/// Largest mean |AGAA − SSAA| per channel (display units) of the example on
/// the exported room: about ten times what the default AGAA's aggregation
/// costs there and a twentieth of the image's mean, the distance of a
/// black or unlit frame.
const MAX_EXAMPLE_DIFFERENCE: f32 = 0.01;
