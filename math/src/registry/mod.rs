//! The one table of every mirrored function (libm's habit).
//!
//! Each [`Entry`] names a function that exists with the same parameter order
//! in Rust as `agaa_math::<module>::<name>` and in WGSL as `agaa_<name>` in
//! `wgsl/<module>.wgsl` (the WGSL library namespaces every name it defines:
//! functions `agaa_`, constants `AGAA_`, structs `Agaa`, see
//! [`WGSL_PREFIX`]), gives its parameters with their types and
//! domains, its output type, an f32 and an f64 evaluation over flat inputs,
//! the allowed error against f64 with its reason, and its hard cases. The
//! tests, the WGSL coverage check, the GPU harness, the benches and
//! `agaa-bench eval --list` all read this table.
//!
//! Flat values: every input and output is a row of f64. `f32` and `u32` take
//! one slot (a `u32` as its integer value), `vec2`/`vec3` two/three, a struct
//! its fields in order.

mod bound;
mod contract;
mod domain;
mod flat;
mod interval;
mod table;

pub use bound::{Basis, Bound, STALE_SHARE};
pub use contract::{BIT_DECODERS, CONTRACT_MAX, CONTRACT_MIN, contract_violation};
pub use domain::{Domain, SGGX_AXIS_MIN_Z, to_gpu_f32};
pub use interval::{Acceptance, Hull, ILL_CONDITIONED};

/// A WGSL-compatible parameter or result type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    /// `f32`
    F32,
    /// `u32`
    U32,
    /// `vec2<f32>`
    Vec2,
    /// `vec3<f32>`
    Vec3,
    /// `vec4<u32>` (a G-buffer texel)
    UVec4,
    /// A WGSL struct of the given name whose fields are all of these types.
    Struct(&'static str, &'static [(&'static str, Ty)]),
}

impl Ty {
    /// Number of flat scalar slots.
    pub const fn width(&self) -> usize {
        match self {
            Ty::F32 | Ty::U32 => 1,
            Ty::Vec2 => 2,
            Ty::Vec3 => 3,
            Ty::UVec4 => 4,
            Ty::Struct(_, fields) => {
                let mut n = 0;
                let mut i = 0;
                while i < fields.len() {
                    n += fields[i].1.width();
                    i += 1;
                }
                n
            }
        }
    }

    /// The WGSL spelling of the type.
    pub fn wgsl(&self) -> &'static str {
        match self {
            Ty::F32 => "f32",
            Ty::U32 => "u32",
            Ty::Vec2 => "vec2<f32>",
            Ty::Vec3 => "vec3<f32>",
            Ty::UVec4 => "vec4<u32>",
            Ty::Struct(name, _) => name,
        }
    }

    /// Names of the flat slots of a value called `name`: `n.x`, `s.diag.y`, ...
    pub fn slot_names(&self, name: &str) -> Vec<String> {
        match self {
            Ty::F32 | Ty::U32 => vec![name.to_string()],
            Ty::Vec2 => ["x", "y"].iter().map(|c| format!("{name}.{c}")).collect(),
            Ty::Vec3 => ["x", "y", "z"].iter().map(|c| format!("{name}.{c}")).collect(),
            Ty::UVec4 => ["x", "y", "z", "w"].iter().map(|c| format!("{name}.{c}")).collect(),
            Ty::Struct(_, fields) => fields.iter().flat_map(|(f, t)| t.slot_names(&format!("{name}.{f}"))).collect(),
        }
    }

    /// Whether each flat slot holds a `u32` (exact) rather than an `f32`.
    pub fn slot_is_u32(&self) -> Vec<bool> {
        match self {
            Ty::U32 => vec![true],
            Ty::UVec4 => vec![true; 4],
            Ty::Struct(_, fields) => fields.iter().flat_map(|(_, t)| t.slot_is_u32()).collect(),
            t => vec![false; t.width()],
        }
    }
}

/// `struct AgaaSggx { diag: vec3<f32>, off: vec3<f32> }`
pub const SGGX: Ty = Ty::Struct("AgaaSggx", &[("diag", Ty::Vec3), ("off", Ty::Vec3)]);
/// `struct AgaaGgxLobe { normal: vec3<f32>, a2_iso: f32 }`
pub const GGX_LOBE: Ty = Ty::Struct("AgaaGgxLobe", &[("normal", Ty::Vec3), ("a2_iso", Ty::F32)]);
/// `struct AgaaGgxAniso { normal: vec3<f32>, tangent: vec3<f32>, a2_t: f32, a2_b: f32 }`
pub const GGX_ANISO: Ty =
    Ty::Struct("AgaaGgxAniso", &[("normal", Ty::Vec3), ("tangent", Ty::Vec3), ("a2_t", Ty::F32), ("a2_b", Ty::F32)]);

/// `struct AgaaGSample` (64 bytes, `math/src/gbuffer.rs`).
pub const GSAMPLE: Ty = Ty::Struct(
    "AgaaGSample",
    &[
        ("normal", Ty::Vec3),
        ("depth", Ty::F32),
        ("base_color", Ty::Vec3),
        ("metallic", Ty::F32),
        ("emissive", Ty::Vec3),
        ("specular", Ty::F32),
        ("a2_widened", Ty::F32),
        ("shadow", Ty::F32),
        ("shading_model", Ty::U32),
        ("_pad", Ty::U32),
    ],
);

/// `struct AgaaGTexels { surface: vec4<u32>, material: vec4<u32> }`
pub const GTEXELS: Ty = Ty::Struct("AgaaGTexels", &[("surface", Ty::UVec4), ("material", Ty::UVec4)]);

/// A parameter of a mirrored function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// Name, the same in Rust and WGSL.
    pub name: &'static str,
    /// Type.
    pub ty: Ty,
    /// Where random cases come from.
    pub domain: Domain,
}

