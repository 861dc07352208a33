//! The bench's integration tests, one binary: the command line as a user
//! runs it, and the checker's verdicts.

mod cli;
mod compare;
mod gltf;
mod lobes;
mod plot;
mod roofline;
mod scene_file;
