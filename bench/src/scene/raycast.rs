//! The analytic twin of the G-buffer fill: a ray caster that evaluates a
//! G-buffer sample of the scene description at any sub-pixel position.
//!
//! It computes what the fill pass computes, from the exact shapes instead
//! of their tessellation: the nearest hit, its material, the door's normal
//! map sampled trilinearly at the level of detail the pixel footprint gives
//! (from the same f16 mip chain), Toksvig's α² from the filtered length,
//! Kaplanyan's α² from the quad's normals (the four rays of the sample's
//! 2×2 pixel quad meet the *same* shape's extension, as helper invocations
//! interpolate the same primitive), and the sun's shadow by a shadow ray
//! (exact visibility, where the fill filters a shadow map). The library's
//! f32 functions do the filtering, so what differs from the GPU is the
//! geometry, the texture filter and the shadow test, each of which the
//! comparison test accounts for.

use super::camera::FAR;
use super::geometry::Hit;
use super::{Scene, model};
use agaa_math::brdf::clamp_a2;
use agaa_math::gbuffer::GSample;
use agaa_math::kaplanyan::{
    KAPLANYAN_BOOST, KAPLANYAN_MAX_FOOTPRINT, kaplanyan_a2, kaplanyan_hpp, kaplanyan_rect, quad_mean_step,
};
use agaa_math::material::material_sample;
use agaa_math::toksvig::toksvig_a2;
use glam::{UVec2, Vec2, Vec3};

/// Which sample-level pre-filters run (the seed's "G-buffer NDF
/// pre-filtering" switch is both off), with which parameters, and over what
/// footprint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prefilter {
    /// Toksvig from the normal map's mip chain.
    pub toksvig: bool,
    /// Kaplanyan from the quad's geometric normals.
    pub kaplanyan: bool,
    /// The width of one sample's footprint in pixels: 1/√N for N samples
    /// per pixel. Every layer is a pass at the screen's resolution, so its
    /// derivatives measure a pixel; a sample of N covers 1/N of it, as it
    /// would in UE4's SSAA, which renders at √N times the resolution. The
    /// Kaplanyan rectangle is scaled by it and the normal map's level of
    /// detail biased by `log2(footprint)`; without it, N samples would be
    /// pre-filtered N times too wide (in variance).
    pub footprint: f32,
    /// The share of Toksvig's widening applied: `α² + s (α²_Toksvig − α²)`
    /// (1: Toksvig's own; `agaa-bench calibrate` measures others).
    pub toksvig_scale: f32,
    /// Kaplanyan's boost (the seed's `AgaKaplanyanRoughnessBoost`).
    pub kaplanyan_boost: f32,
    /// Kaplanyan's largest footprint (the seed's `AgaKaplanyanRoughnessMaxFootprint`).
    pub kaplanyan_max_footprint: f32,
    /// Kaplanyan's widening on perceptual roughness R, the listing's
    /// `sqrt(R² + v)` read literally (`α'² = (√α² + v)²`), instead of on α
    /// (`α'² = α² + v`, this crate's reading).
    pub kaplanyan_on_roughness: bool,
    /// The normal map at its finest level, no mips: the ground truth's,
    /// whose samples integrate the bumps themselves.
    pub finest: bool,
}

