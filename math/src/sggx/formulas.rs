// The formulas of `agaa_math::sggx`, written once: compiled as the f32
// module `single` (re-exported by the parent) and, through `include!`, as
// the f64 `reference` (see math/src/twin.rs). No inner attributes or `//!`
// comments here: `include!` does not take them.

use super::precision::*;

/// The six coefficients of a symmetric SGGX matrix.
///
/// `diag = (Sxx, Syy, Szz)`, `off = (Sxy, Sxz, Syz)`. Domain of every
/// function below: positive semi-definite with trace ≤ 3 (a weighted
/// mean of surface-like lobes). WGSL twin: `struct AgaaSggx` in `wgsl/sggx.wgsl`,
/// whose layout (32 bytes, `off` at 16) is [`GpuSggx`](crate::sggx::GpuSggx)'s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sggx {
    /// Diagonal `(Sxx, Syy, Szz)`.
    pub diag: V3,
    /// Off-diagonal `(Sxy, Sxz, Syz)`.
    pub off: V3,
}

/// An isotropic GGX lobe: unit mean normal and α².
///
/// WGSL twin: `struct AgaaGgxLobe` in `wgsl/sggx.wgsl`, with the same bytes:
/// `#[repr(C, align(16))]` + `Pod`, 16 bytes (`normal` at 0, `a2_iso` at 12
/// fills the `vec3`'s slot), alignment 16 like WGSL's.
#[repr(C, align(16))]
#[derive(Debug, Clone, Copy, PartialEq, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GgxLobe {
    /// Unit mean normal.
    pub normal: V3,
    /// GGX α² along both tangent directions (`a2_iso`, not `a2`: naga_oil
    /// rejects struct members whose names end in a digit).
    pub a2_iso: F,
}

/// An anisotropic GGX lobe with its orthonormal frame.
///
/// WGSL twin: `struct AgaaGgxAniso` in `wgsl/sggx.wgsl`, whose layout
/// (48 bytes, `tangent` at 16) is [`GpuGgxAniso`](crate::sggx::GpuGgxAniso)'s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GgxAniso {
    /// Unit mean normal.
    pub normal: V3,
    /// Unit tangent along which α² is `a2_t` (the narrower axis).
    pub tangent: V3,
    /// α² along `tangent`.
    pub a2_t: F,
    /// α² along `normal × tangent`.
    pub a2_b: F,
}

/// Floor of `det S` and of `ωᵀ adj(S) ω` in [`sggx_d`] and
/// [`sggx_d_adjugate`]: 2⁻¹²⁶.
///
/// The smallest normal f32. A surface-like lobe at `MIN_A2` = 2⁻⁶³ has
/// det = α⁴ = 2⁻¹²⁶ exactly, so the floor only acts on singular matrices
/// (and on negative values produced by cancellation), where it keeps
/// `D ≤ λ_max² · 2⁶³ / π` finite.
pub const MIN_SGGX_DET: F = 1.0 / 85070591730234615865843651857942052864.0;

/// Cap of `D·Vis` in [`sggx_specular`]: 2⁹⁴.
///
/// Chosen so that `F·D·Vis` stays finite for every input the contract
/// covers: F is at most 2³³ for colors up to 2³² (`CONTRACT_MAX` in the
/// registry), and 2⁹⁴·2³³ < f32::MAX. A matrix outside the domain (not
/// positive semi-definite, or a trace of 10⁸) makes f32's D arbitrary
/// (it cancels), so without the cap it overflowed where the f64 value is
/// small. For valid lobes the cap acts only past 2⁹⁴ ≈ 2·10²⁸, which needs
/// both D near its peak for α² < 10⁻¹⁸ and Vis near 1/α² (view and light
/// both grazing): a firefly either way, and one that n·l ≈ 0 then scales.
pub const MAX_SGGX_D_VIS: F = 19807040628566084398385987584.0;

/// Floor of the eigen-solver's scale `p`: 2⁻⁶³.
///
/// `p² = ‖S − (tr S/3) I‖²_F / 6` is 0 for an isotropic S; flooring it keeps
/// `(S − qI)/p` finite and then gives all three eigenvalues ≈ tr S/3.
pub const MIN_EIGEN_SCALE: F = 1.0 / 9223372036854775808.0;

