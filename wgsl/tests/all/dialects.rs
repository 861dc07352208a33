//! One source, three consumers: every module composes under plain
//! concatenation, under naga_oil 0.23 and under WESL 0.4, and naga validates
//! each result with every item of the module and every constant bit-exact;
//! the import lists are the real graph (checked against the tokens of each
//! file, and a dropped import fails, naming the module), and `Module::deps`
//! agrees with them.

use agaa_math::registry::{CONSTANTS, wgsl_constant_name};
use agaa_wgsl::dialect::{PLAIN_FILE, files};
use agaa_wgsl::imports::definitions;
use agaa_wgsl::{Dialect, Module, export, import_graph, library, validate_source};
use naga::valid::{Capabilities, ValidationFlags, Validator};
use std::collections::{BTreeMap, BTreeSet};

fn naga_validate(what: &str, module: &naga::Module) -> Result<(), String> {
    Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(module)
        .map(|_| ())
        .map_err(|e| format!("{what}: naga validation: {e:?}"))
}

/// Every module's source in `d`, in `Module::ALL` order.
fn sources(d: Dialect) -> Vec<(Module, String)> {
    Module::ALL.into_iter().map(|m| (m, m.source_in(d).unwrap_or_else(|e| panic!("{e}")))).collect()
}

/// Composes module `m` under naga_oil, with `sources` registered as
/// composable modules in order and `m`'s own file as the root (so every
/// item of `m` is kept), and validates the result.
fn naga_oil_compose(sources: &[(Module, String)], m: Module) -> Result<naga::Module, String> {
    use naga_oil::compose::{ComposableModuleDescriptor, Composer, NagaModuleDescriptor};
    let mut composer = Composer::default();
    let mut root = None;
    for (dep, source) in sources {
        let file_path = dep.file_name(Dialect::NagaOil);
        if *dep == m {
            root = Some((source, file_path));
            break;
        }
        let added = composer.add_composable_module(ComposableModuleDescriptor {
            source,
            file_path: &file_path,
            ..Default::default()
        });
        if let Err(e) = added {
            return Err(e.emit_to_string(&composer));
        }
    }
    let (source, file_path) = root.ok_or_else(|| format!("{m:?} not among the sources"))?;
    let module = composer
        .make_naga_module(NagaModuleDescriptor { source, file_path: &file_path, ..Default::default() })
        .map_err(|e| e.emit_to_string(&composer))?;
    naga_validate(&file_path, &module)?;
    Ok(module)
}

fn wesl_path(m: Module) -> wesl::ModulePath {
    format!("package::{}", m.name()).parse().expect("a module path")
}

/// Compiles module `m` as a WESL root (every declaration of it kept) with
/// `sources` as the package, and validates the WGSL it produces with naga.
fn wesl_compose(sources: &[(Module, String)], m: Module) -> Result<naga::Module, String> {
    let mut resolver = wesl::VirtualResolver::new();
    for (dep, source) in sources {
        resolver.add_module(wesl_path(*dep), source.clone().into());
    }
    let mut compiler = wesl::Wesl::new("").set_custom_resolver(resolver);
    compiler.set_options(wesl::CompileOptions { keep_root: true, ..Default::default() });
    let wgsl = compiler.compile(&wesl_path(m)).map_err(|e| e.to_string())?.to_string();
    let module = naga::front::wgsl::parse_str(&wgsl)
        .map_err(|e| format!("{}: naga on WESL's output: {}", m.name(), e.emit_to_string(&wgsl)))?;
    naga_validate(m.name(), &module)?;
    Ok(module)
}

/// The module composed under `d` with `sources`.
fn compose_in(d: Dialect, sources: &[(Module, String)], m: Module) -> Result<naga::Module, String> {
    match d {
        Dialect::Plain => {
            agaa_wgsl::validate(&agaa_wgsl::compose(&[m])).map(|(module, _)| module).map_err(|e| e.to_string())
        }
        Dialect::NagaOil => naga_oil_compose(sources, m),
        Dialect::Wesl => wesl_compose(sources, m),
    }
}

