//! glTF 2.0 scenes, loaded on the CPU: one [`Asset`] of world-space
//! triangles grouped by material, the materials' factors and decoded
//! images, the file's camera and its `KHR_lights_punctual` lights, ready for
//! the fill pass to upload.
//!
//! | module | what |
//! |---|---|
//! | [`sources`] | the bytes behind a URI (a file beside the glTF, a `data:` URI, the GLB blob) and the content hash |
//! | [`accessors`] | an accessor's type and byte range checked before the `gltf` crate's reader reads it |
//! | [`mesh`] | one primitive as world-space triangles: indices expanded, normals and tangents |
//! | [`tangents`] | MikkTSpace tangents where a primitive has none |
//! | [`materials`] | metallic-roughness materials and the images they use |
//! | [`images`] | PNG and JPEG decoded to 8-bit RGBA |
//! | [`nodes`] | the node tree walked: mesh instances, the camera, the lights |
//!
//! The file is user input: whatever it holds, [`load`] returns an [`Asset`]
//! or a [`LoadError`] that names the file and what failed, never a panic
//! and never a NaN. What the `gltf` crate's validation and reader would
//! panic on (an accessor whose stride is shorter than its element, a
//! POSITION accessor that does not exist) is checked before they run.
//! Not loaded: skins, morph targets, animation, texture transforms,
//! texture coordinate sets other than TEXCOORD_0, occlusion maps, and
//! points and lines (skipped, counted in [`Asset::skipped_primitives`]).

pub mod accessors;
pub mod images;
pub mod materials;
pub mod mesh;
pub mod nodes;
pub mod sources;
pub mod tangents;

use crate::scene::geometry::Vertex;
use glam::{Vec3, Vec4};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Materials an asset may have: the G-buffer stores the object id, which
/// is the material's index here, in 8 bits, and id 255 is left free.
pub const MAX_MATERIALS: usize = 255;

/// Vertices an asset may have (three per triangle): `draws` are `u32`
/// ranges, and a node graph that instances a mesh many times over must not
/// exhaust memory before the loader says so (52 bytes a vertex, so this
/// bounds the vertex array at 1.6 GiB).
pub const MAX_VERTICES: usize = 1 << 25;

/// The extensions in `extensionsRequired` that [`load`] honours; any other
/// there is a [`LoadError`] that names it.
pub const SUPPORTED_EXTENSIONS: [&str; 2] = ["KHR_lights_punctual", "KHR_materials_emissive_strength"];

/// A loaded glTF asset, in world space (every node transform applied), ready to upload.
#[derive(Debug, Clone)]
pub struct Asset {
    /// The file's name (its stem), for reports.
    pub name: String,
    /// Triangle list, three vertices per triangle (indices expanded), world
    /// space, grouped by material: `Vertex::object` is the material's index
    /// into `materials`. `normal` is unit (world space, by the inverse
    /// transpose of the node's matrix); `tangent.xyz` is a unit world-space
    /// tangent orthogonal to `normal` and `tangent.w` = ±1 its handedness
    /// (bitangent = cross(normal, tangent.xyz) · w, as glTF defines it: the
    /// direction of decreasing v, the normal map's green). Where a node's
    /// matrix has a negative determinant, w is flipped and the triangle's
    /// winding reversed, so counter-clockwise stays the front. `uv` is
    /// TEXCOORD_0 as glTF stores it (origin top-left; (0, 0) where absent).
    pub vertices: Vec<Vertex>,
    /// `draws[k]` = the range of `vertices` of material k (contiguous, in
    /// material order; empty ranges allowed).
    pub draws: Vec<Range<u32>>,
    /// The materials, the file's in its order, then glTF's default material
    /// if a primitive has none.
    pub materials: Vec<AssetMaterial>,
    /// Decoded images, 8-bit RGBA, row-major, top row first: those the
    /// materials use, in the order they first use them.
    pub images: Vec<AssetImage>,
    /// The file's first perspective camera (the lowest camera index placed
    /// by a node of the scene), world space; orthographic ones are ignored.
    pub camera: Option<AssetCamera>,
    /// `KHR_lights_punctual` lights placed by the scene's nodes, world space.
    pub lights: Vec<AssetLight>,
    /// World-space axis-aligned bounds of `vertices`: (min, max).
    pub bounds: (Vec3, Vec3),
    /// A 64-bit FNV-1a hash of the file's bytes and of every external file
    /// it read (buffers, then images), in the order read, each preceded by
    /// its length: a cache key that changes when any input changes.
    pub content_hash: u64,
    /// Primitives not drawn because their mode is points or lines.
    pub skipped_primitives: usize,
    /// Triangles dropped because their world-space area is zero.
    pub degenerate_triangles: usize,
}

