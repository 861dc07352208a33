//! The mutation records, `math/MUTANTS.md` and `wgsl/wgpu/MUTANTS.md`, from
//! the cargo-mutants runs committed beside them.
//!
//! ```sh
//! # a run (a shard of the list, or a rerun), then its import: the outcomes,
//! # each mutant's seconds and the commit it ran on, as one run file under
//! # math/mutants/ (wgsl/wgpu/mutants/ with --record wgpu)
//! nice -n 15 cargo mutants -p agaa-math --shard 7/12 --sharding round-robin
//! cargo run -p agaa-math --example mutants_record -- import target/agaa/mutants.out --shard 7/12
//! # the Result block from every run file
//! cargo run -p agaa-math --example mutants_record
//! cargo run -p agaa-math --example mutants_record -- --record wgpu
//! ```
//!
//! The Result block (between the record's `mutants-record` markers) says
//! what the sample is and how it was drawn, lists the runs with their
//! commits, counts each mutant once (a later run's outcome replacing an
//! earlier one's; a run's outcomes for a file changed since its commit not
//! counted), gives the share caught with its 95% Wilson interval, and every
//! survivor with its argument from the record's `mutants-argued.txt`
//! (paragraphs of the same name argue for their mutants in the order of
//! their lines). Exit code 1 when a survivor has no argument or an
//! argument covers more survivors than it says (the file is written
//! anyway), 2 on bad input. `math/tests/all/docs.rs` checks that both
//! committed records add up.

mod runs;
mod summary;

use std::path::{Path, PathBuf};

use runs::{Drawn, Run, changed_since};
use summary::{Argument, Merged, RunRow};

/// One record: where its files are and which mutants its list holds.
struct Record {
    markdown: &'static str,
    argued: &'static str,
    runs: &'static str,
    /// `cargo mutants --list` arguments that name the whole set (the
    /// population a shard divides).
    list: &'static [&'static str],
}

const MATH: Record = Record {
    markdown: "math/MUTANTS.md",
    argued: "math/mutants-argued.txt",
    runs: "math/mutants",
    list: &["-p", "agaa-math"],
};

const WGPU: Record = Record {
    markdown: "wgsl/wgpu/MUTANTS.md",
    argued: "wgsl/wgpu/mutants-argued.txt",
    runs: "wgsl/wgpu/mutants",
    list: &["--no-config", "-p", "agaa-wgpu"],
};

const BEGIN: &str =
    "<!-- BEGIN mutants-record: written by `cargo run -p agaa-math --example mutants_record`; do not edit by hand -->";
const END: &str = "<!-- END mutants-record -->";

fn fail(message: String) -> ! {
    eprintln!("mutants_record: {message}");
    std::process::exit(2)
}

const USAGE: &str = "usage: mutants_record [--record math|wgpu] [import DIR (--shard K/N | --rerun)]";

fn main() {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let record = match args.iter().position(|a| a == "--record") {
        Some(i) => {
            let which = args.get(i + 1).cloned().unwrap_or_default();
            args.drain(i..(i + 2).min(args.len()));
            match which.as_str() {
                "math" => &MATH,
                "wgpu" => &WGPU,
                _ => fail(format!("--record `{which}`: math or wgpu\n{USAGE}")),
            }
        }
        None => &MATH,
    };
    match args.first().map(String::as_str) {
        None => {}
        Some("import") => import(&root, record, &args[1..]),
        Some(other) => fail(format!("unknown argument `{other}`\n{USAGE}")),
    }
    write(&root, record);
}

fn cargo_mutants(root: &Path, args: &[&str]) -> String {
    runs::output(root, "cargo", &[&["mutants"], args].concat())
}

/// Takes one cargo-mutants output directory in as a run file: checks that
/// a shard holds exactly what `--list` draws for it, and that no mutated
/// file differs from HEAD (the commit must describe the code that ran).
fn import(root: &Path, record: &Record, args: &[String]) {
    let dir = args.first().map(PathBuf::from).unwrap_or_else(|| fail(USAGE.into()));
    let lines = runs::outcomes_of(&dir);
    let drawn = match args.get(1..).unwrap_or_default() {
        [flag] if flag == "--rerun" => Drawn::Rerun,
        [flag, kn] if flag == "--shard" => {
            let mut list_args: Vec<&str> = record.list.to_vec();
            let of = cargo_mutants(root, &[&list_args[..], &["--list"]].concat()).lines().count();
            let drawn = Drawn::parse(&format!("shard {kn} of {of}"))
                .unwrap_or_else(|| fail(format!("--shard `{kn}`: K/N with K < N")));
            list_args.extend(["--list", "--shard", kn, "--sharding", "round-robin"]);
            let mut want: Vec<String> = cargo_mutants(root, &list_args).lines().map(str::to_string).collect();
            let mut got: Vec<String> = lines.iter().map(|l| l.mutant.clone()).collect();
            want.sort();
            got.sort();
            if want != got {
                fail(format!(
                    "{} holds {} mutants, and shard {kn} of today's list holds {}: not that shard of this commit",
                    dir.display(),
                    got.len(),
                    want.len()
                ));
            }
            drawn
        }
        _ => fail(USAGE.into()),
    };
    let commit = runs::output(root, "git", &["rev-parse", "HEAD"]).trim().to_string();
    let mut files: Vec<&str> = lines.iter().filter_map(|l| runs::split(&l.mutant).map(|s| s.0)).collect();
    files.dedup();
    if let Some(f) = files.iter().find(|f| changed_since(root, &commit, f)) {
        fail(format!("{f} differs from HEAD: commit it, so that the run file's commit is the code that ran"));
    }
    let tool = cargo_mutants(root, &["--version"]).trim().to_string();
    let name = match drawn {
        Drawn::Shard { k, n, .. } => format!("{}-shard-{k}-of-{n}.txt", utc_stamp()),
        Drawn::Rerun => format!("{}-rerun.txt", utc_stamp()),
    };
    let dir = root.join(record.runs);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| fail(format!("{}: {e}", dir.display())));
    let run = Run { path: dir.join(name), commit, tool, drawn, lines };
    run.write();
    println!("{}: {} mutants, {}", run.path.display(), run.lines.len(), drawn.text());
}

