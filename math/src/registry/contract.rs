//! agaa-math's robustness contract, as one check the tests and the fuzz share.
//!
//! - A finite input of magnitude at most [`CONTRACT_MAX`] in every slot
//!   gives no NaN, and no ±∞ where the exact result (the f64 reference)
//!   is a finite f32. Decoders of bit patterns ([`BIT_DECODERS`]) are the
//!   exception: a code that encodes NaN or ±∞ decodes to it, as the
//!   reference does. Larger finite inputs never panic; their result is
//!   unspecified (see [`CONTRACT_MAX`]).
//! - A non-finite input gives, in each slot, a finite result exactly where
//!   the f64 reference does. The reference runs the same guards, whose
//!   documented handling is the contract: a clamped parameter maps NaN to
//!   its lower bound and ±∞ to its ends, anything else propagates. NaN and
//!   ±∞ count as one class: which comes out depends on rounding (∞·(1 − F)
//!   is ∞ in f64 and NaN where 1 − F rounds to 0 in f32). An infinite input
//!   beside a finite one below [`CONTRACT_MIN`] in magnitude (not 0) has an
//!   unspecified result: a product f32 underflows to 0 and f64 does not
//!   meets the ∞ as 0·∞ = NaN on one side and ∞ on the other.

use super::Entry;

/// The largest input magnitude the finite-result promise covers: 2³².
///
/// Up to it no square, cube or product of four inputs leaves f32's range
/// (2¹²⁸ ≥ (2³²)⁴), so every guard sees a finite value. Past it a length or
/// determinant can overflow to ∞ and come back as ∞ − ∞; keeping those
/// finite would take a rescaling by the largest component before every dot
/// product and normalization (3 to 4 more operations per vector operation
/// on the GPU) for inputs no renderer makes: colors stop at `HDR_MAX` =
/// 65024, view depths and distances at 10⁶, α² and the SGGX entries at 1,
/// and every vector parameter is a direction. Past it a function still
/// never panics; its result is unspecified.
pub const CONTRACT_MAX: f64 = 4_294_967_296.0;

/// The smallest non-zero magnitude beside an infinite input for which the
/// finiteness class is promised: 2⁻³² = 1/[`CONTRACT_MAX`].
///
/// A product of four inputs of magnitude ≥ 2⁻³² is ≥ 2⁻¹²⁸, above f32's
/// smallest subnormal 2⁻¹⁴⁹, so it does not underflow to 0 and a 0·∞ in the
/// f32 function is a 0·∞ in the f64 reference too. Below it (a subnormal,
/// or 10⁻³⁰ squared) f32 rounds a product to 0 that f64 keeps, and 0·∞ =
/// NaN meets ∞·tiny = ∞: the fuzz found exactly that in SGGX functions
/// (every case it printed had a subnormal or tiny input beside the ∞) once
/// ±∞ inputs were checked at all (before, the magnitude test for
/// [`CONTRACT_MAX`] skipped them as "past 2³²").
pub const CONTRACT_MIN: f64 = 1.0 / CONTRACT_MAX;

/// Functions that decode bit patterns: a NaN or infinite code (an f16 or
/// f32 field) decodes to what it encodes.
pub const BIT_DECODERS: &[&str] =
    &["f16_value", "gbuffer_decode", "gbuffer_depth", "gbuffer_normal", "gbuffer_a2_widened", "gbuffer_emissive"];

/// What `got`, the Rust f32 result of `entry` on `row`, does against the
/// contract, if anything: `None` when it keeps it.
pub fn contract_violation(entry: &Entry, row: &[f64], got: &[f64]) -> Option<String> {
    let is_u32 = entry.input_is_u32();
    let finite_in = row.iter().zip(&is_u32).all(|(x, u)| *u || x.is_finite());
    // Finite inputs past CONTRACT_MAX have an unspecified result; ±∞ is not
    // one of them (it is checked below, against the reference's class), but
    // ±∞ beside a tiny input is (CONTRACT_MIN).
    let floats = || row.iter().zip(&is_u32).filter(|(_, u)| !**u).map(|(x, _)| x.abs());
    if floats().any(|x| x.is_finite() && x > CONTRACT_MAX) {
        return None;
    }
    if floats().any(|x| x == f64::INFINITY) && floats().any(|x| x > 0.0 && x < CONTRACT_MIN) {
        return None;
    }
    // The common case, finite in and finite out, needs no reference (but a
    // bit decoder's finite result may be the wrong decoding of a NaN or ∞ code).
    if finite_in && got.iter().all(|g| g.is_finite()) && !BIT_DECODERS.contains(&entry.name) {
        return None;
    }
    let want = (entry.reference)(row);
    let names = entry.output_names();
    for (k, (&g, &r)) in got.iter().zip(&want).enumerate() {
        let why = if finite_in {
            if BIT_DECODERS.contains(&entry.name) && !r.is_finite() {
                (g.to_bits() != r.to_bits() && !(g.is_nan() && r.is_nan()))
                    .then_some("a code decoded unlike the reference")
            } else if g.is_nan() {
                Some("finite input, NaN result")
            } else if g.is_infinite() && r.abs() <= f32::MAX as f64 {
                Some("finite input, an infinite result where the exact one is a finite f32")
            } else {
                None
            }
        } else {
            (g.is_finite() != (r as f32).is_finite())
                .then_some("non-finite input, finite where the reference is not or the reverse")
        };
        if let Some(why) = why {
            return Some(format!("{why}: {} = {g:e}, reference {r:e}", names[k]));
        }
    }
    None
}
