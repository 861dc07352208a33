//! The procedural test scene: one feature per problem the seed shows, and
//! nothing else (deterministic from a seed; no asset files).
//!
//! | object | the seed's problem |
//! |---|---|
//! | `door` | a flat metal panel whose bumps are 2 pixels wide (a 4-pixel period) at 640×360: normal-map aliasing (Toksvig's case) |
//! | `pipe` | a thin chrome cylinder whose highlight is narrower than a pixel: curvature aliasing (Kaplanyan's case) |
//! | `rail*`, `post*` | wires and posts thinner than a pixel, 2 m in front of the wall: aggregates of divergent depths and normals |
//! | `rug` | shading model 1 (wrapped diffuse) lying on the standard-model floor: pixels straddle the model boundary |
//! | `strip` | an HDR emissive strip ~1.3 pixels tall, ≥ 100× the wall's radiance: fireflies |
//! | the sun | a directional light with a shadow map, so every sample has its own shadow attenuation |
//!
//! plus the floor and the back wall, and point lights with UE4's windowed
//! inverse-square falloff. [`raycast`] is the analytic twin of the
//! rasterized G-buffer.

pub mod agreement;
pub mod camera;
pub mod export;
pub mod geometry;
pub mod gltf;
pub mod loaded;
pub mod normal_map;
pub mod raycast;

use camera::Camera;
use geometry::{Shape, Vertex};
use glam::{Mat4, Vec2, Vec3};
use normal_map::NormalMap;

/// Side of the sun's shadow map in texels (≈ 9 mm per texel over the room).
pub const SHADOW_MAP_SIZE: u32 = 2048;

/// Shading model ids: the library's (`agaa_math::stages`), which the
/// passes see through agaa-wgpu's prelude.
pub mod model {
    /// UE4's standard model: Lambert + GGX (`agaa_math::brdf::standard_shading`).
    pub const STANDARD: u32 = agaa_math::stages::MODEL_STANDARD;
    /// Wrapped diffuse (`agaa_math::brdf::wrap_shading`).
    pub const WRAPPED: u32 = agaa_math::stages::MODEL_WRAPPED;
    /// Unlit: emissive only (the sky, should a ray escape).
    pub const UNLIT: u32 = agaa_math::stages::MODEL_UNLIT;
}

/// Wrap of the wrapped-diffuse model (`agaa_math::stages::WRAP`).
pub const WRAP: f32 = agaa_math::stages::WRAP;

/// A surface's material, in the metallic workflow (UE4's G-buffer inputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Linear base color.
    pub base_color: Vec3,
    /// Metallic in `[0, 1]`.
    pub metallic: f32,
    /// UE4 specular (0.5 is F0 = 0.04).
    pub specular: f32,
    /// Perceptual roughness R (α = R²).
    pub roughness: f32,
    /// Shading model id ([`model`]).
    pub model: u32,
    /// Linear HDR emissive radiance.
    pub emissive: Vec3,
    /// Whether the door's normal map applies.
    pub normal_mapped: bool,
}

impl Material {
    /// A dielectric of base color `c` and roughness `r`.
    pub const fn dielectric(c: Vec3, r: f32) -> Material {
        Material {
            base_color: c,
            metallic: 0.0,
            specular: 0.5,
            roughness: r,
            model: model::STANDARD,
            emissive: Vec3::ZERO,
            normal_mapped: false,
        }
    }

    /// A metal of color `c` and roughness `r`.
    pub const fn metal(c: Vec3, r: f32) -> Material {
        Material {
            base_color: c,
            metallic: 1.0,
            specular: 0.5,
            roughness: r,
            model: model::STANDARD,
            emissive: Vec3::ZERO,
            normal_mapped: false,
        }
    }
}

/// One object: a shape, a material, a name for crops and reports.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Name (`door`, `pipe`, ...).
    pub name: String,
    /// Geometry.
    pub shape: Shape,
    /// Material.
    pub material: Material,
}

