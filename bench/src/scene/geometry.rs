//! The scene's shapes: rectangles and open cylinders, tessellated for the
//! rasterizer and intersected analytically by the ray-cast twin.

use bytemuck::{Pod, Zeroable};
use glam::{Vec2, Vec3};

/// A shape in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A rectangle: `centre ± tangent·half.x ± bitangent·half.y`, facing
    /// `normal`, with `bitangent = normal × tangent`.
    Rect {
        /// Centre.
        centre: Vec3,
        /// Unit normal.
        normal: Vec3,
        /// Unit tangent (the texture's u axis), orthogonal to `normal`.
        tangent: Vec3,
        /// Half extents along tangent and bitangent, metres.
        half: Vec2,
    },
    /// An open cylinder (no caps) from `base` along the unit `axis`.
    Cylinder {
        /// Centre of the base circle.
        base: Vec3,
        /// Unit axis.
        axis: Vec3,
        /// Length along the axis, metres.
        length: f32,
        /// Radius, metres.
        radius: f32,
        /// Facets around the axis in the tessellation.
        segments: u32,
    },
}

/// A vertex of the tessellated scene, as the fill pass's vertex buffer
/// holds it (52 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// World position.
    pub position: [f32; 3],
    /// Unit geometric normal (smooth across a cylinder's facets).
    pub normal: [f32; 3],
    /// Unit tangent and handedness (+1).
    pub tangent: [f32; 4],
    /// Surface coordinates in metres along tangent and bitangent.
    pub uv: [f32; 2],
    /// The object's index (also its material's).
    pub object: u32,
}

/// A ray's hit on a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Ray parameter (distance for a unit direction).
    pub t: f32,
    /// World position.
    pub position: Vec3,
    /// Unit geometric normal, as the tessellation interpolates it (the
    /// outward normal for a cylinder, the rectangle's for a rectangle).
    pub normal: Vec3,
    /// Unit tangent.
    pub tangent: Vec3,
    /// Surface coordinates in metres.
    pub uv: Vec2,
}

