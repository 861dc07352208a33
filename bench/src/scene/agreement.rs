//! How far the rasterized G-buffer is from its analytic twin, sample by
//! sample, with every disagreement put down to a cause.
//!
//! A GPU sample and the ray-cast sample at the same sub-pixel position
//! agree when they show the same object, depth within [`DEPTH_TOL`], normal
//! within [`NORMAL_TOL_DEG`], the same material to its 8/16-bit quantization, the same
//! shading model, shadow within [`SHADOW_TOL`], and, where the surface is
//! smooth over the sample's pixel quad, α² within [`A2_TOL`]. What is left
//! is classified:
//!
//! - `edge`: a ray within 1/8 pixel shows the GPU's object (raster rules and
//!   coverage of an edge: which side a sample falls on is a tie);
//! - `tessellation`: the GPU sample matches the cylinder's faceted
//!   tessellation (the ray meets the facet the rasterizer drew, its normal
//!   interpolated as the vertex attributes are) where the exact surface
//!   differs;
//! - `silhouette`: the view grazes a cylinder (|n·v| < 0.5), where its
//!   faceted tessellation and the exact surface meet the ray at different
//!   angles, or miss it on different sides;
//! - `shadow edge`: the sun's exact visibility changes within the shadow
//!   filter's footprint (3×3 PCF taps, bilinear, of 9 mm texels, plus the
//!   normal offset), where the filtered shadow map is fractional;
//! - `unexplained`: anything else, which the test bounds tightly.

use super::Scene;
use super::geometry::Shape;
use super::raycast::{Prefilter, sample, sunlit, trace};
use agaa_wgpu::GBufferData;
use glam::{UVec2, Vec2, Vec3};
use std::collections::BTreeMap;

/// Relative view-depth tolerance: a 48-facet cylinder of 5 cm sags by
/// r(1 − cos(π/48)) = 0.1 mm from the true one, 10⁻⁵ of a 10 m depth; 10⁻³
/// leaves room for the thinnest cylinders' coarser facets.
pub const DEPTH_TOL: f32 = 1.0e-3;
/// Normal tolerance on flat and normal-mapped surfaces, degrees: the normal
/// map's filter weights (8-bit on llvmpipe) and level of detail may differ
/// from the CPU's exact trilinear filter.
pub const NORMAL_TOL_DEG: f32 = 3.0;
/// Shadow tolerance: a GPU sample that is more than half lit where the
/// shadow ray says dark (or the reverse) is a disagreement.
pub const SHADOW_TOL: f32 = 0.5;
/// α² tolerance where the surface is smooth: |ln(α²_gpu / α²_ray)| ≤ 0.25,
/// since Kaplanyan's footprint comes from differences of interpolated
/// facet normals on the GPU and of the exact surface's here.
pub const A2_TOL: f32 = 0.25;

/// The comparison's tallies.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Agreement {
    /// Samples compared.
    pub samples: usize,
    /// Samples that agree on everything.
    pub agree: usize,
    /// Disagreements per `(attribute, cause)`.
    pub causes: BTreeMap<(String, String), usize>,
    /// Samples whose α² was compared (smooth quads).
    pub a2_compared: usize,
    /// Largest |ln(α²_gpu / α²_ray)| over the compared ones.
    pub a2_worst: f32,
    /// Largest normal angle (degrees) over agreeing samples.
    pub normal_worst_deg: f32,
    /// Largest relative depth error over agreeing samples.
    pub depth_worst: f32,
}

impl Agreement {
    /// Disagreements of `cause` (any attribute).
    pub fn count(&self, cause: &str) -> usize {
        self.causes.iter().filter(|((_, c), _)| c == cause).map(|(_, n)| n).sum()
    }

    /// Share of samples that agree on depth, normal, material and model
    /// (the attributes the geometry decides: shadow and α² are separate).
    pub fn geometry_share(&self) -> f64 {
        let geometric =
            self.causes.iter().filter(|((a, _), _)| a != "shadow" && a != "a2").map(|(_, n)| n).sum::<usize>();
        1.0 - geometric as f64 / self.samples.max(1) as f64
    }

    fn note(&mut self, attribute: &str, cause: &str) {
        *self.causes.entry((attribute.to_string(), cause.to_string())).or_default() += 1;
    }