/// Relative size, 2⁻¹⁰, below which the eigenvector from cross products is
/// treated as undetermined (a repeated largest eigenvalue).
///
/// The crossed rows of `S − λI` have entries of size ~`p`; the product of
/// two independent rows has length ≥ ~p², while rounding leaves ~ε·p².
/// 2⁻¹⁰ sits far above f32's ε = 2⁻²³ and well below 1.
pub const EIGEN_DEGENERATE: F = 1.0 / 1024.0;

/// Surface-like SGGX matrix of a GGX lobe: `S = α² I + (1 − α²) n nᵀ`.
///
/// Source: Heitz et al. 2015, §4 (surface-like microflakes). Domain: unit
/// `n`; `a2` clamped to `[MIN_A2, 1]`. WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `n` unit, `a2` in [1.0842021724855044e-19, 1] (log-uniform).
#[inline]
pub fn sggx_from_normal(n: V3, a2: F) -> Sggx {
    let a2 = clamp_a2(a2);
    let k = 1.0 - a2;
    Sggx { diag: V3::splat(a2) + n * n * k, off: V3::new(n.x * n.y, n.x * n.z, n.y * n.z) * k }
}

/// Weighted accumulation `acc + w S`, the aggregation of NDFs.
///
/// Source: Heitz et al. 2015, §5 (linear filtering). Callers divide by the
/// total weight, or pass normalized weights. WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `acc` surface-like (axis z ≥ 0.8, α² in [0.001, 1]), `s`
/// surface-like (axis z ≥ 0.8, α² in [0.001, 1]), `weight` in [0, 1].
#[inline]
pub fn sggx_add(acc: Sggx, s: Sggx, weight: F) -> Sggx {
    Sggx { diag: acc.diag + s.diag * weight, off: acc.off + s.off * weight }
}

/// `ωᵀ S ω`, the squared projected area. Private helper of the twins.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `w` unit.
#[inline]
pub fn sggx_quad(s: Sggx, w: V3) -> F {
    let d = s.diag * w * w;
    d.x + d.y + d.z + 2.0 * (s.off.x * w.x * w.y + s.off.y * w.x * w.z + s.off.z * w.y * w.z)
}

/// `S ω`, the matrix-vector product. Private helper of the twins.
#[inline]
pub fn sggx_mul(s: Sggx, w: V3) -> V3 {
    V3::new(
        s.diag.x * w.x + s.off.x * w.y + s.off.y * w.z,
        s.off.x * w.x + s.diag.y * w.y + s.off.z * w.z,
        s.off.y * w.x + s.off.z * w.y + s.diag.z * w.z,
    )
}

/// Projected area of the microflakes along ω: `σ(ω) = √(ωᵀ S ω)`.
///
/// Source: Heitz et al. 2015, eq. 8. Domain: unit `w`; a negative quadratic
/// form (rounding on a singular S) is clamped to 0. WGSL twin:
/// `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `w` unit.
#[inline]
pub fn sggx_sigma(s: Sggx, w: V3) -> F {
    sggx_quad(s, w).max(0.0).sqrt()
}

