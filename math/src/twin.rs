//! Writing a formula once for f32 and for its f64 reference.
//!
//! `twin!` expands a block of items twice: once in a module `single` where
//! `F = f32`, `V2 = glam::Vec2`, `V3 = glam::Vec3`, re-exported at the parent,
//! and once in a public module `reference` where `F = f64` and the vectors are
//! `DVec2`/`DVec3`. The f64 copy is the yardstick of the mirror: the same
//! formula, the same guards, evaluated with 29 more bits. Inside a twin body
//! every other module's twin items are in scope at the same precision through
//! the preludes below, so a body calls `d_ggx(..)` and gets its own precision.

/// Expands the items twice, for f32 (re-exported here) and for f64 (`reference`).
macro_rules! twin {
    ($($body:item)*) => {
        pub(crate) mod single {
            #![allow(unused_imports, clippy::excessive_precision)]
            use $crate::twin::prelude32::*;
            $($body)*
        }
        pub use single::*;

        /// The same items in f64: the reference every target is measured against.
        pub mod reference {
            #![allow(unused_imports, clippy::excessive_precision)]
            use $crate::twin::prelude64::*;
            $($body)*
        }
    };
}
pub(crate) use twin;

/// Names visible inside the f32 twin bodies.
#[allow(unused_imports)]
pub(crate) mod prelude32 {
    pub use crate::aggregate::single::*;
    pub use crate::brdf::single::*;
    pub use crate::cluster::single::*;
    pub use crate::guard::single::*;
    pub use crate::kaplanyan::single::*;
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
#[allow(unused_imports)]
pub(crate) mod prelude64 {
    pub use crate::aggregate::reference::*;
    pub use crate::brdf::reference::*;
    pub use crate::cluster::reference::*;
    pub use crate::guard::reference::*;
    pub use crate::kaplanyan::reference::*;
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
