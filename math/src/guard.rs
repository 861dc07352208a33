//! Clamps and bases that give every finite or non-finite input a defined value.
//!
//! `f32::max` returns the other operand when one is NaN, so `x.max(lo).min(hi)`
//! maps NaN to `lo`, −∞ to `lo` and +∞ to `hi`: the documented behaviour of
//! every clamped parameter in this crate. WGSL's `clamp`/`saturate` agree on
//! finite inputs (the only ones WGSL defines), so the twins use the builtins.
//!
//! WGSL twin: `wgsl/guard.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "guard/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("guard/formulas.rs");
