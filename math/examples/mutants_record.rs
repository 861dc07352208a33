//! Regenerates the summary in `math/MUTANTS.md` from cargo-mutants' output.
//!
//! ```sh
//! nice -n 15 cargo mutants -p agaa-math          # writes target/agaa/mutants.out
//! cargo run -p agaa-math --example mutants_record
//! cargo run -p agaa-math --example mutants_record -- target/agaa/mutants.out.old target/agaa/mutants.out
//! ```
//!
//! Reads each output directory's `caught.txt`, `timeout.txt`, `missed.txt`
//! and `unviable.txt` (one mutant per line, `file:line:col: description`),
//! a later directory's outcome replacing an earlier one's for the same
//! mutant (a run, then an `--iterate` run after new tests: cargo-mutants
//! renames the first to `mutants.out.old`), and the arguments for the
//! survivors in `math/mutants-argued.txt` (paragraphs of the same name
//! argue for their mutants in the order of their lines); rewrites the part of
//! `math/MUTANTS.md` between its `mutants-record` markers: the totals per
//! file, the share caught, every survivor with its argument, and what is
//! missed but not argued or argued but not missed. Exit code 1 when
//! either list is not empty (the file is written anyway), 2 on bad input.
//! `math/tests/all/docs.rs` checks that the committed summary adds up.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const RECORD: &str = "math/MUTANTS.md";
const ARGUED: &str = "math/mutants-argued.txt";
const BEGIN: &str =
    "<!-- BEGIN mutants-record: written by `cargo run -p agaa-math --example mutants_record`; do not edit by hand -->";
const END: &str = "<!-- END mutants-record -->";
/// The outcome files, in the order their columns appear.
const OUTCOMES: [&str; 4] = ["caught", "timeout", "missed", "unviable"];

/// One argued survivor: the mutant's name without its line and column, how
/// many mutants of that name it argues for, and why.
struct Argument {
    file: String,
    description: String,
    count: usize,
    why: String,
}

fn fail(message: String) -> ! {
    eprintln!("mutants_record: {message}");
    std::process::exit(2)
}

/// `file:line:col: description` → (file, "line:col", description).
fn split(line: &str) -> Option<(String, String, String)> {
    let mut parts = line.splitn(4, ':');
    let (file, l, c, rest) = (parts.next()?, parts.next()?, parts.next()?, parts.next()?);
    l.parse::<u32>().ok()?;
    c.parse::<u32>().ok()?;
    Some((file.to_string(), format!("{l}:{c}"), rest.trim().to_string()))
}

