//! agaa-math's robustness contract, as one check the tests and the fuzz share.
//!
//! - A finite input gives no NaN. It gives ±∞ only where the exact result
//!   (the f64 reference) lies beyond [`SPURIOUS_OVERFLOW`] in magnitude.
//!   Decoders of bit patterns ([`BIT_DECODERS`]) are the exception: a code
//!   that encodes NaN or ±∞ decodes to it, as the reference does.
//! - A non-finite input gives, in each slot, a finite result exactly where
//!   the f64 reference does. The reference runs the same guards, whose
//!   documented handling is the contract: a clamped parameter maps NaN to
//!   its lower bound and ±∞ to its ends, anything else propagates. NaN and
//!   ±∞ count as one class: which comes out depends on rounding (∞·(1 − F)
//!   is ∞ in f64 and NaN where 1 − F rounds to 0 in f32).

use super::Entry;

/// Results whose exact magnitude exceeds 2¹⁰⁴ = `f32::MAX`·2⁻²⁴ may come out
/// as ±∞: a product of three or four operands overflows f32 within 24
/// binades of the top before the quotient that brings it back. No value the
/// library handles lives there: colors stop at `HDR_MAX` = 65024, view
/// depths and distances at 10⁶, α² at 1, the SGGX entries at 1.
pub const SPURIOUS_OVERFLOW: f64 = 2.028_240_960_365_167e31; // 2¹⁰⁴ exactly

/// Functions that decode bit patterns: a NaN or infinite code (an f16 or
/// f32 field) decodes to what it encodes.
pub const BIT_DECODERS: &[&str] = &["f16_value", "gbuffer_decode"];

/// What `got`, the Rust f32 result of `entry` on `row`, does against the
/// contract, if anything: `None` when it keeps it.
pub fn contract_violation(entry: &Entry, row: &[f64], got: &[f64]) -> Option<String> {
    let is_u32 = entry.input_is_u32();
    let finite_in = row.iter().zip(&is_u32).all(|(x, u)| *u || x.is_finite());
    let want = (entry.reference)(row);
    let names = entry.output_names();
    for (k, (&g, &r)) in got.iter().zip(&want).enumerate() {
        let why = if finite_in {
            if BIT_DECODERS.contains(&entry.name) && !r.is_finite() {
                (g.to_bits() != r.to_bits() && !(g.is_nan() && r.is_nan()))
                    .then_some("a code decoded unlike the reference")
            } else if g.is_nan() {
                Some("finite input, NaN result")
            } else if g.is_infinite() && r.abs() <= SPURIOUS_OVERFLOW {
                Some("finite input, an infinite result where the exact one is below 2^104")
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