/// SGGX normal distribution, evaluated in the eigen frame of S: the
/// accurate route, for every lobe including glossy ones.
///
/// `D(m) = D_adj(S', m')`, `S' = Rᵀ S R`, `m' = Rᵀ m`, `R = (t, b, n)`:
/// [`sggx_d_adjugate`] applied to S written in the frame of its principal
/// axis `n` ([`sggx_principal`]) and Duff et al.'s tangents `t, b` of it.
///
/// Source: Heitz et al. 2015, eq. 9; D is invariant under the rotation.
/// Why: the entries of an aggregated S are O(1) while its small
/// eigenvalues are the lobe's α² (times λ₃), so |S| and adj(S) from the
/// entries cancel from O(1) to α⁴ and α², a relative error of ~ε/α⁴. In
/// the principal frame S' is nearly diagonal: diag(tᵀSt, bᵀSb, λ₃) with
/// off-diagonal terms between the axis and the tangents of the size of the
/// axis' error, so the same adjugate formula only cancels inside the 2×2
/// tangent block (`ac − o²`, entries O(α²)): the entries of S' are
/// quadratic forms good to ~2ε·λ₃ absolute, D is good to ~4ε·λ₃/λ₁
/// relative, which is also what rounding S's entries to f32 costs (the
/// route is backward stable). The axis' error rotates the frame, which D
/// does not see; the off-diagonal terms it leaves are kept, not dropped,
/// so a nearly isotropic S (whose axis is any vector) is exact too. Cost:
/// one eigenvector solve (`acos`, `cos`, two axis passes) and the rotation
/// per call, many times [`sggx_d_adjugate`]'s (`bench/benches/sggx.rs` times
/// both; `bench/docs/performance.md`). A pass that lights an
/// aggregate many times builds the frame once (`n = sggx_principal(s, +Z)`,
/// `t = orthonormal_tangent(n)`, `b = n × t`, `S' = sggx_in_frame(s, t, b, n)`)
/// and per light evaluates `sggx_d_adjugate(S', (h·t, h·b, h·n))`, which
/// is this function, at close to the cheap route's cost. Domain and guards as
/// [`sggx_d_adjugate`]: a singular S or `m = 0` gives a finite value.
/// WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `m` unit.
#[inline]
pub fn sggx_d(s: Sggx, m: V3) -> F {
    let n = sggx_principal(s, V3::new(0.0, 0.0, 1.0));
    let t = orthonormal_tangent(n);
    let b = n.cross(t);
    sggx_d_adjugate(sggx_in_frame(s, t, b, n), V3::new(m.dot(t), m.dot(b), m.dot(n)))
}

/// The coefficients of `Rᵀ S R` for the orthonormal frame `R = (x, y, z)`:
/// S written in that frame. Private helper of the twins.
#[inline]
pub fn sggx_in_frame(s: Sggx, x: V3, y: V3, z: V3) -> Sggx {
    let (sx, sy, sz) = (sggx_mul(s, x), sggx_mul(s, y), sggx_mul(s, z));
    Sggx { diag: V3::new(x.dot(sx), y.dot(sy), z.dot(sz)), off: V3::new(x.dot(sy), x.dot(sz), y.dot(sz)) }
}

/// SGGX normal distribution from the matrix entries, without a matrix
/// inverse or an eigen-decomposition: cheap, and accurate only for rough
/// lobes.
///
/// `D(m) = 1 / (π √|S| (mᵀ S⁻¹ m)²) = (|S| / q)² / (π √|S|)`, `q = mᵀ adj(S) m`
///
/// Source: Heitz et al. 2015, eq. 9, with `S⁻¹ = adj(S)/|S|`. Accuracy:
/// `|S|` and the adjugate cancel from O(|S|³) and O(|S|²) entries to α⁴
/// and α² (a lobe of α², in a frame that is not its own), so the relative
/// error grows like ~4ε/α⁴ (module docs): within 2⁻¹³ (1024 ULP) on
/// mixtures of lobes with α² ≥ 1/16 (the registry's domain), and ~0.1 at
/// α² = 10⁻³. Use [`sggx_d`] for anything smoother. Domain: unit `m`;
/// `|S|` and `q` are floored at [`MIN_SGGX_DET`], and `|S|/q`, which is ≤
/// λ_max for a unit `m`, is capped at `tr S`, so singular matrices and
/// `m = 0` give a finite value (≤ 9·2⁶³/π for trace ≤ 3). WGSL twin:
/// `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [0.0625, 1]), `m` unit.
#[inline]
pub fn sggx_d_adjugate(s: Sggx, m: V3) -> F {
    let (xx, yy, zz) = (s.diag.x, s.diag.y, s.diag.z);
    let (xy, xz, yz) = (s.off.x, s.off.y, s.off.z);
    let a_xx = yy * zz - yz * yz;
    let a_yy = xx * zz - xz * xz;
    let a_zz = xx * yy - xy * xy;
    let a_xy = xz * yz - xy * zz;
    let a_xz = xy * yz - xz * yy;
    let a_yz = xy * xz - xx * yz;
    let det = (xx * a_xx + xy * a_xy + xz * a_xz).max(MIN_SGGX_DET);
    let q = a_xx * m.x * m.x
        + a_yy * m.y * m.y
        + a_zz * m.z * m.z
        + 2.0 * (a_xy * m.x * m.y + a_xz * m.x * m.z + a_yz * m.y * m.z);
    let trace = s.diag.x + s.diag.y + s.diag.z;
    let r = (det / q.max(MIN_SGGX_DET)).min(trace);
    r * r / (PI * det.sqrt())
}

