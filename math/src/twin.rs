//! Writing a formula once for f32 and for its f64 reference.
//!
//! Each module's formulas live in one plain file, `math/src/<module>/formulas.rs`,
//! compiled twice:
//!
//! - as the f32 module `single` (`#[path = "<module>/formulas.rs"] mod single;`,
//!   re-exported at the module), where `use super::precision::*` finds
//!   [`prelude32`]: `F = f32`, `V2 = glam::Vec2`, `V3 = glam::Vec3`;
//! - as the f64 module `reference`, by [`reference!`], which `include!`s the
//!   same file one level deeper, where `super::precision` is [`prelude64`]:
//!   `F = f64`, `DVec2`, `DVec3`.
//!
//! The f64 copy (feature `reference`; a renderer that wants only the f32
//! math compiles none of it) is the yardstick of the mirror: the same formula, the same
//! guards, evaluated with 29 more bits. Inside a formulas file every other
//! module's formulas are in scope at the same precision through the
//! preludes, so a body calls `d_ggx(..)` and gets its own precision.
//!
//! Why a file and not a macro body: tools that read source, not expansions,
//! see a formulas file as ordinary code. cargo-mutants in particular does
//! not mutate inside macro invocations; it mutates `formulas.rs`, and both
//! copies change with it, so only an independent oracle (`math/tests/all/`),
//! never the f64 twin, can catch the mutant.

/// The f64 `reference` module of a formulas file (path relative to `math/src`).
macro_rules! reference {
    ($path:literal) => {
        /// The same formulas in f64: the reference every target is measured against
        /// (feature `reference`).
        #[cfg(feature = "reference")]
        #[cfg_attr(docsrs, doc(cfg(feature = "reference")))]
        pub mod reference {
            #[allow(unused_imports)]
            use $crate::twin::prelude64 as precision;

            #[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
            mod body {
                include!(concat!(env!("CARGO_MANIFEST_DIR"), "/src/", $path));
            }
            pub use body::*;
        }
    };
}
pub(crate) use reference;

/// Names visible inside the f32 twin bodies.
#[allow(unused_imports)]
pub(crate) mod prelude32 {
    pub use crate::aggregate::single::*;
    pub use crate::brdf::single::*;
    pub use crate::cluster::single::*;
    pub use crate::guard::single::*;
    pub use crate::kaplanyan::single::*;
    pub use crate::light::single::*;
    pub use crate::material::single::*;
    pub use crate::packing::single::*;
    pub use crate::sggx::single::*;
    pub use crate::toksvig::single::*;
    pub use crate::tonemap::single::*;
    pub use crate::view::single::*;
    /// Scalar of this twin.
    pub type F = f32;
    /// 2-vector of this twin.
    pub type V2 = glam::Vec2;
    /// 3-vector of this twin.
    pub type V3 = glam::Vec3;
    /// π at this precision.
    pub const PI: F = core::f64::consts::PI as F;
}

/// Names visible inside the f64 twin bodies.
#[cfg(feature = "reference")]
#[allow(unused_imports)]
pub(crate) mod prelude64 {
    pub use crate::aggregate::reference::*;
    pub use crate::brdf::reference::*;
    pub use crate::cluster::reference::*;
    pub use crate::guard::reference::*;
    pub use crate::kaplanyan::reference::*;
    pub use crate::light::reference::*;
    pub use crate::material::reference::*;
    pub use crate::packing::reference::*;
    pub use crate::sggx::reference::*;
    pub use crate::toksvig::reference::*;
    pub use crate::tonemap::reference::*;
    pub use crate::view::reference::*;
    /// Scalar of this twin.
    pub type F = f64;
    /// 2-vector of this twin.
    pub type V2 = glam::DVec2;
    /// 3-vector of this twin.
    pub type V3 = glam::DVec3;
    /// π at this precision.
    pub const PI: F = core::f64::consts::PI;
}
