//! The cross-target integration tests, one binary (each test binary links
//! wgpu and naga on its own: one link instead of six).

mod docs;
mod gbuffer;
mod guards;
mod layout;
mod library;
mod limits;
mod mirror;
mod passes;
mod source_layout;
mod wrong_twin;
