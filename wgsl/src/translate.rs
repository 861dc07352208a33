//! Translation of a validated module to SPIR-V, GLSL, HLSL and MSL with
//! naga's backends (feature `translate`).
//!
//! [`translate`] returns the backend's real output: SPIR-V as words, the
//! others as text. The language version is part of the [`Target`]; the
//! [`Options`] choose the entry point (or none: the whole library) and the
//! backend slot of each `@group(g) @binding(b)` resource.
//!
//! | target | versions | bindings | library only (`entry_point: None`) |
//! |---|---|---|---|
//! | [`Target::SpirV`] | SPIR-V `(1, 0)` … `(1, 6)` | descriptor set = group, binding = binding; `Options::bindings` is not used | yes: every function (named), no `OpEntryPoint`, the `Linkage` capability: input for a SPIR-V linker; neither Vulkan nor naga's SPIR-V front end loads it |
//! | [`Target::Glsl`] | `Version::Embedded { version: 310.., .. }` or `Version::Desktop(430..)` (compute needs ES 3.1 / GL 4.3) | `layout(binding = slot)`; without a slot, one counter per kind (uniform blocks, storage blocks, textures, images, samplers) in (group, binding) order | no: GLSL is written for one entry point, and [`translate`] says so |
//! | [`Target::Hlsl`] | shader model 5.0 … 6.x | `register(<class><slot>, space<group>)` (naga omits `space0`); without a slot, register = binding | yes: every function, no entry point |
//! | [`Target::Msl`] | MSL `(1, 0)` … `(2, 4)`, declared in the output (`// language: metal2.0`) | `[[buffer(slot)]]`, `[[texture(slot)]]`, `[[sampler(slot)]]`; without a slot, one counter per kind in (group, binding) order, never naga's placeholder bindings | yes: every function, no entry point |

use crate::ShaderError;
use naga::back;
use naga::valid::ModuleInfo;
use naga::{AddressSpace, ImageClass, ResourceBinding, ShaderStage, TypeInner};
use std::collections::BTreeMap;

pub use naga::back::glsl::Version as GlslVersion;
pub use naga::back::hlsl::ShaderModel;

/// A naga backend and the language version it writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// SPIR-V of version `(major, minor)` (Vulkan).
    SpirV {
        /// SPIR-V version.
        version: (u8, u8),
    },
    /// GLSL (GL, GLES).
    Glsl {
        /// GLSL version.
        version: GlslVersion,
    },
    /// HLSL (D3D12).
    Hlsl {
        /// HLSL shader model.
        shader_model: ShaderModel,
    },
    /// Metal Shading Language of version `(major, minor)`.
    Msl {
        /// MSL version.
        version: (u8, u8),
    },
}

impl Target {
    /// SPIR-V 1.0, what every Vulkan 1.0 device takes.
    pub const SPIRV: Target = Target::SpirV { version: (1, 0) };
    /// GLSL ES 3.10, the first GLSL ES with compute shaders.
    pub const GLSL: Target = Target::Glsl { version: GlslVersion::Embedded { version: 310, is_webgl: false } };
    /// HLSL shader model 5.1 (D3D12's minimum).
    pub const HLSL: Target = Target::Hlsl { shader_model: ShaderModel::V5_1 };
    /// MSL 2.0 (macOS 10.13, iOS 11).
    pub const MSL: Target = Target::Msl { version: (2, 0) };
    /// Every backend at its default version.
    pub const ALL: [Target; 4] = [Target::SPIRV, Target::GLSL, Target::HLSL, Target::MSL];

    /// The backend's name.
    pub fn name(self) -> &'static str {
        match self {
            Target::SpirV { .. } => "spv",
            Target::Glsl { .. } => "glsl",
            Target::Hlsl { .. } => "hlsl",
            Target::Msl { .. } => "msl",
        }
    }

    /// Whether the backend can translate a module without an entry point.
    pub fn supports_library(self) -> bool {
        !matches!(self, Target::Glsl { .. })
    }
}

/// What to translate, and where resources go.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Options {
    /// The entry point to write, or `None` for every entry point the module
    /// has; a module without entry points is then translated as a library
    /// (every function kept) where the target allows it
    /// ([`Target::supports_library`]).
    pub entry_point: Option<String>,
    /// The backend slot of a `@group(g) @binding(b)` resource: the MSL
    /// buffer/texture/sampler index, the HLSL register (its space is the
    /// group), the GLSL binding point. Resources not listed get a slot as the
    /// module documentation says.
    pub bindings: BTreeMap<ResourceBinding, u32>,
}

