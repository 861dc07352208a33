//! Oracles for `agaa_math::gbuffer::{gbuffer_encode, gbuffer_decode}` and
//! the field accessors: the two texels of samples built by hand, word by word, against the layout
//! table in the doc comment of `GTexels` (hex written out here, not by the
//! crate's packing); and decode(encode(s)) against s within each field's
//! quantization, derived below. The codec has no f64 twin at all (its
//! registry reference is the f32 function itself: a format).

use super::support::SplitMix;
use agaa_math::gbuffer::{
    GSample, GTexels, gbuffer_a2_widened, gbuffer_decode, gbuffer_depth, gbuffer_emissive, gbuffer_emissive_bits,
    gbuffer_encode, gbuffer_normal, gbuffer_object, gbuffer_shading_model,
};
use glam::{UVec4, Vec3};

/// Unit roundoff of f32.
const U: f64 = f32::EPSILON as f64 / 2.0;

/// Sample A: normal +X (code (1, 0)), depth 2.5, α² ¼, model 1, object 0xab;
/// base color (0.2, 0.4, 0.6) → 51, 102, 153 = 0x33, 0x66, 0x99 of 255,
/// metallic 1 → 0xff; specular ½ → ⌊½ + 32767.5⌋ = 0x8000, shadow ¼ →
/// ⌊½ + 16383.75⌋ = 0x4000 of 65535; emissive (1, 2, ½) → f16 0x3c00,
/// 0x4000, 0x3800.
fn sample_a() -> (GSample, u32, GTexels) {
    let s = GSample::new(Vec3::X, 2.5, 0.25, 1)
        .with_material(Vec3::new(0.2, 0.4, 0.6), 1.0, 0.5)
        .with_emissive(Vec3::new(1.0, 2.0, 0.5))
        .with_shadow(0.25);
    let t = GTexels {
        // 2.5 = 1.25 · 2¹: 0x4020_0000; 1.0: 0x3f80_0000; ¼ = 2⁻²: 0x3e80_0000.
        surface: UVec4::new(0x4020_0000, 0x3f80_0000, 0x0000_0000, 0x3e80_0000),
        material: UVec4::new(0xff99_6633, 0x4000_8000, 0x4000_3c00, 0xab01_3800),
    };
    (s, 0xab, t)
}

/// Sample B: normal −Z (code (1, 1)), depth 1000 = 1.953125 · 2⁹
/// (0x447a_0000), α² 2⁻²⁰ (0x3580_0000), model 0, object 0; base color
/// (1, 0, ½) → 0xff, 0x00, 0x80, metallic 0; specular 1 → 0xffff, shadow 0;
/// emissive (0, 65504, 2⁻¹⁴) → f16 0x0000, 0x7bff, 0x0400.
fn sample_b() -> (GSample, u32, GTexels) {
    let s = GSample::new(-Vec3::Z, 1000.0, 2f32.powi(-20), 0)
        .with_material(Vec3::new(1.0, 0.0, 0.5), 0.0, 1.0)
        .with_emissive(Vec3::new(0.0, 65504.0, 2f32.powi(-14)))
        .with_shadow(0.0);
    let t = GTexels {
        surface: UVec4::new(0x447a_0000, 0x3f80_0000, 0x3f80_0000, 0x3580_0000),
        material: UVec4::new(0x0080_00ff, 0x0000_ffff, 0x7bff_0000, 0x0000_0400),
    };
    (s, 0, t)
}

