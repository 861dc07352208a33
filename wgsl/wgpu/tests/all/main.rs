//! agaa-wgpu's own tests: its API as a renderer uses it, with the default
//! features and a device of its own (the cross-target mirror of the math
//! and the shader library is the root `tests/`).

mod support;
mod view;
