//! The lobe fidelity study: its term split, and its plumbing on pixels of
//! one sample, where every aggregate is its sample.

use agaa_bench::gpu::Gpu;
use agaa_bench::lobes::{AggregateRecord, configurations, markdown, rates, study, terms};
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
    let (rows, records) = study(&gpu, &Scene::default_scene(8, 7), (160, 90), 1).expect("the study runs");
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
    // One member each: nothing to predict, one shade per pixel at every rate.
    let exact = |r: &AggregateRecord| r.members == 1 && r.score == 0.0 && r.display.abs() < 1e-6;
    assert!(!records.is_empty() && records.iter().all(exact), "{:?}", records.iter().find(|r| !exact(r)));
    for p in rates(&records, 6) {
        assert!((p.shades - 1.0).abs() < 1e-12, "{p:?}");
    }
}

/// Three pixels worked by hand: pixel 0 two aggregates (scores 1 and 1.5,
/// 2.5 summed as the lighting pass sums them,
/// displayed errors +3 and −1, 2 and 6 members), pixel 1 one (score 2,
/// error −1, 8 members), pixel 2 one (score 0, error 3, 8 members); crop 0
/// all, crop 1 pixel 2 only. A pixel's error is its aggregates' sum, then
/// squared: 4, 1 and 9, 14 in all.
#[test]
fn the_rate_table_ranks_pixels_by_score_and_by_error() {
    let r = |pixel, crops, members, score, display| AggregateRecord { pixel, crops, members, score, display };
    let records = [r(0, 1, 2, 1.0, 3.0), r(0, 1, 6, 1.5, -1.0), r(1, 1, 8, 2.0, -1.0), r(2, 3, 8, 0.0, 3.0)];
    let points = rates(&records, 2);
    let at = |oracle: bool, share: f64| points.iter().find(|p| p.oracle == oracle && p.share == share).unwrap();
    // Nobody at sample rate: 4 aggregates over 3 pixels; all the error kept.
    assert_eq!((at(false, 0.0).shades, at(false, 0.0).kept.clone()), (4.0 / 3.0, vec![1.0, 1.0]));
    // Half (1.5 pixels round to 2): by score pixels 0 and 1 (2.5 > 2 > 0),
    // 8 + 8 + 1 shades, pixel 2's 9 of 14 left.
    let half = at(false, 0.5);
    assert_eq!((half.shades, half.kept.clone()), ((8.0 + 8.0 + 1.0) / 3.0, vec![9.0 / 14.0, 1.0]));
    // By error pixels 2 and 0 (9 > 4 > 1): pixel 1's 1 of 14 left, none of crop 1's.
    let half = at(true, 0.5);
    assert_eq!((half.shades, half.kept.clone()), ((8.0 + 1.0 + 8.0) / 3.0, vec![1.0 / 14.0, 0.0]));
    assert_eq!((at(true, 1.0).shades, at(true, 1.0).kept.clone()), (24.0 / 3.0, vec![0.0, 0.0]));
    // The mean per lit pixel: crop 0 has three, crop 1 one.
    assert_eq!(at(false, 0.5).mse, vec![9.0 / 3.0, 9.0]);
    // A threshold of 0 lights the two pixels of positive score, 0 and 1:
    // the score's half above.
    let zero = points.iter().find(|p| p.above_zero).unwrap();
    assert!(!zero.oracle && (zero.share - 2.0 / 3.0).abs() < 1e-12, "{zero:?}");
    assert_eq!((zero.shades, zero.kept.clone()), ((8.0 + 8.0 + 1.0) / 3.0, vec![9.0 / 14.0, 1.0]));
    assert_eq!(points.iter().filter(|p| p.above_zero).count(), 1, "one such row, the predictor's");
    // The least key flagged: pixel 1's score 2 (pixel 0's summed 2.5, not
    // its largest aggregate's 1.5); pixel 0's error 4; none.
    assert_eq!((at(false, 0.5).cut, at(true, 0.5).cut, at(true, 0.0).cut), (2.0, 4.0, f64::INFINITY));
}
