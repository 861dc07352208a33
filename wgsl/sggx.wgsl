// SGGX microflake distributions (Heitz et al. 2015): aggregation of NDFs.
// Mirror: math/src/sggx.rs (doc comments there carry the derivations).

// Symmetric matrix S: diag = (Sxx, Syy, Szz), off = (Sxy, Sxz, Syz).
// Mirror: math/src/sggx.rs Sggx
struct AgaaSggx {
    diag: vec3<f32>,
    off: vec3<f32>,
}

// Unit mean normal and α². Mirror: math/src/sggx.rs GgxLobe
struct AgaaGgxLobe {
    normal: vec3<f32>,
    a2_iso: f32,
}

// Anisotropic lobe with its frame. Mirror: math/src/sggx.rs GgxAniso
struct AgaaGgxAniso {
    normal: vec3<f32>,
    tangent: vec3<f32>,
    a2_t: f32,
    a2_b: f32,
}

// Floor of det S and of ωᵀ adj(S) ω: 2⁻¹²⁶. Mirror: math/src/sggx.rs MIN_SGGX_DET
const AGAA_MIN_SGGX_DET: f32 = 1.1754943508222875e-38; // 2⁻¹²⁶
const AGAA_MAX_SGGX_D_VIS: f32 = 1.9807040628566084e28; // 2⁹⁴

// Floor of the eigen-solver's scale p: 2⁻⁶³. Mirror: math/src/sggx.rs MIN_EIGEN_SCALE
const AGAA_MIN_EIGEN_SCALE: f32 = 1.0842021724855044e-19; // 2⁻⁶³

// Relative size below which an eigen-direction is undetermined: 2⁻¹⁰.
// Mirror: math/src/sggx.rs EIGEN_DEGENERATE
const AGAA_EIGEN_DEGENERATE: f32 = 0.0009765625; // 2⁻¹⁰

// S = α² I + (1 − α²) n nᵀ (surface-like lobe).
// Mirror: math/src/sggx.rs sggx_from_normal
fn agaa_sggx_from_normal(n: vec3<f32>, a2: f32) -> AgaaSggx {
    let a = agaa_clamp_a2(a2);
    let k = 1.0 - a;
    return AgaaSggx(vec3<f32>(a) + n * n * k, vec3<f32>(n.x * n.y, n.x * n.z, n.y * n.z) * k);
}

// acc + w S. Mirror: math/src/sggx.rs sggx_add
fn agaa_sggx_add(acc: AgaaSggx, s: AgaaSggx, weight: f32) -> AgaaSggx {
    return AgaaSggx(acc.diag + s.diag * weight, acc.off + s.off * weight);
}

// ωᵀ S ω. Mirror: math/src/sggx.rs sggx_quad
fn agaa_sggx_quad(s: AgaaSggx, w: vec3<f32>) -> f32 {
    let d = s.diag * w * w;
    return d.x + d.y + d.z + 2.0 * (s.off.x * w.x * w.y + s.off.y * w.x * w.z + s.off.z * w.y * w.z);
}

// @private
// S ω. Mirror: math/src/sggx.rs sggx_mul
fn agaa_sggx_mul(s: AgaaSggx, w: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(
        s.diag.x * w.x + s.off.x * w.y + s.off.y * w.z,
        s.off.x * w.x + s.diag.y * w.y + s.off.z * w.z,
        s.off.y * w.x + s.off.z * w.y + s.diag.z * w.z,
    );
}

// σ(ω) = √(ωᵀ S ω). Mirror: math/src/sggx.rs sggx_sigma
fn agaa_sggx_sigma(s: AgaaSggx, w: vec3<f32>) -> f32 {
    return sqrt(max(agaa_sggx_quad(s, w), 0.0));
}

// D(m) = D_adj(RᵀSR, Rᵀm), R = (t, b, n): the adjugate form applied to S in
// the frame of its principal axis n, where S is nearly diagonal and only the
// 2×2 tangent block cancels: ~ε/α² relative where the entries' form loses ~ε/α⁴.
// Mirror: math/src/sggx.rs sggx_d
fn agaa_sggx_d(s: AgaaSggx, m: vec3<f32>) -> f32 {
    let n = agaa_sggx_principal(s, vec3<f32>(0.0, 0.0, 1.0));
    let t = agaa_orthonormal_tangent(n);
    let b = cross(n, t);
    return agaa_sggx_d_adjugate(agaa_sggx_in_frame(s, t, b, n), vec3<f32>(dot(m, t), dot(m, b), dot(m, n)));
}

