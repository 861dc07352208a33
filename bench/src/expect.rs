//! What each GPU target is expected to return against the Rust f32 result
//! (wgpu's expectation idea): per function and target, bit-identical or
//! within a stated number of ULP of the CPU.
//!
//! The registry's bound against f64 allows every rounding WGSL permits,
//! but Mesa's lavapipe (`vulkan`) and llvmpipe (`gl`), the CI targets,
//! return the Rust result bit for bit on most functions. A drift to an
//! equivalent-looking formula that rounds differently, or departs by a few
//! ULP, stays inside the f64 bound; the expectation catches it (the hand
//! mutants of `tests/all/wrong_twin.rs` measure that). `diff` and the tests
//! fail when a result leaves its expectation; the mirror test also fails
//! when an expectation is more than twice what is measured (a stale
//! expectation hides drift).
//!
//! Measured on Mesa 22.3.6 / LLVM 15 over the mirror's rows (the default
//! seed's 2¹⁶ random cases plus the hard cases): small ULP counts as
//! measured, large ones rounded up to the next power of two, shares of the
//! CPU's acceptance radius rounded up to ½, 1, 1.5 or 4, never past twice
//! the measurement (the mirror test fails on a stale one). An expectation
//! holds on every case, ill-conditioned ones included: there it is the
//! only check besides the robustness contract, so a GPU result on the far
//! side of a snap the CPU did not take (`aggregate_lobe_toksvig` on
//! llvmpipe, 1.005 of the CPU's radius) sets the share. The shares were
//! measured again when the per-case bound became the acceptance interval
//! (`sggx_d` on gl 1 → ½, `sggx_to_ggx_aniso` 4 → 1.5,
//! `aggregate_lobe_toksvig` on gl 1 → 1.5), and the ULP counts when they
//! came to be counted at the slot's scale, as the intervals count theirs (a
//! component near 0 of a unit vector measured against the vector):
//! `orthonormal_tangent` on gl 256 → 2, `sggx_principal` 1024 → 16,
//! `sggx_eigenvalues` on vulkan 256 → 6, `sggx_to_ggx` 8192 → 128 on
//! vulkan and 4096 on gl. `sggx_to_ggx` is a share since a random batch
//! of the mirror test found 132 ULP on vulkan, past the default seed's 71:
//! its GPU route is the trigonometric eigen axis, whose ULP tail no fixed
//! seed bounds; measured 1.05 (vulkan) and 1.09 (gl) of the CPU's radius,
//! so 1.5 on both. `d_ggx_vec` on gl is a share for the same reason: a
//! random batch (a clean-clone run at 7ca3414) found 9.0 ULP past the default
//! seed's 8, at α² = 1.8·10⁻⁵ near the peak, where the ULP count follows
//! the lobe's conditioning (∂ln D/∂(n·h) = 4/α²) and the CPU's radius
//! measures it: that case is 0.01 of the radius, the default seed's worst
//! 0.374, so ½. lavapipe is bit-identical to
//! the Rust function everywhere except where the SGGX eigen axis goes
//! through the driver's `acos`/`cos` (and the tangent through `atan2`),
//! whose ε-level difference from libm rotates the frame, and in
//! `f_schlick`'s `1 − Fc` polynomial (and `standard_shading` through it):
//! 2 ULP, nearer f64 than the CPU, as from nested mul-adds evaluated with
//! fewer roundings, which WGSL allows. llvmpipe's GLSL
//! path rounds `length`/`normalize` and some sums in another order: a few
//! ULP, and a share of the CPU's acceptance radius where results come
//! near 0 (a ULP of a tiny reference magnifies any absolute difference).
//! On any other adapter only the acceptance intervals apply.

use crate::target::Target;

/// The agreement of one target with the Rust f32 result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Agreement {
    /// Bit-identical in every slot.
    Exact,
    /// Within this many ULP of the CPU result, at the slot's scale (the
    /// larger of |cpu| and its output's largest |reference|:
    /// [`crate::compare::scaled_ulps`]).
    Ulp(f64),
    /// Within this share of the radius of the CPU's own acceptance interval
    /// at each case (`|gpu − cpu| ≤ share · radius_cpu(case)`, the radius
    /// the larger distance from the reference to an end of the interval,
    /// [`agaa_math::registry::Acceptance::radius`]): for functions whose
    /// results cross 0 or come near it (a ULP of a tiny reference makes any
    /// absolute difference huge) or whose GPU route goes through
    /// trigonometry, where a ULP count says nothing but a share of the
    /// per-case interval still catches a drift.
    Share(f64),
}

impl Agreement {
    /// Whether a slot `ulp` ULP and `share` of the CPU bound away from the
    /// CPU result agrees.
    pub fn admits(self, ulp: f64, share: f64) -> bool {
        match self {
            Agreement::Exact => ulp == 0.0,
            Agreement::Ulp(n) => ulp <= n,
            Agreement::Share(f) => share <= f,
        }
    }
}

impl std::fmt::Display for Agreement {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Agreement::Exact => write!(f, "bit-identical"),
            Agreement::Ulp(n) => write!(f, "≤ {n} ULP"),
            Agreement::Share(s) => write!(f, "≤ {s} of the CPU radius"),
        }
    }
}

