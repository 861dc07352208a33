//! Punctual lights: UE4's inverse-square falloff with a radius window.
//!
//! WGSL twin: `wgsl/light.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "light/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("light/formulas.rs");
