//! Shader errors that name the file and line they come from.

use core::fmt;

/// A parse, validation or translation error, located in the library's files.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShaderError {
    /// The stage that failed: `parse`, `validate`, or a backend name.
    pub stage: &'static str,
    /// The file (e.g. `wgsl/brdf.wgsl`), when the error has a location.
    pub path: Option<String>,
    /// 1-based line in that file.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// naga's message, with its labels and notes.
    pub message: String,
}

impl fmt::Display for ShaderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.path {
            Some(p) => write!(f, "{}:{}:{}: {} error: {}", p, self.line, self.column, self.stage, self.message),
            None => write!(f, "{} error: {}", self.stage, self.message),
        }
    }
}

impl std::error::Error for ShaderError {}