/// A metallic-roughness material, its factors and the [`Asset::images`]
/// its textures read (all through TEXCOORD_0).
#[derive(Debug, Clone, PartialEq)]
pub struct AssetMaterial {
    /// The material's name, or `material{k}` (`default` for glTF's default).
    pub name: String,
    /// Linear base color and alpha, each in [0, 1].
    pub base_color_factor: Vec4,
    /// Metallic in [0, 1].
    pub metallic_factor: f32,
    /// Perceptual roughness in [0, 1].
    pub roughness_factor: f32,
    /// Linear emissive, times `KHR_materials_emissive_strength` if present.
    pub emissive_factor: Vec3,
    /// Base color texture: index into [`Asset::images`] (sRGB-encoded).
    pub base_color: Option<usize>,
    /// Metallic-roughness texture: G = roughness, B = metallic (linear).
    pub metallic_roughness: Option<usize>,
    /// Tangent-space normal map (linear, n = 2c − 1, +Y toward decreasing v).
    pub normal: Option<usize>,
    /// The normal map's scale on its x and y.
    pub normal_scale: f32,
    /// Emissive texture (sRGB-encoded).
    pub emissive: Option<usize>,
    /// `Some(cutoff)` for alphaMode MASK (default 0.5); `None` for OPAQUE,
    /// and for BLEND too: the G-buffer holds one surface per sample, so a
    /// blended surface is drawn opaque.
    pub alpha_cutoff: Option<f32>,
    /// Whether back faces are drawn (and lit with the normal flipped).
    pub double_sided: bool,
}

/// A decoded image: 8-bit RGBA, row-major, top row first.
#[derive(Clone, PartialEq)]
pub struct AssetImage {
    /// Width in pixels (≥ 1).
    pub width: u32,
    /// Height in pixels (≥ 1).
    pub height: u32,
    /// `4 · width · height` bytes.
    pub rgba: Vec<u8>,
}

impl std::fmt::Debug for AssetImage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "AssetImage {{ {}×{}, {} bytes }}", self.width, self.height, self.rgba.len())
    }
}

/// A perspective camera placed by its node, world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AssetCamera {
    /// Eye position.
    pub position: Vec3,
    /// `position` + the node's unit −Z (the view direction).
    pub target: Vec3,
    /// The node's unit +Y.
    pub up: Vec3,
    /// Vertical field of view, radians, in (0, π).
    pub fov_y: f32,
    /// Near plane distance (> 0).
    pub near: f32,
}

/// A `KHR_lights_punctual` light placed by its node, world space. Spot
/// lights are loaded as point lights (their cone dropped): the bench has
/// no spot light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AssetLight {
    /// A directional light, which shines along its node's −Z.
    Directional {
        /// Unit direction toward the light: the node's +Z, world space.
        direction: Vec3,
        /// Color × intensity (lux).
        illuminance: Vec3,
    },
    /// A point (or spot) light at its node's origin.
    Point {
        /// World position.
        position: Vec3,
        /// Color × intensity (candela).
        intensity: Vec3,
        /// The file's range, where it gives a positive finite one.
        range: Option<f32>,
    },
}

/// What cannot be loaded: the file, and one line on what failed, e.g.
/// `scenes/helmet.gltf: image 2 (Default_normal.jpg): No such file or directory`.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadError {
    /// The file [`load`] was given.
    pub file: PathBuf,
    /// What failed, short and concrete.
    pub what: String,
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.file.display(), self.what)
    }
}

impl std::error::Error for LoadError {}

/// Loads the glTF 2.0 file at `path` (`.gltf` with its buffers and images,
/// or `.glb`): the default scene (else the first, else every root node),
/// every mesh with its node's transform, as [`Asset`] documents.
///
/// Errors: the file or a file it names cannot be read; it is neither
/// glTF JSON nor GLB, or invalid; it requires an extension outside
/// [`SUPPORTED_EXTENSIONS`]; an image is neither PNG nor JPEG; an accessor
/// or index is out of range; a primitive has no POSITION or a non-finite
/// one; more than [`MAX_MATERIALS`] materials or [`MAX_VERTICES`]
/// vertices; no triangle to draw.
pub fn load(path: &Path) -> Result<Asset, LoadError> {
    let fail = |what: String| LoadError { file: path.to_path_buf(), what };
    let bytes = std::fs::read(path).map_err(|e| fail(sources::io_text(&e)))?;
    // Every panic the loader's dependencies are known to have on bad input
    // is checked for before the call that would raise it; this turns one
    // not known yet into the same one-line error.
    let loaded = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| load_bytes(path, &bytes)));
    match loaded {
        Ok(result) => result.map_err(fail),
        Err(_) => Err(fail("the loader failed on this file (a panic in a dependency)".to_string())),
    }
}

