//! Toksvig normal-map pre-filtering: widen α² by the spread of averaged normals.
//!
//! The length |N̄| of an average of unit normals falls as they diverge
//! (Toksvig 2005, "Mipmapping normal maps", §2). Read as the cosine of a mean
//! deviation angle θ̄, |N̄| = cos θ̄, it gives the spread as a slope variance
//! `tan² θ̄ = (1 − |N̄|²)/|N̄|²`, which widens α² in slope space:
//!
//! `α'² = α² + (1 − α²) (1 − |N̄|²) / |N̄|²`, capped at 1.
//!
//! Why this conversion (the papers differ by constant factors on σ²): it is
//! the convention every filter of this crate shares, the Beckmann-proxy slope
//! variance of Kaplanyan et al. 2016 (the seed's "roughness = √2 · σ_hpp"):
//! a lobe of α² has per-axis slope variance α²/2, a spread of per-axis
//! variance σ² adds 2σ² to α². For k normals tilted by θ around their mean
//! `tan² θ̄` is exactly that added variance, to first order in general; the
//! `(1 − α²)` factor is the one the SGGX mixture carries
//! ([`crate::aggregate::aggregate_lobe_sggx`]), so Toksvig and SGGX
//! aggregates estimate the same lobe. To first order it is Toksvig's own
//! `2σ² = 2(1 − |N̄|)/|N̄|`; UE4's texture-compressor form
//! `(B − α²)/(B − 1)`, `B = 2σ²(α² − 1)` is low by 0.11 of the mixture's
//! value at θ = 16.7°, α² = 0.01 (0.0894 against the mixture's 0.100; ours
//! 0.0992), and by 0.22 at 25° (`math/tests/all/toksvig.rs` checks both).
//!
//! WGSL twin: `wgsl/toksvig.wgsl` (the mip builder is host-side only).

use glam::Vec3;

use crate::twin::prelude32 as precision;

#[path = "toksvig/formulas.rs"]
#[allow(unused_imports, clippy::excessive_precision, clippy::unnecessary_cast)]
pub(crate) mod single;
pub use single::*;
crate::twin::reference!("toksvig/formulas.rs");

/// Why a normal mip chain could not be built.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MipError {
    /// Width or height is zero.
    Empty,
    /// The texel count is not `width × height`.
    SizeMismatch {
        /// `width × height`.
        expected: usize,
        /// Texels given.
        got: usize,
    },
}

impl core::fmt::Display for MipError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            MipError::Empty => write!(f, "normal map has zero width or height"),
            MipError::SizeMismatch { expected, got } => {
                write!(f, "normal map needs width x height = {expected} texels, got {got}")
            }
        }
    }
}

impl std::error::Error for MipError {}

/// A mip chain of a normal map that keeps the *unnormalized* box averages, so
/// that each texel's length feeds [`toksvig_a2`].
///
/// Level 0 is the input. Level `k + 1` has size `max(1, ⌊w/2⌋) × max(1, ⌊h/2⌋)`
/// and each texel is the mean of the up to 2×2 texels of level `k` it covers
/// (on an odd edge the last row or column joins the texel before it, so every
/// texel of level `k` is counted exactly once).
#[derive(Debug, Clone, PartialEq)]
pub struct NormalMips {
    levels: Vec<(u32, u32, Vec<Vec3>)>,
}

impl NormalMips {
    /// Builds the whole chain down to 1×1 from `normals`, row-major.
    pub fn build(width: u32, height: u32, normals: Vec<Vec3>) -> Result<Self, MipError> {
        if width == 0 || height == 0 {
            return Err(MipError::Empty);
        }
        let expected = width as usize * height as usize;
        if normals.len() != expected {
            return Err(MipError::SizeMismatch { expected, got: normals.len() });
        }
        let mut levels = vec![(width, height, normals)];
        while let Some((w, h, texels)) = levels.last().filter(|(w, h, _)| *w > 1 || *h > 1) {
            let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
            let mut sum = vec![Vec3::ZERO; nw as usize * nh as usize];
            let mut count = vec![0u32; sum.len()];
            for y in 0..*h {
                for x in 0..*w {
                    let dst = ((y / 2).min(nh - 1) * nw + (x / 2).min(nw - 1)) as usize;
                    sum[dst] += texels[(y * w + x) as usize];
                    count[dst] += 1;
                }
            }
            let next = sum.iter().zip(&count).map(|(s, &c)| *s / c as f32).collect();
            levels.push((nw, nh, next));
        }
        Ok(NormalMips { levels })
    }

    /// Number of levels, including level 0.
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Size `(width, height)` of `level`, or `None` past the last level.
    pub fn size(&self, level: usize) -> Option<(u32, u32)> {
        self.levels.get(level).map(|(w, h, _)| (*w, *h))
    }

    /// The unnormalized average normal at `(x, y)` of `level`, or `None` outside.
    pub fn texel(&self, level: usize, x: u32, y: u32) -> Option<Vec3> {
        let (w, h, texels) = self.levels.get(level)?;
        (x < *w && y < *h).then(|| texels[(y * w + x) as usize])
    }

    /// Toksvig-filtered α² for a surface of `a2` seen through texel `(x, y)` of `level`.
    pub fn toksvig_a2(&self, level: usize, x: u32, y: u32, a2: f32) -> Option<f32> {
        self.texel(level, x, y).map(|n| toksvig_a2(a2, n.length()))
    }
}
