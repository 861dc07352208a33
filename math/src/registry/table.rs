//! The table itself: one `entry!` per mirrored function, in module order.

use super::Domain;
use super::flat::{Cursor, FromFlat, ToFlat};
use super::{Bound, Entry, GGX_ANISO, GGX_LOBE, GSAMPLE, GTEXELS, Param, SGGX, Ty};

/// The two evaluations of `$module::$f` over flat rows: f32, and the f64
/// reference of f32-rounded inputs.
macro_rules! eval_pair {
    ($module:ident :: $f:ident ( $($p:ident),* )) => {
        (
            |x: &[f64]| {
                let mut c = Cursor(x);
                $(let $p = FromFlat::read(&mut c);)*
                let mut out = Vec::new();
                crate::$module::$f($($p),*).flat(&mut out);
                out
            },
            |x: &[f64]| {
                let mut c = Cursor(x);
                $(let $p = FromFlat::read(&mut c);)*
                let mut out = Vec::new();
                crate::$module::reference::$f($($p),*).flat(&mut out);
                out
            },
        )
    };
}

macro_rules! entry {
    (
        $module:ident :: $f:ident ( $($p:ident : $ty:expr => $dom:expr),* $(,)? ) -> $out:expr,
        bound: $bound:expr,
        hard: [$($hard:expr),* $(,)?] $(,)?
    ) => {{
        #[allow(clippy::type_complexity)]
        const EVAL: (fn(&[f64]) -> Vec<f64>, fn(&[f64]) -> Vec<f64>) = eval_pair!($module::$f($($p),*));
        Entry {
            name: stringify!($f),
            module: stringify!($module),
            params: &[$(Param { name: stringify!($p), ty: $ty, domain: $dom }),*],
            output: $out,
            cpu: EVAL.0,
            reference: EVAL.1,
            bound: $bound,
            hard_cases: &[$(&$hard),*],
        }
    }};
}

/// A G-buffer field accessor over a flat row (one texel): exact, so its
/// own reference.
macro_rules! field_flat {
    ($f:ident) => {
        |x: &[f64]| {
            let mut c = Cursor(x);
            let t: glam::UVec4 = FromFlat::read(&mut c);
            let mut out = Vec::new();
            crate::gbuffer::$f(t).flat(&mut out);
            out
        }
    };
}

use Domain::*;
use Ty::{F32, U32, UVec4, Vec2 as V2, Vec3 as V3};

const SUB: f64 = 1.0e-40; // an f32 subnormal: hard cases probe the flush edge
const NEAR1: f64 = 0.99999994; // 1 − 2⁻²⁴, the f32 just below 1
/// α² from `MIN_A2` = 2⁻⁶³ to 1, log-uniform: every lobe the functions take.
const A2: Domain = LogUniform(1.0842021724855044e-19, 1.0);
/// A cosine that crowds toward 1 (`1 − x` log-uniform down to 2⁻²⁴), where
/// GGX peaks and `1 − x²` cancels.
const COS: Domain = OneMinus(6.0e-8, 1.05);
/// A cosine that crowds toward 0, the grazing angles of the visibility terms.
const GRAZING: Domain = LogUniform(1.0e-8, 1.0);
const DOT: Domain = Uniform(-0.05, 1.0);
const COLOR: Domain = Uniform(0.0, 1.0);

/// Why `sggx_d_adjugate` uses little of its bound on every target (Mesa
/// returns the Rust result bit for bit).
const ADJUGATE_SLACK: &str = "the derived worst case needs det at its smallest with the cancellation at its largest, two lobes of α² = 1/16 whose frames are rotated against each other and against the axes; random pairs sit far from that corner (measured 15 ULP on 65,536 cases) and the adjugate form is kept for those rough lobes only (sggx_d covers the rest with a per-case bound)";