// @private
// The coefficients of RᵀSR for the orthonormal frame R = (x, y, z).
// Mirror: math/src/sggx.rs sggx_in_frame
fn agaa_sggx_in_frame(s: AgaaSggx, x: vec3<f32>, y: vec3<f32>, z: vec3<f32>) -> AgaaSggx {
    let sx = agaa_sggx_mul(s, x);
    let sy = agaa_sggx_mul(s, y);
    let sz = agaa_sggx_mul(s, z);
    return AgaaSggx(vec3<f32>(dot(x, sx), dot(y, sy), dot(z, sz)), vec3<f32>(dot(x, sy), dot(x, sz), dot(y, sz)));
}

// D(m) = (|S| / q)² / (π √|S|), q = mᵀ adj(S) m, from the entries (no inverse,
// no eigen-solve): cheap, relative error ~4ε/α⁴ (rough lobes only).
// Mirror: math/src/sggx.rs sggx_d_adjugate
fn agaa_sggx_d_adjugate(s: AgaaSggx, m: vec3<f32>) -> f32 {
    let xx = s.diag.x;
    let yy = s.diag.y;
    let zz = s.diag.z;
    let xy = s.off.x;
    let xz = s.off.y;
    let yz = s.off.z;
    let a_xx = yy * zz - yz * yz;
    let a_yy = xx * zz - xz * xz;
    let a_zz = xx * yy - xy * xy;
    let a_xy = xz * yz - xy * zz;
    let a_xz = xy * yz - xz * yy;
    let a_yz = xy * xz - xx * yz;
    let det = max(xx * a_xx + xy * a_xy + xz * a_xz, AGAA_MIN_SGGX_DET);
    let q = a_xx * m.x * m.x + a_yy * m.y * m.y + a_zz * m.z * m.z
        + 2.0 * (a_xy * m.x * m.y + a_xz * m.x * m.z + a_yz * m.y * m.z);
    let trace = s.diag.x + s.diag.y + s.diag.z;
    let r = min(det / max(q, AGAA_MIN_SGGX_DET), trace);
    return r * r / (AGAA_PI * sqrt(det));
}

// @private
// Largest eigenvalue by Smith's trigonometric method.
// Mirror: math/src/sggx.rs sggx_max_eigenvalue
fn agaa_sggx_max_eigenvalue(s: AgaaSggx) -> f32 {
    let q = (s.diag.x + s.diag.y + s.diag.z) / 3.0;
    let d = s.diag - vec3<f32>(q);
    let p2 = dot(d, d) + 2.0 * dot(s.off, s.off);
    let p = max(sqrt(p2 / 6.0), AGAA_MIN_EIGEN_SCALE);
    let bd = d / p;
    let bo = s.off / p;
    let det_b = bd.x * (bd.y * bd.z - bo.z * bo.z)
        - bo.x * (bo.x * bd.z - bo.z * bo.y)
        + bo.y * (bo.x * bo.z - bd.y * bo.y);
    let phi = acos(clamp(0.5 * det_b, -1.0, 1.0)) / 3.0;
    return q + 2.0 * p * cos(phi);
}

// @private
// The longest of three vectors (xyz) and its squared length (w), the first on ties.
// Mirror: math/src/sggx.rs longest3
fn agaa_longest3(a: vec3<f32>, b: vec3<f32>, c: vec3<f32>) -> vec4<f32> {
    let la = dot(a, a);
    let lb = dot(b, b);
    let lc = dot(c, c);
    var v = vec4<f32>(a, la);
    if lb > v.w {
        v = vec4<f32>(b, lb);
    }
    if lc > v.w {
        v = vec4<f32>(c, lc);
    }
    return v;
}

// @private
// Unit eigenvector for the estimate lambda of the largest eigenvalue.
// Mirror: math/src/sggx.rs sggx_axis
fn agaa_sggx_axis(s: AgaaSggx, lambda: f32, hint: vec3<f32>) -> vec3<f32> {
    let r0 = vec3<f32>(s.diag.x - lambda, s.off.x, s.off.y);
    let r1 = vec3<f32>(s.off.x, s.diag.y - lambda, s.off.z);
    let r2 = vec3<f32>(s.off.y, s.off.z, s.diag.z - lambda);
    let best4 = agaa_longest3(cross(r0, r1), cross(r0, r2), cross(r1, r2));
    let row4 = agaa_longest3(r0, r1, r2);
    let best = best4.xyz;
    let best_l = best4.w;
    let row = row4.xyz;
    let row_l = row4.w;
    let hint_n = agaa_normalize_or(hint, vec3<f32>(0.0, 0.0, 1.0));
    let tol = AGAA_EIGEN_DEGENERATE * row_l;
    let iso = AGAA_EIGEN_DEGENERATE * (s.diag.x + s.diag.y + s.diag.z);
    var v: vec3<f32>;
    if row_l <= iso * iso || row_l < AGAA_MIN_LEN2 {
        v = hint_n;
    } else if best_l > tol * tol && best_l >= AGAA_MIN_LEN2 {
        v = best / sqrt(best_l);
    } else {
        let r = row / sqrt(row_l);
        v = agaa_normalize_or(hint_n - r * dot(r, hint_n), agaa_orthonormal_tangent(r));
    }
    return select(v, -v, dot(v, hint) < 0.0);
}

