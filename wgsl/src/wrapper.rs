//! Compute wrappers generated from a function's naga signature.
//!
//! A wrapper reads each case's arguments from a flat `array<u32>` (f32 and
//! u32 slots as raw bits, vectors and structs as their components in order),
//! calls the function once per invocation and writes the result's
//! components to a flat `array<u32>`. The harness and the translation tests
//! both use it, so adding a function to the library needs no host code.

use naga::{Handle, Module, Scalar, ScalarKind, Type, TypeInner, VectorSize};

/// Workgroup size of every wrapper.
pub const WORKGROUP_SIZE: u32 = 64;
/// Entry point name of every wrapper.
pub const ENTRY_POINT: &str = "agaa_main";

/// A type the wrapper can pass: `f32`, `u32`, `vec2/3/4<f32|u32>` and structs of them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SlotTy {
    /// `f32`, `u32` (`true` for u32).
    Scalar(bool),
    /// `vecN<f32|u32>`.
    Vector(usize, bool),
    /// A named struct and its members.
    Struct(String, Vec<(String, SlotTy)>),
}

impl SlotTy {
    /// WGSL spelling.
    pub fn wgsl(&self) -> String {
        let s = |u: bool| if u { "u32" } else { "f32" };
        match self {
            SlotTy::Scalar(u) => s(*u).to_string(),
            SlotTy::Vector(n, u) => format!("vec{n}<{}>", s(*u)),
            SlotTy::Struct(name, _) => name.clone(),
        }
    }

    /// Flat slots: `(accessor suffix, is_u32)`, e.g. `(".diag.x", false)`.
    pub fn slots(&self) -> Vec<(String, bool)> {
        match self {
            SlotTy::Scalar(u) => vec![(String::new(), *u)],
            SlotTy::Vector(n, u) => ["x", "y", "z", "w"][..*n].iter().map(|c| (format!(".{c}"), *u)).collect(),
            SlotTy::Struct(_, members) => members
                .iter()
                .flat_map(|(m, t)| t.slots().into_iter().map(move |(p, u)| (format!(".{m}{p}"), u)))
                .collect(),
        }
    }

    /// Number of flat slots.
    pub fn width(&self) -> usize {
        self.slots().len()
    }
}

/// A library function's signature as naga sees it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Signature {
    /// Function name.
    pub name: String,
    /// Parameters: name and type.
    pub params: Vec<(String, SlotTy)>,
    /// Result type (`None` for a function without one).
    pub result: Option<SlotTy>,
}

fn scalar_is_u32(s: Scalar, what: &str) -> Result<bool, String> {
    match (s.kind, s.width) {
        (ScalarKind::Float, 4) => Ok(false),
        (ScalarKind::Uint, 4) => Ok(true),
        _ => Err(format!("{what}: scalar {s:?} is not f32 or u32")),
    }
}

/// The passable type of a naga type, or why it is not passable.
pub fn slot_ty(module: &Module, ty: Handle<Type>) -> Result<SlotTy, String> {
    let t = &module.types[ty];
    let what = t.name.clone().unwrap_or_else(|| format!("{:?}", t.inner));
    match &t.inner {
        TypeInner::Scalar(s) => Ok(SlotTy::Scalar(scalar_is_u32(*s, &what)?)),
        TypeInner::Vector { size, scalar } => {
            let n = match size {
                VectorSize::Bi => 2,
                VectorSize::Tri => 3,
                VectorSize::Quad => 4,
            };
            Ok(SlotTy::Vector(n, scalar_is_u32(*scalar, &what)?))
        }
        TypeInner::Struct { members, .. } => {
            let mut out = Vec::new();
            for m in members {
                let name = m.name.clone().ok_or_else(|| format!("{what}: unnamed member"))?;
                out.push((name, slot_ty(module, m.ty)?));
            }
            Ok(SlotTy::Struct(t.name.clone().unwrap_or_default(), out))
        }
        other => Err(format!("{what}: type {other:?} cannot be passed through the harness")),
    }
}

