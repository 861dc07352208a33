//! What the renderer-facing API promises about layout and memory, checked
//! against what the device allocates and what the docs state: the sample
//! patterns, the metadata words, the bytes a frame and a mode allocate, the
//! G-buffer's read-back and layer views, and the timestamps of a renderer's
//! own render pass.

use agaa_math::aggregate::NdfMode;
use agaa_math::gbuffer::{GSample, gbuffer_decode, gbuffer_encode};
use agaa_tests::gpu_harnesses;
use agaa_wgpu::wgpu;
use agaa_wgpu::{
    GBUFFER_FORMAT, GBuffer, GBufferData, MIN_LAYERS, Mode, Output, Outputs, STANDARD_COUNTS, Timestamps, frame_bytes,
    meta_of, meta_word, meta_words, rate_bit, rate_of, rate_words, standard_pattern,
};
use agaa_wgpu::{Resolve, Split};
use glam::{UVec4, Vec3};
use std::collections::BTreeSet;

#[test]
fn standard_patterns_are_n_rooks_on_the_sixteenth_pixel_grid() {
    // The D3D standard patterns put every sample in its own column and
    // row of the pixel's 16 × 16 grid, inside [−8, 7]/16: a sample moved
    // or mirrored (a sign dropped) lands on another's row or column, or
    // outside.
    for n in STANDARD_COUNTS {
        let p = standard_pattern(n).unwrap_or_else(|| panic!("{n} is a standard count"));
        assert_eq!(p.len(), n as usize);
        let grid: Vec<[i32; 2]> = p.iter().map(|o| [(o.x * 16.0) as i32, (o.y * 16.0) as i32]).collect();
        for (o, g) in p.iter().zip(&grid) {
            assert_eq!(o.x * 16.0, g[0] as f32, "{n}: {o} is off the 1/16 grid");
            assert_eq!(o.y * 16.0, g[1] as f32, "{n}: {o} is off the 1/16 grid");
            assert!(g.iter().all(|c| (-8..=7).contains(c)), "{n}: {o} is outside the pixel");
        }
        if n > 1 {
            for axis in 0..2 {
                let distinct: BTreeSet<i32> = grid.iter().map(|g| g[axis]).collect();
                assert_eq!(distinct.len(), n as usize, "{n}: two samples share a grid line on axis {axis}: {grid:?}");
            }
        }
    }
    assert_eq!(standard_pattern(1).unwrap(), [glam::Vec2::ZERO], "one sample: the centre");
    for n in [0, 3, 5, 32] {
        assert_eq!(standard_pattern(n), None, "{n} samples");
    }
}

#[test]
fn metadata_words_hold_every_pixel_once() {
    // Documented layout: N ≤ 8, 16 bits per pixel, two pixels of a row per
    // word, rows padded to an even width; N = 16, a word per pixel.
    for (w, h) in [(5, 3), (6, 2), (1, 1)] {
        for n in STANDARD_COUNTS {
            let words = meta_words(w, h, n);
            let per_word = if n > 8 { 1 } else { 2 };
            assert_eq!(words, (w as u64).div_ceil(per_word) * h as u64, "{w}×{h} at {n}");
            let mut seen = BTreeSet::new();
            for y in 0..h {
                for x in 0..w {
                    let (word, shift) = meta_word(w, n, x, y);
                    assert!((word as u64) < words, "{w}×{h} at {n}: ({x}, {y}) in word {word} of {words}");
                    assert!(shift == 0 || (n <= 8 && shift == 16), "{n}: shift {shift}");
                    assert!(seen.insert((word, shift)), "{w}×{h} at {n}: ({x}, {y}) shares a slot");
                }
            }
        }
    }
    // A 5-wide row takes 3 words; pixel (1, 0) is the high half of word 0,
    // (4, 0) the low half of word 2, (0, 1) the first of the next row.
    assert_eq!([meta_word(5, 4, 1, 0), meta_word(5, 4, 4, 0), meta_word(5, 4, 0, 1)], [(0, 16), (2, 0), (3, 0)]);
    assert_eq!([meta_word(5, 16, 4, 0), meta_word(5, 16, 0, 1)], [(4, 0), (5, 0)]);
    // Read back: a pixel's 16 bits for N ≤ 8 (N = 8, the largest, included),
    // its whole word for N = 16.
    let words = [0xbbbb_aaaa, 0x0000_cccc, 0x1234_5678];
    for n in [4, 8] {
        let got: Vec<u32> =
            [(0, 0), (1, 0), (2, 0), (0, 1)].iter().map(|&(x, y)| meta_of(&words, 3, n, x, y)).collect();
        assert_eq!(got, [0xaaaa, 0xbbbb, 0xcccc, 0x5678], "{n} samples");
    }
    assert_eq!([meta_of(&words, 1, 16, 0, 0), meta_of(&words, 1, 16, 0, 2)], [0xbbbb_aaaa, 0x1234_5678]);
}

