//! One glTF primitive as world-space triangles, three vertices each: its
//! accessors checked ([`super::accessors`]) and read, strips and fans
//! turned into lists, indices checked against the vertex count, positions
//! and tangents by the node's matrix M, normals by its inverse transpose.
//!
//! Where det M < 0 (a mirror), each triangle's winding is reversed, so
//! counter-clockwise stays the front, and each given tangent's w flips,
//! so that the bitangent cross(n, t)·w still follows the mapped texture.
//! A triangle whose world-space edge cross product cannot be normalized
//! (zero area, or so large it overflows) is dropped and counted. A
//! missing or degenerate normal is the triangle's own (flat) normal; a
//! missing TANGENT is MikkTSpace's ([`super::tangents`]).

use super::accessors::{self, INDICES, NORMAL, POSITION, TANGENT, TEXCOORD};
use super::nodes::Placed;
use super::tangents;
use crate::scene::geometry::Vertex;
use glam::{Mat3, Vec3, Vec4};
use gltf::mesh::Mode;

/// Whether primitives of `mode` are drawn: triangles, strips and fans
/// are; points and lines are skipped.
pub fn has_triangles(mode: Mode) -> bool {
    matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan)
}

/// A primitive's attributes as the file holds them (local space).
struct Local {
    positions: Vec<Vec3>,
    normals: Option<Vec<Vec3>>,
    tangents: Option<Vec<Vec4>>,
    uvs: Option<Vec<[f32; 2]>>,
    indices: Vec<u32>,
}

/// Reads one attribute of `n` elements (`n` = the POSITION count where
/// given), `None` where the primitive lacks it.
fn attribute<T>(
    accessor: Option<gltf::Accessor>,
    expect: accessors::Expect,
    buffers: &[Vec<u8>],
    n: Option<usize>,
    read: impl FnOnce() -> Option<Vec<T>>,
) -> Result<Option<Vec<T>>, String> {
    let Some(accessor) = accessor else {
        return Ok(None);
    };
    let count = accessors::check(&accessor, expect, buffers)?;
    if let Some(n) = n
        && count != n
    {
        return Err(format!("{} has {count} values, POSITION {n}", expect.name));
    }
    match read() {
        Some(values) if values.len() == count => Ok(Some(values)),
        _ => Err(format!("{} accessor {}: short data", expect.name, accessor.index())),
    }
}

/// The primitive's attributes and indices, read and checked.
fn read(primitive: &gltf::Primitive, buffers: &[Vec<u8>]) -> Result<Local, String> {
    let reader = primitive.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let positions = attribute(primitive.get(&gltf::Semantic::Positions), POSITION, buffers, None, || {
        reader.read_positions().map(|it| it.map(Vec3::from).collect())
    })?
    .ok_or("no POSITION")?;
    let n = positions.len();
    if let Some(k) = positions.iter().position(|p| !p.is_finite()) {
        return Err(format!("position {k} is not finite"));
    }
    let normals = attribute(primitive.get(&gltf::Semantic::Normals), NORMAL, buffers, Some(n), || {
        reader.read_normals().map(|it| it.map(Vec3::from).collect())
    })?;
    let tangents = attribute(primitive.get(&gltf::Semantic::Tangents), TANGENT, buffers, Some(n), || {
        reader.read_tangents().map(|it| it.map(Vec4::from).collect())
    })?;
    let uvs = attribute(primitive.get(&gltf::Semantic::TexCoords(0)), TEXCOORD, buffers, Some(n), || {
        reader.read_tex_coords(0).map(|it| it.into_f32().collect())
    })?;
    let indices = attribute(primitive.indices(), INDICES, buffers, None, || {
        reader.read_indices().map(|it| it.into_u32().collect())
    })?;
    let indices = match indices {
        Some(indices) => {
            if let Some(&i) = indices.iter().find(|&&i| i as usize >= n) {
                return Err(format!("index {i} past the {n} vertices"));
            }
            indices
        }
        None => (0..n as u32).collect(),
    };
    Ok(Local { positions, normals, tangents, uvs, indices })
}