#[test]
fn encode_writes_the_documented_words() {
    for (s, object, t) in [sample_a(), sample_b()] {
        let got = gbuffer_encode(s, object);
        for i in 0..4 {
            assert_eq!(
                got.surface[i], t.surface[i],
                "surface word {i}: {:#010x}, want {:#010x}",
                got.surface[i], t.surface[i]
            );
            assert_eq!(
                got.material[i], t.material[i],
                "material word {i}: {:#010x}, want {:#010x}",
                got.material[i], t.material[i]
            );
        }
    }
    // Shading model and object are 8-bit fields: higher bits are dropped,
    // not spilled into the neighbouring field.
    let (s, _, t) = sample_a();
    let mut s = s;
    s.shading_model = 0x3_01;
    let got = gbuffer_encode(s, 0x7_ab);
    assert_eq!(got.material.w, t.material.w, "{:#010x}", got.material.w);
    s.shading_model = 0xff;
    assert_eq!(gbuffer_encode(s, 0xff).material.w, 0xffff_3800);
}

/// The words by hand decode to the fields they hold: f32 and f16 fields
/// exactly, unorm fields to v/(2ᵇ − 1) within unorm_value's rounding
/// (½ ULP + u v/(2ᵇ − 1), see `packing_unorm`), the normal exactly (its
/// codes are vertices of the octahedron).
#[test]
fn decode_reads_the_documented_words() {
    let quotient = |got: f32, v: u32, max: u32| {
        let q = v as f64 / max as f64;
        let ulp = (f32::from_bits(got.to_bits() + 1) - got) as f64;
        assert!((got as f64 - q).abs() <= 0.5 * ulp + U * q, "{got:e} vs {v}/{max}");
    };
    let (_, _, a) = sample_a();
    let s = gbuffer_decode(a.surface, a.material);
    assert_eq!((s.normal, s.depth, s.a2_widened, s.shading_model), (Vec3::X, 2.5, 0.25, 1));
    for (got, v) in [(s.base_color.x, 0x33), (s.base_color.y, 0x66), (s.base_color.z, 0x99), (s.metallic, 0xff)] {
        quotient(got, v, 255);
    }
    quotient(s.specular, 0x8000, 65535);
    quotient(s.shadow, 0x4000, 65535);
    assert_eq!(s.emissive, Vec3::new(1.0, 2.0, 0.5));
    assert_eq!(gbuffer_object(a.material), 0xab);

    let (_, _, b) = sample_b();
    let s = gbuffer_decode(b.surface, b.material);
    assert_eq!((s.normal, s.depth, s.a2_widened, s.shading_model), (-Vec3::Z, 1000.0, 2f32.powi(-20), 0));
    assert_eq!((s.base_color.x, s.base_color.y, s.metallic, s.specular, s.shadow), (1.0, 0.0, 0.0, 1.0, 0.0));
    quotient(s.base_color.z, 0x80, 255);
    assert_eq!(s.emissive, Vec3::new(0.0, 65504.0, 2f32.powi(-14)));
    assert_eq!(gbuffer_object(b.material), 0);

    // One field at a time: every other word zero, so a field read from the
    // wrong bits shows as a wrong or a missing value.
    let z = UVec4::ZERO;
    let one = |m: UVec4| gbuffer_decode(z, m);
    assert_eq!(one(UVec4::new(0xff, 0, 0, 0)).base_color, Vec3::X);
    assert_eq!(one(UVec4::new(0xff00, 0, 0, 0)).base_color, Vec3::Y);
    assert_eq!(one(UVec4::new(0xff_0000, 0, 0, 0)).base_color, Vec3::Z);
    assert_eq!(one(UVec4::new(0xff00_0000, 0, 0, 0)).metallic, 1.0);
    assert_eq!(one(UVec4::new(0xff00_0000, 0, 0, 0)).base_color, Vec3::ZERO);
    assert_eq!((one(UVec4::new(0, 0xffff, 0, 0)).specular, one(UVec4::new(0, 0xffff, 0, 0)).shadow), (1.0, 0.0));
    assert_eq!(
        (one(UVec4::new(0, 0xffff_0000, 0, 0)).specular, one(UVec4::new(0, 0xffff_0000, 0, 0)).shadow),
        (0.0, 1.0)
    );
    assert_eq!(one(UVec4::new(0, 0, 0x3c00, 0)).emissive, Vec3::X);
    assert_eq!(one(UVec4::new(0, 0, 0x3c00_0000, 0)).emissive, Vec3::Y);
    assert_eq!(one(UVec4::new(0, 0, 0, 0x3c00)).emissive, Vec3::Z);
    let m = one(UVec4::new(0, 0, 0, 0x00ff_0000));
    assert_eq!((m.shading_model, m.emissive, gbuffer_object(UVec4::new(0, 0, 0, 0x00ff_0000))), (0xff, Vec3::ZERO, 0));
    let o = one(UVec4::new(0, 0, 0, 0xff00_0000));
    assert_eq!((o.shading_model, o.emissive, gbuffer_object(UVec4::new(0, 0, 0, 0xff00_0000))), (0, Vec3::ZERO, 0xff));
    // Surface words: depth x, code (y, z), α² w.
    let s = gbuffer_decode(UVec4::new(0x3f80_0000, 0, 0xbf80_0000, 0x4000_0000), z);
    assert_eq!((s.depth, s.normal, s.a2_widened), (1.0, -Vec3::Y, 2.0));
    let s = gbuffer_decode(UVec4::new(0, 0xbf80_0000, 0, 0), z);
    assert_eq!((s.depth, s.normal, s.a2_widened), (0.0, -Vec3::X, 0.0));
}