/// `YYYYMMDDTHHMMSSZ` now, so that run files sort in the order they were taken.
fn utc_stamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_else(|e| fail(format!("the clock: {e}")))
        .as_secs();
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    // Days since 1970-01-01 to the civil date (Hinnant's days_from_civil, inverted).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}{month:02}{day:02}T{:02}{:02}{:02}Z", rem / 3600, rem % 3600 / 60, rem % 60)
}

fn read_arguments(path: &Path) -> Vec<Argument> {
    let Ok(text) = std::fs::read_to_string(path) else { return Vec::new() };
    let mut out = Vec::new();
    for block in text.split("\n\n") {
        let lines: Vec<&str> = block.lines().filter(|l| !l.starts_with('#')).collect();
        let Some((head, rest)) = lines.split_first() else { continue };
        let Some((file, description)) = head.split_once(": ") else {
            fail(format!("{}: `{head}` is not `file[:line]: description [×N]`", path.display()))
        };
        // `file:line` pins the paragraph to one of several mutants of the
        // same name, where a sample may hold any of them.
        let (file, line) = match file.rsplit_once(':') {
            Some((f, l)) => {
                (f, Some(l.parse().unwrap_or_else(|_| fail(format!("{}: `{head}`: line `{l}`", path.display())))))
            }
            None => (file, None),
        };
        let (description, count) = match description.rsplit_once(" ×") {
            Some((d, n)) => (d, n.parse().unwrap_or_else(|_| fail(format!("{}: `{head}`: ×{n}", path.display())))),
            None => (description, 1),
        };
        let why = rest.iter().map(|l| l.trim()).collect::<Vec<_>>().join(" ");
        if why.is_empty() {
            fail(format!("{}: `{head}` has no argument", path.display()));
        }
        out.push(Argument { file: file.to_string(), line, description: description.to_string(), count, why });
    }
    out
}

/// Every run merged: shards draw their mutants, reruns replace the outcomes
/// of mutants already drawn (a drawn mutant whose outcome went stale
/// included: the rerun is the mutant run again on the changed file), later
/// runs win, stale outcomes are dropped.
fn merge<'a>(root: &Path, runs: &'a [Run]) -> Merged<'a> {
    let mut outcome = std::collections::BTreeMap::new();
    let mut drawn = std::collections::BTreeSet::new();
    let mut stale = vec![0usize; runs.len()];
    let mut changed = std::collections::BTreeMap::new();
    for (i, run) in runs.iter().enumerate() {
        for line in &run.lines {
            let file = runs::split(&line.mutant).unwrap().0.to_string();
            let is_stale = *changed
                .entry((run.commit.clone(), file.clone()))
                .or_insert_with(|| changed_since(root, &run.commit, &file));
            let shard = matches!(run.drawn, Drawn::Shard { .. });
            if shard {
                drawn.insert(line.mutant.clone());
            }
            if is_stale {
                stale[i] += 1;
            } else if shard || drawn.contains(&line.mutant) {
                outcome.insert(line.mutant.clone(), (line.outcome, i));
            }
        }
    }
    let rows = runs
        .iter()
        .enumerate()
        .map(|(i, run)| RunRow {
            run,
            stale: stale[i],
            decides: outcome.values().filter(|(_, r)| *r == i).count(),
            median_seconds: summary::median(run.lines.iter().filter_map(|l| l.seconds).collect()),
        })
        .collect();
    let shard_stale: usize = (0..runs.len()).filter(|&i| runs[i].drawn != Drawn::Rerun).map(|i| stale[i]).sum();
    // The whole set: every k of some n, on lists of one length.
    let shards: std::collections::BTreeSet<(usize, usize, usize)> = runs
        .iter()
        .filter_map(|r| match r.drawn {
            Drawn::Shard { k, n, of } => Some((n, of, k)),
            Drawn::Rerun => None,
        })
        .collect();
    let full = shard_stale == 0 && shards.iter().any(|&(n, of, _)| (0..n).all(|k| shards.contains(&(n, of, k))));
    Merged { rows, outcome, full }
}

fn write(root: &Path, record: &Record) {
    let runs = runs::read_all(&root.join(record.runs));
    if runs.is_empty() {
        fail(format!("no run files in {}: import a run first ({USAGE})", record.runs));
    }
    let merged = merge(root, &runs);
    let arguments = read_arguments(&root.join(record.argued));
    let written = summary::write(&merged, &arguments, BEGIN, END);
    let path = root.join(record.markdown);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| fail(format!("{}: {e}", record.markdown)));
    let (Some(a), Some(b)) = (text.find(BEGIN), text.find(END)) else {
        fail(format!("{} has no `{BEGIN}` … `{END}` markers", record.markdown))
    };
    let text = format!("{}{}{}", &text[..a], written.markdown, &text[b + END.len()..]);
    runs::write_whole(&path, &text);
    println!(
        "{}: {} of {} viable caught ({:.1}%), {} not argued, {} stale arguments",
        record.markdown,
        written.caught,
        written.viable,
        100.0 * written.caught as f64 / written.viable.max(1) as f64,
        written.unargued,
        written.stale_arguments
    );
    if written.unargued > 0 || written.stale_arguments > 0 {
        std::process::exit(1);
    }
}
