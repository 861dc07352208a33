//! The lobe fidelity study: its term split, and its plumbing on pixels of
//! one sample, where every aggregate is its sample.

use agaa_bench::gpu::Gpu;
use agaa_bench::lobes::{configurations, markdown, study, terms};
use agaa_bench::scene::Scene;
use agaa_bench::target::Target;
use agaa_math::aggregate::NdfMode;
use agaa_math::sggx::GgxLobe;
use agaa_math::stages::{ShadePoint, StageLight, StageSun, shade};
use glam::Vec3;

#[test]
fn the_diffuse_and_specular_terms_add_to_the_whole() {
    let sun = StageSun { direction: Vec3::new(0.3, 0.8, 0.5).normalize(), illuminance: Vec3::splat(3.0) };
    let lights = [StageLight { position: Vec3::new(0.5, 1.0, -2.0), intensity: Vec3::splat(4.0), inv_radius: 0.2 }];
    for (a2, normal) in [(0.01, Vec3::Z), (0.3, Vec3::new(0.2, 0.9, 0.4).normalize())] {
        let p = ShadePoint {
            lobe: GgxLobe { normal, a2_iso: a2 },
            diffuse_color: Vec3::new(0.5, 0.3, 0.2),
            specular_color: Vec3::new(0.04, 0.05, 0.06),
            position: Vec3::new(0.1, -0.2, -3.0),
            shadow: 1.0,
            ..Default::default()
        };
        let [d, s] = terms(&p).map(|t| shade(&t, sun, &lights));
        let whole = shade(&p, sun, &lights);
        assert!(d.min_element() > 0.0 && s.min_element() > 0.0, "both terms lit: {d} {s}");
        assert!((d + s - whole).abs().max_element() <= 1.0e-6 * whole.max_element(), "{d} + {s} vs {whole}");
    }
}

#[test]
fn with_one_sample_every_aggregate_is_its_sample() {
    // The one-sample pattern is the pixel centre, where the aggregate is
    // shaded, so the unfiltered lobe is the sample's own: no bias, no error.
    let gpu = Gpu::open(Target::Vulkan).expect("lavapipe");
    let rows = study(&gpu, &Scene::default_scene(8, 7), (160, 90), 1).expect("the study runs");
    assert_eq!(rows.len(), configurations().len() * 6, "every configuration over all and the five regions");
    for r in rows.iter().filter(|r| r.ndf == NdfMode::None) {
        assert!(r.specular.count > 0 && r.specular.samples > 0.0, "{}: nothing lit", r.crop);
        for t in [r.diffuse, r.specular] {
            assert!(t.bias().abs() < 1.0e-5 && t.relative_rms() < 1.0e-4, "{}: {t:?}", r.crop);
        }
    }
    // Its row in the table: every crop's bias and RMS print as zero.
    let md = markdown(&rows);
    let none = md.lines().find(|l| l.starts_with("| none | – |")).expect("the unfiltered row");
    let cells: Vec<&str> = none.split('|').map(str::trim).filter(|c| !c.is_empty()).skip(2).collect();
    assert_eq!(cells.len(), 12, "{none}");
    assert!(cells.iter().all(|c| ["+0.0%", "-0.0%", "0.0%"].contains(c)), "{none}");
}