fn read_arguments(path: &Path) -> Vec<Argument> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    let mut out = Vec::new();
    for block in text.split("\n\n") {
        let lines: Vec<&str> = block.lines().filter(|l| !l.starts_with('#')).collect();
        let Some((head, rest)) = lines.split_first() else { continue };
        let Some((file, description)) = head.split_once(": ") else {
            fail(format!("{}: `{head}` is not `file: description [×N]`", path.display()))
        };
        let (description, count) = match description.rsplit_once(" ×") {
            Some((d, n)) => (d, n.parse().unwrap_or_else(|_| fail(format!("{}: `{head}`: ×{n}", path.display())))),
            None => (description, 1),
        };
        let why = rest.iter().map(|l| l.trim()).collect::<Vec<_>>().join(" ");
        if why.is_empty() {
            fail(format!("{}: `{head}` has no argument", path.display()));
        }
        out.push(Argument { file: file.to_string(), description: description.to_string(), count, why });
    }
    out
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn main() {
    let mut dirs: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    if dirs.is_empty() {
        dirs.push(PathBuf::from("target/agaa/mutants.out"));
    }
    // mutant line → outcome, later directories winning.
    let mut outcome: BTreeMap<String, &str> = BTreeMap::new();
    for dir in &dirs {
        if !dir.is_dir() {
            fail(format!("{} is not a cargo-mutants output directory", dir.display()));
        }
        for kind in OUTCOMES {
            let path = dir.join(format!("{kind}.txt"));
            let Ok(text) = std::fs::read_to_string(&path) else { continue };
            for line in text.lines().filter(|l| !l.trim().is_empty()) {
                if split(line).is_none() {
                    fail(format!("{}: `{line}` is not `file:line:col: description`", path.display()));
                }
                outcome.insert(line.to_string(), kind);
            }
        }
    }
    if outcome.is_empty() {
        fail(format!("no outcomes in {}", dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ")));
    }
    let arguments = read_arguments(Path::new(ARGUED));
    // Per file: counts in OUTCOMES order.
    let mut files: BTreeMap<String, [usize; 4]> = BTreeMap::new();
    let mut survivors = Vec::new();
    let mut unargued = Vec::new();
    let mut used = vec![0usize; arguments.len()];
    // In source order (line and column as numbers), so that paragraphs of
    // the same name argue for their mutants in the order of their lines.
    let mut lines: Vec<(&String, &&str)> = outcome.iter().collect();
    let position = |l: &str| {
        let (file, at, _) = split(l).unwrap();
        let (line, col) = at.split_once(':').unwrap();
        (file, line.parse::<u32>().unwrap(), col.parse::<u32>().unwrap())
    };
    lines.sort_by_key(|(l, _)| position(l));
    for (line, kind) in lines {
        let (file, at, description) = split(line).unwrap();
        let k = OUTCOMES.iter().position(|o| o == kind).unwrap();
        files.entry(file.clone()).or_default()[k] += 1;
        if *kind == "missed" {
            let matching = |a: &Argument| a.file == file && a.description == description;
            let free = arguments.iter().enumerate().position(|(i, a)| matching(a) && used[i] < a.count);
            let any = arguments.iter().rposition(matching);
            match free.or(any) {
                Some(i) => {
                    used[i] += 1;
                    survivors.push((file, at, description, arguments[i].why.clone()));
                }
                None => unargued.push(line.clone()),
            }
        }
    }
    // An argument that covers more or fewer survivors than it says, in a
    // file the run mutated, no longer describes the code.
    let stale: Vec<String> = arguments
        .iter()
        .zip(&used)
        .filter(|(a, u)| **u != a.count && files.contains_key(&a.file))
        .map(|(a, u)| format!("{}: {} ×{} argued, {u} missed", a.file, a.description, a.count))
        .collect();
    let total = files.values().fold([0usize; 4], |mut t, c| {
        (0..4).for_each(|k| t[k] += c[k]);
        t
    });
    let all: usize = total.iter().sum();
    let viable = all - total[3];
    let caught = total[0] + total[1];
    let mut md = format!(
        "{BEGIN}\n\nFrom {} ({} mutants; `math/mutants-argued.txt` holds the arguments).\n\n\
         | file | mutants | caught | timeout | missed | unviable |\n|---|---:|---:|---:|---:|---:|\n",
        dirs.iter().map(|d| format!("`{}`", d.display())).collect::<Vec<_>>().join(", then "),
        all
    );
    for (file, c) in &files {
        md.push_str(&format!(
            "| `{file}` | {} | {} | {} | {} | {} |\n",
            c.iter().sum::<usize>(),
            c[0],
            c[1],
            c[2],
            c[3]
        ));
    }
    md.push_str(&format!("| total | {all} | {} | {} | {} | {} |\n\n", total[0], total[1], total[2], total[3]));
    md.push_str(&format!(
        "Caught (timeouts included: a mutant that never ends is detected by the time limit) over viable mutants: \
         **{caught} of {viable}, {:.1}%**.\n\n",
        100.0 * caught as f64 / viable.max(1) as f64
    ));
    md.push_str("Survivors, each argued equivalent (the program's observable behaviour cannot change):\n\n");
    md.push_str("| mutant | at | why it is equivalent |\n|---|---|---|\n");
    for (file, at, description, why) in &survivors {
        md.push_str(&format!("| `{file}`: {} | {at} | {} |\n", cell(description), cell(why)));
    }
    if !unargued.is_empty() {
        md.push_str("\nMissed and not argued (a test to write, or an argument):\n\n");
        unargued.iter().for_each(|l| md.push_str(&format!("- missed: `{l}`\n")));
    }
    if !stale.is_empty() {
        md.push_str("\nArguments whose count is not what this run missed (stale):\n\n");
        stale.iter().for_each(|l| md.push_str(&format!("- stale: `{l}`\n")));
    }
    md.push_str(&format!("\n{END}"));
    let record = std::fs::read_to_string(RECORD).unwrap_or_else(|e| fail(format!("{RECORD}: {e}")));
    let (Some(a), Some(b)) = (record.find(BEGIN), record.find(END)) else {
        fail(format!("{RECORD} has no `{BEGIN}` … `{END}` markers"))
    };
    let text = format!("{}{md}{}", &record[..a], &record[b + END.len()..]);
    std::fs::write(RECORD, text).unwrap_or_else(|e| fail(format!("{RECORD}: {e}")));
    println!(
        "{RECORD}: {all} mutants, {caught} of {viable} viable caught ({:.1}%), {} survivors argued, {} not argued, {} stale arguments",
        100.0 * caught as f64 / viable.max(1) as f64,
        survivors.len(),
        unargued.len(),
        stale.len()
    );
    if !unargued.is_empty() || !stale.is_empty() {
        std::process::exit(1);
    }
}
