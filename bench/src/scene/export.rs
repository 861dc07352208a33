//! Part of the procedural scene written as a glTF 2.0 asset (`.gltf`, its
//! `.bin` and PNG textures): the loader's test case, made by the project
//! itself. Each object is one mesh under a node translated to its bounds'
//! centre (its vertices relative to it); the door keeps its normal map (the
//! scene's level 0, 8 bits a channel) with its tangents, and the floor its
//! base colour as an sRGB texture; the camera is a perspective camera
//! node, the sun a directional light and the point lights point lights of
//! `KHR_lights_punctual` (their radius the range), an emissive colour past
//! 1 an `emissiveFactor` times `KHR_materials_emissive_strength`.

use super::Scene;
use super::geometry::Vertex;
use glam::{Quat, Vec3};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Writes the objects of `scene` named in `names`, its camera and its
/// lights as `dir/name.gltf` (with `name.bin`, `name_normal.png`,
/// `name_floor.png`) and returns the `.gltf`'s path.
pub fn export(scene: &Scene, names: &[&str], dir: &Path, name: &str) -> Result<PathBuf, String> {
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors, mut meshes, mut materials, mut nodes) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut view = |bin: &mut Vec<u8>, bytes: &[u8]| {
        views.push(format!(r#"{{"buffer":0,"byteOffset":{},"byteLength":{}}}"#, bin.len(), bytes.len()));
        bin.extend_from_slice(bytes);
        views.len() - 1
    };
    for &object in names {
        let k = scene.object(object).ok_or_else(|| format!("the scene has no object `{object}`"))?;
        let o = &scene.objects[k];
        let mut vs: Vec<Vertex> = Vec::new();
        o.shape.tessellate(0, &mut vs);
        let (lo, hi) = o.shape.bounds();
        let centre = 0.5 * (lo + hi);
        let m = o.material;
        // The door's uv in normal-map tiles (the fill divides by the tile);
        // the others' unchanged: only the floor's uniform texture reads them.
        let uv_scale = if m.normal_mapped { 1.0 / scene.normal_map.tile } else { 1.0 };
        let rel: Vec<Vec3> = vs.iter().map(|v| Vec3::from(v.position) - centre).collect();
        let (rlo, rhi) = rel.iter().fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), p| (a.min(*p), b.max(*p)));
        let floats = |f: &dyn Fn(&Vertex, usize) -> Vec<f32>| -> Vec<u8> {
            vs.iter().enumerate().flat_map(|(i, v)| f(v, i)).flat_map(f32::to_le_bytes).collect()
        };
        let p = view(&mut bin, &floats(&|_, i| rel[i].to_array().to_vec()));
        let n = view(&mut bin, &floats(&|v, _| v.normal.to_vec()));
        let t = view(&mut bin, &floats(&|v, _| v.tangent.to_vec()));
        let u = view(&mut bin, &floats(&|v, _| vec![v.uv[0] * uv_scale, v.uv[1] * uv_scale]));
        let count = vs.len();
        let a = accessors.len();
        accessors.push(format!(
            r#"{{"bufferView":{p},"componentType":5126,"count":{count},"type":"VEC3","min":[{},{},{}],"max":[{},{},{}]}}"#,
            rlo.x, rlo.y, rlo.z, rhi.x, rhi.y, rhi.z
        ));
        accessors.push(format!(r#"{{"bufferView":{n},"componentType":5126,"count":{count},"type":"VEC3"}}"#));
        accessors.push(format!(r#"{{"bufferView":{t},"componentType":5126,"count":{count},"type":"VEC4"}}"#));
        accessors.push(format!(r#"{{"bufferView":{u},"componentType":5126,"count":{count},"type":"VEC2"}}"#));
        let mat = materials.len();
        let strength = m.emissive.max_element().max(1.0);
        let e = m.emissive / strength;
        let mut json = format!(
            r#"{{"name":"{object}","pbrMetallicRoughness":{{"baseColorFactor":[{},{},{},1],"metallicFactor":{},"roughnessFactor":{}}},"emissiveFactor":[{},{},{}]"#,
            m.base_color.x, m.base_color.y, m.base_color.z, m.metallic, m.roughness, e.x, e.y, e.z
        );
        if object == "floor" {
            json = json.replace(r#""baseColorFactor":"#, r#""baseColorTexture":{"index":1},"baseColorFactor":"#);
            json = json.replace(&format!("[{},{},{},1]", m.base_color.x, m.base_color.y, m.base_color.z), "[1,1,1,1]");
        }
        if m.normal_mapped {
            json.push_str(r#","normalTexture":{"index":0}"#);
        }
        if strength > 1.0 {
            let _ = write!(
                json,
                r#","extensions":{{"KHR_materials_emissive_strength":{{"emissiveStrength":{strength}}}}}"#
            );
        }
        json.push_str(r#","doubleSided":true}"#);
        materials.push(json);
        meshes.push(format!(
            r#"{{"name":"{object}","primitives":[{{"attributes":{{"POSITION":{a},"NORMAL":{},"TANGENT":{},"TEXCOORD_0":{}}},"material":{mat}}}]}}"#,
            a + 1,
            a + 2,
            a + 3
        ));
        nodes.push(format!(
            r#"{{"name":"{object}","mesh":{},"translation":[{},{},{}]}}"#,
            meshes.len() - 1,
            centre.x,
            centre.y,
            centre.z
        ));
    }
    // The camera: glTF's looks down its node's −Z with +Y up.
    let c = scene.camera;
    let (_, rot, pos) = c.view().inverse().to_scale_rotation_translation();
    nodes.push(format!(
        r#"{{"name":"camera","camera":0,"rotation":[{},{},{},{}],"translation":[{},{},{}]}}"#,
        rot.x, rot.y, rot.z, rot.w, pos.x, pos.y, pos.z
    ));
    let mut lights = Vec::new();
    let light = |color: Vec3| {
        let i = color.max_element().max(f32::MIN_POSITIVE);
        (color / i, i)
    };
    let (color, intensity) = light(scene.sun.illuminance);
    lights.push(format!(
        r#"{{"type":"directional","color":[{},{},{}],"intensity":{intensity}}}"#,
        color.x, color.y, color.z
    ));
    // The light shines along its node's −Z: +Z is toward it.
    let q = Quat::from_rotation_arc(Vec3::Z, scene.sun.direction);
    nodes.push(format!(
        r#"{{"name":"sun","rotation":[{},{},{},{}],"extensions":{{"KHR_lights_punctual":{{"light":0}}}}}}"#,
        q.x, q.y, q.z, q.w
    ));
    for (k, l) in scene.lights.iter().enumerate() {
        let (color, intensity) = light(l.intensity);
        lights.push(format!(
            r#"{{"type":"point","color":[{},{},{}],"intensity":{intensity},"range":{}}}"#,
            color.x, color.y, color.z, l.radius
        ));
        nodes.push(format!(
            r#"{{"name":"light{k}","translation":[{},{},{}],"extensions":{{"KHR_lights_punctual":{{"light":{}}}}}}}"#,
            l.position.x,
            l.position.y,
            l.position.z,
            k + 1
        ));
    }
    let roots: Vec<String> = (0..nodes.len()).map(|k| k.to_string()).collect();
    let aspect = 16.0 / 9.0;
    let json = format!(
        r#"{{"asset":{{"version":"2.0","generator":"agaa-bench scene::export"}},"extensionsUsed":["KHR_lights_punctual","KHR_materials_emissive_strength"],"scene":0,"scenes":[{{"nodes":[{}]}}],"nodes":[{}],"meshes":[{}],"materials":[{}],"accessors":[{}],"bufferViews":[{}],"buffers":[{{"uri":"{name}.bin","byteLength":{}}}],"textures":[{{"source":0,"sampler":0}},{{"source":1,"sampler":0}}],"images":[{{"uri":"{name}_normal.png"}},{{"uri":"{name}_floor.png"}}],"samplers":[{{"magFilter":9729,"minFilter":9987,"wrapS":10497,"wrapT":10497}}],"cameras":[{{"type":"perspective","perspective":{{"yfov":{},"aspectRatio":{aspect},"znear":{}}}}}],"extensions":{{"KHR_lights_punctual":{{"lights":[{}]}}}}}}"#,
        roots.join(","),
        nodes.join(","),
        meshes.join(","),
        materials.join(","),
        accessors.join(","),
        views.join(","),
        bin.len(),
        c.fov_y,
        c.near,
        lights.join(",")
    );
    let map = &scene.normal_map;
    let normal: Vec<u8> = map.levels[0]
        .1
        .iter()
        .flat_map(|n| [n.x, n.y, n.z].map(|c| ((c * 0.5 + 0.5).clamp(0.0, 1.0) * 255.0).round() as u8))
        .collect();
    let floor = scene.object("floor").map(|k| scene.objects[k].material.base_color).unwrap_or(Vec3::ONE);
    let srgb = floor.to_array().map(|v| {
        let e = if v <= 0.003_130_8 { v * 12.92 } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 };
        (e.clamp(0.0, 1.0) * 255.0).round() as u8
    });
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    write_png(&dir.join(format!("{name}_normal.png")), map.size, map.size, &normal)?;
    write_png(&dir.join(format!("{name}_floor.png")), 2, 2, &srgb.repeat(4))?;
    let write = |file: PathBuf, bytes: &[u8]| {
        std::fs::write(&file, bytes).map_err(|e| format!("cannot write {}: {e}", file.display()))
    };
    write(dir.join(format!("{name}.bin")), &bin)?;
    let path = dir.join(format!("{name}.gltf"));
    write(path.clone(), json.as_bytes())?;
    Ok(path)
}

/// Writes an 8-bit RGB PNG.
fn write_png(path: &Path, w: u32, h: u32, rgb: &[u8]) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot write {}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| fail(&e))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header().and_then(|mut wr| wr.write_image_data(rgb)).map_err(|e| fail(&e))
}
