//! A scene from a glTF asset (`render --scene FILE`): the asset's geometry
//! and materials ([`super::gltf`]), its first camera or a framing of its
//! bounds, its lights or the default rig placed from its bounds, and one
//! crop per material.

use super::camera::{Camera, FAR};
use super::gltf::{Asset, AssetLight};
use super::normal_map::NormalMap;
use super::{PointLight, Region, Scene, Sun, point_lights};
use glam::Vec3;
use std::sync::Arc;

/// A loaded asset in a [`Scene`]: shared, and shown in the scene's
/// `Debug` (the truth's cache key) by its name and content hash alone.
#[derive(Clone)]
pub struct SceneAsset(pub Arc<Asset>);

impl std::fmt::Debug for SceneAsset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = &self.0;
        write!(
            f,
            "SceneAsset {{ name: {:?}, content: {:016x}, vertices: {}, materials: {} }}",
            a.name,
            a.content_hash,
            a.vertices.len(),
            a.materials.len()
        )
    }
}

/// The camera a user asks for in place of the scene's, in its own units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ViewOverride {
    /// Eye position (`--look-from`).
    pub look_from: Option<Vec3>,
    /// The point looked at (`--look-at`).
    pub look_at: Option<Vec3>,
    /// Vertical field of view, degrees (`--fov`).
    pub fov_deg: Option<f32>,
}

impl ViewOverride {
    /// `camera` with this override's eye, target and field of view; an
    /// eye on its target fails.
    pub fn apply(self, mut camera: Camera) -> Result<Camera, String> {
        if let Some(p) = self.look_from {
            camera.position = p;
        }
        if let Some(t) = self.look_at {
            camera.target = t;
        }
        if let Some(f) = self.fov_deg {
            camera.fov_y = f.to_radians();
        }
        if (camera.target - camera.position).length() <= camera.near {
            return Err(format!(
                "the camera at {} looks at itself: --look-at must differ from --look-from",
                camera.position
            ));
        }
        Ok(camera)
    }
}

/// Vertical field of view of a framing and of an override without `--fov`:
/// the default scene's.
pub const FRAMING_FOV_DEG: f32 = 40.0;

/// The direction a framing looks from, toward the bounds' centre: glTF's
/// front (+Z), raised and turned a little so that a box shows three faces.
const FRAMING_FROM: Vec3 = Vec3::new(0.35, 0.3, 1.0);

/// Margin of a framing: the bounding sphere just fills the vertical field.
const FRAMING_MARGIN: f32 = 1.0;

/// Near plane of a camera placed here, as a share of the scene's radius: a
/// camera inside the bounds still sees surfaces a thousandth of the scene
/// away, and the depth buffer (`Depth32Float`) keeps its precision for
/// near/far ratios far past the ones this gives at [`FAR`].
const NEAR_SHARE: f32 = 1.0e-3;

/// The illuminance below which an unranged point light is cut off: 2⁻⁸, the
/// step of an 8-bit display code near black on a white diffuse surface
/// (the tone map is close to linear there), so the window hides nothing a
/// display would show.
pub const MIN_ILLUMINANCE: f32 = 1.0 / 256.0;

/// The default scene's room, where [`point_lights`] places its lights:
/// centre and half extents (`point_lights`' boxes).
const ROOM_CENTRE: Vec3 = Vec3::new(0.0, 1.7, 0.1);
const ROOM_HALF: Vec3 = Vec3::new(6.0, 1.5, 2.9);

/// The default rig around bounds of centre `c` and radius `r`: the default
/// scene's sun and `n` of its point lights, their room scaled onto 1.5 r
/// (radii by the same scale, intensities by its square, so each lights a
/// point at the same relative distance as brightly as in the room).
fn default_rig(c: Vec3, r: f32, n: usize, seed: u64) -> (Sun, Vec<PointLight>) {
    let scale = 1.5 * r / ROOM_HALF.length();
    let lights = point_lights(n, seed)
        .into_iter()
        .map(|l| PointLight {
            position: c + (l.position - ROOM_CENTRE) * scale,
            radius: l.radius * scale,
            intensity: l.intensity * (scale * scale),
        })
        .collect();
    (Scene::default_scene(0, seed).sun, lights)
}

impl Scene {
    /// This scene seen through `view`'s camera overrides.
    pub fn with_view(mut self, view: ViewOverride) -> Result<Scene, String> {
        self.camera = view.apply(self.camera)?;
        Ok(self)
    }

