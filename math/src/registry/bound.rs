//! A function's allowed error against its f64 reference: what its
//! acceptance intervals ([`super::interval`]) are built from.

/// The allowed error of a function against its f64 reference.
///
/// Per case and output slot the result must lie in the slot's acceptance
/// interval ([`super::Entry::acceptance`]): the f64 reference over the
/// inputs' rounding neighbourhood of radius [`Bound::backward`] ULP of each
/// parameter's size, widened by [`Bound::cpu_ulp`] or [`Bound::gpu_ulp`]
/// ULP (and [`Bound::gpu_abs`] on GPU targets), unless the case is ill-conditioned
/// ([`super::ILL_CONDITIONED`]), when only the robustness contract and the
/// GPU targets' expectation apply.
///
/// How the terms are derived. A correctly rounded operation adds at most u
/// = 2⁻²⁴ relative error, and one f32 ULP is between u and 2u relative, so
/// k roundings that do not cancel cost at most k ULP: the ULP counts are
/// the roundings of a well-conditioned evaluation, or of the steps after
/// the one that cancels. Where a step cancels (a difference of nearly equal
/// products, a cosine near 1), its rounding errors are those of its
/// operands: the computed value is the exact one of inputs perturbed by a
/// few u each of their size (a dot product of unit vectors errs by a few u
/// of its operands' norms), so `backward` counts the roundings that reach
/// an input, and m u ≤ m ULP of the input's size is the neighbourhood's
/// radius. A function that is well conditioned everywhere has `backward =
/// 0`: a plain ULP bound around the reference. There is no absolute floor:
/// the ULPs are counted at the output's scale (a vector's largest
/// component), so a component near 0 of a unit vector may err by k u of
/// the vector, as vector arithmetic does, and nothing more.
///
/// GPU targets add what WGSL allows per operation: ÷ 2.5 ULP, `inverseSqrt`
/// 2 ULP with `sqrt` inherited from it, `exp2`/`log2` 3 + 2|x| ULP, the
/// trigonometric functions an absolute error (2⁻¹¹ in WGSL), and fused or
/// unfused `a·b + c` alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// ULPs allowed for the Rust f32 function (correctly rounded `+ − × ÷ √`).
    pub cpu_ulp: f64,
    /// ULPs allowed on a GPU target (WGSL's accuracy rules, lavapipe's lowerings).
    pub gpu_ulp: f64,
    /// The backward error, in ULP of each parameter's size: the radius of
    /// the rounding neighbourhood the acceptance interval spans. 0 for a
    /// plain ULP bound.
    pub backward: f64,
    /// Error allowed on GPU targets only in the output's vector slots, as a
    /// share of the vector's scale (an absolute error on a unit vector):
    /// WGSL's trigonometric functions are accurate to an absolute error,
    /// not a relative one, and a direction built from them errs by that in
    /// every component; 0 when none. Scalar slots never get it.
    pub gpu_abs: f64,
    /// Why: the operations the bound is derived from.
    pub reason: &'static str,
    /// Where the numbers come from: counted, or set or raised after a
    /// measurement.
    pub basis: Basis,
    /// Why the measured error may use less than [`STALE_SHARE`] of the
    /// CPU bound (the stale-bound test reads it); empty when it does not.
    pub slack: &'static str,
    /// The same for the GPU bound on the Mesa targets (`tests/all/mirror.rs`
    /// reads it); empty when it does not.
    pub gpu_slack: &'static str,
}

/// Where a bound's numbers come from, said honestly: a count of roundings
/// written before any measurement, or a number a measurement set or moved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Basis {
    /// Counted from the operations (the reason shows the count), and no
    /// measurement has moved it.
    Derived,
    /// Derived, then raised after a measurement broke it: what, from what,
    /// to what.
    Raised(&'static str),
    /// A part set from a measurement (a multiple of what was measured),
    /// not derived: which part and from what.
    Measured(&'static str),
}

impl Basis {
    /// `derived`, `raised: …`, `measured: …`.
    pub fn describe(&self) -> String {
        match self {
            Basis::Derived => "derived".into(),
            Basis::Raised(note) => format!("raised: {note}"),
            Basis::Measured(note) => format!("measured: {note}"),
        }
    }
}

/// The share of its bound below which a function's measured maximum error
/// (fixed-seed cases, well-conditioned ones) makes the bound stale unless
/// [`Bound::slack`] (CPU) or [`Bound::gpu_slack`] (GPU) says why: ⅛. A
/// bound derived by counting roundings is a worst case the random cases
/// reach within a factor of a few; eight is past that.
pub const STALE_SHARE: f64 = 0.125;

impl Bound {
    /// A plain derived bound: `cpu` and `gpu` ULP, no neighbourhood, no floor.
    pub const fn ulp(cpu: f64, gpu: f64, reason: &'static str) -> Bound {
        Bound {
            cpu_ulp: cpu,
            gpu_ulp: gpu,
            backward: 0.0,
            gpu_abs: 0.0,
            reason,
            basis: Basis::Derived,
            slack: "",
            gpu_slack: "",
        }
    }
    /// The same with a rounding neighbourhood of `backward` ULP.
    pub const fn backward(self, backward: f64) -> Bound {
        Bound { backward, ..self }
    }
    /// The same with a GPU-only error on the output's directions.
    pub const fn gpu_abs(self, gpu_abs: f64) -> Bound {
        Bound { gpu_abs, ..self }
    }
    /// The same, raised after a measurement ([`Basis::Raised`]).
    pub const fn raised(self, note: &'static str) -> Bound {
        Bound { basis: Basis::Raised(note), ..self }
    }
    /// The same, with a part set from a measurement ([`Basis::Measured`]).
    pub const fn measured(self, note: &'static str) -> Bound {
        Bound { basis: Basis::Measured(note), ..self }
    }
    /// The same with a reason for a small measured share of the CPU bound.
    pub const fn slack(self, slack: &'static str) -> Bound {
        Bound { slack, ..self }
    }
    /// The same with a reason for a small measured share of the GPU bound.
    pub const fn gpu_slack(self, gpu_slack: &'static str) -> Bound {
        Bound { gpu_slack, ..self }
    }
    /// The bound as a short formula: `8 ULP`, `4 ULP over inputs ± 2 ULP`,
    /// `4 ULP + 4.0e-6 on directions`.
    pub fn describe(&self, gpu: bool) -> String {
        let mut s = format!("{} ULP", if gpu { self.gpu_ulp } else { self.cpu_ulp });
        if self.backward > 0.0 {
            s.push_str(&format!(" over inputs ± {} ULP", self.backward));
        }
        if gpu && self.gpu_abs > 0.0 {
            s.push_str(&format!(" + {:.1e} on directions", self.gpu_abs));
        }
        s
    }
}
