//! `agaa-bench`: see `agaa-bench --help`.

use clap::Parser;

fn main() {
    quiet_headless_vulkan();
    let cli = agaa_bench::cli::Cli::parse();
    let (mut out, mut log) = (std::io::stdout(), std::io::stderr());
    if let Err(f) = agaa_bench::cli::run(cli, &mut out, &mut log) {
        eprintln!("error: {}", f.message);
        std::process::exit(f.code);
    }
}

/// Mesa's implicit Vulkan layer `VK_LAYER_MESA_device_select` connects to
/// the Wayland display on `vkEnumeratePhysicalDevices` to move the display's
/// GPU first; with no display, libwayland prints `error: XDG_RUNTIME_DIR is
/// invalid or not set in the environment.` to stderr, a line that is no
/// error of this program's (seen on every headless run, the main job's
/// included). With no display there is no display GPU to prefer, and the
/// adapter is chosen by backend and `AGAA_ADAPTER` anyway, so the layer is
/// turned off there through the switch its manifest names
/// (`NODEVICE_SELECT=1`), unless the user set that variable.
fn quiet_headless_vulkan() {
    let display = ["WAYLAND_DISPLAY", "DISPLAY"].iter().any(|v| std::env::var_os(v).is_some());
    if !display && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: the first statement of main: no other thread exists yet
        // that could read the environment while it is written.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
