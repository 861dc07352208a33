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
//! α², in a rotated frame) cancels in f32 when it is computed from the
//! entries: its absolute error is a few ε·|S|³ while its value is about α⁴,
//! so the direct [`sggx_d_adjugate`] has a relative error of ~ε/α⁴ (10% at
//! α² = 10⁻³). [`sggx_d`] evaluates the same D in the eigen frame (the
//! principal axis, then the 2×2 tangent block, whose entries are the small
//! eigenvalues themselves), which is good to ~ε/α², what rounding S to f32
//! already costs; [`sggx_specular`] uses it. The eigen-solver's small
//! eigenvalues come from that block too, not from the trigonometric formula.
//!
//! WGSL twin: `wgsl/sggx.wgsl`.

use crate::twin::prelude32 as precision;

#[path = "sggx/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("sggx/formulas.rs");
