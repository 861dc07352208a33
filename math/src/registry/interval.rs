//! Acceptance intervals: the values a correct f32 evaluation may return at
//! one case, built the way the WebGPU CTS builds them, and the cases too
//! ill-conditioned for any interval to mean something.
//!
//! For an output slot of an [`Entry`] at an input row `x` (its f32 values):
//!
//! 1. **The rounding neighbourhood.** Each f32 input slot `xᵢ` of a
//!    parameter whose largest magnitude is `N` (a scalar's own, a vector's
//!    or a matrix's largest component: [`Ty::slot_groups`]) moves to its f32
//!    neighbours `xᵢ ± δ`, `δ = m · ULP(N)`, with `m` the bound's
//!    [`Bound::backward`]: the backward error the entry's derivation counts
//!    (the roundings that act like perturbed inputs: a dot product of unit
//!    vectors errs by a few u of its operands' norms, so a zero component
//!    moves as much as the others). `u32` slots are exact and never move;
//!    `m = 0`, a function whose arithmetic is forward-stable, has the case
//!    itself as its neighbourhood.
//! 2. **The hull `[h⁻, h⁺]`.** The f64 reference (the same formula and the
//!    same guards, so every documented clamp, saturate, snap and branch of
//!    the function acts on the perturbed inputs as it would in f32) over a
//!    small search of that box: its centre, the `2n` points `x ± δ eᵢ`, and
//!    for each output slot the two corners `x ± Σᵢ sᵢ δ eᵢ`, `sᵢ` the sign
//!    of the slot's secant along `i` (where a function linear on the box
//!    takes its extremes, and where a snap or branch that only a joint move
//!    of several inputs crosses is crossed), together with the first-order
//!    enclosure `r + Σᵢ [min(0, Δᵢ⁻, Δᵢ⁺), max(0, Δᵢ⁻, Δᵢ⁺)]` of the
//!    one-sided differences `Δᵢ± = r(x ± δ eᵢ) − r(x)`: near a sharp peak,
//!    where every secant is level or nearly so and the corners go nowhere,
//!    it adds up what each input's move does. That is the box's range to
//!    first order; what curvature adds beyond it (at a peak of two unit
//!    vectors a diagonal move drops by more than the sum of the single
//!    ones) is far below the k ULP step 3 adds. A value that is not finite
//!    anywhere in the search makes the hull infinite.
//! 3. **The acceptance interval** `[h⁻ − k·ULP(h⁻) − a, h⁺ + k·ULP(h⁺) + a]`,
//!    `k` the target's ULP count ([`Bound::cpu_ulp`] or [`Bound::gpu_ulp`]:
//!    the roundings of the evaluation itself) and `a` the GPU's error on
//!    directions ([`Bound::gpu_abs`] times the scale, vector slots on GPU
//!    targets only, else 0).
//!    The ULP is taken at the larger of the end and the slot's scale (below):
//!    a vector's or a matrix's rounding is a share of its size, not of each
//!    component (a rotation `t₀ cos φ + b₀ sin φ`, a cross product or a
//!    frame built from a rounded normal errs by a few u of the unit vector
//!    in every component), which at a fold of the reference (a tangent's
//!    component at its extreme over the rotations the neighbourhood
//!    allows, where the hull is one-sided) is what lets a correct result
//!    through; for a scalar the scale is the value itself.
//! 4. **Ill-conditioned** when the hull is wider than [`ILL_CONDITIONED`]
//!    of the slot's scale, the largest |reference| in its output group (a
//!    scalar, a vector, the six entries of an SGGX matrix), or is not
//!    finite. Such a case says nothing about the formula: rounding the
//!    inputs alone moves the exact result that far. It is counted and
//!    reported apart, checked against the robustness contract and the GPU
//!    targets' expectation against the Rust result, and never counted as an
//!    accuracy pass.
//!
//! The classification is the case's (its inputs and its reference), the
//! same on every target; the interval's width is the target's.

use super::{Bound, Entry, Ty, ulp_of};

/// The hull width, relative to the slot's scale, above which a case is
/// ill-conditioned: 2⁻¹⁰.
///
/// Why there. It is 2¹³ = 8192 f32 ULP at the bottom of a binade, eight
/// times the loosest evaluation bound in the registry (`sggx_d_adjugate`'s
/// 1024 ULP), so no case is ill-conditioned because of its own bound's
/// `k`; and it is one binary16 ULP (2⁻¹⁰ relative), the precision of the
/// G-buffer's emissive and a quarter of an 8-bit display step (2⁻⁸): a
/// case whose inputs' rounding alone moves the result by more than a half
/// float can hold tells nothing about a formula, while any bound wide
/// enough to accept it would accept a wrong constant or a dropped term at
/// that size too.
pub const ILL_CONDITIONED: f64 = 1.0 / 1024.0;

