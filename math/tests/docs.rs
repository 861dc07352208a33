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
