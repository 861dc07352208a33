//! The bench scene's passes: WGSL with entry points and bindings, composing
//! the library (`wgsl/passes/*.wgsl`). The AGAA passes themselves (light,
//! merge, resolve) belong to `agaa-wgpu`, which composes them after the
//! constants it shares with them.
//!
//! A pass is not a library function: it reads textures and buffers and has
//! no registry entry. Its twin is a stage function in Rust (each file's
//! header says which), and a pass-level harness in `agaa-bench` diffs the
//! two on real targets.

use crate::{Composed, Module, compose};

/// A pass of the bench's scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Pass {
    /// `wgsl/passes/shadow_depth.wgsl`: the sun's shadow map.
    ShadowDepth,
    /// `wgsl/passes/gbuffer_fill.wgsl`: one jittered G-buffer layer.
    GbufferFill,
}

impl Pass {
    /// Every pass.
    pub const ALL: [Pass; 2] = [Pass::ShadowDepth, Pass::GbufferFill];

    /// Path of the source relative to the repository root.
    pub fn path(self) -> &'static str {
        match self {
            Pass::ShadowDepth => "wgsl/passes/shadow_depth.wgsl",
            Pass::GbufferFill => "wgsl/passes/gbuffer_fill.wgsl",
        }
    }

    /// The pass's own source, embedded at compile time.
    pub fn source(self) -> &'static str {
        match self {
            Pass::ShadowDepth => include_str!("../passes/shadow_depth.wgsl"),
            Pass::GbufferFill => include_str!("../passes/gbuffer_fill.wgsl"),
        }
    }

    /// The library modules the pass calls into.
    pub fn modules(self) -> &'static [Module] {
        match self {
            Pass::ShadowDepth => &[],
            Pass::GbufferFill => &[Module::Kaplanyan, Module::Toksvig, Module::Gbuffer],
        }
    }

    /// The library it needs, then the pass: one source for `wgpu`.
    pub fn composed(self) -> Composed {
        compose(self.modules()).with(self.path(), self.source())
    }
}
