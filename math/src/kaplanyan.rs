//! Kaplanyan's geometric-curvature filtering, as the seed's three listings.
//!
//! Kaplanyan et al. 2016, "Filtering Distributions of Normals for Shading"
//! (HPG), §4; the UE4 listings are in the seed (Bavoil & Crassin 2016). The
//! GPU computes fine derivatives (`dpdxFine`) in the G-buffer fill; here they
//! are inputs, so the functions are pure:
//!
//! 1. [`quad_mean_step`], twice: the 2×2 quad's mean normal from the
//!    fragment's normal and fine derivatives (`GetAgaAverageQuadNormal`);
//! 2. [`kaplanyan_hpp`] then [`kaplanyan_rect`]: the half vector in the
//!    parallel plane and the filtering rectangle from its derivatives
//!    (`GetAgaKaplanyanFilteringRect`; the listing's `ddd_fine` is `ddx_fine`);
//! 3. [`kaplanyan_a2`]: the widened α² (`GetAgaKaplanyanRoughness`).
//!
//! Departure from the listing: it returns `sqrt(R² + v)` on perceptual
//! roughness R. Variance adds in slope space, to α² (the crate's
//! [conventions](crate#conventions): filtering R under-filters exactly the
//! smooth surfaces that alias), so here
//! `α'² = α² + v`, i.e. `α' = √(α² + v)`: the listing's formula applied on α.
//!
//! WGSL twin: `wgsl/kaplanyan.wgsl`.

/// The seed's `AgaKaplanyanRoughnessMaxFootprint`.
pub const KAPLANYAN_MAX_FOOTPRINT: f32 = 0.3;
/// The seed's `AgaKaplanyanRoughnessBoost`.
pub const KAPLANYAN_BOOST: f32 = 2.0;

use crate::twin::prelude32 as precision;

#[path = "kaplanyan/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("kaplanyan/formulas.rs");