impl Shape {
    /// Appends the shape's triangles for object `object` to `out`.
    pub fn tessellate(&self, object: u32, out: &mut Vec<Vertex>) {
        let vertex = |p: Vec3, n: Vec3, t: Vec3, uv: Vec2| Vertex {
            position: p.to_array(),
            normal: n.to_array(),
            tangent: [t.x, t.y, t.z, 1.0],
            uv: uv.to_array(),
            object,
        };
        match *self {
            Shape::Rect { centre, normal, tangent, half } => {
                let b = normal.cross(tangent);
                let corner = |s: f32, r: f32| {
                    vertex(
                        centre + tangent * (s * half.x) + b * (r * half.y),
                        normal,
                        tangent,
                        Vec2::new(s * half.x, r * half.y),
                    )
                };
                let (a, bb, c, d) = (corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0));
                out.extend([a, bb, c, a, c, d]);
            }
            Shape::Cylinder { base, axis, length, radius, segments } => {
                let (e1, e2) = frame(axis);
                let at = |k: u32, h: f32| {
                    let phi = core::f32::consts::TAU * k as f32 / segments as f32;
                    let n = e1 * phi.cos() + e2 * phi.sin();
                    vertex(base + axis * h + n * radius, n, axis, Vec2::new(phi * radius, h))
                };
                for k in 0..segments {
                    let (a, b, c, d) = (at(k, 0.0), at(k + 1, 0.0), at(k + 1, length), at(k, length));
                    out.extend([a, b, c, a, c, d]);
                }
            }
        }
    }

    /// Axis-aligned bounds `(min, max)`.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        match *self {
            Shape::Rect { centre, normal, tangent, half } => {
                let e = (tangent * half.x).abs() + (normal.cross(tangent) * half.y).abs();
                (centre - e, centre + e)
            }
            Shape::Cylinder { base, axis, length, radius, .. } => {
                let top = base + axis * length;
                (base.min(top) - Vec3::splat(radius), base.max(top) + Vec3::splat(radius))
            }
        }
    }

    /// The nearest hit with `t > t_min` of the ray `origin + t·dir`.
    pub fn intersect(&self, origin: Vec3, dir: Vec3, t_min: f32) -> Option<Hit> {
        match *self {
            Shape::Rect { centre, normal, tangent, half } => {
                let denom = dir.dot(normal);
                if denom.abs() < 1.0e-12 {
                    return None;
                }
                let t = (centre - origin).dot(normal) / denom;
                if t <= t_min {
                    return None;
                }
                let p = origin + dir * t;
                let d = p - centre;
                let uv = Vec2::new(d.dot(tangent), d.dot(normal.cross(tangent)));
                (uv.x.abs() <= half.x && uv.y.abs() <= half.y).then_some(Hit { t, position: p, normal, tangent, uv })
            }
            Shape::Cylinder { base, axis, length, radius, .. } => {
                self.cylinder_hits(origin, dir).into_iter().flatten().find(|&t| t > t_min).and_then(|t| {
                    let p = origin + dir * t;
                    let h = (p - base).dot(axis);
                    (0.0..=length).contains(&h).then(|| self.cylinder_hit_at(p, t, base, axis, radius))
                })
            }
        }
    }

    /// The surface point of this shape's infinite extension nearest the ray
    /// (for a rectangle its plane; for a cylinder its infinite tube, or
    /// where the ray passes closest to it when it misses): what a helper
    /// invocation interpolates outside the primitive. `None` only for a ray
    /// parallel to a rectangle's plane.
    pub fn extended_hit(&self, origin: Vec3, dir: Vec3) -> Option<Hit> {
        match *self {
            Shape::Rect { centre, normal, tangent, .. } => {
                let denom = dir.dot(normal);
                if denom.abs() < 1.0e-12 {
                    return None;
                }
                let t = (centre - origin).dot(normal) / denom;
                let p = origin + dir * t;
                let d = p - centre;
                Some(Hit {
                    t,
                    position: p,
                    normal,
                    tangent,
                    uv: Vec2::new(d.dot(tangent), d.dot(normal.cross(tangent))),
                })
            }
            Shape::Cylinder { base, axis, radius, .. } => {
                let t = match self.cylinder_hits(origin, dir) {
                    [Some(t), _] => t,
                    _ => {
                        // Closest approach of the ray to the axis.
                        let w = dir - axis * dir.dot(axis);
                        let o = (origin - base) - axis * (origin - base).dot(axis);
                        if w.length_squared() < 1.0e-20 { 0.0 } else { -o.dot(w) / w.length_squared() }
                    }
                };
                let p = origin + dir * t;
                Some(self.cylinder_hit_at(p, t, base, axis, radius))
            }
        }
    }

    /// The nearest hit of the ray on the shape's *tessellation* (what the
    /// rasterizer draws): a cylinder's facets, each a planar quad whose
    /// normal is interpolated linearly between its edges' vertex normals, as
    /// the vertex attributes are. A rectangle is its own tessellation.
    pub fn faceted_hit(&self, origin: Vec3, dir: Vec3, t_min: f32) -> Option<Hit> {
        let Shape::Cylinder { base, axis, length, radius, segments } = *self else {
            return self.intersect(origin, dir, t_min);
        };
        let (e1, e2) = frame(axis);
        let at = |k: u32| {
            let phi = core::f32::consts::TAU * k as f32 / segments as f32;
            e1 * phi.cos() + e2 * phi.sin()
        };
        let mut best: Option<Hit> = None;
        for k in 0..segments {
            let (n0, n1) = (at(k), at(k + 1));
            let (v0, v1) = (base + n0 * radius, base + n1 * radius);
            let plane = (v1 - v0).cross(axis).normalize();
            let denom = dir.dot(plane);
            if denom.abs() < 1.0e-12 {
                continue;
            }
            let t = (v0 - origin).dot(plane) / denom;
            if t <= t_min || best.is_some_and(|b| t >= b.t) {
                continue;
            }
            let p = origin + dir * t;
            let s = (p - v0).dot(v1 - v0) / (v1 - v0).length_squared();
            let h = (p - base).dot(axis);
            if (0.0..=1.0).contains(&s) && (0.0..=length).contains(&h) {
                let normal = (n0 * (1.0 - s) + n1 * s).normalize();
                best = Some(Hit { t, position: p, normal, tangent: axis, uv: Vec2::new(0.0, h) });
            }
        }
        best
    }

    fn cylinder_hits(&self, origin: Vec3, dir: Vec3) -> [Option<f32>; 2] {
        let Shape::Cylinder { base, axis, radius, .. } = *self else { return [None, None] };
        let o = (origin - base) - axis * (origin - base).dot(axis);
        let d = dir - axis * dir.dot(axis);
        let a = d.length_squared();
        let b = o.dot(d);
        let c = o.length_squared() - radius * radius;
        let disc = b * b - a * c;
        if a < 1.0e-20 || disc < 0.0 {
            return [None, None];
        }
        let s = disc.sqrt();
        // Stable roots: q = −(b + sign(b)·√disc), t = q/a and c/q.
        let q = -(b + s.copysign(b));
        let (t0, t1) = (q / a, if q != 0.0 { c / q } else { q / a });
        [Some(t0.min(t1)), Some(t0.max(t1))]
    }

    fn cylinder_hit_at(&self, p: Vec3, t: f32, base: Vec3, axis: Vec3, radius: f32) -> Hit {
        let h = (p - base).dot(axis);
        let radial = (p - base) - axis * h;
        let n = radial.normalize_or(frame(axis).0);
        let (e1, e2) = frame(axis);
        let phi = n.dot(e2).atan2(n.dot(e1)).rem_euclid(core::f32::consts::TAU);
        Hit { t, position: p, normal: n, tangent: axis, uv: Vec2::new(phi * radius, h) }
    }
}

/// Two unit vectors completing `axis` to a right-handed frame.
fn frame(axis: Vec3) -> (Vec3, Vec3) {
    let e1 = agaa_math::guard::orthonormal_tangent(axis);
    (e1, axis.cross(e1))
}
