//! The glTF loader (bench/src/scene/gltf) on files these tests write: a
//! quad of two triangles placed by a node, as `.gltf` (data: URI buffer,
//! PNG beside it) and as `.glb` (written chunk by chunk), each value
//! checked against one worked out by hand; and every error case, by the
//! line it prints.

use agaa_bench::scene::gltf::{AssetLight, images, load, mesh, sources};
use glam::{Vec3, Vec4};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// A folder of its own under the system's temporary one, removed when
/// the test passes (kept for a look when it fails).
struct TempDir(PathBuf);

impl std::ops::Deref for TempDir {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn temp_dir(name: &str) -> TempDir {
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("agaa-gltf-{}-{k}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    TempDir(dir)
}

/// Base64 (RFC 4648, padded), written out independently of the loader's decoder.
fn base64(bytes: &[u8]) -> String {
    let abc = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n =
            (u32::from(c[0]) << 16) | (u32::from(*c.get(1).unwrap_or(&0)) << 8) | u32::from(*c.get(2).unwrap_or(&0));
        for k in 0..4 {
            s.push(if k <= c.len() { abc[(n >> (18 - 6 * k) & 63) as usize] as char } else { '=' });
        }
    }
    s
}

/// FNV-1a 64 of each file's length (u64 LE) then bytes, in order.
fn fnv(files: &[&[u8]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for f in files {
        for &b in (f.len() as u64).to_le_bytes().iter().chain(f.iter()) {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    h
}

/// An 8-bit PNG of `color` from raw rows.
fn png(
    width: u32,
    height: u32,
    color: png::ColorType,
    depth: png::BitDepth,
    data: &[u8],
    palette: Option<(&[u8], &[u8])>,
) -> Vec<u8> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, width, height);
    enc.set_color(color);
    enc.set_depth(depth);
    if let Some((plte, trns)) = palette {
        enc.set_palette(plte.to_vec());
        enc.set_trns(trns.to_vec());
    }
    enc.write_header().unwrap().write_image_data(data).unwrap();
    out
}

/// The quad's 2×2 RGBA texture: red, green / blue, half-transparent white.
const TEXELS: [u8; 16] = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128];

fn texture(texels: &[u8; 16]) -> Vec<u8> {
    png(2, 2, png::ColorType::Rgba, png::BitDepth::Eight, texels, None)
}

/// The quad, 2 × 1 in its node's XY plane, facing +Z, its image upright on
/// it: glTF's uv origin is the top-left, so the bottom corners have v = 1.
const POSITIONS: [[f32; 3]; 4] = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
const UPRIGHT: [[f32; 2]; 4] = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
/// The same image mirrored left to right: u runs along −X.
const MIRRORED: [[f32; 2]; 4] = [[1.0, 1.0], [0.0, 1.0], [0.0, 0.0], [1.0, 0.0]];

/// The node of the main cases: T = (10, 20, 30), R = 90° about +Y, so
/// (x, y, z) ↦ (10 + z, 20 + y, 30 − x).
const NODE: &str = r#""translation": [10, 20, 30], "rotation": [0, 0.70710677, 0, 0.70710677]"#;

/// Where the quad's image comes from.
#[derive(Clone)]
enum Image {
    None,
    /// A file beside the glTF, by this URI (with a mime type, or none).
    Uri(&'static str, Option<&'static str>),
    /// A buffer view of these PNG bytes.
    View(Vec<u8>),
}

/// One file's content, each field a case's knob.
#[derive(Clone)]
struct Quad {
    normals: bool,
    /// Every vertex's NORMAL.
    normal: [f32; 3],
    tangents: bool,
    uvs: Option<[[f32; 2]; 4]>,
    indices: Option<Vec<u16>>,
    mode: u32,
    node: String,
    image: Image,
    /// Root members ahead of the others, each with its trailing comma.
    root: String,
    /// Nodes after the quad's, all roots of the scene.
    more_nodes: Vec<String>,
    /// Untextured materials after the quad's.
    more_materials: usize,
    /// A point primitive after the quad's.
    points_too: bool,
}

impl Default for Quad {
    fn default() -> Quad {
        Quad {
            normals: true,
            normal: [0.0, 0.0, 1.0],
            tangents: true,
            uvs: Some(UPRIGHT),
            indices: Some(vec![0, 1, 2, 0, 2, 3]),
            mode: 4,
            node: NODE.to_string(),
            image: Image::Uri("tex%20ture.png", None),
            root: String::new(),
            more_nodes: Vec::new(),
            more_materials: 0,
            points_too: false,
        }
    }
}

impl Quad {
    /// The JSON and the one buffer's bytes; the buffer is a data: URI
    /// unless `glb` (then the GLB's BIN chunk).
    fn build(&self, glb: bool) -> (String, Vec<u8>) {
        let mut bin = Vec::new();
        let (mut views, mut accessors, mut attributes) = (Vec::new(), Vec::new(), Vec::new());
        let mut view = |bin: &mut Vec<u8>, bytes: &[u8]| {
            views.push(format!(r#"{{"buffer": 0, "byteOffset": {}, "byteLength": {}}}"#, bin.len(), bytes.len()));
            bin.extend_from_slice(bytes);
            bin.resize(bin.len().next_multiple_of(4), 0);
            views.len() - 1
        };
        let floats = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
        let mut attribute = |bin: &mut Vec<u8>, name: &str, ty: &str, values: Vec<f32>, extra: &str| {
            let v = view(bin, &floats(&values));
            accessors
                .push(format!(r#"{{"bufferView": {v}, "componentType": 5126, "count": 4, "type": "{ty}"{extra}}}"#));
            attributes.push(format!(r#""{name}": {}"#, accessors.len() - 1));
        };
        let minmax = r#", "min": [0, 0, 0], "max": [2, 1, 0]"#;
        attribute(&mut bin, "POSITION", "VEC3", POSITIONS.concat(), minmax);
        if self.normals {
            attribute(&mut bin, "NORMAL", "VEC3", self.normal.repeat(4), "");
        }
        if self.tangents {
            attribute(&mut bin, "TANGENT", "VEC4", [1.0, 0.0, 0.0, 1.0].repeat(4), "");
        }
        if let Some(uv) = self.uvs {
            attribute(&mut bin, "TEXCOORD_0", "VEC2", uv.concat(), "");
        }
        let mut primitive =
            format!(r#""attributes": {{{}}}, "material": 0, "mode": {}"#, attributes.join(", "), self.mode);
        if let Some(ix) = &self.indices {
            let bytes: Vec<u8> = ix.iter().flat_map(|i| i.to_le_bytes()).collect();
            let v = view(&mut bin, &bytes);
            accessors.push(format!(
                r#"{{"bufferView": {v}, "componentType": 5123, "count": {}, "type": "SCALAR"}}"#,
                ix.len()
            ));
            primitive += &format!(r#", "indices": {}"#, accessors.len() - 1);
        }
        if self.points_too {
            primitive += r#"}, {"attributes": {"POSITION": 0}, "mode": 0"#;
        }
        let images = match &self.image {
            Image::None => String::new(),
            Image::Uri(uri, None) => format!(r#"{{"uri": "{uri}"}}"#),
            Image::Uri(uri, Some(mime)) => format!(r#"{{"uri": "{uri}", "mimeType": "{mime}"}}"#),
            Image::View(png) => format!(r#"{{"bufferView": {}, "mimeType": "image/png"}}"#, view(&mut bin, png)),
        };
        let textured = !images.is_empty();
        let tex = |slot: &str, more: &str| {
            if textured { format!(r#", "{slot}": {{"index": 0{more}}}"#) } else { String::new() }
        };
        let mut materials = vec![format!(
            r#"{{"name": "panel", "pbrMetallicRoughness": {{"baseColorFactor": [0.5, 0.25, 0.125, 1.0],
            "metallicFactor": 0.75, "roughnessFactor": 0.375{}{}}}{}, "emissiveFactor": [0.1, 0.2, 0.3],
            "extensions": {{"KHR_materials_emissive_strength": {{"emissiveStrength": 4.0}}}},
            "alphaMode": "MASK", "alphaCutoff": 0.25, "doubleSided": true}}"#,
            tex("baseColorTexture", ""),
            tex("metallicRoughnessTexture", ""),
            tex("normalTexture", r#", "scale": 0.5"#)
        )];
        materials.extend((0..self.more_materials).map(|k| format!(r#"{{"name": "extra{k}"}}"#)));
        let buffer = if glb {
            format!(r#"{{"byteLength": {}}}"#, bin.len())
        } else {
            format!(
                r#"{{"byteLength": {}, "uri": "data:application/octet-stream;base64,{}"}}"#,
                bin.len(),
                base64(&bin)
            )
        };
        let mut nodes = vec![format!(r#"{{"mesh": 0, {}}}"#, self.node)];
        nodes.extend(self.more_nodes.iter().cloned());
        let roots: Vec<String> = (0..nodes.len()).map(|k| k.to_string()).collect();
        let json = format!(
            r#"{{"asset": {{"version": "2.0"}}, {} "extensionsUsed": ["KHR_materials_emissive_strength"],
            "scene": 0, "scenes": [{{"nodes": [{}]}}], "nodes": [{}],
            "meshes": [{{"primitives": [{{{primitive}}}]}}], "materials": [{}],
            {} "buffers": [{buffer}], "bufferViews": [{}], "accessors": [{}]}}"#,
            self.root,
            roots.join(", "),
            nodes.join(", "),
            materials.join(", "),
            if textured { format!(r#""textures": [{{"source": 0}}], "images": [{images}],"#) } else { String::new() },
            views.join(", "),
            accessors.join(", ")
        );
        (json, bin)
    }

    /// Writes `name.gltf` into `dir` (the image file is the caller's).
    fn write_gltf(&self, dir: &Path, name: &str) -> PathBuf {
        let path = dir.join(format!("{name}.gltf"));
        std::fs::write(&path, self.build(false).0).unwrap();
        path
    }

    /// Writes `name.glb` into `dir`: the 12-byte header, the JSON chunk
    /// padded with spaces, the BIN chunk padded with zeros (glTF 2.0 §4.4).
    fn write_glb(&self, dir: &Path, name: &str) -> PathBuf {
        let (json, mut bin) = self.build(true);
        let mut json = json.into_bytes();
        json.resize(json.len().next_multiple_of(4), b' ');
        bin.resize(bin.len().next_multiple_of(4), 0);
        let total = 12 + 8 + json.len() + 8 + bin.len();
        let mut out = Vec::new();
        out.extend_from_slice(b"glTF");
        out.extend(2u32.to_le_bytes());
        out.extend((total as u32).to_le_bytes());
        out.extend((json.len() as u32).to_le_bytes());
        out.extend(0x4E4F_534Au32.to_le_bytes());
        out.extend(&json);
        out.extend((bin.len() as u32).to_le_bytes());
        out.extend(0x004E_4942u32.to_le_bytes());
        out.extend(&bin);
        let path = dir.join(format!("{name}.glb"));
        std::fs::write(&path, out).unwrap();
        path
    }
}

fn close(a: impl Into<Vec4>, b: impl Into<Vec4>) -> bool {
    (a.into() - b.into()).abs().max_element() < 1e-5
}

/// The main quad's world-space expectations, worked out from [`NODE`]:
/// positions (10 + z, 20 + y, 30 − x), normal +Z ↦ +X, tangent +X ↦ −Z.
fn check_main_quad(asset: &agaa_bench::scene::gltf::Asset) {
    let world = [[10.0, 20.0, 30.0], [10.0, 20.0, 28.0], [10.0, 21.0, 28.0], [10.0, 21.0, 30.0]];
    let order = [0, 1, 2, 0, 2, 3];
    assert_eq!(asset.vertices.len(), 6);
    for (v, &i) in asset.vertices.iter().zip(&order) {
        assert!(
            close(Vec3::from(v.position).extend(0.0), Vec3::from(world[i]).extend(0.0)),
            "{:?} vs {:?}",
            v.position,
            world[i]
        );
        assert!(close(Vec3::from(v.normal).extend(0.0), Vec4::new(1.0, 0.0, 0.0, 0.0)), "normal {:?}", v.normal);
        assert!(close(v.tangent, [0.0, 0.0, -1.0, 1.0]), "tangent {:?}", v.tangent);
        assert_eq!(v.uv, UPRIGHT[i]);
        assert_eq!(v.object, 0);
    }
    assert_eq!(asset.draws, vec![0..6]);
    assert!(close(asset.bounds.0.extend(0.0), Vec4::new(10.0, 20.0, 28.0, 0.0)), "{:?}", asset.bounds);
    assert!(close(asset.bounds.1.extend(0.0), Vec4::new(10.0, 21.0, 30.0, 0.0)), "{:?}", asset.bounds);
    let m = &asset.materials[0];
    assert_eq!(asset.materials.len(), 1);
    assert_eq!(m.name, "panel");
    assert_eq!(m.base_color_factor, Vec4::new(0.5, 0.25, 0.125, 1.0));
    assert_eq!((m.metallic_factor, m.roughness_factor, m.normal_scale), (0.75, 0.375, 0.5));
    assert!(close(m.emissive_factor.extend(0.0), Vec4::new(0.4, 0.8, 1.2, 0.0)), "{}", m.emissive_factor);
    assert_eq!((m.base_color, m.metallic_roughness, m.normal, m.emissive), (Some(0), Some(0), Some(0), None));
    assert_eq!((m.alpha_cutoff, m.double_sided), (Some(0.25), true));
    assert_eq!(asset.images.len(), 1);
    assert_eq!((asset.images[0].width, asset.images[0].height), (2, 2));
    assert_eq!(asset.images[0].rgba, TEXELS);
    assert_eq!(
        (asset.camera, asset.lights.len(), asset.skipped_primitives, asset.degenerate_triangles),
        (None, 0, 0, 0)
    );
}

#[test]
fn a_gltf_quad_loads_in_world_space_with_its_material_and_image() {
    let dir = temp_dir("quad");
    std::fs::write(dir.join("tex ture.png"), texture(&TEXELS)).unwrap();
    let file = Quad::default().write_gltf(&dir, "quad");
    let asset = load(&file).unwrap();
    assert_eq!(asset.name, "quad");
    check_main_quad(&asset);
    let gltf_bytes = std::fs::read(&file).unwrap();
    assert_eq!(asset.content_hash, fnv(&[&gltf_bytes, &texture(&TEXELS)]), "the file, then the image it read");
    assert_eq!(load(&file).unwrap().content_hash, asset.content_hash, "the same files, the same hash");
    let mut changed = TEXELS;
    changed[5] = 254;
    std::fs::write(dir.join("tex ture.png"), texture(&changed)).unwrap();
    let again = load(&file).unwrap();
    assert_ne!(again.content_hash, asset.content_hash, "one texel changed");
    assert_eq!(again.images[0].rgba[5], 254);
}

#[test]
fn a_glb_quad_with_its_image_in_a_buffer_view_loads_the_same() {
    let dir = temp_dir("glb");
    let quad = Quad { image: Image::View(texture(&TEXELS)), ..Quad::default() };
    let file = quad.write_glb(&dir, "quad");
    let asset = load(&file).unwrap();
    check_main_quad(&asset);
    assert_eq!(asset.content_hash, fnv(&[&std::fs::read(&file).unwrap()]), "no file but the GLB");
    let mut changed = TEXELS;
    changed[0] = 7;
    let other = Quad { image: Image::View(texture(&changed)), ..Quad::default() }.write_glb(&dir, "other");
    assert_ne!(load(&other).unwrap().content_hash, asset.content_hash);
}

#[test]
fn a_mirroring_node_reverses_the_winding_and_flips_w() {
    // S = (−1, 1, 1): (x, y, z) ↦ (−x, y, z); the inverse transpose keeps
    // +Z, the tangent +X ↦ −X, and cross(n, t)·w must stay +Y (image up).
    let dir = temp_dir("mirror");
    let quad = Quad { node: r#""scale": [-1, 1, 1]"#.into(), image: Image::None, ..Quad::default() };
    let asset = load(&quad.write_gltf(&dir, "mirror")).unwrap();
    let expect =
        [[0.0, 0.0, 0.0], [-2.0, 1.0, 0.0], [-2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-2.0, 1.0, 0.0]];
    for (v, p) in asset.vertices.iter().zip(expect) {
        assert!(close(Vec3::from(v.position).extend(0.0), Vec3::from(p).extend(0.0)), "{:?} vs {p:?}", v.position);
        assert_eq!(v.normal, [0.0, 0.0, 1.0]);
        assert_eq!(v.tangent, [-1.0, 0.0, 0.0, -1.0]);
    }
    for t in asset.vertices.chunks(3) {
        let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(t[k].position));
        assert!((b - a).cross(c - a).z > 0.0, "counter-clockwise seen from the normal's side");
    }
}

#[test]
fn a_non_uniform_scale_takes_normals_by_the_inverse_transpose() {
    // S = (2, 1, 1) and NORMAL (1, 0, 1)/√2: S⁻ᵀ n ∝ (0.5, 0, 1), unit
    // (1, 0, 2)/√5; the tangent S (1, 0, 0) = (2, 0, 0) less its part along
    // n is (1.6, 0, −0.8), unit (2, 0, −1)/√5.
    let dir = temp_dir("scale");
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let quad =
        Quad { node: r#""scale": [2, 1, 1]"#.into(), normal: [h, 0.0, h], image: Image::None, ..Quad::default() };
    let asset = load(&quad.write_gltf(&dir, "scale")).unwrap();
    let r5 = 5f32.sqrt();
    assert_eq!(asset.bounds, (Vec3::ZERO, Vec3::new(4.0, 1.0, 0.0)));
    for v in &asset.vertices {
        assert!(close(Vec3::from(v.normal).extend(0.0), Vec4::new(1.0 / r5, 0.0, 2.0 / r5, 0.0)), "{:?}", v.normal);
        assert!(close(v.tangent, [2.0 / r5, 0.0, -1.0 / r5, 1.0]), "{:?}", v.tangent);
    }
}

#[test]
fn mikktspace_tangents_follow_the_uv_layout() {
    // No TANGENT: the tangent is ∂p/∂u, (1, 0, 0) ↦ (0, 0, −1) for the
    // upright image, w = +1 since cross(n, t) = +Y is up the image; the
    // mirrored image's tangent is −X ↦ +Z, with w = −1.
    let dir = temp_dir("mikk");
    for (uvs, tangent) in [(UPRIGHT, [0.0, 0.0, -1.0, 1.0]), (MIRRORED, [0.0, 0.0, 1.0, -1.0])] {
        let quad = Quad { tangents: false, uvs: Some(uvs), image: Image::None, ..Quad::default() };
        let asset = load(&quad.write_gltf(&dir, "mikk")).unwrap();
        for v in &asset.vertices {
            assert!(close(v.tangent, tangent), "{:?} vs {tangent:?} for uvs {uvs:?}", v.tangent);
        }
    }
    // No TEXCOORD_0 either: any unit tangent orthogonal to the normal, w = +1.
    let quad = Quad { tangents: false, uvs: None, image: Image::None, ..Quad::default() };
    for v in &load(&quad.write_gltf(&dir, "plain")).unwrap().vertices {
        let (t, n) = (Vec4::from(v.tangent).truncate(), Vec3::from(v.normal));
        assert!((t.length() - 1.0).abs() < 1e-6 && t.dot(n).abs() < 1e-6 && v.tangent[3] == 1.0, "{:?}", v.tangent);
        assert_eq!(v.uv, [0.0, 0.0]);
    }
}

#[test]
fn strips_fans_flat_normals_degenerate_triangles_and_points() {
    assert_eq!(mesh::triangles(gltf::mesh::Mode::TriangleStrip, &[0, 1, 3, 2]), vec![[0, 1, 3], [1, 2, 3]]);
    assert_eq!(mesh::triangles(gltf::mesh::Mode::TriangleFan, &[0, 1, 2, 3]), vec![[1, 2, 0], [2, 3, 0]]);
    let dir = temp_dir("modes");
    // A strip and a fan of the quad, without NORMAL: each triangle's flat
    // normal is the world +X, and its winding agrees with it.
    for (mode, indices) in [(5, vec![0, 1, 3, 2]), (6, vec![0, 1, 2, 3])] {
        let quad = Quad { mode, indices: Some(indices), normals: false, image: Image::None, ..Quad::default() };
        let asset = load(&quad.write_gltf(&dir, "strip")).unwrap();
        assert_eq!(asset.vertices.len(), 6, "mode {mode}");
        for t in asset.vertices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(t[k].position));
            assert!((b - a).cross(c - a).normalize().abs_diff_eq(Vec3::X, 1e-6), "mode {mode}");
            assert!(t.iter().all(|v| Vec3::from(v.normal).abs_diff_eq(Vec3::X, 1e-6)), "mode {mode}");
        }
    }
    // A zero-area triangle beside the two: dropped and counted.
    let quad = Quad { indices: Some(vec![0, 1, 2, 0, 2, 3, 1, 1, 2]), image: Image::None, ..Quad::default() };
    let asset = load(&quad.write_gltf(&dir, "degenerate")).unwrap();
    assert_eq!((asset.vertices.len(), asset.degenerate_triangles), (6, 1));
    // A point primitive beside the quad's: skipped, counted; alone: nothing to draw.
    let quad = Quad { points_too: true, image: Image::None, ..Quad::default() };
    let asset = load(&quad.write_gltf(&dir, "both")).unwrap();
    assert_eq!((asset.vertices.len(), asset.skipped_primitives), (6, 1));
    let quad = Quad { mode: 0, image: Image::None, ..Quad::default() };
    let err = load(&quad.write_gltf(&dir, "points")).unwrap_err().to_string();
    assert!(err.contains("points.gltf") && err.contains("no triangles to draw"), "{err}");
}

#[test]
fn the_first_perspective_camera_and_the_lights_are_placed_by_their_nodes() {
    let dir = temp_dir("camera");
    let quad = Quad {
        image: Image::None,
        root:
            r#""cameras": [{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}},
            {"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05}}],
            "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 4},
            {"type": "point", "intensity": 10, "range": 20},
            {"type": "spot", "spot": {"outerConeAngle": 0.5}}]}},"#
                .into(),
        more_nodes: vec![
            r#"{"camera": 0}"#.into(),
            format!(r#"{{"camera": 1, {NODE}}}"#),
            r#"{"rotation": [-0.70710677, 0, 0, 0.70710677], "extensions": {"KHR_lights_punctual": {"light": 0}}}"#
                .into(),
            r#"{"translation": [0, 5, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}}"#.into(),
            r#"{"translation": [1, 1, 1], "extensions": {"KHR_lights_punctual": {"light": 2}}}"#.into(),
        ],
        ..Quad::default()
    };
    let asset = load(&quad.write_gltf(&dir, "camera")).unwrap();
    // Camera 1 at (10, 20, 30); its −Z ↦ −X, so it looks at (9, 20, 30).
    let c = asset.camera.expect("the perspective camera");
    assert!(close(c.position.extend(0.0), Vec4::new(10.0, 20.0, 30.0, 0.0)), "{c:?}");
    assert!(close(c.target.extend(0.0), Vec4::new(9.0, 20.0, 30.0, 0.0)), "{c:?}");
    assert!(close(c.up.extend(0.0), Vec4::new(0.0, 1.0, 0.0, 0.0)), "{c:?}");
    assert_eq!((c.fov_y, c.near), (0.8, 0.05));
    // −90° about X takes +Z to +Y: the sun is overhead, shining down.
    let AssetLight::Directional { direction, illuminance } = asset.lights[0] else { panic!("{:?}", asset.lights) };
    assert!(close(direction.extend(0.0), Vec4::new(0.0, 1.0, 0.0, 0.0)), "{direction}");
    assert_eq!(illuminance, Vec3::new(4.0, 2.0, 1.0));
    let point = |position: Vec3, intensity: f32, range| AssetLight::Point {
        position,
        intensity: Vec3::splat(intensity),
        range,
    };
    assert_eq!(asset.lights[1..], [point(Vec3::new(0.0, 5.0, 0.0), 10.0, Some(20.0)), point(Vec3::ONE, 1.0, None)]);
}

#[test]
fn base64_and_percent_decoding() {
    let cases: [(&str, &[u8]); 6] =
        [("", b""), ("Zg==", b"f"), ("Zm8=", b"fo"), ("Zm9v", b"foo"), ("Zm9vYg", b"foob"), ("Zm9vYmFy", b"foobar")];
    for (text, bytes) in cases {
        assert_eq!(sources::decode_base64(text).as_deref(), Some(bytes), "{text}");
    }
    let all: Vec<u8> = (0..=255).collect();
    assert_eq!(sources::decode_base64(&base64(&all)), Some(all));
    for bad in ["Z", "Zg=a", "Zm9v!", "Zg==="] {
        assert_eq!(sources::decode_base64(bad), None, "{bad}");
    }
    assert_eq!(sources::percent_decode("tex%20ture.png").as_deref(), Some(&b"tex ture.png"[..]));
    assert_eq!(sources::percent_decode("a%2"), None);
}

/// A baseline JPEG of one 8×8 block per component, each component the
/// constant `levels[c]`: quantization 1, so its DC coefficient is
/// 8 (level − 128) and every AC one 0; the DC categories share 2-bit
/// Huffman codes, the AC table holds EOB alone (ITU T.81 §F.1.2).
fn flat_jpeg(levels: &[u8]) -> Vec<u8> {
    let mut out = vec![0xFF, 0xD8];
    let segment = |out: &mut Vec<u8>, marker: u8, body: &[u8]| {
        out.extend([0xFF, marker]);
        out.extend(((body.len() + 2) as u16).to_be_bytes());
        out.extend(body);
    };
    segment(&mut out, 0xDB, &[[0u8].as_slice(), &[1; 64]].concat());
    let ids = 1..=levels.len() as u8;
    let sof: Vec<u8> =
        [8, 0, 8, 0, 8, levels.len() as u8].into_iter().chain(ids.clone().flat_map(|c| [c, 0x11, 0])).collect();
    segment(&mut out, 0xC0, &sof);
    let dc: Vec<i32> = levels.iter().map(|&l| 8 * (i32::from(l) - 128)).collect();
    let category = |d: i32| 32 - d.unsigned_abs().leading_zeros();
    let mut cats: Vec<u8> = dc.iter().map(|&d| category(d) as u8).collect();
    cats.sort();
    cats.dedup();
    let counts = |k: usize, n: u8| (0..16).map(move |i| if i == k { n } else { 0 });
    segment(
        &mut out,
        0xC4,
        &[0x00].into_iter().chain(counts(1, cats.len() as u8)).chain(cats.clone()).collect::<Vec<_>>(),
    );
    segment(&mut out, 0xC4, &[0x10].into_iter().chain(counts(0, 1)).chain([0x00]).collect::<Vec<_>>());
    let sos: Vec<u8> = [levels.len() as u8].into_iter().chain(ids.flat_map(|c| [c, 0x00])).chain([0, 63, 0]).collect();
    segment(&mut out, 0xDA, &sos);
    let mut bits = Vec::new();
    let mut put = |value: u32, n: u32| (0..n).rev().for_each(|k| bits.push(value >> k & 1 == 1));
    for &d in &dc {
        let c = category(d);
        put(cats.iter().position(|&x| u32::from(x) == c).unwrap() as u32, 2);
        put(if d < 0 { (d + (1 << c) - 1) as u32 } else { d as u32 }, c);
        put(0, 1);
    }
    bits.resize(bits.len().next_multiple_of(8), true);
    for byte in bits.chunks(8).map(|b| b.iter().fold(0u8, |a, &x| (a << 1) | u8::from(x))) {
        out.push(byte);
        if byte == 0xFF {
            out.push(0);
        }
    }
    out.extend([0xFF, 0xD9]);
    out
}

#[test]
fn png_and_jpeg_variants_decode_to_rgba8() {
    // A palette with tRNS: entry 1 is half-transparent blue.
    let p =
        png(2, 1, png::ColorType::Indexed, png::BitDepth::Eight, &[0, 1], Some((&[9, 8, 7, 0, 0, 255], &[255, 128])));
    assert_eq!(images::decode(&p, None).unwrap().rgba, [9, 8, 7, 255, 0, 0, 255, 128]);
    // 16-bit gray: the high byte, copied to RGB, opaque.
    let g = png(2, 1, png::ColorType::Grayscale, png::BitDepth::Sixteen, &[0x12, 0x34, 0xAB, 0xCD], None);
    assert_eq!(images::decode(&g, None).unwrap().rgba, [0x12, 0x12, 0x12, 255, 0xAB, 0xAB, 0xAB, 255]);
    // Gray JPEG 192; YCbCr (150, 100, 200) is, by JFIF's matrix,
    // R = Y + 1.402 (Cr − 128) = 250.9, G = Y − 0.344 (Cb − 128) − 0.714 (Cr − 128) = 108.2,
    // B = Y + 1.772 (Cb − 128) = 100.4.
    let gray = images::decode(&flat_jpeg(&[192]), None).unwrap();
    assert_eq!((gray.width, gray.height, gray.rgba.len()), (8, 8, 256));
    assert!(gray.rgba.chunks(4).all(|p| p == [192, 192, 192, 255]), "{:?}", &gray.rgba[..4]);
    let color = images::decode(&flat_jpeg(&[150, 100, 200]), None).unwrap();
    for p in color.rgba.chunks(4) {
        let near = p.iter().zip([251, 108, 100, 255]).all(|(&a, b)| (i32::from(a) - b).abs() <= 1);
        assert!(near, "{p:?}");
    }
    let ktx = images::decode(b"\xABKTX 20\xBB\r\n\x1a\nrest", None).unwrap_err();
    assert!(ktx.contains("KTX2 is not supported"), "{ktx}");
}

/// `quad`, written as `name.gltf` with its texture, fails with a line
/// that names the file and holds each of `reasons`.
fn fails(quad: &Quad, name: &str, reasons: &[&str]) {
    let dir = temp_dir(name);
    std::fs::write(dir.join("tex ture.png"), texture(&TEXELS)).unwrap();
    let err = load(&quad.write_gltf(&dir, name)).unwrap_err().to_string();
    assert!(!err.contains('\n'), "one line: {err}");
    assert!(err.contains(&format!("{name}.gltf: ")), "names the file: {err}");
    for r in reasons {
        assert!(err.contains(r), "{err:?} should say {r:?}");
    }
}

#[test]
fn what_cannot_be_loaded_is_one_line_naming_the_file_and_the_reason() {
    let plain = Quad { image: Image::None, ..Quad::default() };
    let image = |uri, mime| Quad { image: Image::Uri(uri, mime), ..Quad::default() };
    fails(&image("missing.png", None), "missing", &["image 0 (missing.png): No such file or directory"]);
    fails(&image("tex.ktx2", Some("image/ktx2")), "ktx2", &["image 0 (tex.ktx2): KTX2 is not supported"]);
    let draco = r#""extensionsRequired": ["KHR_draco_mesh_compression"],"#;
    fails(
        &Quad { root: draco.into(), ..plain.clone() },
        "draco",
        &["requires KHR_draco_mesh_compression", "not supported"],
    );
    let past = Quad { indices: Some(vec![0, 1, 7]), ..plain.clone() };
    fails(&past, "index", &["mesh 0 primitive 0: index 7 past the 4 vertices"]);
    fails(&Quad { more_materials: 255, ..plain.clone() }, "materials", &["256 materials: at most 255"]);
    let cycle =
        Quad { more_nodes: vec![r#"{"children": [2]}"#.into(), r#"{"children": [1]}"#.into()], ..plain.clone() };
    fails(&cycle, "cycle", &["node 1 is its own ancestor"]);

    let dir = temp_dir("bad");
    let text = dir.join("notgltf.gltf");
    std::fs::write(&text, "this is not glTF").unwrap();
    let err = load(&text).unwrap_err().to_string();
    assert!(err.contains("notgltf.gltf: not glTF: "), "{err}");
    let err = load(&dir.join("absent.gltf")).unwrap_err().to_string();
    assert!(err.ends_with("absent.gltf: No such file or directory"), "{err}");
    // A stride shorter than a VEC3 of f32, which the gltf crate's reader
    // would panic on, and a POSITION accessor that does not exist.
    let (json, _) = plain.build(false);
    let strided = json.replacen(
        r#""byteOffset": 0, "byteLength": 48"#,
        r#""byteOffset": 0, "byteLength": 48, "byteStride": 4"#,
        1,
    );
    std::fs::write(dir.join("stride.gltf"), strided).unwrap();
    let err = load(&dir.join("stride.gltf")).unwrap_err().to_string();
    assert!(err.contains("mesh 0 primitive 0: POSITION accessor 0: byteStride 4 is shorter"), "{err}");
    std::fs::write(dir.join("noaccessor.gltf"), json.replacen(r#""POSITION": 0"#, r#""POSITION": 99"#, 1)).unwrap();
    let err = load(&dir.join("noaccessor.gltf")).unwrap_err().to_string();
    assert!(err.contains("POSITION accessor 99 does not exist"), "{err}");
    let truncated = &std::fs::read(Quad::default().write_glb(&dir, "whole")).unwrap()[..40];
    std::fs::write(dir.join("cut.glb"), truncated).unwrap();
    let err = load(&dir.join("cut.glb")).unwrap_err().to_string();
    assert!(err.contains("cut.glb: not glTF"), "{err}");
}
