//! The registry's domains against their own descriptions: every random
//! value lies where `Domain::describe` (and so each function's doc) says,
//! and covers it (both ends reached, the distribution's shape); the hostile
//! lists hold the classes `Domain::hostile` promises. A bound proven on a
//! domain says nothing if the cases come from somewhere else.

use super::support::SplitMix;
use agaa_math::registry::{Domain, Entry, SGGX_AXIS_MIN_Z, Ty, registry, to_gpu_f32};
use glam::DVec3;

const DRAWS: usize = 4000;

/// `DRAWS` rows of `e`, and each parameter's offset.
fn draws(e: &Entry, seed: u64) -> (Vec<Vec<f64>>, Vec<usize>) {
    let mut rng = SplitMix(seed);
    let rows = (0..DRAWS)
        .map(|_| {
            let mut row = Vec::new();
            e.sample(&mut || rng.uniform(), &mut row);
            assert_eq!(row.len(), e.input_width(), "{}", e.name);
            row
        })
        .collect();
    let offsets = e
        .params
        .iter()
        .scan(0, |o, p| {
            let at = *o;
            *o += p.ty.width();
            Some(at)
        })
        .collect();
    (rows, offsets)
}

fn v3(x: &[f64]) -> DVec3 {
    DVec3::new(x[0], x[1], x[2])
}

/// A distance of f32 rounding: values are rounded to f32 after drawing.
const ROUND: f64 = 2.0e-7;

/// The share of `xs` at or below `t`.
fn below(xs: &[f64], t: f64) -> f64 {
    xs.iter().filter(|&&x| x <= t).count() as f64 / xs.len() as f64
}

