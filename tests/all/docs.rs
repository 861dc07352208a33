//! Item docs hold the why, the report holds the figures (the style guide): no
//! doc comment in `math/src`, `wgsl/src` or `wgsl/wgpu/src` quotes a
//! measured figure. A figure in a doc comment goes stale; a doc says what
//! and why, and links to the document that carries the number
//! (`bench/docs/report.md`, generated; `bench/docs/performance.md`;
//! `bench/docs/accuracy.md`).
//!
//! The doc text checked is every `///` and `//!` line, the string of a
//! `#[doc = "…"]` or `#![doc = "…"]`, and every line of a file that
//! `doc = include_str!("…")` pulls in. On it, a measured figure is:
//! - a time: a number, an optional space, then `ms`, `µs`, `us` or `ns`
//!   ending the word (`12.5 ms`, `160ns`);
//! - an image metric: the word `FLIP` or `PSNR` with a decimal number in the
//!   16 characters after it (`FLIP 0.0124`, `PSNR of 38.21`);
//! - a ratio: a number with a fraction, then `×` or `x` ending the word
//!   (`2.6×`, `1.97x`). An integer before `×` is a sample count or a
//!   dimension (`8×`, `8×8 tile`, `1280×720`) and passes, as does hex (`0x7f`);
//! - a percentage: a number, an optional space, then `%` (`73%`).
//!
//! A number that starts inside a word (`R11G11B10F`, `f32`) is not read. A
//! derivation or a citation that would match is written another way: a
//! share as a fraction (`0.01`, "a hundredth"), a factor as "times".

use std::fs;
use std::path::{Path, PathBuf};

/// The directories whose Rust item docs are checked, from the repository root.
const DIRS: [&str; 3] = ["math/src", "wgsl/src", "wgsl/wgpu/src"];

/// The units a time is read in.
const TIME_UNITS: [&str; 5] = ["ms", "µs", "μs", "us", "ns"];

/// How far after `FLIP` or `PSNR` a decimal number counts as its value.
const METRIC_WINDOW: usize = 16;

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Whether `text` starts with `word` and the word ends there.
fn starts_word(text: &[char], word: &str) -> bool {
    let n = word.chars().count();
    text.len() >= n && text.iter().zip(word.chars()).all(|(a, b)| *a == b) && !text.get(n).is_some_and(|&c| is_word(c))
}

/// The number (digits, then optionally `.` and digits) at `c[i..]`: where it
/// ends and whether it has a fraction.
fn number_at(c: &[char], i: usize) -> (usize, bool) {
    let mut end = i;
    while end < c.len() && c[end].is_ascii_digit() {
        end += 1;
    }
    if end + 1 < c.len() && c[end] == '.' && c[end + 1].is_ascii_digit() {
        end += 1;
        while end < c.len() && c[end].is_ascii_digit() {
            end += 1;
        }
        return (end, true);
    }
    (end, false)
}

/// Whether a number starts at `c[i]`: a digit not inside a word or a number.
fn number_starts(c: &[char], i: usize) -> bool {
    c[i].is_ascii_digit() && (i == 0 || !(is_word(c[i - 1]) || c[i - 1] == '.'))
}

/// The first measured figure in `text` (module docs for the rule), if any.
fn figure(text: &str) -> Option<String> {
    let c: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < c.len() {
        if !number_starts(&c, i) {
            i += 1;
            continue;
        }
        let (end, fraction) = number_at(&c, i);
        let rest = &c[end..];
        let spaced = if rest.first() == Some(&' ') { &rest[1..] } else { rest };
        let quoted = |tail: usize| c[i..end].iter().chain(&rest[..tail]).collect::<String>();
        if fraction && matches!(rest.first(), Some('×' | 'x')) && !rest.get(1).is_some_and(|&ch| is_word(ch)) {
            return Some(quoted(1));
        }
        if spaced.first() == Some(&'%') {
            return Some(quoted(rest.len() - spaced.len() + 1));
        }
        if let Some(unit) = TIME_UNITS.iter().find(|u| starts_word(spaced, u)) {
            return Some(quoted(rest.len() - spaced.len() + unit.chars().count()));
        }
        i = end;
    }
    for metric in ["FLIP", "PSNR"] {
        for at in (0..c.len()).filter(|&at| starts_word(&c[at..], metric) && (at == 0 || !is_word(c[at - 1]))) {
            let from = at + metric.len();
            let to = (from + METRIC_WINDOW).min(c.len());
            for j in from..to {
                if number_starts(&c, j) && number_at(&c, j).1 {
                    return Some(c[at..number_at(&c, j).0].iter().collect());
                }
            }
        }
    }
    None
}

