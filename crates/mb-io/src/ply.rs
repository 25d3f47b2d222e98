//! Stanford PLY: a streaming header parser, cloud and mesh readers over the file's bytes, and
//! writers. See the crate doc for why this is written here rather than taken from `ply-rs-bw`.

use std::io::Write;
use std::path::Path;

use mb_core::{FaceScalar, PointCloud, Rgb, TriangleMesh};
use nalgebra::{Point3, Vector3};

use crate::error::{snippet, IoError};
use crate::num::parse_f64;
use crate::table::{self, Target};

/// Body encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Encoding {
    Ascii,
    BinaryLe,
    BinaryBe,
}

impl Encoding {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Encoding::Ascii => "ascii",
            Encoding::BinaryLe => "binary_little_endian",
            Encoding::BinaryBe => "binary_big_endian",
        }
    }
}

/// A scalar type (PLY names, plus the 64-bit integers PCD uses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    F32,
    F64,
}

impl Scalar {
    pub(crate) fn from_ply(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    pub(crate) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::I64 | Scalar::U64 | Scalar::F64 => 8,
        }
    }

    pub(crate) fn is_float(self) -> bool {
        matches!(self, Scalar::F32 | Scalar::F64)
    }
}

/// Read a scalar at `off`. The caller guarantees `off + ty.size() <= b.len()`.
#[inline(always)]
pub(crate) fn read_scalar(b: &[u8], off: usize, ty: Scalar, be: bool) -> f64 {
    macro_rules! rd {
        ($t:ty, $n:expr) => {{
            let mut a = [0u8; $n];
            a.copy_from_slice(&b[off..off + $n]);
            if be {
                <$t>::from_be_bytes(a)
            } else {
                <$t>::from_le_bytes(a)
            }
        }};
    }
    match ty {
        Scalar::I8 => f64::from(b[off] as i8),
        Scalar::U8 => f64::from(b[off]),
        Scalar::I16 => f64::from(rd!(i16, 2)),
        Scalar::U16 => f64::from(rd!(u16, 2)),
        Scalar::I32 => f64::from(rd!(i32, 4)),
        Scalar::U32 => f64::from(rd!(u32, 4)),
        Scalar::I64 => rd!(i64, 8) as f64,
        Scalar::U64 => rd!(u64, 8) as f64,
        Scalar::F32 => f64::from(rd!(f32, 4)),
        Scalar::F64 => rd!(f64, 8),
    }
}

/// A property's kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

/// A property.
#[derive(Debug, Clone)]
pub(crate) struct Property {
    pub name: String,
    pub kind: Kind,
}

/// An element.
#[derive(Debug, Clone)]
pub(crate) struct Element {
    pub name: String,
    pub count: u64,
    pub props: Vec<Property>,
}

impl Element {
    /// Record size when all properties are scalars.
    fn fixed_size(&self) -> Option<usize> {
        self.props
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => Some(s.size()),
                Kind::List { .. } => None,
            })
            .sum()
    }

    /// The fewest bytes one record can take (lists empty).
    fn min_size(&self) -> usize {
        self.props
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size(),
                Kind::List { count, .. } => count.size(),
            })
            .sum()
    }
}

/// A parsed header.
#[derive(Debug, Clone)]
pub(crate) struct Header {
    pub encoding: Encoding,
    pub elements: Vec<Element>,
    /// Byte offset of the body.
    pub body: usize,
    /// Number of header lines (the body's first line is `lines + 1`).
    pub lines: usize,
    /// `comment georef_offset X Y Z`.
    pub georef: Option<Vector3<f64>>,
}