/// Each accessor reads its field from the words by hand (samples A and B,
/// and one field set at a time), and nothing else: the other words are
/// all ones, so a field read from the wrong bits shows.
#[test]
fn field_accessors_read_the_documented_words() {
    let (_, _, a) = sample_a();
    assert_eq!(gbuffer_depth(a.surface), 2.5);
    assert_eq!(gbuffer_normal(a.surface), Vec3::X);
    assert_eq!(gbuffer_a2_widened(a.surface), 0.25);
    assert_eq!(gbuffer_shading_model(a.material), 1);
    assert_eq!(gbuffer_emissive(a.material), Vec3::new(1.0, 2.0, 0.5));
    assert_eq!(gbuffer_emissive_bits(a.material), 0x4000_3c00 | 0x3800);
    let (_, _, b) = sample_b();
    assert_eq!((gbuffer_depth(b.surface), gbuffer_a2_widened(b.surface)), (1000.0, 2f32.powi(-20)));
    assert_eq!(gbuffer_normal(b.surface), -Vec3::Z);
    assert_eq!(gbuffer_shading_model(b.material), 0);
    assert_eq!(gbuffer_emissive(b.material), Vec3::new(0.0, 65504.0, 2f32.powi(-14)));
    // Code (0, −1) with every other surface word all ones.
    let ones = u32::MAX;
    assert_eq!(gbuffer_normal(UVec4::new(ones, 0, 0xbf80_0000, ones)), -Vec3::Y);
    assert_eq!(gbuffer_depth(UVec4::new(0x3f80_0000, ones, ones, ones)), 1.0);
    assert_eq!(gbuffer_a2_widened(UVec4::new(ones, ones, ones, 0x4000_0000)), 2.0);
    // The model is bits 16..24 of w: the object above and emissive b below it are not.
    assert_eq!(gbuffer_shading_model(UVec4::new(ones, ones, ones, 0x0007_0000)), 7);
    assert_eq!(gbuffer_shading_model(UVec4::new(ones, ones, ones, 0xff00_ffff)), 0);
    // Emissive r, g in z and b in w's low half; the rest of w is not emissive.
    assert_eq!(gbuffer_emissive(UVec4::new(ones, ones, 0x4000_3c00, 0xffff_3800)), Vec3::new(1.0, 2.0, 0.5));
    assert_eq!(gbuffer_emissive(UVec4::new(ones, ones, 0, 0xffff_0000)), Vec3::ZERO);
    // The bits are 0 exactly when every channel is +0: not for a −0 (0x8000)
    // or the smallest subnormal (1) in any channel, whatever w's high half holds.
    assert_eq!(gbuffer_emissive_bits(UVec4::new(ones, ones, 0, 0xffff_0000)), 0);
    for (z, w) in [(0x8000, 0), (0x8000_0000, 0), (0, 0x8000), (1, 0), (0x1_0000, 0), (0, 1)] {
        assert_ne!(gbuffer_emissive_bits(UVec4::new(0, 0, z, w)), 0, "{z:#x} {w:#x}");
    }
}

