//! # agaa-bench
//!
//! Everything that runs shaders on a device or measures: the wgpu harness
//! that evaluates each mirrored WGSL function on Mesa's lavapipe (Vulkan)
//! and llvmpipe (GL), the comparison against the Rust f32 function and the
//! f64 reference, and the `agaa-bench` command line.

pub mod cases;
pub mod cli;
pub mod compare;
pub mod csvio;
pub mod diff;
pub mod gpu;
pub mod harness;
pub mod measure;
pub mod output;
pub mod pipeline;
pub mod report;
pub mod scene;
pub mod target;

pub use harness::{Harness, HarnessError};
pub use target::Target;

/// The README's Rust snippets, compiled and run as doctests.
#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
