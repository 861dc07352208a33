//! The pipeline's passes: WGSL with entry points and bindings, composing
//! the library (`wgsl/passes/*.wgsl`).
//!
//! A pass is not a library function: it reads textures and buffers and has
//! no registry entry. Its twin is a stage function in Rust (each file's
//! header says which), and a pass-level harness in `agaa-bench` diffs the
//! two on real targets.

use crate::{Composed, Module, compose};

/// A pass of the AGAA pipeline.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Pass {
    /// `wgsl/passes/shadow_depth.wgsl`: the sun's shadow map.
    ShadowDepth,
    /// `wgsl/passes/gbuffer_fill.wgsl`: one jittered G-buffer layer.
    GbufferFill,
    /// `wgsl/passes/light.wgsl`: tiled clustering, aggregation and lighting
    /// (AGAA), or per-sample lighting (SSAA).
    Light,
    /// `wgsl/passes/resolve.wgsl`: merge, resolve, and both fused.
    Resolve,
}

impl Pass {
    /// Every pass.
    pub const ALL: [Pass; 4] = [Pass::ShadowDepth, Pass::GbufferFill, Pass::Light, Pass::Resolve];

    /// Path of the source relative to the repository root.
    pub fn path(self) -> &'static str {
        match self {
            Pass::ShadowDepth => "wgsl/passes/shadow_depth.wgsl",
            Pass::GbufferFill => "wgsl/passes/gbuffer_fill.wgsl",
            Pass::Light => "wgsl/passes/light.wgsl",
            Pass::Resolve => "wgsl/passes/resolve.wgsl",
        }
    }

    /// The pass's own source, embedded at compile time.
    pub fn source(self) -> &'static str {
        match self {
            Pass::ShadowDepth => include_str!("../passes/shadow_depth.wgsl"),
            Pass::GbufferFill => include_str!("../passes/gbuffer_fill.wgsl"),
            Pass::Light => include_str!("../passes/light.wgsl"),
            Pass::Resolve => include_str!("../passes/resolve.wgsl"),
        }
    }

    /// The library modules the pass calls into (the frame's declarations
    /// need `Gbuffer`).
    pub fn modules(self) -> &'static [Module] {
        match self {
            Pass::ShadowDepth => &[],
            Pass::GbufferFill => &[Module::Kaplanyan, Module::Toksvig, Module::Gbuffer],
            Pass::Light => {
                &[Module::Aggregate, Module::Light, Module::View, Module::Cluster, Module::Tonemap, Module::Gbuffer]
            }
            Pass::Resolve => &[Module::Cluster, Module::Packing, Module::Tonemap, Module::Gbuffer],
        }
    }

    /// Whether the pass reads the frame's shared declarations
    /// (`wgsl/passes/frame.wgsl`).
    pub fn uses_frame(self) -> bool {
        matches!(self, Pass::Light | Pass::Resolve)
    }

    /// The library it needs, the frame's declarations if it uses them, then
    /// the pass: one source for `wgpu`.
    pub fn composed(self) -> Composed {
        let c = compose(self.modules());
        let c = if self.uses_frame() { c.with(FRAME_PATH, FRAME_SOURCE) } else { c };
        c.with(self.path(), self.source())
    }
}

/// Path of the declarations the frame's passes share.
pub const FRAME_PATH: &str = "wgsl/passes/frame.wgsl";
/// Their source.
pub const FRAME_SOURCE: &str = include_str!("../passes/frame.wgsl");