/// The triangles of `mode` over `indices`, each `[a, b, c]` counter-
/// clockwise as the file means it (glTF 2.0 §3.7.2.1: strip triangle i is
/// (i, i+1, i+2) for even i and (i, i+2, i+1) for odd; fan triangle i is
/// (i+1, i+2, 0)). A list's trailing one or two indices are ignored.
pub fn triangles(mode: Mode, indices: &[u32]) -> Vec<[u32; 3]> {
    match mode {
        Mode::Triangles => indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
        Mode::TriangleStrip => (0..indices.len().saturating_sub(2))
            .map(|i| {
                let (a, b, c) = (indices[i], indices[i + 1], indices[i + 2]);
                if i % 2 == 0 { [a, b, c] } else { [a, c, b] }
            })
            .collect(),
        Mode::TriangleFan => {
            (1..indices.len().saturating_sub(1)).map(|i| [indices[i], indices[i + 1], indices[0]]).collect()
        }
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => Vec::new(),
    }
}

/// Appends `primitive`'s triangles, placed by `placed`, to `out` as
/// material `material`'s vertices (see the module's comment), and returns
/// how many it dropped for a zero area; none for points and lines. Errors
/// name the mesh and primitive: `mesh 0 primitive 1: index 70000 past the
/// 4096 vertices`.
pub fn append(
    primitive: &gltf::Primitive,
    placed: &Placed,
    buffers: &[Vec<u8>],
    material: u32,
    out: &mut Vec<Vertex>,
) -> Result<usize, String> {
    let mode = primitive.mode();
    if !has_triangles(mode) {
        return Ok(0);
    }
    let name = format!("mesh {} primitive {}", placed.mesh.index(), primitive.index());
    let local = read(primitive, buffers).map_err(|e| format!("{name}: {e}"))?;
    let tris = triangles(mode, &local.indices);
    let linear = Mat3::from_mat4(placed.world);
    let det = linear.determinant();
    let normal_matrix = linear.inverse().transpose();
    if !det.is_finite() || det == 0.0 || !normal_matrix.is_finite() {
        // A singular or overflowing matrix: every triangle has zero area.
        return Ok(tris.len());
    }
    let mirror = det < 0.0;
    let world: Vec<Vec3> = local.positions.iter().map(|&p| placed.world.transform_point3(p)).collect();
    if let Some(k) = world.iter().position(|p| !p.is_finite()) {
        return Err(format!("{name}: position {k} is not finite after its node's transform"));
    }
    let start = out.len();
    let mut degenerate = 0;
    for [a, b, c] in tris {
        let tri = if mirror { [a, c, b] } else { [a, b, c] };
        let [pa, pb, pc] = tri.map(|i| world[i as usize]);
        let Some(face) = (pb - pa).cross(pc - pa).try_normalize() else {
            degenerate += 1;
            continue;
        };
        for i in tri.map(|i| i as usize) {
            let normal = local.normals.as_ref().and_then(|n| (normal_matrix * n[i]).try_normalize()).unwrap_or(face);
            let tangent = match &local.tangents {
                Some(t) => {
                    let w = if mirror { -t[i].w } else { t[i].w };
                    tangents::orthonormal(linear * t[i].truncate(), w, normal)
                }
                None => tangents::any_tangent(normal),
            };
            let uv = local.uvs.as_ref().map_or([0.0; 2], |uv| uv[i].map(|x| if x.is_finite() { x } else { 0.0 }));
            out.push(Vertex {
                position: world[i].to_array(),
                normal: normal.to_array(),
                tangent,
                uv,
                object: material,
            });
        }
    }
    if local.tangents.is_none() && local.uvs.is_some() {
        tangents::generate(&mut out[start..]);
    }
    Ok(degenerate)
}
