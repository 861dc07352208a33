//! proptest strategies for valid inputs and hard cases, for reuse by a
//! renderer's own property suite (feature `proptest`).
//!
//! ```toml
//! [dev-dependencies]
//! agaa-math = { version = "0.1", features = ["proptest"] }
//! ```

use crate::brdf::MIN_A2;
use crate::gbuffer::GSample;
#[cfg(feature = "registry")]
use crate::registry::Entry;
use crate::sggx::{self, Sggx};
use glam::Vec3;
use proptest::prelude::*;

/// f32 values that break naive shading code: zeros, the subnormal edge,
/// 1 and its neighbours, huge values and the infinities' finite neighbours.
pub const HARD_F32: &[f32] = &[
    0.0,
    -0.0,
    1.0e-45,
    -1.0e-45,
    1.0e-40,
    f32::MIN_POSITIVE,
    -f32::MIN_POSITIVE,
    1.0e-20,
    0.5,
    0.99999994,
    1.0,
    1.0000001,
    -1.0,
    2.0,
    1.0e20,
    -1.0e20,
    f32::MAX,
    f32::MIN,
];

/// Any f32 from [`HARD_F32`].
pub fn hard_f32() -> impl Strategy<Value = f32> {
    proptest::sample::select(HARD_F32)
}

/// Non-finite f32: NaN and both infinities.
pub fn non_finite_f32() -> impl Strategy<Value = f32> {
    proptest::sample::select(&[f32::NAN, f32::INFINITY, f32::NEG_INFINITY][..])
}

/// A valid GGX α², log-uniform-ish in `[MIN_A2, 1]` with the edges included.
pub fn a2() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => Just(MIN_A2),
        1 => Just(1.0f32),
        8 => (-18.0f32..0.0).prop_map(|e| 10f32.powf(e).max(MIN_A2)),
    ]
}

/// A perceptual roughness in `[0, 1]`.
pub fn roughness() -> impl Strategy<Value = f32> {
    0.0f32..=1.0
}

/// A cosine in `[0, 1]`, with 0 and 1 themselves.
pub fn cosine() -> impl Strategy<Value = f32> {
    prop_oneof![1 => Just(0.0f32), 1 => Just(1.0f32), 8 => 0.0f32..=1.0]
}

/// A unit vector, uniform on the sphere.
pub fn unit_vec3() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A unit vector in the upper hemisphere `z ≥ min_z`.
pub fn unit_vec3_cap(min_z: f32) -> impl Strategy<Value = Vec3> {
    (min_z..=1.0f32, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A linear color in `[0, 1]³`.
pub fn color() -> impl Strategy<Value = Vec3> {
    (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// A surface-like SGGX matrix of a valid normal and α².
pub fn sggx_surface() -> impl Strategy<Value = Sggx> {
    (unit_vec3(), a2()).prop_map(|(n, a2)| sggx::sggx_from_normal(n, a2))
}

/// A valid G-buffer sample with a shading model below `models`.
pub fn gsample(models: u32) -> impl Strategy<Value = GSample> {
    (
        unit_vec3_cap(0.0),
        0.1f32..1000.0,
        color(),
        0.0f32..=1.0,
        color(),
        0.0f32..=1.0,
        a2(),
        0.0f32..=1.0,
        0..models.max(1),
    )
        .prop_map(|(normal, depth, base_color, metallic, emissive, specular, a2, shadow, shading_model)| {
            GSample::new(normal, depth, a2, shading_model)
                .with_material(base_color, metallic, specular)
                .with_emissive(emissive)
                .with_shadow(shadow)
        })
}

/// One pixel: `n` samples (n should be one of `cluster::SAMPLE_COUNTS`).
pub fn pixel(n: usize, models: u32) -> impl Strategy<Value = Vec<GSample>> {
    proptest::collection::vec(gsample(models), n)
}

/// A random flat input row of a registry entry (features `proptest` and `registry`), from its declared domains.
///
/// Drawn from uniforms that proptest shrinks toward 0, so a failing row
/// shrinks toward the low ends of the domains.
#[cfg(feature = "registry")]
#[cfg_attr(docsrs, doc(cfg(feature = "registry")))]
pub fn registry_row(entry: &'static Entry) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.0f64..1.0, 8 * entry.input_width()).prop_map(move |us| {
        let mut it = us.into_iter().cycle();
        let mut row = Vec::new();
        entry.sample(&mut || it.next().unwrap_or(0.0), &mut row);
        row
    })
}
