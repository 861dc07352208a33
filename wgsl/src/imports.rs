//! Which names of which module each module uses, read from naga's IR.
//!
//! The library is parsed once, whole, in dependency order; every function,
//! constant and struct is attributed to the file its span lies in. A
//! module's imports are the names it refers to that another file defines:
//! functions it calls, constants it reads, structs it names in a signature,
//! a local, a constructor or a member of its own structs. Calls are direct
//! only: `toksvig` uses `agaa_clamp_a2` from `brdf` and imports nothing from
//! `guard`, although `agaa_clamp_a2` does. The naga_oil and WESL forms of
//! the library ([`crate::Dialect`]) write these lists as their import lines,
//! and a test checks [`Module::deps`] against them.

use crate::{Composed, Module, ShaderError, library};
use naga::{Block, Expression, Handle, Statement, Type, TypeInner};
use std::collections::{BTreeMap, BTreeSet};

/// The names one module uses from another, in the order that module
/// defines them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Import {
    /// The module that defines the names.
    pub from: Module,
    /// Function, constant and struct names, as spelled in WGSL.
    pub names: Vec<String>,
}

/// A library item: what kind, and where its definition starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Item {
    Function(Handle<naga::Function>),
    Constant(Handle<naga::Constant>),
    Type(Handle<Type>),
}

/// The IR of the whole library with every item attributed to its module.
struct Attributed {
    ir: naga::Module,
    /// owner module and byte offset of each named item
    owner: BTreeMap<Item, (Module, u32)>,
}

fn parse_error(c: &Composed, e: naga::front::wgsl::ParseError) -> ShaderError {
    let labels = e.labels().map(|(s, l)| (s, l.to_string())).collect();
    crate::validate::located(c, "parse", e.message().to_string(), labels)
}

fn attribute() -> Result<Attributed, ShaderError> {
    let c = library();
    let ir = naga::front::wgsl::parse_str(c.source()).map_err(|e| parse_error(&c, e))?;
    let src = c.source();
    let at = |span: naga::Span| -> Option<(Module, u32)> {
        if !span.is_defined() {
            return None;
        }
        let l = span.location(src);
        let (path, _) = c.locate(l.line_number as usize);
        Module::ALL.into_iter().find(|m| m.path() == path).map(|m| (m, l.offset))
    };
    let mut owner = BTreeMap::new();
    for (h, _) in ir.functions.iter() {
        if let Some(o) = at(ir.functions.get_span(h)) {
            owner.insert(Item::Function(h), o);
        }
    }
    for (h, _) in ir.constants.iter() {
        if let Some(o) = at(ir.constants.get_span(h)) {
            owner.insert(Item::Constant(h), o);
        }
    }
    for (h, t) in ir.types.iter() {
        if let Some(o) = at(ir.types.get_span(h)).filter(|_| t.name.is_some()) {
            owner.insert(Item::Type(h), o);
        }
    }
    Ok(Attributed { ir, owner })
}

/// Named types a type refers to: itself if named, the base of an array.
fn type_items(ir: &naga::Module, ty: Handle<Type>, out: &mut BTreeSet<Item>) {
    let t = &ir.types[ty];
    if t.name.is_some() {
        out.insert(Item::Type(ty));
    }
    match t.inner {
        TypeInner::Array { base, .. } | TypeInner::BindingArray { base, .. } | TypeInner::Pointer { base, .. } => {
            type_items(ir, base, out)
        }
        _ => {}
    }
}

fn block_calls(block: &Block, out: &mut BTreeSet<Item>) {
    for s in block.iter() {
        match s {
            Statement::Call { function, .. } => {
                out.insert(Item::Function(*function));
            }
            Statement::Block(b) => block_calls(b, out),
            Statement::If { accept, reject, .. } => {
                block_calls(accept, out);
                block_calls(reject, out);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|c| block_calls(&c.body, out)),
            Statement::Loop { body, continuing, .. } => {
                block_calls(body, out);
                block_calls(continuing, out);
            }
            _ => {}
        }
    }
}