#[test]
fn rate_bits_hold_every_pixel_once_after_the_metadata() {
    // Documented layout: after the metadata words, two words per 8×8 tile,
    // tiles row-major, a tile's pixels row-major, 32 to a word.
    for (w, h) in [(17, 9), (8, 8), (1, 1), (160, 90)] {
        for n in STANDARD_COUNTS {
            let (first, words) = (meta_words(w, h, n), rate_words(w, h));
            assert_eq!(words, (w as u64).div_ceil(8) * (h as u64).div_ceil(8) * 2, "{w}×{h}");
            let mut seen = BTreeSet::new();
            for y in 0..h {
                for x in 0..w {
                    let (word, bit) = rate_bit(w, h, n, x, y);
                    assert!((first..first + words).contains(&(word as u64)) && bit < 32, "{w}×{h} at {n}: ({x}, {y})");
                    assert!(seen.insert((word, bit)), "{w}×{h} at {n}: ({x}, {y}) shares a bit");
                }
            }
        }
    }
    // 17×9 at 4×: 9·9 metadata words, 3 tiles a row. (3, 2) is local pixel
    // 19 of tile 0; (9, 4) local 33, word 1 of tile 1; (16, 8) local 0 of
    // tile 5 (second row, third column).
    let base = 81;
    assert_eq!(
        [rate_bit(17, 9, 4, 3, 2), rate_bit(17, 9, 4, 9, 4), rate_bit(17, 9, 4, 16, 8)],
        [(base, 19), (base + 3, 1), (base + 10, 0)]
    );
    assert_eq!(rate_bit(17, 9, 16, 0, 0), (17 * 9, 0), "a word per pixel of metadata at 16×");
    let mut words = vec![0u32; base + 12];
    words[base + 3] = 1 << 1;
    let set: Vec<(u32, u32)> =
        (0..9).flat_map(|y| (0..17).map(move |x| (x, y))).filter(|&(x, y)| rate_of(&words, 17, 9, 4, x, y)).collect();
    assert_eq!(set, [(9, 4)]);
}

#[test]
fn modes_account_their_bytes_as_the_seed_does() {
    // The seed's table at 4×: 2 B of metadata, 8 of aggregate colors and
    // 16 of merged per-sample colors, 26 B per pixel. The same items at 8×
    // (2 + 8 + 32) and at 16×, where the metadata is a 32-bit word.
    for (n, seed, extra, merge_extra) in [(2, 18, 2, 10), (4, 26, 2, 10), (8, 42, 2, 10), (16, 76, 4, 12)] {
        let agaa = Mode::default_agaa(n);
        assert_eq!(agaa.talk_bytes(), Some(seed), "{n}");
        assert_eq!(agaa.extra_bytes(), extra, "{n}: metadata only");
        assert_eq!(agaa.with_output(Output::Aggregates).extra_bytes(), merge_extra, "{n}: metadata and aggregates");
        assert_eq!(agaa.with_output(Output::Resolved).extra_bytes(), extra, "{n}: fused");
        let total: u32 = agaa.with_output(Output::Aggregates).allocation().iter().map(|(_, b)| b).sum();
        assert_eq!(total, extra as u32 + 8 + 4 * n, "{n}: metadata, aggregates, sample colors");
        assert_eq!(Mode::ssaa(n).allocation(), [("sample colors", 4 * n)], "{n}");
        assert!(Mode::ssaa(n).with_output(Output::Resolved).allocation().is_empty(), "{n}: fused SSAA");
        assert_eq!((Mode::ssaa(n).talk_bytes(), Mode::ssaa(n).extra_bytes()), (None, 0), "{n}");
    }
    let fused_linear = Mode::default_agaa(8).aggregated().with_output(Output::Resolved).with_resolve(Resolve::Linear);
    assert_eq!(fused_linear.baseline(), Mode::ssaa(8).with_output(Output::Resolved).with_resolve(Resolve::Linear));
    assert_eq!(Mode::default_agaa(8).aggregated().with_output(Output::Aggregates).baseline(), Mode::ssaa(8));
}

