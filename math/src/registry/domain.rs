//! Where random and hostile cases of each parameter come from.

use super::Ty;
use crate::sggx::reference as sggx64;
use glam::DVec3;

/// Where a parameter's random cases are drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Domain {
    /// Uniform in `[lo, hi]` (each component, for vectors).
    Uniform(f64, f64),
    /// Log-uniform in `[lo, hi]`, `0 < lo < hi`.
    LogUniform(f64, f64),
    /// Uniform on the unit sphere (a `vec3`).
    UnitSphere,
    /// Uniform on the cap of the unit sphere with `z ≥ min_z` (a `vec3`).
    UnitCap(f64),
    /// Uniform on the band of the unit sphere with `|z| ≤ max_z` (a `vec3`):
    /// tangents of normals drawn from a `UnitCap`.
    UnitBand(f64),
    /// Integers uniform in `[lo, hi]` (a `u32`).
    Integer(u32, u32),
    /// `1 − t`, `t` log-uniform in `[lo, hi]` (each component): cosines and
    /// lengths that crowd toward 1, where `1 − x` cancels.
    OneMinus(f64, f64),
    /// `±x`, `x` log-uniform in `[lo, hi]`, either sign with equal odds.
    SignedLog(f64, f64),
    /// A `vec3` of uniform direction and length `1 − t`, `t` log-uniform in
    /// `[lo, hi]` (`hi ≤ 1`): the non-unit vectors a function normalizes,
    /// from nearly unit (the mean of agreeing normals) to short.
    Ball(f64, f64),
    /// A unit `vec3`: half the cases uniform on the sphere, half at an
    /// angle θ from the unit parameter `axis` (at flat offset `at` of the
    /// row) with `1 − cos θ` log-uniform in `[lo, hi]`: the GGX peak, which
    /// uniform directions reach with probability ~α².
    Lobe {
        /// The parameter it is drawn about.
        axis: &'static str,
        /// Its flat offset in the row.
        at: usize,
        /// Smallest `1 − cos θ`.
        lo: f64,
        /// Largest `1 − cos θ`.
        hi: f64,
    },
    /// A unit `vec3` (a light direction): half the cases uniform, half the
    /// mirror of the unit parameter `view` (offset `at_view`) about a half
    /// vector drawn as [`Domain::Lobe`] about `axis` (offset `at`), so that
    /// `h = normalize(v + l)` lands in the lobe where the view faces the
    /// drawn half vector, and on its opposite where it does not (`v + l =
    /// 2(v·h)h`): a quarter of the cases in the lobe, for a uniform view.
    Mirror {
        /// The normal the half vector is drawn about.
        axis: &'static str,
        /// Its flat offset.
        at: usize,
        /// The view direction mirrored.
        view: &'static str,
        /// Its flat offset.
        at_view: usize,
        /// Smallest `1 − n·h`.
        lo: f64,
        /// Largest `1 − n·h`.
        hi: f64,
    },
    /// A surface-like SGGX matrix from a normal uniform on the cap
    /// `z ≥ SGGX_AXIS_MIN_Z` and α² log-uniform in `[lo, hi]`. (SGGX is
    /// symmetric under n → −n; the cap keeps the principal axis where a
    /// `UnitCap(0.9)` hint orients it unambiguously.)
    SggxSurface(f64, f64),
    /// Mean of two surface-like SGGX matrices with normals within 30° of each
    /// other (an aggregate of two surfaces), the first on the same cap,
    /// α² log-uniform in `[lo, hi]`.
    SggxPair(f64, f64),
    /// An SGGX matrix `R diag(α_t², α_b², 1) Rᵀ`, uniform rotation, with
    /// α_t² log-uniform in `[lo, hi]` and `α_b² = 4 α_t²`: all three
    /// eigenvalues separated while `4 hi < 1`.
    SggxAniso(f64, f64),
    /// A valid G-buffer sample (an `AgaaGSample`): unit normal, depth
    /// log-uniform in `[0.1, 1000]`, colors and scalars uniform in `[0, 1]`,
    /// emissive in `[0, 1000]`, α² log-uniform in `[10⁻⁴, 1]`, a shading
    /// model in `0..4`, padding 0.
    Sample,
    /// The first G-buffer texel of a valid sample (a `vec4<u32>`): view
    /// depth log-uniform in `[0.1, 1000]`, an octahedral code of a uniform
    /// unit vector, α² log-uniform in `[10⁻⁴, 1]`, each as f32 bits.
    Texel0,
    /// The second G-buffer texel (a `vec4<u32>`): random unorm bytes and
    /// words, finite f16 emissive in `[0, 1000]`, a shading model in `0..4`
    /// and an object id.
    Texel1,
}

