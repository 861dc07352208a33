//! The `agaa-bench` command line, run as a user runs it: the binary, its
//! exit code, its stdout and stderr, and the files it leaves.

use agaa_math::registry::registry;
use std::path::PathBuf;
use std::process::{Command, Output};

fn bench() -> Command {
    Command::new(env!("CARGO_BIN_EXE_agaa-bench"))
}

fn run(args: &[&str]) -> Output {
    bench().args(args).output().expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("agaa-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn list_names_every_function_with_its_arity() {
    let o = run(&["eval", "--list"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let heads: Vec<&str> = text.lines().filter(|l| !l.starts_with(' ')).collect();
    assert_eq!(heads.len(), registry().len());
    for e in registry() {
        let at = text
            .lines()
            .position(|l| l.split_whitespace().next() == Some(e.name))
            .unwrap_or_else(|| panic!("{} missing", e.name));
        let lines: Vec<&str> = text.lines().skip(at).take(3).collect();
        assert!(lines[0].contains(&format!("[{} outputs]", e.output_width())), "{}", lines[0]);
        assert_eq!(
            lines[1].trim(),
            format!("domain: {}", e.params.iter().map(|p| p.domain.describe(p.name)).collect::<Vec<_>>().join(", "))
        );
        assert!(lines[2].trim().starts_with("bound: ") && lines[2].ends_with(e.bound.reason), "{}", lines[2]);
    }
}

/// A CSV of `rows` random cases of `entry`, with the header `eval` wants.
fn csv_for(entry: &agaa_math::registry::Entry, rows: &[Vec<f64>]) -> String {
    let mut s = entry.input_names().join(",");
    s.push('\n');
    for r in rows {
        s.push_str(&r.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(","));
        s.push('\n');
    }
    s
}

#[test]
fn eval_round_trips_every_function_on_every_target() {
    let dir = scratch("roundtrip");
    for e in registry() {
        let rows = agaa_bench::cases::random_rows(e, 8, 11);
        let input = dir.join(format!("{}.csv", e.name));
        std::fs::write(&input, csv_for(e, &rows)).unwrap();
        let cpu_expected: Vec<Vec<f64>> = rows.iter().map(|r| (e.cpu)(r)).collect();
        for target in ["cpu", "ref", "vulkan", "gl"] {
            if agaa_bench::Target::skipped_by_env().unwrap().iter().any(|t| t.name() == target) {
                eprintln!("WARNING: {target} excluded by AGAA_SKIP_TARGETS");
                continue;
            }
            let output = dir.join(format!("{}.{target}.out.csv", e.name));
            let o = run(&[
                "eval",
                e.name,
                "--target",
                target,
                "--input",
                input.to_str().unwrap(),
                "--output",
                output.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{} on {target}: {}", e.name, stderr(&o));
            let text = std::fs::read_to_string(&output).unwrap();
            let mut lines = text.lines();
            assert_eq!(lines.next().unwrap(), e.output_names().join(","), "{}: header", e.name);
            let is_u32 = e.output.slot_is_u32();
            let parse = |(x, u): (&str, &bool)| -> f64 {
                if *u {
                    x.parse::<u64>().unwrap() as f64
                } else if target == "ref" {
                    x.parse().unwrap()
                } else {
                    x.parse::<f32>().unwrap() as f64
                }
            };
            let got: Vec<Vec<f64>> = lines.map(|l| l.split(',').zip(&is_u32).map(parse).collect()).collect();
            assert_eq!(got.len(), rows.len(), "{} on {target}: same row count", e.name);
            if target == "cpu" {
                // Bit for bit: the CSV carries the shortest round-trip form.
                assert_eq!(got, cpu_expected, "{}: eval cpu equals the Rust function", e.name);
            } else {
                // Within the radii of the target's acceptance interval and
                // the CPU's (the triangle through the reference), at each case.
                let gpu = target != "ref";
                for ((g, w), row) in got.iter().zip(&cpu_expected).zip(&rows) {
                    for (k, ((a, b), h)) in g.iter().zip(w).zip(e.hulls(row)).enumerate() {
                        let allowed = e.bound.accept(&h, gpu).radius()
                            + if gpu { e.bound.accept(&h, false).radius() } else { 0.0 };
                        assert!(a == b || (a - b).abs() <= allowed, "{} on {target} slot {k}: {a} vs cpu {b}", e.name);
                    }
                }
            }
        }
    }
}

#[test]
fn eval_reads_stdin_and_writes_stdout() {
    let o = run_with_stdin(&["eval", "d_ggx", "--target", "cpu"], &[], "n_dot_h,a2\n1.0,0.25\n");
    assert!(o.status.success());
    let want = agaa_math::brdf::d_ggx(0.25, 1.0);
    assert_eq!(
        String::from_utf8(o.stdout).unwrap(),
        format!("out\n{want:?}\n"),
        "columns matched by name, in any order"
    );
}

/// Runs the binary with `stdin` piped in and `env` set.
fn run_with_stdin(args: &[&str], env: &[(&str, &str)], stdin: &str) -> Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = bench()
        .args(args)
        .envs(env.iter().copied())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A command that fails before reading stdin closes the pipe: not an error here.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// Checks that `o` (the run of `args`) exited `code` with `needle` on
/// stderr and did not panic; returns stderr.
fn failed(o: &Output, args: &[&str], code: i32, needle: &str) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: `{needle}` not in: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    err
}

fn fails_with(args: &[&str], stdin: &str, needle: &str) {
    failed(&run_with_stdin(args, &[], stdin), args, 2, needle);
}

#[test]
fn bad_input_gets_a_clear_error_and_exit_code_2() {
    let ok = "a2,n_dot_h\n0.5,0.5\n";
    fails_with(&["eval", "no_such_fn"], ok, "unknown function `no_such_fn`");
    fails_with(&["eval", "d_ggx", "--target", "metal"], ok, "invalid value 'metal' for '--target <TARGET>'");
    fails_with(&["eval", "d_ggx"], "a2\n0.5\n", "missing column `n_dot_h`");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h,extra\n0.5,0.5,1\n", "unknown column `extra`");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h\n0.5,zero\n", "line 2, column `n_dot_h`: `zero` is not a number");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h\n0.5\n", "line 2: 1 fields, the header has 2");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h\n", "no data rows");
    fails_with(&["eval", "d_ggx"], "", "the input is empty");
    fails_with(&["eval", "meta_aggregate"], "packed,sample_index\n1.5,0\n", "`1.5` is not a u32");
    fails_with(&["eval", "d_ggx", "--target", "vulkan"], "a2,n_dot_h\nnan,0.5\n", "not a finite f32");
    fails_with(&["eval"], "", "eval needs a FUNCTION, --list or --replay FILE");
    fails_with(&["eval", "d_ggx", "--json"], "", "--list");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h\n0x1.8,0.5\n", "`0x1.8` is not a number");
    fails_with(&["eval", "d_ggx"], "a2,n_dot_h\n0x3f80000,0.5\n", "`0x3f80000` is not a number");
    fails_with(&["diff", "--functions", "nope"], "", "unknown function `nope`");
    fails_with(&["diff", "--targets", "cpu,dx12"], "", "invalid value 'dx12' for '--targets <TARGETS>'");
    fails_with(&["diff", "--targets", "ref"], "", "the f64 reference is what every target is compared against");
    fails_with(&["fuzz", "--cases", "0"], "", "--cases 0 leaves nothing to fuzz");
    fails_with(&["fuzz", "--functions", "nope"], "", "unknown function `nope`");
    fails_with(&["fuzz", "--seed", "0xzz"], "", "`0xzz` is not a seed");
    fails_with(&["render", "--rates=-1"], "", "--rates -1: a threshold is finite and at least 0");
    fails_with(&["render", "--rates", "1", "--output", "aggregates"], "", "needs --output samples or resolved");
}

#[test]
fn a_missing_adapter_names_the_packages_to_install() {
    for (target, package) in [("vulkan", "mesa-vulkan-drivers"), ("gl", "libgl1-mesa-dri")] {
        let o = run_with_stdin(
            &["eval", "d_ggx", "--target", target],
            &[("AGAA_ADAPTER", "no adapter has this name")],
            "a2,n_dot_h\n0.5,0.5\n",
        );
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(3), "an environment failure: {err}");
        assert!(
            err.contains(&format!("no {target} adapter")) && err.contains(package) && err.contains("AGAA_SKIP_TARGETS"),
            "{err}"
        );
    }
}

#[test]
fn a_failed_eval_leaves_the_existing_output_untouched() {
    let dir = scratch("atomic");
    let out = dir.join("kept.csv");
    std::fs::write(&out, "precious\n").unwrap();
    let input = dir.join("bad.csv");
    std::fs::write(&input, "a2,n_dot_h\n0.5,oops\n").unwrap();
    let o = run(&["eval", "d_ggx", "--input", input.to_str().unwrap(), "--output", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "precious\n");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2, "no temporary file left behind");
}

#[test]
fn diff_prints_the_table_and_writes_markdown_and_csv() {
    let dir = scratch("diff");
    let report = dir.join("report");
    let o = run(&[
        "diff",
        "--functions",
        "d_ggx,meta_pack",
        "--targets",
        "cpu",
        "--cases",
        "256",
        "--seed",
        "0x2a",
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = String::from_utf8(o.stdout.clone()).unwrap();
    assert!(
        table.starts_with("function")
            && table.contains("d_ggx")
            && table.contains("meta_pack")
            && table.contains("pass"),
        "{table}"
    );
    assert!(stderr(&o).contains("seed 0x2a"));
    let md = std::fs::read_to_string(report.with_extension("md")).unwrap();
    assert_eq!(md.lines().count(), 4, "{md}");
    let columns = |l: &str| l.matches('|').count();
    assert!(md.lines().all(|l| columns(l) == columns(md.lines().next().unwrap())), "ragged Markdown table:\n{md}");
    let csv = std::fs::read_to_string(report.with_extension("csv")).unwrap();
    assert!(csv.lines().nth(1).unwrap().starts_with("d_ggx,cpu,"), "{csv}");
}

/// Decodes a PNG and returns its size.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let reader = decoder.read_info().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn gbuffer_writes_one_png_per_attribute() {
    if agaa_bench::Target::skipped_by_env().unwrap().contains(&agaa_bench::Target::Vulkan) {
        eprintln!("WARNING: vulkan excluded by AGAA_SKIP_TARGETS; gbuffer not run");
        return;
    }
    let dir = scratch("gbuffer").join("out");
    let o = run(&["gbuffer", "--size", "64x36", "--samples", "2", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("64x36, 2 samples per pixel (32 B each"), "{text}");
    let mut names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    for attribute in ["base_color", "emissive", "model", "normal", "roughness", "shadow"] {
        for which in ["sample0", "mean"] {
            let name = format!("{attribute}_{which}.png");
            assert!(names.contains(&name), "{name} missing from {names:?}");
            assert_eq!(png_size(&dir.join(&name)), (64, 36), "{name}");
        }
    }
    assert_eq!(names.len(), 12, "{names:?}");
}

#[test]
fn gbuffer_refuses_bad_options_and_keeps_what_exists() {
    let base = scratch("gbuffer-bad");
    let kept = base.join("kept");
    std::fs::create_dir_all(&kept).unwrap();
    std::fs::write(kept.join("previous.png"), "a previous run").unwrap();
    let out = base.join("new");
    let o = out.to_str().unwrap();
    fails_with(&["gbuffer", "--samples", "3", "--out", o], "", "supported sample counts are 1, 2, 4, 8, 16");
    fails_with(&["gbuffer", "--size", "0x36", "--out", o], "", "width and height must be at least 1");
    fails_with(&["gbuffer", "--size", "5000x36", "--out", o], "", "at most 4096 pixels per side");
    fails_with(&["gbuffer", "--size", "640", "--out", o], "", "write WIDTHxHEIGHT");
    fails_with(
        &["gbuffer", "--size", "4096x4096", "--samples", "16", "--out", o],
        "",
        &format!(
            "4096x4096 at 16 samples needs {} MiB of device memory; the limit is 1024 MiB",
            frame_mib(4096, 4096, 16)
        ),
    );
    fails_with(&["gbuffer", "--out", kept.to_str().unwrap()], "", "exists and is not empty");
    fails_with(&["gbuffer", "--out", "/proc/agaa/out"], "", "cannot");
    assert_eq!(std::fs::read_to_string(kept.join("previous.png")).unwrap(), "a previous run");
    assert!(!out.exists(), "nothing written for a refused run");
    assert_eq!(std::fs::read_dir(&base).unwrap().count(), 1, "no temporary folder left behind");
}

#[test]
fn render_writes_pictures_and_a_table_that_parses() {
    if agaa_bench::Target::skipped_by_env().unwrap().contains(&agaa_bench::Target::Vulkan) {
        eprintln!("WARNING: vulkan excluded by AGAA_SKIP_TARGETS; render not run");
        return;
    }
    let dir = scratch("render").join("out");
    let o = run(&[
        "render",
        "--size",
        "64x36",
        "--lights",
        "2",
        "--runs",
        "1",
        "--frames",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    // The truth, then SSAA, AGAA aggregated and the default AGAA at 4× and
    // 8×, named as the modes name themselves.
    let default = agaa_bench::report::default_agaa;
    let names = |n| [agaa_wgpu::Mode::ssaa(n).name(), default(n).aggregated().name(), default(n).name()];
    let modes: Vec<String> = std::iter::once("truth".to_owned()).chain(names(4)).chain(names(8)).collect();
    for m in &modes {
        assert_eq!(png_size(&dir.join(format!("{m}.png"))), (64, 36), "{m}");
        if m != "truth" {
            assert_eq!(png_size(&dir.join(format!("{m}_flip.png"))), (64, 36), "{m} FLIP map");
        }
        for k in 0..2 {
            assert_eq!(png_size(&dir.join("frames").join(format!("{m}_{k:02}.png"))), (64, 36), "{m} frame {k}");
        }
    }
    let (sw, sh) = png_size(&dir.join("contact_sheet.png"));
    assert!(sw > 5 * 32 && sh > 5 * 32, "contact sheet {sw}x{sh}");
    assert_eq!(png_size(&dir.join("temporal.png")).0, modes.len() as u32 * 64, "a column per mode");
    // The table: one row per mode, every number parses.
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| mode")).collect();
    assert_eq!(rows.len(), modes.len(), "{text}");
    for (row, m) in rows.iter().zip(&modes) {
        let cells: Vec<&str> = row.trim_matches('|').split('|').map(str::trim).collect();
        assert_eq!(cells[0], m, "{row}");
        let number =
            |c: &str| c.trim_end_matches('x').trim_end_matches('%').parse::<f64>().is_ok() || c == "-" || c == "inf";
        assert!(cells[1..].iter().all(|c| number(c)), "{row}");
        if m != "truth" {
            let flip: f64 = cells[5].parse().unwrap();
            assert!(flip > 0.0 && flip < 0.5, "{row}");
        }
    }
    assert_eq!(std::fs::read_to_string(dir.join("table.md")).unwrap().lines().count(), modes.len() + 2);
}

#[test]
fn render_refuses_bad_input_and_keeps_what_exists() {
    let base = scratch("render-bad");
    let kept = base.join("previous");
    std::fs::create_dir_all(&kept).unwrap();
    std::fs::write(kept.join("reference.png"), "a previous run").unwrap();
    let o = base.join("new");
    let o = o.to_str().unwrap();
    fails_with(&["render", "--samples", "4,6", "--out", o], "", "supported sample counts are 1, 2, 4, 8, 16");
    fails_with(&["render", "--size", "0x0", "--out", o], "", "at least 1");
    fails_with(&["render", "--size", "8192x8", "--out", o], "", "at most 4096 pixels per side");
    fails_with(&["render", "--lights", "300", "--out", o], "", "at most 256");
    fails_with(&["render", "--modes", "msaa", "--out", o], "", "invalid value 'msaa'");
    fails_with(&["render", "--ndf", "beckmann", "--out", o], "", "invalid value 'beckmann'");
    fails_with(&["render", "--out", kept.to_str().unwrap()], "", "exists and is not empty");
    fails_with(&["render", "--out", "/proc/agaa/render"], "", "cannot");
    assert_eq!(std::fs::read_to_string(kept.join("reference.png")).unwrap(), "a previous run");
    assert_eq!(std::fs::read_dir(&base).unwrap().count(), 1, "nothing else written");
}

/// A frame's device memory in MiB, rounded up, from the figures `render
/// --help` states: 36 B per sample (the G-buffer's 32 and a color; the
/// G-buffer has two layers at one sample) and 28 B per pixel.
fn frame_mib(w: u64, h: u64, samples: u64) -> u64 {
    // 36 N + 28 bytes a pixel, and the rate bits: 8 bytes an 8×8 tile.
    (w * h * (32 * samples.max(2) + 4 * samples + 28) + w.div_ceil(8) * h.div_ceil(8) * 8).div_ceil(1 << 20)
}

/// Runs `args` with `env` and checks the failure a user sees: exit `code`,
/// one line on stderr (`error: …` containing `needle`), no panic, and
/// nothing at `out`.
fn fails_cleanly(args: &[&str], env: &[(&str, &str)], code: i32, needle: &str, out: &std::path::Path) {
    let err = failed(&run_with_stdin(args, env, ""), args, code, needle);
    let lines: Vec<&str> = err.lines().collect();
    assert!(lines.len() == 1 && lines[0].starts_with("error: "), "{args:?}: not one error line: {err}");
    assert!(!out.exists(), "{args:?}: left {}", out.display());
}

/// The main job on a headless machine (no display, no `XDG_RUNTIME_DIR`)
/// prints no `error:` line: Mesa's device-selection layer used to print
/// libwayland's complaint about the runtime dir twice on every run.
#[test]
fn a_headless_render_prints_no_error_line() {
    if agaa_bench::Target::skipped_by_env().unwrap().contains(&agaa_bench::Target::Vulkan) {
        return;
    }
    let out = scratch("headless");
    let o = bench()
        .args(["render", "--size", "16x9", "--runs", "1", "--out", out.to_str().unwrap()])
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("DISPLAY")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let errors: Vec<String> = stderr(&o).lines().filter(|l| l.contains("error:")).map(str::to_string).collect();
    assert!(errors.is_empty(), "a successful run printed {errors:?}");
}

/// `render` at the limits: the smallest frames and a frame that is not a
/// multiple of the 8×8 tile render; every size and sample count past the
/// memory budget (the ground truth's batches included), too many lights, an
/// `--out` that is a file or cannot be created, and a missing backend are
/// each one line and a documented exit code, leaving nothing behind.
#[test]
fn render_at_its_limits_succeeds_or_fails_in_one_line() {
    let base = scratch("render-limits");
    if !agaa_bench::Target::skipped_by_env().unwrap().contains(&agaa_bench::Target::Vulkan) {
        for (size, lights, wh) in [("1x1", "2", (1, 1)), ("7x3", "2", (7, 3)), ("16x9", "0", (16, 9))] {
            let out = base.join(format!("ok-{size}-{lights}"));
            let args = ["render", "--size", size, "--lights", lights, "--runs", "1", "--out", out.to_str().unwrap()];
            let o = run(&args);
            assert!(o.status.success(), "{args:?}: {}", stderr(&o));
            assert_eq!(png_size(&out.join("truth.png")), wh, "{args:?}");
            assert_eq!(png_size(&out.join(format!("{}.png", agaa_bench::report::default_agaa(8).name()))), wh);
        }
        // The seed's merge pass cannot hold the default rate's pixels: its
        // AGAA is aggregated, named so, and nothing else is rendered.
        let out = base.join("ok-aggregates");
        let args =
            ["render", "--size", "8x8", "--lights", "1", "--runs", "1", "--samples", "4", "--output", "aggregates"];
        let o = run(&[&args[..], &["--out", out.to_str().unwrap()]].concat());
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let text = String::from_utf8(o.stdout).unwrap();
        let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| mode")).collect();
        let names: Vec<&str> = rows.iter().map(|l| l.split('|').nth(1).unwrap().trim()).collect();
        assert_eq!(names, ["truth", "ssaa4", "agaa4-aggregates"], "{text}");
    }
    let out = base.join("refused");
    let o = out.to_str().unwrap();
    for n in [1u64, 2, 4, 8, 16] {
        let what = format!("{n} samples needs {} MiB", frame_mib(4096, 4096, n));
        let samples = n.to_string();
        let args = ["render", "--size", "4096x4096", "--samples", &samples, "--out", o];
        fails_cleanly(&args, &[], 2, &format!("4096x4096 at {what} of device memory; the limit is 1024 MiB"), &out);
    }
    // 2800² at 1 sample fits the budget (718 MiB); the truth's 8-sample batches do not.
    assert!(frame_mib(2800, 2800, 1) < 1024);
    let what = format!("the ground truth's batches of 8 samples needs {} MiB", frame_mib(2800, 2800, 8));
    let args = ["render", "--size", "2800x2800", "--samples", "1", "--out", o];
    fails_cleanly(&args, &[], 2, &format!("2800x2800 at {what} of device memory; the limit is 1024 MiB"), &out);
    let needs = format!("1920x1080 at 16 samples needs {} MiB", frame_mib(1920, 1080, 16));
    fails_cleanly(&["render", "--size", "1920x1080", "--samples", "16", "--out", o], &[], 2, &needs, &out);
    fails_cleanly(&["render", "--lights", "257", "--out", o], &[], 2, "--lights 257: at most 256", &out);
    let file = base.join("a-file");
    std::fs::write(&file, "not a folder").unwrap();
    fails_cleanly(&["render", "--out", file.to_str().unwrap()], &[], 2, "exists and is not a folder", &out);
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a folder");
    let unwritable = std::path::Path::new("/proc/agaa/render");
    fails_cleanly(&["render", "--out", unwritable.to_str().unwrap()], &[], 2, "cannot", unwritable);
    // No adapter of the requested backend: the loaders pointed at no driver.
    for (target, env) in [("gl", "__EGL_VENDOR_LIBRARY_FILENAMES"), ("vulkan", "VK_ICD_FILENAMES")] {
        let args = ["render", "--target", target, "--size", "16x9", "--out", o];
        fails_cleanly(&args, &[(env, "/nonexistent/driver.json")], 3, &format!("no {target} adapter"), &out);
    }
}

#[test]
fn wgsl_writes_each_dialect_and_lists_its_files() {
    for (dialect, names) in [
        ("plain", vec!["agaa.wgsl".to_string()]),
        ("naga-oil", agaa_wgsl::Module::ALL.iter().map(|m| format!("{}.wgsl", m.name())).collect()),
        ("wesl", agaa_wgsl::Module::ALL.iter().map(|m| format!("{}.wesl", m.name())).collect()),
    ] {
        let dir = scratch(&format!("wgsl-{dialect}")).join("out");
        let o = run(&["wgsl", "--dialect", dialect, "--out", dir.to_str().unwrap()]);
        assert!(o.status.success(), "{dialect}: {}", stderr(&o));
        let listed: Vec<String> = String::from_utf8(o.stdout).unwrap().lines().map(String::from).collect();
        let expected: Vec<String> = names.iter().map(|n| dir.join(n).display().to_string()).collect();
        assert_eq!(listed, expected, "{dialect}");
        let mut on_disk: Vec<String> =
            std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        on_disk.sort();
        let mut names = names.clone();
        names.sort();
        assert_eq!(on_disk, names, "{dialect}: exactly the listed files, no temporaries");
        let files = agaa_wgsl::dialect::files(agaa_wgsl::Dialect::from_name(dialect).unwrap()).unwrap();
        for (name, text) in files {
            assert_eq!(std::fs::read_to_string(dir.join(&name)).unwrap(), text, "{dialect}: {name}");
        }
    }
}

#[test]
fn wgsl_bad_input_exits_2_and_writes_nothing() {
    let dir = scratch("wgsl-bad");
    let file = dir.join("a-file");
    std::fs::write(&file, "keep me").unwrap();
    for args in [
        vec!["wgsl", "--dialect", "glsl", "--out", dir.to_str().unwrap()],
        vec!["wgsl", "--out", dir.to_str().unwrap()],
        vec!["wgsl", "--dialect", "wesl"],
        vec!["wgsl", "--dialect", "wesl", "--out", file.to_str().unwrap()],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).is_empty(), "{args:?}: says why");
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(left.len(), 1, "nothing but the file: {left:?}");
}

#[test]
fn report_quick_writes_every_file_well_formed() {
    if agaa_bench::Target::skipped_by_env().unwrap().contains(&agaa_bench::Target::Vulkan) {
        eprintln!("WARNING: vulkan excluded by AGAA_SKIP_TARGETS; report not run");
        return;
    }
    let dir = scratch("report").join("out");
    let o = run(&["report", "--quick", "--kernels", "--runs", "1", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("report.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let grid = agaa_bench::report::mode_grid(&[1, 2, 4, 8, 16]);
    assert_eq!(rows.len(), grid.len(), "one row per mode");
    for (row, (mode, on)) in rows.iter().zip(&grid) {
        assert_eq!(row.len(), header.len(), "{row:?}");
        let name = if *on { mode.name() } else { format!("{}-talkfilter", mode.name()) };
        assert_eq!(row[0], name);
        for (k, cell) in row.iter().enumerate().skip(7) {
            assert!(cell.is_empty() || cell.parse::<f64>().is_ok(), "{}: {} = `{cell}`", row[0], header[k]);
        }
        for column in ["flip", "flip_float"] {
            let flip: f64 = row[header.iter().position(|h| *h == column).unwrap()].parse().unwrap();
            assert!(flip > 0.0 && flip < 0.5, "{}: {column} {flip}", row[0]);
        }
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for section in [
        "## Headline",
        "## Per stage",
        "## Every mode",
        "## Per-pixel rate",
        "## Lights-heavy",
        "## Error decomposed",
        "## Scaling",
        "## Kernels",
        "commit:",
        "adapter:",
    ] {
        assert!(md.contains(section), "report.md lacks {section}");
    }
    // Every rate mode with the calibrated pre-filter lit some pixels sample
    // by sample, and has its row in the rate table.
    let share = |l: &str| l.split('|').nth(3).and_then(|c| c.trim().strip_suffix('%')?.parse::<f64>().ok());
    let rate_rows: Vec<&str> = md.lines().filter(|l| l.contains("-ssaa-above") && share(l).is_some()).collect();
    assert_eq!(rate_rows.len(), grid.iter().filter(|(m, on)| *on && m.rate != agaa_wgpu::Rate::Aggregated).count());
    for l in rate_rows {
        assert!(share(l).is_some_and(|p| p > 0.0 && p < 50.0), "{l}");
    }
    for png in ["pareto.png", "scaling_samples.png", "scaling_lights.png", "scaling_resolution.png"] {
        let (w, h) = png_size(&dir.join(png));
        assert!(w > 100 && h > 100, "{png}: {w}x{h}");
    }
}

#[test]
fn io_failures_exit_3() {
    let o = run(&["eval", "d_ggx", "--input", "/nonexistent/in.csv"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot read /nonexistent/in.csv"), "{}", stderr(&o));
    let o = run(&["eval", "--replay", "/nonexistent/failures.csv"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
}

#[test]
fn eval_reads_hex_floats_and_f32_bit_patterns() {
    // 0x1p-2 = 0.25 as a hex float, 0x3f800000 = 1.0 as f32 bits, and the
    // next f32 above 0.5 as bits: every spelling is the exact f32.
    let o = run_with_stdin(&["eval", "d_ggx"], &[], "a2,n_dot_h\n0x1p-2,0x3f800000\n0x3f000001,-0x1.8p-1\n");
    assert!(o.status.success(), "{}", stderr(&o));
    let a = agaa_math::brdf::d_ggx(0.25, 1.0);
    let b = agaa_math::brdf::d_ggx(f32::from_bits(0x3f00_0001), -0.75);
    assert_eq!(String::from_utf8(o.stdout).unwrap(), format!("out\n{a:?}\n{b:?}\n"));
}

#[test]
fn replay_reads_failure_rows_back_bit_for_bit() {
    use agaa_bench::failures::{FailureRow, failures_file};
    use agaa_bench::target::Target;
    let dir = scratch("replay");
    let vec_entry = agaa_math::registry::find("half_vector").unwrap();
    let scalar = agaa_math::registry::find("d_ggx").unwrap();
    let packed = agaa_math::registry::find("meta_aggregate").unwrap();
    // A NaN with a payload, a negative zero, a subnormal, a u32 word.
    let rows = vec![
        FailureRow::new(scalar, Target::Cpu, &[f32::from_bits(0x7fc0_1234) as f64, -0.0]),
        FailureRow::new(vec_entry, Target::Ref, &[1.0e-40, 0.0, 1.0, 0.0, 0.6, 0.8]),
        FailureRow::new(packed, Target::Cpu, &[4_000_000_000.0, 3.0]),
    ];
    let path = dir.join("failures.csv");
    std::fs::write(&path, failures_file(&rows)).unwrap();
    let o = run(&["eval", "--replay", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    for (line, row) in lines.iter().zip(&rows) {
        assert!(line.starts_with(&row.to_line()), "{line} does not start with {}", row.to_line());
        let parsed = FailureRow::parse(&row.to_line()).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| (*x as f32).to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&parsed.inputs), bits(&row.inputs), "{line}");
    }
    let want = agaa_math::brdf::d_ggx(f32::from_bits(0x7fc0_1234), -0.0);
    assert!(lines[0].contains(&format!("out={want:?} ({:#010x})", want.to_bits())), "{}", lines[0]);
    // On another target than the recorded one, and a row GPUs cannot take.
    let o = run(&["eval", "--replay", path.to_str().unwrap(), "--target", "vulkan"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("non-finite input"), "{}", stderr(&o));
}

#[test]
fn list_json_names_every_function_once() {
    let o = run(&["eval", "--list", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("[\n{") && text.ends_with("}\n]\n"), "{text}");
    let objects: Vec<&str> = text.lines().filter(|l| l.starts_with('{')).collect();
    assert_eq!(objects.len(), registry().len());
    for (line, e) in objects.iter().zip(registry()) {
        assert!(line.starts_with(&format!("{{\"name\":\"{}\",\"module\":\"{}\"", e.name, e.module)), "{line}");
        assert!(
            line.contains(&format!(
                "\"cpu_ulp\":{},\"gpu_ulp\":{},\"backward\":{}",
                e.bound.cpu_ulp, e.bound.gpu_ulp, e.bound.backward
            )),
            "{line}"
        );
    }
}

#[test]
fn fuzz_keeps_the_robustness_contract_on_every_function() {
    let dir = scratch("fuzz");
    let failures = dir.join("failures.csv");
    let summary = dir.join("fuzz");
    let o = run(&[
        "fuzz",
        "--cases",
        "100000",
        "--failures",
        failures.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(o.status.success(), "{out}\n{}", stderr(&o));
    // One row per function, each with the cases asked for and no failure.
    for e in registry() {
        let row = out.lines().find(|l| l.split_whitespace().next() == Some(e.name)).unwrap_or_else(|| panic!("{out}"));
        let cells: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(cells[1], "100000", "{row}");
        assert_eq!((cells[3], cells[4]), ("0", "0"), "{row}");
    }
    assert!(!failures.exists(), "no failures, no file");
    // The summary: the run's totals and one row per function, no timings.
    let md = std::fs::read_to_string(summary.with_extension("md")).unwrap();
    let cases = 100_000 * registry().len();
    assert!(md.contains(&format!("**{cases} cases,")) && md.contains(" 0 failures, 0 panics.**"), "{md}");
    assert_eq!(md.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| function")).count(), registry().len());
    let csv = std::fs::read_to_string(summary.with_extension("csv")).unwrap();
    assert_eq!(csv.lines().count(), registry().len() + 1, "{csv}");
}

/// `render --help` states the default per-pixel rate's threshold as the
/// library defines it, and the default mode's name carries the same value.
#[test]
fn the_help_states_the_default_rate_threshold() {
    let help = String::from_utf8(run(&["render", "--help"]).stdout).unwrap();
    let threshold = format!("{}", agaa_wgpu::DEFAULT_RATE_THRESHOLD);
    assert!(help.contains(&format!("is above {threshold} lit sample by sample")), "{help}");
    assert!(agaa_wgpu::Mode::default_agaa(8).name().ends_with(&format!("-ssaa-above{threshold}")));
}

#[test]
fn each_prefilter_option_is_the_filters_it_names() {
    // (Toksvig, Kaplanyan, the normal map's finest level) per option; the
    // filters' parameters are the talk's wherever one is on.
    use agaa_bench::cli::PrefilterArg;
    let of = |a: PrefilterArg| {
        let p = a.prefilter();
        (p.toksvig, p.kaplanyan, p.finest)
    };
    assert_eq!(of(PrefilterArg::Calibrated), (false, false, true));
    assert_eq!(of(PrefilterArg::Off), (false, false, false));
    assert_eq!(of(PrefilterArg::Toksvig), (true, false, false));
    assert_eq!(of(PrefilterArg::Kaplanyan), (false, true, false));
    assert_eq!(of(PrefilterArg::Talk), (true, true, false));
    let talk = PrefilterArg::Talk.prefilter();
    for a in [PrefilterArg::Toksvig, PrefilterArg::Kaplanyan] {
        let p = a.prefilter();
        assert_eq!(
            (p.kaplanyan_boost, p.toksvig_scale, p.footprint),
            (talk.kaplanyan_boost, talk.toksvig_scale, talk.footprint)
        );
    }
}