/// The f64 reference of one output slot over one case's rounding
/// neighbourhood (module docs, steps 1 and 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hull {
    /// The reference at the case itself.
    pub reference: f64,
    /// Smallest value over the neighbourhood (−∞ when not finite).
    pub lo: f64,
    /// Largest value over the neighbourhood (+∞ when not finite).
    pub hi: f64,
    /// The slot's scale: the largest |reference| in its output group.
    pub scale: f64,
    /// Whether the slot's group has more than one slot (a vector, a matrix):
    /// [`Bound::gpu_abs`] applies to such slots only.
    pub vector: bool,
    /// A `u32` slot, or a reference that is not finite: only the reference
    /// itself is accepted.
    pub exact: bool,
}

impl Hull {
    /// Whether the case is ill-conditioned in this slot (module docs, step
    /// 4): never for an exact slot.
    pub fn ill_conditioned(&self) -> bool {
        let width = self.hi - self.lo;
        // A NaN or infinite width (a singularity within reach) is ill-conditioned.
        !self.exact && (!width.is_finite() || width > ILL_CONDITIONED * self.scale)
    }
}

/// The values accepted for one output slot at one case on one kind of
/// target (module docs, step 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Acceptance {
    /// The reference at the case.
    pub reference: f64,
    /// Smallest value accepted.
    pub lo: f64,
    /// Largest value accepted.
    pub hi: f64,
    /// Whether the case is ill-conditioned in this slot ([`Hull::ill_conditioned`]).
    pub ill_conditioned: bool,
}

impl Acceptance {
    /// Whether `got` lies in the interval: the reference itself (an exact
    /// slot, the same infinity), or a finite value in `[lo, hi]`. NaN never.
    pub fn accepts(&self, got: f64) -> bool {
        got == self.reference || (got.is_finite() && self.lo <= got && got <= self.hi)
    }

    /// How much of the interval `got` uses: its distance from the reference
    /// over the distance from the reference to the end on its side (≤ 1
    /// inside; +∞ for NaN, ±∞ or a value off an exact slot; 0 for the
    /// reference).
    pub fn share(&self, got: f64) -> f64 {
        if got == self.reference {
            return 0.0;
        }
        let room = if got > self.reference { self.hi - self.reference } else { self.reference - self.lo };
        let distance = (got - self.reference).abs();
        if room > 0.0 && distance.is_finite() { distance / room } else { f64::INFINITY }
    }

    /// The larger distance from the reference to an end of the interval:
    /// what a GPU result's distance from the CPU's is measured against
    /// (`agaa_bench::expect::Agreement::Share`).
    pub fn radius(&self) -> f64 {
        (self.hi - self.reference).max(self.reference - self.lo)
    }
}

impl Bound {
    /// The acceptance interval of a slot with hull `hull` on a CPU
    /// (`gpu = false`) or GPU target.
    pub fn accept(&self, hull: &Hull, gpu: bool) -> Acceptance {
        let ill_conditioned = hull.ill_conditioned();
        if hull.exact {
            return Acceptance { reference: hull.reference, lo: hull.reference, hi: hull.reference, ill_conditioned };
        }
        let ulps = if gpu { self.gpu_ulp } else { self.cpu_ulp };
        let floor = if gpu && hull.vector { self.gpu_abs * hull.scale } else { 0.0 };
        Acceptance {
            reference: hull.reference,
            lo: hull.lo - ulps * ulp_of(hull.lo.abs().max(hull.scale)) - floor,
            hi: hull.hi + ulps * ulp_of(hull.hi.abs().max(hull.scale)) + floor,
            ill_conditioned,
        }
    }
}

/// Folds a value into `[lo, hi]`; NaN makes the range everything.
fn fold(lo: &mut f64, hi: &mut f64, v: f64) {
    if v.is_nan() {
        *lo = f64::NEG_INFINITY;
        *hi = f64::INFINITY;
    } else {
        *lo = lo.min(v);
        *hi = hi.max(v);
    }
}

