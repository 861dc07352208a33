//! Empty: it exists so that Cargo resolves `[build-dependencies]`, which
//! pin syn's features to the tests' (bench/Cargo.toml says why).

fn main() {}
