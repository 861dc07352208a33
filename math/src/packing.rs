//! Compact encodings of what the pipeline stores: octahedral unit vectors
//! (the G-buffer's normal) and R11G11B10F colors (the seed's lit colors).
//!
//! Both are exact functions of their f32 input (the f64 `reference` rounds
//! to f32 first), so their mirror bound is 0 ULP: the WGSL twin must produce
//! the same bits.
//!
//! WGSL twin: `wgsl/packing.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "packing/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("packing/formulas.rs");