/// One mirrored function.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// Name, the same in Rust and WGSL.
    pub name: &'static str,
    /// Module: `agaa_math::<module>` and `wgsl/<module>.wgsl`.
    pub module: &'static str,
    /// Parameters in order.
    pub params: &'static [Param],
    /// Result type.
    pub output: Ty,
    /// The Rust f32 function over flat inputs (inputs rounded to f32). A row
    /// must hold [`Entry::input_width`] values (callers check; a short row
    /// panics, extra values are ignored).
    pub cpu: fn(&[f64]) -> Vec<f64>,
    /// The f64 reference: the same formula and guards in f64, of the row's
    /// values rounded to f32 (the inputs the f32 function sees; `u32`
    /// slots as they are).
    pub reference: fn(&[f64]) -> Vec<f64>,
    /// Allowed error against the reference.
    pub bound: Bound,
    /// Hard inputs, one flat row each (edges of the domain, degenerate cases).
    pub hard_cases: &'static [&'static [f64]],
}

/// Prefix of every WGSL function of the library: `agaa_math::brdf::d_ggx`
/// is `agaa_d_ggx` in `wgsl/brdf.wgsl`. Constants take `AGAA_` (`MIN_A2` is
/// `AGAA_MIN_A2`) and structs `Agaa` (`Sggx` is `AgaaSggx`), so the library
/// composes with a user's shader that defines `PI`, `pow5` or `Light`.
pub const WGSL_PREFIX: &str = "agaa_";

/// The WGSL name of the Rust constant `name`: `AGAA_` + `name`.
pub fn wgsl_constant_name(name: &str) -> String {
    format!("AGAA_{name}")
}

impl Entry {
    /// The WGSL function's name: [`WGSL_PREFIX`] + [`Entry::name`].
    pub fn wgsl_name(&self) -> String {
        format!("{WGSL_PREFIX}{}", self.name)
    }

    /// Number of flat input slots.
    pub fn input_width(&self) -> usize {
        self.params.iter().map(|p| p.ty.width()).sum()
    }

    /// Number of flat output slots.
    pub fn output_width(&self) -> usize {
        self.output.width()
    }

    /// Names of the flat input slots, e.g. `["a2", "n.x", "n.y", "n.z"]`.
    pub fn input_names(&self) -> Vec<String> {
        self.params.iter().flat_map(|p| p.ty.slot_names(p.name)).collect()
    }

    /// Names of the flat output slots (`out`, `out.x`, `out.diag.x`, ...).
    pub fn output_names(&self) -> Vec<String> {
        self.output.slot_names("out")
    }

    /// Appends one random input row to `out`. Parameters are drawn in
    /// order, and a domain may depend on the ones before it (a half vector
    /// near a normal, [`Domain::Lobe`]).
    pub fn sample(&self, u: &mut dyn FnMut() -> f64, out: &mut Vec<f64>) {
        let mut row = Vec::with_capacity(self.input_width());
        for p in self.params {
            p.domain.sample(p.ty, u, &mut row);
        }
        out.extend(row);
    }