/// decode(encode(s)) is s within each field's quantization:
/// - unorm8 (base color, metallic): the code k = ⌊fl(fl(255x) + ½)⌋ has
///   |k − 255x| ≤ ½ + 2⁻¹⁶ (two roundings of values < 256, 2⁻¹⁷ each), and
///   its value is k/255 within 1.5 ULP (< 2⁻²³): (½ + 2⁻¹⁶)/255 + 2⁻²³;
/// - unorm16 (specular, shadow): the same with 65535 and 2⁻⁹ per rounding:
///   (½ + 2⁻⁸)/65535 + 2⁻²³;
/// - f16 (emissive): half a binary16 spacing, 2⁻¹¹|x| from 2⁻¹⁴ on, 2⁻²⁵
///   below;
/// - the normal: the octahedral round trip's chord 34u (`packing_oct`);
/// - depth, α²: stored as f32 bits, exact; shading model, object: exact.
#[test]
fn decode_of_encode_is_the_sample_within_each_fields_quantization() {
    let tol8 = (0.5 + 2f64.powi(-16)) / 255.0 + 2f64.powi(-23);
    let tol16 = (0.5 + 2f64.powi(-8)) / 65535.0 + 2f64.powi(-23);
    let tol_f16 = |x: f64| (x.abs() * 2f64.powi(-11)).max(2f64.powi(-25));
    let mut rng = SplitMix(0x6B0F);
    let unit = |rng: &mut SplitMix| rng.uniform() as f32;
    for i in 0..50_000 {
        let emissive = |rng: &mut SplitMix| if rng.uniform() < 0.2 { 0.0 } else { rng.log_range(1.0e-8, 6.0e4) as f32 };
        let s =
            GSample::new(rng.unit32(), rng.log_range(0.1, 1000.0) as f32, rng.log_range(1.0e-6, 1.0) as f32, i % 256)
                .with_material(
                    Vec3::new(unit(&mut rng), unit(&mut rng), unit(&mut rng)),
                    unit(&mut rng),
                    unit(&mut rng),
                )
                .with_emissive(Vec3::new(emissive(&mut rng), emissive(&mut rng), emissive(&mut rng)))
                .with_shadow(unit(&mut rng));
        let object = (i * 7 + 3) % 256;
        let t = gbuffer_encode(s, object);
        let d = gbuffer_decode(t.surface, t.material);
        let near = |got: f32, want: f32, tol: f64, what: &str| {
            assert!((got as f64 - want as f64).abs() <= tol, "{what}: {got:e} vs {want:e} (tol {tol:e}) in {s:?}");
        };
        for k in 0..3 {
            near(d.base_color[k], s.base_color[k], tol8, "base color");
            near(d.emissive[k], s.emissive[k], tol_f16(s.emissive[k] as f64), "emissive");
        }
        near(d.metallic, s.metallic, tol8, "metallic");
        near(d.specular, s.specular, tol16, "specular");
        near(d.shadow, s.shadow, tol16, "shadow");
        let chord = (d.normal.as_dvec3() - s.normal.as_dvec3().normalize()).length();
        assert!(chord <= 34.0 * U, "normal: {} vs {} in {s:?}", d.normal, s.normal);
        assert_eq!(d.depth.to_bits(), s.depth.to_bits(), "depth");
        assert_eq!(d.a2_widened.to_bits(), s.a2_widened.to_bits(), "α²");
        assert_eq!(d.shading_model, s.shading_model, "shading model");
        assert_eq!(gbuffer_object(t.material), object, "object");
    }
}
