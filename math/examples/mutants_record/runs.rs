//! The committed run files: one cargo-mutants run each, its commit, how
//! its mutants were drawn, and every mutant's outcome and seconds.
//!
//! ```text
//! commit: 0123…  (40 hex digits: the commit the run mutated)
//! cargo-mutants: cargo-mutants 27.0.0
//! drawn: shard 7/12 of 1410   (round-robin: mutants i ≡ 7 mod 12 of the 1410 `--list` names)
//! drawn: rerun                (mutants run again, after a test was added)
//! caught 12.4 math/src/brdf/formulas.rs:40:5: replace * with + in d_ggx
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::fail;

/// The outcome files cargo-mutants writes, in the order of the record's columns.
pub const OUTCOMES: [&str; 4] = ["caught", "timeout", "missed", "unviable"];

/// How a run's mutants were chosen.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Drawn {
    /// `--shard k/n --sharding round-robin` of a list of `of` mutants:
    /// the mutants whose index in `cargo mutants --list` is ≡ k (mod n).
    Shard { k: usize, n: usize, of: usize },
    /// Mutants run again (`--re`, `--iterate`); their outcomes replace the
    /// sample's, and add no mutant to it.
    Rerun,
}

impl Drawn {
    pub fn parse(s: &str) -> Option<Drawn> {
        if s == "rerun" {
            return Some(Drawn::Rerun);
        }
        let rest = s.strip_prefix("shard ")?;
        let (kn, of) = rest.split_once(" of ")?;
        let (k, n) = kn.split_once('/')?;
        let (k, n, of) = (k.parse().ok()?, n.parse().ok()?, of.parse().ok()?);
        (k < n).then_some(Drawn::Shard { k, n, of })
    }

    pub fn text(self) -> String {
        match self {
            Drawn::Shard { k, n, of } => format!("shard {k}/{n} of {of}"),
            Drawn::Rerun => "rerun".into(),
        }
    }
}

/// One mutant's outcome in a run.
pub struct Line {
    pub outcome: &'static str,
    /// Wall seconds of its build and test (cargo-mutants' phases), if known.
    pub seconds: Option<f64>,
    /// `file:line:col: description`, as cargo-mutants names it.
    pub mutant: String,
}

pub struct Run {
    pub path: PathBuf,
    pub commit: String,
    pub tool: String,
    pub drawn: Drawn,
    pub lines: Vec<Line>,
}

/// `file:line:col: description` → (file, line, col, description).
pub fn split(mutant: &str) -> Option<(&str, u32, u32, &str)> {
    let mut parts = mutant.splitn(4, ':');
    let (file, l, c, rest) = (parts.next()?, parts.next()?, parts.next()?, parts.next()?);
    Some((file, l.parse().ok()?, c.parse().ok()?, rest.trim()))
}

fn outcome(word: &str) -> Option<&'static str> {
    OUTCOMES.iter().copied().find(|o| *o == word)
}

pub fn read(path: &Path) -> Run {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    let bad = |line: &str, why: &str| -> ! { fail(format!("{}: `{line}`: {why}", path.display())) };
    let (mut commit, mut tool, mut drawn, mut lines) = (None, None, None, Vec::new());
    for line in text.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')) {
        if let Some(c) = line.strip_prefix("commit: ") {
            let c = c.trim();
            if c.len() != 40 || !c.bytes().all(|b| b.is_ascii_hexdigit()) {
                bad(line, "a commit is 40 hex digits");
            }
            commit = Some(c.to_string());
        } else if let Some(t) = line.strip_prefix("cargo-mutants: ") {
            tool = Some(t.trim().to_string());
        } else if let Some(d) = line.strip_prefix("drawn: ") {
            drawn =
                Some(Drawn::parse(d.trim()).unwrap_or_else(|| bad(line, "not `shard k/n of M` (k < n) or `rerun`")));
        } else {
            let mut words = line.splitn(3, ' ');
            let (Some(o), Some(s), Some(m)) = (words.next(), words.next(), words.next()) else {
                bad(line, "not `outcome seconds file:line:col: description`")
            };
            let outcome = outcome(o).unwrap_or_else(|| bad(line, "unknown outcome"));
            let seconds = if s == "-" { None } else { Some(s.parse().unwrap_or_else(|_| bad(line, "seconds"))) };
            if split(m).is_none() {
                bad(line, "not `file:line:col: description`");
            }
            lines.push(Line { outcome, seconds, mutant: m.to_string() });
        }
    }
    let missing = |what: &str| -> ! { fail(format!("{}: no `{what}:` line", path.display())) };
    Run {
        path: path.to_path_buf(),
        commit: commit.unwrap_or_else(|| missing("commit")),
        tool: tool.unwrap_or_else(|| missing("cargo-mutants")),
        drawn: drawn.unwrap_or_else(|| missing("drawn")),
        lines,
    }
}