pub(super) static REGISTRY: &[Entry] = &[
    entry!(brdf::fd_lambert(diffuse_color: V3 => COLOR) -> V3,
        bound: Bound::ulp(3.0, 3.0, "three roundings: π to f32, 1/π, the product"),
        hard: [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [SUB, 1.0e30, 65504.0]]),
    entry!(brdf::clamp_a2(a2: F32 => Uniform(-1.0, 2.0)) -> F32,
        bound: Bound::ulp(0.0, 0.0, "a clamp is exact"),
        hard: [[0.0], [SUB], [1.0], [-1.0], [2.0]]),
    entry!(brdf::d_ggx(a2: F32 => A2, n_dot_h: F32 => COS) -> F32,
        bound: Bound::ulp(6.0, 8.0, "relative errors in units of u (k u of a result is < k ULP): d = (1 − x)(1 + x) + x²α²: 1 − x exact for x ≥ ½ (Sterbenz) or 0.5u, 1 + x 0.5u, their product 0.5u, x·x·α² 1u, the sum of non-negative terms 0.5u: d ≤ 2u; d² 4.5u, π rounded to f32 and π·d² 1u, the division 0.5u: ≤ 6u, 6 ULP. GPU: ÷ 2.5 ULP for the 0.5u: ≤ 5.5 + 2.5 = 8 ULP. (The bound was 8, GPU 12, above a count of 5 that left out π's rounding and the square's own: tightened to the count)"),
        hard: [[0.0, 1.0], [SUB, 1.0], [1.0, 1.0], [1.0, 0.0], [1.0e-4, NEAR1], [1.0e-4, 1.0], [0.5, -1.0e-3], [0.5, 1.0000001]]),
    entry!(brdf::d_ggx_vec(a2: F32 => A2, n: V3 => UnitSphere, h: V3 => Lobe { axis: "n", at: 1, lo: 1.0e-14, hi: 2.0 }) -> F32,
        bound: Bound::ulp(4.0, 9.0, "rounding: |n × h|² and (n·h)² are sums of non-negative products, d = sin²θ + c²α² one more mul-add, d², π·d² and ÷: 4 ULP (GPU ÷ 2.5 and unfused mul-adds: 9). Conditioning: the products round n and h by ≤ 2u of their norm, a backward error of 2u, and ∂ln D/∂(n·h) reaches 4/α² at the peak, so the neighbourhood (backward 2: n and h ± 2 ULP of their norm) spans what such a rounding does at every α² down to MIN_A2; near the peak of the sharpest lobes it spans more than 2⁻¹⁰ and the case is ill-conditioned").backward(2.0),
        hard: [[1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0], [0.5, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
               [SUB, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
               // The denominator floor: a short h (not unit) with n·h > 0 and n × h = 0 gives d = (n·h)²α² < α².
               [0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.001],
               // θ ≈ α at α² ≈ 10⁻⁴: where |n × h|² carries its largest relative error (111 ULP).
               [1.0726786e-4, -0.70622855, 0.70731097, -0.030861733, -0.7123084, 0.7010961, -0.032877952]]),
    entry!(brdf::vis_smith(a2: F32 => A2, n_dot_v: F32 => GRAZING, n_dot_l: F32 => GRAZING) -> F32,
        bound: Bound::ulp(8.0, 14.0, "each factor: x(x − x·α²) + α² ≤ 2 ULP (terms ≥ 0), √ halves it, + x adds 0.5; product and reciprocal add 1.5. GPU: √ inherits inverseSqrt (2 ULP) and ÷ is 2.5 ULP"),
        hard: [[0.0, 0.0, 0.0], [SUB, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0e-4, 1.0, 0.0], [0.5, -1.0e-3, -2.0e-3], [1.0e-4, 1.0e-3, NEAR1]]),
    entry!(brdf::vis_smith_joint_approx(a2: F32 => A2, n_dot_v: F32 => GRAZING, n_dot_l: F32 => GRAZING) -> F32,
        bound: Bound::ulp(8.0, 12.0, "√α² 0.5 ULP; 1 − α loses relative accuracy only where α·(…) dominates; two nested mul-adds of non-negative terms ≤ 3 ULP each, sum and 0.5/x add 1 (GPU ÷ 2.5, √ from inverseSqrt 2)"),
        hard: [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0e-4, 0.0, 1.0], [0.5, -1.0e-3, 0.5], [SUB, 1.0, 1.0]]),
    entry!(brdf::f_schlick(specular_color: V3 => COLOR, v_dot_h: F32 => DOT) -> V3,
        bound: Bound::ulp(8.0, 10.0, "relative errors in units of u (k u of a result is < k ULP): m = 1 − x is exact by Sterbenz for x ≥ ½ and rounds by u/2 below, which Fc = m⁵ multiplies by 5 (2.5u) and 1 − Fc's polynomial by ≤ 4 (2u); pow5's three products 1.5u; 1 − Fc = x(1 + m(1 + m(1 + m(1 + m)))), four nested mul-adds of non-negative terms and a product, ≤ 4.5u; the blend f90·Fc + F0·(1 − Fc), two products and a sum of non-negative terms, 1u more: ≤ 8u, 8 ULP. No cancellation anywhere, so no neighbourhood. GPU: mul-adds fused or not, 2 more").raised("written 6 (GPU 8) with the polynomial; the full diff's 65,536 cases reached 6.1 ULP, and the count above, in relative units, was made after that measurement (9e1b53a)"),
        hard: [[0.04, 0.04, 0.04, 1.0], [0.04, 0.04, 0.04, 0.0], [1.0, 1.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.5], [0.5, 0.01, 0.2, -1.0e-3], [0.9, 0.6, 0.3, NEAR1]]),
    entry!(brdf::diffuse_color(base_color: V3 => COLOR, metallic: F32 => COLOR) -> V3,
        bound: Bound::ulp(2.0, 2.0, "b·(1 − m): 1 − m is exact by Sterbenz for m ≥ ½ and within 0.5 ULP below, where it is ≥ ½ (so no cancellation anywhere, m → 1 included), and the product adds 0.5: ≤ 1 ULP relative, 2 with the binade rounding of ULP(result)"),
        hard: [[1.0, 0.5, 0.0, 0.0], [1.0, 0.5, 0.0, 1.0], [1.0, 1.0, 1.0, NEAR1], [0.2, 0.3, 0.4, -1.0]]),
    entry!(brdf::specular_color(base_color: V3 => COLOR, metallic: F32 => COLOR, specular: F32 => COLOR) -> V3,
        bound: Bound::ulp(4.0, 4.0, "0.08·s, 1 − m, two products and a sum of non-negative terms: 4 roundings, no cancellation"),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.5], [1.0, 1.0, 1.0, 1.0, 0.5], [0.04, 0.04, 0.04, 0.5, 0.5], [0.3, 0.2, 0.1, 2.0, -1.0]]),
    entry!(brdf::half_vector(v: V3 => UnitSphere, l: V3 => UnitSphere) -> V3,
        bound: Bound::ulp(4.0, 6.0, "v + l rounds each component by 0.5u of its operands, a backward error of ≤ 1u each, which cancels for v ≈ −l, where the direction is as sensitive as the neighbourhood shows (backward 2 for both inputs' roundings); |s|², √ and ÷ add 2.5 ULP (GPU inverseSqrt 2, ÷ 2.5: 6)").backward(2.0),
        hard: [[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0, 0.0, -1.0], [1.0, 0.0, 0.0, 0.0, 1.0, 0.0], [0.6, 0.0, 0.8, -0.6, 0.0, -0.79999995]]),
    entry!(brdf::standard_shading(diffuse_color: V3 => COLOR, specular_color: V3 => COLOR, a2: F32 => A2,
            n: V3 => UnitSphere, v: V3 => UnitSphere, l: V3 => Mirror { axis: "n", at: 7, view: "v", at_view: 10, lo: 1.0e-14, hi: 2.0 }) -> V3,
        bound: Bound::ulp(4.0, 12.0, "rounding of the result: the products fd·nl and F·(D·Vis·nl) and their sum, 4 ULP (GPU ÷ in D and Vis, inverseSqrt in the half vector: 12). Everything upstream (the half vector, n·h, n·l, n·v, 1 − v·h) errs by ≤ 2u of unit operands, a backward error of 2u in the inputs (backward 2); D's peak (∂ln D/∂(n·h) = 4/α² at α² down to MIN_A2) and n·l, n·v → 0 are ill-conditioned, which the neighbourhood's hull measures per case").backward(2.0),
        hard: [[0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, SUB, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 0.25, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0]]),
    entry!(brdf::wrap_shading(diffuse_color: V3 => COLOR, wrap: F32 => Uniform(0.0, 1.0), n: V3 => UnitSphere, l: V3 => UnitSphere) -> V3,
        bound: Bound::ulp(6.0, 9.0, "c/π (3 roundings, see fd_lambert); ÷ (1 + w) and the product add 1.5 (GPU ÷ 2.5: 9). n·l + w cancels near the wrapped terminator n·l = −w: the dot's rounding is ≤ 2u of the unit inputs, a backward error of 2u (backward 2), which the neighbourhood turns into the result's spread there").backward(2.0),
        hard: [[0.5, 0.5, 0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.5, 0.5, 0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
               [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0], [1.0, 1.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.6, 0.0, -0.8]]),
    entry!(guard::pow5(x: F32 => Uniform(0.0, 1.0)) -> F32,
        bound: Bound::ulp(4.0, 4.0, "x²: 1 rounding; x⁴ doubles it and adds 1; ×x adds 1: 4"),
        hard: [[0.0], [1.0], [NEAR1], [SUB]]),
    entry!(guard::normalize_or(v: V3 => Uniform(-1.0, 1.0), fallback: V3 => UnitSphere) -> V3,
        bound: Bound::ulp(4.0, 9.0, "|v|² (squares, no cancellation) 3, √ halves it and adds 1, ÷ adds 1: 3.5; GPU √ from inverseSqrt 2 + ÷ 2.5, then ÷ 2.5: 8.5"),
        hard: [[0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-20, 0.0, 0.0, 0.0, 1.0, 0.0], [1.0e-19, 0.0, 0.0, 0.0, 1.0, 0.0], [3.0, 4.0, 0.0, 1.0, 0.0, 0.0],
               // |v|² = MIN_LEN2 exactly (2⁻⁶³ squared): the guard's edge, which normalizes.
               [1.0842022e-19, 0.0, 0.0, 0.0, 1.0, 0.0]]),
    entry!(guard::orthonormal_tangent(n: V3 => UnitSphere) -> V3,
        bound: Bound::ulp(4.0, 6.0, "1/(s + n.z) and ≤ 3 products: 4 ULP (GPU ÷ 2.5: 6). 1 + s·x²·a cancels toward 0 near n = ±X; its rounding is n perturbed by ≤ 1u of its norm (backward 1)").backward(1.0),
        hard: [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]),
    entry!(toksvig::toksvig_a2(a2: F32 => A2, normal_length: F32 => OneMinus(1.0e-9, 1.0)) -> F32,
        bound: Bound::ulp(6.0, 8.0, "1 − α² and 1 − |N̄| each 0.5 ULP (exact by Sterbenz near 1); numerator and denominator are sums of non-negative terms, ≤ 2.5 ULP each; the division adds 0.5 (GPU 2.5)"),
        hard: [[0.0, 1.0], [1.0, 0.0], [0.0, 0.0], [1.0e-4, 1.0], [1.0e-4, 0.0], [0.5, NEAR1], [0.5, SUB], [0.3, 2.0], [0.3, -1.0],
               // The length slack's edge 1 − 2⁻²⁰ (counts as 1) and the f32 below it (widens by ~2⁻¹⁹: 2% of α² = 10⁻⁴).
               [1.0e-4, 0.99999905], [1.0e-4, 0.9999990]]),
    entry!(sggx::sggx_from_normal(n: V3 => UnitSphere, a2: F32 => A2) -> SGGX,
        bound: Bound::ulp(3.0, 3.0, "α² + (1 − α²)n²: two products and a sum of non-negative terms; off-diagonals: two products, which cross 0, where their rounding is n perturbed by 1u (backward 1)").backward(1.0),
        hard: [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0], [0.57735026, 0.57735026, 0.57735026, SUB], [1.0, 0.0, 0.0, 0.5]]),
    entry!(sggx::sggx_add(acc: SGGX => SggxSurface(1.0e-3, 1.0), s: SGGX => SggxSurface(1.0e-3, 1.0), weight: F32 => Uniform(0.0, 1.0)) -> SGGX,
        bound: Bound::ulp(1.0, 1.0, "one product and one sum: 1 ULP without cancellation; off-diagonals of opposite sign cancel, and the product's rounding is the weight perturbed by 1u (backward 1). A fused multiply-add is within the same bound").backward(1.0),
        hard: [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.5]]),
    entry!(sggx::sggx_quad(s: SGGX => SggxPair(1.0e-8, 1.0), w: V3 => UnitSphere) -> F32,
        bound: Bound::ulp(4.0, 4.0, "six products and five sums: where no term cancels, 4 ULP relative (the terms pair up); where off-diagonal terms cancel against the diagonal, each product's rounding is S or ω perturbed by ≤ 2u of its size (backward 2)").backward(2.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]]),
    entry!(sggx::sggx_sigma(s: SGGX => SggxPair(1.0e-8, 1.0), w: V3 => UnitSphere) -> F32,
        bound: Bound::ulp(4.0, 6.0, "√ of sggx_quad (4 ULP, backward 2): halves the relative error and adds 0.5; the neighbourhood is the quadratic form's, whose spread the √ halves in the hull itself (GPU √ inherits inverseSqrt: 6)").backward(2.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]),
    entry!(sggx::sggx_d(s: SGGX => SggxPair(1.0e-8, 1.0), m: V3 => UnitSphere) -> F32,
        bound: Bound::ulp(4.0, 4.0, "the principal frame's entries are quadratic forms of the inputs, good to ≤ 4u of |S| (a backward error, backward 4); D = 1/(π√|S| (mᵀS⁻¹m)²) from them in 4 roundings. A nearly singular S (α² down to 10⁻⁸) makes D as sensitive to those 4u as the hull shows, past 2⁻¹⁰ (ill-conditioned) for the sharpest lobes near their peak").backward(4.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
               // A glossy surface lobe (α² = 10⁻⁴, n = (0.48, −0.6, 0.64)) seen 0.57° off its peak: the adjugate of the entries is 8% off, this route 1.3e-5.
               [0.23047696, 0.360064, 0.40965904, -0.2879712, 0.30716928, -0.3839616, 0.4721677, -0.60621667, 0.639968],
               // Regression: nearly isotropic S, whose axis is the hint: dropping the off-block terms cost 7e-5 relative.
               [0.9987335, 0.99913937, 0.99790275, 9.1208005e-4, -9.599631e-5, -7.0702044e-5, 0.7828785, 0.46875995, -0.40910304]]),
    entry!(sggx::sggx_d_adjugate(s: SGGX => SggxPair(0.0625, 1.0), m: V3 => UnitSphere) -> F32,
        bound: Bound::ulp(1024.0, 1024.0, "det and q cancel: their absolute errors ~4ε·|S|³ relative to det ≥ α⁴ give ~4ε/α⁴ = 2¹⁰ ULP at the domain's α² = 1/16 (module docs); the rest (square, √, ÷) adds a few").slack(ADJUGATE_SLACK).gpu_slack(ADJUGATE_SLACK),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]]),
    entry!(sggx::sggx_principal(s: SGGX => SggxAniso(1.0e-8, 0.2), hint: V3 => UnitCap(0.9)) -> V3,
        bound: Bound::ulp(4.0, 4.0, "the eigenvector of the largest eigenvalue from the rows of S − λ₃I: their rounding is S perturbed by ≤ 4u of |S| (backward 4), which moves the axis by that over the gap λ₃ − λ₂, as the hull measures per case; the normalization adds 4 ULP").backward(4.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0],
               [0.5, 0.5, 1.0e-4, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0],
               // Regression: 262 ULP on lavapipe and llvmpipe before the Rayleigh step (acos/cos error).
               [0.6997465, 0.3726197, 0.5407165, -0.27962565, -0.29707393, -0.030332021, -0.11427487, -0.46151236, 0.8797429],
               [0.5659552, 0.74155694, 0.3103951, 0.13384254, -0.15310638, -0.32431656, -0.13507894, -0.94540864, 0.296574]]),
    entry!(sggx::sggx_eigenvalues(s: SGGX => SggxAniso(1.0e-8, 0.2)) -> V3,
        bound: Bound::ulp(4.0, 4.0, "λ₃ = nᵀSn (Rayleigh, second order in the axis), λ₁, λ₂ from the tangent block: quadratic forms whose rounding is S perturbed by ≤ 4u of |S| (backward 4); m ∓ r and the products add 4 ULP. Near-singular S: small eigenvalues are exactly as sensitive as the hull shows").backward(4.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.5, 0.25, 0.0, 0.0, 0.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0]]),
    entry!(sggx::sggx_to_ggx(s: SGGX => SggxPair(1.0e-8, 1.0), hint: V3 => UnitCap(0.9)) -> GGX_LOBE,
        bound: Bound::ulp(4.0, 4.0, "α² = √(λ₁λ₂)/λ₃ from sggx_eigenvalues (backward 4) plus the √, product and ÷: 4 ULP").backward(4.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0]]),
    entry!(sggx::sggx_to_ggx_aniso(s: SGGX => SggxAniso(1.0e-8, 0.2), hint: V3 => UnitCap(0.9)) -> GGX_ANISO,
        bound: Bound::ulp(4.0, 4.0, "the normal is sggx_principal's and the ratios come from sggx_eigenvalues' quadratic forms, each S perturbed by ≤ 4u of |S| (backward 4; written 2 before, which left out the normal's 4: the acceptance intervals found a case at 1.06 of it), which moves the tangent by that over λ₂ − λ₁ (unbounded as the lobe turns isotropic: the hull passes 2⁻¹⁰ and the case is ill-conditioned); the √ and ÷ add 4 ULP. GPU: the tangent's angle goes through atan2 and cos/sin, which WGSL makes accurate to an absolute error (2⁻¹¹ allowed), so GPU targets add an absolute term").backward(4.0).gpu_abs(4.0e-6).measured("the GPU's absolute 4e-6 is 3× what lavapipe's and llvmpipe's atan2, cos and sin were measured to cost on the unit tangent's components (≤ 1.3e-6), not derived; WGSL would allow 2⁻¹¹"),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 4.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]),
    entry!(sggx::sggx_specular(s: SGGX => SggxPair(1.0e-8, 1.0), n: V3 => UnitSphere, v: V3 => UnitSphere, l: V3 => Mirror { axis: "n", at: 6, view: "v", at_view: 9, lo: 1.0e-14, hi: 2.0 }, specular_color: V3 => COLOR) -> V3,
        bound: Bound::ulp(4.0, 12.0, "D (sggx_d) and σ(ω) (sggx_sigma) from quadratic forms that perturb S, v and l by ≤ 2u of their size (backward 2), F and the half vector as standard_shading; the final products 4 ULP (GPU ÷ and inverseSqrt: 12). D·Vis capped at MAX_SGGX_D_VIS").backward(2.0),
        hard: [[1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.04, 0.04, 0.04],
               [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.04, 0.04, 0.04],
               [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]]),
    entry!(aggregate::aggregate_lobe_mean(mean_normal: V3 => Ball(1.0e-9, 1.0), mean_a2: F32 => A2) -> GGX_LOBE,
        bound: Bound::ulp(4.0, 9.0, "normalize_or (4 ULP, GPU 9); α² is clamped, exact"),
        hard: [[0.0, 0.0, 0.0, 0.01], [0.0, 0.0, 1.0, 2.0], [1.0e-20, 0.0, 0.0, -1.0]]),
    entry!(aggregate::aggregate_lobe_toksvig(mean_normal: V3 => Ball(1.0e-9, 1.0), mean_a2: F32 => A2) -> GGX_LOBE,
        bound: Bound::ulp(4.0, 9.0, "normalize_or (4 ULP, GPU 9) and toksvig_a2 of |N̄|: the length is √ of a sum of squares, ≤ 2u of |N̄| (a backward error: backward 2), and α'² = α² + (1 − L)/L… grows without bound in relative terms as L → 1 at small α², as the hull shows. A case whose |N̄| lies within that rounding of the snap at 1 − 2⁻²⁰ has both sides of the jump in its neighbourhood and is ill-conditioned (the last hard row). The entry had backward 4 before, chosen so the old secant's step would reach the snap, not counted").backward(2.0),
        hard: [[0.0, 0.0, 0.0, 0.01], [0.0, 0.0, 1.0, 0.01], [0.0, 0.0, 0.99999994, 1.0e-6], [1.0e-20, 0.0, 0.0, 0.5],
               // f32 |N̄| rounds onto the snap (1 − 2⁻²⁰), the exact length is 1.8e-8 below it.
               [0.0021837219, 0.019981852, 0.999797, 1.0e-6]]),
    entry!(aggregate::aggregate_lobe_sggx(s: SGGX => SggxPair(1.0e-8, 1.0), mean_normal: V3 => UnitCap(0.9), mean_a2: F32 => LogUniform(1.0e-8, 1.0)) -> GGX_LOBE,
        bound: Bound::ulp(4.0, 9.0, "n: normalize_or (4 ULP, GPU 9); q = nᵀSn and tr S are sums of ≤ 6 terms whose rounding perturbs S by ≤ 4u of |S| (backward 4); tr S − q ~ 2α̃²q cancels for sharp lobes, which the hull measures per case").backward(4.0),
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.01, 0.01, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5], [0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.01],
               // Regression: nearly isotropic S; rounding noise chose the axis (128 ULP) before the isotropy test.
               [0.9987335, 0.99913937, 0.99790275, 9.1208005e-4, -9.599631e-5, -7.0702044e-5, 0.7828785, 0.46875995, -0.40910304, 0.9987]]),
    entry!(kaplanyan::quad_mean_step(v: V3 => UnitSphere, dv: V3 => Uniform(-0.5, 0.5), pixel: U32 => Integer(0, 4096)) -> V3,
        bound: Bound::ulp(1.0, 1.0, "dv·(±½) is exact; one subtraction: 0.5 ULP where it does not cancel; where it does, the exact difference of perturbed inputs (backward 1: each operand's own 0.5u)").backward(1.0),
        hard: [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.1, 0.0, 0.0, 1.0], [0.5, 0.5, 0.5, 1.0, 1.0, 1.0, 4294967295.0]]),
    entry!(kaplanyan::kaplanyan_hpp(normal: V3 => Ball(1.0e-9, 0.5), tangent: V3 => UnitBand(0.2), quad_normal: V3 => UnitCap(0.8)) -> V2,
        bound: Bound::ulp(8.0, 16.0, "two normalizations (4 ULP each, GPU 9), a cross product and Gram-Schmidt dot products whose rounding is the inputs perturbed by ≤ 8u of their size (backward 8): the projection onto the half-vector plane divides by N·q, so a quad normal far from the normal amplifies them by what the hull measures (GPU ÷ and inverseSqrt: 16)").backward(8.0),
        hard: [[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
               [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0],
               // An interpolated (non-unit) normal and a tangent with a normal component: the function normalizes both.
               [0.0, 0.0, 2.0, 1.0, 0.0, 0.5, 0.3, 0.2, 1.0], [0.0, 0.48, 0.36, 0.6, 0.8, 0.0, 0.1, 0.7, 0.7]]),
    entry!(kaplanyan::kaplanyan_rect(dhpp_dx: V2 => Uniform(-1.0, 1.0), dhpp_dy: V2 => Uniform(-1.0, 1.0), max_footprint: F32 => Uniform(0.0, 1.0)) -> V2,
        bound: Bound::ulp(1.0, 1.0, "|a| + |b| then an exact ×½ and a min: one rounding"),
        hard: [[0.0, 0.0, 0.0, 0.0, 0.3], [1.0e30, 0.0, 0.0, 0.0, 0.3], [0.1, 0.1, 0.1, 0.1, -1.0]]),
    entry!(kaplanyan::kaplanyan_a2(a2: F32 => A2, rect: V2 => Uniform(0.0, 0.3), boost: F32 => Uniform(0.0, 4.0)) -> F32,
        bound: Bound::ulp(3.0, 3.0, "r², ×2b, max and a sum of non-negative terms: ≤ 2.5 ULP"),
        hard: [[0.0, 0.0, 0.0, 2.0], [1.0e-4, 0.0, 0.0, 2.0], [1.0e-4, 0.3, 0.3, 2.0], [1.0, 0.3, 0.3, 2.0], [0.5, 0.1, 0.1, -1.0]]),
    entry!(cluster::cluster_distance(model_a: U32 => Integer(0, 1), depth_a: F32 => SignedLog(0.1, 1000.0), normal_a: V3 => UnitSphere,
            model_b: U32 => Integer(0, 1), depth_b: F32 => SignedLog(0.1, 1000.0), normal_b: V3 => Lobe { axis: "normal_a", at: 2, lo: 1.0e-14, hi: 2.0 }) -> F32,
        bound: Bound::ulp(8.0, 10.0, "|Δz|/max: 2 roundings (GPU ÷ 2.5); |n_a − n_b|/2: three differences, squares and a sum of non-negative terms ≤ 4, √ halves it and adds 0.5 (GPU: inherits inverseSqrt, 2), ×½ exact; each term ÷ its tolerance (1 rounding) and a sum of non-negative terms (1): ≤ 7.5"),
        hard: [[0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0],
               [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 1.0e-30, 0.0, 0.0, 1.0, 0.0, 1.0e30, 0.0, 0.0, -1.0],
               [0.0, 5.0, 1.0, 0.0, 0.0, 0.0, 5.0, -1.0, 0.0, 0.0],
               // Depths of one negative sign (a view space looking down +Z): the scale is max(|z|), not max(z).
               [0.0, -3.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.6, 0.8], [0.0, -2.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0]]),
    entry!(cluster::meta_pack(sample_count: U32 => Integer(1, 16), mask: U32 => Integer(0, 65535), model0: U32 => Integer(0, 15), model1: U32 => Integer(0, 15)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "integer bit operations are exact"),
        // The last row is a regression: u32::MAX was once rounded through f32 to 2³².
        hard: [[8.0, 255.0, 15.0, 15.0], [16.0, 65535.0, 255.0, 255.0], [4.0, 255.0, 17.0, 1.0], [1.0, 0.0, 0.0, 0.0], [32.0, 4294967295.0, 0.0, 0.0]]),
    entry!(cluster::meta_aggregate(packed: U32 => Integer(0, 65535), sample_index: U32 => Integer(0, 15)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "integer bit operations are exact"),
        hard: [[65535.0, 15.0], [0.0, 0.0], [1.0, 40.0]]),
    entry!(cluster::meta_model(packed: U32 => Integer(0, 4294967295), sample_count: U32 => Integer(1, 16), which: U32 => Integer(0, 1)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "integer bit operations are exact"),
        hard: [[65535.0, 8.0, 1.0], [4294967295.0, 16.0, 1.0], [0.0, 1.0, 0.0], [61440.0, 4.0, 3.0]]),
    entry!(packing::oct_encode(n: V3 => UnitSphere) -> V2,
        bound: Bound::ulp(3.0, 5.0, "|x| + |y| + |z| (sums of non-negative terms: 1 ULP), the two divisions 0.5 (GPU 2.5: 5); the lower-hemisphere fold 1 − |p| cancels toward 0 at the equator, where the L1 sum's rounding is n perturbed by 2u (backward 2)").backward(2.0),
        hard: [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [-0.6, 0.0, -0.8], [0.57735026, -0.57735026, -0.57735026]]),
    entry!(packing::oct_decode(e: V2 => Uniform(-1.0, 1.0)) -> V3,
        bound: Bound::ulp(5.0, 10.0, "1 − |x| − |y| cancels near the fold: its roundings are e perturbed by 2u (backward 2); then normalize_or (4 ULP, GPU 9) and the fold's sign flip (exact)").backward(2.0),
        hard: [[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0], [0.5, 0.5], [1.0, 1.0], [-1.0, -1.0], [2.0, -3.0], [0.25, -0.75]]),
    entry!(packing::pack_r11g11b10(c: V3 => LogUniform(1.0e-6, 6.0e4)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "bit manipulation of the f32 input and round-to-nearest-even, both exact"),
        hard: [[0.0, 0.0, 0.0], [65024.0, 65024.0, 64512.0], [1.0e6, 1.0e6, 1.0e6], [-1.0, 0.5, 2.0],
               [6.103515625e-5, 6.0e-5, 1.0e-9], [1.0078125, 1.0234375, 1.046875], [SUB, 1.0e-7, 65023.0]]),
    entry!(packing::pack_r11g11b10_dithered(c: V3 => LogUniform(1.0e-6, 6.0e4), rank: U32 => Integer(0, 15), count: U32 => Integer(1, 16)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "bit manipulation of the f32 input and an integer comparison of its dropped bits, both exact"),
        hard: [[0.0, 0.0, 0.0, 0.0, 8.0], [65024.0, 65024.0, 64512.0, 7.0, 8.0], [1.0e6, 1.0e6, 1.0e6, 15.0, 16.0], [-1.0, 0.5, 2.0, 3.0, 4.0],
               [6.103515625e-5, 6.0e-5, 1.0e-9, 1.0, 2.0], [1.0078125, 1.0234375, 1.046875, 0.0, 1.0], [1.0078125, 1.0234375, 1.046875, 0.0, 2.0],
               [1.0078125, 1.0234375, 1.046875, 1.0, 2.0], [0.3, 0.3, 0.3, 20.0, 0.0], [SUB, 1.0e-7, 65023.0, 2.0, 3.0],
               // On a threshold: 2·count·rest = (2(count − rank) − 1)·2^drop
               // (¾ and ¼ of a step at count 2, rank 0 and 1), which rounds up.
               [1.01171875, 1.00390625, 1.0234375, 0.0, 2.0], [1.00390625, 1.01171875, 1.0078125, 1.0, 2.0]]),
    entry!(packing::unpack_r11g11b10(packed: U32 => Integer(0, 4294967295)) -> V3,
        bound: Bound::ulp(0.0, 0.0, "assembling f32 bits and a power-of-two scaling: exact"),
        hard: [[0.0], [4294967295.0], [2047.0], [1.0], [4290772992.0], [4194304.0]]),
    entry!(packing::unorm_bits(x: F32 => Uniform(-0.1, 1.1), bits: U32 => Integer(8, 16)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "one product and a floor of values < 2¹⁶: the product is correctly rounded on every target, the floor exact"),
        hard: [[0.0, 8.0], [1.0, 8.0], [0.5, 8.0], [0.5, 16.0], [-1.0, 16.0], [2.0, 8.0], [0.001960784, 8.0]]),
    entry!(packing::unorm_value(code: U32 => Integer(0, 65535), bits: U32 => Integer(16, 16)) -> F32,
        bound: Bound::ulp(0.0, 0.0, "a format: the value is defined as the f32 product code · fl(1/(2ᵇ − 1)), bit-identical on every target (a product is correctly rounded everywhere, WGSL's ÷ is not), so the reference is that product; it is within 1.5 ULP of the quotient, which packing_unorm's oracle checks on every code"),
        hard: [[0.0, 8.0], [255.0, 8.0], [128.0, 8.0], [65535.0, 16.0], [1.0, 16.0]]),
    entry!(packing::f16_bits(x: F32 => LogUniform(1.0e-9, 7.0e4)) -> U32,
        bound: Bound::ulp(0.0, 0.0, "bit manipulation and round-to-nearest-even of an exact power-of-two scaling: exact"),
        hard: [[0.0], [-0.0], [65504.0], [65519.0], [65520.0], [1.0e6], [6.103515625e-5], [6.1e-5], [5.9604645e-8], [2.9802322e-8], [1.0009765625], [1.00048828125], [-2.5]]),
    entry!(packing::f16_value(h: U32 => Integer(0, 31743)) -> F32,
        bound: Bound::ulp(0.0, 0.0, "assembling f32 bits, and a power-of-two scaling for denormals: exact"),
        hard: [[0.0], [1.0], [1023.0], [1024.0], [31743.0], [32768.0], [64511.0], [15360.0]]),
    entry!(light::light_falloff(dist2: F32 => LogUniform(1.0e-6, 1.0e4), inv_radius: F32 => LogUniform(1.0e-3, 10.0)) -> F32,
        bound: Bound::ulp(8.0, 12.0, "x = d²/r²: 2 roundings; the window (1 − x)² and ÷ (d² + 1): 6 ULP of non-cancelling operations (GPU ÷ 2.5 twice: 12). As d → r the window cancels (relative condition 2x/(1 − x), unbounded): the roundings of x are d² perturbed by ≤ 4u (backward 4), which the neighbourhood turns into the window's spread per case, so the domain reaches the light's edge").backward(4.0),
        hard: [[0.0, 0.05], [1.0, 0.05], [4.0, 0.09], [100.0, 0.09], [400.0, 0.1], [-1.0, 0.05], [1.0, 0.0], [0.99999994, 0.0]]),
    entry!(view::view_position(ndc: V2 => Uniform(-1.0, 1.0), view_depth: F32 => LogUniform(0.01, 10000.0), tan_half_fov: V2 => Uniform(0.1, 2.0)) -> V3,
        bound: Bound::ulp(2.0, 2.0, "two products per component: 1 ULP; negation is exact"),
        hard: [[0.0, 0.0, 1.0, 1.0, 1.0], [1.0, -1.0, 1.0e30, 2.0, 2.0], [1.0, 1.0, 0.0, 1.0, 1.0]]),
    entry!(tonemap::tonemap_karis(c: V3 => LogUniform(1.0e-3, 1.0e3)) -> V3,
        bound: Bound::ulp(2.0, 3.5, "1 + max: 0.5 ULP, the division 0.5 (GPU 2.5)"),
        hard: [[0.0, 0.0, 0.0], [65504.0, 65504.0, 65504.0], [1.0e30, 0.0, 0.0], [-1.0, 0.5, 2.0], [SUB, SUB, SUB]]),
    entry!(tonemap::tonemap_karis_inv(t: V3 => OneMinus(1.6e-5, 1.0)) -> V3,
        bound: Bound::ulp(2.0, 3.5, "1 − T is exact by Sterbenz for T ≥ ½ and 0.5 ULP below, the division 0.5 (GPU 2.5); T is clamped at TONEMAP_T_MAX, so the result stays finite"),
        hard: [[0.0, 0.0, 0.0], [0.99998474, 0.0, 0.0], [1.0, 1.0, 1.0], [-1.0, 0.5, 0.2]]),
    Entry {
        name: "gbuffer_encode",
        module: "gbuffer",
        params: &[
            Param { name: "s", ty: GSAMPLE, domain: Sample },
            Param { name: "object", ty: U32, domain: Integer(0, 255) },
        ],
        output: GTEXELS,
        cpu: gbuffer_encode_flat,
        reference: gbuffer_encode_flat,
        bound: Bound::ulp(
            0.0,
            0.0,
            "a format: the texel bits are defined by the f32 operations themselves (oct_encode's code is f32 by definition, the unorm and f16 roundings are written out), so the reference is the f32 function and every target must give the same bits",
        ),
        hard_cases: &[
            &[0.0, 0.0, 1.0, 1.0, 0.5, 0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.01, 1.0, 0.0, 0.0, 0.0],
            &[0.0, 0.0, -1.0, 1000.0, 1.0, 1.0, 1.0, 1.0, 65504.0, 70000.0, 1.0e-7, 1.0, 1.0, 0.0, 3.0, 0.0, 255.0],
            &[
                0.6,
                0.0,
                -0.8,
                2.0,
                -1.0,
                2.0,
                0.501960813999176,
                0.5,
                6.1e-5,
                1.0009765625,
                1.00048828125,
                0.75,
                1.0e-4,
                0.3333,
                1.0,
                0.0,
                7.0,
            ],
        ],
    },
    Entry {
        name: "gbuffer_decode",
        module: "gbuffer",
        params: &[
            Param { name: "surface", ty: UVec4, domain: Texel0 },
            Param { name: "material", ty: UVec4, domain: Texel1 },
        ],
        output: GSAMPLE,
        cpu: gbuffer_decode_flat::<false>,
        reference: gbuffer_decode_flat::<true>,
        bound: Bound::ulp(
            5.0,
            10.0,
            "depth, α² and the f16 emissive are exact; v/255 and v/65535 one correctly rounded division (GPU 2.5 ULP); the normal is oct_decode's (5 ULP, GPU 10). oct_decode's fold 1 − |x| − |y| cancels near the equator, a 2ε absolute error in components near 0 (oct_decode's backward 2 there), and the texels are u32, exact inputs with no neighbourhood to span: the 5 ULP, counted at the normal's scale (its largest component, ≥ 1/√3), are ≥ 5u = 3.0e-7 absolute, which holds that 2ε = 2.4e-7. (An absolute floor of 2.4e-7 did before, and applied to every slot, the exact ones too)",
        ),
        hard_cases: &[
            &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[1065353216.0, 1065353216.0, 0.0, 1065353216.0, 4294967295.0, 4294967295.0, 2080340991.0, 4278418431.0],
            &[
                1120403456.0,
                3204448256.0,
                1056964608.0,
                953267991.0,
                2155905152.0,
                2147516416.0,
                1006648320.0,
                16855040.0,
            ],
        ],
    },
    field_entry("gbuffer_depth", Texel0, F32, field_flat!(gbuffer_depth), "f32 bits: exact"),
    Entry {
        name: "gbuffer_normal",
        module: "gbuffer",
        params: &[Param { name: "surface", ty: UVec4, domain: Texel0 }],
        output: V3,
        cpu: field_flat!(gbuffer_normal),
        reference: gbuffer_normal_reference,
        bound: Bound::ulp(5.0, 10.0, "oct_decode's bound, for gbuffer_decode's reason"),
        hard_cases: &[
            &[0.0, 0.0, 0.0, 0.0],
            &[1065353216.0, 1065353216.0, 0.0, 1065353216.0],
            &[1120403456.0, 3204448256.0, 1056964608.0, 953267991.0],
        ],
    },
    field_entry("gbuffer_a2_widened", Texel0, F32, field_flat!(gbuffer_a2_widened), "f32 bits: exact"),
    field_entry("gbuffer_shading_model", Texel1, U32, field_flat!(gbuffer_shading_model), "a bit field: exact"),
    field_entry("gbuffer_emissive", Texel1, V3, field_flat!(gbuffer_emissive), "f16 codes: exact"),
    field_entry("gbuffer_emissive_bits", Texel1, U32, field_flat!(gbuffer_emissive_bits), "bit operations: exact"),
    entry!(material::material_normal(normal: V3 => UnitCap(0.8), tangent: V3 => UnitBand(0.2), sign: F32 => Uniform(-1.0, 1.0), tangent_normal: V3 => UnitCap(0.5)) -> V3,
        bound: Bound::ulp(8.0, 16.0, "the frame: N normalized (3.5 ULP, GPU 8.5), T = t − N(N·t) normalized, B = N × T; with N within 37° of +Z and t within 12° of the xy plane they are at least 41° apart, so the Gram-Schmidt difference keeps ≥ 0.66 of |t| and does not cancel. Its dot products and the cross product are the inputs perturbed by ≤ 4u of their size (backward 4); the combination T m.x + B m.y + N m.z (three products and two sums, ≤ 2.5u of |m|, the frame orthonormal so |result| = |m|) and the last normalization (3.5) make 6 ULP of forward rounding, 8 with the binade rounding of ULP(result) (GPU inverseSqrt and ÷ in three normalizations: 16)").backward(4.0)
            .gpu_slack("Mesa's ÷ and inverseSqrt round as the CPU's do here (lavapipe returns the CPU's result bit for bit, llvmpipe within 4 ULP of it: agaa_bench::expect::MESA), where WGSL allows the 2.5 and 2 ULP the 16 counts; the CPU uses a third of its 8"),
        hard: [[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
               // A zero normal (+Z), a tangent along the normal (Duff's tangent), a zero map value (N).
               [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.6, 0.0, 0.8], [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.6, 0.0, 0.8],
               [0.0, 0.6, 0.8, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
               // A sign of 0 keeps the bitangent; an interpolated (short) normal and tangent.
               [0.0, 0.3, 0.5, 0.5, 0.1, 0.0, 0.0, -0.3, 0.4, 0.866]]),
    entry!(material::material_a2(roughness: F32 => Uniform(0.0, 1.0), normal_length: F32 => OneMinus(1.0e-9, 1.0), rect: V2 => Uniform(0.0, 0.3), boost: F32 => Uniform(0.0, 4.0)) -> F32,
        bound: Bound::ulp(11.0, 13.0, "R² and R⁴: 2 roundings; toksvig_a2 (6 ULP, GPU 8) and kaplanyan_a2 (3), each of relative condition ≤ 1 in its α² (α'² = α² + (1 − α²) tan² θ̄ and α² + v grow no faster than α² relatively): 11 ULP (GPU 13)"),
        hard: [[0.0, 1.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0, 0.0], [0.5, 1.0, 0.0, 0.0, 0.0], [0.5, 0.5, 0.0, 0.0, 0.0],
               [0.1, 1.0, 0.3, 0.3, 2.0], [2.0, 1.0, 0.0, 0.0, 0.0], [-1.0, NEAR1, 0.0, 0.0, 0.0], [0.3, 0.0, 0.0, 0.0, 0.0]]),
    Entry {
        name: "material_sample",
        module: "material",
        params: &[
            Param { name: "base_color", ty: V3, domain: COLOR },
            Param { name: "metallic", ty: F32, domain: COLOR },
            Param { name: "roughness", ty: F32, domain: COLOR },
            Param { name: "specular", ty: F32, domain: COLOR },
            Param { name: "emissive", ty: V3, domain: Uniform(0.0, 100.0) },
            Param { name: "tangent_normal", ty: V3, domain: UnitCap(0.5) },
            Param { name: "normal", ty: V3, domain: UnitCap(0.8) },
            Param { name: "tangent", ty: V3, domain: UnitBand(0.2) },
            Param { name: "sign", ty: F32, domain: Uniform(-1.0, 1.0) },
            Param { name: "depth", ty: F32, domain: LogUniform(0.1, 1000.0) },
            Param { name: "shadow", ty: F32, domain: COLOR },
            Param { name: "shading_model", ty: U32, domain: Integer(0, 2) },
        ],
        output: GSAMPLE,
        cpu: material_sample_flat::<false>,
        reference: material_sample_flat::<true>,
        bound: Bound::ulp(
            11.0,
            16.0,
            "the normal is material_normal's (8 ULP over inputs ± 4, GPU 16) and α² material_a2's at no filter (R⁴: 2 roundings, then clamp_a2, exact); every other field is copied: 11 and 16 are the larger of the two functions' bounds",
        )
        .backward(4.0),
        hard_cases: &[
            &[0.5, 0.5, 0.5, 0.0, 0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 10.0, 1.0, 0.0],
            &[1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 100.0, 0.0, 0.0, 0.6, 0.0, 0.8, 0.0, 0.6, 0.8, 0.0, 1.0, 0.0, -1.0, 0.1, 0.0, 2.0],
            &[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1000.0, 0.5, 1.0],
        ],
    },
];

/// `material_sample` over a flat row: the f32 function, or (`REFERENCE`)
/// the same sample with the normal and α² from the f64 `material_normal`
/// and `material_a2`; every other field is copied, so the two differ only
/// there.
fn material_sample_flat<const REFERENCE: bool>(x: &[f64]) -> Vec<f64> {
    let mut c = Cursor(x);
    let base_color: glam::Vec3 = FromFlat::read(&mut c);
    let [metallic, roughness, specular]: [f32; 3] = std::array::from_fn(|_| FromFlat::read(&mut c));
    let emissive: glam::Vec3 = FromFlat::read(&mut c);
    let [tangent_normal, normal, tangent]: [glam::Vec3; 3] = std::array::from_fn(|_| FromFlat::read(&mut c));
    let [sign, depth, shadow]: [f32; 3] = std::array::from_fn(|_| FromFlat::read(&mut c));
    let model: u32 = FromFlat::read(&mut c);
    let s = crate::material::material_sample(
        base_color,
        metallic,
        roughness,
        specular,
        emissive,
        tangent_normal,
        normal,
        tangent,
        sign,
        depth,
        shadow,
        model,
    );
    let mut out = Vec::new();
    s.flat(&mut out);
    if REFERENCE {
        use crate::material::reference::{material_a2, material_normal};
        let n = material_normal(normal.as_dvec3(), tangent.as_dvec3(), sign as f64, tangent_normal.as_dvec3());
        out[..3].copy_from_slice(&n.to_array());
        out[12] = material_a2(roughness as f64, 1.0, glam::DVec2::ZERO, 0.0);
    }
    out
}

/// The registry entry of an exact G-buffer field accessor of one texel
/// (`Texel0`: the surface, `Texel1`: the material), with gbuffer_decode's
/// hard cases of that texel.
const fn field_entry(
    name: &'static str,
    domain: Domain,
    output: Ty,
    eval: fn(&[f64]) -> Vec<f64>,
    why: &'static str,
) -> Entry {
    const SURFACE: &[&[f64]] = &[
        &[0.0, 0.0, 0.0, 0.0],
        &[1065353216.0, 1065353216.0, 0.0, 1065353216.0],
        &[1120403456.0, 3204448256.0, 1056964608.0, 953267991.0],
    ];
    const MATERIAL: &[&[f64]] = &[
        &[0.0, 0.0, 0.0, 0.0],
        &[4294967295.0, 4294967295.0, 2080340991.0, 4278418431.0],
        &[2155905152.0, 2147516416.0, 1006648320.0, 16855040.0],
    ];
    let hard_cases = if matches!(domain, Texel0) { SURFACE } else { MATERIAL };
    Entry {
        name,
        module: "gbuffer",
        params: if matches!(domain, Texel0) {
            &[Param { name: "surface", ty: UVec4, domain: Texel0 }]
        } else {
            &[Param { name: "material", ty: UVec4, domain: Texel1 }]
        },
        output,
        cpu: eval,
        reference: eval,
        bound: Bound::ulp(0.0, 0.0, why),
        hard_cases,
    }
}

/// `gbuffer_normal`'s reference: the f64 `oct_decode` of the texel's code.
fn gbuffer_normal_reference(x: &[f64]) -> Vec<f64> {
    let code = glam::DVec2::new(f32::from_bits(x[1] as u32) as f64, f32::from_bits(x[2] as u32) as f64);
    crate::packing::reference::oct_decode(code).to_array().to_vec()
}

/// `gbuffer_decode` over a flat row: the f32 function, or (`REFERENCE`) the
/// same decode with the normal from the f64 `oct_decode`. Every other field
/// is exact, so the two differ only by the normalization's rounding.
fn gbuffer_decode_flat<const REFERENCE: bool>(x: &[f64]) -> Vec<f64> {
    let mut c = Cursor(x);
    let t0: glam::UVec4 = FromFlat::read(&mut c);
    let t1: glam::UVec4 = FromFlat::read(&mut c);
    let s = crate::gbuffer::gbuffer_decode(t0, t1);
    let mut out = Vec::new();
    s.flat(&mut out);
    if REFERENCE {
        let e = glam::DVec2::new(f32::from_bits(t0.y) as f64, f32::from_bits(t0.z) as f64);
        let n = crate::packing::reference::oct_decode(e);
        out[..3].copy_from_slice(&n.to_array());
    }
    out
}

/// `gbuffer_encode` over a flat row (its own reference: a format).
fn gbuffer_encode_flat(x: &[f64]) -> Vec<f64> {
    let mut c = Cursor(x);
    let s: crate::gbuffer::GSample = FromFlat::read(&mut c);
    let object: u32 = FromFlat::read(&mut c);
    let mut out = Vec::new();
    crate::gbuffer::gbuffer_encode(s, object).flat(&mut out);
    out
}