    /// The scene of `asset`: its camera or a framing of its bounds from
    /// glTF's front, with `view`'s eye, target and field overriding it; its lights (its first directional light
    /// the shadowed sun; a point light without a range cut off at
    /// [`MIN_ILLUMINANCE`]) or, when it has none, the default rig with
    /// `lights` point lights from `seed`, placed from its bounds; one crop
    /// per material, at the vertex nearest its vertices' mean, for the six
    /// materials with the most triangles.
    ///
    /// Fails, saying why, where the bounds are empty, where the scene
    /// reaches past the far plane ([`FAR`]) from the camera, or where the
    /// asset has more than one directional light (the bench shadows one sun).
    pub fn from_asset(asset: Asset, lights: usize, seed: u64, view: ViewOverride) -> Result<Scene, String> {
        let (lo, hi) = asset.bounds;
        let (c, r) = (0.5 * (lo + hi), 0.5 * (hi - lo).length());
        if !(r.is_finite() && r > 0.0) {
            return Err(format!("{}: its geometry has no extent", asset.name));
        }
        let fov_y = view.fov_deg.unwrap_or(FRAMING_FOV_DEG).to_radians();
        let framed = || {
            let from = c + FRAMING_FROM.normalize() * (FRAMING_MARGIN * r / (0.5 * fov_y).sin());
            Camera { position: from, target: c, up: Vec3::Y, fov_y, near: NEAR_SHARE * r }
        };
        let mut camera = match &asset.camera {
            Some(a) => Camera {
                position: a.position,
                target: a.target,
                up: a.up,
                fov_y: a.fov_y,
                near: a.near.max(f32::MIN_POSITIVE),
            },
            None => framed(),
        };
        camera = view.apply(camera)?;
        let reach = (0..8)
            .map(|k| Vec3::new([lo.x, hi.x][k & 1], [lo.y, hi.y][(k >> 1) & 1], [lo.z, hi.z][k >> 2]))
            .map(|p| (p - camera.position).length())
            .fold(0.0f32, f32::max);
        if reach >= FAR {
            return Err(format!(
                "{}: the scene reaches {reach:.1} units from the camera, past the far plane at {FAR}",
                asset.name
            ));
        }
        let suns: Vec<Sun> = asset
            .lights
            .iter()
            .filter_map(|l| match *l {
                AssetLight::Directional { direction, illuminance } => Some(Sun { direction, illuminance }),
                AssetLight::Point { .. } => None,
            })
            .collect();
        if suns.len() > 1 {
            return Err(format!("{}: {} directional lights; the bench lights one sun", asset.name, suns.len()));
        }
        let points: Vec<PointLight> = asset
            .lights
            .iter()
            .filter_map(|l| match *l {
                AssetLight::Point { position, intensity, range } => Some(PointLight {
                    position,
                    intensity,
                    radius: range.unwrap_or_else(|| (intensity.max_element() / MIN_ILLUMINANCE).sqrt()),
                }),
                AssetLight::Directional { .. } => None,
            })
            .filter(|l| l.radius > 0.0 && l.radius.is_finite())
            .collect();
        let (sun, points) = if asset.lights.is_empty() {
            default_rig(c, r, lights, seed)
        } else {
            let default_sun = Scene::default_scene(0, seed).sun;
            (suns.first().copied().unwrap_or(Sun { illuminance: Vec3::ZERO, ..default_sun }), points)
        };
        let mut by_size: Vec<usize> = (0..asset.materials.len()).filter(|&k| !asset.draws[k].is_empty()).collect();
        by_size.sort_by_key(|&k| std::cmp::Reverse(asset.draws[k].len()));
        let regions = by_size
            .into_iter()
            .take(6)
            .map(|k| {
                let vs = &asset.vertices[asset.draws[k].start as usize..asset.draws[k].end as usize];
                let mean = vs.iter().map(|v| Vec3::from(v.position)).sum::<Vec3>() / vs.len() as f32;
                let near = vs
                    .iter()
                    .map(|v| Vec3::from(v.position))
                    .min_by(|a, b| (*a - mean).length_squared().total_cmp(&(*b - mean).length_squared()));
                Region { name: asset.materials[k].name.clone(), at: near.unwrap_or(mean) }
            })
            .collect();
        Ok(Scene {
            camera,
            objects: Vec::new(),
            normal_map: NormalMap::egg_crate(4, 1.0, 1, 0.0, seed),
            sun,
            lights: points,
            regions,
            asset: Some(SceneAsset(Arc::new(asset))),
        })
    }
}
