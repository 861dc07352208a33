//! Every registered function's doc comment states the domain on which its
//! registry bound holds, in the registry's own words (`Entry::domain_doc`),
//! so the two cannot drift apart.

use agaa_math::registry::{Entry, registry};

/// The `///` lines above `pub fn <name>(` in the module's sources.
fn doc_of(e: &Entry) -> Option<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/");
    for file in [format!("{dir}{}/formulas.rs", e.module), format!("{dir}{}.rs", e.module)] {
        let Ok(text) = std::fs::read_to_string(&file) else { continue };
        let lines: Vec<&str> = text.lines().collect();
        let Some(at) = lines.iter().position(|l| l.starts_with(&format!("pub fn {}(", e.name))) else { continue };
        let mut doc = Vec::new();
        for l in lines[..at].iter().rev() {
            let l = l.trim();
            if let Some(d) = l.strip_prefix("///") {
                doc.push(d.trim());
            } else if !l.starts_with("#[") {
                break;
            }
        }
        doc.reverse();
        return Some(doc.join(" "));
    }
    None
}

#[test]
fn every_function_doc_states_its_bound_domain() {
    let mut problems = Vec::new();
    for e in registry() {
        let want = e.domain_doc();
        match doc_of(e) {
            None => problems.push(format!("{}::{}: no `pub fn` found", e.module, e.name)),
            Some(doc) if !doc.contains(&want) => problems.push(format!("{}::{}: add `/// {want}`", e.module, e.name)),
            Some(_) => {}
        }
    }
    assert!(problems.is_empty(), "{} functions:\n{}", problems.len(), problems.join("\n"));
}

/// The mutation records, `math/MUTANTS.md` and `wgsl/wgpu/MUTANTS.md`
/// (written by `cargo run -p agaa-math --example mutants_record`), add up:
/// every file's row sums to its mutants, the rows to the total, the share
/// to the counts, its Wilson interval to the share (found here by
/// bisection on the score test's definition, not by the writer's closed
/// form), each shard run's size to what a round-robin shard of its list
/// holds, the runs' decided mutants to the total, and there is one survivor
/// row per missed mutant.
#[test]
fn the_mutation_records_add_up() {
    for record in ["MUTANTS.md", "../wgsl/wgpu/MUTANTS.md"] {
        let text = std::fs::read_to_string(format!("{}/{record}", env!("CARGO_MANIFEST_DIR"))).unwrap();
        if let Err(e) = check_record(&text) {
            panic!("{record}: {e}");
        }
    }
}

/// The p whose score statistic (p̂ − p)² n / (p (1 − p)) equals z², on the
/// side of p̂ that `upper` names: the ends of Wilson's interval by
/// definition.
fn score_bound(k: usize, n: usize, upper: bool) -> f64 {
    let (p_hat, n) = (k as f64 / n as f64, n as f64);
    let z = 1.959_963_984_540_054;
    let outside = |p: f64| (p_hat - p).powi(2) * n > z * z * p * (1.0 - p);
    let (mut inside, mut out) = if upper { (p_hat, 1.0) } else { (p_hat, 0.0) };
    if !outside(out) {
        return out;
    }
    for _ in 0..60 {
        let mid = 0.5 * (inside + out);
        if outside(mid) { out = mid } else { inside = mid }
    }
    0.5 * (inside + out)
}

fn check_record(text: &str) -> Result<(), String> {
    let begin = text.find("<!-- BEGIN mutants-record").ok_or("no begin marker")?;
    let end = text.find("<!-- END mutants-record -->").ok_or("no end marker")?;
    let record = &text[begin..end];
    let cells =
        |line: &str| -> Vec<String> { line.trim_matches('|').split(" | ").map(|c| c.trim().to_string()).collect() };
    let number = |c: &str| c.parse::<usize>().map_err(|e| format!("`{c}`: {e}"));
    let (mut sum, mut total, mut decided) = ([0usize; 5], None, 0usize);
    for line in record.lines().filter(|l| l.starts_with("| `") || l.starts_with("| total |")) {
        let c = cells(line);
        if c.len() == 8 {
            // A run: name, commit, tool, drawn, mutants, stale, decides, seconds.
            let (mutants, stale, decides) = (number(&c[4])?, number(&c[5])?, number(&c[6])?);
            if stale + decides > mutants {
                return Err(format!("{line}: more stale and decided than run"));
            }
            decided += decides;
            if let Some(shard) = c[3].strip_prefix("shard ") {
                let parse = || -> Option<(usize, usize, usize)> {
                    let (kn, of) = shard.split_once(" of ")?;
                    let (k, n) = kn.split_once('/')?;
                    Some((k.parse().ok()?, n.parse().ok()?, of.parse().ok()?))
                };
                let (k, n, of) = parse().ok_or(format!("{line}: `{}`", c[3]))?;
                let drawn = (k..of).step_by(n).count();
                if mutants != drawn {
                    return Err(format!("{line}: shard {k}/{n} of {of} holds {drawn} mutants"));
                }
            }
        } else if c.len() == 6 {
            let n: Vec<usize> = c[1..].iter().map(|x| number(x)).collect::<Result<_, _>>()?;
            if n[0] != n[1..].iter().sum::<usize>() {
                return Err(format!("{line}: mutants ≠ caught + timeout + missed + unviable"));
            }
            if c[0] == "total" {
                total = Some(n);
            } else {
                (0..5).for_each(|k| sum[k] += n[k]);
            }
        }
    }
    let total = total.ok_or("no total row: no run recorded")?;
    if total.to_vec() != sum.to_vec() {
        return Err(format!("the file rows add up to {sum:?}, the total says {total:?}"));
    }
    if decided != total[0] {
        return Err(format!("the runs decide {decided} mutants, the total is {}", total[0]));
    }
    let (caught, viable) = (total[1] + total[2], total[0] - total[4]);
    let (lo, hi) = (score_bound(caught, viable, false), score_bound(caught, viable, true));
    let share = format!(
        "**{caught} of {viable}, {:.1}%**, 95% Wilson interval **{:.1}–{:.1}%** (half-width {:.1} points)",
        100.0 * caught as f64 / viable as f64,
        100.0 * lo,
        100.0 * hi,
        50.0 * (hi - lo)
    );
    if !record.contains(&share) {
        return Err(format!("the record does not say {share}"));
    }
    let sample = format!(": **{} mutants**, drawn as ", total[0]);
    if !record.contains(&sample) {
        return Err(format!("the record does not say what its {} mutants are and how they were drawn", total[0]));
    }
    let survivors = record.lines().filter(|l| l.starts_with("| `") && cells(l).len() == 3).count();
    let unargued = record.lines().filter(|l| l.starts_with("- missed: `")).count();
    if survivors + unargued != total[3] {
        return Err(format!("{survivors} survivor rows and {unargued} unargued for {} missed", total[3]));
    }
    Ok(())
}
