//! A frame too large for the device is a typed error that names the buffer
//! and the limit, raised before anything is allocated, on every target; and
//! nothing reaches wgpu's uncaptured-error handler on the way.

use agaa_bench::gpu::Gpu;
use agaa_bench::pipeline::renderer::Renderer;
use agaa_bench::scene::Scene;
use agaa_bench::scene::raycast::Prefilter;
use agaa_tests::{gpu_harnesses, gpu_targets};
use agaa_wgpu::{Mode, Output, Resolve};
use agaa_wgpu::{Outputs, wgpu};
use glam::Vec2;

/// Bytes per pixel of the resolved image (RGBA f32): the largest per-pixel
/// buffer a 1-sample frame binds.
const RESOLVED_BYTES_PER_PIXEL: u64 = 16;

#[test]
fn a_frame_past_the_storage_binding_limit_is_a_limit_error() {
    let scene = Scene::default_scene(2, agaa_bench::scene::DEFAULT_SEED);
    for h in gpu_harnesses() {
        let gpu = h.gpu();
        let limits = gpu.device.limits();
        let binding = limits.max_buffer_size.min(limits.max_storage_buffer_binding_size);
        // The smallest square whose resolved image the device cannot bind.
        let side = ((binding / RESOLVED_BYTES_PER_PIXEL) as f64).sqrt() as u32 + 1;
        if side > limits.max_texture_dimension_2d {
            eprintln!("{}: binds {binding} B per buffer; no frame of its textures exceeds that", gpu.target);
            continue;
        }
        let pipeline = Renderer::new(gpu, &scene, side, side).unwrap();
        let renders = [
            pipeline.render(gpu, Mode::ssaa(1), Prefilter::TRUTH, Vec2::ZERO),
            pipeline.supersample(gpu, 16, Prefilter::TRUTH, Vec2::ZERO, Resolve::Tonemapped),
        ];
        for r in renders {
            match r {
                Err(e @ agaa_wgpu::Error::BufferTooLarge { buffer, bytes, limit }) => {
                    assert_eq!(buffer, "resolved", "{}: {e}", gpu.target);
                    assert_eq!(bytes, side as u64 * side as u64 * RESOLVED_BYTES_PER_PIXEL, "{}", gpu.target);
                    assert_eq!(limit, binding, "{}", gpu.target);
                    assert!(e.is_limit() && e.to_string().contains("max_storage_buffer_binding_size"), "{e}");
                }
                Err(e) => panic!("{}: {side}x{side}: not a limit error: {e}", gpu.target),
                Ok(_) => panic!("{}: {side}x{side} rendered past a {binding} B binding limit", gpu.target),
            }
        }
        assert_eq!(gpu.uncaptured(), None, "{}", gpu.target);
    }
}

#[test]
fn a_buffer_of_exactly_the_binding_limit_is_allowed_and_one_pixel_more_is_not() {
    // A device whose storage bindings hold 2^20 B: a resolved image of
    // 2^16 pixels (16 B each) fits exactly, one pixel more does not.
    const BINDING: u32 = 1 << 20;
    let pixels = BINDING / RESOLVED_BYTES_PER_PIXEL as u32;
    for target in gpu_targets() {
        let gpu =
            Gpu::open_with_limits(target, |l| wgpu::Limits { max_storage_buffer_binding_size: BINDING as u64, ..l })
                .unwrap();
        let device = &gpu.device;
        let o = Outputs::new(device, pixels, 1, 1, Output::Resolved).unwrap();
        assert_eq!(o.resolved().size(), BINDING as u64, "{target}");
        match Outputs::new(device, pixels + 1, 1, 1, Output::Resolved) {
            Err(agaa_wgpu::Error::BufferTooLarge { buffer: "resolved", bytes, limit }) => {
                assert_eq!((bytes, limit), (BINDING as u64 + RESOLVED_BYTES_PER_PIXEL, BINDING as u64), "{target}")
            }
            other => panic!("{target}: {other:?}"),
        }
        assert_eq!(gpu.uncaptured(), None, "{target}");
    }
}