/// The doc text of a source line: what follows `///` or `//!`, or the string
/// of a `#[doc = "…"]` or `#![doc = "…"]`; `None` for any other line.
fn doc_text(line: &str) -> Option<&str> {
    let t = line.trim_start();
    if t.starts_with("////") {
        return None;
    }
    if let Some(doc) = t.strip_prefix("///").or_else(|| t.strip_prefix("//!")) {
        return Some(doc);
    }
    let value = doc_attribute(t)?.strip_prefix('"')?;
    Some(value.rsplit_once('"').map_or(value, |(s, _)| s))
}

/// The file a `#[doc = include_str!("…")]` or `#![doc = include_str!("…")]`
/// line pulls in, relative to the source file.
fn included(line: &str) -> Option<&str> {
    let path = doc_attribute(line.trim_start())?.strip_prefix("include_str!(\"")?;
    Some(path.split_once('"')?.0)
}

/// What follows `#[doc =` or `#![doc =`, trimmed.
fn doc_attribute(t: &str) -> Option<&str> {
    let attr = t.strip_prefix("#![doc").or_else(|| t.strip_prefix("#[doc"))?;
    Some(attr.trim_start().strip_prefix('=')?.trim_start())
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries = fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut paths: Vec<PathBuf> = entries.map(|e| e.expect("a directory entry").path()).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            out.push(path);
        }
    }
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn item_docs_quote_no_measured_figure() {
    let root = &Path::new(env!("CARGO_MANIFEST_DIR")).canonicalize().expect("the repository root");
    let name = |p: &Path| p.strip_prefix(root).unwrap_or(p).display().to_string();
    let mut found = Vec::new();
    for dir in DIRS {
        let mut files = Vec::new();
        rust_files(&root.join(dir), &mut files);
        assert!(!files.is_empty(), "{dir} holds no .rs file");
        for file in files {
            for (i, line) in read(&file).lines().enumerate() {
                if let Some(f) = doc_text(line).and_then(figure) {
                    found.push(format!("{}:{}: `{f}` in: {}", name(&file), i + 1, line.trim()));
                }
                if let Some(md) = included(line) {
                    let md = file.parent().expect("a source file's directory").join(md);
                    let md = md.canonicalize().unwrap_or(md);
                    for (j, l) in read(&md).lines().enumerate() {
                        if let Some(f) = figure(l) {
                            let (at, by) = (format!("{}:{}", name(&md), j + 1), format!("{}:{}", name(&file), i + 1));
                            found.push(format!("{at}: `{f}` (doc included by {by}) in: {}", l.trim()));
                        }
                    }
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "{} doc lines quote a measured figure: say what and why, and link to the bench/docs/ file with the number\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn the_rule_flags_measurements_and_passes_derivations() {
    let flagged = [
        ("took 12.5 ms", "12.5 ms"),
        ("~160ns a call", "160ns"),
        ("3 µs", "3 µs"),
        ("FLIP 0.0124", "FLIP 0.0124"),
        ("PSNR of 38.21 dB", "PSNR of 38.21"),
        ("2.82x faster", "2.82x"),
        ("AGAA 2.6× SSAA's time", "2.6×"),
        ("door 73%", "73%"),
        ("differ by ~0.6 % in depth", "0.6 %"),
    ];
    for (text, figure_in_it) in flagged {
        assert_eq!(figure(text).as_deref(), Some(figure_in_it), "{text}");
    }
    let passed = [
        "2^-14",
        "2⁻¹⁴ is the smallest normal",
        "R11G11B10F",
        "0x7f",
        "8×8 tile",
        "SSAA and AGAA at 4× and 8×",
        "1280×720",
        "÷ 2.5 ULP, as WGSL allows",
        "1.0842021724855044e-19",
        "the best per shading ms",
        "FLIP of every mode",
        "a share of 0.01",
        "f32 and u32 slots",
        "v1.2x",
    ];
    for text in passed {
        assert_eq!(figure(text), None, "{text}");
    }
    assert_eq!(doc_text("    /// took 3 ms"), Some(" took 3 ms"));
    assert_eq!(doc_text("//! the module"), Some(" the module"));
    assert_eq!(doc_text(r#"#[doc = "a 2.6× ratio"]"#), Some("a 2.6× ratio"));
    assert_eq!(doc_text("//// not a doc"), None);
    assert_eq!(doc_text("// a comment, 3 ms"), None);
    assert_eq!(included(r#"#![doc = include_str!("cluster/study.md")]"#), Some("cluster/study.md"));
    assert_eq!(included(r#"#[doc = include_str!("../MUTANTS.md")]"#), Some("../MUTANTS.md"));
}
