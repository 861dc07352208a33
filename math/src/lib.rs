//! # agaa-math
//!
//! The shading math of Aggregate G-Buffer Anti-Aliasing (Crassin et al.,
//! I3D 2015 / TVCG 2016; Bavoil & Crassin, SIGGRAPH 2016) in f32 on glam,
//! with no GPU dependency. Every function listed in [`registry`] has a WGSL
//! twin of the same name and parameter order in `wgsl/`, and an f64
//! `reference` copy of the same formula (a crate-private `twin!` macro writes both from
//! one body) that the test bench measures every target against.
//!
//! Conventions (UE4's): `roughness` is perceptual R, `a = R²` is GGX α and
//! `a2 = α²`; filters widen α², never R.
//!
//! The f64 `reference` measures rounding, not correctness: it is the same
//! formula. Every mirrored function also has an independent oracle in
//! `math/tests/all/` (a closed form evaluated another way, a quadrature, an
//! identity across modules, an analytic surface; `oracles.rs` lists them
//! and checks the list against the [`registry`]), and mutation testing
//! measures whether they would notice a mistake: the result, and every
//! surviving mutant with its disposition, is `math/MUTANTS.md`, rendered
//! here as [`mutation_testing`].
//!
//! | module | what |
//! |---|---|
//! | [`brdf`] | Lambert, GGX, Smith, Schlick, UE4's standard shading model |
//! | [`toksvig`] | Toksvig's α² from averaged normals; normal mip chains |
//! | [`sggx`] | SGGX matrices, D and σ, accumulation, back to GGX |
//! | [`kaplanyan`] | curvature filtering from fine derivatives |
//! | [`cluster`] | the sample metric, the 2-aggregate assignment, the metadata |
//! | [`aggregate`] | per-aggregate averages and NDF |
//! | [`view`] | position rebuilt at the pixel centre |
//! | [`tonemap`] | Karis' tone map and the tone-mapped resolve |
//! | [`gbuffer`] | the G-buffer sample, byte-compatible with WGSL |
//! | [`guard`] | NaN-defined clamps and an orthonormal basis |

pub mod aggregate;
pub mod brdf;
pub mod cluster;
pub mod gbuffer;
pub mod guard;
pub mod kaplanyan;
pub mod registry;
pub mod sggx;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod toksvig;
pub mod tonemap;
mod twin;
pub mod view;

/// `math/MUTANTS.md`: cargo-mutants on this crate (documentation only).
#[doc = include_str!("../MUTANTS.md")]
pub mod mutation_testing {}

pub use aggregate::{Aggregate, NdfMode, PixelCentre};
pub use cluster::{ClusterParams, Clusters};
pub use gbuffer::GSample;
pub use sggx::Sggx;
