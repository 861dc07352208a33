//! What Rust and the passes' WGSL share, written once: the passes
//! (`frame.wgsl`, `light.wgsl` with its stages `light_cluster.wgsl` and
//! `light_aggregate.wgsl`, `resolve.wgsl`) declare none of these
//! constants; they are composed after a prelude this module writes from
//! the Rust constants, so the two cannot drift apart.

use crate::TILE;
use crate::lights::MAX_LIGHTS;
use crate::mode::Output;
use crate::variant::LightBinding;
use agaa_math::aggregate::NdfMode;
use agaa_math::stages::{MODEL_STANDARD, MODEL_UNLIT, MODEL_WRAPPED, WRAP};
use agaa_wgsl::{Composed, Module, compose};

/// Bit of [`GpuFrame`](crate::params::GpuFrame)'s flags: the resolve adds to the resolved image
/// instead of replacing it (`FRAME_ACCUMULATE`).
pub(crate) const FLAG_ACCUMULATE: u32 = 16;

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
const LIGHT_CLUSTER: (&str, &str) = ("wgsl/wgpu/src/light_cluster.wgsl", include_str!("light_cluster.wgsl"));
const LIGHT_AGGREGATE: (&str, &str) = ("wgsl/wgpu/src/light_aggregate.wgsl", include_str!("light_aggregate.wgsl"));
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
/// for wgpu, its lights bound as `binding`: the pass, then its stages'
/// files.
pub(crate) fn light(binding: LightBinding) -> Composed {
    composed(
        &[Module::Aggregate, Module::Light, Module::View, Module::Cluster, Module::Tonemap, Module::Gbuffer],
        &prelude(Some(binding)),
        LIGHT,
    )
    .with(LIGHT_CLUSTER.0, LIGHT_CLUSTER.1)
    .with(LIGHT_AGGREGATE.0, LIGHT_AGGREGATE.1)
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
pub fn pass_sources() -> [(&'static str, &'static str); 5] {
    [FRAME, LIGHT, LIGHT_CLUSTER, LIGHT_AGGREGATE, RESOLVE]
}

/// The lighting and resolve passes as composed for wgpu (the library, the
/// prelude, the frame's declarations, the pass), each named by its file:
/// what a cache of their results keys on, and what WGSL sees of the
/// constants.
#[cfg(feature = "diagnostics")]
pub fn composed_sources() -> [(&'static str, String); 2] {
    [(LIGHT.0, light(LightBinding::Uniform).source().to_string()), (RESOLVE.0, resolve().source().to_string())]
}

#[cfg(test)]
mod tests {
    use agaa_wgsl::naga::{self, Expression, Handle, ImageClass, ScalarKind, Statement, TypeInner};

    /// Where a function of `source` (outside the `agaa_gbuffer_` accessors)
    /// uses a texel it loaded from a G-buffer texture (a `u32` texture
    /// array) other than as an argument of an accessor: each use naga
    /// counts (its validator's reference counts) is matched against the
    /// accessor calls that take it.
    fn texel_reads_outside_accessors(source: &str) -> Vec<String> {
        let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
        let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{e:?}"));
        let is_accessor = |name: &Option<String>| name.as_deref().is_some_and(|n| n.starts_with("agaa_gbuffer_"));
        let is_gbuffer = |f: &naga::Function, image: Handle<Expression>| match f.expressions[image] {
            Expression::GlobalVariable(g) => matches!(
                module.types[module.global_variables[g].ty].inner,
                TypeInner::Image { arrayed: true, class: ImageClass::Sampled { kind: ScalarKind::Uint, .. }, .. }
            ),
            _ => false,
        };
        let functions = module.functions.iter().map(|(h, f)| (f, &info[h]));
        let entries = module.entry_points.iter().enumerate().map(|(i, e)| (&e.function, info.get_entry_point(i)));
        let mut problems = Vec::new();
        for (f, finfo) in functions.chain(entries).filter(|(f, _)| !is_accessor(&f.name)) {
            let mut uses = vec![0usize; f.expressions.len()];
            count_accessor_arguments(&module, &f.body, &mut uses);
            for (h, e) in f.expressions.iter() {
                if let Expression::ImageLoad { image, .. } = *e
                    && is_gbuffer(f, image)
                    && finfo[h].ref_count != uses[h.index()]
                {
                    let name = f.name.as_deref().unwrap_or("?");
                    problems.push(format!(
                        "{name}: a texel used {} times, {} of them as an accessor's argument",
                        finfo[h].ref_count,
                        uses[h.index()]
                    ));
                }
            }
        }
        problems
    }

    /// Adds 1 to `uses[e]` for each argument `e` of an `agaa_gbuffer_` call in `block`.
    fn count_accessor_arguments(module: &naga::Module, block: &naga::Block, uses: &mut [usize]) {
        for statement in block.iter() {
            match statement {
                Statement::Call { function, arguments, .. }
                    if module.functions[*function].name.as_deref().is_some_and(|n| n.starts_with("agaa_gbuffer_")) =>
                {
                    arguments.iter().for_each(|a| uses[a.index()] += 1);
                }
                Statement::Block(b) => count_accessor_arguments(module, b, uses),
                Statement::If { accept, reject, .. } => {
                    count_accessor_arguments(module, accept, uses);
                    count_accessor_arguments(module, reject, uses);
                }
                Statement::Loop { body, continuing, .. } => {
                    count_accessor_arguments(module, body, uses);
                    count_accessor_arguments(module, continuing, uses);
                }
                Statement::Switch { cases, .. } => {
                    cases.iter().for_each(|c| count_accessor_arguments(module, &c.body, uses))
                }
                _ => {}
            }
        }
    }

    #[test]
    fn the_passes_read_texels_only_through_the_accessors() {
        for (pass, composed) in [("light", super::light(super::LightBinding::Uniform)), ("resolve", super::resolve())] {
            let problems = texel_reads_outside_accessors(composed.source());
            assert!(problems.is_empty(), "{pass}: {problems:#?}");
        }
    }

    /// The check sees a field decoded by hand, from a load or from a
    /// texel bound by `let`, and passes a texel that only accessors read.
    #[test]
    fn a_texel_decoded_by_hand_is_found() {
        let source = "
            @group(0) @binding(0) var g0: texture_2d_array<u32>;
            @group(0) @binding(1) var<storage, read_write> out: array<f32>;
            fn agaa_gbuffer_depth(surface: vec4<u32>) -> f32 { return bitcast<f32>(surface.x); }
            fn by_accessor(xy: vec2<u32>) -> f32 {
                let t = textureLoad(g0, xy, 0, 0);
                return agaa_gbuffer_depth(t) + agaa_gbuffer_depth(textureLoad(g0, xy, 1, 0));
            }
            fn by_hand(xy: vec2<u32>) -> f32 { return bitcast<f32>(textureLoad(g0, xy, 0, 0).x); }
            fn half_by_hand(xy: vec2<u32>) -> f32 {
                let t = textureLoad(g0, xy, 0, 0);
                return agaa_gbuffer_depth(t) + f32(t.w);
            }
            @compute @workgroup_size(1)
            fn main(@builtin(global_invocation_id) id: vec3<u32>) {
                out[0] = by_accessor(id.xy) + by_hand(id.xy) + half_by_hand(id.xy);
            }
        ";
        let problems = texel_reads_outside_accessors(source);
        assert_eq!(problems.len(), 2, "{problems:#?}");
        assert!(problems[0].starts_with("by_hand: a texel used 1 times, 0 of them"), "{problems:#?}");
        assert!(problems[1].starts_with("half_by_hand: a texel used 2 times, 1 of them"), "{problems:#?}");
    }
}
