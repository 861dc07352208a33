//! agaa-math's integration tests, in one test binary.
//!
//! One module per module of the crate (`brdf.rs` tests `agaa_math::brdf`,
//! and so on), plus the registry-wide suites (`accuracy`, `hard_cases`).
//! One binary instead of one per file: cargo links each test binary
//! separately, and cargo-mutants rebuilds every one of them for every
//! mutant (`math/MUTANTS.md`).

mod accuracy;
mod aggregate;
mod brdf;
mod cluster;
mod gbuffer;
mod guard;
mod hard_cases;
mod kaplanyan;
mod registry;
mod sggx;
mod toksvig;
mod tonemap;
mod view;