    /// A human-readable summary, one line per cause.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} samples, {} agree ({:.3}%), geometry agrees on {:.3}%; worst: depth {:.1e}, normal {:.2}°, α² ln-ratio {:.3} over {} smooth samples\n",
            self.samples,
            self.agree,
            100.0 * self.agree as f64 / self.samples.max(1) as f64,
            100.0 * self.geometry_share(),
            self.depth_worst,
            self.normal_worst_deg,
            self.a2_worst,
            self.a2_compared
        );
        for ((a, c), n) in &self.causes {
            s.push_str(&format!("  {a:8} {c:12} {n}\n"));
        }
        s
    }
}

/// Compares every sample of `data` (filled at `offsets` with `prefilter`)
/// with the ray caster.
pub fn compare(scene: &Scene, data: &GBufferData, offsets: &[Vec2], prefilter: Prefilter) -> Agreement {
    let (w, h, n) = (data.width, data.height, data.layers);
    let mut out = Agreement::default();
    for y in 0..h {
        for x in 0..w {
            for (i, &o) in offsets.iter().enumerate().take(n as usize) {
                let k = ((y * w + x) * n) as usize + i;
                let (g, gobj) = (data.samples[k], data.objects[k]);
                let (r, robj) = sample(scene, w, h, UVec2::new(x, y), o, prefilter);
                out.samples += 1;
                let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5) + o;
                let grazing = grazes_cylinder(scene, robj, p, w, h) || grazes_cylinder(scene, gobj, p, w, h);
                if gobj != robj {
                    let cause = if near_object(scene, w, h, p, gobj) {
                        "edge"
                    } else if grazing {
                        "silhouette"
                    } else {
                        "unexplained"
                    };
                    out.note("object", cause);
                    continue;
                }
                let mut ok = true;
                let dz = ((g.depth - r.depth) / r.depth).abs();
                let angle = g.normal.dot(r.normal).clamp(-1.0, 1.0).acos().to_degrees();
                let cause = |scene: &Scene| {
                    if matches_facets(scene, w, h, p, robj, g.depth, g.normal) {
                        "tessellation"
                    } else if grazing {
                        "silhouette"
                    } else {
                        "unexplained"
                    }
                };
                if dz > DEPTH_TOL {
                    out.note("depth", cause(scene));
                    ok = false;
                }
                if angle > NORMAL_TOL_DEG {
                    out.note("normal", cause(scene));
                    ok = false;
                }
                let material_ok = (g.base_color - r.base_color).abs().max_element() <= 0.5 / 255.0 + 1.0e-6
                    && (g.metallic - r.metallic).abs() <= 0.5 / 255.0 + 1.0e-6
                    && (g.specular - r.specular).abs() <= 0.5 / 65535.0 + 1.0e-6
                    && (g.emissive - r.emissive).abs().max_element() <= 1.0e-3 * r.emissive.max_element().max(1.0)
                    && g.shading_model == r.shading_model;
                if !material_ok {
                    out.note("material", "unexplained");
                    ok = false;
                }
                if (g.shadow - r.shadow).abs() > SHADOW_TOL {
                    let edge = shadow_edge(scene, w, h, p);
                    out.note("shadow", if edge { "shadow edge" } else { "unexplained" });
                    ok = false;
                }
                if smooth_quad(scene, w, h, UVec2::new(x, y), o, robj) {
                    let d = (g.a2_widened / r.a2_widened).ln().abs();
                    out.a2_compared += 1;
                    out.a2_worst = out.a2_worst.max(d);
                    if d > A2_TOL {
                        out.note("a2", "unexplained");
                        ok = false;
                    }
                }
                if ok {
                    out.agree += 1;
                    out.normal_worst_deg = out.normal_worst_deg.max(angle);
                    out.depth_worst = out.depth_worst.max(dz);
                }
            }
        }
    }
    out
}

/// Whether a GPU sample's depth and normal (view space) match the ray's hit on `object`'s tessellation: depth within 10⁻⁴, and a normal
/// within [`NORMAL_TOL_DEG`] of the faceted one (the normal map and
/// filtering aside, cylinders carry none).
fn matches_facets(scene: &Scene, w: u32, h: u32, p: Vec2, object: u32, depth: f32, normal: Vec3) -> bool {
    let Some(o) = scene.objects.get(object as usize) else { return false };
    let (origin, dir) = scene.camera.ray(w, h, p);
    o.shape.faceted_hit(origin, dir, 0.0).is_some_and(|hit| {
        let d = scene.camera.view_depth(hit.position);
        ((depth - d) / d).abs() <= 1.0e-4
            && normal.dot(scene.camera.view().transform_vector3(hit.normal)).clamp(-1.0, 1.0).acos().to_degrees()
                <= NORMAL_TOL_DEG
    })
}