/// One function's expectations on Mesa.
#[derive(Debug, Clone, Copy)]
pub struct Expectation {
    /// The registry function.
    pub function: &'static str,
    /// On lavapipe.
    pub vulkan: Agreement,
    /// On llvmpipe GL.
    pub gl: Agreement,
}

const fn e(function: &'static str, vulkan: Agreement, gl: Agreement) -> Expectation {
    Expectation { function, vulkan, gl }
}

use Agreement::{Exact, Share, Ulp};

/// Every registry function, in registry order.
pub const MESA: &[Expectation] = &[
    e("fd_lambert", Exact, Exact),
    e("clamp_a2", Exact, Exact),
    e("d_ggx", Exact, Exact),
    e("d_ggx_vec", Exact, Share(0.5)),
    e("vis_smith", Exact, Exact),
    e("vis_smith_joint_approx", Exact, Exact),
    e("f_schlick", Ulp(2.0), Ulp(2.0)),
    e("diffuse_color", Exact, Exact),
    e("specular_color", Exact, Exact),
    e("half_vector", Exact, Ulp(3.0)),
    e("standard_shading", Ulp(2.0), Share(1.0)),
    e("wrap_shading", Exact, Share(0.5)),
    e("pow5", Exact, Exact),
    e("normalize_or", Exact, Ulp(2.0)),
    e("orthonormal_tangent", Exact, Ulp(2.0)),
    e("toksvig_a2", Exact, Exact),
    e("sggx_from_normal", Exact, Exact),
    e("sggx_add", Exact, Exact),
    e("sggx_quad", Exact, Exact),
    e("sggx_sigma", Exact, Exact),
    e("sggx_d", Share(1.0), Share(0.5)),
    e("sggx_d_adjugate", Exact, Exact),
    e("sggx_principal", Ulp(16.0), Ulp(16.0)),
    e("sggx_eigenvalues", Ulp(6.0), Share(1.0)),
    e("sggx_to_ggx", Share(1.5), Share(1.5)),
    e("sggx_to_ggx_aniso", Share(1.5), Share(1.5)),
    e("sggx_specular", Share(1.0), Share(1.0)),
    e("aggregate_lobe_mean", Exact, Ulp(2.0)),
    e("aggregate_lobe_toksvig", Exact, Share(1.5)),
    e("aggregate_lobe_sggx", Exact, Share(0.5)),
    e("quad_mean_step", Exact, Exact),
    e("kaplanyan_hpp", Exact, Share(0.5)),
    e("kaplanyan_rect", Exact, Exact),
    e("kaplanyan_a2", Exact, Exact),
    // llvmpipe: 2 ULP, its √ through inverseSqrt (WGSL's 2 ULP, which the
    // bound's derivation allows); the fixed seed's cases reach 1, and a
    // random batch of `mirror::batches_shrink_to_a_minimal_failing_input`
    // found 2 (normals (−0.666, 0.676, −0.316), (−0.393, 0.391, 0.832)).
    e("cluster_distance", Exact, Ulp(2.0)),
    e("meta_pack", Exact, Exact),
    e("meta_aggregate", Exact, Exact),
    e("meta_model", Exact, Exact),
    e("oct_encode", Exact, Exact),
    e("oct_decode", Exact, Ulp(3.0)),
    e("pack_r11g11b10", Exact, Exact),
    e("pack_r11g11b10_dithered", Exact, Exact),
    e("unpack_r11g11b10", Exact, Exact),
    e("unorm_bits", Exact, Exact),
    e("unorm_value", Exact, Exact),
    e("f16_bits", Exact, Exact),
    e("f16_value", Exact, Exact),
    e("light_falloff", Exact, Exact),
    e("view_position", Exact, Exact),
    e("tonemap_karis", Exact, Exact),
    e("tonemap_karis_inv", Exact, Exact),
    e("gbuffer_encode", Exact, Exact),
    e("gbuffer_decode", Exact, Ulp(2.0)),
    e("gbuffer_depth", Exact, Exact),
    e("gbuffer_normal", Exact, Ulp(2.0)),
    e("gbuffer_a2_widened", Exact, Exact),
    e("gbuffer_shading_model", Exact, Exact),
    e("gbuffer_emissive", Exact, Exact),
    e("gbuffer_emissive_bits", Exact, Exact),
    e("material_normal", Exact, Ulp(4.0)),
    e("material_a2", Exact, Exact),
    e("material_sample", Exact, Ulp(4.0)),
];

/// Whether `adapter` (wgpu's adapter name) is one the table was measured on.
pub fn is_mesa_cpu(adapter: &str) -> bool {
    adapter.contains("llvmpipe")
}

/// The agreement expected of `function` on `target` when the adapter is
/// `adapter`; `None` off Mesa (or for a function without a row, which the
/// tests forbid).
pub fn expected(function: &str, target: Target, adapter: &str) -> Option<Agreement> {
    if !is_mesa_cpu(adapter) {
        return None;
    }
    let row = MESA.iter().find(|x| x.function == function)?;
    match target {
        Target::Vulkan => Some(row.vulkan),
        Target::Gl => Some(row.gl),
        _ => None,
    }
}