/// The shadowed directional light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sun {
    /// Unit direction *toward* the light.
    pub direction: Vec3,
    /// Illuminance (linear RGB) on a surface facing it.
    pub illuminance: Vec3,
}

/// A point light with UE4's windowed inverse-square falloff.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLight {
    /// World position.
    pub position: Vec3,
    /// Radius where the window reaches 0, metres.
    pub radius: f32,
    /// Intensity (linear RGB): illuminance `I · falloff(d²)` at distance d.
    pub intensity: Vec3,
}

/// A named place to crop for the contact sheet: a world point (the crop is
/// centred on its projection).
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// `door`, `pipe`, `thin`, `boundary`, `emissive`; a loaded asset's material names.
    pub name: String,
    /// World point.
    pub at: Vec3,
}

/// The whole scene.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Objects; an object's index is its id (≤ 255, stored in the G-buffer).
    pub objects: Vec<Object>,
    /// The door's normal map.
    pub normal_map: NormalMap,
    /// The shadowed directional light.
    pub sun: Sun,
    /// Point lights.
    pub lights: Vec<PointLight>,
    /// Crop regions of the seed's problem cases (of a loaded asset: its
    /// largest materials).
    pub regions: Vec<Region>,
    /// The glTF asset the scene was loaded from (`objects` is then empty).
    pub asset: Option<loaded::SceneAsset>,
}

/// Default number of point lights.
pub const DEFAULT_LIGHTS: usize = 64;
/// Default seed.
pub const DEFAULT_SEED: u64 = 0xA6AA_2016;
/// Seed of the validation view ([`Scene::validation`]): other lights and
/// other bump phases than the default's.
pub const VALIDATION_SEED: u64 = 0x5EED_0F17;
/// Point lights of [`Scene::lights_heavy`]: the light uniform's capacity.
pub const HEAVY_LIGHTS: usize = 256;

fn rect(centre: Vec3, normal: Vec3, tangent: Vec3, half: Vec2) -> Shape {
    Shape::Rect { centre, normal, tangent, half }
}

fn cylinder(base: Vec3, axis: Vec3, length: f32, radius: f32, segments: u32) -> Shape {
    Shape::Cylinder { base, axis, length, radius, segments }
}

