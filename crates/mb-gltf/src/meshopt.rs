//! `EXT_meshopt_compression` (Khronos glTF extension registry): every buffer view of a GLB
//! coded by meshoptimizer's lossless codecs (the `meshopt` crate) — vertex streams by the
//! vertex codec (`ATTRIBUTES`, codec version 0, the version the extension specifies) and the
//! triangle list by the index-sequence codec (`INDICES`, which keeps every triangle's corners
//! in their order; the triangle codec, `TRIANGLES`, may rotate them: on the 3DTK sample's
//! meshes it was 8 % smaller for voxel planes and 6 % larger for marching cubes and greedy
//! projection). The coded views lie in the GLB's BIN
//! chunk; each view names a fallback buffer without data (`fallback: true`), laid out as
//! the plain GLB's BIN, so the document is the plain one plus the extension. Readers that
//! lack the extension refuse the file (it is listed in `extensionsRequired`); three.js reads
//! it with its `MeshoptDecoder`.
//!
//! [`compress`] turns a plain document and BIN into the compressed ones; [`decompress`] does
//! the reverse for any GLB using the extension (filters other than `NONE` are refused), so
//! the rest of the reader sees a plain GLB. Decoded sizes are checked against the coded
//! bytes before anything is allocated ([`MAX_DECODED_RATIO`]).

use serde_json::{json, Map, Value};

use crate::GltfError;

/// The extension's name.
pub(crate) const EXTENSION: &str = "EXT_meshopt_compression";

/// `bufferView.target` of index data.
const ELEMENT_ARRAY_BUFFER: u64 = 34963;

/// A decoded view may hold at most this many times its coded bytes (plus 4 KiB). The vertex
/// codec spends at least 2 header bits on 16 bytes of a byte lane (64×) and the index codecs
/// at least a byte on a triangle (12×) or an index (4×), so a view past this ratio is not a
/// meshoptimizer stream, and a small hostile file cannot make the reader allocate gigabytes.
pub(crate) const MAX_DECODED_RATIO: u64 = 128;

/// One vertex of `S` bytes, the unit the vertex codec works in.
#[derive(Clone, Copy)]
#[repr(transparent)]
struct Element<const S: usize>([u8; S]);

impl<const S: usize> Default for Element<S> {
    fn default() -> Self {
        Element([0; S])
    }
}

fn encode_vertices<const S: usize>(data: &[u8]) -> Result<Vec<u8>, GltfError> {
    let elements: Vec<Element<S>> = data
        .chunks_exact(S)
        .map(|c| {
            let mut e = Element([0; S]);
            e.0.copy_from_slice(c);
            e
        })
        .collect();
    meshopt::encode_vertex_buffer_level(&elements, 2, Some(0))
        .map_err(|e| GltfError::doc("/bufferViews", format!("meshopt vertex codec: {e}")))
}

fn decode_vertices<const S: usize>(coded: &[u8], count: usize) -> Option<Vec<u8>> {
    let elements: Vec<Element<S>> = meshopt::decode_vertex_buffer(coded, count).ok()?;
    Some(elements.iter().flat_map(|e| e.0).collect())
}

/// `ATTRIBUTES` strides this reader decodes (the extension allows multiples of 4 to 256;
/// glTF vertex attributes of every type fit in 64 bytes).
macro_rules! by_stride {
    ($stride:expr, $f:ident, $($args:expr),*) => {
        match $stride {
            4 => Some($f::<4>($($args),*)),
            8 => Some($f::<8>($($args),*)),
            12 => Some($f::<12>($($args),*)),
            16 => Some($f::<16>($($args),*)),
            20 => Some($f::<20>($($args),*)),
            24 => Some($f::<24>($($args),*)),
            28 => Some($f::<28>($($args),*)),
            32 => Some($f::<32>($($args),*)),
            36 => Some($f::<36>($($args),*)),
            40 => Some($f::<40>($($args),*)),
            44 => Some($f::<44>($($args),*)),
            48 => Some($f::<48>($($args),*)),
            52 => Some($f::<52>($($args),*)),
            56 => Some($f::<56>($($args),*)),
            60 => Some($f::<60>($($args),*)),
            64 => Some($f::<64>($($args),*)),
            _ => None,
        }
    };
}

fn u64_at(v: &Value, key: &str) -> Option<u64> {
    v.get(key).and_then(Value::as_u64)
}