/// [`load`] on the file's bytes, with errors as bare text.
fn load_bytes(path: &Path, bytes: &[u8]) -> Result<Asset, String> {
    let mut hash = sources::Fnv1a::new();
    hash.write_file(bytes);
    let dir = path.parent().unwrap_or(Path::new("."));
    let gltf = parse(bytes)?;
    let doc = &gltf.document;

    let (mut materials, image_refs) = materials::convert(doc)?;
    let buffers = sources::load_buffers(doc, gltf.blob.as_deref(), dir, &mut hash)?;
    // Every image read before any is decoded: a missing file fails at once.
    let mut encoded = Vec::with_capacity(image_refs.len());
    for &i in &image_refs {
        let uri = doc.as_json().images.get(i).and_then(|image| image.uri.as_deref());
        let label = sources::label("image", i, uri);
        let read = images::read(doc, i, &buffers, dir, &mut hash).map_err(|e| format!("{label}: {e}"))?;
        encoded.push((label, read));
    }
    let images = encoded
        .into_iter()
        .map(|(label, e)| images::decode(&e.bytes, e.mime.as_deref()).map_err(|e| format!("{label}: {e}")))
        .collect::<Result<Vec<_>, _>>()?;

    let walk = nodes::walk(doc)?;
    let default_material = materials.len();
    let mut buckets: Vec<Vec<Vertex>> = vec![Vec::new(); materials.len()];
    let (mut total, mut skipped, mut degenerate) = (0usize, 0usize, 0usize);
    for placed in &walk.meshes {
        for primitive in placed.mesh.primitives() {
            if !mesh::has_triangles(primitive.mode()) {
                skipped += 1;
                continue;
            }
            let k = primitive.material().index().unwrap_or(default_material);
            if k == materials.len() {
                materials.push(materials::default_material());
                buckets.push(Vec::new());
            }
            let bucket = &mut buckets[k];
            let before = bucket.len();
            degenerate += mesh::append(&primitive, placed, &buffers, k as u32, bucket)?;
            total += bucket.len() - before;
            if total > MAX_VERTICES {
                return Err(format!("more than {MAX_VERTICES} vertices"));
            }
        }
    }
    if materials.len() > MAX_MATERIALS {
        return Err(format!("{} materials: at most {MAX_MATERIALS}", materials.len()));
    }
    if total == 0 {
        return Err("no triangles to draw".to_string());
    }

    let mut vertices = Vec::with_capacity(total);
    let mut draws = Vec::with_capacity(buckets.len());
    for bucket in buckets {
        let start = vertices.len() as u32;
        vertices.extend(bucket);
        draws.push(start..vertices.len() as u32);
    }
    let mut bounds = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for v in &vertices {
        let p = Vec3::from(v.position);
        bounds = (bounds.0.min(p), bounds.1.max(p));
    }
    let name = path.file_stem().map_or_else(|| "scene".to_string(), |s| s.to_string_lossy().into_owned());
    Ok(Asset {
        name,
        vertices,
        draws,
        materials,
        images,
        camera: walk.camera,
        lights: walk.lights,
        bounds,
        content_hash: hash.finish(),
        skipped_primitives: skipped,
        degenerate_triangles: degenerate,
    })
}

/// The document and GLB blob of `bytes`, validated: the required
/// extensions first (so that an unsupported one is named, not reported as
/// invalid), then the `gltf` crate's checks.
fn parse(bytes: &[u8]) -> Result<gltf::Gltf, String> {
    // gltf 1.4 subtracts the header's size from its length unchecked.
    if bytes.starts_with(b"glTF")
        && bytes.len() >= 12
        && u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) < 12
    {
        return Err("not glTF: the GLB header's length is shorter than the header".to_string());
    }
    let gltf = gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| format!("not glTF: {e}"))?;
    let root = gltf.document.as_json();
    let unsupported: Vec<&str> =
        root.extensions_required.iter().map(String::as_str).filter(|e| !SUPPORTED_EXTENSIONS.contains(e)).collect();
    if !unsupported.is_empty() {
        return Err(format!("requires {}, which is not supported", unsupported.join(", ")));
    }
    // gltf-json's POSITION check indexes the accessors unchecked.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let position = primitive.attributes.get(&gltf::json::validation::Checked::Valid(gltf::Semantic::Positions));
            match position {
                None => return Err(format!("mesh {m} primitive {p}: no POSITION")),
                Some(i) if i.value() >= root.accessors.len() => {
                    return Err(format!("mesh {m} primitive {p}: POSITION accessor {} does not exist", i.value()));
                }
                Some(_) => {}
            }
        }
    }
    validate(root)?;
    Ok(gltf)
}

/// gltf-json's validation, less its demand that POSITION accessors carry
/// `min` and `max` (some exporters omit them, and the loader computes the
/// bounds itself). The first few problems, on one line.
fn validate(root: &gltf::json::Root) -> Result<(), String> {
    use gltf::json::validation::Validate;
    let mut problems = Vec::new();
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let path = path().0;
        if !(path.ends_with("[\"POSITION\"].min") || path.ends_with("[\"POSITION\"].max")) {
            problems.push(format!("{path}: {error}"));
        }
    });
    /// Problems listed in the message; the rest are counted.
    const SHOWN: usize = 3;
    match problems.len() {
        0 => Ok(()),
        n if n <= SHOWN => Err(format!("invalid glTF: {}", problems.join("; "))),
        n => Err(format!("invalid glTF: {}; and {} more", problems[..SHOWN].join("; "), n - SHOWN)),
    }
}