// Unit eigenvector of the largest eigenvalue, in the hemisphere of hint, with
// one Rayleigh-quotient step so that acos/cos accuracy enters second order.
// Mirror: math/src/sggx.rs sggx_principal
fn agaa_sggx_principal(s: AgaaSggx, hint: vec3<f32>) -> vec3<f32> {
    let v0 = agaa_sggx_axis(s, agaa_sggx_max_eigenvalue(s), hint);
    return agaa_sggx_axis(s, agaa_sggx_quad(s, v0), hint);
}

// @private
// (λ₁, λ₂, angle of λ₁'s axis from t toward b) of S's 2×2 block in (t, b).
// Mirror: math/src/sggx.rs sggx_tangent_block
fn agaa_sggx_tangent_block(s: AgaaSggx, t: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    let a = agaa_sggx_quad(s, t);
    let c = agaa_sggx_quad(s, b);
    let off = dot(agaa_sggx_mul(s, t), b);
    let m = 0.5 * (a + c);
    let h = 0.5 * (a - c);
    let r = sqrt(h * h + off * off);
    var angle = 0.0;
    if r > AGAA_EIGEN_DEGENERATE * m {
        angle = 0.5 * atan2(-off, -h);
    }
    return vec3<f32>(max(m - r, 0.0), m + r, angle);
}

// (λ₁, λ₂, λ₃) ascending: λ₃ = nᵀSn (Rayleigh), λ₁ ≤ λ₂ from the tangent block.
// Mirror: math/src/sggx.rs sggx_eigenvalues
fn agaa_sggx_eigenvalues(s: AgaaSggx) -> vec3<f32> {
    let n = agaa_sggx_principal(s, vec3<f32>(0.0, 0.0, 1.0));
    let t = agaa_orthonormal_tangent(n);
    let b = cross(n, t);
    let block = agaa_sggx_tangent_block(s, t, b);
    let l3 = agaa_sggx_quad(s, n);
    return vec3<f32>(block.x, min(block.y, l3), max(block.y, l3));
}

// Isotropic lobe: principal eigenvector and α² = (λ₁ + λ₂)/(2λ₃).
// Mirror: math/src/sggx.rs sggx_to_ggx
fn agaa_sggx_to_ggx(s: AgaaSggx, hint: vec3<f32>) -> AgaaGgxLobe {
    let n = agaa_sggx_principal(s, hint);
    let t = agaa_orthonormal_tangent(n);
    let block = agaa_sggx_tangent_block(s, t, cross(n, t));
    let top = max(agaa_sggx_quad(s, n), AGAA_MIN_SGGX_DET);
    return AgaaGgxLobe(n, agaa_clamp_a2(0.5 * (block.x + block.y) / top));
}

// Anisotropic lobe: α_t² = λ₁/λ₃ along the tangent, α_b² = λ₂/λ₃.
// Mirror: math/src/sggx.rs sggx_to_ggx_aniso
fn agaa_sggx_to_ggx_aniso(s: AgaaSggx, hint: vec3<f32>) -> AgaaGgxAniso {
    let n = agaa_sggx_principal(s, hint);
    let t0 = agaa_orthonormal_tangent(n);
    let b0 = cross(n, t0);
    let block = agaa_sggx_tangent_block(s, t0, b0);
    let top = max(agaa_sggx_quad(s, n), AGAA_MIN_SGGX_DET);
    return AgaaGgxAniso(n, t0 * cos(block.z) + b0 * sin(block.z), agaa_clamp_a2(block.x / top), agaa_clamp_a2(block.y / top));
}

// D_SGGX(h) · 1/((n·v + σ(v))(n·l + σ(l))) · F_Schlick(v·h).
// Mirror: math/src/sggx.rs sggx_specular
fn agaa_sggx_specular(s: AgaaSggx, n: vec3<f32>, v: vec3<f32>, l: vec3<f32>, specular_color: vec3<f32>) -> vec3<f32> {
    let h = agaa_half_vector(v, l);
    let n_dot_v = saturate(dot(n, v));
    let n_dot_l = saturate(dot(n, l));
    let v_dot_h = saturate(dot(v, h));
    let vis_denom = (n_dot_v + agaa_sggx_sigma(s, v)) * (n_dot_l + agaa_sggx_sigma(s, l));
    let vis = 1.0 / max(vis_denom, AGAA_MIN_A2);
    return agaa_f_schlick(specular_color, v_dot_h) * min(agaa_sggx_d(s, h) * vis, AGAA_MAX_SGGX_D_VIS);
}
