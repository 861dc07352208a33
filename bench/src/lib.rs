//! # agaa-bench
//!
//! Everything that runs shaders on a device or measures: the wgpu harness
//! that evaluates each mirrored WGSL function on Mesa's lavapipe (Vulkan)
//! and llvmpipe (GL), the comparison against the Rust f32 function and the
//! f64 reference, and the `agaa-bench` command line.
//!
//! | module | what |
//! |---|---|
//! | [`target`] | the targets: `cpu`, `ref`, `vulkan`, `gl` |
//! | [`gpu`] | a wgpu device on one backend, chosen by backend and name |
//! | [`harness`] | one library function over a batch of cases on a device, through its generated compute wrapper |
//! | [`cases`] | random and hard input rows from the registry's domains |
//! | [`compare`] | evaluation on a target and the check of every case against its acceptance interval, the robustness contract and the expectation |
//! | [`diff`] | every function on every target, as a table |
//! | [`expect`] | per function and GPU target: bit-identical to the Rust result, or within N ULP of it |
//! | [`csvio`] | the CSV input and output of `eval` |
//! | [`failures`] | failing cases as replayable rows (`target/agaa/failures.csv`) |
//! | [`fuzz`] | hostile inputs for every function on the CPU: the robustness contract |
//! | [`measure`] | FLIP, PSNR, flicker, the error split, the cached ground truth |
//! | [`calibrate`] | the pre-filters' parameters against the ground truth, on two views |
//! | [`cli`] | the `agaa-bench` commands: `eval`, `diff`, `fuzz`, `gbuffer`, `render`, `report`, `calibrate`, `wgsl` |
//!
//! No features. It enables `agaa-math`'s `registry` and `agaa-wgsl`'s
//! `harness`. `examples/consumer.rs` is a renderer's use of both crates
//! (its own pass, composed plain, under naga_oil and under WESL);
//! `examples/frame_instructions.rs` renders one mode's variant for
//! valgrind's count of a frame's instructions.

pub mod calibrate;
pub mod cases;
pub mod cli;
pub mod compare;
pub mod csvio;
pub mod diff;
pub mod expect;
pub mod failures;
pub mod fuzz;
pub mod gpu;
pub mod harness;
pub mod lobes;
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

/// `math/docs/math.md`'s Rust snippets, compiled and run as doctests.
#[doc = include_str!("../../math/docs/math.md")]
#[cfg(doctest)]
pub struct MathDocDoctests;

/// `wgsl/docs/shaders.md`'s Rust snippets, compiled and run as doctests.
#[doc = include_str!("../../wgsl/docs/shaders.md")]
#[cfg(doctest)]
pub struct ShadersDocDoctests;
