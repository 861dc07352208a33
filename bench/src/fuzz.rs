//! The fuzz: hostile and random inputs for every registry function, on the
//! CPU, checking agaa-math's robustness contract.
//!
//! Each case starts from a row of the function's domains and replaces each
//! f32 slot, with some probability, by a hostile value: zeros of both signs,
//! subnormals, the normal edge, huge magnitudes, NaN and ±∞, random finite
//! bit patterns, the domain value scaled by a power of two or nudged by a
//! few ULPs, or one of the parameter's hostile values from the registry.
//! `u32` slots get field edges and random words. Each case must not panic
//! and must keep the contract of
//! [`contract_violation`](agaa_math::registry::contract_violation): no NaN
//! from finite input, no ∞ below 2¹⁰⁴, non-finite inputs handled as the
//! f64 reference's guards handle them.
//!
//! Cases are split over threads by index, each chunk drawing from its own
//! stream of the seed, so a run is the same on any number of cores.

use crate::failures::FailureRow;
use crate::target::Target;
use agaa_math::registry::{Entry, contract_violation};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

/// Cases per function when none are asked for: 10⁷.
pub const DEFAULT_FUZZ_CASES: u64 = 10_000_000;
/// Cases per chunk: the unit a thread draws and checks at once.
const CHUNK: u64 = 1 << 14;
/// Failures kept per function (the count goes on past it).
const KEPT: usize = 64;

/// The outcome for one function.
#[derive(Debug, Clone)]
pub struct FuzzStats {
    /// Function.
    pub function: &'static str,
    /// Cases run.
    pub cases: u64,
    /// Cases with at least one non-finite input.
    pub non_finite_inputs: u64,
    /// Cases that broke the contract.
    pub failures: u64,
    /// Cases that panicked (counted in `failures` too).
    pub panics: u64,
    /// The first failures by case index, with what broke.
    pub examples: Vec<(u64, FailureRow, String)>,
    /// Wall time in seconds.
    pub seconds: f64,
}

/// SplitMix64: a small, fast, well-mixed stream per chunk.
struct Stream(u64);

