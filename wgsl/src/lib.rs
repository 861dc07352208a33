//! # agaa-wgsl
//!
//! The WGSL twins of every `agaa-math` function, one `.wgsl` file per Rust
//! module with the same function names and parameter order, embedded at
//! compile time; their composition in dependency order; the same files as
//! naga_oil composable modules and WESL modules; naga validation; and
//! (feature `translate`) translation to SPIR-V, GLSL, HLSL and MSL.
//!
//! ```
//! use agaa_wgsl::{Module, compose, validate};
//! let shading = compose(&[Module::Brdf]);
//! assert!(shading.source().contains("fn agaa_d_ggx("));
//! let (module, _info) = validate(&shading).expect("the library validates");
//! assert!(module.functions.iter().any(|(_, f)| f.name.as_deref() == Some("agaa_vis_smith")));
//! ```
//!
//! ## Names
//!
//! The library namespaces every name it defines, mechanically from the Rust
//! name, so that it composes with a renderer's own shader by plain
//! concatenation: a user's `PI`, `pow5`, `saturate_` or `struct Light` never
//! collides (a test composes exactly such a pass).
//!
//! | Rust (`agaa-math`) | WGSL |
//! |---|---|
//! | function `agaa_math::brdf::d_ggx` | `fn agaa_d_ggx` in `brdf.wgsl` |
//! | constant `agaa_math::brdf::MIN_A2` | `const AGAA_MIN_A2` |
//! | struct `agaa_math::sggx::Sggx` | `struct AgaaSggx` (members as in Rust) |
//!
//! Parameter names and order are the Rust function's. No struct member ends
//! in a digit (naga_oil rejects such names), and every f32 constant is a
//! decimal literal equal to the f32 (WESL 0.4 misreads hex-float exponents).
//!
//! ## Three ways to consume it
//!
//! | [`Dialect`] | how | entry |
//! |---|---|---|
//! | plain WGSL | [`compose`] a module with its dependencies, append your pass, give it to `wgpu::ShaderSource::Wgsl` | [`compose`], [`library`] |
//! | naga_oil 0.23 | register [`Module::source_in`]`(Dialect::NagaOil)` of each module in [`Module::ALL`] order; `#import agaa::brdf::{agaa_d_ggx}` | [`dialect`] |
//! | WESL 0.4 | put the `.wesl` files in your package (any directory); `import package::brdf::agaa_d_ggx;` | [`dialect`] |
//!
//! [`export`] (and `agaa-bench wgsl --dialect … --out DIR`) writes each form
//! to a directory. The import lines come from naga's IR ([`imports`]): which
//! names of which module each file spells.
//!
//! ## Modules
//!
//! | module | what |
//! |---|---|
//! | [`Module`], [`compose`], [`library`], [`Composed`] | the sources and their concatenation, with file-and-line mapping |
//! | [`dialect`] | the naga_oil and WESL forms, [`export`] |
//! | [`imports`] | each module's imports, derived from naga's IR |
//! | [`validate`], [`validate_source`] | naga validation with errors located in the library's files |
//! | `translate` | SPIR-V words and GLSL/HLSL/MSL text, versions and binding slots (feature `translate`) |
//! | `wrapper` | compute wrappers generated from a function's signature (feature `harness`) |
//!
//! ## Features
//!
//! | feature | adds | naga features it enables |
//! |---|---|---|
//! | (none, the default) | sources, [`compose`], [`dialect`], [`imports`], [`validate`] | `wgsl-in` |
//! | `translate` | `translate` | `spv-out`, `glsl-out`, `hlsl-out`, `msl-out` |
//! | `harness` | `wrapper` | |
//!
//! [`naga`] is re-exported, so a renderer that reads the validated module
//! uses the same naga as this crate.
//!
//! ## Layout of the shared structs
//!
//! `AgaaGSample`, `AgaaGgxLobe`, `AgaaSggx` and `AgaaGgxAniso` have the
//! byte layout of `agaa_math::gbuffer::GSample`, `agaa_math::sggx::GgxLobe`,
//! `agaa_math::sggx::GpuSggx` and `agaa_math::sggx::GpuGgxAniso`
//! (`#[repr(C, align(16))]` + `Pod`); `tests/all/layout.rs` compares them field
//! by field with naga's layout.

#![cfg_attr(docsrs, feature(doc_cfg))]

pub use naga;

mod compose;
pub mod dialect;
mod error;
pub mod imports;
#[cfg(feature = "translate")]
#[cfg_attr(docsrs, doc(cfg(feature = "translate")))]
pub mod translate;
mod validate;
#[cfg(feature = "harness")]
#[cfg_attr(docsrs, doc(cfg(feature = "harness")))]
pub mod wrapper;

pub use compose::{Composed, Module, compose, library};
pub use dialect::{Dialect, ExportError, export};
pub use error::ShaderError;
pub use imports::{Import, import_graph};
#[cfg(feature = "translate")]
#[cfg_attr(docsrs, doc(cfg(feature = "translate")))]
pub use translate::{Options, Output, Target, translate};
pub use validate::{validate, validate_source};

/// Names of the library functions marked `// @private` (helpers of the
/// twins that are not in the mirror registry), in source order.
pub fn private_helpers() -> Vec<&'static str> {
    let mut names = Vec::new();
    for m in Module::ALL {
        let mut marked = false;
        for line in m.source().lines() {
            let line = line.trim();
            if line == "// @private" {
                marked = true;
            } else if let Some(rest) = line.strip_prefix("fn ") {
                if marked {
                    names.push(rest.split('(').next().unwrap_or(rest).trim());
                }
                marked = false;
            } else if !line.starts_with("//") {
                marked = false;
            }
        }
    }
    names
}