impl Prefilter {
    /// The seed's: both on, with its parameters (the library's
    /// `KAPLANYAN_BOOST` 2 and `KAPLANYAN_MAX_FOOTPRINT` 0.3, on α), the
    /// normal map's mips, over a pixel's footprint (one sample per pixel).
    pub const TALK: Prefilter = Prefilter {
        toksvig: true,
        kaplanyan: true,
        footprint: 1.0,
        toksvig_scale: 1.0,
        kaplanyan_boost: KAPLANYAN_BOOST,
        kaplanyan_max_footprint: KAPLANYAN_MAX_FOOTPRINT,
        kaplanyan_on_roughness: false,
        finest: false,
    };
    /// Both off, the normal map's mips.
    pub const OFF: Prefilter = Prefilter { toksvig: false, kaplanyan: false, ..Prefilter::TALK };
    /// The ground truth's: no pre-filtering and the normal map at its
    /// finest level. Fixed: the truth must not move with what it judges.
    pub const TRUTH: Prefilter = Prefilter { finest: true, ..Prefilter::OFF };
    /// The pipeline's default, what `agaa-bench calibrate` chooses against
    /// the truth at 4× and 8× on both views: no Toksvig (every share of its
    /// widening adds error: SSAA 8× FLIP 0.0144 at none, 0.0202 at the
    /// seed's full share), no Kaplanyan (SSAA 8× 0.0160 off, 0.0202 at the
    /// seed's boost 2, 0.0175 with the widening on R; the pipe crop 0.012
    /// against 0.135), and the normal map's finest level rather than its
    /// mips at the sample's footprint (0.0128 against 0.0202). Each sample
    /// is the truth's, fewer of them: against a converged truth the seed's
    /// sample-level filters widen lobes the samples already resolve. The
    /// cost of changing it back to [`Prefilter::TALK`] is that error, for
    /// less flicker at low sample counts (`report` measures both).
    pub const DEFAULT: Prefilter = Prefilter { finest: true, ..Prefilter::OFF };

    /// The same filters over the footprint of one of `samples` samples per pixel.
    pub fn for_samples(self, samples: u32) -> Prefilter {
        Prefilter { footprint: 1.0 / (samples.max(1) as f32).sqrt(), ..self }
    }
}

/// Object id stored for a ray that hits nothing.
pub const SKY_OBJECT: u32 = 255;
/// Radiance of the sky, should a ray escape the room.
pub const SKY: Vec3 = Vec3::new(0.3, 0.4, 0.6);
/// Offset of a shadow ray's origin along the normal, metres: far above the
/// f32 rounding of a hit point 10 m away (~1 µm), far below every feature.
pub const SHADOW_RAY_OFFSET: f32 = 1.0e-3;

/// The nearest object hit by the ray, and where.
pub fn trace(scene: &Scene, origin: Vec3, dir: Vec3, t_min: f32) -> Option<(usize, Hit)> {
    let mut best: Option<(usize, Hit)> = None;
    for (i, o) in scene.objects.iter().enumerate() {
        if let Some(h) = o.shape.intersect(origin, dir, t_min)
            && best.is_none_or(|(_, b)| h.t < b.t)
        {
            best = Some((i, h));
        }
    }
    best
}

/// Whether the sun sees `p` (on a surface of geometric normal `n`).
pub fn sunlit(scene: &Scene, p: Vec3, n: Vec3) -> bool {
    let origin = p + n * SHADOW_RAY_OFFSET.copysign(n.dot(scene.sun.direction));
    trace(scene, origin, scene.sun.direction, 0.0).is_none()
}

