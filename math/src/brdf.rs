//! UE4's standard shading model: Lambert diffuse plus GGX specular.
//!
//! Conventions ([the crate's](crate#conventions)): `roughness` is perceptual R, `a = R²` is GGX α,
//! `a2 = α²`; every function that UE4 passes `a2` to takes `a2`. Dot products
//! are saturated to `[0, 1]` on entry (NaN maps to 0), the way UE4's callers
//! pass `saturate(dot(..))`.
//!
//! WGSL twin: `wgsl/brdf.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "brdf/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("brdf/formulas.rs");