/// The SGGX domains draw their principal axes from the cap `z ≥ 0.8` (37°
/// about +Z): with hints from `UnitCap(0.9)` (26°) and a pair's axis within
/// 15° of its first normal, axis and hint are < 78° apart, so orienting the
/// eigenvector by the hint is well defined (at 90° it flips, by definition).
pub const SGGX_AXIS_MIN_Z: f64 = 0.8;

/// Rounds to the nearest f32, and flushes subnormals to zero (lavapipe
/// flushes them anyway, and WGSL allows it), so GPU and CPU see one input.
pub fn to_gpu_f32(x: f64) -> f64 {
    let f = x as f32;
    if f.is_subnormal() { 0.0 } else { f as f64 }
}

/// A bound of a domain as the docs write it: `1e-4`, `0.05`, `1`.
fn num(x: f64) -> String {
    if x != 0.0 && x.abs() < 1.0e-3 { format!("{x:e}") } else { format!("{x}") }
}

impl Domain {
    /// The domain in words, as a function's doc states it: `` `a2` in [1e-4, 1] (log-uniform)``.
    pub fn describe(&self, param: &str) -> String {
        match *self {
            Domain::Uniform(lo, hi) => format!("`{param}` in [{}, {}]", num(lo), num(hi)),
            Domain::LogUniform(lo, hi) => format!("`{param}` in [{}, {}] (log-uniform)", num(lo), num(hi)),
            Domain::UnitSphere => format!("`{param}` unit"),
            Domain::UnitCap(z) => format!("`{param}` unit with z ≥ {}", num(z)),
            Domain::UnitBand(z) => format!("`{param}` unit with |z| ≤ {}", num(z)),
            Domain::Integer(lo, hi) => format!("`{param}` an integer in [{lo}, {hi}]"),
            Domain::OneMinus(lo, hi) => format!("`{param}` = 1 − δ, δ in [{}, {}] (log-uniform)", num(lo), num(hi)),
            Domain::SignedLog(lo, hi) => format!("`{param}` in ±[{}, {}] (log-uniform, either sign)", num(lo), num(hi)),
            Domain::Ball(lo, hi) => format!("`{param}` of length 1 − δ, δ in [{}, {}] (log-uniform)", num(lo), num(hi)),
            Domain::Lobe { axis, lo, hi, .. } => format!(
                "`{param}` unit, half uniform and half at 1 − cos θ in [{}, {}] (log-uniform) from `{axis}`",
                num(lo),
                num(hi)
            ),
            Domain::Mirror { axis, view, lo, hi, .. } => format!(
                "`{param}` unit, half uniform and half the mirror of `{view}` about a half vector at 1 − cos θ in [{}, {}] (log-uniform) from `{axis}`",
                num(lo),
                num(hi)
            ),
            Domain::SggxSurface(lo, hi) => {
                format!("`{param}` surface-like (axis z ≥ {}, α² in [{}, {}])", num(SGGX_AXIS_MIN_Z), num(lo), num(hi))
            }
            Domain::SggxPair(lo, hi) => {
                format!("`{param}` the mean of two surface-like lobes ≤ 30° apart (α² in [{}, {}])", num(lo), num(hi))
            }
            Domain::SggxAniso(lo, hi) => {
                format!("`{param}` anisotropic (α_t² in [{}, {}], α_b² = 4 α_t², α_n² = 1)", num(lo), num(hi))
            }
            Domain::Sample => format!("`{param}` a valid G-buffer sample (unit normal, depth in [0.1, 1000])"),
            Domain::Texel0 => format!("`{param}` the first texel of a valid sample"),
            Domain::Texel1 => format!("`{param}` the second texel of a valid sample"),
        }
    }

