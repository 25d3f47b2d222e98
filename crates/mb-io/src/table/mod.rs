//! One-point-per-line text tables (3DTK `.3d`, XYZ/TXT/CSV): column targets, field
//! splitting, and the parser of one chunk of lines. [`reader`] reads a file block by block and
//! parses each block's chunks in parallel; [`spec`] parses column specs.

use mb_core::{AttributeSet, PointCloud};
use nalgebra::{Point3, Vector3};

use crate::chunk::empty_cloud;
use crate::error::snippet;
use crate::num::{parse_f64, parse_prefix, slow};

pub(crate) mod reader;
pub(crate) mod spec;

/// The most fields a line may have.
pub(crate) const MAX_FIELDS: usize = 64;

/// Where a column goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Target {
    X,
    Y,
    Z,
    Intensity,
    Temperature,
    R,
    G,
    B,
    Nx,
    Ny,
    Nz,
    Skip,
}

impl Target {
    /// Parse a column name (as used in column specs and header lines); `None` when unknown.
    pub(crate) fn from_name(name: &str) -> Option<Target> {
        Some(match name.trim().to_ascii_lowercase().as_str() {
            "x" => Target::X,
            "y" => Target::Y,
            "z" => Target::Z,
            "i" | "intensity" | "reflectance" | "scalar_intensity" | "scalar_reflectance" => {
                Target::Intensity
            }
            "t" | "temp" | "temperature" | "scalar_temperature" => Target::Temperature,
            "r" | "red" => Target::R,
            "g" | "green" => Target::G,
            "b" | "blue" => Target::B,
            "nx" | "normal_x" => Target::Nx,
            "ny" | "normal_y" => Target::Ny,
            "nz" | "normal_z" => Target::Nz,
            // A LiDAR laser (ring) index: no attribute of ours, read and discarded.
            "_" | "-" | "skip" | "ring" => Target::Skip,
            _ => return None,
        })
    }
}

/// The attributes a list of column targets fills.
pub(crate) fn attributes_of(targets: &[Target]) -> AttributeSet {
    let has = |t: &[Target]| targets.iter().any(|x| t.contains(x));
    AttributeSet {
        intensity: has(&[Target::Intensity]),
        temperature: has(&[Target::Temperature]),
        color: has(&[Target::R, Target::G, Target::B]),
        normals: has(&[Target::Nx, Target::Ny, Target::Nz]),
    }
}

/// The points parsed from one chunk of lines.
#[derive(Debug, Default)]
pub(crate) struct Columns {
    pub cloud: PointCloud,
    /// Points dropped for a non-finite coordinate.
    pub dropped: usize,
    /// Newlines consumed while parsing (for line numbers of later errors).
    pub lines: usize,
}

impl Columns {
    pub(crate) fn with_layout(targets: &[Target]) -> Self {
        Columns {
            cloud: empty_cloud(attributes_of(targets), 0),
            dropped: 0,
            lines: 0,
        }
    }

    /// Empty, keeping the capacity.
    pub(crate) fn clear(&mut self) {
        let c = &mut self.cloud;
        c.positions.clear();
        for v in [&mut c.intensity, &mut c.temperature].into_iter().flatten() {
            v.clear();
        }
        if let Some(v) = c.color.as_mut() {
            v.clear();
        }
        if let Some(v) = c.normals.as_mut() {
            v.clear();
        }
        self.dropped = 0;
        self.lines = 0;
    }
}

/// How a table is laid out.
pub(crate) struct TableLayout {
    /// One target per field; every data line must have exactly this many fields.
    pub targets: Vec<Target>,
    /// Fields are separated by commas (surrounding blanks trimmed) instead of blank runs.
    pub comma: bool,
    /// Human-readable layout for column-count errors (`3dtk uosr: x y z reflectance`).
    pub layout: String,
    /// Make non-finite coordinates an error.
    pub strict_nonfinite: bool,
}

/// Why a line was refused (located by the caller).
pub(crate) enum LineErr {
    NotANumber { field: usize, text: String },
    ColumnCount { found: usize },
    NonFinite,
}

/// Split one line into fields. Returns the number of fields (may exceed `out.len()`, in which
/// case only the first `out.len()` ranges are stored).
#[inline]
pub(crate) fn split_fields(line: &[u8], comma: bool, out: &mut [(usize, usize)]) -> usize {
    let n = line.len();
    let mut count = 0;
    if comma {
        let mut start = 0;
        loop {
            let end = line[start..]
                .iter()
                .position(|&b| b == b',')
                .map_or(n, |p| start + p);
            let (mut a, mut b) = (start, end);
            while a < b && matches!(line[a], b' ' | b'\t' | b'\r') {
                a += 1;
            }
            while b > a && matches!(line[b - 1], b' ' | b'\t' | b'\r') {
                b -= 1;
            }
            if count < out.len() {
                out[count] = (a, b);
            }
            count += 1;
            if end >= n {
                break;
            }
            start = end + 1;
        }
    } else {
        let mut i = 0;
        while i < n {
            while i < n && matches!(line[i], b' ' | b'\t' | b'\r') {
                i += 1;
            }
            if i >= n {
                break;
            }
            let a = i;
            while i < n && !matches!(line[i], b' ' | b'\t' | b'\r') {
                i += 1;
            }
            if count < out.len() {
                out[count] = (a, i);
            }
            count += 1;
        }
    }
    count
}

