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
//! so the direct [`sggx_d_adjugate`] has a relative error of ~ε/α⁴ (~0.1 at
//! α² = 10⁻³). [`sggx_d`] evaluates the same D in the eigen frame (the
//! principal axis, then the 2×2 tangent block, whose entries are the small
//! eigenvalues themselves), which is good to ~ε/α², what rounding S to f32
//! already costs; [`sggx_specular`] uses it. The eigen-solver's small
//! eigenvalues come from that block too, not from the trigonometric formula.
//!
//! WGSL twin: `wgsl/sggx.wgsl`.
//!
//! GPU layout: [`GgxLobe`] has WGSL's bytes itself. [`Sggx`] and
//! [`GgxAniso`] hold glam `Vec3`s (12 bytes, alignment 4), while WGSL aligns
//! a `vec3<f32>` to 16: their buffer forms are [`GpuSggx`] and
//! [`GpuGgxAniso`], with private padding, constructors and `From` both ways.

use crate::twin::prelude32 as precision;

#[path = "sggx/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("sggx/formulas.rs");

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// [`Sggx`] in WGSL's layout, for buffers: `struct AgaaSggx` in
/// `wgsl/sggx.wgsl`, 32 bytes, alignment 16, `diag` at 0 and `off` at 16.
///
/// `#[repr(C, align(16))]` + `Pod`; the padding after each `Vec3` is private
/// (build with [`GpuSggx::new`] or `From<Sggx>`).
#[repr(C, align(16))]
#[derive(Debug, Clone, Copy, PartialEq, Default, Pod, Zeroable)]
pub struct GpuSggx {
    /// Diagonal `(Sxx, Syy, Szz)`. Offset 0.
    pub diag: Vec3,
    _pad0: u32,
    /// Off-diagonal `(Sxy, Sxz, Syz)`. Offset 16.
    pub off: Vec3,
    _pad1: u32,
}

impl GpuSggx {
    /// The matrix with diagonal `diag` and off-diagonal `off`.
    pub const fn new(diag: Vec3, off: Vec3) -> GpuSggx {
        GpuSggx { diag, _pad0: 0, off, _pad1: 0 }
    }
}

impl From<Sggx> for GpuSggx {
    fn from(s: Sggx) -> GpuSggx {
        GpuSggx::new(s.diag, s.off)
    }
}

impl From<GpuSggx> for Sggx {
    fn from(s: GpuSggx) -> Sggx {
        Sggx { diag: s.diag, off: s.off }
    }
}

/// [`GgxAniso`] in WGSL's layout, for buffers: `struct AgaaGgxAniso` in
/// `wgsl/sggx.wgsl`, 48 bytes, alignment 16: `normal` at 0, `tangent` at 16,
/// `a2_t` at 28 (in `tangent`'s slot), `a2_b` at 32.
///
/// `#[repr(C, align(16))]` + `Pod`; padding private (build with
/// [`GpuGgxAniso::new`] or `From<GgxAniso>`).
#[repr(C, align(16))]
#[derive(Debug, Clone, Copy, PartialEq, Default, Pod, Zeroable)]
pub struct GpuGgxAniso {
    /// Unit mean normal. Offset 0.
    pub normal: Vec3,
    _pad0: u32,
    /// Unit tangent along which α² is `a2_t`. Offset 16.
    pub tangent: Vec3,
    /// α² along `tangent`. Offset 28.
    pub a2_t: f32,
    /// α² along `normal × tangent`. Offset 32.
    pub a2_b: f32,
    _pad1: [u32; 3],
}

impl GpuGgxAniso {
    /// The lobe of `normal`, `tangent`, `a2_t` and `a2_b`.
    pub const fn new(normal: Vec3, tangent: Vec3, a2_t: f32, a2_b: f32) -> GpuGgxAniso {
        GpuGgxAniso { normal, _pad0: 0, tangent, a2_t, a2_b, _pad1: [0; 3] }
    }
}

impl From<GgxAniso> for GpuGgxAniso {
    fn from(l: GgxAniso) -> GpuGgxAniso {
        GpuGgxAniso::new(l.normal, l.tangent, l.a2_t, l.a2_b)
    }
}

impl From<GpuGgxAniso> for GgxAniso {
    fn from(l: GpuGgxAniso) -> GgxAniso {
        GgxAniso { normal: l.normal, tangent: l.tangent, a2_t: l.a2_t, a2_b: l.a2_b }
    }
}