/// Bytes of one element of accessor `a` (`None` when its types are not glTF's).
fn element_size(a: &Value) -> Option<u64> {
    let component = match u64_at(a, "componentType")? {
        5120 | 5121 => 1,
        5122 | 5123 => 2,
        5125 | 5126 => 4,
        _ => return None,
    };
    let components = match a.get("type")?.as_str()? {
        "SCALAR" => 1,
        "VEC2" => 2,
        "VEC3" => 3,
        "VEC4" | "MAT2" => 4,
        "MAT3" => 9,
        "MAT4" => 16,
        _ => return None,
    };
    Some(component * components)
}

/// The compressed form of a plain GLB written here (`doc` and `bin`, every view in buffer 0):
/// `doc` gains the extension, every view is coded into the returned BIN.
///
/// # Errors
/// [`GltfError::Document`] if a view's stride is not one the codec takes (never for the
/// documents this crate writes).
pub(crate) fn compress(doc: &mut Value, bin: &[u8]) -> Result<Vec<u8>, GltfError> {
    let mut element = Vec::new();
    if let Some(accessors) = doc.get("accessors").and_then(Value::as_array) {
        for a in accessors {
            if let (Some(view), Some(size)) = (u64_at(a, "bufferView"), element_size(a)) {
                element.push((view as usize, size));
            }
        }
    }
    let Some(views) = doc.get_mut("bufferViews").and_then(Value::as_array_mut) else {
        return Ok(bin.to_vec());
    };
    let mut out = Vec::new();
    for (i, view) in views.iter_mut().enumerate() {
        let start = u64_at(view, "byteOffset").unwrap_or(0) as usize;
        let len = u64_at(view, "byteLength").unwrap_or(0) as usize;
        let data = bin
            .get(start..start + len)
            .ok_or_else(|| GltfError::doc(format!("/bufferViews/{i}"), "past the BIN chunk"))?;
        let (mode, stride, coded) = if u64_at(view, "target") == Some(ELEMENT_ARRAY_BUFFER) {
            let indices: Vec<u32> = data
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect();
            let vertices = indices.iter().max().map_or(0, |m| *m as usize + 1);
            let coded = meshopt::encode_index_sequence(&indices, vertices).map_err(|e| {
                GltfError::doc(
                    format!("/bufferViews/{i}"),
                    format!("meshopt index codec: {e}"),
                )
            })?;
            ("INDICES", 4, coded)
        } else {
            let stride = u64_at(view, "byteStride")
                .or_else(|| element.iter().find(|(v, _)| *v == i).map(|(_, s)| *s))
                .unwrap_or(4) as usize;
            let coded = by_stride!(stride, encode_vertices, data).ok_or_else(|| {
                GltfError::doc(
                    format!("/bufferViews/{i}/byteStride"),
                    format!("stride {stride}: the vertex codec takes multiples of 4 up to 64"),
                )
            })??;
            ("ATTRIBUTES", stride, coded)
        };
        let ext = json!({
            "buffer": 0,
            "byteOffset": out.len(),
            "byteLength": coded.len(),
            "byteStride": stride,
            "count": len / stride,
            "mode": mode,
        });
        out.extend_from_slice(&coded);
        out.resize(out.len().div_ceil(4) * 4, 0);
        if let Value::Object(v) = view {
            v.insert("buffer".into(), json!(1));
            if mode == "ATTRIBUTES" {
                v.insert("byteStride".into(), json!(stride));
            }
            v.insert("extensions".into(), json!({ EXTENSION: ext }));
        }
    }
    if let Some(Value::Object(b)) = doc.pointer_mut("/buffers/0") {
        b.insert("byteLength".into(), json!(out.len()));
    }
    if let Some(Value::Array(buffers)) = doc.get_mut("buffers") {
        buffers.push(json!({
            "byteLength": bin.len(),
            "extensions": { EXTENSION: { "fallback": true } },
        }));
    }
    if let Value::Object(root) = doc {
        for key in ["extensionsUsed", "extensionsRequired"] {
            let list = root.entry(key).or_insert_with(|| json!([]));
            if let Value::Array(list) = list {
                list.push(json!(EXTENSION));
            }
        }
    }
    Ok(out)
}

/// The extension's object of view `v`, if the view is coded.
fn coded_view(v: &Value) -> Option<&Map<String, Value>> {
    v.get("extensions")?.get(EXTENSION)?.as_object()
}