    /// Appends one random value of type `ty` to `out`, the row so far
    /// (from its first slot: [`Domain::Lobe`] and [`Domain::Mirror`] read
    /// earlier parameters from it), drawing uniforms in `[0, 1)` from `u`.
    /// Every value is an f32 (or u32), finite and normal.
    pub fn sample(&self, ty: Ty, u: &mut dyn FnMut() -> f64, out: &mut Vec<f64>) {
        let start = out.len();
        match *self {
            Domain::Uniform(lo, hi) => (0..ty.width()).for_each(|_| out.push(lo + (hi - lo) * u())),
            Domain::LogUniform(lo, hi) => {
                (0..ty.width()).for_each(|_| out.push((lo.ln() + (hi.ln() - lo.ln()) * u()).exp()))
            }
            Domain::OneMinus(lo, hi) => (0..ty.width()).for_each(|_| out.push(1.0 - log_uniform(lo, hi, u))),
            Domain::SignedLog(lo, hi) => (0..ty.width()).for_each(|_| {
                let sign = if u() < 0.5 { -1.0 } else { 1.0 };
                out.push(sign * log_uniform(lo, hi, u))
            }),
            Domain::Ball(lo, hi) => {
                let v = unit_sphere(u) * (1.0 - log_uniform(lo, hi, u));
                out.extend(v.to_array())
            }
            Domain::Lobe { at, lo, hi, .. } => {
                let v = if u() < 0.5 { unit_sphere(u) } else { near(vec3_at(out, at), lo, hi, u) };
                out.extend(v.to_array())
            }
            Domain::Mirror { at, at_view, lo, hi, .. } => {
                let v = vec3_at(out, at_view);
                let l = if u() < 0.5 {
                    unit_sphere(u)
                } else {
                    let h = near(vec3_at(out, at), lo, hi, u);
                    (h * (2.0 * v.dot(h)) - v).normalize_or(h)
                };
                out.extend(l.to_array())
            }
            Domain::UnitSphere => out.extend(unit_sphere(u).to_array()),
            Domain::UnitCap(min_z) => out.extend(unit_zone(min_z, 1.0, u).to_array()),
            Domain::UnitBand(max_z) => out.extend(unit_zone(-max_z, max_z, u).to_array()),
            Domain::Integer(lo, hi) => {
                out.push((lo as f64 + ((hi as f64 - lo as f64 + 1.0) * u()).floor()).min(hi as f64))
            }
            Domain::Sample => {
                out.extend(unit_sphere(u).to_array());
                out.push(log_uniform(0.1, 1000.0, u));
                (0..4).for_each(|_| out.push(u()));
                (0..3).for_each(|_| out.push(1000.0 * u()));
                out.push(u());
                out.push(log_uniform(1.0e-4, 1.0, u));
                out.push(u());
                out.push((4.0 * u()).floor().min(3.0));
                out.push(0.0);
                let model = out.len() - 2;
                out[start..].iter_mut().enumerate().for_each(|(k, x)| {
                    if k < model - start {
                        *x = to_gpu_f32(*x)
                    }
                });
            }
            Domain::Texel0 => {
                let depth = log_uniform(0.1, 1000.0, u) as f32;
                let oct = crate::packing::oct_encode(unit_sphere(u).as_vec3());
                let a2 = log_uniform(1.0e-4, 1.0, u) as f32;
                out.extend([depth.to_bits(), oct.x.to_bits(), oct.y.to_bits(), a2.to_bits()].map(f64::from));
            }
            Domain::Texel1 => {
                let bits =
                    |u: &mut dyn FnMut() -> f64, n: u32| ((u() * (1u64 << n) as f64) as u64).min((1 << n) - 1) as u32;
                let half = |u: &mut dyn FnMut() -> f64| crate::packing::f16_bits(1000.0 * u() as f32);
                let t1x = bits(u, 32);
                let t1y = bits(u, 32);
                let t1z = half(u) | half(u) << 16;
                let t1w = half(u) | bits(u, 2) << 16 | bits(u, 8) << 24;
                out.extend([t1x, t1y, t1z, t1w].map(f64::from));
            }
            Domain::SggxSurface(lo, hi) => {
                let a2 = log_uniform(lo, hi, u);
                push_sggx(out, sggx64::sggx_from_normal(unit_zone(SGGX_AXIS_MIN_Z, 1.0, u), a2));
            }
            Domain::SggxPair(lo, hi) => {
                let n0 = unit_zone(SGGX_AXIS_MIN_Z, 1.0, u);
                let n1 = (n0 + unit_sphere(u) * 0.5).normalize_or(n0);
                let s = sggx64::sggx_add(Default::default(), sggx64::sggx_from_normal(n0, log_uniform(lo, hi, u)), 0.5);
                push_sggx(out, sggx64::sggx_add(s, sggx64::sggx_from_normal(n1, log_uniform(lo, hi, u)), 0.5));
            }
            Domain::SggxAniso(lo, hi) => {
                let a2_t = log_uniform(lo, hi, u);
                let n = unit_zone(SGGX_AXIS_MIN_Z, 1.0, u);
                let t = (unit_sphere(u) - n * n.dot(unit_sphere(u))).cross(n).normalize_or(n.any_orthonormal_vector());
                let b = n.cross(t);
                let m = |x: DVec3, y: DVec3| {
                    t.dot(x) * t.dot(y) * a2_t + b.dot(x) * b.dot(y) * 4.0 * a2_t + n.dot(x) * n.dot(y)
                };
                let (ex, ey, ez) = (DVec3::X, DVec3::Y, DVec3::Z);
                out.extend([m(ex, ex), m(ey, ey), m(ez, ez), m(ex, ey), m(ex, ez), m(ey, ez)]);
            }
        }
        if !matches!(self, Domain::Integer(..) | Domain::Sample | Domain::Texel0 | Domain::Texel1) {
            out[start..].iter_mut().for_each(|x| *x = to_gpu_f32(*x));
        }
    }
}