    /// The sentence each registered function's doc ends with: the domain on
    /// which [`Entry::bound`] holds, e.g. ``The registry's error bound holds for `a2` in [1e-4, 1]
    /// (log-uniform), `n_dot_h` in [-0.05, 1].`` (`math/tests/all/docs.rs`
    /// checks that every function's doc has it.)
    pub fn domain_doc(&self) -> String {
        let parts: Vec<String> = self.params.iter().map(|p| p.domain.describe(p.name)).collect();
        format!("The registry's error bound holds for {}.", parts.join(", "))
    }

    /// Whether each flat input slot is a `u32`.
    pub fn input_is_u32(&self) -> Vec<bool> {
        self.params.iter().flat_map(|p| p.ty.slot_is_u32()).collect()
    }
}

/// Every named constant that has a WGSL twin (named by
/// [`wgsl_constant_name`]), with its f32 value; a test reads the WGSL
/// constants from naga's IR and compares bits.
pub const CONSTANTS: &[(&str, f32)] = &[
    ("PI", crate::twin::prelude32::PI),
    ("MIN_LEN2", crate::guard::MIN_LEN2),
    ("MIN_A2", crate::brdf::MIN_A2),
    ("MIN_VIS_DENOM", crate::brdf::MIN_VIS_DENOM),
    ("R11_MAX", crate::packing::R11_MAX),
    ("B10_MAX", crate::packing::B10_MAX),
    ("UFLOAT_MIN_NORMAL", crate::packing::UFLOAT_MIN_NORMAL),
    ("LIGHT_MIN_DIST2", crate::light::LIGHT_MIN_DIST2),
    ("N_DOT_V_BIAS", crate::brdf::N_DOT_V_BIAS),
    ("TOKSVIG_LENGTH_SLACK", crate::toksvig::TOKSVIG_LENGTH_SLACK),
    ("MIN_SGGX_DET", crate::sggx::MIN_SGGX_DET),
    ("MAX_SGGX_D_VIS", crate::sggx::MAX_SGGX_D_VIS),
    ("MIN_EIGEN_SCALE", crate::sggx::MIN_EIGEN_SCALE),
    ("EIGEN_DEGENERATE", crate::sggx::EIGEN_DEGENERATE),
    ("MIN_HPP_DOT", crate::kaplanyan::MIN_HPP_DOT),
    ("KAPLANYAN_MAX_FOOTPRINT", crate::kaplanyan::KAPLANYAN_MAX_FOOTPRINT),
    ("KAPLANYAN_BOOST", crate::kaplanyan::KAPLANYAN_BOOST),
    ("CLUSTER_DEPTH_TOL", crate::cluster::CLUSTER_DEPTH_TOL),
    ("CLUSTER_NORMAL_TOL", crate::cluster::CLUSTER_NORMAL_TOL),
    ("CLUSTER_INCOMPATIBLE", crate::cluster::CLUSTER_INCOMPATIBLE),
    ("MIN_CLUSTER_DEPTH", crate::cluster::MIN_CLUSTER_DEPTH),
    ("HDR_MAX", crate::tonemap::HDR_MAX),
    ("TONEMAP_T_MAX", crate::tonemap::TONEMAP_T_MAX),
];

/// Every mirrored function, in module order.
pub fn registry() -> &'static [Entry] {
    table::REGISTRY
}

/// The entry called `name`, if any.
pub fn find(name: &str) -> Option<&'static Entry> {
    table::REGISTRY.iter().find(|e| e.name == name)
}

/// The f32 spacing at `reference`: `2^(e − 23)` for its binade `e`; below
/// the smallest normal, the normal spacing 2⁻¹⁴⁹·2²³ = 2⁻¹²⁶·2⁻²³, because
/// subnormals are flushed on the GPU targets. The exponent comes from the
/// f64 bits, exactly.
pub fn ulp_of(reference: f64) -> f64 {
    let r = reference.abs().max(f32::MIN_POSITIVE as f64);
    let exponent = ((r.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    2f64.powi(exponent - 23)
}

/// Distance of `got` from `reference` in f32 ULPs at the reference
/// ([`ulp_of`]; fractional; 0 when equal, +∞ when either is NaN or
/// infinite unless both are the same infinity).
pub fn ulp_distance(got: f64, reference: f64) -> f64 {
    if got == reference {
        return 0.0;
    }
    if !got.is_finite() || !reference.is_finite() {
        return f64::INFINITY;
    }
    (got - reference).abs() / ulp_of(reference)
}
