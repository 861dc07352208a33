//! An accessor checked before the `gltf` crate's reader reads it: its type
//! is the one the reader will cast to, and every byte it reads (dense
//! elements, sparse indices and values) lies inside its buffer view and
//! the view inside its buffer. gltf 1.4's reader assumes both: it panics
//! on an element longer than its view's stride, and its byte range
//! arithmetic is unchecked.

use super::sources;
use gltf::accessor::{DataType, Dimensions};

/// The types an attribute may have to be read.
#[derive(Debug, Clone, Copy)]
pub struct Expect {
    /// The attribute's name, for errors (`POSITION`, `indices`, ...).
    pub name: &'static str,
    /// The element's shape.
    pub dimensions: Dimensions,
    /// The component types the reader converts from.
    pub types: &'static [DataType],
}

/// POSITION: VEC3 of f32 (`KHR_mesh_quantization`'s integer types are not read).
pub const POSITION: Expect = Expect { name: "POSITION", dimensions: Dimensions::Vec3, types: &[DataType::F32] };
/// NORMAL: VEC3 of f32.
pub const NORMAL: Expect = Expect { name: "NORMAL", dimensions: Dimensions::Vec3, types: &[DataType::F32] };
/// TANGENT: VEC4 of f32.
pub const TANGENT: Expect = Expect { name: "TANGENT", dimensions: Dimensions::Vec4, types: &[DataType::F32] };
/// TEXCOORD_0: VEC2 of f32, or of normalized u8 or u16.
pub const TEXCOORD: Expect =
    Expect { name: "TEXCOORD_0", dimensions: Dimensions::Vec2, types: &[DataType::F32, DataType::U8, DataType::U16] };
/// Indices: scalars of u8, u16 or u32.
pub const INDICES: Expect =
    Expect { name: "indices", dimensions: Dimensions::Scalar, types: &[DataType::U8, DataType::U16, DataType::U32] };

/// The name glTF gives a component type.
fn type_name(t: DataType) -> &'static str {
    match t {
        DataType::I8 => "i8",
        DataType::U8 => "u8",
        DataType::I16 => "i16",
        DataType::U16 => "u16",
        DataType::U32 => "u32",
        DataType::F32 => "f32",
    }
}

/// The name glTF gives an element shape.
fn dimensions_name(d: Dimensions) -> &'static str {
    match d {
        Dimensions::Scalar => "SCALAR",
        Dimensions::Vec2 => "VEC2",
        Dimensions::Vec3 => "VEC3",
        Dimensions::Vec4 => "VEC4",
        Dimensions::Mat2 => "MAT2",
        Dimensions::Mat3 => "MAT3",
        Dimensions::Mat4 => "MAT4",
    }
}

/// Checks that `accessor` can be read as `expect` from `buffers`, and
/// returns its element count (≥ 1).
pub fn check(accessor: &gltf::Accessor, expect: Expect, buffers: &[Vec<u8>]) -> Result<usize, String> {
    let name = format!("{} accessor {}", expect.name, accessor.index());
    let (t, d) = (accessor.data_type(), accessor.dimensions());
    if d != expect.dimensions || !expect.types.contains(&t) {
        let want: Vec<&str> = expect.types.iter().map(|&t| type_name(t)).collect();
        return Err(format!(
            "{name}: {} of {}, where {} of {} is read",
            dimensions_name(d),
            type_name(t),
            dimensions_name(expect.dimensions),
            want.join(" or ")
        ));
    }
    // The normalized integer types are read as such, plain ones not at all.
    if t != DataType::F32 && expect.name != INDICES.name && !accessor.normalized() {
        return Err(format!("{name}: {} of {} not normalized", dimensions_name(d), type_name(t)));
    }
    let count = accessor.count();
    if count == 0 {
        return Err(format!("{name}: count 0"));
    }
    let element = accessor.size();
    if let Some(view) = accessor.view() {
        range(&view, accessor.offset(), element, count, buffers).map_err(|e| format!("{name}: {e}"))?;
    }
    if let Some(sparse) = accessor.sparse() {
        let n = sparse.count();
        if n == 0 || n > count {
            return Err(format!("{name}: {n} sparse values for {count} elements"));
        }
        let indices = sparse.indices();
        let index_size = indices.index_type().size();
        range(&indices.view(), indices.offset(), index_size, n, buffers)
            .map_err(|e| format!("{name}: sparse indices: {e}"))?;
        let values = sparse.values();
        range(&values.view(), values.offset(), element, n, buffers)
            .map_err(|e| format!("{name}: sparse values: {e}"))?;
    }
    Ok(count)
}

/// Checks `count` elements of `element` bytes from `offset` in `view`, at
/// its stride (or packed): the stride holds an element, and the last
/// element ends inside the view, which ends inside its buffer.
fn range(
    view: &gltf::buffer::View,
    offset: usize,
    element: usize,
    count: usize,
    buffers: &[Vec<u8>],
) -> Result<(), String> {
    let bytes = sources::view_bytes(view, buffers)?;
    let stride = view.stride().unwrap_or(element);
    if stride < element {
        return Err(format!("byteStride {stride} is shorter than its {element}-byte elements"));
    }
    let end = stride.checked_mul(count - 1).and_then(|s| s.checked_add(offset)).and_then(|s| s.checked_add(element));
    match end {
        Some(end) if end <= bytes.len() => Ok(()),
        _ => Err(format!("{count} elements from byte {offset} run past the {}-byte buffer view", bytes.len())),
    }
}