impl Entry {
    /// Each output slot's [`Hull`] at `row` (module docs): the f64
    /// reference over the row's rounding neighbourhood. `u32` input slots
    /// are taken as they are, the others rounded to f32 first.
    pub fn hulls(&self, row: &[f64]) -> Vec<Hull> {
        let in_u32 = self.input_is_u32();
        let x0: Vec<f64> = row.iter().zip(&in_u32).map(|(&v, &u)| if u { v } else { v as f32 as f64 }).collect();
        let r = (self.reference)(&x0);
        let out_u32 = self.output.slot_is_u32();
        let groups = self.output.slot_groups();
        let scale: Vec<f64> = groups
            .iter()
            .map(|&g| groups.iter().zip(&r).filter(|(h, _)| **h == g).map(|(_, v)| v.abs()).fold(0.0, f64::max))
            .collect();
        let mut lo = r.clone();
        let mut hi = r.clone();
        let steps = self.steps(&x0);
        if !steps.is_empty() {
            let w = r.len();
            let mut up = vec![0.0f64; w];
            let mut down = vec![0.0f64; w];
            let mut sign = vec![vec![0.0f64; steps.len()]; w];
            let mut x = x0.clone();
            for (j, &(i, d)) in steps.iter().enumerate() {
                x[i] = (x0[i] + d) as f32 as f64;
                let plus = (self.reference)(&x);
                x[i] = (x0[i] - d) as f32 as f64;
                let minus = (self.reference)(&x);
                x[i] = x0[i];
                for k in 0..w {
                    fold(&mut lo[k], &mut hi[k], plus[k]);
                    fold(&mut lo[k], &mut hi[k], minus[k]);
                    let (a, b) = (plus[k] - r[k], minus[k] - r[k]);
                    if a.is_nan() || b.is_nan() {
                        up[k] = f64::INFINITY;
                        down[k] = f64::NEG_INFINITY;
                    } else {
                        up[k] += a.max(b).max(0.0);
                        down[k] += a.min(b).min(0.0);
                    }
                    sign[k][j] = if a > b {
                        1.0
                    } else if a < b {
                        -1.0
                    } else {
                        0.0
                    };
                }
            }
            // The corners of each slot's steepest direction, each pattern once.
            let mut seen: Vec<&Vec<f64>> = Vec::new();
            for s in &sign {
                if s.iter().all(|&v| v == 0.0) || seen.contains(&s) {
                    continue;
                }
                seen.push(s);
                for direction in [1.0, -1.0] {
                    for (&(i, d), &si) in steps.iter().zip(s) {
                        x[i] = (x0[i] + direction * si * d) as f32 as f64;
                    }
                    let corner = (self.reference)(&x);
                    for k in 0..w {
                        fold(&mut lo[k], &mut hi[k], corner[k]);
                    }
                }
                x.copy_from_slice(&x0);
            }
            for k in 0..w {
                fold(&mut lo[k], &mut hi[k], r[k] + up[k]);
                fold(&mut lo[k], &mut hi[k], r[k] + down[k]);
            }
        }
        (0..r.len())
            .map(|k| {
                let exact = out_u32[k] || !r[k].is_finite();
                let (lo, hi) = if exact { (r[k], r[k]) } else { (lo[k], hi[k]) };
                let vector = groups.iter().filter(|&&g| g == groups[k]).count() > 1;
                Hull { reference: r[k], lo, hi, scale: scale[k], exact, vector }
            })
            .collect()
    }

    /// Each output slot's acceptance interval at `row` on a CPU or GPU
    /// target: [`Entry::hulls`] widened by [`Bound::accept`].
    pub fn acceptance(&self, row: &[f64], gpu: bool) -> Vec<Acceptance> {
        self.hulls(row).iter().map(|h| self.bound.accept(h, gpu)).collect()
    }

    /// The neighbourhood's steps: `(slot, δ)` for each f32 input slot of a
    /// group with a finite, non-zero largest magnitude `N`, `δ = m·ULP(N)`.
    /// Empty when `m` is 0.
    fn steps(&self, x0: &[f64]) -> Vec<(usize, f64)> {
        let m = self.bound.backward;
        let mut out = Vec::new();
        if m == 0.0 {
            return out;
        }
        let mut at = 0;
        for p in self.params {
            let groups = p.ty.slot_groups();
            let is_u32 = p.ty.slot_is_u32();
            for g in 0..groups.iter().copied().max().map_or(0, |g| g + 1) {
                let slots: Vec<usize> = (0..groups.len()).filter(|&i| groups[i] == g && !is_u32[i]).collect();
                let size = slots.iter().map(|&i| x0[at + i].abs()).fold(0.0, f64::max);
                if size > 0.0 && size.is_finite() {
                    out.extend(slots.iter().map(|&i| (at + i, m * ulp_of(size))));
                }
            }
            at += p.ty.width();
        }
        out
    }
}

impl Ty {
    /// Which group each flat slot belongs to, numbered from 0: a scalar is
    /// its own group, a vector one group, a struct one group per field
    /// (recursively), except [`super::SGGX`], one symmetric matrix, whose
    /// six entries are one group. A group shares one scale: the size its
    /// slots are perturbed by ([`Entry::hulls`]) and measured against
    /// ([`Hull::scale`]).
    pub fn slot_groups(&self) -> Vec<usize> {
        match self {
            Ty::Struct(_, fields) if *self != super::SGGX => {
                let mut out = Vec::new();
                let mut next = 0;
                for (_, t) in fields.iter() {
                    let g = t.slot_groups();
                    let n = g.iter().copied().max().map_or(0, |m| m + 1);
                    out.extend(g.iter().map(|v| v + next));
                    next += n;
                }
                out
            }
            t => vec![0; t.width()],
        }
    }
}