fn header_err(path: &Path, line: usize, message: impl Into<String>) -> IoError {
    IoError::Header {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// Parse the header.
pub(crate) fn parse_header(path: &Path, bytes: &[u8]) -> Result<Header, IoError> {
    let mut pos = 0;
    let mut line_no = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut georef = None;
    loop {
        if pos >= bytes.len() {
            return Err(header_err(
                path,
                line_no,
                "missing end_header: the file ends inside the PLY header",
            ));
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| pos + p);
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
                return Ok(Header {
                    encoding,
                    elements,
                    body: pos.min(bytes.len()),
                    lines: line_no,
                    georef,
                });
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

/// A cursor over the body.
pub(crate) struct Body<'a> {
    path: &'a Path,
    bytes: &'a [u8],
    pos: usize,
    line: usize,
    enc: Encoding,
}

/// Where one wanted scalar lives.
#[derive(Clone, Copy)]
struct Want {
    prop: usize,
    target: Target,
    scale: f64,
}

impl<'a> Body<'a> {
    fn new(path: &'a Path, bytes: &'a [u8], h: &Header) -> Self {
        Body {
            path,
            bytes,
            pos: h.body,
            line: h.lines + 1,
            enc: h.encoding,
        }
    }

    fn remaining(&self) -> u64 {
        (self.bytes.len() - self.pos.min(self.bytes.len())) as u64
    }

    /// Refuse an element whose count cannot fit in the rest of the file (before allocating).
    fn check_claim(&self, el: &Element, what: &str) -> Result<(), IoError> {
        let per = match self.enc {
            // Every ascii value takes at least one character and one separator.
            Encoding::Ascii => 2 * el.props.len().max(1) as u64,
            _ => el.min_size().max(1) as u64,
        };
        let avail = self.remaining();
        let need = u128::from(el.count) * u128::from(per);
        // Ascii: the last value may lack its trailing newline.
        let slack = if self.enc == Encoding::Ascii { 1 } else { 0 };
        if need > u128::from(avail) + slack {
            return Err(IoError::SizeMismatch {
                path: self.path.to_path_buf(),
                claimed: el.count,
                what: format!("{what} (element '{}')", el.name),
                item_bytes: per,
                available: avail,
                offset: self.pos as u64,
            });
        }
        Ok(())
    }

    fn truncated(&self, el: &Element, index: u64) -> IoError {
        IoError::Truncated {
            path: self.path.to_path_buf(),
            offset: self.pos as u64,
            message: format!(
                "element '{}' record {index} of {} does not fit in the file",
                el.name, el.count
            ),
        }
    }

    /// Read one record. Scalars go into `vals[prop]`; list items of property `list_prop` go
    /// into `list`; other lists are skipped.
    fn record(
        &mut self,
        el: &Element,
        index: u64,
        vals: &mut [f64],
        list_prop: Option<usize>,
        list: &mut Vec<f64>,
    ) -> Result<(), IoError> {
        list.clear();
        match self.enc {
            Encoding::Ascii => self.record_ascii(el, vals, list_prop, list),
            enc => {
                let be = enc == Encoding::BinaryBe;
                for (k, p) in el.props.iter().enumerate() {
                    match p.kind {
                        Kind::Scalar(s) => {
                            if self.pos + s.size() > self.bytes.len() {
                                return Err(self.truncated(el, index));
                            }
                            vals[k] = read_scalar(self.bytes, self.pos, s, be);
                            self.pos += s.size();
                        }
                        Kind::List { count, item } => {
                            if self.pos + count.size() > self.bytes.len() {
                                return Err(self.truncated(el, index));
                            }
                            let n = read_scalar(self.bytes, self.pos, count, be);
                            if n < 0.0 {
                                return Err(IoError::Corrupt {
                                    path: self.path.to_path_buf(),
                                    offset: self.pos as u64,
                                    message: format!(
                                        "element '{}' record {index}: negative list length {n}",
                                        el.name
                                    ),
                                });
                            }
                            self.pos += count.size();
                            let bytes_needed = n as u64 * item.size() as u64;
                            if bytes_needed > self.remaining() {
                                return Err(self.truncated(el, index));
                            }
                            if list_prop == Some(k) {
                                for j in 0..n as usize {
                                    list.push(read_scalar(
                                        self.bytes,
                                        self.pos + j * item.size(),
                                        item,
                                        be,
                                    ));
                                }
                            }
                            self.pos += bytes_needed as usize;
                        }
                    }
                }
                Ok(())
            }
        }
    }

    fn record_ascii(
        &mut self,
        el: &Element,
        vals: &mut [f64],
        list_prop: Option<usize>,
        list: &mut Vec<f64>,
    ) -> Result<(), IoError> {
        // Skip blank lines.
        loop {
            if self.pos >= self.bytes.len() {
                return Err(IoError::Truncated {
                    path: self.path.to_path_buf(),
                    offset: self.pos as u64,
                    message: format!(
                        "line {}: the file ends before all {} '{}' elements were read",
                        self.line, el.count, el.name
                    ),
                });
            }
            let end = self.line_end();
            if self.bytes[self.pos..end]
                .iter()
                .all(|b| b.is_ascii_whitespace())
            {
                self.pos = end + 1;
                self.line += 1;
                continue;
            }
            break;
        }
        let end = self.line_end();
        let line = &self.bytes[self.pos..end];
        let line_no = self.line;
        self.pos = end + 1;
        self.line += 1;
        let mut toks = line
            .split(|b| b.is_ascii_whitespace())
            .filter(|t| !t.is_empty());
        let mut field = 0usize;
        let path = self.path;
        let mut next = |what: &str| -> Result<f64, IoError> {
            field += 1;
            let Some(t) = toks.next() else {
                return Err(IoError::Content {
                    path: path.to_path_buf(),
                    line: line_no,
                    message: format!(
                        "element '{}': field {field} ({what}) is missing (too few values on the line)",
                        el.name
                    ),
                });
            };
            parse_f64(t).ok_or_else(|| IoError::NotANumber {
                path: path.to_path_buf(),
                line: line_no,
                field,
                text: snippet(t),
            })
        };
        for (k, p) in el.props.iter().enumerate() {
            match p.kind {
                // A declared float is a float: round to f32 as a binary file would.
                Kind::Scalar(Scalar::F32) => vals[k] = f64::from(next(&p.name)? as f32),
                Kind::Scalar(_) => vals[k] = next(&p.name)?,
                Kind::List { .. } => {
                    let n = next(&p.name)?;
                    if !(n >= 0.0 && n.fract() == 0.0 && n <= 1e6) {
                        return Err(IoError::Content {
                            path: path.to_path_buf(),
                            line: line_no,
                            message: format!("list '{}' has invalid length {n}", p.name),
                        });
                    }
                    for _ in 0..n as usize {
                        let v = next(&p.name)?;
                        if list_prop == Some(k) {
                            list.push(v);
                        }
                    }
                }
            }
        }
        Ok(())
    }

    fn line_end(&self) -> usize {
        self.bytes[self.pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(self.bytes.len(), |p| self.pos + p)
    }

    /// Skip a whole element.
    fn skip(&mut self, el: &Element) -> Result<(), IoError> {
        self.check_claim(el, "records")?;
        if self.enc != Encoding::Ascii {
            if let Some(sz) = el.fixed_size() {
                self.pos += (el.count as usize) * sz; // checked by check_claim
                return Ok(());
            }
        }
        let mut vals = vec![0.0; el.props.len()];
        let mut list = Vec::new();
        for i in 0..el.count {
            self.record(el, i, &mut vals, None, &mut list)?;
        }
        Ok(())
    }
}

fn vertex_target(name: &str) -> Option<Target> {
    Some(match name {
        "x" => Target::X,
        "y" => Target::Y,
        "z" => Target::Z,
        "intensity" | "scalar_intensity" | "reflectance" | "scalar_reflectance" => {
            Target::Intensity
        }
        "temperature" | "scalar_temperature" => Target::Temperature,
        "red" | "diffuse_red" | "r" => Target::R,
        "green" | "diffuse_green" | "g" => Target::G,
        "blue" | "diffuse_blue" | "b" => Target::B,
        "nx" | "normal_x" => Target::Nx,
        "ny" | "normal_y" => Target::Ny,
        "nz" | "normal_z" => Target::Nz,
        _ => return None,
    })
}

/// Colour scale for a channel type: floats are 0..1, 16-bit are 0..65535, others 0..255.
fn color_scale(s: Scalar) -> f64 {
    match s {
        Scalar::F32 | Scalar::F64 => 255.0,
        Scalar::U16 | Scalar::I16 => 1.0 / 257.0,
        _ => 1.0,
    }
}

/// A PLY point cloud and what was dropped.
pub(crate) struct PlyCloud {
    pub cloud: PointCloud,
    pub encoding: Encoding,
    pub georef: Option<Vector3<f64>>,
    pub dropped: usize,
}

/// Read the vertex element of a PLY file as a cloud.
pub(crate) fn read_cloud_bytes(
    path: &Path,
    bytes: &[u8],
    strict_nonfinite: bool,
) -> Result<PlyCloud, IoError> {
    let h = parse_header(path, bytes)?;
    let mut body = Body::new(path, bytes, &h);
    let Some(vi) = h.elements.iter().position(|e| e.name == "vertex") else {
        return Err(header_err(
            path,
            h.lines,
            "no 'element vertex' in the header",
        ));
    };
    for el in &h.elements[..vi] {
        body.skip(el)?;
    }
    let el = &h.elements[vi];
    body.check_claim(el, "vertices")?;
    let mut wants = Vec::new();
    for (k, p) in el.props.iter().enumerate() {
        if let (Some(t), Kind::Scalar(s)) = (vertex_target(&p.name), p.kind) {
            let scale = if matches!(t, Target::R | Target::G | Target::B) {
                color_scale(s)
            } else {
                1.0
            };
            if !wants.iter().any(|w: &Want| w.target == t) {
                wants.push(Want {
                    prop: k,
                    target: t,
                    scale,
                });
            }
        }
    }
    for (axis, t) in [("x", Target::X), ("y", Target::Y), ("z", Target::Z)] {
        if !wants.iter().any(|w| w.target == t) {
            return Err(header_err(
                path,
                h.lines,
                format!("element 'vertex' has no scalar property '{axis}'"),
            ));
        }
    }
    let has = |ts: &[Target]| wants.iter().any(|w| ts.contains(&w.target));
    let n = el.count as usize; // bounded by the file size via check_claim
    let mut cloud = PointCloud {
        positions: Vec::with_capacity(n),
        intensity: has(&[Target::Intensity]).then(|| Vec::with_capacity(n)),
        temperature: has(&[Target::Temperature]).then(|| Vec::with_capacity(n)),
        color: has(&[Target::R, Target::G, Target::B]).then(|| Vec::with_capacity(n)),
        normals: has(&[Target::Nx, Target::Ny, Target::Nz]).then(|| Vec::with_capacity(n)),
    };
    let mut dropped = 0;
    let mut push = |i: u64, get: &dyn Fn(usize) -> f64| -> Result<(), IoError> {
        let mut xyz = [0.0; 3];
        let mut rgb = [0u8; 3];
        let mut nrm = [0f32; 3];
        let (mut inten, mut temp) = (0f32, 0f32);
        for w in &wants {
            let v = get(w.prop);
            match w.target {
                Target::X => xyz[0] = v,
                Target::Y => xyz[1] = v,
                Target::Z => xyz[2] = v,
                Target::Intensity => inten = v as f32,
                Target::Temperature => temp = v as f32,
                Target::R => rgb[0] = table::to_u8(v * w.scale),
                Target::G => rgb[1] = table::to_u8(v * w.scale),
                Target::B => rgb[2] = table::to_u8(v * w.scale),
                Target::Nx => nrm[0] = v as f32,
                Target::Ny => nrm[1] = v as f32,
                Target::Nz => nrm[2] = v as f32,
                Target::Skip => {}
            }
        }
        if !xyz.iter().all(|c| c.is_finite()) {
            if strict_nonfinite {
                return Err(IoError::NonFinite {
                    path: path.to_path_buf(),
                    location: format!("vertex {i}"),
                });
            }
            dropped += 1;
            return Ok(());
        }
        cloud.push_point(
            Point3::new(xyz[0], xyz[1], xyz[2]),
            inten,
            temp,
            rgb,
            Vector3::new(nrm[0], nrm[1], nrm[2]),
        );
        Ok(())
    };
    match (h.encoding, el.fixed_size()) {
        (Encoding::BinaryLe | Encoding::BinaryBe, Some(stride)) if stride > 0 => {
            // Fast path: fixed-size records, offsets precomputed.
            let be = h.encoding == Encoding::BinaryBe;
            let mut offs = vec![0usize; el.props.len()];
            let mut types = vec![Scalar::U8; el.props.len()];
            let mut o = 0;
            for (k, p) in el.props.iter().enumerate() {
                offs[k] = o;
                if let Kind::Scalar(s) = p.kind {
                    types[k] = s;
                    o += s.size();
                }
            }
            let start = body.pos;
            let data = &bytes[start..start + n * stride]; // checked by check_claim
            for (i, rec) in data.chunks_exact(stride).enumerate() {
                push(i as u64, &|k| read_scalar(rec, offs[k], types[k], be))?;
            }
        }
        _ => {
            let mut vals = vec![0.0; el.props.len()];
            let mut list = Vec::new();
            for i in 0..el.count {
                body.record(el, i, &mut vals, None, &mut list)?;
                push(i, &|k| vals[k])?;
            }
        }
    }
    Ok(PlyCloud {
        cloud,
        encoding: h.encoding,
        georef: h.georef,
        dropped,
    })
}

/// Read a triangle mesh (vertices and faces) from PLY bytes.
pub(crate) fn read_mesh_bytes(path: &Path, bytes: &[u8]) -> Result<TriangleMesh, IoError> {
    let h = parse_header(path, bytes)?;
    let mut body = Body::new(path, bytes, &h);
    let mut mesh = TriangleMesh::default();
    let mut have_vertices = false;
    for el in &h.elements {
        match el.name.as_str() {
            "vertex" if !have_vertices => {
                body.check_claim(el, "vertices")?;
                let find = |n: &str| {
                    el.props
                        .iter()
                        .position(|p| p.name == n && matches!(p.kind, Kind::Scalar(_)))
                };
                let (Some(ix), Some(iy), Some(iz)) = (find("x"), find("y"), find("z")) else {
                    return Err(header_err(
                        path,
                        h.lines,
                        "element 'vertex' lacks scalar properties x, y and z",
                    ));
                };
                mesh.vertices.reserve(el.count as usize);
                let mut vals = vec![0.0; el.props.len()];
                let mut list = Vec::new();
                for i in 0..el.count {
                    let at = body.pos;
                    body.record(el, i, &mut vals, None, &mut list)?;
                    let p = Point3::new(vals[ix], vals[iy], vals[iz]);
                    if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                        return Err(IoError::NonFinite {
                            path: path.to_path_buf(),
                            location: format!("vertex {i} (byte {at})"),
                        });
                    }
                    mesh.vertices.push(p);
                }
                have_vertices = true;
            }
            "face" => {
                body.check_claim(el, "faces")?;
                let Some(li) = el
                    .props
                    .iter()
                    .position(|p| {
                        matches!(p.kind, Kind::List { .. })
                            && (p.name == "vertex_indices" || p.name == "vertex_index")
                    })
                    .or_else(|| {
                        el.props
                            .iter()
                            .position(|p| matches!(p.kind, Kind::List { .. }))
                    })
                else {
                    return Err(header_err(
                        path,
                        h.lines,
                        "element 'face' has no list property (expected 'vertex_indices')",
                    ));
                };
                let scalar = |n: &str| {
                    el.props
                        .iter()
                        .position(|p| p.name == n && matches!(p.kind, Kind::Scalar(_)))
                };
                let normals = match (scalar("nx"), scalar("ny"), scalar("nz")) {
                    (Some(a), Some(b), Some(c)) => Some([a, b, c]),
                    _ => None,
                };
                let colors = match (scalar("red"), scalar("green"), scalar("blue")) {
                    (Some(a), Some(b), Some(c)) => {
                        let sc = match el.props[a].kind {
                            Kind::Scalar(s) => color_scale(s),
                            Kind::List { .. } => 1.0,
                        };
                        Some(([a, b, c], sc))
                    }
                    _ => None,
                };
                let reserved = ["nx", "ny", "nz", "red", "green", "blue", "alpha"];
                let others: Vec<usize> = el
                    .props
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| {
                        matches!(p.kind, Kind::Scalar(_)) && !reserved.contains(&p.name.as_str())
                    })
                    .map(|(k, _)| k)
                    .collect();
                let cap = (el.count as usize).min(body.remaining() as usize / 4 + 1);
                mesh.triangles.reserve(cap);
                let mut fnormals: Vec<Vector3<f32>> = Vec::new();
                let mut fcolors: Vec<Rgb> = Vec::new();
                let mut fscal: Vec<Vec<f32>> = vec![Vec::new(); others.len()];
                let nv = mesh.vertices.len();
                let mut vals = vec![0.0; el.props.len()];
                let mut list = Vec::new();
                for i in 0..el.count {
                    let at = body.pos;
                    let line = body.line;
                    body.record(el, i, &mut vals, Some(li), &mut list)?;
                    let bad = |message: String| match h.encoding {
                        Encoding::Ascii => IoError::Content {
                            path: path.to_path_buf(),
                            line,
                            message,
                        },
                        _ => IoError::Corrupt {
                            path: path.to_path_buf(),
                            offset: at as u64,
                            message,
                        },
                    };
                    let mut idx = Vec::with_capacity(list.len());
                    for &v in &list {
                        if !(v >= 0.0 && v.fract() == 0.0 && (v as usize) < nv) {
                            return Err(bad(format!(
                                "face {i} refers to vertex {v} but the file has {nv} vertices"
                            )));
                        }
                        idx.push(v as u32);
                    }
                    if idx.len() < 3 {
                        continue;
                    }
                    for k in 1..idx.len() - 1 {
                        mesh.triangles.push([idx[0], idx[k], idx[k + 1]]);
                        if let Some([a, b, c]) = normals {
                            fnormals.push(Vector3::new(
                                vals[a] as f32,
                                vals[b] as f32,
                                vals[c] as f32,
                            ));
                        }
                        if let Some(([a, b, c], sc)) = colors {
                            fcolors.push([
                                table::to_u8(vals[a] * sc),
                                table::to_u8(vals[b] * sc),
                                table::to_u8(vals[c] * sc),
                            ]);
                        }
                        for (s, &k) in fscal.iter_mut().zip(&others) {
                            s.push(vals[k] as f32);
                        }
                    }
                }
                if normals.is_some() {
                    mesh.face_normals = Some(fnormals);
                }
                if colors.is_some() {
                    mesh.face_colors = Some(fcolors);
                }
                mesh.face_scalars = others
                    .iter()
                    .zip(fscal)
                    .map(|(&k, values)| FaceScalar {
                        name: el.props[k].name.clone(),
                        values,
                    })
                    .collect();
                // Faces are the last thing we need.
                break;
            }
            _ => body.skip(el)?,
        }
    }
    if !have_vertices {
        return Err(header_err(
            path,
            h.lines,
            "no 'element vertex' in the header",
        ));
    }
    Ok(mesh)
}

// ---------------------------------------------------------------------------------------------
// Writers
// ---------------------------------------------------------------------------------------------

fn georef_comment(georef: &Vector3<f64>) -> String {
    if georef.iter().any(|v| *v != 0.0) {
        format!(
            "comment georef_offset {} {} {}\n",
            georef.x, georef.y, georef.z
        )
    } else {
        String::new()
    }
}

/// A PLY property name without blanks.
fn clean_name(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect();
    if s.is_empty() {
        "scalar".into()
    } else {
        s
    }
}

/// Check a mesh before writing.
pub(crate) fn check_mesh(path: &Path, mesh: &TriangleMesh) -> Result<(), IoError> {
    let bad = |message: String| IoError::InvalidData {
        path: path.to_path_buf(),
        message,
    };
    let nv = mesh.vertices.len();
    if let Some(i) = mesh
        .vertices
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
    {
        return Err(bad(format!("vertex {i} is not finite")));
    }
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if let Some(&i) = tri.iter().find(|&&i| i as usize >= nv) {
            return Err(bad(format!(
                "triangle {t} refers to vertex {i} but the mesh has {nv} vertices"
            )));
        }
    }
    let nt = mesh.triangles.len();
    let mut lens: Vec<(String, usize)> = Vec::new();
    if let Some(n) = &mesh.face_normals {
        lens.push(("face_normals".into(), n.len()));
    }
    if let Some(c) = &mesh.face_colors {
        lens.push(("face_colors".into(), c.len()));
    }
    for s in &mesh.face_scalars {
        lens.push((s.name.clone(), s.values.len()));
    }
    for (name, len) in lens {
        if len != nt {
            return Err(bad(format!(
                "face attribute '{name}' has {len} values for {nt} triangles"
            )));
        }
    }
    Ok(())
}

/// Write a mesh as PLY.
pub(crate) fn write_mesh<W: Write>(
    w: &mut W,
    mesh: &TriangleMesh,
    binary: bool,
    georef: &Vector3<f64>,
) -> std::io::Result<()> {
    let idx_type = if mesh.vertices.len() > i32::MAX as usize {
        "uint"
    } else {
        "int"
    };
    let mut hdr = String::from("ply\n");
    hdr += if binary {
        "format binary_little_endian 1.0\n"
    } else {
        "format ascii 1.0\n"
    };
    hdr += "comment written by meshbench mb-io (metres, right-handed, z up)\n";
    hdr += &georef_comment(georef);
    hdr += &format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        mesh.vertices.len()
    );
    hdr += &format!(
        "element face {}\nproperty list uchar {idx_type} vertex_indices\n",
        mesh.triangles.len()
    );
    if mesh.face_normals.is_some() {
        hdr += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    if mesh.face_colors.is_some() {
        hdr += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    }
    for s in &mesh.face_scalars {
        hdr += &format!("property float {}\n", clean_name(&s.name));
    }
    hdr += "end_header\n";
    w.write_all(hdr.as_bytes())?;
    if binary {
        let mut rec = Vec::with_capacity(64);
        for p in &mesh.vertices {
            rec.clear();
            for c in [p.x, p.y, p.z] {
                rec.extend_from_slice(&(c as f32).to_le_bytes());
            }
            w.write_all(&rec)?;
        }
        for (t, tri) in mesh.triangles.iter().enumerate() {
            rec.clear();
            rec.push(3);
            for &i in tri {
                rec.extend_from_slice(&i.to_le_bytes());
            }
            if let Some(n) = &mesh.face_normals {
                for c in [n[t].x, n[t].y, n[t].z] {
                    rec.extend_from_slice(&c.to_le_bytes());
                }
            }
            if let Some(c) = &mesh.face_colors {
                rec.extend_from_slice(&c[t]);
            }
            for s in &mesh.face_scalars {
                rec.extend_from_slice(&s.values[t].to_le_bytes());
            }
            w.write_all(&rec)?;
        }
    } else {
        for p in &mesh.vertices {
            writeln!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
        }
        for (t, tri) in mesh.triangles.iter().enumerate() {
            write!(w, "3 {} {} {}", tri[0], tri[1], tri[2])?;
            if let Some(n) = &mesh.face_normals {
                write!(w, " {} {} {}", n[t].x, n[t].y, n[t].z)?;
            }
            if let Some(c) = &mesh.face_colors {
                write!(w, " {} {} {}", c[t][0], c[t][1], c[t][2])?;
            }
            for s in &mesh.face_scalars {
                write!(w, " {}", s.values[t])?;
            }
            writeln!(w)?;
        }
    }
    Ok(())
}

/// Check a cloud before writing.
pub(crate) fn check_cloud(path: &Path, cloud: &PointCloud) -> Result<(), IoError> {
    cloud.validate().map_err(|e| IoError::InvalidData {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Write a cloud as PLY (positions as float32 plus the attributes present).
pub(crate) fn write_cloud<W: Write>(
    w: &mut W,
    cloud: &PointCloud,
    binary: bool,
    georef: &Vector3<f64>,
) -> std::io::Result<()> {
    let mut hdr = String::from("ply\n");
    hdr += if binary {
        "format binary_little_endian 1.0\n"
    } else {
        "format ascii 1.0\n"
    };
    hdr += "comment written by meshbench mb-io (metres, right-handed, z up)\n";
    hdr += &georef_comment(georef);
    hdr += &format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        cloud.len()
    );
    if cloud.intensity.is_some() {
        hdr += "property float intensity\n";
    }
    if cloud.temperature.is_some() {
        hdr += "property float temperature\n";
    }
    if cloud.color.is_some() {
        hdr += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    }
    if cloud.normals.is_some() {
        hdr += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    hdr += "end_header\n";
    w.write_all(hdr.as_bytes())?;
    let mut rec: Vec<u8> = Vec::with_capacity(64);
    let mut txt = String::with_capacity(128);
    for (i, p) in cloud.positions.iter().enumerate() {
        let mut floats: [f32; 8] = [0.0; 8];
        let mut nf = 0;
        let mut put = |v: f32| {
            floats[nf] = v;
            nf += 1;
        };
        put(p.x as f32);
        put(p.y as f32);
        put(p.z as f32);
        if let Some(v) = &cloud.intensity {
            put(v[i]);
        }
        if let Some(v) = &cloud.temperature {
            put(v[i]);
        }
        let color = cloud.color.as_ref().map(|c| c[i]);
        let normal = cloud.normals.as_ref().map(|n| n[i]);
        if binary {
            rec.clear();
            for f in &floats[..nf] {
                rec.extend_from_slice(&f.to_le_bytes());
            }
            if let Some(c) = color {
                rec.extend_from_slice(&c);
            }
            if let Some(n) = normal {
                for f in [n.x, n.y, n.z] {
                    rec.extend_from_slice(&f.to_le_bytes());
                }
            }
            w.write_all(&rec)?;
        } else {
            use std::fmt::Write as _;
            txt.clear();
            for (k, f) in floats[..nf].iter().enumerate() {
                let _ = write!(txt, "{}{f}", if k == 0 { "" } else { " " });
            }
            if let Some(c) = color {
                let _ = write!(txt, " {} {} {}", c[0], c[1], c[2]);
            }
            if let Some(n) = normal {
                let _ = write!(txt, " {} {} {}", n.x, n.y, n.z);
            }
            txt.push('\n');
            w.write_all(txt.as_bytes())?;
        }
    }
    Ok(())
}
