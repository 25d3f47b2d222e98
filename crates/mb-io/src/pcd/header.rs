//! The PCD header: fields, sizes, types, counts, organised width × height, `VIEWPOINT` as the
//! sensor pose, and which fields feed which attribute.

use std::path::Path;

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};

use crate::bytes::scalar::Scalar;
use crate::bytes::ByteSource;
use crate::error::{snippet, IoError};

/// Body encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Data {
    Ascii,
    Binary,
    Compressed,
}

impl Data {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Data::Ascii => "ascii",
            Data::Binary => "binary",
            Data::Compressed => "binary_compressed",
        }
    }
}

/// One field of a record.
#[derive(Debug, Clone)]
pub(crate) struct Field {
    pub name: String,
    pub ty: Scalar,
    pub count: usize,
}

/// What a field feeds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slot {
    X,
    Y,
    Z,
    Intensity,
    Temperature,
    /// Packed `rgb`/`rgba` (float or uint bits: 0x00RRGGBB).
    Rgb,
    Nx,
    Ny,
    Nz,
}

fn slot(name: &str) -> Option<Slot> {
    Some(match name {
        "x" => Slot::X,
        "y" => Slot::Y,
        "z" => Slot::Z,
        "intensity" | "reflectance" => Slot::Intensity,
        "temperature" => Slot::Temperature,
        "rgb" | "rgba" => Slot::Rgb,
        "normal_x" | "nx" => Slot::Nx,
        "normal_y" | "ny" => Slot::Ny,
        "normal_z" | "nz" => Slot::Nz,
        _ => return None,
    })
}

/// A parsed header.
#[derive(Debug, Clone)]
pub(crate) struct PcdHeader {
    pub data: Data,
    pub fields: Vec<Field>,
    /// The FIELDS names (for layout messages).
    pub names: Vec<String>,
    /// The fields kept: (field index, slot, byte offset in a row-major record).
    pub wanted: Vec<(usize, Slot, usize)>,
    /// Bytes per row-major record.
    pub point_size: usize,
    pub npoints: u64,
    pub width: u64,
    pub height: u64,
    pub viewpoint: Option<Isometry3<f64>>,
    /// 1-based line number of the DATA line.
    pub data_line: usize,
    /// Byte offset of the body.
    pub body_start: usize,
}

