//! The scene a pipeline command renders: the default one, or a glTF file
//! (`--scene`), with the camera overrides (`--look-from`, `--look-at`,
//! `--fov`) on either.

use super::{Failure, bad, parse_fov, parse_vec3};
use crate::scene::Scene;
use crate::scene::loaded::ViewOverride;
use clap::Args;
use std::path::PathBuf;

/// The scene options of `render` and `report`.
#[derive(Args, Debug, Clone, Default)]
pub struct SceneArgs {
    /// A glTF 2.0 scene in place of the default one (.gltf with its buffers and images, or .glb): every mesh, its metallic-roughness materials, its first camera (or a framing of its bounds) and its KHR_lights_punctual lights (or the default sun and --lights point lights placed from its bounds). What it cannot load fails with one line and exit 2.
    #[arg(long, value_name = "FILE")]
    pub(super) scene: Option<PathBuf>,
    /// The camera's eye, in the scene's own units, in place of its camera's.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub(super) look_from: Option<glam::Vec3>,
    /// The point the camera looks at, in the scene's own units.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub(super) look_at: Option<glam::Vec3>,
    /// The camera's vertical field of view, degrees.
    #[arg(long, value_name = "DEG", value_parser = parse_fov)]
    pub(super) fov: Option<f32>,
}

impl SceneArgs {
    /// Whether any of the options is given.
    pub(super) fn is_set(&self) -> bool {
        self.scene.is_some() || self.look_from.is_some() || self.look_at.is_some() || self.fov.is_some()
    }

    /// The scene: `--scene`'s, with `lights` point lights from `seed` in
    /// the default rig where the file has no lights, or the default scene;
    /// with the camera overrides. A file that cannot be loaded is a usage
    /// error (exit 2), before anything is written.
    pub(super) fn scene(&self, lights: usize, seed: u64) -> Result<Scene, Failure> {
        let view = ViewOverride { look_from: self.look_from, look_at: self.look_at, fov_deg: self.fov };
        match &self.scene {
            Some(path) => {
                let asset = crate::scene::gltf::load(path).map_err(|e| bad(e.to_string()))?;
                Scene::from_asset(asset, lights, seed, view).map_err(bad)
            }
            None => Scene::default_scene(lights, seed).with_view(view).map_err(bad),
        }
    }
}
