//! Which lighting pass a pipeline runs besides its mode: where it reads the
//! point lights from, and the measurement variants (no lighting, no
//! clustering). The passes, their composition and the frame's uniform all
//! name these, so they live apart from each.

/// Where the lighting pass reads the point lights from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightBinding {
    /// A uniform buffer (the default: the faster of the two on lavapipe,
    /// `bench/docs/performance.md`).
    Uniform,
    /// A read-only storage buffer.
    #[cfg(feature = "diagnostics")]
    Storage,
}

/// A variant of the lighting pass for measurements: the default shades and
/// clusters; unlit writes (next to) black, its lighting compiled out and
/// everything it loads and builds kept; unclustered keeps every pixel one
/// aggregate. Unlit against unlit and unclustered is the clustering's cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Variant {
    /// Light the points.
    pub shade: bool,
    /// Cluster the samples (AGAA).
    pub cluster: bool,
}

impl Variant {
    /// What a frame runs.
    pub const FULL: Variant = Variant { shade: true, cluster: true };
    /// No lighting.
    #[cfg(feature = "diagnostics")]
    pub const UNLIT: Variant = Variant { shade: false, cluster: true };
    /// No lighting, no clustering.
    #[cfg(feature = "diagnostics")]
    pub const UNLIT_UNCLUSTERED: Variant = Variant { shade: false, cluster: false };
}
