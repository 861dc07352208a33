//! SGGX microflake distributions: the anisotropic NDF that aggregates add.
//!
//! An SGGX distribution is a symmetric positive semi-definite 3×3 matrix S
//! (Heitz et al. 2015, "The SGGX Microflake Distribution"). Surface-like
//! lobes `S = n nᵀ + α² (I − n nᵀ)` reproduce GGX exactly:
//! `D_SGGX(m) = D_GGX(n·m, α²)` and `σ(ω) = √(cos²θ + α² sin²θ)`. Unlike
//! normals, matrices add linearly, so an aggregate's NDF is the weighted mean
//! of its samples' matrices, and its eigen-decomposition gives back a mean
//! normal and (anisotropic) GGX roughness.
//!
//! Conditioning: the determinant of a nearly singular S (a smooth lobe, small
//! α², in a rotated frame) cancels in f32: its absolute error is a few ε·|S|³
//! while its value is about α⁴. The relative error of [`sggx_d`] therefore
//! grows like ε/α⁴ away from the axes; the registry states the domain on
//! which its bound holds, and [`sggx_to_ggx`] + `d_ggx` is the accurate route
//! for smooth lobes (its small eigenvalues come from a 2×2 block that does
//! not cancel).
//!
//! WGSL twin: `wgsl/sggx.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "sggx/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("sggx/formulas.rs");
