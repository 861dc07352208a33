//! Inputs: seeded random cases from each parameter's domain, plus the
//! registry's hard cases made GPU-safe.

use agaa_math::registry::{Entry, to_gpu_f32};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// Random cases per function when none are asked for: 2¹⁶.
pub const DEFAULT_CASES: usize = 1 << 16;
/// Seed when none is given.
pub const DEFAULT_SEED: u64 = 0xA6AA_2016;

/// Parses a seed written in decimal or as `0x` hex (as the tests print it).
pub fn parse_seed(s: &str) -> Result<u64, String> {
    let s = s.trim();
    let r = match s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(&hex.replace('_', ""), 16),
        None => s.replace('_', "").parse(),
    };
    r.map_err(|e| format!("`{s}` is not a seed (decimal or 0x hex): {e}"))
}

/// The seed in `AGAA_SEED`, or [`DEFAULT_SEED`] when it is unset; a value
/// that does not parse is an error, never a silent default.
pub fn seed_from_env() -> Result<u64, String> {
    match std::env::var("AGAA_SEED") {
        Ok(s) => parse_seed(&s).map_err(|m| format!("AGAA_SEED: {m}")),
        Err(std::env::VarError::NotPresent) => Ok(DEFAULT_SEED),
        Err(e) => Err(format!("AGAA_SEED: {e}")),
    }
}

/// `n` random rows of `entry` from its declared domains, from `seed`.
pub fn random_rows(entry: &Entry, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = StdRng::seed_from_u64(seed ^ fnv(entry.name));
    (0..n)
        .map(|_| {
            let mut row = Vec::with_capacity(entry.input_width());
            entry.sample(&mut || rng.random::<f64>(), &mut row);
            row
        })
        .collect()
}

/// FNV-1a of a name, so each function draws its own stream from one seed.
pub(crate) fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}

/// The entry's hard cases; for a GPU target, subnormals are flushed to 0
/// (as lavapipe does and WGSL allows) and rows that are not finite in f32
/// are left out (WGSL's finite-math assumption; the CPU tests cover them).
pub fn hard_rows(entry: &Entry, gpu: bool) -> Vec<Vec<f64>> {
    let is_u32 = entry.input_is_u32();
    entry
        .hard_cases
        .iter()
        .map(|r| {
            let flush = |(x, u): (&f64, &bool)| if gpu && !u { to_gpu_f32(*x) } else { *x };
            r.iter().zip(&is_u32).map(flush).collect()
        })
        .filter(|r: &Vec<f64>| !gpu || r.iter().zip(&is_u32).all(|(x, u)| *u || (*x as f32).is_finite()))
        .collect()
}
