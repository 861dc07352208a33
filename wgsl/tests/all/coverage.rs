//! The mirror, both ways: every registry entry has a WGSL function of the
//! same name, parameter names, parameter types and result; every WGSL
//! function is in the registry or marked `// @private`; every named
//! constant has the same bits on both sides.

use agaa_math::registry::{CONSTANTS, Ty, registry, wgsl_constant_name};
use agaa_wgsl::wrapper::{SlotTy, signature};
use agaa_wgsl::{Module, library, private_helpers, validate};

fn expected(ty: Ty) -> SlotTy {
    match ty {
        Ty::F32 => SlotTy::Scalar(false),
        Ty::U32 => SlotTy::Scalar(true),
        Ty::Vec2 => SlotTy::Vector(2, false),
        Ty::Vec3 => SlotTy::Vector(3, false),
        Ty::UVec4 => SlotTy::Vector(4, true),
        Ty::Struct(name, fields) => {
            SlotTy::Struct(name.to_string(), fields.iter().map(|(f, t)| (f.to_string(), expected(*t))).collect())
        }
    }
}

#[test]
fn every_registry_entry_has_its_wgsl_twin() {
    let (module, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let mut problems = Vec::new();
    for e in registry() {
        let sig = match signature(&module, &e.wgsl_name()) {
            Ok(s) => s,
            Err(why) => {
                problems.push(format!("{} ({}): {why}", e.name, e.module));
                continue;
            }
        };
        if Module::from_name(e.module).is_none_or(|m| !m.source().contains(&format!("fn {}(", e.wgsl_name()))) {
            problems.push(format!("{}: not defined in wgsl/{}.wgsl", e.name, e.module));
        }
        if sig.params.len() != e.params.len() {
            problems.push(format!(
                "{}: {} parameters in WGSL, {} in the registry",
                e.name,
                sig.params.len(),
                e.params.len()
            ));
        }
        for (i, (p, (wname, wty))) in e.params.iter().zip(&sig.params).enumerate() {
            if p.name != wname {
                problems.push(format!("{}: parameter {i} is `{}` in the registry, `{wname}` in WGSL", e.name, p.name));
            }
            if expected(p.ty) != *wty {
                problems.push(format!(
                    "{}: parameter `{}` is {} in the registry, {} in WGSL",
                    e.name,
                    p.name,
                    p.ty.wgsl(),
                    wty.wgsl()
                ));
            }
        }
        if sig.result.as_ref() != Some(&expected(e.output)) {
            let got = sig.result.as_ref().map_or("nothing".into(), |t| t.wgsl());
            problems.push(format!("{}: returns {} in the registry, {got} in WGSL", e.name, e.output.wgsl()));
        }
    }
    assert!(problems.is_empty(), "mirror drift:\n{}", problems.join("\n"));
}

#[test]
fn every_wgsl_function_is_registered_or_private() {
    let (module, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let private = private_helpers();
    let mut problems = Vec::new();
    for name in module.functions.iter().filter_map(|(_, f)| f.name.clone()) {
        let registered = registry().iter().any(|e| e.wgsl_name() == name);
        let is_private = private.contains(&name.as_str());
        match (registered, is_private) {
            (false, false) => {
                problems.push(format!("{name}: in WGSL but not in the registry (add it, or mark it `// @private`)"))
            }
            (true, true) => problems.push(format!("{name}: in the registry but marked `// @private`")),
            _ => {}
        }
    }
    for p in &private {
        if !module.functions.iter().any(|(_, f)| f.name.as_deref() == Some(p)) {
            problems.push(format!("{p}: marked private but not a function"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn named_constants_agree_bit_for_bit() {
    let (module, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let mut wgsl = std::collections::BTreeMap::new();
    for (_, c) in module.constants.iter() {
        let name = c.name.clone().unwrap_or_default();
        match module.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::F32(v)) => {
                wgsl.insert(name, v);
            }
            ref other => panic!("constant {name} is not an f32 literal: {other:?}"),
        }
    }
    let mut problems = Vec::new();
    for (name, value) in CONSTANTS {
        let name = wgsl_constant_name(name);
        match wgsl.remove(&name) {
            Some(v) if v.to_bits() == value.to_bits() => {}
            Some(v) => problems.push(format!(
                "{name}: Rust {value:e} ({:#010x}), WGSL {v:e} ({:#010x})",
                value.to_bits(),
                v.to_bits()
            )),
            None => problems.push(format!("{name}: no WGSL constant")),
        }
    }
    for name in wgsl.keys() {
        problems.push(format!("{name}: WGSL constant missing from agaa_math::registry::CONSTANTS"));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