#[test]
fn mode_names_read_as_documented() {
    let names = [
        (Mode::ssaa(4), "ssaa4"),
        // The default NDF and split (the SGGX lobe, the lobe split) go
        // unnamed; a rate, the default's too, is named.
        (Mode::default_agaa(8).aggregated(), "agaa8"),
        (Mode::default_agaa(8), "agaa8-ssaa-above0.00003"),
        (Mode::default_agaa(8).with_rate(2.5).with_output(Output::Resolved), "agaa8-resolved-ssaa-above2.5"),
        (Mode::agaa(4, NdfMode::Sggx, Split::Distance), "agaa4-distance"),
        (Mode::agaa(8, NdfMode::Toksvig, Split::Fixed), "agaa8-toksvig-fixed"),
        (Mode::agaa(8, NdfMode::None, Split::Lobe), "agaa8-none"),
        (Mode::agaa(16, NdfMode::SggxAniso, Split::Lobe), "agaa16-sggx-aniso"),
        (Mode::default_agaa(4).aggregated().with_output(Output::Aggregates), "agaa4-aggregates"),
        (Mode::ssaa(8).with_output(Output::Resolved), "ssaa8-resolved"),
        (
            Mode::agaa(2, NdfMode::Toksvig, Split::Fixed).with_output(Output::Resolved).with_resolve(Resolve::Linear),
            "agaa2-toksvig-fixed-resolved-linear",
        ),
        (Mode::ssaa(2).with_resolve(Resolve::Linear), "ssaa2-linear"),
    ];
    for (mode, name) in names {
        assert_eq!(mode.name(), name);
    }
}

/// A sample telling its pixel, layer and frame apart in every field the
/// read-back decodes.
fn probe(x: u32, y: u32, l: u32) -> GSample {
    let k = (y * 8 + x) * 4 + l;
    GSample::new(Vec3::new(0.6, -0.0, 0.8), 1.0 + k as f32, 0.25, l % 3).with_material(
        Vec3::splat(k as f32 / 255.0),
        0.0,
        0.5,
    )
}

