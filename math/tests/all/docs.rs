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

/// The mutation record in `math/MUTANTS.md` (written by `cargo run -p
/// agaa-math --example mutants_record`) adds up: every file's row sums to
/// its mutants, the rows to the total, the share to the counts, and there
/// is one survivor row per missed mutant.
#[test]
fn the_mutation_record_adds_up() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/MUTANTS.md")).unwrap();
    let begin = text.find("<!-- BEGIN mutants-record").expect("the record's begin marker");
    let end = text.find("<!-- END mutants-record -->").expect("the record's end marker");
    let record = &text[begin..end];
    let cells =
        |line: &str| -> Vec<String> { line.trim_matches('|').split(" | ").map(|c| c.trim().to_string()).collect() };
    let numbers = |c: &[String]| -> Vec<usize> { c[1..].iter().map(|x| x.parse().unwrap()).collect() };
    let mut sum = [0usize; 5];
    let mut total = None;
    for line in record.lines().filter(|l| l.starts_with("| `math/") || l.starts_with("| total |")) {
        let c = cells(line);
        if c.len() != 6 {
            continue; // a survivor row
        }
        let n = numbers(&c);
        assert_eq!(n[0], n[1..].iter().sum::<usize>(), "{line}: mutants = caught + timeout + missed + unviable");
        if c[0] == "total" {
            total = Some(n);
        } else {
            (0..5).for_each(|k| sum[k] += n[k]);
        }
    }
    let Some(total) = total else {
        assert!(!record.contains("| total |"), "unparsed record");
        return; // no run recorded yet
    };
    assert_eq!(total, sum, "the file rows add up to the total");
    let share = format!(
        "**{} of {}, {:.1}%**",
        total[1] + total[2],
        total[0] - total[4],
        100.0 * (total[1] + total[2]) as f64 / (total[0] - total[4]) as f64
    );
    assert!(record.contains(&share), "the record says {share}");
    let survivors = record.lines().filter(|l| l.starts_with("| `math/") && cells(l).len() == 3).count();
    let unargued = record.lines().filter(|l| l.starts_with("- missed: `")).count();
    assert_eq!(survivors + unargued, total[3], "one row per missed mutant");
}