/// The plain form of a GLB that uses the extension: `doc` loses it (every view plain, in one
/// buffer, the returned BIN); `None` when no view is coded (the GLB is already plain).
///
/// # Errors
/// A [`GltfError::Document`] naming the field (JSON pointer) when a coded view's fields are
/// missing, out of range or inconsistent, or its stream does not decode;
/// [`GltfError::Unsupported`] for filters and strides this reader does not decode.
pub(crate) fn decompress(doc: &mut Value, bin: &[u8]) -> Result<Option<Vec<u8>>, GltfError> {
    let Some(views) = doc.get("bufferViews").and_then(Value::as_array) else {
        return Ok(None);
    };
    if !views.iter().any(|v| coded_view(v).is_some()) {
        return Ok(None);
    }
    let mut plain = Vec::new();
    let mut placed = Vec::with_capacity(views.len());
    for (i, view) in views.iter().enumerate() {
        let vp = format!("/bufferViews/{i}");
        let length = u64_at(view, "byteLength")
            .ok_or_else(|| GltfError::doc(format!("{vp}/byteLength"), "missing"))?;
        let bytes = match coded_view(view) {
            Some(ext) => decode_view(ext, &vp, length, bin)?,
            None => {
                if u64_at(view, "buffer") != Some(0) {
                    return Err(GltfError::unsupported(
                        format!("{vp}/buffer"),
                        "a plain view outside the GLB's BIN chunk",
                    ));
                }
                let start = u64_at(view, "byteOffset").unwrap_or(0);
                let end = start.checked_add(length).filter(|e| *e <= bin.len() as u64);
                let Some(end) = end else {
                    return Err(GltfError::doc(
                        format!("{vp}/byteLength"),
                        format!("passes the {}-byte BIN chunk", bin.len()),
                    ));
                };
                bin[start as usize..end as usize].to_vec()
            }
        };
        placed.push(plain.len());
        plain.extend_from_slice(&bytes);
        plain.resize(plain.len().div_ceil(4) * 4, 0);
    }
    if let Some(Value::Array(views)) = doc.get_mut("bufferViews") {
        for (view, offset) in views.iter_mut().zip(placed) {
            if let Value::Object(v) = view {
                v.insert("buffer".into(), json!(0));
                v.insert("byteOffset".into(), json!(offset));
                if let Some(Value::Object(e)) = v.get_mut("extensions") {
                    e.remove(EXTENSION);
                }
            }
        }
    }
    if let Value::Object(root) = doc {
        root.insert("buffers".into(), json!([{ "byteLength": plain.len() }]));
        for key in ["extensionsUsed", "extensionsRequired"] {
            if let Some(Value::Array(list)) = root.get_mut(key) {
                list.retain(|e| e.as_str() != Some(EXTENSION));
            }
        }
    }
    Ok(Some(plain))
}

/// The decoded bytes of the coded view `ext` (at JSON pointer `vp`, `length` bytes long).
fn decode_view(
    ext: &Map<String, Value>,
    vp: &str,
    length: u64,
    bin: &[u8],
) -> Result<Vec<u8>, GltfError> {
    let ep = format!("{vp}/extensions/{EXTENSION}");
    let field = |key: &str| {
        ext.get(key)
            .and_then(Value::as_u64)
            .ok_or_else(|| GltfError::doc(format!("{ep}/{key}"), "missing or not a count"))
    };
    if field("buffer")? != 0 {
        return Err(GltfError::unsupported(
            format!("{ep}/buffer"),
            "coded data outside the GLB's BIN chunk",
        ));
    }
    let (start, coded_len) = (
        ext.get("byteOffset").and_then(Value::as_u64).unwrap_or(0),
        field("byteLength")?,
    );
    let end = start
        .checked_add(coded_len)
        .filter(|e| *e <= bin.len() as u64);
    let Some(end) = end else {
        return Err(GltfError::doc(
            format!("{ep}/byteLength"),
            format!(
                "offset {start} and {coded_len} bytes pass the {}-byte BIN chunk",
                bin.len()
            ),
        ));
    };
    let coded = &bin[start as usize..end as usize];
    let (stride, count) = (field("byteStride")?, field("count")?);
    let decoded = u128::from(stride) * u128::from(count);
    // The view holds the decoded elements, padded at most to 4 bytes.
    if decoded > u128::from(length) || u128::from(length) > decoded.div_ceil(4) * 4 {
        return Err(GltfError::doc(
            format!("{ep}/count"),
            format!("{count} elements of {stride} bytes do not fill the view's {length} bytes"),
        ));
    }
    if decoded > u128::from(MAX_DECODED_RATIO * coded_len + 4096) {
        return Err(GltfError::doc(
            format!("{ep}/count"),
            format!(
                "{decoded} decoded bytes from {coded_len} coded: more than the codecs' \
                 {MAX_DECODED_RATIO}x"
            ),
        ));
    }
    match ext.get("filter").and_then(Value::as_str) {
        None | Some("NONE") => {}
        Some(other) => {
            return Err(GltfError::unsupported(
                format!("{ep}/filter"),
                format!("the {other} filter"),
            ))
        }
    }
    let (count, stride) = (count as usize, stride as usize);
    let bad =
        |what: &str| GltfError::doc(format!("{ep}/mode"), format!("the {what} does not decode"));
    let mut out = match ext.get("mode").and_then(Value::as_str) {
        Some("ATTRIBUTES") => by_stride!(stride, decode_vertices, coded, count)
            .ok_or_else(|| {
                GltfError::unsupported(
                    format!("{ep}/byteStride"),
                    format!("stride {stride} (this reader decodes multiples of 4 up to 64)"),
                )
            })?
            .ok_or_else(|| bad("vertex stream"))?,
        Some(mode @ ("TRIANGLES" | "INDICES")) => {
            if count % 3 != 0 && mode == "TRIANGLES" {
                return Err(GltfError::doc(
                    format!("{ep}/count"),
                    format!("{count} indices are not whole triangles"),
                ));
            }
            let triangles = mode == "TRIANGLES";
            let decoded = match stride {
                2 => decode_indices::<u16>(coded, count, triangles),
                4 => decode_indices::<u32>(coded, count, triangles),
                _ => {
                    return Err(GltfError::doc(
                        format!("{ep}/byteStride"),
                        format!("{stride}: indices are 2 or 4 bytes"),
                    ))
                }
            };
            decoded.ok_or_else(|| bad("index stream"))?
        }
        _ => {
            return Err(GltfError::doc(
                format!("{ep}/mode"),
                "not ATTRIBUTES, TRIANGLES or INDICES",
            ))
        }
    };
    out.resize(length as usize, 0);
    Ok(out)
}

