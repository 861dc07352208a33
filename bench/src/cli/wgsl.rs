//! `agaa-bench wgsl`: the WGSL library written out in one dialect.

use super::{Failure, bad};
use agaa_wgsl::{Dialect, export};
use clap::{Args, ValueEnum};
use std::io::Write;
use std::path::PathBuf;

/// A dialect on the command line.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum DialectArg {
    /// One file, `agaa.wgsl`: every module concatenated in dependency order.
    Plain,
    /// naga_oil composable modules, one `<module>.wgsl` each (`#define_import_path agaa::<module>`).
    NagaOil,
    /// WESL modules, one `<module>.wesl` each, importing each other with `super::`.
    Wesl,
}

impl From<DialectArg> for Dialect {
    fn from(d: DialectArg) -> Dialect {
        match d {
            DialectArg::Plain => Dialect::Plain,
            DialectArg::NagaOil => Dialect::NagaOil,
            DialectArg::Wesl => Dialect::Wesl,
        }
    }
}

/// Arguments of `wgsl`.
#[derive(Args, Debug)]
pub struct WgslArgs {
    /// The form to write.
    #[arg(long, value_enum)]
    dialect: DialectArg,
    /// Directory to write into (created if missing); each file is written whole or not at all.
    #[arg(long)]
    out: PathBuf,
}

/// Runs `wgsl`: writes the files and lists them on `out`.
pub fn run(args: WgslArgs, out: &mut dyn Write, _log: &mut dyn Write) -> Result<(), Failure> {
    if args.out.exists() && !args.out.is_dir() {
        return Err(bad(format!("--out {} exists and is not a directory", args.out.display())));
    }
    let written = export(args.dialect.into(), &args.out).map_err(|e| bad(e.to_string()))?;
    for path in written {
        let _ = writeln!(out, "{}", path.display());
    }
    Ok(())
}