#[test]
fn a_gbuffer_reads_back_the_samples_written_to_each_layer() {
    // 5 texels of 16 B per row: 80 B, padded to 256 in the copy. One
    // sample per pixel has two layers (MIN_LAYERS), of which one is read.
    let (w, h) = (5, 3);
    for hs in gpu_harnesses() {
        let gpu = hs.gpu();
        for n in [3, 1] {
            let g = GBuffer::new(&gpu.device, w, h, n).unwrap();
            let layers = n.max(MIN_LAYERS);
            assert_eq!(g.surface().depth_or_array_layers(), layers);
            assert_eq!(g.bytes(), w as u64 * h as u64 * layers as u64 * 32, "two arrays of 16-byte texels");
            for (t, half) in [(g.surface(), 0), (g.material(), 1)] {
                let mut texels = Vec::new();
                for l in 0..layers {
                    for y in 0..h {
                        for x in 0..w {
                            let e = gbuffer_encode(probe(x, y, l), 7 + l);
                            texels.push(if half == 0 { e.surface } else { e.material }.to_array());
                        }
                    }
                }
                gpu.queue.write_texture(
                    t.as_image_copy(),
                    bytemuck::cast_slice(&texels),
                    wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(w * 16), rows_per_image: Some(h) },
                    t.size(),
                );
            }
            let data = g.read_back(&gpu.device, &gpu.queue).unwrap();
            assert_eq!((data.width, data.height, data.layers), (w, h, n));
            assert_eq!(data.samples.len(), (w * h * n) as usize, "{}: {n} samples", gpu.target);
            for y in 0..h {
                for x in 0..w {
                    let want: Vec<GSample> = (0..n)
                        .map(|l| {
                            let e = gbuffer_encode(probe(x, y, l), 7 + l);
                            gbuffer_decode(e.surface, e.material)
                        })
                        .collect();
                    assert_eq!(data.pixel(x, y), want, "{}: pixel ({x}, {y}), {n} samples", gpu.target);
                    let at = ((y * w + x) * n) as usize;
                    let objects: Vec<u32> = (7..7 + n).collect();
                    assert_eq!(data.objects[at..at + n as usize], objects, "{}: pixel ({x}, {y})", gpu.target);
                }
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn gbuffer_data_pixels_are_pixel_major() {
    let (w, h, n) = (3, 2, 2);
    let samples: Vec<GSample> = (0..w * h * n).map(|k| GSample::new(Vec3::Z, 1.0 + k as f32, 0.25, 0)).collect();
    let data = GBufferData { width: w, height: h, layers: n, samples, objects: vec![0; (w * h * n) as usize] };
    for y in 0..h {
        for x in 0..w {
            let depths: Vec<f32> = data.pixel(x, y).iter().map(|s| s.depth).collect();
            let first = 1.0 + ((y * w + x) * n) as f32;
            assert_eq!(depths, [first, first + 1.0], "pixel ({x}, {y})");
        }
    }
}

#[test]
fn a_frame_allocates_what_frame_bytes_counts() {
    // frame_bytes is a bound: the G-buffer's textures, the aggregate,
    // per-sample and resolved colors, and the metadata counted at its
    // largest, 4 B per pixel, each buffer in whole 16-byte vec4s (5×3
    // rounds every one of them up; 6×4 none).
    for hs in gpu_harnesses() {
        let gpu = hs.gpu();
        for ((w, h), n) in [(6, 4), (5, 3)].into_iter().flat_map(|size| STANDARD_COUNTS.map(|n| (size, n))) {
            let pixels = (w * h) as u64;
            let padded = |bytes: u64| bytes.div_ceil(16) * 16;
            let g = GBuffer::new(&gpu.device, w, h, n).unwrap();
            let o = Outputs::new(&gpu.device, w, h, n, Output::Aggregates).unwrap();
            assert_eq!((o.size(), o.samples()), ((w, h), n));
            let texels: u64 = [g.surface(), g.material()]
                .iter()
                .map(|t| t.width() as u64 * t.height() as u64 * t.depth_or_array_layers() as u64 * 16)
                .sum();
            assert_eq!(g.surface().depth_or_array_layers(), n.max(MIN_LAYERS), "{n}");
            // The rate bits: 8 B per started 8×8 tile (6×4 and 5×3 start one).
            let rate = 8;
            assert!(o.metadata().size() <= padded(4 * pixels + rate), "{n}: metadata {} B", o.metadata().size());
            assert_eq!(o.sample_colors().size(), padded(4 * pixels * n as u64), "{n}: sample colors");
            let counted = texels
                + o.aggregates().size()
                + o.sample_colors().size()
                + o.resolved().size()
                + padded(4 * pixels + rate);
            assert_eq!(frame_bytes(w, h, n), counted, "{} at {n}", gpu.target);
        }
    }
}

#[test]
fn a_gbuffer_of_the_renderers_textures_is_refused_unless_it_is_one() {
    for hs in gpu_harnesses() {
        let gpu = hs.gpu();
        let texture = |dimension, layers, mips, usage| {
            gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d { width: 8, height: 8, depth_or_array_layers: layers },
                mip_level_count: mips,
                sample_count: 1,
                dimension,
                format: GBUFFER_FORMAT,
                usage,
                view_formats: &[],
            })
        };
        let (d2, binding) = (wgpu::TextureDimension::D2, wgpu::TextureUsages::TEXTURE_BINDING);
        let good = || texture(d2, 2, 1, binding);
        let cases = [
            (texture(wgpu::TextureDimension::D3, 2, 1, binding), "a 3D texture"),
            (texture(d2, 2, 2, binding), "two mips"),
            (texture(d2, 1, 1, binding), "one layer"),
            (texture(d2, 2, 1, wgpu::TextureUsages::COPY_DST), "no texture binding"),
        ];
        for (bad, what) in cases {
            // Both bad too: then the sizes agree and only the check of each
            // texture can refuse them.
            for (surface, material) in [(bad.clone(), good()), (good(), bad.clone()), (bad.clone(), bad)] {
                match GBuffer::from_textures(surface, material) {
                    Err(agaa_wgpu::Error::BadInput(_)) => {}
                    other => panic!("{}: {what}: {other:?}", gpu.target),
                }
            }
        }
        assert!(GBuffer::from_textures(good(), good()).is_ok(), "{}", gpu.target);
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_renderers_fill_pass_writes_one_layer_and_is_timed() {
    // The renderer's fill: a render pass into layer 1 of 3 of the surface
    // array (its layer view), timed by the library's timestamps.
    let value = gbuffer_encode(probe(1, 0, 1), 7).surface;
    for hs in gpu_harnesses() {
        let gpu = hs.gpu();
        let device = &gpu.device;
        let g = GBuffer::new(device, 4, 2, 3).unwrap();
        let mut t = Timestamps::new(device, 2, true);
        assert_eq!(t.is_timed(), gpu.has_timestamps(), "{}", gpu.target);
        assert!(!Timestamps::new(device, 2, false).is_timed());
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let view = g.layer_view(0, 1);
            let c = value.as_dvec4();
            let _pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("test fill"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r: c.x, g: c.y, b: c.z, a: c.w }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: t.render_pass("fill").unwrap(),
                occlusion_query_set: None,
                multiview_mask: None,
            });
        }
        t.resolve(&mut encoder);
        gpu.queue.submit([encoder.finish()]);
        let data = g.read_back(device, &gpu.queue).unwrap();
        let (cleared, untouched) = (gbuffer_decode(value, UVec4::ZERO), gbuffer_decode(UVec4::ZERO, UVec4::ZERO));
        assert_ne!(cleared, untouched);
        for (k, s) in data.samples.iter().enumerate() {
            let want = if k % 3 == 1 { cleared } else { untouched };
            assert_eq!(*s, want, "{}: sample {k}, layer {}", gpu.target, k % 3);
        }
        if t.is_timed() {
            assert_eq!(t.room(), 1, "{}: one of two passes taken", gpu.target);
            let ms = t.read(device, &gpu.queue).unwrap();
            assert_eq!(ms.keys().copied().collect::<Vec<_>>(), ["fill"], "{}", gpu.target);
            assert!(ms["fill"] > 0.0 && ms["fill"] < 1.0e4, "{}: {ms:?}", gpu.target);
            // Reset, the set is whole again and times the next frame alone.
            t.reset();
            assert_eq!(t.room(), 2, "{}", gpu.target);
            let mut encoder = device.create_command_encoder(&Default::default());
            drop(encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("test second frame"),
                timestamp_writes: t.compute_pass("second").unwrap(),
            }));
            t.resolve(&mut encoder);
            gpu.queue.submit([encoder.finish()]);
            let ms = t.read(device, &gpu.queue).unwrap();
            assert_eq!(ms.keys().copied().collect::<Vec<_>>(), ["second"], "{}", gpu.target);
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

/// The value of the `const` named `name` in `module` (a literal, as naga
/// evaluates it).
fn constant(module: &naga::Module, name: &str) -> Option<f64> {
    let (_, c) = module.constants.iter().find(|(_, c)| c.name.as_deref() == Some(name))?;
    match module.global_expressions[c.init] {
        naga::Expression::Literal(naga::Literal::U32(v)) => Some(v as f64),
        naga::Expression::Literal(naga::Literal::F32(v)) => Some(v as f64),
        _ => None,
    }
}

#[test]
fn the_passes_see_rusts_constants_and_write_none_of_their_own() {
    use agaa_math::stages::{MODEL_STANDARD, MODEL_UNLIT, MODEL_WRAPPED, WRAP};
    // Rust's values, named here rather than read from the prelude's writer.
    let rust = [
        ("TILE", agaa_wgpu::TILE as f64),
        ("FRAME_MAX_LIGHTS", agaa_wgpu::MAX_LIGHTS as f64),
        ("MODEL_STANDARD", MODEL_STANDARD as f64),
        ("MODEL_WRAPPED", MODEL_WRAPPED as f64),
        ("MODEL_UNLIT", MODEL_UNLIT as f64),
        ("WRAP", WRAP as f64),
    ];
    let families = [
        vec!["NDF_NONE", "NDF_TOKSVIG", "NDF_SGGX", "NDF_SGGX_ANISO"],
        vec!["OUTPUT_SAMPLES", "OUTPUT_AGGREGATES", "OUTPUT_RESOLVED"],
    ];
    for (path, source) in agaa_wgpu::composed_sources() {
        let module = naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{path}: {e}"));
        for (name, want) in rust {
            assert_eq!(constant(&module, name), Some(want), "{path}: {name}");
        }
        // One flag bit, and each family's ids distinct.
        let flag = constant(&module, "FRAME_ACCUMULATE").expect("FRAME_ACCUMULATE") as u32;
        assert_eq!(flag.count_ones(), 1, "{path}: FRAME_ACCUMULATE {flag}");
        for family in &families {
            let ids: BTreeSet<u32> =
                family.iter().map(|n| constant(&module, n).unwrap_or_else(|| panic!("{path}: {n}")) as u32).collect();
            assert_eq!(ids.len(), family.len(), "{path}: {family:?} are not distinct");
        }
    }
    // The prelude is their only source: no pass file (frame, light, resolve) declares one, compares
    // an override's id as a number, or sizes its workgroup by hand.
    let names: Vec<&str> = agaa_wgpu::shared_constants().iter().map(|(name, _, _)| *name).collect();
    for name in rust.iter().map(|(n, _)| *n).chain(["FRAME_ACCUMULATE"]).chain(families.concat()) {
        assert!(names.contains(&name), "the prelude lacks {name}");
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = agaa_wgpu::pass_sources();
    let paths: BTreeSet<&str> = files.iter().map(|(path, _)| *path).collect();
    assert_eq!(
        paths,
        BTreeSet::from([
            "wgsl/wgpu/src/frame.wgsl",
            "wgsl/wgpu/src/light.wgsl",
            "wgsl/wgpu/src/light_aggregate.wgsl",
            "wgsl/wgpu/src/light_cluster.wgsl",
            "wgsl/wgpu/src/resolve.wgsl"
        ])
    );
    for (path, source) in files {
        // What is searched is the files as they are on disk, each one in
        // the composed passes.
        let on_disk = std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert_eq!(source, on_disk, "{path}");
        let composed = agaa_wgpu::composed_sources();
        assert!(composed.iter().any(|(_, c)| c.contains(source)), "{path} is in no composed pass");
        let code: Vec<&str> = source.lines().map(|l| l.split("//").next().unwrap_or("")).collect();
        for line in &code {
            for name in &names {
                assert!(!line.contains(&format!("const {name}:")), "{path} declares {name}: {line}");
            }
            for id in ["NDF", "OUTPUT"] {
                for op in ["==", "!=", ">=", "<=", ">", "<"] {
                    if let Some(rest) = line.split(&format!("{id} {op} ")).nth(1) {
                        assert!(
                            !rest.starts_with(|c: char| c.is_ascii_digit()),
                            "{path}: {id} compared as a number: {line}"
                        );
                    }
                }
            }
            if line.contains("@workgroup_size(") {
                assert!(line.contains("@workgroup_size(TILE, TILE)"), "{path}: {line}");
            }
        }
    }
}

#[test]
fn a_jittered_layer_puts_what_lies_at_its_offset_on_the_pixel_centre() {
    // The view-space point seen `o` pixels from pixel (x, y)'s centre at
    // depth z, from the camera's tangents alone (+Y down in pixels, +Y up
    // in view space); the layer's projection must put it on the centre.
    let (w, h) = (160u32, 90u32);
    let camera = agaa_wgpu::Camera::perspective(50f32.to_radians(), w, h);
    let (near, far) = (0.1, 100.0);
    let projection = camera.projection(near, far);
    let ndc = |px: f32, py: f32| glam::Vec2::new(px * 2.0 / w as f32 - 1.0, 1.0 - py * 2.0 / h as f32);
    for o in standard_pattern(8).unwrap() {
        let layer = agaa_wgpu::jittered_projection(projection, w, h, o);
        for (x, y, z) in [(0.0, 0.0, 0.5), (80.0, 45.0, 3.0), (159.0, 7.0, 40.0)] {
            let seen = ndc(x + 0.5 + o.x, y + 0.5 + o.y);
            let p = glam::Vec3::new(seen.x * camera.tan_half_fov.x * z, seen.y * camera.tan_half_fov.y * z, -z);
            let clip = layer * p.extend(1.0);
            let got = clip.truncate().truncate() / clip.w;
            assert!((got - ndc(x + 0.5, y + 0.5)).abs().max_element() < 1.0e-5, "offset {o}, pixel ({x}, {y}): {got}");
        }
    }
    // wgpu's depth: near at 0, far at 1.
    let depth = |z: f32| {
        let c = projection * glam::Vec4::new(0.0, 0.0, -z, 1.0);
        c.z / c.w
    };
    assert!(depth(near).abs() < 1.0e-6 && (depth(far) - 1.0).abs() < 1.0e-6, "{} {}", depth(near), depth(far));
}
