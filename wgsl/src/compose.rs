//! The modules, their dependencies, and their composition.

/// One WGSL source file of the library, named after its Rust twin module.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Module {
    /// `wgsl/guard.wgsl`: π, clamps, normalization, orthonormal tangent.
    Guard,
    /// `wgsl/brdf.wgsl`: UE4's standard shading model.
    Brdf,
    /// `wgsl/toksvig.wgsl`: Toksvig α².
    Toksvig,
    /// `wgsl/sggx.wgsl`: SGGX matrices and their GGX projection.
    Sggx,
    /// `wgsl/kaplanyan.wgsl`: curvature filtering.
    Kaplanyan,
    /// `wgsl/cluster.wgsl`: the sample metric and the metadata.
    Cluster,
    /// `wgsl/view.wgsl`: position rebuilt at the pixel centre.
    View,
    /// `wgsl/tonemap.wgsl`: Karis' tone map and inverse.
    Tonemap,
    /// `wgsl/packing.wgsl`: octahedral normals, R11G11B10F colors.
    Packing,
    /// `wgsl/light.wgsl`: point-light falloff.
    Light,
    /// `wgsl/gbuffer.wgsl`: the `AgaaGSample` struct and its texels.
    Gbuffer,
    /// `wgsl/aggregate.wgsl`: per-aggregate lobes.
    Aggregate,
    /// `wgsl/material.wgsl`: a metallic-roughness material's sample.
    Material,
}

impl Module {
    /// Every module, in dependency order (each after all it needs).
    pub const ALL: [Module; 13] = [
        Module::Guard,
        Module::Brdf,
        Module::Toksvig,
        Module::Sggx,
        Module::Kaplanyan,
        Module::Cluster,
        Module::View,
        Module::Tonemap,
        Module::Packing,
        Module::Light,
        Module::Gbuffer,
        Module::Aggregate,
        Module::Material,
    ];

    /// The module's name, equal to its Rust twin's (`agaa_math::brdf`).
    pub fn name(self) -> &'static str {
        match self {
            Module::Guard => "guard",
            Module::Brdf => "brdf",
            Module::Toksvig => "toksvig",
            Module::Sggx => "sggx",
            Module::Kaplanyan => "kaplanyan",
            Module::Cluster => "cluster",
            Module::View => "view",
            Module::Tonemap => "tonemap",
            Module::Packing => "packing",
            Module::Light => "light",
            Module::Gbuffer => "gbuffer",
            Module::Aggregate => "aggregate",
            Module::Material => "material",
        }
    }

    /// The module called `name`.
    pub fn from_name(name: &str) -> Option<Module> {
        Module::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Path of the source file relative to the repository root.
    pub fn path(self) -> &'static str {
        match self {
            Module::Guard => "wgsl/guard.wgsl",
            Module::Brdf => "wgsl/brdf.wgsl",
            Module::Toksvig => "wgsl/toksvig.wgsl",
            Module::Sggx => "wgsl/sggx.wgsl",
            Module::Kaplanyan => "wgsl/kaplanyan.wgsl",
            Module::Cluster => "wgsl/cluster.wgsl",
            Module::View => "wgsl/view.wgsl",
            Module::Tonemap => "wgsl/tonemap.wgsl",
            Module::Packing => "wgsl/packing.wgsl",
            Module::Light => "wgsl/light.wgsl",
            Module::Gbuffer => "wgsl/gbuffer.wgsl",
            Module::Aggregate => "wgsl/aggregate.wgsl",
            Module::Material => "wgsl/material.wgsl",
        }
    }

    /// The source text, embedded at compile time.
    pub fn source(self) -> &'static str {
        match self {
            Module::Guard => include_str!("../guard.wgsl"),
            Module::Brdf => include_str!("../brdf.wgsl"),
            Module::Toksvig => include_str!("../toksvig.wgsl"),
            Module::Sggx => include_str!("../sggx.wgsl"),
            Module::Kaplanyan => include_str!("../kaplanyan.wgsl"),
            Module::Cluster => include_str!("../cluster.wgsl"),
            Module::View => include_str!("../view.wgsl"),
            Module::Tonemap => include_str!("../tonemap.wgsl"),
            Module::Packing => include_str!("../packing.wgsl"),
            Module::Light => include_str!("../light.wgsl"),
            Module::Gbuffer => include_str!("../gbuffer.wgsl"),
            Module::Aggregate => include_str!("../aggregate.wgsl"),
            Module::Material => include_str!("../material.wgsl"),
        }
    }

    /// The modules whose names this one spells, in [`Module::ALL`] order
    /// (direct dependencies only; [`compose`] follows them transitively).
    /// Written by hand so that composing parses nothing; the tests check it
    /// against the import lists derived from naga's IR ([`Module::imports`]).
    pub fn deps(self) -> &'static [Module] {
        match self {
            Module::Guard | Module::View | Module::Tonemap | Module::Cluster | Module::Light => &[],
            Module::Packing => &[Module::Guard],
            Module::Gbuffer => &[Module::Packing],
            Module::Brdf => &[Module::Guard],
            Module::Toksvig => &[Module::Brdf],
            Module::Kaplanyan => &[Module::Guard, Module::Brdf],
            Module::Sggx => &[Module::Guard, Module::Brdf],
            Module::Aggregate => &[Module::Guard, Module::Brdf, Module::Toksvig, Module::Sggx],
            Module::Material => &[Module::Guard, Module::Toksvig, Module::Kaplanyan, Module::Gbuffer],
        }
    }
}

/// A composed WGSL source and where each of its lines came from.
#[derive(Debug, Clone)]
pub struct Composed {
    source: String,
    /// (label, first line in `source` (1-based), line count)
    pieces: Vec<(String, usize, usize)>,
}

impl Composed {
    /// The composed source.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The modules' labels in composition order (`wgsl/brdf.wgsl`, ...).
    pub fn labels(&self) -> impl Iterator<Item = &str> {
        self.pieces.iter().map(|(l, _, _)| l.as_str())
    }

    /// Appends a source of the caller's (a compute wrapper, a pass) under `label`.
    pub fn with(mut self, label: &str, source: &str) -> Composed {
        self.push(label, source);
        self
    }

    fn push(&mut self, label: &str, source: &str) {
        let first = self.source.lines().count() + 1;
        self.source.push_str(source);
        if !source.ends_with('\n') {
            self.source.push('\n');
        }
        self.pieces.push((label.to_string(), first, source.lines().count()));
    }

    /// Maps a 1-based line of the composed source to its file and line there.
    pub fn locate(&self, line: usize) -> (&str, usize) {
        for (label, first, count) in &self.pieces {
            if line >= *first && line < first + count {
                return (label, line - first + 1);
            }
        }
        ("<composed>", line)
    }
}

/// `modules` and everything they depend on, each once, in dependency order.
pub fn compose(modules: &[Module]) -> Composed {
    let mut needed = std::collections::BTreeSet::new();
    let mut stack: Vec<Module> = modules.to_vec();
    while let Some(m) = stack.pop() {
        if needed.insert(m) {
            stack.extend_from_slice(m.deps());
        }
    }
    let mut c = Composed { source: String::new(), pieces: Vec::new() };
    for m in Module::ALL.into_iter().filter(|m| needed.contains(m)) {
        c.push(m.path(), m.source());
    }
    c
}

/// The whole library: every module, in dependency order.
pub fn library() -> Composed {
    compose(&Module::ALL)
}
