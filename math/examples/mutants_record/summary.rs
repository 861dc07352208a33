//! The Result block: the sample and how it was drawn, the runs it came
//! from, the totals per file, the share caught with its Wilson interval,
//! and every survivor with its argument.

use std::collections::BTreeMap;

use crate::runs::{Drawn, OUTCOMES, Run};

/// z for a two-sided 95% interval: Φ⁻¹(0.975).
pub const Z95: f64 = 1.959_963_984_540_054;

/// Wilson's score interval for `k` successes in `n` trials at `z`
/// (Wilson 1927; Brown, Cai & DasGupta 2001 recommend it over the Wald
/// interval for proportions near 0 or 1, where a mutation score lives).
pub fn wilson(k: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (n, p) = (n as f64, k as f64 / n as f64);
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// One argued survivor: the mutant's name without its line and column, how
/// many mutants of that name it argues for, and why.
pub struct Argument {
    pub file: String,
    /// The line of the one mutant it argues for, where several share a name.
    pub line: Option<u32>,
    pub description: String,
    pub count: usize,
    pub why: String,
}

/// A run's row: what it drew and how many of the record's mutants it decides.
pub struct RunRow<'a> {
    pub run: &'a Run,
    pub stale: usize,
    pub decides: usize,
    pub median_seconds: Option<f64>,
}

/// The record's mutants: name → (outcome, index of the run that decided it).
pub struct Merged<'a> {
    pub rows: Vec<RunRow<'a>>,
    pub outcome: BTreeMap<String, (&'static str, usize)>,
    /// Every shard of one n is there, with nothing stale: the whole set.
    pub full: bool,
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn short(commit: &str) -> &str {
    &commit[..commit.len().min(10)]
}

pub fn median(mut xs: Vec<f64>) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    xs.sort_by(f64::total_cmp);
    let m = xs.len() / 2;
    Some(if xs.len() % 2 == 1 { xs[m] } else { 0.5 * (xs[m - 1] + xs[m]) })
}

pub struct Written {
    pub markdown: String,
    pub caught: usize,
    pub viable: usize,
    pub unargued: usize,
    pub stale_arguments: usize,
}

pub fn write(merged: &Merged, arguments: &[Argument], begin: &str, end: &str) -> Written {
    // Per file: counts in OUTCOMES order.
    let mut files: BTreeMap<String, [usize; 4]> = BTreeMap::new();
    let (mut survivors, mut unargued) = (Vec::new(), Vec::new());
    let mut used = vec![0usize; arguments.len()];
    // In source order, so that paragraphs of the same name argue for their
    // mutants in the order of their lines.
    let mut mutants: Vec<(&String, &'static str)> = merged.outcome.iter().map(|(m, (o, _))| (m, *o)).collect();
    let position = |m: &str| {
        let (file, line, col, _) = crate::runs::split(m).unwrap();
        (file.to_string(), line, col)
    };
    mutants.sort_by_key(|(m, _)| position(m));
    for (mutant, kind) in mutants {
        let (file, line, col, description) = crate::runs::split(mutant).unwrap();
        let k = OUTCOMES.iter().position(|o| *o == kind).unwrap();
        files.entry(file.to_string()).or_default()[k] += 1;
        if kind == "missed" {
            let matching =
                |a: &Argument| a.file == file && a.description == description && a.line.is_none_or(|l| l == line);
            let pinned = arguments.iter().position(|a| matching(a) && a.line.is_some());
            let free = arguments.iter().enumerate().position(|(i, a)| matching(a) && used[i] < a.count);
            match pinned.or(free).or_else(|| arguments.iter().rposition(matching)) {
                Some(i) => {
                    used[i] += 1;
                    survivors.push((file, format!("{line}:{col}"), description, arguments[i].why.clone()));
                }
                None => unargued.push(mutant.clone()),
            }
        }
    }
    // An argument covering more survivors than it says no longer describes
    // the code; in the whole set, fewer too (a sample meets only some).
    let stale: Vec<String> = arguments
        .iter()
        .zip(&used)
        .filter(|(a, u)| files.contains_key(&a.file) && (**u > a.count || (merged.full && **u != a.count)))
        .map(|(a, u)| format!("{}: {} ×{} argued, {u} missed", a.file, a.description, a.count))
        .collect();
    let total = files.values().fold([0usize; 4], |mut t, c| {
        (0..4).for_each(|k| t[k] += c[k]);
        t
    });
    let all: usize = total.iter().sum();
    let (viable, caught) = (all - total[3], total[0] + total[1]);

    let mut md = format!("{begin}\n\n");
    md.push_str(&sample_sentence(merged, all));
    md.push_str(
        "\n\n| run | commit | cargo-mutants | drawn | mutants | stale | decides | median s |\n\
         |---|---|---|---|---:|---:|---:|---:|\n",
    );
    for r in &merged.rows {
        let name = r.run.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        let seconds = r.median_seconds.map_or("-".to_string(), |s| format!("{s:.1}"));
        md.push_str(&format!(
            "| `{name}` | `{}` | {} | {} | {} | {} | {} | {seconds} |\n",
            short(&r.run.commit),
            r.run.tool,
            r.run.drawn.text(),
            r.run.lines.len(),
            r.stale,
            r.decides
        ));
    }
    md.push_str("\n| file | mutants | caught | timeout | missed | unviable |\n|---|---:|---:|---:|---:|---:|\n");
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
    let (lo, hi) = wilson(caught, viable, Z95);
    md.push_str(&format!(
        "Caught (timeouts included: a mutant that never ends is detected by the time limit) over viable mutants: \
         **{caught} of {viable}, {:.1}%**, 95% Wilson interval **{:.1}–{:.1}%** (half-width {:.1} points).\n\n",
        100.0 * caught as f64 / viable.max(1) as f64,
        100.0 * lo,
        100.0 * hi,
        50.0 * (hi - lo)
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
    md.push_str(&format!("\n{end}"));
    Written { markdown: md, caught, viable, unargued: unargued.len(), stale_arguments: stale.len() }
}

/// What the sample is, in words: the shards, the list they divide, the
/// share of it, and what reruns replaced.
fn sample_sentence(merged: &Merged, all: usize) -> String {
    let reruns = merged.rows.iter().filter(|r| r.run.drawn == Drawn::Rerun).count();
    // One phrase per shard, with every commit it ran on.
    let mut by_shard: BTreeMap<(usize, usize, usize), Vec<&str>> = BTreeMap::new();
    for r in &merged.rows {
        if let Drawn::Shard { k, n, of } = r.run.drawn {
            by_shard.entry((k, n, of)).or_default().push(short(&r.run.commit));
        }
    }
    let listed: Vec<String> = by_shard
        .iter()
        .map(|((k, n, of), commits)| {
            let at = commits.iter().map(|c| format!("`{c}`")).collect::<Vec<_>>().join(", then ");
            format!("shard {k} of {n} of the {of} mutants, run at {at}")
        })
        .collect();
    let what = if merged.full { "The whole set" } else { "A sample" };
    let mut s = format!(
        "{what}: **{all} mutants**, drawn as {} (cargo-mutants' `--shard k/n --sharding round-robin`: \
         the mutants whose index in `cargo mutants --list` is k modulo n, a systematic sample across every file)",
        if listed.is_empty() { "nothing".to_string() } else { listed.join(", ") }
    );
    if reruns > 0 {
        s.push_str(&format!("; {reruns} rerun(s) replaced the outcomes of mutants already drawn"));
    }
    s.push_str(
        ". A run's outcomes for a file that changed since its commit are stale and not counted; \
         a later run's outcome replaces an earlier one's.",
    );
    s
}
