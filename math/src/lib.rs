//! # agaa-math
//!
//! The shading math of Aggregate G-Buffer Anti-Aliasing (Crassin et al.,
//! I3D 2015 / TVCG 2016; Bavoil & Crassin, SIGGRAPH 2016) in f32 on glam,
//! with no GPU dependency. Every mirrored function has a WGSL twin of the
//! same name and parameter order in the `agaa-wgsl` crate, and (feature
//! `reference`) an f64 copy of the same formula that the test bench measures
//! every target against.
//!
//! ## Modules
//!
//! | module | what | WGSL twin |
//! |---|---|---|
//! | [`brdf`] | Lambert, GGX, Smith, Schlick, UE4's standard shading model | `brdf.wgsl` |
//! | [`toksvig`] | Toksvig's α² from averaged normals; normal mip chains | `toksvig.wgsl` |
//! | [`sggx`] | SGGX matrices, D and σ, accumulation, back to GGX | `sggx.wgsl` |
//! | [`kaplanyan`] | curvature filtering from fine derivatives | `kaplanyan.wgsl` |
//! | [`cluster`] | the sample metric, the 2-aggregate assignment, the metadata | `cluster.wgsl` (the assignment: `passes/light.wgsl`) |
//! | [`aggregate`] | per-aggregate averages and NDF | `aggregate.wgsl` |
//! | [`view`] | position rebuilt at the pixel centre | `view.wgsl` |
//! | [`tonemap`] | Karis' tone map and the tone-mapped resolve | `tonemap.wgsl` |
//! | [`gbuffer`] | the G-buffer sample, byte-compatible with WGSL, and its texels | `gbuffer.wgsl` |
//! | [`material`] | a metallic-roughness material's sample: tangent-space normal, α², the sample | `material.wgsl` |
//! | [`packing`] | octahedral normals, R11G11B10F colors, unorm and f16 written out | `packing.wgsl` |
//! | [`light`] | point-light falloff | `light.wgsl` |
//! | [`stages`] | the passes' twins over one pixel: aggregate, shade, resolve | the AGAA passes in `wgsl/wgpu/src/` |
//! | [`guard`] | NaN-defined clamps and an orthonormal basis | `guard.wgsl` |
//! | `registry` | the mirror's table: domains, bounds, hard cases (feature `registry`) | |
//! | `strategies` | proptest strategies (feature `proptest`) | |
//!
//! Each module's f64 copy is `<module>::reference` (feature `reference`).
//!
//! ## Features
//!
//! | feature | adds | for |
//! |---|---|---|
//! | (none, the default) | the f32 functions and the GPU-layout types | a renderer |
//! | `reference` | `<module>::reference`: every formula in f64 | accuracy measurements |
//! | `registry` | `registry` (implies `reference`) | the test bench, `agaa-bench eval --list` |
//! | `proptest` | `strategies` (with `registry`, also `registry_row`) | a renderer's own property tests |
//!
//! [`glam`] and [`bytemuck`] are re-exported, so a renderer uses the same
//! versions as this crate without pinning them.
//!
//! ## Conventions
//!
//! UE4's, so the seed's listings read directly:
//! - `roughness` is perceptual roughness R; `a = R²` is GGX α; `a2 = α²`.
//!   Functions to which UE4's code passes `a2` take `a2`.
//! - Unit vectors are `glam::Vec3` in Rust and `vec3<f32>` in WGSL.
//! - Filters that widen a lobe add variance to α² (slope space), never to R:
//!   filtering R under-filters exactly the smooth surfaces that alias. Where
//!   a listing adds to R, the doc comment says so and applies it on α.
//! - Every function returns a defined, finite value for every finite input
//!   in its domain; each clamp or epsilon is a named constant with its
//!   derivation. Each registered function's doc ends with the domain on
//!   which the registry's error bound holds (a test checks it against the
//!   registry).
//!
//! ## GPU layout
//!
//! Every struct that crosses to a shader is `#[repr(C)]` + [`bytemuck::Pod`]
//! with WGSL's layout: [`GSample`] and [`sggx::GgxLobe`] themselves,
//! [`Sggx`] and [`sggx::GgxAniso`] through their `Gpu*` twins
//! ([`sggx::GpuSggx`], [`sggx::GpuGgxAniso`], `From` both ways), because a
//! WGSL `vec3<f32>` is 16-aligned and glam's `Vec3` is not. `agaa-wgsl`'s
//! layout test compares each with naga's layout of the WGSL struct.
//!
//! ## Oracles and mutation testing
//!
//! The f64 `reference` measures rounding, not correctness: it is the same
//! formula. Every mirrored function also has an independent oracle in
//! `math/tests/all/` (a closed form evaluated another way, a quadrature, an
//! identity across modules, an analytic surface; `oracles.rs` lists them
//! and checks the list against the `registry`), and mutation testing
//! measures whether they would notice a mistake: the result, and every
//! surviving mutant with its disposition, is `math/MUTANTS.md`.
//!
//! ## Sources
//!
//! "The seed" is Bavoil & Crassin 2016, "Aggregate G-Buffer Anti-Aliasing
//! in Unreal Engine 4", SIGGRAPH 2016 course *Advances in Real-Time
//! Rendering in Games*: its numbers and UE4 code listings are what this
//! crate follows; each departure is stated where it is made. Every other
//! source is cited by paper and equation in the function's doc.

#![cfg_attr(docsrs, feature(doc_cfg))]

pub use bytemuck;
pub use glam;

pub mod aggregate;
pub mod brdf;
pub mod cluster;
pub mod gbuffer;
pub mod guard;
pub mod kaplanyan;
pub mod light;
pub mod material;
pub mod packing;
#[cfg(feature = "registry")]
#[cfg_attr(docsrs, doc(cfg(feature = "registry")))]
pub mod registry;
pub mod sggx;
pub mod stages;
#[cfg(feature = "proptest")]
#[cfg_attr(docsrs, doc(cfg(feature = "proptest")))]
pub mod strategies;
pub mod toksvig;
pub mod tonemap;
mod twin;
pub mod view;

/// Documentation only: this crate's mutation-testing record (cargo-mutants' result and
/// every survivor's argument) is `math/MUTANTS.md`.
pub mod mutation_testing {}

pub use aggregate::{Aggregate, NdfMode, PixelCentre};
pub use cluster::{ClusterParams, Clusters};
pub use gbuffer::GSample;
pub use sggx::Sggx;
