//! The shader library's integration tests, one binary (one link of naga
//! instead of six).

mod coverage;
mod dialects;
mod layout;
mod namespacing;
mod translate;
mod validate;
