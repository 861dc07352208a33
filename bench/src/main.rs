//! `agaa-bench`: see `agaa-bench --help`.

use clap::Parser;

fn main() {
    let cli = agaa_bench::cli::Cli::parse();
    let (mut out, mut log) = (std::io::stdout(), std::io::stderr());
    if let Err(f) = agaa_bench::cli::run(cli, &mut out, &mut log) {
        eprintln!("error: {}", f.message);
        std::process::exit(f.code);
    }
}