const SUB: f64 = 1.0e-40;

const HOSTILE_UNIT: &[[f64; 3]] = &[
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
    [0.0, 0.0, 0.0],
    [1.0e-40, 0.0, 0.0],
    [0.6, 0.0, 0.8],
    [-0.6, 0.0, -0.8],
    [0.57735026, 0.57735026, 0.57735026],
    [0.0, 0.99999994, 0.0],
    [1.0e-20, 1.0e-20, 0.99999994],
];

const HOSTILE_SGGX: &[[f64; 6]] = &[
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
    [1.0e-20, 1.0e-20, 1.0, 0.0, 0.0, 0.0],
    [0.36, 0.0, 0.64, 0.0, 0.48, 0.0],
    [0.5, 0.0, 0.5, 0.0, 0.0, 0.0],
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
    [1.0, 1.0, 1.0e-7, 1.0000001, 0.0, 0.0],
    [3.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0e-40, 1.0e-40, 1.0e-40, 0.0, 0.0, 0.0],
];

impl Domain {
    /// Hard values of a parameter of type `ty` drawn from this domain: for
    /// scalars its ends, zeros of both signs, the subnormal and normal edge,
    /// 1 and its neighbours, and values just outside; for unit vectors the
    /// axes, the zero vector, a subnormal vector and lengths just below 1; for
    /// SGGX matrices singular, rank-one, isotropic, slightly indefinite and
    /// subnormal ones; for integers the field edges. Each is one flat value.
    pub fn hostile(&self, ty: Ty) -> Vec<Vec<f64>> {
        match (*self, ty) {
            (
                Domain::UnitSphere
                | Domain::UnitCap(_)
                | Domain::UnitBand(_)
                | Domain::Ball(..)
                | Domain::Lobe { .. }
                | Domain::Mirror { .. },
                _,
            ) => HOSTILE_UNIT.iter().map(|v| v.to_vec()).collect(),
            (Domain::SggxSurface(..) | Domain::SggxPair(..) | Domain::SggxAniso(..), _) => {
                HOSTILE_SGGX.iter().map(|v| v.to_vec()).collect()
            }
            (Domain::Sample, _) => vec![
                vec![0.0; 16],
                vec![0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 65504.0, 65504.0, 65504.0, 1.0, 1.0, 1.0, 3.0, 0.0],
                vec![0.0, 0.0, -1.0, 1.0e-30, 0.5, 0.5, 0.5, 0.5, 1.0e6, -1.0, SUB, 0.5, 1.0e-4, 0.5, 1.0, 0.0],
            ],
            (Domain::Texel0, _) => vec![
                vec![0.0; 4],
                [1.0f32.to_bits(), 0, 0, 1.0e-4f32.to_bits()].map(f64::from).to_vec(),
                [1000.0f32.to_bits(), 1.0f32.to_bits(), (-1.0f32).to_bits(), 1.0f32.to_bits()].map(f64::from).to_vec(),
                [0.5f32.to_bits(), 0.5f32.to_bits(), 0.5f32.to_bits(), 0.25f32.to_bits()].map(f64::from).to_vec(),
            ],
            // Texels are bit patterns: every pattern here decodes to finite
            // values (bits that are not a finite f32 or f16 decode as what they are).
            (Domain::Texel1, _) => vec![
                vec![0.0; 4],
                [u32::MAX, u32::MAX, 0x7bff_7bff, 0xff03_7bff].map(f64::from).to_vec(),
                [0, 0, 0x0001_8001, 0x0000_0001].map(f64::from).to_vec(),
            ],
            (Domain::Integer(lo, hi), _) => {
                [lo, hi, 0, 1, 7, 8, 9, 15, 16, 17, 31, 32, 255, u32::MAX].iter().map(|&v| vec![v as f64]).collect()
            }
            (Domain::OneMinus(lo, hi), ty) => Domain::Uniform(1.0 - hi, 1.0 - lo).hostile(ty),
            (Domain::SignedLog(_, hi), ty) => Domain::Uniform(-hi, hi).hostile(ty),
            (Domain::Uniform(lo, hi) | Domain::LogUniform(lo, hi), ty) => {
                let span = hi - lo;
                let scalars = [
                    lo,
                    hi,
                    0.0,
                    -0.0,
                    1.0e-40,
                    -1.0e-40,
                    f32::MIN_POSITIVE as f64,
                    1.0,
                    -1.0,
                    0.99999994,
                    1.00000012,
                    lo - 0.5 * span,
                    hi + 0.5 * span,
                    2.0 * hi,
                ];
                let w = ty.width();
                // Each scalar in every component, and mixed vectors.
                let mut out: Vec<Vec<f64>> = scalars.iter().map(|&x| vec![x; w]).collect();
                for (i, &x) in scalars.iter().enumerate() {
                    out.push((0..w).map(|k| if k == 0 { x } else { scalars[(i + 3 * k) % scalars.len()] }).collect());
                }
                out
            }
        }
    }
}

