//! Small files, one family each, and arrows that point one way: no Rust file
//! in `bench/src` or `wgsl/wgpu/src` is over [`MAX_LINES`] lines, and no two
//! of their modules import each other, directly or round a circle.
//!
//! A module is a file (`a/mod.rs` is module `a`, `a/b.rs` is `a::b`). Its
//! imports are the `crate::` and `super::` paths on its lines that are not
//! comments (`use` items and paths in code alike; `use super::{x, y}` names
//! each of `x` and `y`), each resolved to the longest module the path
//! names. A path to a module's own ancestor is no edge: a child naming its
//! parent's items is how a folder of modules shares what its `mod.rs` holds.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

/// The longest a source file may be: a reader holds one family of
/// functions in view, and a file past this holds two.
const MAX_LINES: usize = 400;

/// The source trees the rules hold for, from the repository root.
const TREES: [&str; 2] = ["bench/src", "wgsl/wgpu/src"];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// A file's module path under its tree's root (`""` for the root).
fn module_of(root: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(root).unwrap().with_extension("");
    let mut parts: Vec<String> = rel.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        parts.pop();
    }
    parts
}

/// The `crate::…` and `super::…` paths of a line, `use super::{a, b}`
/// giving one path per name.
fn paths_of(line: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let chars: Vec<char> = line.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts = ["crate::", "super::"].iter().find(|p| line[byte(&chars, i)..].starts_with(**p));
        let boundary = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_' || chars[i - 1] == ':');
        let (Some(_), true) = (starts, boundary) else {
            i += 1;
            continue;
        };
        let mut j = i;
        while j < chars.len() && (chars[j].is_alphanumeric() || chars[j] == '_' || chars[j] == ':') {
            j += 1;
        }
        let path: String = chars[i..j].iter().collect();
        let segments: Vec<String> = path.split("::").filter(|s| !s.is_empty()).map(String::from).collect();
        if path.ends_with("::") && chars.get(j) == Some(&'{') {
            let close = chars[j..].iter().position(|&c| c == '}').map_or(chars.len(), |k| j + k);
            let group: String = chars[j + 1..close].iter().collect();
            // Each name up to a nested brace or an `as`.
            for piece in group.split(',') {
                let name = piece.split(['{', ' ']).find(|t| !t.is_empty()).unwrap_or("").trim_matches('}');
                let name = name.trim_end_matches("::");
                if !name.is_empty() && name != "self" {
                    out.push(segments.iter().cloned().chain(name.split("::").map(String::from)).collect());
                }
            }
            i = close;
        } else {
            out.push(segments);
            i = j;
        }
    }
    out
}

fn byte(chars: &[char], i: usize) -> usize {
    chars[..i].iter().map(|c| c.len_utf8()).sum()
}

/// The module a path names from `module`, the longest one of `modules`
/// (`super` is relative to the module, whether its file is `b.rs` or
/// `b/mod.rs`).
fn resolve(module: &[String], path: &[String], modules: &BTreeSet<Vec<String>>) -> Option<Vec<String>> {
    let mut base: Vec<String>;
    let mut rest = path;
    if rest.first().map(String::as_str) == Some("crate") {
        base = Vec::new();
        rest = &rest[1..];
    } else {
        base = module.to_vec();
        while rest.first().map(String::as_str) == Some("super") {
            base.pop()?;
            rest = &rest[1..];
        }
    }
    let mut best = None;
    for k in 0..=rest.len() {
        let candidate: Vec<String> = base.iter().cloned().chain(rest[..k].iter().cloned()).collect();
        if modules.contains(&candidate) {
            best = Some(candidate);
        }
    }
    best
}

/// Each module's imports of other modules in `tree`, ancestors left out.
fn import_graph(tree: &Path) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mut files = Vec::new();
    rust_files(tree, &mut files);
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(tree, f)).collect();
    let mut graph = BTreeMap::new();
    for file in &files {
        let module = module_of(tree, file);
        let text = fs::read_to_string(file).unwrap();
        let mut deps = BTreeSet::new();
        for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
            for path in paths_of(line) {
                if let Some(target) = resolve(&module, &path, &modules)
                    && !module.starts_with(&target)
                {
                    deps.insert(target);
                }
            }
        }
        graph.insert(module, deps);
    }
    graph
}

/// A circle of imports in `graph`, if there is one: the modules round it.
fn circle(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<Vec<String>>> {
    fn visit<'a>(
        at: &'a Vec<String>,
        graph: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        stack: &mut Vec<&'a Vec<String>>,
        done: &mut BTreeSet<&'a Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        if let Some(k) = stack.iter().position(|m| *m == at) {
            return Some(stack[k..].iter().map(|m| (*m).clone()).collect());
        }
        if !done.insert(at) {
            return None;
        }
        stack.push(at);
        for next in graph.get(at).into_iter().flatten() {
            if let Some(c) = visit(next, graph, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        None
    }
    let mut done = BTreeSet::new();
    graph.keys().find_map(|m| visit(m, graph, &mut Vec::new(), &mut done))
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn no_source_file_is_over_the_line_limit() {
    let mut long = Vec::new();
    for tree in TREES {
        let mut files = Vec::new();
        rust_files(&root().join(tree), &mut files);
        for f in files {
            let n = fs::read_to_string(&f).unwrap().lines().count();
            if n > MAX_LINES {
                long.push(format!("{} ({n} lines)", f.strip_prefix(root()).unwrap().display()));
            }
        }
    }
    assert!(long.is_empty(), "over {MAX_LINES} lines, split by what each part is for: {long:?}");
}

#[test]
fn no_modules_import_each_other_in_a_circle() {
    for tree in TREES {
        let graph = import_graph(&root().join(tree));
        assert!(graph.len() > 10, "{tree}: only {} modules read", graph.len());
        if let Some(c) = circle(&graph) {
            let names: Vec<String> = c.iter().map(|m| m.join("::")).collect();
            panic!("{tree}: modules import each other in a circle: {}", names.join(" -> "));
        }
    }
}

/// The reader and the search on hand-made cases: a circle through a
/// braced `use`, one through a path in code, and a child naming its parent.
#[test]
fn the_circle_search_sees_what_it_must() {
    let m = |s: &str| s.split("::").filter(|p| !p.is_empty()).map(String::from).collect::<Vec<_>>();
    assert_eq!(paths_of("use super::{frame::Frame, twin as t};"), [m("super::frame::Frame"), m("super::twin")]);
    assert_eq!(paths_of("let x = crate::pipeline::twin::ndc(1);"), [m("crate::pipeline::twin::ndc")]);
    assert!(paths_of("my_crate::x; // nothing").is_empty());
    let modules: BTreeSet<Vec<String>> = [m(""), m("a"), m("a::b"), m("a::c")].into_iter().collect();
    assert_eq!(resolve(&m("a::b"), &m("super::c::Item"), &modules), Some(m("a::c")));
    assert_eq!(resolve(&m("a::b"), &m("crate::a::Thing"), &modules), Some(m("a")));
    let graph = |edges: &[(&str, &str)]| {
        let mut g: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
        for (a, b) in edges {
            g.entry(m(a)).or_default().insert(m(b));
            g.entry(m(b)).or_default();
        }
        g
    };
    assert!(circle(&graph(&[("a::b", "a::c"), ("a::c", "d")])).is_none());
    assert_eq!(circle(&graph(&[("a::b", "a::c"), ("a::c", "d"), ("d", "a::b")])).map(|c| c.len()), Some(3));
}
