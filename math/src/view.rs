//! View-space position rebuilt at the pixel centre from a view depth.
//!
//! AGAA averages view depth per aggregate and rebuilds the position at the
//! pixel centre (the seed: "much faster ... no visible artifacts"), instead of
//! averaging world positions. View space looks down −Z (right-handed, like
//! glam's `perspective_rh`); `ndc` is in `[−1, 1]²` with +Y up.
//!
//! WGSL twin: `wgsl/view.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "view/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("view/formulas.rs");