/// Names of the functions, constants and named types of a naga module.
fn ir_names(module: &naga::Module) -> BTreeSet<String> {
    let f = module.functions.iter().filter_map(|(_, f)| f.name.clone());
    let c = module.constants.iter().filter_map(|(_, c)| c.name.clone());
    let t = module.types.iter().filter_map(|(_, t)| t.name.clone());
    f.chain(c).chain(t).collect()
}

/// Each constant of `module` that is a named f32 literal.
fn f32_constants(module: &naga::Module) -> BTreeMap<String, f32> {
    let mut out = BTreeMap::new();
    for (_, c) in module.constants.iter() {
        if let (Some(name), naga::Expression::Literal(naga::Literal::F32(v))) =
            (&c.name, &module.global_expressions[c.init])
        {
            out.insert(name.clone(), *v);
        }
    }
    out
}

#[test]
fn every_module_composes_in_every_dialect_with_all_its_items() {
    let defs = definitions().unwrap_or_else(|e| panic!("{e}"));
    let mut problems = Vec::new();
    for d in Dialect::ALL {
        let sources = sources(d);
        for m in Module::ALL {
            match compose_in(d, &sources, m) {
                Ok(module) => {
                    let names = ir_names(&module);
                    for missing in defs[&m].iter().filter(|n| !names.contains(*n)) {
                        problems.push(format!("{d}: {}: `{missing}` is not in the composed module", m.name()));
                    }
                }
                Err(e) => problems.push(format!("{d}: {}: {e}", m.name())),
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn constants_are_bit_exact_in_every_dialect() {
    // A parser that reads a literal differently (WESL 0.4 reads the exponent
    // of `0x1p-63` in base 16) changes a guard without any other error.
    let mut problems = Vec::new();
    for d in Dialect::ALL {
        let sources = sources(d);
        let mut seen = BTreeSet::new();
        for m in Module::ALL {
            let module = compose_in(d, &sources, m).unwrap_or_else(|e| panic!("{d}: {e}"));
            let consts = f32_constants(&module);
            for (name, value) in CONSTANTS {
                let wgsl = wgsl_constant_name(name);
                if let Some(v) = consts.get(&wgsl) {
                    seen.insert(wgsl.clone());
                    if v.to_bits() != value.to_bits() {
                        problems.push(format!(
                            "{d}: {}: {wgsl} is {v:e} ({:#010x}), Rust's is {value:e} ({:#010x})",
                            m.name(),
                            v.to_bits(),
                            value.to_bits()
                        ));
                    }
                }
            }
        }
        for (name, _) in CONSTANTS {
            if !seen.contains(&wgsl_constant_name(name)) {
                problems.push(format!("{d}: {} is in no composed module", wgsl_constant_name(name)));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Identifiers of a WGSL source, comments stripped.
fn identifiers(source: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in source.lines() {
        let code = line.split("//").next().unwrap_or("");
        for word in code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
            if word.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_') {
                out.insert(word.to_string());
            }
        }
    }
    out
}

#[test]
fn imports_are_the_other_modules_names_each_file_spells() {
    // An oracle independent of naga: the identifiers in each file that
    // another file defines (the library's names are unique by their prefix).
    let defs = definitions().unwrap_or_else(|e| panic!("{e}"));
    let graph = import_graph().unwrap_or_else(|e| panic!("{e}"));
    let mut problems = Vec::new();
    for m in Module::ALL {
        let words = identifiers(m.source());
        let mut expected: BTreeSet<(Module, String)> = BTreeSet::new();
        for other in Module::ALL.into_iter().filter(|o| *o != m) {
            for name in defs[&other].iter().filter(|n| words.contains(*n)) {
                expected.insert((other, name.clone()));
            }
        }
        let derived: BTreeSet<(Module, String)> =
            graph[&m].iter().flat_map(|i| i.names.iter().map(move |n| (i.from, n.clone()))).collect();
        for (from, name) in expected.difference(&derived) {
            problems.push(format!("{}: spells `{name}` of {} but does not import it", m.name(), from.name()));
        }
        for (from, name) in derived.difference(&expected) {
            problems.push(format!("{}: imports `{name}` of {} but never spells it", m.name(), from.name()));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn declared_deps_are_the_derived_ones() {
    let graph = import_graph().unwrap_or_else(|e| panic!("{e}"));
    let mut problems = Vec::new();
    for m in Module::ALL {
        let derived: Vec<Module> = graph[&m].iter().map(|i| i.from).collect();
        if m.deps() != derived.as_slice() {
            problems.push(format!("{}: Module::deps() says {:?}, the IR says {derived:?}", m.name(), m.deps()));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// `source` with `name` dropped from its import of `from` (the line goes
/// when its list empties).
fn drop_import(d: Dialect, source: &str, from: Module, name: &str) -> String {
    let prefix = match d {
        Dialect::NagaOil => format!("#import {}::{{", from.naga_oil_path()),
        _ => format!("import super::{}::{{", from.name()),
    };
    let mut out = String::new();
    for line in source.lines() {
        match line.strip_prefix(&prefix) {
            Some(rest) => {
                let close = rest.find('}').expect("a closed import list");
                let names: Vec<&str> = rest[..close].split(", ").filter(|n| *n != name).collect();
                assert!(names.len() < rest[..close].split(", ").count(), "{name} not in `{line}`");
                if !names.is_empty() {
                    out.push_str(&format!("{prefix}{}{}\n", names.join(", "), &rest[close..]));
                }
            }
            None => {
                out.push_str(line);
                out.push('\n');
            }
        }
    }
    out
}

#[test]
fn a_dropped_import_fails_and_names_the_module() {
    let graph = import_graph().unwrap_or_else(|e| panic!("{e}"));
    let mut problems = Vec::new();
    let mut mutants = 0;
    for d in [Dialect::NagaOil, Dialect::Wesl] {
        let good = sources(d);
        for m in Module::ALL {
            for import in &graph[&m] {
                for name in &import.names {
                    let mut mutated = good.clone();
                    let slot = mutated.iter_mut().find(|(x, _)| *x == m).expect("every module");
                    slot.1 = drop_import(d, &slot.1, import.from, name);
                    mutants += 1;
                    // naga_oil's message names the file; WESL 0.4 passes an
                    // unresolved name through, and naga's message on its
                    // output names the identifier only (so the helper adds
                    // the module).
                    let file = m.file_name(d);
                    match compose_in(d, &mutated, m) {
                        Ok(_) => problems.push(format!("{d}: {} composes without importing `{name}`", m.name())),
                        Err(e) if !e.contains(name.as_str()) => problems
                            .push(format!("{d}: {} without `{name}`: the error does not name it:\n{e}", m.name())),
                        Err(e) if d == Dialect::NagaOil && !e.contains(&file) => problems
                            .push(format!("{d}: {} without `{name}`: the error does not name {file}:\n{e}", m.name())),
                        Err(e) if !e.contains(m.name()) => problems
                            .push(format!("{d}: {} without `{name}`: the error does not name it:\n{e}", m.name())),
                        Err(_) => {}
                    }
                }
            }
        }
    }
    assert!(mutants >= 40, "only {mutants} mutants");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn export_writes_the_files_it_lists() {
    for d in Dialect::ALL {
        let dir = std::env::temp_dir().join(format!("agaa-export-{}-{}", d.name(), std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let written = export(d, &dir).unwrap_or_else(|e| panic!("{d}: {e}"));
        let expected = files(d).unwrap();
        assert_eq!(written.len(), expected.len(), "{d}");
        for (path, (name, text)) in written.iter().zip(&expected) {
            assert_eq!(path, &dir.join(name));
            assert_eq!(&std::fs::read_to_string(path).unwrap(), text, "{}", path.display());
        }
        let listed: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(listed.len(), expected.len(), "{d}: no temporary files left: {listed:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn the_plain_export_is_the_library_and_validates() {
    let plain = files(Dialect::Plain).unwrap();
    assert_eq!(plain.len(), 1);
    assert_eq!(plain[0].0, PLAIN_FILE);
    assert!(plain[0].1.ends_with(library().source()));
    validate_source(PLAIN_FILE, &plain[0].1).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn export_into_a_file_fails_with_its_path() {
    let file = std::env::temp_dir().join(format!("agaa-export-file-{}", std::process::id()));
    std::fs::write(&file, "not a directory").unwrap();
    let err = export(Dialect::Wesl, &file).unwrap_err();
    assert!(err.to_string().contains(&file.display().to_string()), "{err}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "not a directory");
    std::fs::remove_file(&file).unwrap();
}