impl Scene {
    /// The default scene with `lights` point lights, deterministic from `seed`.
    pub fn default_scene(lights: usize, seed: u64) -> Scene {
        let mut objects = Vec::new();
        let mut add = |name: &str, shape: Shape, material: Material| {
            objects.push(Object { name: name.to_string(), shape, material });
        };
        add(
            "floor",
            rect(Vec3::new(0.0, 0.0, 2.5), Vec3::Y, Vec3::X, Vec2::new(8.0, 5.5)),
            Material::dielectric(Vec3::splat(0.25), 0.55),
        );
        add(
            "wall",
            rect(Vec3::new(0.0, 3.0, -3.0), Vec3::Z, Vec3::X, Vec2::new(8.0, 3.0)),
            Material::dielectric(Vec3::new(0.4, 0.38, 0.35), 0.8),
        );
        let mut door = Material::metal(Vec3::new(0.78, 0.78, 0.8), 0.3);
        door.normal_mapped = true;
        add("door", rect(Vec3::new(-1.7, 1.1, -2.95), Vec3::Z, Vec3::X, Vec2::new(0.8, 1.1)), door);
        add(
            "pipe",
            cylinder(Vec3::new(0.7, 0.0, -2.6), Vec3::Y, 6.0, 0.05, 48),
            Material::metal(Vec3::new(0.95, 0.93, 0.88), 0.12),
        );
        let rail = Material::metal(Vec3::new(0.3, 0.3, 0.32), 0.35);
        for (k, y) in [0.45f32, 0.8, 1.15].into_iter().enumerate() {
            add(&format!("rail{k}"), cylinder(Vec3::new(1.3, y, -1.2), Vec3::X, 3.2, 0.004, 8), rail);
        }
        for (k, x) in [1.3f32, 2.9, 4.5].into_iter().enumerate() {
            add(&format!("post{k}"), cylinder(Vec3::new(x, 0.0, -1.2), Vec3::Y, 1.2, 0.011, 12), rail);
        }
        let mut rug = Material::dielectric(Vec3::new(0.55, 0.12, 0.1), 0.9);
        rug.model = model::WRAPPED;
        add("rug", rect(Vec3::new(-0.9, 0.002, 0.9), Vec3::Y, Vec3::X, Vec2::new(1.3, 0.9)), rug);
        let mut strip = Material::dielectric(Vec3::ZERO, 1.0);
        strip.emissive = Vec3::new(60.0, 45.0, 30.0);
        add("strip", rect(Vec3::new(0.0, 2.8, -2.99), Vec3::Z, Vec3::X, Vec2::new(4.0, 0.012)), strip);

        let camera = Camera {
            position: Vec3::new(0.0, 1.7, 6.5),
            target: Vec3::new(0.0, 1.3, 0.0),
            up: Vec3::Y,
            fov_y: 40f32.to_radians(),
            near: 0.1,
        };
        let sun = Sun { direction: Vec3::new(0.5, 0.8, 0.6).normalize(), illuminance: Vec3::new(1.3, 1.25, 1.15) };
        let regions = vec![
            Region { name: "door".into(), at: Vec3::new(-1.7, 1.3, -2.95) },
            Region { name: "pipe".into(), at: Vec3::new(0.7, 1.6, -2.55) },
            Region { name: "thin".into(), at: Vec3::new(2.9, 0.8, -1.2) },
            Region { name: "boundary".into(), at: Vec3::new(0.4, 0.0, 0.0) },
            Region { name: "emissive".into(), at: Vec3::new(-3.0, 2.8, -2.99) },
        ];
        Scene {
            camera,
            objects,
            normal_map: NormalMap::egg_crate(256, 0.4, 5, 0.45, seed),
            sun,
            lights: point_lights(lights, seed),
            regions,
            asset: None,
        }
    }

    /// The validation view: the default scene with [`VALIDATION_SEED`]'s
    /// lights and bumps, seen from 2.4 m to the left and 1 m nearer, looking
    /// across the room at the rails. What is calibrated on the default view
    /// is judged on this one (`agaa-bench calibrate`, `report`).
    pub fn validation(lights: usize) -> Scene {
        let mut s = Scene::default_scene(lights, VALIDATION_SEED);
        s.camera.position = Vec3::new(-2.4, 1.4, 5.5);
        s.camera.target = Vec3::new(0.8, 1.1, -1.5);
        s
    }

    /// The lights-heavy variant of the default scene: [`HEAVY_LIGHTS`] point
    /// lights with 1.2× the radii (2.4–4.8 m), at a quarter of the intensity so
    /// the room is about as bright. Every 8×8 tile of the default view at
    /// 640×360 sees at least 16 of them (`report` measures and prints the
    /// counts), so lighting, not loading the samples, is most of the frame.
    pub fn lights_heavy(seed: u64) -> Scene {
        let mut s = Scene::default_scene(HEAVY_LIGHTS, seed);
        for l in &mut s.lights {
            l.radius *= 1.2;
            l.intensity *= 0.25;
        }
        s
    }

    /// A probe of Kaplanyan's filter where the surface is smooth at the
    /// pixel scale: a glossy 1.5 m cylinder (≈ 2° of normal per pixel at
    /// 160×90) in front of the wall, under the default sun. The default
    /// scene's pipe turns ~22° per pixel: the aliasing case, where the
    /// GPU's helper lanes (a facet's linear normal extrapolated) and the
    /// exact surface differ beyond first order.
    pub fn curvature_probe(seed: u64) -> Scene {
        let mut s = Scene::default_scene(0, seed);
        s.objects.retain(|o| o.name == "wall" || o.name == "floor");
        s.objects.push(Object {
            name: "drum".into(),
            shape: cylinder(Vec3::new(0.0, 0.0, -1.0), Vec3::Y, 4.0, 1.5, 96),
            material: Material::metal(Vec3::splat(0.9), 0.1),
        });
        s.regions.clear();
        s
    }

