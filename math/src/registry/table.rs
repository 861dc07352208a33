//! The table itself: one `entry!` per mirrored function, in module order.

use super::Domain;
use super::flat::{Cursor, FromFlat, ToFlat};
use super::{Bound, Entry, GGX_ANISO, GGX_LOBE, GSAMPLE, GTEXELS, Param, SGGX, Ty};

/// Both evaluations of `$module::$f` over flat rows.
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
        const PAIR: (fn(&[f64]) -> Vec<f64>, fn(&[f64]) -> Vec<f64>) = eval_pair!($module::$f($($p),*));
        Entry {
            name: stringify!($f),
            module: stringify!($module),
            params: &[$(Param { name: stringify!($p), ty: $ty, domain: $dom }),*],
            output: $out,
            cpu: PAIR.0,
            reference: PAIR.1,
            bound: $bound,
            hard_cases: &[$(&$hard),*],
        }
    }};
}

use Domain::*;
use Ty::{F32, U32, UVec4, Vec2 as V2, Vec3 as V3};

const SUB: f64 = 1.0e-40; // an f32 subnormal: hard cases probe the flush edge
const NEAR1: f64 = 0.99999994; // 1 − 2⁻²⁴, the f32 just below 1
const A2: Domain = LogUniform(1.0e-4, 1.0);
const DOT: Domain = Uniform(-0.05, 1.0);
const COLOR: Domain = Uniform(0.0, 1.0);

