// The formulas of `agaa_math::material`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// The shading normal of a tangent-space normal-map value in the surface's
/// tangent frame.
///
/// `N = n/|n|`, `T = normalize(t − N (N·t))`, `B = s (N × T)` with
/// `s = −1` for a negative `sign` and `+1` otherwise (glTF's `TANGENT.w`,
/// MikkTSpace's bitangent sign), and the result
/// `normalize(T m.x + B m.y + N m.z)`.
///
/// `tangent_normal` is the map's value decoded to `[−1, 1]` (`2 t − 1`)
/// with its scale applied to x and y, at any length: the direction is
/// what the result keeps, so a filtered (shorter) mean gives the same
/// normal as its normalized self. Guards: a zero `normal` becomes +Z (as
/// [`kaplanyan_hpp`]'s); a tangent parallel to the normal is replaced by
/// Duff et al.'s ([`orthonormal_tangent`]); a zero result falls back to
/// `N`, and so does a non-finite one (an infinite map value, or tangent:
/// `0·∞` is NaN or ∞ by how a frame component rounds, so only this keeps
/// f32 and f64 alike; WGSL's inputs are finite, and its twin has no such
/// test). WGSL twin: `wgsl/material.wgsl`.
///
/// The registry's error bound holds for `normal` unit with z ≥ 0.8, `tangent` unit with |z| ≤ 0.2, `sign` in [-1, 1], `tangent_normal` unit with z ≥ 0.5.
#[inline]
pub fn material_normal(normal: V3, tangent: V3, sign: F, tangent_normal: V3) -> V3 {
    let frame_n = normalize_or(normal, V3::new(0.0, 0.0, 1.0));
    let frame_t = normalize_or(tangent - frame_n * frame_n.dot(tangent), orthonormal_tangent(frame_n));
    let frame_b = frame_n.cross(frame_t) * if sign < 0.0 { -1.0 } else { 1.0 };
    let v = frame_t * tangent_normal.x + frame_b * tangent_normal.y + frame_n * tangent_normal.z;
    if v.is_finite() { normalize_or(v, frame_n) } else { frame_n }
}

/// A metallic-roughness material's GGX α² at one sample, with the
/// sample-level filters a fill may apply.
///
/// `α² = R⁴` (UE4's `a = R²`, R the perceptual roughness saturated to
/// `[0, 1]`), widened by Toksvig with the filtered normal's length
/// ([`toksvig_a2`]) and then by Kaplanyan over the filtering rectangle
/// ([`kaplanyan_a2`]). `normal_length = 1` and a zero `rect` apply
/// neither: `clamp_a2(R⁴)`, the fill's documented default (agaa-wgpu's
/// crate docs give the measured trade of each filter). Domain: `roughness`
/// saturated (NaN maps to 0, then `MIN_A2`); the filters' own guards for
/// the rest. WGSL twin: `wgsl/material.wgsl`.
///
/// The registry's error bound holds for `roughness` in [0, 1], `normal_length` = 1 − δ, δ in [1e-9, 1] (log-uniform), `rect` in [0, 0.3], `boost` in [0, 4].
#[inline]
pub fn material_a2(roughness: F, normal_length: F, rect: V2, boost: F) -> F {
    let r = saturate(roughness);
    let a = r * r;
    kaplanyan_a2(toksvig_a2(a * a, normal_length), rect, boost)
}
