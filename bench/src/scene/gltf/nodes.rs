//! The scene's node tree walked from its roots, each node's matrix the
//! product of its ancestors' and its own (`T · R · S`, or its `matrix`):
//! the meshes it places, the first perspective camera, the
//! `KHR_lights_punctual` lights.
//!
//! The roots are the default scene's nodes, else the first scene's, else
//! every node that is no node's child. The walk keeps its own stack (a
//! deep tree cannot overflow the thread's), fails on a node that is its
//! own ancestor, and bounds the nodes it visits, since a node listed as
//! the child of many parents is placed once per path to it.

use super::{AssetCamera, AssetLight};
use glam::{Mat4, Vec3};

/// Node visits a walk may make (each a placement of the node's mesh,
/// camera or light).
pub const MAX_NODE_VISITS: usize = 1 << 20;

/// A mesh placed by a node.
#[derive(Clone)]
pub struct Placed<'a> {
    /// The mesh.
    pub mesh: gltf::Mesh<'a>,
    /// Its node's world matrix (local → world).
    pub world: Mat4,
}

/// What the walk places.
#[derive(Default)]
pub struct Walk<'a> {
    /// Every mesh with its world matrix, in the walk's order (depth-first,
    /// children in their listed order).
    pub meshes: Vec<Placed<'a>>,
    /// The perspective camera of lowest index that a node places, at its
    /// first placement.
    pub camera: Option<AssetCamera>,
    /// The lights, in the walk's order.
    pub lights: Vec<AssetLight>,
}

/// Walks `doc`'s scene (see the module's comment).
pub fn walk(doc: &gltf::Document) -> Result<Walk<'_>, String> {
    let nodes: Vec<gltf::Node> = doc.nodes().collect();
    let roots: Vec<usize> = match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(scene) => scene.nodes().map(|n| n.index()).collect(),
        None => {
            let mut child = vec![false; nodes.len()];
            for n in &nodes {
                n.children().for_each(|c| child[c.index()] = true);
            }
            (0..nodes.len()).filter(|&i| !child[i]).collect()
        }
    };
    enum Step {
        Enter(usize, Mat4),
        Leave(usize),
    }
    let mut out = Walk::default();
    let mut camera_index = usize::MAX;
    let mut on_path = vec![false; nodes.len()];
    let mut stack: Vec<Step> = roots.iter().rev().map(|&r| Step::Enter(r, Mat4::IDENTITY)).collect();
    let mut visits = 0usize;
    while let Some(step) = stack.pop() {
        let (i, parent) = match step {
            Step::Leave(i) => {
                on_path[i] = false;
                continue;
            }
            Step::Enter(i, parent) => (i, parent),
        };
        if on_path[i] {
            return Err(format!("node {i} is its own ancestor"));
        }
        visits += 1;
        if visits > MAX_NODE_VISITS {
            return Err(format!("more than {MAX_NODE_VISITS} node placements"));
        }
        on_path[i] = true;
        let node = &nodes[i];
        let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        if let Some(mesh) = node.mesh() {
            out.meshes.push(Placed { mesh, world });
        }
        if let Some(c) = node.camera()
            && c.index() < camera_index
            && let Some(placed) = camera(doc, &c, world)
        {
            out.camera = Some(placed);
            camera_index = c.index();
        }
        if let Some(l) = node.light().and_then(|l| light(doc, &l, world)) {
            out.lights.push(l);
        }
        stack.push(Step::Leave(i));
        let children: Vec<usize> = node.children().map(|c| c.index()).collect();
        stack.extend(children.into_iter().rev().map(|c| Step::Enter(c, world)));
    }
    Ok(out)
}

/// A perspective camera at the node's origin, looking along its −Z with
/// its +Y up; `None` for an orthographic one, and where the matrix or the
/// projection leaves no finite view (a zero scale, a field of view outside
/// (0, π), a near plane that is not positive).
fn camera(doc: &gltf::Document, c: &gltf::Camera, world: Mat4) -> Option<AssetCamera> {
    use gltf::json::camera::Type;
    use gltf::json::validation::Checked;
    // The JSON, not `Camera::projection`, which unwraps the perspective
    // object of a camera whose type says perspective.
    let json = doc.as_json().cameras.get(c.index())?;
    let p = match (&json.type_, &json.perspective) {
        (Checked::Valid(Type::Perspective), Some(p)) => p,
        _ => return None,
    };
    let (fov_y, near) = (p.yfov, p.znear);
    let position = world.transform_point3(Vec3::ZERO);
    let forward = world.transform_vector3(Vec3::NEG_Z).try_normalize()?;
    let up = world.transform_vector3(Vec3::Y).try_normalize()?;
    let valid = position.is_finite()
        && fov_y > 0.0
        && fov_y < std::f32::consts::PI
        && near > 0.0
        && near.is_finite()
        && forward.cross(up).try_normalize().is_some();
    valid.then_some(AssetCamera { position, target: position + forward, up, fov_y, near })
}

/// A light placed by `world`; `None` where its color, intensity or
/// placement is not finite. Spot lights become point lights.
fn light(doc: &gltf::Document, l: &gltf::khr_lights_punctual::Light, world: Mat4) -> Option<AssetLight> {
    use gltf::json::extensions::scene::khr_lights_punctual::Type;
    use gltf::json::validation::Checked;
    // The JSON's type, not `Light::kind`, which unwraps the spot's cone.
    let json = doc.as_json().extensions.as_ref()?.khr_lights_punctual.as_ref()?.lights.get(l.index())?;
    let power = Vec3::from(l.color()) * l.intensity();
    if !power.is_finite() {
        return None;
    }
    match json.type_ {
        Checked::Valid(Type::Directional) => {
            let direction = world.transform_vector3(Vec3::Z).try_normalize()?;
            Some(AssetLight::Directional { direction, illuminance: power })
        }
        Checked::Valid(Type::Point | Type::Spot) => {
            let position = world.transform_point3(Vec3::ZERO);
            let range = l.range().filter(|r| r.is_finite() && *r > 0.0);
            position.is_finite().then_some(AssetLight::Point { position, intensity: power, range })
        }
        Checked::Invalid => None,
    }
}