/// Checks one parameter's values (`vals`, one per row, all its slots) and
/// the rows they came from against `domain`.
fn check(name: &str, domain: Domain, ty: Ty, vals: &[Vec<f64>], rows: &[Vec<f64>], problems: &mut Vec<String>) {
    let mut fail = |what: String| problems.push(format!("{name} ({domain:?}): {what}"));
    let comps: Vec<f64> = vals.iter().flatten().copied().collect();
    let lo_hi = |xs: &[f64]| {
        (xs.iter().copied().fold(f64::INFINITY, f64::min), xs.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    };
    let unit = |v: &[f64]| (v3(v).length() - 1.0).abs() <= 4.0 * ROUND;
    let log_shape = |xs: &[f64], lo: f64, hi: f64, fail: &mut dyn FnMut(String)| {
        let (a, b) = lo_hi(xs);
        if a < lo * (1.0 - ROUND) || b > hi * (1.0 + ROUND) {
            fail(format!("outside [{lo:e}, {hi:e}]: [{a:e}, {b:e}]"));
        }
        let span = (hi / lo).ln();
        if (a / lo).ln() > 0.02 * span || (hi / b).ln() > 0.02 * span {
            fail(format!("does not reach its ends: [{a:e}, {b:e}]"));
        }
        let half = below(xs, (lo * hi).sqrt());
        if (half - 0.5).abs() > 0.04 {
            fail(format!("not log-uniform: {half} below the geometric mean"));
        }
    };
    match domain {
        Domain::Uniform(lo, hi) => {
            let (a, b) = lo_hi(&comps);
            let span = hi - lo;
            if a < lo - ROUND || b > hi + ROUND || a > lo + 0.01 * span || b < hi - 0.01 * span {
                fail(format!("[{a}, {b}] is not [{lo}, {hi}]"));
            }
            if (below(&comps, lo + 0.5 * span) - 0.5).abs() > 0.03 {
                fail("not uniform".into());
            }
        }
        Domain::LogUniform(lo, hi) => log_shape(&comps, lo, hi, &mut fail),
        Domain::OneMinus(lo, hi) => {
            let t: Vec<f64> = comps.iter().map(|x| 1.0 - x).collect();
            let (a, b) = lo_hi(&t);
            if a < lo - 1.2e-7 || b > hi + ROUND {
                fail(format!("1 − x in [{a:e}, {b:e}]"));
            }
            if (below(&t, (lo * hi).sqrt()) - 0.5).abs() > 0.04 {
                fail("1 − x not log-uniform".into());
            }
        }
        Domain::SignedLog(lo, hi) => {
            let m: Vec<f64> = comps.iter().map(|x| x.abs()).collect();
            log_shape(&m, lo, hi, &mut fail);
            if (below(&comps, 0.0) - 0.5).abs() > 0.04 {
                fail("not either sign alike".into());
            }
        }
        Domain::Integer(lo, hi) => {
            let (a, b) = lo_hi(&comps);
            let span = hi as f64 - lo as f64;
            if comps.iter().any(|x| x.fract() != 0.0) || a < lo as f64 || b > hi as f64 {
                fail(format!("not integers in [{lo}, {hi}]: [{a}, {b}]"));
            }
            if a > lo as f64 + 0.01 * span || b < hi as f64 - 0.01 * span {
                fail(format!("does not reach its ends: [{a}, {b}]"));
            }
        }
        Domain::UnitSphere | Domain::UnitCap(_) | Domain::UnitBand(_) => {
            let (z_lo, z_hi) = match domain {
                Domain::UnitCap(z) => (z, 1.0),
                Domain::UnitBand(z) => (-z, z),
                _ => (-1.0, 1.0),
            };
            let z: Vec<f64> = vals.iter().map(|v| v[2]).collect();
            let (a, b) = lo_hi(&z);
            if !vals.iter().all(|v| unit(v)) || a < z_lo - ROUND || b > z_hi + ROUND {
                fail(format!("not unit with z in [{z_lo}, {z_hi}]: z in [{a}, {b}]"));
            }
            let span = z_hi - z_lo;
            if (below(&z, z_lo + 0.5 * span) - 0.5).abs() > 0.04 || a > z_lo + 0.02 * span || b < z_hi - 0.02 * span {
                fail("z not uniform over the zone (Archimedes)".into());
            }
            let x: Vec<f64> = vals.iter().map(|v| v[0]).collect();
            let y: Vec<f64> = vals.iter().map(|v| v[1]).collect();
            if (below(&x, 0.0) - 0.5).abs() > 0.04 || (below(&y, 0.0) - 0.5).abs() > 0.04 {
                fail("azimuth not uniform".into());
            }
        }
        Domain::Ball(lo, hi) => {
            let t: Vec<f64> = vals.iter().map(|v| 1.0 - v3(v).length()).collect();
            let (a, b) = lo_hi(&t);
            if a < lo - 2.0 * ROUND || b > hi + ROUND || (below(&t, (lo * hi).sqrt()) - 0.5).abs() > 0.04 {
                fail(format!("1 − length in [{a:e}, {b:e}], not log-uniform in [{lo:e}, {hi:e}]"));
            }
            let z: Vec<f64> = vals.iter().map(|v| v[2] / v3(v).length()).collect();
            if (below(&z, 0.0) - 0.5).abs() > 0.04 {
                fail("direction not uniform".into());
            }
        }
        Domain::Lobe { at, lo, hi, .. } | Domain::Mirror { at, lo, hi, .. } => {
            // Half the cases at 1 − cos θ log-uniform in [lo, hi] from the
            // axis, half uniform on the sphere: the share within τ of the
            // axis. For Mirror the half vector of the view and the light is
            // the drawn one where the view faces it and its opposite where
            // not (v + l = 2(v·h)h), so it is the axis or its opposite.
            let tau = 1.0e-4;
            let hi = hi.min(2.0);
            let want = 0.5 * ((tau / lo).ln() / (hi / lo).ln()).clamp(0.0, 1.0) + 0.5 * tau / 2.0;
            let near: Vec<f64> = vals
                .iter()
                .zip(rows)
                .map(|(v, row)| {
                    let axis = v3(&row[at..]).normalize();
                    let dir = match domain {
                        Domain::Mirror { at_view, .. } => (v3(v) + v3(&row[at_view..])).normalize(),
                        _ => v3(v),
                    };
                    let cos = axis.dot(dir);
                    1.0 - if matches!(domain, Domain::Mirror { .. }) { cos.abs() } else { cos }
                })
                .collect();
            let share = below(&near, tau);
            if !vals.iter().all(|v| unit(v)) || (share - want).abs() > 0.04 {
                fail(format!("{share} within 1 − cos θ ≤ {tau} of the axis, {want} expected"));
            }
        }
        Domain::SggxSurface(lo, hi) | Domain::SggxPair(lo, hi) | Domain::SggxAniso(lo, hi) => {
            // S's trace is 1 + 2α² for a surface lobe, 1 + α₀² + α₁² for the
            // mean of two, 1 + 5α_t² for the anisotropic one (α_b² = 4α_t²).
            let (k, pair) = match domain {
                Domain::SggxSurface(..) => (2.0, false),
                Domain::SggxPair(..) => (2.0, true),
                _ => (5.0, false),
            };
            let a: Vec<f64> = vals.iter().map(|s| (s[0] + s[1] + s[2] - 1.0) / k).collect();
            if pair {
                let (x, y) = lo_hi(&a);
                if x < lo * (1.0 - 1e-3) - 2.0 * ROUND || y > hi + ROUND {
                    fail(format!("mean α² in [{x:e}, {y:e}]"));
                }
            } else {
                let sharp: Vec<f64> = a.iter().copied().filter(|&x| x > 1.0e-3).collect();
                let (x, y) = lo_hi(&a);
                if x < lo - 3.0 * ROUND || y > hi * (1.0 + 1e-5) + ROUND {
                    fail(format!("α² in [{x:e}, {y:e}]"));
                }
                if lo >= 1.0e-3 {
                    log_shape(&sharp, lo, hi, &mut fail);
                }
            }
            for (s, &alpha2) in vals.iter().zip(&a) {
                let m = glam::DMat3::from_cols(
                    DVec3::new(s[0], s[3], s[4]),
                    DVec3::new(s[3], s[1], s[5]),
                    DVec3::new(s[4], s[5], s[2]),
                );
                // Positive semi-definite: the diagonal, the 2×2 minors and the
                // determinant are ≥ 0 (to rounding).
                let minors = [s[0] * s[1] - s[3] * s[3], s[0] * s[2] - s[4] * s[4], s[1] * s[2] - s[5] * s[5]];
                let psd = s[..3].iter().chain(&minors).all(|&x| x >= -1.0e-6) && m.determinant() >= -1.0e-9;
                // A sharp lobe's axis (power iteration, S¹⁶) lies in the cap z ≥ 0.8.
                let m2 = m * m;
                let m16 = m2 * m2 * m2 * m2 * m2 * m2 * m2 * m2;
                let axis = (m16 * DVec3::Z).normalize();
                let capped = pair || alpha2 > 0.05 || axis.z.abs() >= SGGX_AXIS_MIN_Z - 1.0e-3;
                if !psd || !capped {
                    fail(format!("{s:?} is not PSD with its axis in the cap (axis {axis:?})"));
                    break;
                }
            }
        }
        Domain::Sample => {
            for v in vals {
                let ok = unit(&v[0..3])
                    && (0.1 - ROUND..=1000.0 + 1e-3).contains(&v[3])
                    && v[4..8].iter().all(|x| (0.0..=1.0).contains(x))
                    && v[8..11].iter().all(|x| (0.0..=1000.0).contains(x))
                    && (0.0..=1.0).contains(&v[11])
                    && (1.0e-4 - ROUND..=1.0).contains(&v[12])
                    && (0.0..=1.0).contains(&v[13])
                    && [0.0, 1.0, 2.0, 3.0].contains(&v[14])
                    && v[15] == 0.0;
                if !ok {
                    fail(format!("{v:?} is not a valid sample"));
                    break;
                }
            }
            for model in 0..4 {
                if !vals.iter().any(|v| v[14] == model as f64) {
                    fail(format!("model {model} never drawn"));
                }
            }
        }
        Domain::Texel0 => {
            for v in vals {
                let f = |k: usize| f32::from_bits(v[k] as u32) as f64;
                let oct = f(1).abs() <= 1.0 && f(2).abs() <= 1.0;
                if !((0.1 - ROUND..=1000.0 + 1e-3).contains(&f(0)) && oct && (1.0e-4 - ROUND..=1.0).contains(&f(3))) {
                    fail(format!("{v:?} is not a valid first texel"));
                    break;
                }
            }
        }
        Domain::Texel1 => {
            for v in vals {
                let h = |bits: u32| agaa_math::packing::f16_value(bits & 0xffff) as f64;
                let (z, w) = (v[2] as u32, v[3] as u32);
                let ok = [h(z), h(z >> 16), h(w)].iter().all(|x| (0.0..=1000.5).contains(x)) && (w >> 18) & 0x3f == 0;
                if !ok {
                    fail(format!("{v:?} is not a valid second texel"));
                    break;
                }
            }
            // Each of the three binary16 fields is drawn over [0, 1000], its
            // range reached near both ends.
            let fields = [|v: &Vec<f64>| v[2] as u32, |v: &Vec<f64>| v[2] as u32 >> 16, |v: &Vec<f64>| v[3] as u32];
            for (i, field) in fields.iter().enumerate() {
                let xs: Vec<f64> =
                    vals.iter().map(|v| agaa_math::packing::f16_value(field(v) & 0xffff) as f64).collect();
                if below(&xs, 50.0) == 0.0 || below(&xs, 950.0) == 1.0 {
                    fail(format!("binary16 field {i} does not reach both ends of [0, 1000]"));
                }
            }
            let models: Vec<u32> = vals.iter().map(|v| (v[3] as u32 >> 16) & 3).collect();
            if (0..4).any(|m| !models.contains(&m)) {
                fail("a shading model never drawn".into());
            }
        }
    }
    if !matches!(domain, Domain::Integer(..) | Domain::Texel0 | Domain::Texel1)
        && !matches!(ty, Ty::UVec4)
        && comps.iter().any(|&x| x as f32 as f64 != x || (x as f32).is_subnormal())
    {
        fail("a value that is not an f32".into());
    }
}

#[test]
fn every_domain_draws_what_it_describes() {
    let mut problems = Vec::new();
    for (i, e) in registry().iter().enumerate() {
        let (rows, at) = draws(e, 0xD0_4A15 ^ i as u64);
        for (p, &o) in e.params.iter().zip(&at) {
            let vals: Vec<Vec<f64>> = rows.iter().map(|r| r[o..o + p.ty.width()].to_vec()).collect();
            check(&format!("{}.{}", e.name, p.name), p.domain, p.ty, &vals, &rows, &mut problems);
        }
    }
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
}

#[test]
fn gpu_values_are_f32_with_subnormals_flushed() {
    assert_eq!(to_gpu_f32(0.1), 0.1f32 as f64);
    assert_eq!(to_gpu_f32(1.0e-40), 0.0);
    assert_eq!(to_gpu_f32(-1.0e-40), 0.0);
    assert_eq!(to_gpu_f32(f32::MIN_POSITIVE as f64), f32::MIN_POSITIVE as f64);
    assert_eq!(to_gpu_f32(1.0e39), f64::INFINITY);
}

/// What `Domain::hostile` promises per kind of parameter.
#[test]
fn hostile_values_hold_the_classes_they_promise() {
    let has = |list: &[Vec<f64>], v: &[f64]| {
        list.iter().any(|x| x.len() == v.len() && x.iter().zip(v).all(|(a, b)| a.to_bits() == b.to_bits()))
    };
    // Scalars: the ends, both zeros, subnormals of both signs, the normal edge,
    // 1 and its neighbours, and values outside.
    let s = Domain::Uniform(-0.05, 1.0).hostile(Ty::F32);
    for v in [
        -0.05,
        1.0,
        0.0,
        -0.0,
        1.0e-40,
        -1.0e-40,
        f32::MIN_POSITIVE as f64,
        1.0,
        -1.0,
        0.99999994,
        1.00000012,
        -0.05 - 0.5 * 1.05,
        1.0 + 0.5 * 1.05,
        2.0,
    ] {
        assert!(has(&s, &[v]), "{v:e} missing from {s:?}");
    }
    assert!(s.iter().all(|r| r.len() == 1));
    // Vectors: each scalar in every component, and vectors that mix them.
    let v = Domain::Uniform(0.0, 1.0).hostile(Ty::Vec3);
    assert!(has(&v, &[-0.0, -0.0, -0.0]) && has(&v, &[1.0e-40; 3]) && has(&v, &[2.0; 3]));
    assert!(v.iter().all(|r| r.len() == 3));
    let scalars = Domain::Uniform(0.0, 1.0).hostile(Ty::F32);
    let is_scalar = |x: f64| scalars.iter().any(|s| s[0].to_bits() == x.to_bits());
    let mixed: Vec<&Vec<f64>> = v.iter().filter(|r| r[0] != r[1] || r[1] != r[2]).collect();
    assert!(mixed.len() >= 10, "{mixed:?}");
    assert!(v.iter().all(|r| r.iter().all(|&x| is_scalar(x))), "every component is one of the scalars");
    for s in &scalars {
        assert!(v.iter().any(|r| r == &vec![s[0]; 3]), "{} splatted", s[0]);
    }
    // The log-uniform and 1 − δ domains reuse the scalar list over their range.
    assert!(has(&Domain::LogUniform(1.0e-3, 10.0).hostile(Ty::F32), &[1.0e-3]));
    assert!(
        has(&Domain::OneMinus(1.0e-9, 1.0).hostile(Ty::F32), &[0.0])
            && has(&Domain::OneMinus(1.0e-9, 1.0).hostile(Ty::F32), &[1.0 - 1.0e-9])
    );
    assert!(has(&Domain::SignedLog(0.1, 1000.0).hostile(Ty::F32), &[-1000.0]));
    // Unit vectors: the axes both ways, zero, a subnormal vector, lengths below 1.
    for d in [Domain::UnitSphere, Domain::UnitCap(0.9), Domain::Ball(1e-9, 1.0)] {
        let u = d.hostile(Ty::Vec3);
        for axis in [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            [0.0; 3],
            [1.0e-40, 0.0, 0.0],
            [0.0, 0.99999994, 0.0],
            // An off-axis unit vector exact in f32 and its antipode: the
            // hemisphere flips see both signs of every component.
            [0.6, 0.0, 0.8],
            [-0.6, 0.0, -0.8],
        ] {
            assert!(has(&u, &axis), "{d:?}: {axis:?}");
        }
    }
    // SGGX: zero, isotropic, rank one, slightly indefinite, subnormal.
    let m = Domain::SggxPair(1e-8, 1.0).hostile(SGGX_TY);
    for s in [
        [0.0; 6],
        [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 1.0e-7, 1.0000001, 0.0, 0.0],
        [1.0e-40, 1.0e-40, 1.0e-40, 0.0, 0.0, 0.0],
    ] {
        assert!(has(&m, &s), "{s:?}");
    }
    // Integers: the ends, the field edges, u32::MAX.
    let i = Domain::Integer(1, 16).hostile(Ty::U32);
    for v in [1.0, 16.0, 0.0, 15.0, 17.0, 255.0, 4294967295.0] {
        assert!(has(&i, &[v]), "{v}");
    }
    // Samples and texels: rows of the right width that decode to finite values.
    assert!(Domain::Sample.hostile(GSAMPLE_TY).iter().all(|r| r.len() == 16));
    for t in [Domain::Texel0, Domain::Texel1] {
        let rows = t.hostile(Ty::UVec4);
        assert!(rows.len() >= 3 && rows.iter().all(|r| r.len() == 4 && r.iter().all(|x| x.fract() == 0.0)), "{t:?}");
    }
}

const SGGX_TY: Ty = agaa_math::registry::SGGX;
const GSAMPLE_TY: Ty = agaa_math::registry::GSAMPLE;

/// A lobe's draws near its axis are uniform in azimuth about it: about +Z,
/// the draws within 1 − cos θ ≤ 0.2 (every near draw, and a tenth of the
/// uniform half) fall in each quadrant of the xy-plane a quarter of the
/// time (±4 points; the quadrant counts' standard deviation is about 1 point).
#[test]
fn lobe_draws_are_uniform_in_azimuth_about_their_axis() {
    let lobe = Domain::Lobe { axis: "n", at: 0, lo: 1.0e-4, hi: 0.1 };
    let mut rng = SplitMix(7);
    let mut quadrants = [0usize; 4];
    for _ in 0..DRAWS {
        let mut row = vec![0.0, 0.0, 1.0];
        lobe.sample(Ty::Vec3, &mut || rng.uniform(), &mut row);
        let (x, y, z) = (row[3], row[4], row[5]);
        if z >= 0.8 {
            let q = (y.atan2(x) + core::f64::consts::PI) / core::f64::consts::FRAC_PI_2;
            quadrants[(q as usize).min(3)] += 1;
        }
    }
    let n: usize = quadrants.iter().sum();
    assert!(n > DRAWS / 2, "{n} draws near the axis");
    for (i, &c) in quadrants.iter().enumerate() {
        assert!((c as f64 / n as f64 - 0.25).abs() <= 0.04, "quadrant {i}: {c} of {n} ({quadrants:?})");
    }
}
