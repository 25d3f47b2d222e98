//! The PLY header parser: reads the header from the start of a file, however it is cut into
//! blocks.

use std::path::Path;

use nalgebra::Vector3;

use super::{header_err, Element, Encoding, Header, Kind, Property, Scalar};
use crate::bytes::ByteSource;
use crate::error::{snippet, IoError};

/// The longest header read before giving up (real headers are a few hundred bytes).
const MAX_HEADER_BYTES: usize = 16 << 20;

/// Read the header at the start of `src` and move the cursor to the body.
pub(crate) fn read_header(src: &mut ByteSource) -> Result<Header, IoError> {
    let parse = |path: &Path, bytes: &[u8], complete| {
        Ok(parse_header(path, bytes, complete)?.map(|h| {
            let len = h.body;
            (h, len)
        }))
    };
    src.read_header(MAX_HEADER_BYTES, parse)?.ok_or_else(|| {
        header_err(
            src.path(),
            1,
            format!(
                "no end_header in the first {} MiB: not a PLY header",
                MAX_HEADER_BYTES >> 20
            ),
        )
    })
}

/// Parse the header at the start of `bytes`. When `complete` is false, `bytes` is a prefix of
/// the file and `Ok(None)` asks for more of it.
pub(crate) fn parse_header(
    path: &Path,
    bytes: &[u8],
    complete: bool,
) -> Result<Option<Header>, IoError> {
    let mut pos = 0;
    let mut line_no = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut georef = None;
    loop {
        if pos >= bytes.len() {
            if !complete {
                return Ok(None);
            }
            return Err(header_err(
                path,
                line_no,
                "missing end_header: the file ends inside the PLY header",
            ));
        }
        let Some(end) = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map(|p| pos + p)
            .or(complete.then_some(bytes.len()))
        else {
            // A first line that cannot become `ply` is refused without reading on.
            let head = &bytes[..bytes.len().min(4)];
            if line_no == 0 && !b"ply\r".starts_with(head) {
                return Err(header_err(
                    path,
                    1,
                    format!(
                        "bad magic: a PLY file starts with the line 'ply', found '{}'",
                        snippet(head)
                    ),
                ));
            }
            return Ok(None);
        };
        let raw = &bytes[pos..end];
        let line_start = pos;
        pos = end + 1;
        line_no += 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        if line_no == 1 {
            if raw != b"ply" {
                return Err(header_err(
                    path,
                    1,
                    format!(
                        "bad magic: a PLY file starts with the line 'ply', found '{}'",
                        snippet(raw)
                    ),
                ));
            }
            continue;
        }
        let Ok(line) = std::str::from_utf8(raw) else {
            return Err(header_err(
                path,
                line_no,
                format!(
                    "header line is not text (byte {line_start}); missing end_header before binary data?"
                ),
            ));
        };
        let mut tok = line.split_whitespace();
        let Some(key) = tok.next() else { continue };
        match key {
            "format" => {
                let f = tok.next().unwrap_or("");
                encoding = Some(match f {
                    "ascii" => Encoding::Ascii,
                    "binary_little_endian" => Encoding::BinaryLe,
                    "binary_big_endian" => Encoding::BinaryBe,
                    _ => {
                        return Err(header_err(
                            path,
                            line_no,
                            format!(
                                "unknown format line '{line}': expected 'format ascii 1.0', \
                                 'format binary_little_endian 1.0' or 'format binary_big_endian 1.0'"
                            ),
                        ))
                    }
                });
            }
            "comment" | "obj_info" => {
                let rest: Vec<&str> = tok.collect();
                if key == "comment" && rest.first() == Some(&"georef_offset") && rest.len() == 4 {
                    let v: Vec<f64> = rest[1..].iter().filter_map(|s| s.parse().ok()).collect();
                    if v.len() == 3 && v.iter().all(|x| x.is_finite()) {
                        georef = Some(Vector3::new(v[0], v[1], v[2]));
                    }
                }
            }
            "element" => {
                let (Some(name), Some(count)) = (tok.next(), tok.next()) else {
                    return Err(header_err(
                        path,
                        line_no,
                        format!(
                            "malformed element line '{line}': expected 'element <name> <count>'"
                        ),
                    ));
                };
                let Ok(count) = count.parse::<u64>() else {
                    return Err(header_err(
                        path,
                        line_no,
                        format!("element '{name}' count '{count}' is not a non-negative integer"),
                    ));
                };
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            "property" => {
                let Some(el) = elements.last_mut() else {
                    return Err(header_err(
                        path,
                        line_no,
                        "property line before any element line",
                    ));
                };
                let t: Vec<&str> = tok.collect();
                let bad_type = |ty: &str| {
                    header_err(
                        path,
                        line_no,
                        format!(
                            "bad property type '{ty}' (valid: char uchar short ushort int uint \
                             float double, or int8 .. float64)"
                        ),
                    )
                };
                let kind_name = match t.as_slice() {
                    ["list", c, i, name] => {
                        let count = Scalar::from_ply(c).ok_or_else(|| bad_type(c))?;
                        let item = Scalar::from_ply(i).ok_or_else(|| bad_type(i))?;
                        if count.is_float() {
                            return Err(header_err(
                                path,
                                line_no,
                                format!("list count type must be an integer type, found '{c}'"),
                            ));
                        }
                        (Kind::List { count, item }, *name)
                    }
                    [ty, name] if *ty != "list" => (
                        Kind::Scalar(Scalar::from_ply(ty).ok_or_else(|| bad_type(ty))?),
                        *name,
                    ),
                    _ => {
                        return Err(header_err(
                            path,
                            line_no,
                            format!(
                            "malformed property line '{line}': expected 'property <type> <name>' \
                                 or 'property list <count type> <item type> <name>'"
                        ),
                        ))
                    }
                };
                el.props.push(Property {
                    name: kind_name.1.to_string(),
                    kind: kind_name.0,
                });
            }
            "end_header" => {
                let Some(encoding) = encoding else {
                    return Err(header_err(
                        path,
                        line_no,
                        "missing format line before end_header",
                    ));
                };
                return Ok(Some(Header {
                    encoding,
                    elements,
                    body: pos.min(bytes.len()),
                    lines: line_no,
                    georef,
                }));
            }
            other => {
                return Err(header_err(
                    path,
                    line_no,
                    format!(
                        "unknown header keyword '{}' (expected format, comment, obj_info, element, \
                         property or end_header)",
                        snippet(other.as_bytes())
                    ),
                ))
            }
        }
    }
}
