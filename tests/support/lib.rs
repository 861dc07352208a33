//! Helpers shared by the cross-target integration tests.

use agaa_bench::{Harness, Target};

/// The GPU targets every test runs on: Vulkan and GL, less those the user
/// excluded with `AGAA_SKIP_TARGETS` (said loudly, never silently). A target
/// that is not excluded and has no adapter fails the test with the message
/// that says what to install.
pub fn gpu_harnesses() -> Vec<Harness> {
    let open = |t| {
        let h = Harness::open(t).unwrap_or_else(|e| panic!("{e}"));
        eprintln!("adapter {}", h.gpu().describe());
        h
    };
    gpu_targets().into_iter().map(open).collect()
}

/// The targets of [`gpu_harnesses`], for a test that opens its own device.
pub fn gpu_targets() -> Vec<Target> {
    let skip = Target::skipped_by_env().unwrap_or_else(|e| panic!("AGAA_SKIP_TARGETS: {e}"));
    let (skipped, kept): (Vec<Target>, Vec<Target>) =
        [Target::Vulkan, Target::Gl].into_iter().partition(|t| skip.contains(t));
    for t in skipped {
        eprintln!("WARNING: target {t} excluded by AGAA_SKIP_TARGETS; its checks do not run");
    }
    kept
}