    /// The tessellated scene: triangles, three vertices each.
    pub fn vertices(&self) -> Vec<Vertex> {
        if let Some(a) = &self.asset {
            return a.0.vertices.clone();
        }
        let mut out = Vec::new();
        for (i, o) in self.objects.iter().enumerate() {
            o.shape.tessellate(i as u32, &mut out);
        }
        out
    }

    /// The axis-aligned bounds of every object.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        if let Some(a) = &self.asset {
            return a.0.bounds;
        }
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for o in &self.objects {
            let (a, b) = o.shape.bounds();
            lo = lo.min(a);
            hi = hi.max(b);
        }
        (lo, hi)
    }

    /// The sun's shadow-map projection: world → clip of an orthographic
    /// camera looking along −[`Sun::direction`] that frames [`Scene::bounds`],
    /// with wgpu's depth in `[0, 1]`; and the world size of one texel.
    pub fn shadow_view_proj(&self) -> (Mat4, f32) {
        let (lo, hi) = self.bounds();
        let centre = 0.5 * (lo + hi);
        let dir = self.sun.direction;
        let up = if dir.y.abs() > 0.99 { Vec3::Z } else { Vec3::Y };
        let view = glam::camera::rh::view::look_at_mat4(centre + dir * 50.0, centre, up);
        let mut vlo = Vec3::splat(f32::INFINITY);
        let mut vhi = Vec3::splat(f32::NEG_INFINITY);
        for k in 0..8 {
            let c = Vec3::new(
                if k & 1 == 0 { lo.x } else { hi.x },
                if k & 2 == 0 { lo.y } else { hi.y },
                if k & 4 == 0 { lo.z } else { hi.z },
            );
            let v = view.transform_point3(c);
            vlo = vlo.min(v);
            vhi = vhi.max(v);
        }
        let proj =
            glam::camera::rh::proj::directx::orthographic(vlo.x, vhi.x, vlo.y, vhi.y, -vhi.z - 1.0, -vlo.z + 1.0);
        let texel = (vhi.x - vlo.x).max(vhi.y - vlo.y) / SHADOW_MAP_SIZE as f32;
        (proj * view, texel)
    }

    /// The index of the object called `name`.
    pub fn object(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }
}

/// The scene's randomness: a xorshift64 stream (Marsaglia's 13, 7, 17)
/// from `state` (not 0), each value its top 24 bits as an f32 in [0, 1).
pub fn unit_stream(mut state: u64) -> impl FnMut() -> f32 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// `n` point lights in the room, deterministic from `seed`: positions
/// uniform in the box in front of the wall, radii 2–4 m, saturated hues of
/// intensity ~0.5, so that each covers a few tiles and the room is lit by ~5
/// of them at any point.
pub fn point_lights(n: usize, seed: u64) -> Vec<PointLight> {
    let mut unit = unit_stream(seed ^ 0xD1B5_4A32_D192_ED03);
    (0..n)
        .map(|_| {
            let position = Vec3::new(-6.0 + 12.0 * unit(), 0.2 + 3.0 * unit(), -2.8 + 5.8 * unit());
            let radius = 2.0 + 2.0 * unit();
            let h = unit() * 6.0;
            let hue = Vec3::new((h - 3.0).abs() - 1.0, 2.0 - (h - 2.0).abs(), 2.0 - (h - 4.0).abs())
                .clamp(Vec3::ZERO, Vec3::ONE);
            let intensity = (hue * 0.7 + Vec3::splat(0.3)) * (0.3 + 0.5 * unit());
            PointLight { position, radius, intensity }
        })
        .collect()
}
