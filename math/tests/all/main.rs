//! agaa-math's integration tests, in one test binary.
//!
//! One module per module of the crate (`brdf.rs` tests `agaa_math::brdf`,
//! with its oracles beside it in `brdf_closed_form.rs` and
//! `brdf_furnace.rs`, and so on), the registry-wide suites (`accuracy`,
//! `hard_cases`, `oracles`: the list of every mirrored function's
//! independent oracles, checked against the registry), and `support`, the
//! independent tools (quadrature, Jacobi) the oracles use. One binary
//! instead of one per file: cargo links each test binary separately, and
//! cargo-mutants rebuilds every one of them for every mutant
//! (`math/MUTANTS.md`).

mod accuracy;
mod aggregate;
mod brdf;
mod brdf_closed_form;
mod brdf_furnace;
mod brdf_wrap;
mod checker;
mod cluster;
mod cluster_study;
mod docs;
mod gbuffer;
mod gbuffer_codec;
mod guard;
mod hard_cases;
mod kaplanyan;
mod kaplanyan_surface;
mod light;
mod material;
mod oracles;
mod packing_f16;
mod packing_oct;
mod packing_r11g11b10;
mod packing_unorm;
mod registry;
mod registry_domains;
mod registry_table;
mod sggx;
mod sggx_closed_form;
mod sggx_eigen;
mod stages;
mod support;
mod toksvig;
mod tonemap;
mod view;
