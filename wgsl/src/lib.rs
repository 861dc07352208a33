//! # agaa-wgsl
//!
//! The WGSL twins of every `agaa-math` function, one `.wgsl` file per Rust
//! module with the same function names and parameter order, embedded at
//! compile time; their composition in dependency order; and naga validation
//! and translation to SPIR-V, GLSL, HLSL and MSL.
//!
//! The files have no `#import` lines: dependencies are declared here in
//! [`Module::deps`], and [`compose`] concatenates a module with everything it
//! needs, in dependency order, into one source ready for
//! `wgpu::ShaderSource::Wgsl`.
//!
//! ```
//! use agaa_wgsl::{Module, compose, validate};
//! let shading = compose(&[Module::Brdf]);
//! assert!(shading.source().contains("fn agaa_d_ggx("));
//! let (module, _info) = validate(&shading).expect("the library validates");
//! assert!(module.functions.iter().any(|(_, f)| f.name.as_deref() == Some("agaa_vis_smith")));
//! ```

mod compose;
pub mod dialect;
mod error;
pub mod imports;
mod translate;
pub mod wrapper;

pub use compose::{Composed, Module, compose, library};
pub use dialect::{Dialect, ExportError, export};
pub use error::ShaderError;
pub use imports::{Import, import_graph};
pub use translate::{Target, translate, validate, validate_source};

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
