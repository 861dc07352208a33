//! The door's procedural bump map and its mip chain of unnormalized normals.
//!
//! An egg-crate height field, `h = a sin(2πk u) sin(2πk v)` over a square
//! tile, with its analytic normal per texel. Level 0 holds unit normals;
//! every coarser level holds box averages of the finer one, left
//! unnormalized ([`agaa_math::toksvig::NormalMips`]), so the length the
//! hardware filter returns is Toksvig's |N̄| at the mip it picks. The texels
//! are uploaded as `Rgba16Float`, so the CPU sampler here reads the same f16
//! values the GPU does.

use agaa_math::packing::{f16_bits, f16_value};
use agaa_math::toksvig::NormalMips;
use glam::{Vec2, Vec3};

/// A tangent-space normal map with its mip chain, quantized as uploaded.
#[derive(Debug, Clone)]
pub struct NormalMap {
    /// Texels per side of level 0 (a power of two).
    pub size: u32,
    /// Metres the tile covers on the surface, per side.
    pub tile: f32,
    /// Levels from `size` down to 1, each `(side, texels)` row-major, f16-rounded.
    pub levels: Vec<(u32, Vec<Vec3>)>,
}

impl NormalMap {
    /// The egg-crate map: `bumps` periods per tile side, maximum slope `slope`
    /// (the height amplitude is `slope · tile / (2π bumps)`), phases from `seed`.
    pub fn egg_crate(size: u32, tile: f32, bumps: u32, slope: f32, seed: u64) -> NormalMap {
        let phase = Vec2::new((seed % 997) as f32 / 997.0, (seed / 997 % 991) as f32 / 991.0) * core::f32::consts::TAU;
        let k = core::f32::consts::TAU * bumps as f32;
        let mut texels = Vec::with_capacity((size * size) as usize);
        for y in 0..size {
            for x in 0..size {
                let u = (x as f32 + 0.5) / size as f32;
                let v = (y as f32 + 0.5) / size as f32;
                let (su, cu) = (k * u + phase.x).sin_cos();
                let (sv, cv) = (k * v + phase.y).sin_cos();
                // ∂h/∂x and ∂h/∂y in metres per metre: a·k/tile · (cos·sin, sin·cos).
                let dh = Vec2::new(cu * sv, su * cv) * slope;
                texels.push(Vec3::new(-dh.x, -dh.y, 1.0).normalize());
            }
        }
        let mips = NormalMips::build(size, size, texels).expect("a non-empty square map");
        let levels = (0..mips.level_count())
            .map(|l| {
                let (w, _) = mips.size(l).expect("level in range");
                let t = (0..w * w).map(|i| quantize(mips.texel(l, i % w, i / w).expect("texel in range"))).collect();
                (w, t)
            })
            .collect();
        NormalMap { size, tile, levels }
    }

    /// The texel of `level` at integer coordinates, wrapped (address mode repeat).
    pub fn texel(&self, level: usize, x: i64, y: i64) -> Vec3 {
        let (w, t) = &self.levels[level];
        let w = *w as i64;
        t[(y.rem_euclid(w) * w + x.rem_euclid(w)) as usize]
    }

    /// Bilinear sample of `level` at `uv` in tile units (texel centres at
    /// `(i + ½)/side`), repeat addressing.
    pub fn bilinear(&self, level: usize, uv: Vec2) -> Vec3 {
        let w = self.levels[level].0 as f32;
        let p = uv * w - Vec2::splat(0.5);
        let (x0, y0) = (p.x.floor(), p.y.floor());
        let (fx, fy) = (p.x - x0, p.y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let a = self.texel(level, x0, y0).lerp(self.texel(level, x0 + 1, y0), fx);
        let b = self.texel(level, x0, y0 + 1).lerp(self.texel(level, x0 + 1, y0 + 1), fx);
        a.lerp(b, fy)
    }

    /// Trilinear sample at `uv` (tile units) with the screen derivatives of
    /// `uv` (tile units per pixel): the level of detail `log2 ρ`,
    /// `ρ = max(|∂uv/∂x|, |∂uv/∂y|) · size`, clamped to the chain, as the
    /// WebGPU/Vulkan rules give it for an isotropic filter.
    pub fn trilinear(&self, uv: Vec2, duv_dx: Vec2, duv_dy: Vec2) -> Vec3 {
        let rho = duv_dx.length().max(duv_dy.length()) * self.size as f32;
        let last = (self.levels.len() - 1) as f32;
        let lod = if rho > 0.0 { rho.log2().clamp(0.0, last) } else { 0.0 };
        let l0 = lod.floor();
        let f = lod - l0;
        let a = self.bilinear(l0 as usize, uv);
        if f == 0.0 { a } else { a.lerp(self.bilinear((l0 as usize + 1).min(last as usize), uv), f) }
    }

    /// Level `l`'s texels as RGBA f16 bits (`w` = 0), ready for an `Rgba16Float` upload.
    pub fn level_rgba16(&self, l: usize) -> Vec<u16> {
        self.levels[l].1.iter().flat_map(|n| [n.x, n.y, n.z, 0.0].map(|c| f16_bits(c) as u16)).collect()
    }
}

/// A vector rounded to f16 per component, as the upload stores it.
fn quantize(v: Vec3) -> Vec3 {
    Vec3::new(f16_value(f16_bits(v.x)), f16_value(f16_bits(v.y)), f16_value(f16_bits(v.z)))
}