/// The signature of the library function `name`.
pub fn signature(module: &Module, name: &str) -> Result<Signature, String> {
    let (_, f) = module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some(name))
        .ok_or_else(|| format!("no WGSL function `{name}` in the library"))?;
    let mut params = Vec::new();
    for a in &f.arguments {
        let pname = a.name.clone().unwrap_or_default();
        params.push((pname.clone(), slot_ty(module, a.ty).map_err(|e| format!("{name}({pname}): {e}"))?));
    }
    let result = match &f.result {
        Some(r) => Some(slot_ty(module, r.ty).map_err(|e| format!("{name} -> {e}"))?),
        None => None,
    };
    Ok(Signature { name: name.to_string(), params, result })
}

/// A generated compute wrapper around one function.
#[derive(Debug, Clone)]
pub struct Wrapper {
    /// WGSL to append after the library.
    pub source: String,
    /// Flat input slots per case.
    pub input_width: usize,
    /// Flat output slots per case.
    pub output_width: usize,
    /// The function's signature.
    pub signature: Signature,
}

fn construct(ty: &SlotTy, next: &mut usize) -> String {
    let read = |k: usize, u: bool| {
        if u { format!("agaa_in[base + {k}u]") } else { format!("bitcast<f32>(agaa_in[base + {k}u])") }
    };
    match ty {
        SlotTy::Scalar(u) => {
            *next += 1;
            read(*next - 1, *u)
        }
        SlotTy::Vector(n, u) => {
            let parts: Vec<String> = (0..*n).map(|i| read(*next + i, *u)).collect();
            *next += n;
            format!("{}({})", ty.wgsl(), parts.join(", "))
        }
        SlotTy::Struct(name, members) => {
            let parts: Vec<String> = members.iter().map(|(_, t)| construct(t, next)).collect();
            format!("{name}({})", parts.join(", "))
        }
    }
}

/// Builds the compute wrapper of the library function `name`.
///
/// Bindings: 0 the inputs (`array<u32>`), 1 the outputs (`array<u32>`),
/// 2 a `vec4<u32>` uniform whose `x` is the case count. Invocation `i`
/// handles case `i = gid.x + gid.y · (num_workgroups.x · WORKGROUP_SIZE)`.
pub fn compute_wrapper(module: &Module, name: &str) -> Result<Wrapper, String> {
    let sig = signature(module, name)?;
    let result = sig.result.clone().ok_or_else(|| format!("`{name}` returns nothing to compare"))?;
    let mut next = 0;
    let args: Vec<String> = sig.params.iter().map(|(_, t)| construct(t, &mut next)).collect();
    let input_width = next;
    let writes: String = result
        .slots()
        .iter()
        .enumerate()
        .map(|(k, (path, u))| {
            let v = format!("r{path}");
            let v = if *u { v } else { format!("bitcast<u32>({v})") };
            format!("    agaa_out[out_base + {k}u] = {v};\n")
        })
        .collect();
    let output_width = result.width();
    let source = format!(
        "@group(0) @binding(0) var<storage, read> agaa_in: array<u32>;\n\
         @group(0) @binding(1) var<storage, read_write> agaa_out: array<u32>;\n\
         @group(0) @binding(2) var<uniform> agaa_count: vec4<u32>;\n\
         \n\
         @compute @workgroup_size({WORKGROUP_SIZE})\n\
         fn {ENTRY_POINT}(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {{\n\
         \x20   let i = gid.x + gid.y * groups.x * {WORKGROUP_SIZE}u;\n\
         \x20   if i >= agaa_count.x {{\n\
         \x20       return;\n\
         \x20   }}\n\
         \x20   let base = i * {input_width}u;\n\
         \x20   let out_base = i * {output_width}u;\n\
         \x20   let r = {name}({args});\n\
         {writes}}}\n",
        args = args.join(", "),
    );
    Ok(Wrapper { source, input_width, output_width, signature: sig })
}