/// Every run file in `dir`, in the order of their names (which start with
/// the time they were imported, so later runs come later).
pub fn read_all(dir: &Path) -> Vec<Run> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    paths.sort();
    paths.iter().map(|p| read(p)).collect()
}

impl Run {
    pub fn write(&self) {
        let mut text = String::from(
            "# One cargo-mutants run, imported by `cargo run -p agaa-math --example mutants_record -- import`.\n\
             # outcome, seconds (build and test), mutant.\n",
        );
        text.push_str(&format!(
            "commit: {}\ncargo-mutants: {}\ndrawn: {}\n",
            self.commit,
            self.tool,
            self.drawn.text()
        ));
        for l in &self.lines {
            let s = l.seconds.map_or("-".to_string(), |s| format!("{s:.1}"));
            text.push_str(&format!("{} {s} {}\n", l.outcome, l.mutant));
        }
        // Whole or not at all: a half-written run file would be read as a smaller sample.
        write_whole(&self.path, &text);
    }
}

/// Writes `text` to `path` whole or not at all (a sibling file, renamed
/// over it), or exits.
pub fn write_whole(path: &Path, text: &str) {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text)
        .and_then(|()| std::fs::rename(&tmp, path))
        .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
}

/// One cargo-mutants output directory's outcomes, with each mutant's
/// seconds from its `outcomes.json` where it gives them.
pub fn outcomes_of(dir: &Path) -> Vec<Line> {
    if !dir.join("caught.txt").is_file() && !dir.join("missed.txt").is_file() {
        fail(format!("{} is not a cargo-mutants output directory", dir.display()));
    }
    let seconds = seconds_of(dir);
    let mut lines = Vec::new();
    for kind in OUTCOMES {
        let Ok(text) = std::fs::read_to_string(dir.join(format!("{kind}.txt"))) else { continue };
        for m in text.lines().filter(|l| !l.trim().is_empty()) {
            if split(m).is_none() {
                fail(format!("{}/{kind}.txt: `{m}` is not `file:line:col: description`", dir.display()));
            }
            let seconds = seconds.get(m).copied();
            lines.push(Line { outcome: outcome(kind).unwrap(), seconds, mutant: m.to_string() });
        }
    }
    let at = |l: &Line| split(&l.mutant).map(|(f, l, c, d)| (f.to_string(), l, c, d.to_string()));
    lines.sort_by_key(at);
    lines
}

/// Each mutant's build and test seconds, from `outcomes.json`: every
/// outcome object names its mutant (`"scenario": {"Mutant": {"name": …`)
/// and lists its phases, each with a `"duration"` in seconds. A hand scan
/// of those two keys, so that the crate needs no JSON dependency; a mutant
/// it cannot read has no seconds.
fn seconds_of(dir: &Path) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    let Ok(json) = std::fs::read_to_string(dir.join("outcomes.json")) else { return out };
    for chunk in json.split("\"scenario\":").skip(1) {
        let Some(name) = string_after(chunk, "\"name\":") else { continue };
        let Some(phases) = chunk.split("\"phase_results\":").nth(1) else { continue };
        let secs: f64 = phases.split("\"duration\":").skip(1).filter_map(number).sum();
        out.insert(name, secs);
    }
    out
}

fn string_after(text: &str, key: &str) -> Option<String> {
    let rest = text.split_once(key)?.1.trim_start().strip_prefix('"')?;
    let end = rest.find('"')?;
    Some(rest[..end].to_string())
}

fn number(text: &str) -> Option<f64> {
    let t = text.trim_start();
    let end = t.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(t.len());
    t[..end].parse().ok()
}

/// Runs `program args` in `root` and returns its stdout, or exits with
/// its stderr.
pub fn output(root: &Path, program: &str, args: &[&str]) -> String {
    let what = format!("{program} {}", args.join(" "));
    let out =
        Command::new(program).current_dir(root).args(args).output().unwrap_or_else(|e| fail(format!("{what}: {e}")));
    if !out.status.success() {
        fail(format!("{what}: {}", String::from_utf8_lossy(&out.stderr).trim()));
    }
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Whether `file` now differs from what `commit` held (the work tree
/// counts: a run is stale as soon as its file is edited).
pub fn changed_since(root: &Path, commit: &str, file: &str) -> bool {
    let status = Command::new("git")
        .current_dir(root)
        .args(["diff", "--quiet", commit, "--", file])
        .status()
        .unwrap_or_else(|e| fail(format!("git diff: {e}")));
    match status.code() {
        Some(0) => false,
        Some(1) => true,
        _ => fail(format!("git diff {commit} -- {file} failed: is {commit} in this clone?")),
    }
}