/// Every item that `item`'s definition names directly.
fn uses(ir: &naga::Module, item: Item) -> BTreeSet<Item> {
    let mut out = BTreeSet::new();
    match item {
        Item::Function(h) => {
            let f = &ir.functions[h];
            f.arguments.iter().for_each(|a| type_items(ir, a.ty, &mut out));
            if let Some(r) = &f.result {
                type_items(ir, r.ty, &mut out);
            }
            f.local_variables.iter().for_each(|(_, v)| type_items(ir, v.ty, &mut out));
            // The whole arena, not only the expressions the statements reach:
            // naga folds `1.0 / AGAA_PI` to a literal but keeps the constant's
            // own expression, and the source still names it.
            for (_, e) in f.expressions.iter() {
                match *e {
                    Expression::Constant(c) => {
                        out.insert(Item::Constant(c));
                    }
                    Expression::Compose { ty, .. } | Expression::ZeroValue(ty) => type_items(ir, ty, &mut out),
                    Expression::CallResult(callee) => {
                        out.insert(Item::Function(callee));
                    }
                    _ => {}
                }
            }
            block_calls(&f.body, &mut out);
        }
        Item::Constant(h) => type_items(ir, ir.constants[h].ty, &mut out),
        Item::Type(h) => {
            if let TypeInner::Struct { members, .. } = &ir.types[h].inner {
                members.iter().for_each(|m| type_items(ir, m.ty, &mut out));
            }
            out.remove(&item);
        }
    }
    out
}

fn item_name(ir: &naga::Module, item: Item) -> String {
    let name = match item {
        Item::Function(h) => ir.functions[h].name.clone(),
        Item::Constant(h) => ir.constants[h].name.clone(),
        Item::Type(h) => ir.types[h].name.clone(),
    };
    name.unwrap_or_default()
}

/// The direct imports of every module, each list in [`Module::ALL`] order.
pub fn import_graph() -> Result<BTreeMap<Module, Vec<Import>>, ShaderError> {
    let a = attribute()?;
    let mut graph: BTreeMap<Module, BTreeMap<Module, BTreeSet<(u32, String)>>> = BTreeMap::new();
    for (&item, &(owner, _)) in &a.owner {
        let entry = graph.entry(owner).or_default();
        for used in uses(&a.ir, item) {
            match a.owner.get(&used) {
                Some(&(from, offset)) if from != owner => {
                    entry.entry(from).or_default().insert((offset, item_name(&a.ir, used)));
                }
                _ => {}
            }
        }
    }
    Ok(Module::ALL
        .into_iter()
        .map(|m| {
            let mut by_module = graph.remove(&m).unwrap_or_default();
            let imports = Module::ALL
                .into_iter()
                .filter_map(|from| {
                    let names = by_module.remove(&from)?;
                    Some(Import { from, names: names.into_iter().map(|(_, n)| n).collect() })
                })
                .collect();
            (m, imports)
        })
        .collect())
}

/// The names each module defines (functions, constants, structs), in source order.
pub fn definitions() -> Result<BTreeMap<Module, Vec<String>>, ShaderError> {
    let a = attribute()?;
    let mut defs: BTreeMap<Module, BTreeSet<(u32, String)>> = BTreeMap::new();
    for (&item, &(owner, offset)) in &a.owner {
        defs.entry(owner).or_default().insert((offset, item_name(&a.ir, item)));
    }
    Ok(Module::ALL
        .into_iter()
        .map(|m| (m, defs.remove(&m).unwrap_or_default().into_iter().map(|(_, n)| n).collect()))
        .collect())
}

impl Module {
    /// This module's direct imports, derived from naga's IR of the library
    /// (see [`import_graph`]).
    pub fn imports(self) -> Result<Vec<Import>, ShaderError> {
        Ok(import_graph()?.remove(&self).unwrap_or_default())
    }
}