/// Largest eigenvalue of S, by Smith's trigonometric method.
///
/// `q = tr S / 3`, `p = √(‖S − qI‖²_F / 6)`, `r = det((S − qI)/p) / 2`,
/// `λ₃ = q + 2p cos(acos(r)/3)`. Source: Smith 1961, "Eigenvalues of a
/// symmetric 3 × 3 matrix", CACM 4(4). Only the largest root is taken
/// from the formula: it is well conditioned (∂λ₃/∂r stays bounded as
/// r → 1), while the smaller roots are not when they are nearly equal (an
/// isotropic lobe), so [`sggx_eigenvalues`] gets those from the 2×2
/// tangent block instead. `p` is floored at [`MIN_EIGEN_SCALE`], `r`
/// clamped to `[−1, 1]`. Private helper of the twins.
#[inline]
pub fn sggx_max_eigenvalue(s: Sggx) -> F {
    let q = (s.diag.x + s.diag.y + s.diag.z) / 3.0;
    let d = s.diag - V3::splat(q);
    let p2 = d.dot(d) + 2.0 * s.off.dot(s.off);
    let p = (p2 / 6.0).sqrt().max(MIN_EIGEN_SCALE);
    let b = Sggx { diag: d / p, off: s.off / p };
    let det_b = b.diag.x * (b.diag.y * b.diag.z - b.off.z * b.off.z)
        - b.off.x * (b.off.x * b.diag.z - b.off.z * b.off.y)
        + b.off.y * (b.off.x * b.off.z - b.diag.y * b.off.y);
    let phi = clamp_nan_lo(0.5 * det_b, -1.0, 1.0).acos() / 3.0;
    q + 2.0 * p * phi.cos()
}

/// The longest of three vectors and its squared length (the first on
/// ties). Private helper of the twins.
#[inline]
pub fn longest3(a: V3, b: V3, c: V3) -> (V3, F) {
    let (la, lb, lc) = (a.length_squared(), b.length_squared(), c.length_squared());
    let (mut v, mut l) = (a, la);
    if lb > l {
        v = b;
        l = lb;
    }
    if lc > l {
        v = c;
        l = lc;
    }
    (v, l)
}

/// Unit eigenvector of S for the estimate `lambda` of its largest
/// eigenvalue, in the hemisphere of `hint`. Private helper of the twins.
///
/// The rows of `S − λ₃I` span the plane orthogonal to the eigenvector; the
/// longest of their three cross products is used (Kopp 2008). When the
/// rows are at or below [`EIGEN_DEGENERATE`] · tr S, S is isotropic to that
/// precision (S ≈ λI: every direction is an eigenvector, and rounding
/// noise would pick one at random) and `hint` itself is returned (+Z if
/// ~0). When λ₃ is repeated (rows of rank 1, crosses at or below
/// [`EIGEN_DEGENERATE`] relative to the rows) every vector orthogonal to
/// the largest row is an eigenvector: the one nearest `hint` is returned.
/// (At the tolerances themselves either answer is as good: which branch an
/// exact tie takes is a convention, not a contract.)
#[inline]
pub fn sggx_axis(s: Sggx, lambda: F, hint: V3) -> V3 {
    let r0 = V3::new(s.diag.x - lambda, s.off.x, s.off.y);
    let r1 = V3::new(s.off.x, s.diag.y - lambda, s.off.z);
    let r2 = V3::new(s.off.y, s.off.z, s.diag.z - lambda);
    let (best, best_l) = longest3(r0.cross(r1), r0.cross(r2), r1.cross(r2));
    let (row, row_l) = longest3(r0, r1, r2);
    let hint_n = normalize_or(hint, V3::new(0.0, 0.0, 1.0));
    let tol = EIGEN_DEGENERATE * row_l;
    let iso = EIGEN_DEGENERATE * (s.diag.x + s.diag.y + s.diag.z);
    let v = if row_l <= iso * iso || row_l < MIN_LEN2 {
        hint_n
    } else if best_l > tol * tol && best_l >= MIN_LEN2 {
        best / best_l.sqrt()
    } else {
        let r = row / row_l.sqrt();
        normalize_or(hint_n - r * r.dot(hint_n), orthonormal_tangent(r))
    };
    if v.dot(hint) < 0.0 { -v } else { v }
}