/// `count` indices of type `T` decoded by the triangle codec (`triangles`) or the
/// index-sequence codec, as little-endian bytes; `None` when the stream does not decode.
fn decode_indices<T: meshopt::encoding::IndexType + Into<u32>>(
    coded: &[u8],
    count: usize,
    triangles: bool,
) -> Option<Vec<u8>> {
    let v: Vec<T> = if triangles {
        meshopt::decode_index_buffer(coded, count)
    } else {
        meshopt::decode_index_sequence(coded, count)
    }
    .ok()?;
    let width = std::mem::size_of::<T>();
    let mut out = Vec::with_capacity(v.len() * width);
    for x in v {
        out.extend_from_slice(&x.into().to_le_bytes()[..width]);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A triangle with its smallest corner first (the triangle codec may rotate corners).
    fn canonical(t: &[u32]) -> [u32; 3] {
        let r = (0..3).min_by_key(|&i| t[i]).unwrap_or(0);
        [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
    }

    #[test]
    fn index_streams_of_both_codecs_and_widths_decode() {
        let triangles: Vec<u32> = (0..300u32)
            .flat_map(|i| [i, i + 1 + i % 3, i + 2 + i % 5])
            .collect();
        let vertices = 310;
        for (mode, stride) in [
            ("TRIANGLES", 2u64),
            ("TRIANGLES", 4),
            ("INDICES", 2),
            ("INDICES", 4),
        ] {
            let coded = match (mode, stride) {
                ("TRIANGLES", _) => meshopt::encode_index_buffer(&triangles, vertices),
                _ => meshopt::encode_index_sequence(&triangles, vertices),
            }
            .unwrap();
            let mut bin = coded.clone();
            bin.resize(bin.len().div_ceil(4) * 4, 0);
            let ext = json!({
                "buffer": 0, "byteOffset": 0, "byteLength": coded.len(),
                "byteStride": stride, "count": triangles.len(), "mode": mode,
            });
            let length = stride * triangles.len() as u64;
            let out =
                decode_view(ext.as_object().unwrap(), "/bufferViews/0", length, &bin).unwrap();
            let back: Vec<u32> = match stride {
                2 => out
                    .chunks_exact(2)
                    .map(|c| u32::from(u16::from_le_bytes([c[0], c[1]])))
                    .collect(),
                _ => out
                    .chunks_exact(4)
                    .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            };
            if mode == "INDICES" {
                assert_eq!(back, triangles, "{mode} {stride}");
            } else {
                let a: Vec<_> = triangles.chunks(3).map(canonical).collect();
                let b: Vec<_> = back.chunks(3).map(canonical).collect();
                assert_eq!(
                    a, b,
                    "{mode} {stride}: the same triangles, in order, same winding"
                );
            }
        }
    }
}