/// The unit vector at flat offset `at` of `row` (+Z if it is not one).
fn vec3_at(row: &[f64], at: usize) -> DVec3 {
    DVec3::new(row[at], row[at + 1], row[at + 2]).normalize_or(DVec3::Z)
}

/// A unit vector at angle θ from the unit `axis`, `1 − cos θ` log-uniform
/// in `[lo, hi]` (capped at 2), uniform in azimuth.
fn near(axis: DVec3, lo: f64, hi: f64, u: &mut dyn FnMut() -> f64) -> DVec3 {
    let w = log_uniform(lo, hi, u).min(2.0);
    let (cos, sin) = (1.0 - w, (w * (2.0 - w)).max(0.0).sqrt());
    let phi = 2.0 * core::f64::consts::PI * u();
    let t = axis.any_orthonormal_vector();
    let b = axis.cross(t);
    axis * cos + (t * phi.cos() + b * phi.sin()) * sin
}

fn log_uniform(lo: f64, hi: f64, u: &mut dyn FnMut() -> f64) -> f64 {
    (lo.ln() + (hi.ln() - lo.ln()) * u()).exp()
}

fn unit_sphere(u: &mut dyn FnMut() -> f64) -> DVec3 {
    unit_zone(-1.0, 1.0, u)
}

/// Uniform on the zone `lo ≤ z ≤ hi` of the unit sphere (Archimedes: uniform z).
fn unit_zone(lo: f64, hi: f64, u: &mut dyn FnMut() -> f64) -> DVec3 {
    let z = lo + (hi - lo) * u();
    let phi = 2.0 * core::f64::consts::PI * u();
    let r = (1.0 - z * z).max(0.0).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

fn push_sggx(out: &mut Vec<f64>, s: sggx64::Sggx) {
    out.extend(s.diag.to_array());
    out.extend(s.off.to_array());
}