impl Stream {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// Special f32 values every slot may take.
const SPECIAL: &[f32] = &[
    0.0,
    -0.0,
    1.0e-40,
    -1.0e-40,
    1.0e-45,
    f32::MIN_POSITIVE,
    -f32::MIN_POSITIVE,
    1.0,
    -1.0,
    0.99999994,
    1.0000001,
    1.0e-20,
    1.0e20,
    -1.0e20,
    1.0e30,
    f32::MAX,
    -f32::MAX,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
];

/// Special u32 values.
const SPECIAL_U32: &[u32] = &[0, 1, 2, 3, 4, 7, 8, 15, 16, 255, 0xffff, 0x7f80_0000, 0x7fc0_0000, u32::MAX];

/// One hostile f32 in place of the domain value `x`.
fn hostile_f32(x: f64, s: &mut Stream) -> f32 {
    match s.below(6) {
        0 => SPECIAL[s.below(SPECIAL.len() as u64) as usize],
        // Any finite bit pattern.
        1 => loop {
            let f = f32::from_bits(s.next() as u32);
            if f.is_finite() {
                break f;
            }
        },
        // The domain value at another scale, either sign.
        2 => {
            let k = s.below(121) as i32 - 60;
            let sign = if s.below(2) == 0 { 1.0 } else { -1.0 };
            (x * 2f64.powi(k) * sign) as f32
        }
        // A few ULPs away.
        3 => {
            let b = (x as f32).to_bits() as i64 + s.below(9) as i64 - 4;
            f32::from_bits(b.clamp(0, u32::MAX as i64) as u32)
        }
        4 => -(x as f32),
        _ => (s.unit() * 4.0 - 2.0) as f32,
    }
}

/// Draws case `index` of `entry` into `row` (flat, f32 values as f64).
fn draw(
    entry: &Entry,
    hostile: &[Vec<Vec<f64>>],
    offsets: &[usize],
    is_u32: &[bool],
    s: &mut Stream,
    row: &mut Vec<f64>,
) {
    row.clear();
    entry.sample(&mut || s.unit(), row);
    // A quarter of the rows put one parameter's registry hostile value in.
    if s.below(4) == 0 {
        let p = s.below(hostile.len() as u64) as usize;
        if !hostile[p].is_empty() {
            let v = &hostile[p][s.below(hostile[p].len() as u64) as usize];
            row[offsets[p]..offsets[p] + v.len()].copy_from_slice(v);
        }
    }
    // Then each slot turns hostile with a probability drawn per row, so rows
    // range from one bad slot to all of them.
    let p = [0.05, 0.2, 0.5, 1.0][s.below(4) as usize];
    for (k, x) in row.iter_mut().enumerate() {
        if s.unit() >= p {
            continue;
        }
        *x = if is_u32[k] {
            let w =
                if s.below(2) == 0 { SPECIAL_U32[s.below(SPECIAL_U32.len() as u64) as usize] } else { s.next() as u32 };
            w as f64
        } else {
            hostile_f32(*x, s) as f64
        };
    }
}

/// Fuzzes `entry` with `cases` cases from `seed` on `threads` threads.
pub fn fuzz(entry: &'static Entry, cases: u64, seed: u64, threads: usize) -> FuzzStats {
    let start = Instant::now();
    let hostile: Vec<Vec<Vec<f64>>> = entry.params.iter().map(|p| p.domain.hostile(p.ty)).collect();
    let offsets: Vec<usize> = entry
        .params
        .iter()
        .scan(0, |o, p| {
            let at = *o;
            *o += p.ty.width();
            Some(at)
        })
        .collect();
    let is_u32 = entry.input_is_u32();
    let chunks = cases.div_ceil(CHUNK);
    let next = std::sync::atomic::AtomicU64::new(0);
    let stream_seed = seed ^ crate::cases::fnv(entry.name);
    let parts: Vec<FuzzStats> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads.max(1))
            .map(|_| {
                scope.spawn(|| {
                    let mut st = FuzzStats {
                        function: entry.name,
                        cases: 0,
                        non_finite_inputs: 0,
                        failures: 0,
                        panics: 0,
                        examples: Vec::new(),
                        seconds: 0.0,
                    };
                    let mut row = Vec::with_capacity(entry.input_width());
                    loop {
                        let c = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if c >= chunks {
                            break st;
                        }
                        let mut s = Stream(stream_seed ^ c.wrapping_mul(0xD6E8_FEB8_6659_FD93));
                        for index in c * CHUNK..((c + 1) * CHUNK).min(cases) {
                            draw(entry, &hostile, &offsets, &is_u32, &mut s, &mut row);
                            st.cases += 1;
                            if row.iter().zip(&is_u32).any(|(x, u)| !u && !x.is_finite()) {
                                st.non_finite_inputs += 1;
                            }
                            let why = match catch_unwind(AssertUnwindSafe(|| (entry.cpu)(&row))) {
                                Ok(got) => contract_violation(entry, &row, &got),
                                Err(p) => {
                                    st.panics += 1;
                                    let msg = p
                                        .downcast_ref::<String>()
                                        .cloned()
                                        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                                        .unwrap_or_default();
                                    Some(format!("panic: {msg}"))
                                }
                            };
                            if let Some(why) = why {
                                st.failures += 1;
                                if st.examples.len() < KEPT {
                                    st.examples.push((index, FailureRow::new(entry, Target::Cpu, &row), why));
                                }
                            }
                        }
                    }
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().expect("a fuzz worker panicked outside a case")).collect()
    });
    let mut total = FuzzStats {
        function: entry.name,
        cases: 0,
        non_finite_inputs: 0,
        failures: 0,
        panics: 0,
        examples: Vec::new(),
        seconds: 0.0,
    };
    for p in parts {
        total.cases += p.cases;
        total.non_finite_inputs += p.non_finite_inputs;
        total.failures += p.failures;
        total.panics += p.panics;
        total.examples.extend(p.examples);
    }
    // Each worker kept its first failures and took chunks in order, so the
    // first KEPT overall are among them, whatever the thread count.
    total.examples.sort_by_key(|e| e.0);
    total.examples.truncate(KEPT);
    total.seconds = start.elapsed().as_secs_f64();
    total
}