impl Options {
    /// Options for the one entry point `name`.
    pub fn entry_point(name: &str) -> Options {
        Options { entry_point: Some(name.to_string()), ..Options::default() }
    }

    /// Puts the resource at `(group, binding)` in backend slot `slot`.
    pub fn bind(mut self, group: u32, binding: u32, slot: u32) -> Options {
        self.bindings.insert(ResourceBinding { group, binding }, slot);
        self
    }
}

/// A backend's output.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Output {
    /// SPIR-V words, ready for `wgpu::ShaderSource::SpirV` or a file.
    SpirV(Vec<u32>),
    /// GLSL, HLSL or MSL source.
    Text(String),
}

impl Output {
    /// The text, for GLSL, HLSL and MSL.
    pub fn text(&self) -> Option<&str> {
        match self {
            Output::Text(t) => Some(t),
            Output::SpirV(_) => None,
        }
    }

    /// The words, for SPIR-V.
    pub fn words(&self) -> Option<&[u32]> {
        match self {
            Output::SpirV(w) => Some(w),
            Output::Text(_) => None,
        }
    }

    /// The output as bytes: SPIR-V little-endian, text as UTF-8.
    pub fn to_bytes(&self) -> Vec<u8> {
        match self {
            Output::SpirV(w) => w.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Output::Text(t) => t.as_bytes().to_vec(),
        }
    }
}

/// Kinds of bound resource, each with its own slot numbering where the
/// backend numbers them separately.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    Uniform,
    Storage,
    Texture,
    StorageImage,
    Sampler,
}

/// Every bound global of the module with its kind, in (group, binding) order.
fn resources(module: &naga::Module) -> Vec<(ResourceBinding, Kind)> {
    let mut out: Vec<(ResourceBinding, Kind)> = module
        .global_variables
        .iter()
        .filter_map(|(_, g)| {
            let rb = g.binding?;
            let kind = match g.space {
                AddressSpace::Uniform => Kind::Uniform,
                AddressSpace::Storage { .. } => Kind::Storage,
                _ => match module.types[g.ty].inner {
                    TypeInner::Sampler { .. } => Kind::Sampler,
                    TypeInner::Image { class: ImageClass::Storage { .. }, .. } => Kind::StorageImage,
                    _ => Kind::Texture,
                },
            };
            Some((rb, kind))
        })
        .collect();
    out.sort();
    out
}

/// The slot of every resource: the caller's, else the next free one of its
/// kind (`per_kind`), counted in (group, binding) order.
fn slots(module: &naga::Module, options: &Options, per_kind: impl Fn(Kind) -> u8) -> Vec<(ResourceBinding, Kind, u32)> {
    let res = resources(module);
    let mut used: BTreeMap<u8, std::collections::BTreeSet<u32>> = BTreeMap::new();
    for (rb, kind) in &res {
        if let Some(&slot) = options.bindings.get(rb) {
            used.entry(per_kind(*kind)).or_default().insert(slot);
        }
    }
    res.into_iter()
        .map(|(rb, kind)| {
            let slot = options.bindings.get(&rb).copied().unwrap_or_else(|| {
                let taken = used.entry(per_kind(kind)).or_default();
                let free = (0..).find(|s| !taken.contains(s)).unwrap_or(0);
                taken.insert(free);
                free
            });
            (rb, kind, slot)
        })
        .collect()
}

fn entry_point_names(module: &naga::Module, options: &Options) -> Vec<String> {
    match &options.entry_point {
        Some(name) => vec![name.clone()],
        None => module.entry_points.iter().map(|e| e.name.clone()).collect(),
    }
}