/// Unit eigenvector of S's largest eigenvalue, in the hemisphere of `hint`.
///
/// `v₀ = axis(S, λ₃)`, `v = axis(S, v₀ᵀ S v₀)` ([`sggx_axis`]). Smith's λ₃
/// carries the error of `acos` and `cos`, which WGSL only bounds loosely
/// (4096 ULP, 2⁻¹¹ absolute) and lavapipe computes by polynomials; the
/// eigenvector from it inherits that error over the eigenvalue gap. One
/// Rayleigh-quotient step makes the eigenvalue's error second order in
/// v₀'s, so the second axis no longer depends on the trigonometry to
/// first order. Degenerate cases as [`sggx_axis`]. Domain: PSD S.
/// WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` anisotropic (α_t² in [1e-8, 0.2], α_b² = 4 α_t², α_n² = 1), `hint` unit with z ≥ 0.9.
#[inline]
pub fn sggx_principal(s: Sggx, hint: V3) -> V3 {
    let v0 = sggx_axis(s, sggx_max_eigenvalue(s), hint);
    sggx_axis(s, sggx_quad(s, v0), hint)
}

/// Eigenvalues of S in ascending order `(λ₁, λ₂, λ₃)`.
///
/// λ₃ as the Rayleigh quotient `nᵀSn` of [`sggx_principal`]'s `n`, accurate
/// to second order in `n`'s error; λ₁ ≤ λ₂ from the 2×2 block of S in the
/// plane orthogonal to λ₃'s eigenvector `n` (basis from Duff et al. 2017):
/// `m = (a + c)/2`, `λ₁,₂ = m ∓ √(((a − c)/2)² + b²)`. An error δ in `n`
/// enters that block only as λ₃δ², so the small eigenvalues, which are the
/// lobe's roughness, keep an absolute error of a few ε·λ₃ even when they
/// are equal (the trigonometric formula loses √ε there). When λ₂ ≈ λ₃
/// (within [`EIGEN_DEGENERATE`]) `n` is any vector of their plane and the
/// two are good to that tolerance; the last two are sorted so the result
/// stays ascending. Domain: PSD S; λ₁ is floored at 0. WGSL twin:
/// `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` anisotropic (α_t² in [1e-8, 0.2], α_b² = 4 α_t², α_n² = 1).
#[inline]
pub fn sggx_eigenvalues(s: Sggx) -> V3 {
    let n = sggx_principal(s, V3::new(0.0, 0.0, 1.0));
    let t = orthonormal_tangent(n);
    let b = n.cross(t);
    let (l1, l2, _) = sggx_tangent_block(s, t, b);
    let l3 = sggx_quad(s, n);
    V3::new(l1, l2.min(l3), l2.max(l3))
}

/// Eigen-decomposition of the 2×2 block of S in the basis `(t, b)`:
/// `(λ₁, λ₂, angle)` with λ₁ ≤ λ₂ and `angle` the direction of λ₁'s axis
/// measured from `t` toward `b`. Private helper of the twins.
#[inline]
pub fn sggx_tangent_block(s: Sggx, t: V3, b: V3) -> (F, F, F) {
    let a = sggx_quad(s, t);
    let c = sggx_quad(s, b);
    let off = sggx_mul(s, t).dot(b);
    let m = 0.5 * (a + c);
    let h = 0.5 * (a - c);
    let r = (h * h + off * off).sqrt();
    // λ₁'s axis: the eigenvector of the larger eigenvalue is at
    // ½·atan2(2 off, a − c); λ₁'s is a quarter turn away. When the two
    // eigenvalues agree to EIGEN_DEGENERATE the axis is arbitrary: 0.
    let angle = if r > EIGEN_DEGENERATE * m { 0.5 * (-off).atan2(-h) } else { 0.0 };
    ((m - r).max(0.0), m + r, angle)
}

