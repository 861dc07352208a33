//! The targets a function is evaluated on.

use core::fmt;
use core::str::FromStr;

/// Where a mirrored function runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, clap::ValueEnum)]
pub enum Target {
    /// The Rust f32 function.
    Cpu,
    /// The same formula in f64: the yardstick.
    Ref,
    /// WGSL → naga → SPIR-V on wgpu's Vulkan backend (Mesa lavapipe here).
    Vulkan,
    /// WGSL → naga → GLSL on wgpu's GL backend, EGL surfaceless (Mesa llvmpipe here).
    Gl,
}

impl Target {
    /// Every target.
    pub const ALL: [Target; 4] = [Target::Cpu, Target::Ref, Target::Vulkan, Target::Gl];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Target::Cpu => "cpu",
            Target::Ref => "ref",
            Target::Vulkan => "vulkan",
            Target::Gl => "gl",
        }
    }

    /// Whether it runs on a device through wgpu.
    pub fn is_gpu(self) -> bool {
        matches!(self, Target::Vulkan | Target::Gl)
    }

    /// Targets listed in `AGAA_SKIP_TARGETS` (comma-separated names), which a
    /// user without a GPU stack may exclude; unknown names are an error.
    pub fn skipped_by_env() -> Result<Vec<Target>, String> {
        match std::env::var("AGAA_SKIP_TARGETS") {
            Ok(list) => list.split(',').map(str::trim).filter(|s| !s.is_empty()).map(str::parse).collect(),
            Err(_) => Ok(Vec::new()),
        }
    }
}

impl fmt::Display for Target {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Target {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Target::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| format!("unknown target `{s}` (expected one of: cpu, ref, vulkan, gl)"))
    }
}
