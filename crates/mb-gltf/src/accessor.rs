//! Reading accessors out of the BIN chunk, every offset and count checked against the bytes
//! present before anything is allocated.

use gltf_json as json;
use json::accessor::{ComponentType, Type};
use json::validation::Checked;

use crate::GltfError;

/// An accessor's elements as f32 components (`components` per element), normalised integers
/// mapped to `[0, 1]` / `[-1, 1]` as the spec says.
pub(crate) struct Floats {
    /// `count * components` values.
    pub values: Vec<f32>,
    /// Components per element.
    pub components: usize,
}

fn pointer(index: usize, field: &str) -> String {
    if field.is_empty() {
        format!("/accessors/{index}")
    } else {
        format!("/accessors/{index}/{field}")
    }
}

/// Where an accessor's elements lie in the BIN chunk, checked.
struct Located<'a> {
    bytes: &'a [u8],
    count: usize,
    stride: usize,
    component: ComponentType,
    components: usize,
    normalized: bool,
}

fn component_size(c: ComponentType) -> usize {
    match c {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

fn locate<'a>(root: &json::Root, bin: &'a [u8], index: usize) -> Result<Located<'a>, GltfError> {
    let a = root
        .accessors
        .get(index)
        .ok_or_else(|| GltfError::doc(pointer(index, ""), "no such accessor"))?;
    if a.sparse.is_some() {
        return Err(GltfError::unsupported(
            pointer(index, "sparse"),
            "sparse accessors",
        ));
    }
    let Checked::Valid(json::accessor::GenericComponentType(component)) = a.component_type else {
        return Err(GltfError::doc(
            pointer(index, "componentType"),
            "not a glTF component type",
        ));
    };
    let Checked::Valid(kind) = a.type_ else {
        return Err(GltfError::doc(pointer(index, "type"), "not a glTF type"));
    };
    let components = match kind {
        Type::Scalar => 1,
        Type::Vec2 => 2,
        Type::Vec3 => 3,
        Type::Vec4 => 4,
        Type::Mat2 => 4,
        Type::Mat3 => 9,
        Type::Mat4 => 16,
    };
    let Some(view_index) = a.buffer_view else {
        return Err(GltfError::unsupported(
            pointer(index, "bufferView"),
            "an accessor without a buffer view (all zeros)",
        ));
    };
    let vp = format!("/bufferViews/{}", view_index.value());
    let view = root
        .buffer_views
        .get(view_index.value())
        .ok_or_else(|| GltfError::doc(pointer(index, "bufferView"), "no such buffer view"))?;
    let buffer = view.buffer.value();
    let bp = format!("/buffers/{buffer}");
    let b = root
        .buffers
        .get(buffer)
        .ok_or_else(|| GltfError::doc(format!("{vp}/buffer"), "no such buffer"))?;
    if b.uri.is_some() || buffer != 0 {
        return Err(GltfError::unsupported(
            format!("{bp}/uri"),
            "buffers other than the GLB's BIN chunk (external or data: URIs)",
        ));
    }
    if b.byte_length.0 > bin.len() as u64 {
        return Err(GltfError::doc(
            format!("{bp}/byteLength"),
            format!(
                "{} bytes but the BIN chunk has {}",
                b.byte_length.0,
                bin.len()
            ),
        ));
    }
    let view_start = view.byte_offset.map_or(0, |o| o.0);
    let view_end = view_start.checked_add(view.byte_length.0);
    if view_end.is_none_or(|e| e > b.byte_length.0) {
        return Err(GltfError::doc(
            format!("{vp}/byteLength"),
            format!(
                "the view (offset {view_start}, {} bytes) passes the end of the buffer ({} bytes)",
                view.byte_length.0, b.byte_length.0
            ),
        ));
    }
    let view_bytes = &bin[view_start as usize..view_start as usize + view.byte_length.0 as usize];
    let elem = component_size(component) * components;
    let stride = view.byte_stride.map_or(elem, |s| s.0);
    if stride < elem {
        return Err(GltfError::doc(
            format!("{vp}/byteStride"),
            format!("stride {stride} is smaller than an element ({elem} bytes)"),
        ));
    }
    let count = a.count.0;
    let offset = a.byte_offset.map_or(0, |o| o.0);
    // The last element must end inside the view; checked in u128 so no product overflows.
    let needed = if count == 0 {
        0
    } else {
        u128::from(offset) + u128::from(stride as u64) * u128::from(count - 1) + elem as u128
    };
    if needed > view_bytes.len() as u128 {
        return Err(GltfError::doc(
            pointer(index, "count"),
            format!(
                "{count} elements of {elem} bytes (stride {stride}, offset {offset}) need {needed} \
                 bytes but buffer view {} has {}",
                view_index.value(),
                view_bytes.len()
            ),
        ));
    }
    Ok(Located {
        bytes: &view_bytes[offset as usize..],
        count: count as usize,
        stride,
        component,
        components,
        normalized: a.normalized,
    })
}

/// Read accessor `index` as floats; `allowed` lists the element types accepted.
pub(crate) fn read_floats(
    root: &json::Root,
    bin: &[u8],
    index: usize,
    allowed: &[usize],
) -> Result<Floats, GltfError> {
    let l = locate(root, bin, index)?;
    if !allowed.contains(&l.components) {
        return Err(GltfError::doc(
            pointer(index, "type"),
            format!(
                "{} components an element, expected {}",
                l.components,
                allowed
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(" or ")
            ),
        ));
    }
    let size = component_size(l.component);
    let mut values = Vec::with_capacity(l.count * l.components);
    for e in 0..l.count {
        let base = e * l.stride;
        for k in 0..l.components {
            let b = &l.bytes[base + k * size..base + (k + 1) * size];
            values.push(decode(b, l.component, l.normalized));
        }
    }
    Ok(Floats {
        values,
        components: l.components,
    })
}

fn decode(b: &[u8], c: ComponentType, normalized: bool) -> f32 {
    match c {
        ComponentType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        ComponentType::U8 => {
            let v = f32::from(b[0]);
            if normalized {
                v / 255.0
            } else {
                v
            }
        }
        ComponentType::I8 => {
            let v = f32::from(b[0] as i8);
            if normalized {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
        ComponentType::U16 => {
            let v = f32::from(u16::from_le_bytes([b[0], b[1]]));
            if normalized {
                v / 65535.0
            } else {
                v
            }
        }
        ComponentType::I16 => {
            let v = f32::from(i16::from_le_bytes([b[0], b[1]]));
            if normalized {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        ComponentType::U32 => {
            let v = u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32;
            if normalized {
                v / u32::MAX as f32
            } else {
                v
            }
        }
    }
}

/// Read an index accessor (unsigned byte, short or int scalars).
pub(crate) fn read_indices(
    root: &json::Root,
    bin: &[u8],
    index: usize,
) -> Result<Vec<u32>, GltfError> {
    let l = locate(root, bin, index)?;
    if l.components != 1 {
        return Err(GltfError::doc(
            pointer(index, "type"),
            "indices must be SCALAR",
        ));
    }
    let size = component_size(l.component);
    let read: fn(&[u8]) -> u32 = match l.component {
        ComponentType::U8 => |b| u32::from(b[0]),
        ComponentType::U16 => |b| u32::from(u16::from_le_bytes([b[0], b[1]])),
        ComponentType::U32 => |b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        _ => {
            return Err(GltfError::doc(
                pointer(index, "componentType"),
                "indices must be unsigned byte, short or int",
            ))
        }
    };
    Ok((0..l.count)
        .map(|e| read(&l.bytes[e * l.stride..e * l.stride + size]))
        .collect())
}