fn herr(path: &Path, line: usize, message: impl Into<String>) -> IoError {
    IoError::Header {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// The longest header read before giving up.
const MAX_HEADER_BYTES: usize = 16 << 20;

/// Read the header at the start of `src` and move the cursor to the body.
pub(crate) fn read_header(src: &mut ByteSource) -> Result<PcdHeader, IoError> {
    let parse = |path: &Path, bytes: &[u8], complete| {
        Ok(parse_header(path, bytes, complete)?.map(|h| {
            let len = h.body_start;
            (h, len)
        }))
    };
    src.read_header(MAX_HEADER_BYTES, parse)?.ok_or_else(|| {
        herr(
            src.path(),
            1,
            format!(
                "no DATA line in the first {} MiB: not a PCD header",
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
) -> Result<Option<PcdHeader>, IoError> {
    let mut pos = 0;
    let mut line_no = 0;
    let mut names: Option<(usize, Vec<String>)> = None;
    let mut sizes: Option<(usize, Vec<String>)> = None;
    let mut types: Option<(usize, Vec<String>)> = None;
    let mut counts: Option<(usize, Vec<String>)> = None;
    let (mut width, mut height, mut points) = (None, None, None);
    let mut viewpoint = None;
    let data;
    loop {
        if pos >= bytes.len() && !complete {
            return Ok(None);
        }
        if pos >= bytes.len() {
            return Err(herr(
                path,
                line_no.max(1),
                "missing DATA line: the file ends inside the PCD header (expected 'DATA ascii', \
                 'DATA binary' or 'DATA binary_compressed')",
            ));
        }
        let Some(end) = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map(|p| pos + p)
            .or(complete.then_some(bytes.len()))
        else {
            return Ok(None);
        };
        let raw = &bytes[pos..end];
        pos = end + 1;
        line_no += 1;
        let Ok(line) = std::str::from_utf8(raw) else {
            return Err(herr(
                path,
                line_no,
                "header line is not text: not a PCD file, or the DATA line is missing",
            ));
        };
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut tok = line.split_whitespace();
        let key = tok.next().unwrap_or("").to_ascii_uppercase();
        let rest: Vec<String> = tok.map(str::to_string).collect();
        let int = |v: &[String], what: &str| -> Result<u64, IoError> {
            v.first()
                .and_then(|s| s.parse::<u64>().ok())
                .ok_or_else(|| {
                    herr(
                        path,
                        line_no,
                        format!(
                            "{what} needs one non-negative integer, found '{}'",
                            v.join(" ")
                        ),
                    )
                })
        };
        match key.as_str() {
            "VERSION" => {}
            "FIELDS" | "COLUMNS" => names = Some((line_no, rest)),
            "SIZE" => sizes = Some((line_no, rest)),
            "TYPE" => types = Some((line_no, rest)),
            "COUNT" => counts = Some((line_no, rest)),
            "WIDTH" => width = Some(int(&rest, "WIDTH")?),
            "HEIGHT" => height = Some(int(&rest, "HEIGHT")?),
            "POINTS" => points = Some(int(&rest, "POINTS")?),
            "VIEWPOINT" => {
                let v: Vec<f64> = rest.iter().filter_map(|s| s.parse().ok()).collect();
                if v.len() != 7 || rest.len() != 7 || !v.iter().all(|x| x.is_finite()) {
                    return Err(herr(
                        path,
                        line_no,
                        "VIEWPOINT needs 7 numbers: tx ty tz qw qx qy qz",
                    ));
                }
                let q = Quaternion::new(v[3], v[4], v[5], v[6]);
                if q.norm() < 1e-9 {
                    return Err(herr(path, line_no, "VIEWPOINT quaternion is zero"));
                }
                viewpoint = Some(Isometry3::from_parts(
                    Translation3::new(v[0], v[1], v[2]),
                    UnitQuaternion::from_quaternion(q),
                ));
            }
            "DATA" => {
                data = match rest.first().map(String::as_str) {
                    Some("ascii") => Data::Ascii,
                    Some("binary") => Data::Binary,
                    Some("binary_compressed") => Data::Compressed,
                    other => {
                        return Err(herr(
                            path,
                            line_no,
                            format!(
                            "unknown DATA kind '{}' (expected ascii, binary or binary_compressed)",
                            other.unwrap_or("")
                        ),
                        ))
                    }
                };
                break;
            }
            _ => {
                return Err(herr(
                    path,
                    line_no,
                    format!(
                        "unknown PCD header line '{}' (expected VERSION, FIELDS, SIZE, TYPE, \
                         COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA)",
                        snippet(line.as_bytes())
                    ),
                ))
            }
        }
    }
    let data_line = line_no;
    let body_start = pos.min(bytes.len());
    let Some((_, names)) = names else {
        return Err(herr(path, data_line, "missing FIELDS line before DATA"));
    };
    let nfields = names.len();
    let Some((sl, sizes)) = sizes else {
        return Err(herr(path, data_line, "missing SIZE line before DATA"));
    };
    let Some((tl, types)) = types else {
        return Err(herr(path, data_line, "missing TYPE line before DATA"));
    };
    for (l, v, what) in [(sl, &sizes, "SIZE"), (tl, &types, "TYPE")] {
        if v.len() != nfields {
            return Err(herr(
                path,
                l,
                format!("{what} has {} entries but FIELDS has {nfields}", v.len()),
            ));
        }
    }
    let counts: Vec<usize> = match counts {
        None => vec![1; nfields],
        Some((l, c)) => {
            if c.len() != nfields {
                return Err(herr(
                    path,
                    l,
                    format!("COUNT has {} entries but FIELDS has {nfields}", c.len()),
                ));
            }
            let mut out = Vec::with_capacity(nfields);
            for s in &c {
                match s.parse::<usize>() {
                    Ok(n) if (1..=1 << 20).contains(&n) => out.push(n),
                    _ => return Err(herr(path, l, format!("bad COUNT entry '{s}'"))),
                }
            }
            out
        }
    };
    let mut fields = Vec::with_capacity(nfields);
    for k in 0..nfields {
        let ty = match (types[k].as_str(), sizes[k].as_str()) {
            ("F", "4") => Scalar::F32,
            ("F", "8") => Scalar::F64,
            ("I", "1") => Scalar::I8,
            ("I", "2") => Scalar::I16,
            ("I", "4") => Scalar::I32,
            ("I", "8") => Scalar::I64,
            ("U", "1") => Scalar::U8,
            ("U", "2") => Scalar::U16,
            ("U", "4") => Scalar::U32,
            ("U", "8") => Scalar::U64,
            (t, s) => {
                return Err(herr(
                    path,
                    tl,
                    format!(
                        "field '{}' has TYPE {t} SIZE {s}; valid: F 4/8, I 1/2/4/8, U 1/2/4/8",
                        names[k]
                    ),
                ))
            }
        };
        fields.push(Field {
            name: names[k].clone(),
            ty,
            count: counts[k],
        });
    }
    let width = width.unwrap_or(points.unwrap_or(0));
    let height = height.unwrap_or(1);
    let wh = u128::from(width) * u128::from(height);
    let npoints = points.unwrap_or(u64::try_from(wh).unwrap_or(u64::MAX));
    if u128::from(npoints) != wh {
        return Err(herr(
            path,
            data_line,
            format!("POINTS {npoints} differs from WIDTH x HEIGHT = {width} x {height}"),
        ));
    }
    // Which fields we keep, at which byte offset of a row-major record.
    let mut wanted: Vec<(usize, Slot, usize)> = Vec::new(); // (field, slot, offset)
    let mut off = 0;
    for (k, f) in fields.iter().enumerate() {
        if let Some(s) = slot(&f.name) {
            if !wanted.iter().any(|w| w.1 == s) {
                wanted.push((k, s, off));
            }
        }
        off += f.ty.size() * f.count;
    }
    let point_size = off;
    for (axis, s) in [("x", Slot::X), ("y", Slot::Y), ("z", Slot::Z)] {
        if !wanted.iter().any(|w| w.1 == s) {
            return Err(herr(
                path,
                data_line,
                format!("FIELDS has no '{axis}' field"),
            ));
        }
    }
    Ok(Some(PcdHeader {
        data,
        fields,
        names,
        wanted,
        point_size,
        npoints,
        width,
        height,
        viewpoint,
        data_line,
        body_start,
    }))
}