/// Translates a validated module for `target`.
///
/// Fails when the entry point is missing, when a library (no entry point)
/// is asked of GLSL, or when naga's backend fails (an unsupported feature
/// for the version); the error's `stage` is the target's name.
pub fn translate(
    module: &naga::Module,
    info: &ModuleInfo,
    target: Target,
    options: &Options,
) -> Result<Output, ShaderError> {
    let fail = |e: String| ShaderError { stage: target.name(), path: None, line: 0, column: 0, message: e };
    let stage_of = |name: &str| -> Result<ShaderStage, ShaderError> {
        module
            .entry_points
            .iter()
            .find(|e| e.name == name)
            .map(|e| e.stage)
            .ok_or_else(|| fail(format!("no entry point `{name}` in the module")))
    };
    let slot_u8 = |s: u32| u8::try_from(s).map_err(|_| fail(format!("slot {s} does not fit the backend's 0..=255")));
    match target {
        Target::SpirV { version } => {
            let pipeline = match &options.entry_point {
                Some(name) => {
                    Some(back::spv::PipelineOptions { shader_stage: stage_of(name)?, entry_point: name.clone() })
                }
                None => None,
            };
            let opts = back::spv::Options {
                lang_version: version,
                flags: back::spv::WriterFlags::ADJUST_COORDINATE_SPACE
                    | back::spv::WriterFlags::LABEL_VARYINGS
                    | back::spv::WriterFlags::CLAMP_FRAG_DEPTH
                    | back::spv::WriterFlags::DEBUG,
                ..Default::default()
            };
            let words =
                back::spv::write_vec(module, info, &opts, pipeline.as_ref()).map_err(|e| fail(e.to_string()))?;
            Ok(Output::SpirV(words))
        }
        Target::Glsl { version } => {
            let name = match &options.entry_point {
                Some(n) => n.clone(),
                None => match module.entry_points.as_slice() {
                    [only] => only.name.clone(),
                    [] => return Err(fail("GLSL cannot be written without an entry point: naga's GLSL backend writes one entry point and what it calls; use SPIR-V, HLSL or MSL for a library".into())),
                    _ => return Err(fail("GLSL is written for one entry point: name it in Options::entry_point".into())),
                },
            };
            let pipeline =
                back::glsl::PipelineOptions { shader_stage: stage_of(&name)?, entry_point: name, multiview: None };
            let mut binding_map = back::glsl::BindingMap::default();
            for (rb, _, slot) in slots(module, options, |k| k as u8) {
                binding_map.insert(rb, slot_u8(slot)?);
            }
            let opts = back::glsl::Options { version, binding_map, ..Default::default() };
            let mut out = String::new();
            let mut w = back::glsl::Writer::new(&mut out, module, info, &opts, &pipeline, Default::default())
                .map_err(|e| fail(e.to_string()))?;
            w.write().map_err(|e| fail(e.to_string()))?;
            Ok(Output::Text(out))
        }
        Target::Hlsl { shader_model } => {
            let entry_point = match &options.entry_point {
                Some(name) => Some((stage_of(name)?, name.clone())),
                None => None,
            };
            let mut binding_map = back::hlsl::BindingMap::default();
            for (rb, _) in resources(module) {
                let register = options.bindings.get(&rb).copied().unwrap_or(rb.binding);
                let space = slot_u8(rb.group)?;
                binding_map.insert(rb, back::hlsl::BindTarget { space, register, ..Default::default() });
            }
            let opts =
                back::hlsl::Options { shader_model, binding_map, fake_missing_bindings: false, ..Default::default() };
            let pipeline = back::hlsl::PipelineOptions { entry_point };
            let mut out = String::new();
            back::hlsl::Writer::new(&mut out, &opts, &pipeline)
                .write(module, info, None)
                .map_err(|e| fail(e.to_string()))?;
            Ok(Output::Text(out))
        }
        Target::Msl { version } => {
            let entry_point = match &options.entry_point {
                Some(name) => Some((stage_of(name)?, name.clone())),
                None => None,
            };
            let mut resources = back::msl::EntryPointResources::default();
            let mut next_buffer = 0;
            for (rb, kind, slot) in slots(module, options, |k| match k {
                Kind::Uniform | Kind::Storage => 0,
                Kind::Texture | Kind::StorageImage => 1,
                Kind::Sampler => 2,
            }) {
                let s = slot_u8(slot)?;
                let mut t = back::msl::BindTarget::default();
                match kind {
                    Kind::Uniform | Kind::Storage => {
                        t.buffer = Some(s);
                        t.mutable = matches!(
                            module.global_variables.iter().find(|(_, g)| g.binding == Some(rb)).map(|(_, g)| g.space),
                            Some(AddressSpace::Storage { access }) if access.contains(naga::StorageAccess::STORE)
                        );
                        next_buffer = next_buffer.max(s as u32 + 1);
                    }
                    Kind::Texture | Kind::StorageImage => t.texture = Some(s),
                    Kind::Sampler => t.sampler = Some(back::msl::BindSamplerTarget::Resource(s)),
                }
                resources.resources.insert(rb, t);
            }
            // Runtime-sized arrays need their lengths in one more buffer.
            resources.sizes_buffer = Some(slot_u8(next_buffer)?);
            let per_entry_point_map =
                entry_point_names(module, options).into_iter().map(|n| (n, resources.clone())).collect();
            let opts = back::msl::Options {
                lang_version: version,
                per_entry_point_map,
                fake_missing_bindings: false,
                ..Default::default()
            };
            let pipeline = back::msl::PipelineOptions { entry_point, ..Default::default() };
            let (out, _) = back::msl::write_string(module, info, &opts, &pipeline).map_err(|e| fail(e.to_string()))?;
            Ok(Output::Text(out))
        }
    }
}
