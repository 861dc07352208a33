//! Flat rows: every value as a run of f64 slots, for both twins.

use crate::sggx::{GgxAniso, GgxLobe, Sggx, reference as sggx64};
use glam::{DVec2, DVec3, Vec2, Vec3};

/// A read cursor over one flat input row.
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
