//! Renders one mode's lighting-pass variant K times (160×96 unless told), for an
//! instruction count under valgrind: a measure of a shader change that the
//! host's load does not move (this machine's timings vary 2× by the hour,
//! an instruction count by about 0.01%).
//!
//! A frame's count is the run with K = 2 less the run with K = 1 (both
//! compile the same pipelines). Mesa's shader cache is keyed by the CPU's
//! features, which valgrind reports otherwise, so one run under valgrind
//! warms it first; `[???]` entries of `callgrind_annotate` are the JIT
//! code (every pass's; the fill's is the same for every variant):
//!
//! ```sh
//! cargo build --release -p agaa-bench --example frame_instructions
//! bin=target/release/examples/frame_instructions
//! export LP_NUM_THREADS=1
//! valgrind --tool=none $bin 1 16 unlit agaa >/dev/null 2>&1
//! for k in 1 2; do valgrind --tool=callgrind --cache-sim=no --callgrind-out-file=/tmp/ir.$k $bin $k 16 unlit agaa; done
//! for k in 1 2; do callgrind_annotate --threshold=100 /tmp/ir.$k | grep '\[???\]' | awk '{gsub(",","",$1); s+=$1} END {printf "%.0f\n", s}'; done
//! ```
//!
//! (`printf "%.0f"`, not `print`: at 640×360 a sum passes 2³¹, which
//! mawk's `print` rounds to six digits and its `%d` clamps.) The fill is
//! the functions whose count (K = 2 less K = 1, the functions paired in
//! address order) is the same in two variants that share only the fill,
//! e.g. `full agaa` and `unlit ssaa`.
//!
//! Arguments: K, the samples (1, 2, 4, 8, 16), `full`, `unlit` or
//! `unclustered`, `agaa` (aggregated, the default NDF and split) or
//! `ssaa`, and optionally the size `WxH` (a larger frame has fewer edge
//! pixels per 8-lane vector, as the report's 640×360 has; each side 1 to
//! 4096). Exits 2 on bad arguments, 3 when the device fails.

use agaa_bench::gpu::Gpu;
use agaa_bench::pipeline::renderer::Renderer;
use agaa_bench::scene::raycast::Prefilter;
use agaa_bench::scene::{DEFAULT_SEED, Scene};
use agaa_bench::target::Target;
use agaa_wgpu::{DEFAULT_NDF, DEFAULT_SPLIT, Mode, Variant};
use std::process::ExitCode;

fn parse(args: &[String]) -> Option<(u32, Mode, Variant, (u32, u32))> {
    let (k, n, variant, method, size) = match args {
        [k, n, v, m] => (k, n, v, m, (160, 96)),
        [k, n, v, m, size] => {
            let (w, h) = size.split_once('x')?;
            let (w, h): (u32, u32) = (w.parse().ok()?, h.parse().ok()?);
            if !(1..=4096).contains(&w) || !(1..=4096).contains(&h) {
                return None;
            }
            (k, n, v, m, (w, h))
        }
        _ => return None,
    };
    let (k, n): (u32, u32) = (k.parse().ok()?, n.parse().ok()?);
    agaa_wgpu::standard_pattern(n)?;
    let variant = match variant.as_str() {
        "full" => Variant::FULL,
        "unlit" => Variant::UNLIT,
        "unclustered" => Variant::UNLIT_UNCLUSTERED,
        _ => return None,
    };
    let mode = match method.as_str() {
        "agaa" => Mode::agaa(n, DEFAULT_NDF, DEFAULT_SPLIT),
        "ssaa" => Mode::ssaa(n),
        _ => return None,
    };
    Some((k, mode, variant, size))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((k, mode, variant, (w, h))) = parse(&args) else {
        eprintln!("usage: frame_instructions K SAMPLES full|unlit|unclustered agaa|ssaa [WxH]");
        return ExitCode::from(2);
    };
    let gpu = match Gpu::open(Target::Vulkan) {
        Ok(gpu) => gpu,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(3);
        }
    };
    let scene = Scene::default_scene(64, DEFAULT_SEED);
    let frames = Renderer::new(&gpu, &scene, w, h)
        .and_then(|r| (0..k).try_for_each(|_| r.render_variant(&gpu, mode, Prefilter::DEFAULT, variant).map(drop)));
    match frames {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(3)
        }
    }
}