/// Isotropic GGX lobe of an SGGX matrix: principal eigenvector and
/// `α² = (λ₁ + λ₂) / (2 λ₃)`.
///
/// The normal is [`sggx_principal`] (oriented into the hemisphere of
/// `hint`: SGGX is symmetric under n → −n; pass the aggregate's mean
/// normal). α² is the mean of the two tangent variances relative to λ₃
/// (the anisotropic lobe's `(α_t² + α_b²)/2`): it is exact for
/// surface-like S, and it is the slope-variance (trace) convention that
/// [`crate::toksvig::toksvig_a2`] and Kaplanyan's filter use, where the
/// geometric mean `√(λ₁λ₂)/λ₃` would match the peak `D(n)` instead and
/// vanish for a rank-deficient tangent block (a crease of two mirrors).
/// Source: Heitz et al. 2015, §4; Crassin et al. 2016 (TVCG), §5 for the
/// projection back to GGX. Domain: PSD S; the result has a unit normal
/// and α² in `[MIN_A2, 1]`. WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `hint` unit with z ≥ 0.9.
#[inline]
pub fn sggx_to_ggx(s: Sggx, hint: V3) -> GgxLobe {
    let n = sggx_principal(s, hint);
    let t = orthonormal_tangent(n);
    let (l1, l2, _) = sggx_tangent_block(s, t, n.cross(t));
    let top = sggx_quad(s, n).max(MIN_SGGX_DET);
    GgxLobe { normal: n, a2_iso: clamp_a2(0.5 * (l1 + l2) / top) }
}

/// Anisotropic GGX lobe of an SGGX matrix: `α_t² = λ₁/λ₃`, `α_b² = λ₂/λ₃`.
///
/// Normal as in [`sggx_to_ggx`]; the tangent is λ₁'s axis in the tangent
/// block (it is arbitrary, and Duff et al.'s tangent, when λ₁ = λ₂).
/// Source: Heitz et al. 2015, §4. Both α² are in `[MIN_A2, 1]`.
/// WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` anisotropic (α_t² in [1e-8, 0.2], α_b² = 4 α_t², α_n² = 1), `hint` unit with z ≥ 0.9.
#[inline]
pub fn sggx_to_ggx_aniso(s: Sggx, hint: V3) -> GgxAniso {
    let n = sggx_principal(s, hint);
    let t0 = orthonormal_tangent(n);
    let b0 = n.cross(t0);
    let (l1, l2, angle) = sggx_tangent_block(s, t0, b0);
    let top = sggx_quad(s, n).max(MIN_SGGX_DET);
    GgxAniso {
        normal: n,
        tangent: t0 * angle.cos() + b0 * angle.sin(),
        a2_t: clamp_a2(l1 / top),
        a2_b: clamp_a2(l2 / top),
    }
}

/// GGX specular term `D·Vis·F` evaluated directly from an aggregated S.
///
/// `D = D_SGGX(h)`, `Vis = 1 / ((n·v + σ(v)) (n·l + σ(l)))`, `F = F_Schlick(v·h)`
///
/// For surface-like S and n·v, n·l ≥ 0 this is exactly UE4's
/// `D_GGX · Vis_Smith · F_Schlick` (σ(ω) = √((n·ω)²(1 − α²) + α²) is
/// Vis_Smith's square root). `n` is the
/// aggregate's mean normal. Source: Heitz et al. 2015, eqs. 8-9; AGAA §5.
/// Domain: unit `n`, `v`, `l`; dot products saturated; the product of
/// (n·v + σ(v)) and (n·l + σ(l)) is floored at `MIN_A2`, the value its
/// surface-like minimum α² takes at the smallest α². Multiply by n·l for
/// radiance, as [`standard_shading`] does. WGSL twin: `wgsl/sggx.wgsl`.
///
/// The registry's error bound holds for `s` the mean of two surface-like lobes ≤ 30° apart (α² in [1e-8, 1]), `n` unit, `v` unit, `l` unit, half uniform and half the mirror of `v` about a half vector at 1 − cos θ in [1e-14, 2] (log-uniform) from `n`, `specular_color` in [0, 1].
#[inline]
pub fn sggx_specular(s: Sggx, n: V3, v: V3, l: V3, specular_color: V3) -> V3 {
    let h = half_vector(v, l);
    let n_dot_v = saturate(n.dot(v));
    let n_dot_l = saturate(n.dot(l));
    let v_dot_h = saturate(v.dot(h));
    let vis_denom = (n_dot_v + sggx_sigma(s, v)) * (n_dot_l + sggx_sigma(s, l));
    let vis = 1.0 / vis_denom.max(MIN_A2);
    f_schlick(specular_color, v_dot_h) * (sggx_d(s, h) * vis).min(MAX_SGGX_D_VIS)
}