pub(super) static REGISTRY: &[Entry] = &[
    entry!(brdf::fd_lambert(diffuse_color: V3 => COLOR) -> V3,
        bound: Bound { cpu_ulp: 3.0, gpu_ulp: 3.0, abs: 0.0,
            reason: "three roundings: π to f32, 1/π, the product" },
        hard: [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [SUB, 1.0e30, 65504.0]]),
    entry!(brdf::clamp_a2(a2: F32 => Uniform(-1.0, 2.0)) -> F32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "a clamp is exact" },
        hard: [[0.0], [SUB], [1.0], [-1.0], [2.0]]),
    entry!(brdf::d_ggx(a2: F32 => A2, n_dot_h: F32 => DOT) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 12.0, abs: 0.0,
            reason: "d: 1−x and 1+x exact or 0.5 ULP, two products and a sum ≤ 2 ULP relative (no cancellation: both terms ≥ 0); d² doubles it to 4, π·d² and the division add 1 (GPU: ÷ is 2.5 ULP)" },
        hard: [[0.0, 1.0], [SUB, 1.0], [1.0, 1.0], [1.0, 0.0], [1.0e-4, NEAR1], [1.0e-4, 1.0], [0.5, -1.0e-3]]),
    entry!(brdf::d_ggx_vec(a2: F32 => A2, n: V3 => UnitSphere, h: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 384.0, gpu_ulp: 400.0, abs: 0.0,
            reason: "|n × h|²: each component n_y h_z − n_z h_y is two products of unit components and a difference, ≤ u absolute, so sin²θ is good to 2√3·u·sinθ absolute, 3.5u/θ relative, and d = sin²θ + c²α² ≥ α² + … to 3.5u·θ/(θ² + α²) ≤ 1.75u/α at θ = α; D doubles it: ≤ 3.5/α ULP = 350 at the domain's α = 10⁻² (measured 111 at θ ≈ α, which random unit pairs almost never reach: the hard cases do); d², π·d² and ÷ add a few (GPU ÷ 2.5)" },
        hard: [[1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0], [0.5, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
               [SUB, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
               // The denominator floor: a short h (not unit) with n·h > 0 and n × h = 0 gives d = (n·h)²α² < α².
               [0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.001],
               // θ ≈ α at α² ≈ 10⁻⁴: where |n × h|² carries its largest relative error (111 ULP).
               [1.0726786e-4, -0.70622855, 0.70731097, -0.030861733, -0.7123084, 0.7010961, -0.032877952]]),
    entry!(brdf::vis_smith(a2: F32 => A2, n_dot_v: F32 => DOT, n_dot_l: F32 => DOT) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 14.0, abs: 0.0,
            reason: "each factor: x(x − x·α²) + α² ≤ 2 ULP (terms ≥ 0), √ halves it, + x adds 0.5; product and reciprocal add 1.5. GPU: √ inherits inverseSqrt (2 ULP) and ÷ is 2.5 ULP" },
        hard: [[0.0, 0.0, 0.0], [SUB, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0e-4, 1.0, 0.0], [0.5, -1.0e-3, -2.0e-3], [1.0e-4, 1.0e-3, NEAR1]]),
    entry!(brdf::vis_smith_joint_approx(a2: F32 => A2, n_dot_v: F32 => DOT, n_dot_l: F32 => DOT) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 12.0, abs: 0.0,
            reason: "√α² 0.5 ULP; 1 − α loses relative accuracy only where α·(…) dominates; two nested mul-adds of non-negative terms ≤ 3 ULP each, sum and 0.5/x add 1 (GPU ÷ 2.5, √ from inverseSqrt 2)" },
        hard: [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0e-4, 0.0, 1.0], [0.5, -1.0e-3, 0.5], [SUB, 1.0, 1.0]]),
    entry!(brdf::f_schlick(specular_color: V3 => COLOR, v_dot_h: F32 => DOT) -> V3,
        bound: Bound { cpu_ulp: 6.0, gpu_ulp: 8.0, abs: 2.4e-7,
            reason: "(1 − v·h)⁵: 0.5 ULP in, ×5 through pow5, +2 for its multiplies; the blend adds 1.5. abs: 1 − Fc near Fc = 1 carries an absolute error of ε/2 = 6e-8 into a result that can be ~0; allow 4 of them" },
        hard: [[0.04, 0.04, 0.04, 1.0], [0.04, 0.04, 0.04, 0.0], [1.0, 1.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.5], [0.5, 0.01, 0.2, -1.0e-3], [0.9, 0.6, 0.3, NEAR1]]),
    entry!(brdf::diffuse_color(base_color: V3 => COLOR, metallic: F32 => COLOR) -> V3,
        bound: Bound { cpu_ulp: 2.0, gpu_ulp: 2.0, abs: 1.2e-7,
            reason: "b − b·m: one product and one subtraction; at m → 1 it cancels, leaving the product's absolute rounding (≤ ε = 1.2e-7 for b ≤ 1)" },
        hard: [[1.0, 0.5, 0.0, 0.0], [1.0, 0.5, 0.0, 1.0], [1.0, 1.0, 1.0, NEAR1], [0.2, 0.3, 0.4, -1.0]]),
    entry!(brdf::specular_color(base_color: V3 => COLOR, metallic: F32 => COLOR, specular: F32 => COLOR) -> V3,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 4.0, abs: 0.0,
            reason: "0.08·s, 1 − m, two products and a sum of non-negative terms: 4 roundings, no cancellation" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.5], [1.0, 1.0, 1.0, 1.0, 0.5], [0.04, 0.04, 0.04, 0.5, 0.5], [0.3, 0.2, 0.1, 2.0, -1.0]]),
    entry!(brdf::half_vector(v: V3 => UnitSphere, l: V3 => UnitSphere) -> V3,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 6.0, abs: 4.8e-7,
            reason: "v + l: 0.5 ULP per component but cancels for v ≈ −l; |s|², √, ÷ add 2.5 (GPU inverseSqrt 2, ÷ 2.5). abs: components near 0 of a unit vector carry the sum's absolute error, ≤ 4ε" },
        hard: [[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0, 0.0, -1.0], [1.0, 0.0, 0.0, 0.0, 1.0, 0.0], [0.6, 0.0, 0.8, -0.6, 0.0, -0.79999995]]),
    entry!(brdf::standard_shading(diffuse_color: V3 => COLOR, specular_color: V3 => COLOR, a2: F32 => LogUniform(1.0e-2, 1.0),
            n: V3 => UnitSphere, v: V3 => UnitSphere, l: V3 => UnitSphere) -> V3,
        bound: Bound { cpu_ulp: 768.0, gpu_ulp: 1024.0, abs: 2.0e-6,
            reason: "conditioning, not rounding: n·h near 1 is computed with an absolute error of ~1.5 ULP(1) (three products, two sums, and h's own error), and ∂ln D/∂(n·h) = 4(n·h)(1 − α²)/d reaches 4/α² at the peak, so D inherits up to 4/α² · 1.5 ULP = 600 ULP at the domain's α² = 10⁻²; Vis, F and the sums add ~10 (GPU ÷, √ add ~10 more). abs: n·l ≈ 0 makes the result ~0 with the dot's absolute error ε" },
        hard: [[0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 1.0e-4, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, SUB, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
               [0.5, 0.5, 0.5, 0.04, 0.04, 0.04, 0.25, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0]]),
    entry!(brdf::wrap_shading(diffuse_color: V3 => COLOR, wrap: F32 => Uniform(0.0, 1.0), n: V3 => UnitSphere, l: V3 => UnitSphere) -> V3,
        bound: Bound { cpu_ulp: 6.0, gpu_ulp: 9.0, abs: 2.4e-7,
            reason: "c/π (3 roundings, see fd_lambert); n·l + w may cancel to ~2ε absolute (the dot's error) near the wrapped terminator n·l = −w, the ÷ (1 + w) and the product add 1.5 (GPU ÷ 2.5)" },
        hard: [[0.5, 0.5, 0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0], [0.5, 0.5, 0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
               [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0], [1.0, 1.0, 1.0, -1.0, 0.0, 0.0, 1.0, 0.6, 0.0, -0.8]]),
    entry!(guard::pow5(x: F32 => Uniform(0.0, 1.0)) -> F32,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 4.0, abs: 0.0, reason: "x²: 1 rounding; x⁴ doubles it and adds 1; ×x adds 1: 4" },
        hard: [[0.0], [1.0], [NEAR1], [SUB]]),
    entry!(guard::normalize_or(v: V3 => Uniform(-1.0, 1.0), fallback: V3 => UnitSphere) -> V3,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 9.0, abs: 0.0,
            reason: "|v|² (squares, no cancellation) 3, √ halves it and adds 1, ÷ adds 1: 3.5; GPU √ from inverseSqrt 2 + ÷ 2.5, then ÷ 2.5: 8.5" },
        hard: [[0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-20, 0.0, 0.0, 0.0, 1.0, 0.0], [1.0e-19, 0.0, 0.0, 0.0, 1.0, 0.0], [3.0, 4.0, 0.0, 1.0, 0.0, 0.0],
               // |v|² = MIN_LEN2 exactly (2⁻⁶³ squared): the guard's edge, which normalizes.
               [1.0842022e-19, 0.0, 0.0, 0.0, 1.0, 0.0]]),
    entry!(guard::orthonormal_tangent(n: V3 => UnitSphere) -> V3,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 6.0, abs: 2.4e-7,
            reason: "1/(s + n.z) and ≤ 3 products: 4 ULP; GPU ÷ 2.5. abs: 1 + s·x²·a cancels toward 0 near n = ±X" },
        hard: [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]),
    entry!(toksvig::toksvig_a2(a2: F32 => A2, normal_length: F32 => Uniform(0.0, 1.0)) -> F32,
        bound: Bound { cpu_ulp: 6.0, gpu_ulp: 8.0, abs: 0.0,
            reason: "1 − α² and 1 − |N̄| each 0.5 ULP (exact by Sterbenz near 1); numerator and denominator are sums of non-negative terms, ≤ 2.5 ULP each; the division adds 0.5 (GPU 2.5)" },
        hard: [[0.0, 1.0], [1.0, 0.0], [0.0, 0.0], [1.0e-4, 1.0], [1.0e-4, 0.0], [0.5, NEAR1], [0.5, SUB], [0.3, 2.0], [0.3, -1.0],
               // The length slack's edge 1 − 2⁻²⁰ (counts as 1) and the f32 below it (widens by ~2⁻¹⁹: 2% of α² = 10⁻⁴).
               [1.0e-4, 0.99999905], [1.0e-4, 0.9999990]]),
    entry!(sggx::sggx_from_normal(n: V3 => UnitSphere, a2: F32 => A2) -> SGGX,
        bound: Bound { cpu_ulp: 3.0, gpu_ulp: 3.0, abs: 1.2e-7,
            reason: "α² + (1 − α²)n²: two products and a sum of non-negative terms; off-diagonals: two products. abs: off-diagonals cross 0" },
        hard: [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0], [0.57735026, 0.57735026, 0.57735026, SUB], [1.0, 0.0, 0.0, 0.5]]),
    entry!(sggx::sggx_add(acc: SGGX => SggxSurface(1.0e-3, 1.0), s: SGGX => SggxSurface(1.0e-3, 1.0), weight: F32 => Uniform(0.0, 1.0)) -> SGGX,
        bound: Bound { cpu_ulp: 1.0, gpu_ulp: 1.0, abs: 1.2e-7,
            reason: "one product and one sum: 1 ULP without cancellation; off-diagonals of opposite sign cancel to ≤ ε absolute (entries ≤ 1). A fused multiply-add is allowed and is within the same bound" },
        hard: [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.5]]),
    entry!(sggx::sggx_quad(s: SGGX => SggxPair(1.0e-3, 1.0), w: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 8.0, abs: 1.0e-6,
            reason: "six products and a sum in which off-diagonal terms of either sign cancel against the diagonal: ≤ 8 roundings of terms ≤ 2 in size, so ≤ 8ε·2 = 2e-6 absolute, relative where it does not cancel" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]]),
    entry!(sggx::sggx_sigma(s: SGGX => SggxPair(1.0e-3, 1.0), w: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 10.0, abs: 1.0e-6,
            reason: "√ of sggx_quad: halves its relative error, +0.5 (GPU +2 from inverseSqrt); abs: where the form cancels to ~α², as sggx_quad" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]),
    entry!(sggx::sggx_d(s: SGGX => SggxPair(1.0e-4, 1.0), m: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 40000.0, gpu_ulp: 40000.0, abs: 0.0,
            reason: "conditioning of the input, not the route: the entries of S in its principal frame are quadratic forms of O(1) entries, good to a few u absolute, so the tangent block's λ₁ ≈ α²λ₃ is good to a few u/α² relative (what rounding S to f32 also costs), and D's sensitivity to λ₁ and λ₂ is ≤ 3/2 each: ~4u/α² relative, ≤ 4/α² ULP = 40000 at the domain's α² = 10⁻⁴; measured 8774 (0.9/α²) on 3·10⁵ cases at α² ∈ [1, 2]·10⁻⁴ (pair, surface and anisotropic S alike). The axis' error only rotates the frame, so acos/cos (GPU) add nothing first order" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
               // A glossy surface lobe (α² = 10⁻⁴, n = (0.48, −0.6, 0.64)) seen 0.57° off its peak: the adjugate of the entries is 8% off, this route 1.3e-5.
               [0.23047696, 0.360064, 0.40965904, -0.2879712, 0.30716928, -0.3839616, 0.4721677, -0.60621667, 0.639968],
               // Regression: nearly isotropic S, whose axis is the hint: dropping the off-block terms cost 7e-5 relative.
               [0.9987335, 0.99913937, 0.99790275, 9.1208005e-4, -9.599631e-5, -7.0702044e-5, 0.7828785, 0.46875995, -0.40910304]]),
    entry!(sggx::sggx_d_adjugate(s: SGGX => SggxPair(0.0625, 1.0), m: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 1024.0, gpu_ulp: 1024.0, abs: 0.0,
            reason: "det and q cancel: their absolute errors ~4ε·|S|³ relative to det ≥ α⁴ give ~4ε/α⁴ = 2¹⁰ ULP at the domain's α² = 1/16 (module docs); the rest (square, √, ÷) adds a few" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]]),
    entry!(sggx::sggx_principal(s: SGGX => SggxAniso(0.0625, 0.125), hint: V3 => UnitCap(0.9)) -> V3,
        bound: Bound { cpu_ulp: 64.0, gpu_ulp: 256.0, abs: 4.0e-6,
            reason: "the eigenvector's error is the rows' rounding (~4ε·λ₃) over the gap λ₃ − λ₂ ≥ 0.5 on this domain, a few ε absolute per component, plus the normalization; components near 0 need the abs floor. GPU: Smith's λ₃ carries acos/cos error (WGSL allows 4096 ULP and 2⁻¹¹ absolute; lavapipe's gave 262 ULP in the axis before the Rayleigh step), which the Rayleigh step makes second order; 256 keeps 4x room for a trig error 1000x lavapipe's" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0],
               [0.5, 0.5, 1.0e-4, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0],
               // Regression: 262 ULP on lavapipe and llvmpipe before the Rayleigh step (acos/cos error).
               [0.6997465, 0.3726197, 0.5407165, -0.27962565, -0.29707393, -0.030332021, -0.11427487, -0.46151236, 0.8797429],
               [0.5659552, 0.74155694, 0.3103951, 0.13384254, -0.15310638, -0.32431656, -0.13507894, -0.94540864, 0.296574]]),
    entry!(sggx::sggx_eigenvalues(s: SGGX => SggxAniso(0.0625, 0.125)) -> V3,
        bound: Bound { cpu_ulp: 64.0, gpu_ulp: 1024.0, abs: 1.0e-6,
            reason: "λ₃ = nᵀSn, the Rayleigh quotient: second order in the axis error, a quadratic form (~8 roundings); λ₁, λ₂ from the tangent block: quadratic forms of entries ≤ 1 carry ~8ε absolute (abs 1e-6), m ∓ r adds 2. GPU: the axis (see sggx_principal) and the tangent basis enter only at second order; 1024 allows for WGSL's loose acos/cos" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.5, 0.25, 0.0, 0.0, 0.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0]]),
    entry!(sggx::sggx_to_ggx(s: SGGX => SggxPair(0.0625, 0.25), hint: V3 => UnitCap(0.9)) -> GGX_LOBE,
        bound: Bound { cpu_ulp: 64.0, gpu_ulp: 1024.0, abs: 4.0e-6,
            reason: "normal as sggx_principal (the pair domain, two lobes of α² ≤ 1/4 within 30°, keeps λ₃ − λ₂ ≥ ~0.6); α² = √(λ₁λ₂)/λ₃: the tangent block's ~8ε absolute error relative to α² ≥ 1/16 is ≤ 128 u plus 3 roundings; GPU as sggx_eigenvalues" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
               [1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0], [0.5, 0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0]]),
    entry!(sggx::sggx_to_ggx_aniso(s: SGGX => SggxAniso(0.0625, 0.125), hint: V3 => UnitCap(0.9)) -> GGX_ANISO,
        bound: Bound { cpu_ulp: 64.0, gpu_ulp: 1024.0, abs: 8.0e-6,
            reason: "as sggx_to_ggx; the tangent's angle has error (block error ~8ε)/(λ₂ − λ₁ = 3α_t² ≥ 0.19) and goes through atan2 and cos/sin (GPU: atan2 4096 ULP, cos/sin 2⁻¹¹ absolute)" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [1.0e-4, 4.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]),
    entry!(sggx::sggx_specular(s: SGGX => SggxPair(1.0e-4, 1.0), n: V3 => UnitSphere, v: V3 => UnitSphere, l: V3 => UnitSphere, specular_color: V3 => COLOR) -> V3,
        bound: Bound { cpu_ulp: 80000.0, gpu_ulp: 80000.0, abs: 1.0e-5,
            reason: "sggx_d (4/α² ULP, above) plus Vis: σ(ω)² = ωᵀSω ≥ λ₁ at grazing ω carries ~4u absolute, 2u/α² relative in σ, so each factor n·ω + σ(ω) ≤ 2u/α² and Vis ≤ 4u/α²: 8/α² ULP = 80000 at α² = 10⁻⁴ (measured 5602 on 4·10⁵ cases); F and the half vector add ~10; abs: n·v, n·l ≈ 0 and F ≈ 0 terms as in standard_shading" },
        hard: [[1.0e-4, 1.0e-4, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.04, 0.04, 0.04],
               [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.04, 0.04, 0.04],
               [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]]),
    entry!(aggregate::aggregate_lobe_mean(mean_normal: V3 => Uniform(-0.6, 0.6), mean_a2: F32 => A2) -> GGX_LOBE,
        bound: Bound { cpu_ulp: 4.0, gpu_ulp: 9.0, abs: 0.0, reason: "normalize_or (4 ULP, GPU 9); α² is clamped, exact" },
        hard: [[0.0, 0.0, 0.0, 0.01], [0.0, 0.0, 1.0, 2.0], [1.0e-20, 0.0, 0.0, -1.0]]),
    entry!(aggregate::aggregate_lobe_toksvig(mean_normal: V3 => Uniform(-0.6, 0.6), mean_a2: F32 => A2) -> GGX_LOBE,
        bound: Bound { cpu_ulp: 16.0, gpu_ulp: 24.0, abs: 2.4e-7,
            reason: "normalize_or (4 ULP, GPU 9); |N̄| (√ of a sum of squares, 2 ULP) enters α'² with relative condition 2(1 − α²)/(L² α'²), which grows as L → 1 at small α² (L's rounding looks like spread); measured 8.5 ULP on this domain, where L near 1 is rare; abs: normal components near 0" },
        hard: [[0.0, 0.0, 0.0, 0.01], [0.0, 0.0, 1.0, 0.01], [0.0, 0.0, 0.99999994, 1.0e-6], [1.0e-20, 0.0, 0.0, 0.5]]),
    entry!(aggregate::aggregate_lobe_sggx(s: SGGX => SggxPair(0.0625, 0.25), mean_normal: V3 => UnitCap(0.9), mean_a2: F32 => LogUniform(0.0625, 0.25)) -> GGX_LOBE,
        bound: Bound { cpu_ulp: 64.0, gpu_ulp: 96.0, abs: 4.0e-7,
            reason: "n: normalize_or (4 ULP, GPU 9); q = nᵀSn and tr S: sums of ≤ 6 terms ≤ 1, ~8ε absolute; tr S − q is ~2α̃²q and cancels, so its relative error is ~16ε/(2α̃²) ≤ 32 ULP at the domain's smallest α² = 1/16; ÷ q, − ᾱ² (which cancels again where the spread is small, ×2) add the rest. abs: normal components near 0" },
        hard: [[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.01],
               // Regression: nearly isotropic S; rounding noise chose the axis (128 ULP) before the isotropy test.
               [0.9987335, 0.99913937, 0.99790275, 9.1208005e-4, -9.599631e-5, -7.0702044e-5, 0.7828785, 0.46875995, -0.40910304, 0.9987]]),
    entry!(kaplanyan::quad_mean_step(v: V3 => UnitSphere, dv: V3 => Uniform(-0.5, 0.5), pixel: U32 => Integer(0, 4096)) -> V3,
        bound: Bound { cpu_ulp: 1.0, gpu_ulp: 1.0, abs: 6.0e-8,
            reason: "dv·(±½) is exact; one subtraction: 0.5 ULP, which may cancel to ≤ ε/2 absolute for inputs ≤ 1" },
        hard: [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.1, 0.0, 0.0, 1.0], [0.5, 0.5, 0.5, 1.0, 1.0, 1.0, 4294967295.0]]),
    entry!(kaplanyan::kaplanyan_hpp(normal: V3 => UnitCap(0.8), tangent: V3 => UnitBand(0.2), quad_normal: V3 => UnitCap(0.8)) -> V2,
        bound: Bound { cpu_ulp: 32.0, gpu_ulp: 64.0, abs: 2.0e-6,
            reason: "on the domain (normal and quad normal within 37° of +Z, tangent within 12° of the XY plane) N·q ≥ 0.28 and the tangent is ≥ 25° from the normal, so Gram-Schmidt amplifies by ≤ 1/sin 25° = 2.4: two normalizations (4 ULP each, GPU 9), a cross product, and dot products whose ~4ε absolute error is amplified by 1/(N·q) ≤ 3.6: 2e-6 absolute for components near 0, ~32 ULP elsewhere. The floor case N·q < 2⁻¹⁰ is in the hard cases" },
        hard: [[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
               [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0],
               // An interpolated (non-unit) normal and a tangent with a normal component: the function normalizes both.
               [0.0, 0.0, 2.0, 1.0, 0.0, 0.5, 0.3, 0.2, 1.0], [0.0, 0.48, 0.36, 0.6, 0.8, 0.0, 0.1, 0.7, 0.7]]),
    entry!(kaplanyan::kaplanyan_rect(dhpp_dx: V2 => Uniform(-1.0, 1.0), dhpp_dy: V2 => Uniform(-1.0, 1.0), max_footprint: F32 => Uniform(0.0, 1.0)) -> V2,
        bound: Bound { cpu_ulp: 1.0, gpu_ulp: 1.0, abs: 0.0, reason: "|a| + |b| then an exact ×½ and a min: one rounding" },
        hard: [[0.0, 0.0, 0.0, 0.0, 0.3], [1.0e30, 0.0, 0.0, 0.0, 0.3], [0.1, 0.1, 0.1, 0.1, -1.0]]),
    entry!(kaplanyan::kaplanyan_a2(a2: F32 => A2, rect: V2 => Uniform(0.0, 0.3), boost: F32 => Uniform(0.0, 4.0)) -> F32,
        bound: Bound { cpu_ulp: 3.0, gpu_ulp: 3.0, abs: 0.0,
            reason: "r², ×2b, max and a sum of non-negative terms: ≤ 2.5 ULP" },
        hard: [[0.0, 0.0, 0.0, 2.0], [1.0e-4, 0.0, 0.0, 2.0], [1.0e-4, 0.3, 0.3, 2.0], [1.0, 0.3, 0.3, 2.0], [0.5, 0.1, 0.1, -1.0]]),
    entry!(cluster::cluster_distance(model_a: U32 => Integer(0, 1), depth_a: F32 => LogUniform(0.1, 1000.0), normal_a: V3 => UnitSphere,
            model_b: U32 => Integer(0, 1), depth_b: F32 => LogUniform(0.1, 1000.0), normal_b: V3 => UnitSphere) -> F32,
        bound: Bound { cpu_ulp: 8.0, gpu_ulp: 10.0, abs: 0.0,
            reason: "|Δz|/max: 2 roundings (GPU ÷ 2.5); |n_a − n_b|/2: three differences, squares and a sum of non-negative terms ≤ 4, √ halves it and adds 0.5 (GPU: inherits inverseSqrt, 2), ×½ exact; each term ÷ its tolerance (1 rounding) and a sum of non-negative terms (1): ≤ 7.5" },
        hard: [[0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0],
               [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 1.0e-30, 0.0, 0.0, 1.0, 0.0, 1.0e30, 0.0, 0.0, -1.0],
               [0.0, 5.0, 1.0, 0.0, 0.0, 0.0, 5.0, -1.0, 0.0, 0.0],
               // Depths of one negative sign (a view space looking down +Z): the scale is max(|z|), not max(z).
               [0.0, -3.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.6, 0.8], [0.0, -2.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0]]),
    entry!(cluster::meta_pack(sample_count: U32 => Integer(1, 16), mask: U32 => Integer(0, 65535), model0: U32 => Integer(0, 15), model1: U32 => Integer(0, 15)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "integer bit operations are exact" },
        // The last row is a regression: u32::MAX was once rounded through f32 to 2³².
        hard: [[8.0, 255.0, 15.0, 15.0], [16.0, 65535.0, 255.0, 255.0], [4.0, 255.0, 17.0, 1.0], [1.0, 0.0, 0.0, 0.0], [32.0, 4294967295.0, 0.0, 0.0]]),
    entry!(cluster::meta_aggregate(packed: U32 => Integer(0, 65535), sample_index: U32 => Integer(0, 15)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "integer bit operations are exact" },
        hard: [[65535.0, 15.0], [0.0, 0.0], [1.0, 40.0]]),
    entry!(cluster::meta_model(packed: U32 => Integer(0, 4294967295), sample_count: U32 => Integer(1, 16), which: U32 => Integer(0, 1)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "integer bit operations are exact" },
        hard: [[65535.0, 8.0, 1.0], [4294967295.0, 16.0, 1.0], [0.0, 1.0, 0.0], [61440.0, 4.0, 3.0]]),
    entry!(packing::oct_encode(n: V3 => UnitSphere) -> V2,
        bound: Bound { cpu_ulp: 3.0, gpu_ulp: 5.0, abs: 2.4e-7,
            reason: "|x| + |y| + |z| (sums of non-negative terms: 1 ULP), the two divisions 0.5 (GPU 2.5); the lower-hemisphere fold 1 − |p| cancels toward 0 at the equator: ε absolute" },
        hard: [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [-0.6, 0.0, -0.8], [0.57735026, -0.57735026, -0.57735026]]),
    entry!(packing::oct_decode(e: V2 => Uniform(-1.0, 1.0)) -> V3,
        bound: Bound { cpu_ulp: 5.0, gpu_ulp: 10.0, abs: 2.4e-7,
            reason: "1 − |x| − |y| cancels to ~ε absolute near the fold; then normalize_or (4 ULP, GPU 9); abs: components near 0" },
        hard: [[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0], [0.5, 0.5], [1.0, 1.0], [-1.0, -1.0], [2.0, -3.0], [0.25, -0.75]]),
    entry!(packing::pack_r11g11b10(c: V3 => LogUniform(1.0e-6, 6.0e4)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "bit manipulation of the f32 input and round-to-nearest-even, both exact" },
        hard: [[0.0, 0.0, 0.0], [65024.0, 65024.0, 64512.0], [1.0e6, 1.0e6, 1.0e6], [-1.0, 0.5, 2.0],
               [6.103515625e-5, 6.0e-5, 1.0e-9], [1.0078125, 1.0234375, 1.046875], [SUB, 1.0e-7, 65023.0]]),
    entry!(packing::unpack_r11g11b10(packed: U32 => Integer(0, 4294967295)) -> V3,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "assembling f32 bits and a power-of-two scaling: exact" },
        hard: [[0.0], [4294967295.0], [2047.0], [1.0], [4290772992.0], [4194304.0]]),
    entry!(packing::unorm_bits(x: F32 => Uniform(-0.1, 1.1), bits: U32 => Integer(8, 16)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "one product and a floor of values < 2¹⁶: the product is correctly rounded on every target, the floor exact" },
        hard: [[0.0, 8.0], [1.0, 8.0], [0.5, 8.0], [0.5, 16.0], [-1.0, 16.0], [2.0, 8.0], [0.001960784, 8.0]]),
    entry!(packing::unorm_value(code: U32 => Integer(0, 65535), bits: U32 => Integer(16, 16)) -> F32,
        bound: Bound { cpu_ulp: 1.5, gpu_ulp: 1.5, abs: 0.0, reason: "v · fl(1/(2ᵇ − 1)): the reciprocal's rounding and the product's, against v/(2ᵇ − 1)" },
        hard: [[0.0, 8.0], [255.0, 8.0], [128.0, 8.0], [65535.0, 16.0], [1.0, 16.0]]),
    entry!(packing::f16_bits(x: F32 => LogUniform(1.0e-9, 7.0e4)) -> U32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "bit manipulation and round-to-nearest-even of an exact power-of-two scaling: exact" },
        hard: [[0.0], [-0.0], [65504.0], [65519.0], [65520.0], [1.0e6], [6.103515625e-5], [6.1e-5], [5.9604645e-8], [2.9802322e-8], [1.0009765625], [1.00048828125], [-2.5]]),
    entry!(packing::f16_value(h: U32 => Integer(0, 31743)) -> F32,
        bound: Bound { cpu_ulp: 0.0, gpu_ulp: 0.0, abs: 0.0, reason: "assembling f32 bits, and a power-of-two scaling for denormals: exact" },
        hard: [[0.0], [1.0], [1023.0], [1024.0], [31743.0], [32768.0], [64511.0], [15360.0]]),
    entry!(light::light_falloff(dist2: F32 => LogUniform(1.0e-3, 100.0), inv_radius: F32 => Uniform(0.0, 0.09)) -> F32,
        bound: Bound { cpu_ulp: 48.0, gpu_ulp: 48.0, abs: 0.0,
            reason: "the window (1 − x)(1 + x), x = d²/r², has relative condition 2x/(1 − x) in x: x's 2 roundings grow without bound as d → r, where the light fades to 0. This domain keeps x ≤ 0.81 (κ ≤ 8.5: ≤ 34 ULP from x, plus the squares and ÷); the edge d → r needs the per-case condition-relative bound" },
        hard: [[0.0, 0.05], [1.0, 0.05], [4.0, 0.09], [100.0, 0.09], [-1.0, 0.05], [1.0, 0.0], [0.99999994, 0.0]]),
    entry!(view::view_position(ndc: V2 => Uniform(-1.0, 1.0), view_depth: F32 => LogUniform(0.01, 10000.0), tan_half_fov: V2 => Uniform(0.1, 2.0)) -> V3,
        bound: Bound { cpu_ulp: 2.0, gpu_ulp: 2.0, abs: 0.0, reason: "two products per component: 1 ULP; negation is exact" },
        hard: [[0.0, 0.0, 1.0, 1.0, 1.0], [1.0, -1.0, 1.0e30, 2.0, 2.0], [1.0, 1.0, 0.0, 1.0, 1.0]]),
    entry!(tonemap::tonemap_karis(c: V3 => LogUniform(1.0e-3, 1.0e3)) -> V3,
        bound: Bound { cpu_ulp: 2.0, gpu_ulp: 3.5, abs: 0.0, reason: "1 + max: 0.5 ULP, the division 0.5 (GPU 2.5)" },
        hard: [[0.0, 0.0, 0.0], [65504.0, 65504.0, 65504.0], [1.0e30, 0.0, 0.0], [-1.0, 0.5, 2.0], [SUB, SUB, SUB]]),
    entry!(tonemap::tonemap_karis_inv(t: V3 => Uniform(0.0, 0.999)) -> V3,
        bound: Bound { cpu_ulp: 2048.0, gpu_ulp: 2048.0, abs: 0.0,
            reason: "1 − max(T) cancels as T → 1: its absolute error ε/2 relative to 1 − T ≥ 10⁻³ on this domain is up to 10³·½ ULP; the division adds 0.5 (GPU 2.5)" },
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
        bound: Bound {
            cpu_ulp: 0.0,
            gpu_ulp: 0.0,
            abs: 0.0,
            reason: "a format: the texel bits are defined by the f32 operations themselves (oct_encode's code is f32 by definition, the unorm and f16 roundings are written out), so the reference is the f32 function and every target must give the same bits",
        },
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
        bound: Bound {
            cpu_ulp: 5.0,
            gpu_ulp: 10.0,
            abs: 2.4e-7,
            reason: "depth, α² and the f16 emissive are exact; v/255 and v/65535 one correctly rounded division (GPU 2.5 ULP); the normal is oct_decode's (5 ULP, GPU 10)",
        },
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
];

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