/// Whether the ray at pixel position `p` meets cylinder `object` (or its
/// extension) at a grazing angle, |n·v| < 0.5.
fn grazes_cylinder(scene: &Scene, object: u32, p: Vec2, w: u32, h: u32) -> bool {
    let Some(o) = scene.objects.get(object as usize) else { return false };
    if !matches!(o.shape, Shape::Cylinder { .. }) {
        return false;
    }
    let (origin, dir) = scene.camera.ray(w, h, p);
    o.shape.extended_hit(origin, dir).is_none_or(|hit| hit.normal.dot(dir).abs() < 0.5)
}

/// Whether a ray within 1/8 pixel of `p` shows `object` (or the sky, for
/// the sky's id).
fn near_object(scene: &Scene, w: u32, h: u32, p: Vec2, object: u32) -> bool {
    (0..9).any(|k| {
        let d = Vec2::new((k % 3) as f32 - 1.0, (k / 3) as f32 - 1.0) * 0.125;
        let (origin, dir) = scene.camera.ray(w, h, p + d);
        let got = trace(scene, origin, dir, 0.0).map_or(super::raycast::SKY_OBJECT, |(i, _)| i as u32);
        got == object
    })
}

/// Whether the sun's exact visibility changes within the shadow filter's
/// footprint around the surface point seen at `p`: 3 shadow texels (the
/// 3×3 bilinear kernel reaches 2, the normal offset 1.5 along the normal).
fn shadow_edge(scene: &Scene, w: u32, h: u32, p: Vec2) -> bool {
    let (origin, dir) = scene.camera.ray(w, h, p);
    let Some((_, hit)) = trace(scene, origin, dir, 0.0) else { return false };
    let (_, texel) = scene.shadow_view_proj();
    let l = scene.sun.direction;
    let a = agaa_math::guard::orthonormal_tangent(l);
    let b = l.cross(a);
    let centre = sunlit(scene, hit.position, hit.normal);
    let radius = 3.5 * texel;
    (0..16).any(|k| {
        let phi = core::f32::consts::TAU * k as f32 / 16.0;
        for r in [0.5 * radius, radius] {
            let q = hit.position + (a * phi.cos() + b * phi.sin()) * r;
            // Move the probe back onto the surface's plane along the light.
            let q = project_on_plane(q, hit.position, hit.normal, l);
            if sunlit(scene, q, hit.normal) != centre {
                return true;
            }
        }
        false
    })
}

fn project_on_plane(q: Vec3, origin: Vec3, normal: Vec3, along: Vec3) -> Vec3 {
    let d = along.dot(normal);
    if d.abs() < 1.0e-6 { q } else { q - along * ((q - origin).dot(normal) / d) }
}

/// Largest angle between the geometric normals of a smooth quad, degrees.
///
/// Kaplanyan's footprint comes from fine differences of the normal across
/// the quad: on the GPU from one triangle's linear normal field extrapolated
/// to the helper lanes, here from the exact surface. The two agree to first
/// order in the normal's change across the quad; past a few degrees
/// (the default scene's pipe turns ~22° per pixel at 640×360: the very
/// curvature aliasing Kaplanyan removes) the higher orders differ, so α² is
/// compared only where the quad spans less than this.
pub const SMOOTH_QUAD_DEG: f32 = 5.0;

/// Whether all four rays of the sample's pixel quad hit `object` at a
/// non-grazing angle with normals within [`SMOOTH_QUAD_DEG`]: the fine
/// derivatives then see one smooth surface.
fn smooth_quad(scene: &Scene, w: u32, h: u32, pixel: UVec2, offset: Vec2, object: u32) -> bool {
    let (x0, y0) = (pixel.x & !1, pixel.y & !1);
    let mut normals = Vec::with_capacity(4);
    for k in 0..4 {
        let p = Vec2::new((x0 + (k & 1)) as f32 + 0.5, (y0 + (k >> 1)) as f32 + 0.5) + offset;
        let (origin, dir) = scene.camera.ray(w, h, p);
        match trace(scene, origin, dir, 0.0) {
            Some((i, hit)) if i as u32 == object && hit.normal.dot(dir).abs() >= 0.5 => normals.push(hit.normal),
            _ => return false,
        }
    }
    let cos = SMOOTH_QUAD_DEG.to_radians().cos();
    normals.iter().all(|a| normals.iter().all(|b| a.dot(*b) >= cos))
}
