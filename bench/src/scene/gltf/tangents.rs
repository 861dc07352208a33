//! Tangents where a primitive has no TANGENT: MikkTSpace (Mikkelsen 2008,
//! Simulation of Wrinkled Surfaces Revisited, the `mikktspace` crate) on
//! the primitive's world-space triangles, as glTF 2.0 §3.7.2.1 asks; and
//! an orthonormal fallback where MikkTSpace has nothing to go on.
//!
//! MikkTSpace's bitangent points along +v. glTF's points along −v (its
//! texture origin is the top-left corner, and a normal map's green points
//! up the image), so MikkTSpace is fed (u, −v): the same tangent, the
//! handedness glTF means (three.js's `negateSign` for glTF does the same).

use crate::scene::geometry::Vertex;
use glam::Vec3;

/// A tangent orthogonal to the unit `normal`, with handedness +1: Duff et
/// al. 2017, Building an Orthonormal Basis, Revisited (JCGT 6(1)), as
/// glam's `any_orthonormal_vector`. For a primitive without TEXCOORD_0,
/// whose normal map (if any) has no defined orientation.
pub fn any_tangent(normal: Vec3) -> [f32; 4] {
    let t = normal.any_orthonormal_vector();
    [t.x, t.y, t.z, 1.0]
}

/// `tangent` made orthogonal to the unit `normal` and unit (Gram–Schmidt),
/// with handedness `w`; [`any_tangent`] where it is parallel to `normal`,
/// zero or not finite.
pub fn orthonormal(tangent: Vec3, w: f32, normal: Vec3) -> [f32; 4] {
    match (tangent - normal * normal.dot(tangent)).try_normalize() {
        Some(t) => [t.x, t.y, t.z, if w < 0.0 { -1.0 } else { 1.0 }],
        None => any_tangent(normal),
    }
}

/// MikkTSpace's view of a primitive's triangle list: three vertices a face.
struct Faces<'a>(&'a mut [Vertex]);

impl mikktspace::Geometry for Faces<'_> {
    fn num_faces(&self) -> usize {
        self.0.len() / 3
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.0[3 * face + vert].position
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.0[3 * face + vert].normal
    }

    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        let [u, v] = self.0[3 * face + vert].uv;
        [u, -v]
    }

    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        self.0[3 * face + vert].tangent = tangent;
    }
}

/// Sets the tangents of `triangles` (a triangle list of unit normals,
/// finite positions and uvs, no zero-area triangle): MikkTSpace's, each
/// then made orthonormal to its vertex's normal; [`any_tangent`] for a
/// vertex MikkTSpace leaves unset or sets to a tangent that is not finite,
/// and for all of them where it fails.
pub fn generate(triangles: &mut [Vertex]) {
    /// The mark of a tangent MikkTSpace has not set.
    const UNSET: [f32; 4] = [f32::NAN; 4];
    for v in triangles.iter_mut() {
        v.tangent = UNSET;
    }
    let done = !triangles.is_empty() && mikktspace::generate_tangents(&mut Faces(triangles));
    for v in triangles.iter_mut() {
        let n = Vec3::from(v.normal);
        let [x, y, z, w] = v.tangent;
        v.tangent = if done { orthonormal(Vec3::new(x, y, z), w, n) } else { any_tangent(n) };
    }
}
