//! Flat rows: every value as a run of f64 slots, for both twins.

use crate::gbuffer::{GSample, GTexels};
use crate::sggx::{GgxAniso, GgxLobe, Sggx, reference as sggx64};
use glam::{DVec2, DVec3, UVec4, Vec2, Vec3};

/// A read cursor over one flat input row. f64 values are the row's values
/// rounded to f32, so the reference sees the f32 function's inputs.
pub(crate) struct Cursor<'a>(pub(crate) &'a [f64]);

/// Values that read themselves from a flat row.
pub(crate) trait FromFlat: Sized {
    fn read(c: &mut Cursor<'_>) -> Self;
}

/// Values that write themselves as a flat row.
pub(crate) trait ToFlat {
    fn flat(&self, out: &mut Vec<f64>);
}

impl Cursor<'_> {
    fn next(&mut self) -> f64 {
        let (x, rest) = self.0.split_first().expect("registry: input row shorter than the parameters");
        self.0 = rest;
        *x
    }
}

impl FromFlat for f32 {
    fn read(c: &mut Cursor<'_>) -> Self {
        c.next() as f32
    }
}
impl FromFlat for f64 {
    fn read(c: &mut Cursor<'_>) -> Self {
        c.next() as f32 as f64
    }
}
impl FromFlat for u32 {
    fn read(c: &mut Cursor<'_>) -> Self {
        c.next() as u32
    }
}
impl ToFlat for f32 {
    fn flat(&self, out: &mut Vec<f64>) {
        out.push(*self as f64)
    }
}
impl ToFlat for f64 {
    fn flat(&self, out: &mut Vec<f64>) {
        out.push(*self)
    }
}
impl ToFlat for u32 {
    fn flat(&self, out: &mut Vec<f64>) {
        out.push(*self as f64)
    }
}

macro_rules! flat_struct {
    ($t:ty { $($f:ident),* }) => {
        impl FromFlat for $t {
            fn read(c: &mut Cursor<'_>) -> Self {
                Self { $($f: FromFlat::read(c)),* }
            }
        }
        impl ToFlat for $t {
            fn flat(&self, out: &mut Vec<f64>) {
                $(self.$f.flat(out);)*
            }
        }
    };
}
flat_struct!(Vec2 { x, y });
flat_struct!(DVec2 { x, y });
flat_struct!(Vec3 { x, y, z });
flat_struct!(DVec3 { x, y, z });
flat_struct!(Sggx { diag, off });
flat_struct!(sggx64::Sggx { diag, off });
flat_struct!(GgxLobe { normal, a2_iso });
flat_struct!(sggx64::GgxLobe { normal, a2_iso });
flat_struct!(GgxAniso { normal, tangent, a2_t, a2_b });
flat_struct!(sggx64::GgxAniso { normal, tangent, a2_t, a2_b });
flat_struct!(UVec4 { x, y, z, w });

impl ToFlat for GSample {
    fn flat(&self, out: &mut Vec<f64>) {
        self.normal.flat(out);
        self.depth.flat(out);
        self.base_color.flat(out);
        self.metallic.flat(out);
        self.emissive.flat(out);
        self.specular.flat(out);
        self.a2_widened.flat(out);
        self.shadow.flat(out);
        self.shading_model.flat(out);
        0u32.flat(out);
    }
}

impl FromFlat for GSample {
    fn read(c: &mut Cursor<'_>) -> Self {
        let normal = FromFlat::read(c);
        let depth = FromFlat::read(c);
        let base_color = FromFlat::read(c);
        let metallic = FromFlat::read(c);
        let emissive = FromFlat::read(c);
        let specular = FromFlat::read(c);
        let a2 = FromFlat::read(c);
        let shadow = FromFlat::read(c);
        let model = FromFlat::read(c);
        let _pad: u32 = FromFlat::read(c);
        GSample::new(normal, depth, a2, model)
            .with_material(base_color, metallic, specular)
            .with_emissive(emissive)
            .with_shadow(shadow)
    }
}

impl ToFlat for GTexels {
    fn flat(&self, out: &mut Vec<f64>) {
        self.surface.flat(out);
        self.material.flat(out);
    }
}