/// The G-buffer sample at `offset` pixels from the centre of `pixel` in an
/// image of `width × height`, and the id of the object it shows.
pub fn sample(
    scene: &Scene,
    width: u32,
    height: u32,
    pixel: UVec2,
    offset: Vec2,
    prefilter: Prefilter,
) -> (GSample, u32) {
    let cam = &scene.camera;
    let at = |x: u32, y: u32| Vec2::new(x as f32 + 0.5, y as f32 + 0.5) + offset;
    let (origin, dir) = cam.ray(width, height, at(pixel.x, pixel.y));
    let Some((object, hit)) = trace(scene, origin, dir, 0.0) else {
        let s = GSample::new(-dir, FAR, 1.0, model::UNLIT).with_emissive(SKY);
        return (s, SKY_OBJECT);
    };
    let o = &scene.objects[object];
    let m = o.material;
    // The 2×2 quad: every lane evaluates the same shape.
    let (x0, y0) = (pixel.x & !1, pixel.y & !1);
    let quad: Vec<Hit> = (0..4)
        .map(|k| {
            let (ox, oy) = cam.ray(width, height, at(x0 + (k & 1), y0 + (k >> 1)));
            o.shape.extended_hit(ox, oy).unwrap_or(hit)
        })
        .collect();
    let lane = ((pixel.x & 1) + 2 * (pixel.y & 1)) as usize;
    let mut quad_hits = quad.clone();
    quad_hits[lane] = hit;
    let n_geo = hit.normal;
    // An unmapped surface's tangent-space normal is +Z: its geometric
    // normal, and no Toksvig widening (length 1), as the fill's.
    let mut nt = Vec3::Z;
    if m.normal_mapped {
        let tile = scene.normal_map.tile;
        let uv = |h: &Hit| h.uv / tile;
        // Implicit derivatives, per quad (the top-left lane's differences).
        let duv_dx = uv(&quad_hits[1]) - uv(&quad_hits[0]);
        let duv_dy = uv(&quad_hits[2]) - uv(&quad_hits[0]);
        let f = if prefilter.finest { 0.0 } else { prefilter.footprint };
        nt = scene.normal_map.trilinear(uv(&hit), duv_dx * f, duv_dy * f);
    }
    let shadow = if sunlit(scene, hit.position, n_geo) { 1.0 } else { 0.0 };
    // The library's material sample, in view space as the passes shade
    // (the lights' and positions' space), as the fill computes it.
    let view = cam.view();
    let (view_n, view_t) = (view.transform_vector3(n_geo), view.transform_vector3(hit.tangent));
    let mut s = material_sample(
        m.base_color,
        m.metallic,
        m.roughness,
        m.specular,
        m.emissive,
        nt,
        view_n,
        view_t,
        1.0,
        cam.view_depth(hit.position),
        shadow,
        m.model,
    );
    let mut a2 = s.a2_widened;
    if prefilter.toksvig {
        let widened = toksvig_a2(a2, nt.length());
        a2 = if prefilter.toksvig_scale == 1.0 { widened } else { a2 + prefilter.toksvig_scale * (widened - a2) };
    }
    if prefilter.kaplanyan {
        a2 = kaplanyan_lanes(&quad_hits, lane, [x0, y0], a2, prefilter);
    }
    s.a2_widened = a2;
    (s, object as u32)
}

/// Kaplanyan's α² at `lane` of a quad whose four lanes see `hits`, with
/// fine derivatives as `dpdxFine`/`dpdyFine` take them (the difference
/// along the quad's row or column), scaled to the sample's footprint, with
/// the pre-filter's parameters as the fill pass reads them.
fn kaplanyan_lanes(hits: &[Hit], lane: usize, origin: [u32; 2], a2: f32, prefilter: Prefilter) -> f32 {
    let footprint = prefilter.footprint;
    let n = |k: usize| hits[k].normal;
    let px = |k: usize| origin[0] + (k as u32 & 1);
    let py = |k: usize| origin[1] + (k as u32 >> 1);
    let ddx = |f: &dyn Fn(usize) -> Vec3, k: usize| f((k & 2) | 1) - f(k & 2);
    let ddy = |f: &dyn Fn(usize) -> Vec3, k: usize| f((k & 1) | 2) - f(k & 1);
    let n_x = |k: usize| quad_mean_step(n(k), ddx(&n, k), px(k));
    let n_q = |k: usize| quad_mean_step(n_x(k), ddy(&n_x, k), py(k));
    let tangent = |k: usize| hits[k].tangent;
    let hpp = |k: usize| kaplanyan_hpp(n(k), tangent(k), n_q(k)).extend(0.0);
    let (dx, dy) = (ddx(&hpp, lane).truncate() * footprint, ddy(&hpp, lane).truncate() * footprint);
    let rect = kaplanyan_rect(dx, dy, prefilter.kaplanyan_max_footprint);
    if !prefilter.kaplanyan_on_roughness {
        return kaplanyan_a2(a2, rect, prefilter.kaplanyan_boost);
    }
    let cov = rect * rect * (2.0 * prefilter.kaplanyan_boost.max(0.0));
    let r = a2.sqrt() + cov.x.max(cov.y);
    clamp_a2(r * r)
}
