//! Every struct that crosses to a shader has, in Rust, the layout naga gives
//! its WGSL twin: size, alignment, and each member's offset and size.

use agaa_math::gbuffer::GSample;
use agaa_math::sggx::{GgxLobe, GpuGgxAniso, GpuSggx};
use agaa_wgsl::{library, validate};
use core::mem::{align_of, offset_of, size_of};
use naga::proc::Layouter;

/// A Rust struct's layout: size, alignment, (public field, offset, size).
struct RustLayout {
    size: usize,
    align: usize,
    fields: Vec<(&'static str, usize, usize)>,
}

fn size_of_field<T, F>(_: fn(&T) -> &F) -> usize {
    size_of::<F>()
}

macro_rules! rust_layout {
    ($t:ty { $($f:ident),* $(,)? }) => {
        RustLayout {
            size: size_of::<$t>(),
            align: align_of::<$t>(),
            fields: vec![$((stringify!($f), offset_of!($t, $f), size_of_field(|x: &$t| &x.$f))),*],
        }
    };
}

fn assert_pod<T: agaa_math::bytemuck::Pod>() {}

/// Compares the WGSL struct `wgsl` with `rust`, member by member: every
/// WGSL member is a Rust field of the same name, offset and size, or
/// padding (`_pad…`); every public Rust field is a WGSL member.
fn compare(wgsl: &str, rust: RustLayout) -> Vec<String> {
    let (module, _) = validate(&library()).unwrap_or_else(|e| panic!("{e}"));
    let mut layouter = Layouter::default();
    layouter.update(module.to_ctx()).expect("naga lays out the library");
    let Some((handle, ty)) = module.types.iter().find(|(_, t)| t.name.as_deref() == Some(wgsl)) else {
        return vec![format!("no struct {wgsl} in the library")];
    };
    let naga::TypeInner::Struct { members, span } = &ty.inner else {
        return vec![format!("{wgsl} is not a struct")];
    };
    let mut problems = Vec::new();
    let layout = layouter[handle];
    if *span as usize != rust.size || layout.size as usize != rust.size {
        problems.push(format!("{wgsl}: WGSL size {span}, Rust {}", rust.size));
    }
    if naga::proc::Alignment::new(rust.align as u32) != Some(layout.alignment) {
        problems.push(format!("{wgsl}: WGSL alignment {}, Rust {}", layout.alignment, rust.align));
    }
    for m in members {
        let name = m.name.as_deref().unwrap_or("");
        let size = layouter[m.ty].size as usize;
        match rust.fields.iter().find(|(f, _, _)| *f == name) {
            Some(&(_, offset, rsize)) => {
                if offset != m.offset as usize || rsize != size {
                    problems.push(format!(
                        "{wgsl}.{name}: WGSL offset {} size {size}, Rust offset {offset} size {rsize}",
                        m.offset
                    ));
                }
            }
            None if name.starts_with("_pad") => {}
            None => problems.push(format!("{wgsl}.{name}: no Rust field of that name")),
        }
    }
    for (f, _, _) in &rust.fields {
        if !members.iter().any(|m| m.name.as_deref() == Some(f)) {
            problems.push(format!("{wgsl}: Rust field {f} is not a WGSL member"));
        }
    }
    problems
}

#[test]
fn rust_structs_have_the_wgsl_layout() {
    assert_pod::<GSample>();
    assert_pod::<GgxLobe>();
    assert_pod::<GpuSggx>();
    assert_pod::<GpuGgxAniso>();
    let mut problems = Vec::new();
    problems.extend(compare(
        "AgaaGSample",
        rust_layout!(GSample {
            normal,
            depth,
            base_color,
            metallic,
            emissive,
            specular,
            a2_widened,
            shadow,
            shading_model
        }),
    ));
    problems.extend(compare("AgaaGgxLobe", rust_layout!(GgxLobe { normal, a2_iso })));
    problems.extend(compare("AgaaSggx", rust_layout!(GpuSggx { diag, off })));
    problems.extend(compare("AgaaGgxAniso", rust_layout!(GpuGgxAniso { normal, tangent, a2_t, a2_b })));
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_comparison_notices_a_wrong_layout() {
    // glam's Vec3 is 12 bytes at alignment 4: the plain Sggx is not WGSL's.
    let problems = compare("AgaaSggx", rust_layout!(agaa_math::Sggx { diag, off }));
    assert!(problems.iter().any(|p| p.contains("AgaaSggx.off")), "{problems:?}");
    assert!(problems.iter().any(|p| p.contains("size")), "{problems:?}");
}