/// True for a line that holds no data (blank or a `#` comment).
#[inline]
pub(crate) fn is_blank_or_comment(line: &[u8]) -> bool {
    match line
        .iter()
        .position(|&b| !matches!(b, b' ' | b'\t' | b'\r'))
    {
        None => true,
        Some(i) => line[i] == b'#',
    }
}

#[inline(always)]
fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r')
}

#[inline(always)]
fn is_delim(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n')
}

/// Store one parsed line into the columns (or count / refuse it when non-finite).
#[inline(always)]
fn store<F>(
    cols: &mut Columns,
    targets: &[Target],
    vals: &[f64],
    strict: bool,
    map: &F,
) -> Result<(), LineErr>
where
    F: Fn([f64; 3]) -> Point3<f64>,
{
    let mut xyz = [0.0f64; 3];
    let mut rgb = [0u8; 3];
    let mut nrm = [0.0f32; 3];
    let mut inten = 0.0f32;
    let mut temp = 0.0f32;
    for (&t, &v) in targets.iter().zip(vals) {
        match t {
            Target::X => xyz[0] = v,
            Target::Y => xyz[1] = v,
            Target::Z => xyz[2] = v,
            Target::Intensity => inten = v as f32,
            Target::Temperature => temp = v as f32,
            Target::R => rgb[0] = to_u8(v),
            Target::G => rgb[1] = to_u8(v),
            Target::B => rgb[2] = to_u8(v),
            Target::Nx => nrm[0] = v as f32,
            Target::Ny => nrm[1] = v as f32,
            Target::Nz => nrm[2] = v as f32,
            Target::Skip => {}
        }
    }
    if !(xyz[0].is_finite() && xyz[1].is_finite() && xyz[2].is_finite()) {
        if strict {
            return Err(LineErr::NonFinite);
        }
        cols.dropped += 1;
        return Ok(());
    }
    cols.cloud.push_point(
        map(xyz),
        inten,
        temp,
        rgb,
        Vector3::new(nrm[0], nrm[1], nrm[2]),
    );
    Ok(())
}

/// Whitespace-separated tables: one pass over the bytes per line, numbers parsed in place.
fn parse_chunk_ws<F>(
    chunk: &[u8],
    spec: &TableLayout,
    map: &F,
    cols: &mut Columns,
    mut on_error_offset: impl FnMut(usize),
) -> Result<(), LineErr>
where
    F: Fn([f64; 3]) -> Point3<f64>,
{
    let nf = spec.targets.len().min(MAX_FIELDS);
    let targets = &spec.targets[..nf];
    let mut vals = [0.0f64; MAX_FIELDS];
    let n = chunk.len();
    let mut pos = 0;
    while pos < n {
        let line_start = pos;
        let mut i = pos;
        let mut field = 0usize;
        let mut comment = false;
        loop {
            while i < n && is_blank(chunk[i]) {
                i += 1;
            }
            if i >= n || chunk[i] == b'\n' {
                break;
            }
            if field == 0 && chunk[i] == b'#' {
                comment = true;
                break;
            }
            let tstart = i;
            match targets.get(field) {
                Some(Target::Skip) | None => {
                    while i < n && !is_delim(chunk[i]) {
                        i += 1;
                    }
                }
                Some(_) => {
                    let fast = match parse_prefix(chunk, i) {
                        Some((v, end)) if end >= n || is_delim(chunk[end]) => {
                            i = end;
                            Some(v)
                        }
                        _ => None,
                    };
                    let v = match fast {
                        Some(v) => v,
                        None => {
                            while i < n && !is_delim(chunk[i]) {
                                i += 1;
                            }
                            match slow(&chunk[tstart..i]) {
                                Some(v) => v,
                                None => {
                                    on_error_offset(line_start);
                                    return Err(LineErr::NotANumber {
                                        field: field + 1,
                                        text: snippet(&chunk[tstart..i]),
                                    });
                                }
                            }
                        }
                    };
                    vals[field] = v;
                }
            }
            field += 1;
        }
        if comment {
            while i < n && chunk[i] != b'\n' {
                i += 1;
            }
        }
        cols.lines += usize::from(i < n);
        pos = i + 1;
        if comment || field == 0 {
            continue;
        }
        if field != spec.targets.len() {
            on_error_offset(line_start);
            return Err(LineErr::ColumnCount { found: field });
        }
        if let Err(e) = store(cols, targets, &vals[..nf], spec.strict_nonfinite, map) {
            on_error_offset(line_start);
            return Err(e);
        }
    }
    Ok(())
}

