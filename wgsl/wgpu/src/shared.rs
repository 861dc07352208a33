//! What Rust and the passes' WGSL share, written once: the passes
//! (`frame.wgsl`, `light.wgsl`, `resolve.wgsl`) declare none of these
//! constants; they are composed after a prelude this module writes from
//! the Rust constants, so the two cannot drift apart.

use crate::TILE;
use crate::lights::MAX_LIGHTS;
use crate::mode::Output;
use crate::params::FLAG_ACCUMULATE;
use crate::passes::LightBinding;
use agaa_math::aggregate::NdfMode;
use agaa_math::stages::{MODEL_STANDARD, MODEL_UNLIT, MODEL_WRAPPED, WRAP};
use agaa_wgsl::{Composed, Module, compose};

/// The lighting pass's `NDF` override for `ndf`.
pub(crate) const fn ndf_id(ndf: NdfMode) -> u32 {
    match ndf {
        NdfMode::None => 0,
        NdfMode::Toksvig => 1,
        NdfMode::Sggx => 2,
        NdfMode::SggxAniso => 3,
    }
}

/// The lighting pass's `OUTPUT` override for `output`.
pub(crate) const fn output_id(output: Output) -> u32 {
    match output {
        Output::Samples => 0,
        Output::Aggregates => 1,
        Output::Resolved => 2,
    }
}

/// The constants Rust and the passes share, as the prelude declares them:
/// WGSL name, type and value.
pub fn constants() -> Vec<(&'static str, &'static str, String)> {
    let u = |v: u32| format!("{v}u");
    vec![
        ("TILE", "u32", u(TILE)),
        ("FRAME_MAX_LIGHTS", "u32", u(MAX_LIGHTS as u32)),
        ("FRAME_ACCUMULATE", "u32", u(FLAG_ACCUMULATE)),
        ("MODEL_STANDARD", "u32", u(MODEL_STANDARD)),
        ("MODEL_WRAPPED", "u32", u(MODEL_WRAPPED)),
        ("MODEL_UNLIT", "u32", u(MODEL_UNLIT)),
        // Debug prints the shortest decimal that reads back as the same f32.
        ("WRAP", "f32", format!("{WRAP:?}")),
        ("NDF_NONE", "u32", u(ndf_id(NdfMode::None))),
        ("NDF_TOKSVIG", "u32", u(ndf_id(NdfMode::Toksvig))),
        ("NDF_SGGX", "u32", u(ndf_id(NdfMode::Sggx))),
        ("NDF_SGGX_ANISO", "u32", u(ndf_id(NdfMode::SggxAniso))),
        ("OUTPUT_SAMPLES", "u32", u(output_id(Output::Samples))),
        ("OUTPUT_AGGREGATES", "u32", u(output_id(Output::Aggregates))),
        ("OUTPUT_RESOLVED", "u32", u(output_id(Output::Resolved))),
    ]
}

/// Where the prelude is reported in a shader error.
const PRELUDE: &str = "agaa-wgpu constants (wgsl/wgpu/src/shared.rs)";
const FRAME: (&str, &str) = ("wgsl/wgpu/src/frame.wgsl", include_str!("frame.wgsl"));
const LIGHT: (&str, &str) = ("wgsl/wgpu/src/light.wgsl", include_str!("light.wgsl"));
const RESOLVE: (&str, &str) = ("wgsl/wgpu/src/resolve.wgsl", include_str!("resolve.wgsl"));

/// The prelude: every constant, then the lighting pass's binding of the
/// lights (`binding`; `None` for the passes that do not bind them).
pub(crate) fn prelude(binding: Option<LightBinding>) -> String {
    let mut out = String::from("// Written by agaa-wgpu from its Rust constants (wgsl/wgpu/src/shared.rs).\n");
    for (name, ty, value) in constants() {
        out.push_str(&format!("const {name}: {ty} = {value};\n"));
    }
    let space = match binding {
        None => return out,
        Some(LightBinding::Uniform) => "uniform",
        #[cfg(feature = "diagnostics")]
        Some(LightBinding::Storage) => "storage, read",
    };
    out.push_str(&format!("@group(0) @binding(1) var<{space}> lights: Lights;\n"));
    out
}

/// The lighting pass (clustering, aggregation, lighting, merge) composed
/// for wgpu, its lights bound as `binding`.
pub(crate) fn light(binding: LightBinding) -> Composed {
    composed(
        &[Module::Aggregate, Module::Light, Module::View, Module::Cluster, Module::Tonemap, Module::Gbuffer],
        &prelude(Some(binding)),
        LIGHT,
    )
}

/// The merge and resolve passes composed for wgpu.
pub(crate) fn resolve() -> Composed {
    composed(&[Module::Cluster, Module::Packing, Module::Tonemap, Module::Gbuffer], &prelude(None), RESOLVE)
}

/// The library `modules`, the `prelude`, the frame's declarations, `pass`.
fn composed(modules: &[Module], prelude: &str, (path, source): (&str, &str)) -> Composed {
    compose(modules).with(PRELUDE, prelude).with(FRAME.0, FRAME.1).with(path, source)
}

/// Every pass's own files, path and source, as they are composed after
/// the prelude: for tools that hash or search them.
#[cfg(feature = "diagnostics")]
pub fn pass_sources() -> [(&'static str, &'static str); 3] {
    [FRAME, LIGHT, RESOLVE]
}

/// The lighting and resolve passes as composed for wgpu (the library, the
/// prelude, the frame's declarations, the pass), each named by its file:
/// what a cache of their results keys on, and what WGSL sees of the
/// constants.
#[cfg(feature = "diagnostics")]
pub fn composed_sources() -> [(&'static str, String); 2] {
    [(LIGHT.0, light(LightBinding::Uniform).source().to_string()), (RESOLVE.0, resolve().source().to_string())]
}
