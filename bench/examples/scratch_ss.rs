use agaa_math::brdf::*;
use glam::Vec3;
fn main() {
    let b = |x: u32| f32::from_bits(x);
    let dc = Vec3::new(b(0x3ede9eb3), b(0xbe6d00d5), b(0x3f5af738));
    let sc = Vec3::new(b(0xcdaff8ff), b(0x3f73c422), b(0x3f391658));
    let a2 = b(0xbf974ee1);
    let n = Vec3::new(b(0x898b6131), 0.0, 0.0);
    let v = Vec3::new(b(0xbf6a1e46), b(0xbde5510e), b(0x9f570fe6));
    let l = Vec3::new(b(0xbeb7abb6), b(0x9b343a26), b(0xbf6e504b));
    let h = half_vector(v, l);
    let nl = n.dot(l);
    let nv = n.dot(v).abs() + N_DOT_V_BIAS;
    println!("h {h:?} nl {nl:e} nv {nv:e} d {:e} vis {:e} f {:?}", d_ggx_vec(a2, n, h), vis_smith(a2, nv.min(1.0), nl.clamp(0.0,1.0)), f_schlick(sc, v.dot(h).clamp(0.0,1.0)));
    println!("{:?}", standard_shading(dc, sc, a2, n, v, l));
}