/// Parse one chunk of whole lines into `cols`. On an error, `cols` holds the points of the
/// lines before it and `on_error_offset` gets the offset of the offending line.
pub(crate) fn parse_chunk<F>(
    chunk: &[u8],
    spec: &TableLayout,
    map: &F,
    cols: &mut Columns,
    mut on_error_offset: impl FnMut(usize),
) -> Result<(), LineErr>
where
    F: Fn([f64; 3]) -> Point3<f64>,
{
    if !spec.comma {
        return parse_chunk_ws(chunk, spec, map, cols, on_error_offset);
    }
    let nf = spec.targets.len().min(MAX_FIELDS);
    let targets = &spec.targets[..nf];
    let mut ranges = [(0usize, 0usize); MAX_FIELDS];
    let mut vals = [0.0f64; MAX_FIELDS];
    let mut pos = 0;
    let n = chunk.len();
    while pos < n {
        let end = chunk[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(n, |p| pos + p);
        let line = &chunk[pos..end];
        let line_start = pos;
        pos = end + 1;
        cols.lines += usize::from(end < n);
        if is_blank_or_comment(line) {
            continue;
        }
        let found = split_fields(line, true, &mut ranges[..nf]);
        if found != spec.targets.len() {
            on_error_offset(line_start);
            return Err(LineErr::ColumnCount { found });
        }
        for (k, &t) in targets.iter().enumerate() {
            if t == Target::Skip {
                continue;
            }
            let (a, b) = ranges[k];
            let text = &line[a..b];
            let Some(v) = parse_f64(text) else {
                on_error_offset(line_start);
                return Err(LineErr::NotANumber {
                    field: k + 1,
                    text: snippet(text),
                });
            };
            vals[k] = v;
        }
        if let Err(e) = store(cols, targets, &vals[..nf], spec.strict_nonfinite, map) {
            on_error_offset(line_start);
            return Err(e);
        }
    }
    Ok(())
}

/// A colour channel value 0..=255 (clamped, rounded; NaN becomes 0).
#[inline]
pub(crate) fn to_u8(v: f64) -> u8 {
    // Round half up without a libm call; NaN and negatives give 0.
    if v >= 254.5 {
        255
    } else if v > 0.0 {
        (v + 0.5) as u8
    } else {
        0
    }
}

/// Chunk boundaries (byte offsets into `body`), each cut after the first newline at or past
/// `chunk_bytes` from its start: they depend on the bytes only, never on the thread count.
pub(crate) fn chunk_bounds(body: &[u8], chunk_bytes: usize) -> Vec<(usize, usize)> {
    let chunk_bytes = chunk_bytes.max(1);
    let mut out = Vec::with_capacity(body.len() / chunk_bytes + 1);
    let mut start = 0;
    while start < body.len() {
        let mut end = (start + chunk_bytes).min(body.len());
        if end < body.len() {
            end = body[end..]
                .iter()
                .position(|&b| b == b'\n')
                .map_or(body.len(), |p| end + p + 1);
        }
        out.push((start, end));
        start = end;
    }
    out
}

/// The first data line at or after `start`: `(line_start, line_end, line_number)`, skipping
/// blank and comment lines. `first_line` is the 1-based number of the line at `start`.
pub(crate) fn first_data_line(
    bytes: &[u8],
    start: usize,
    first_line: usize,
) -> Option<(usize, usize, usize)> {
    let mut pos = start;
    let mut line = first_line;
    while pos < bytes.len() {
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| pos + p);
        if !is_blank_or_comment(&bytes[pos..end]) {
            return Some((pos, end, line));
        }
        pos = end + 1;
        line += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_whitespace_and_comma() {
        let mut r = [(0, 0); 8];
        assert_eq!(split_fields(b"  1 2\t3 \r", false, &mut r), 3);
        assert_eq!(r[2], (6, 7));
        assert_eq!(split_fields(b"1, 2 ,,3", true, &mut r), 4);
        assert_eq!(r[2], (6, 6));
        assert_eq!(split_fields(b"", false, &mut r), 0);
    }

    #[test]
    fn chunks_cover_and_cut_at_newlines() {
        let mut body = Vec::new();
        for i in 0..200_000 {
            body.extend_from_slice(format!("{i} 1 2\n").as_bytes());
        }
        let b = chunk_bounds(&body, 1 << 20);
        assert!(b.len() > 1);
        assert_eq!(b[0].0, 0);
        assert_eq!(b.last().map(|x| x.1), Some(body.len()));
        for w in b.windows(2) {
            assert_eq!(w[0].1, w[1].0);
            assert_eq!(body[w[0].1 - 1], b'\n');
        }
    }
}
