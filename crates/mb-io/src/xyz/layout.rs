//! The layout of an XYZ / TXT / CSV / PTS file: the column spec given, the header line of
//! names, or the field count of the first data line.

use std::path::Path;

use crate::error::IoError;
use crate::num::parse_f64;
use crate::table::spec::{check_targets, parse_spec};
use crate::table::{self, Target};

/// The layout of a text file, found from its first data line.
pub(crate) struct XyzLayout {
    pub targets: Vec<Target>,
    pub comma: bool,
    /// Byte offset and 1-based line number where the data starts (after a header line).
    pub body_start: usize,
    pub body_line: usize,
}

/// Find the layout from `prefix`, the start of the file holding its first data line whole
/// (or the whole file).
pub(crate) fn detect_layout(
    path: &Path,
    prefix: &[u8],
    columns: Option<&str>,
) -> Result<XyzLayout, IoError> {
    let bytes = prefix;
    let Some((start, end, line)) = table::first_data_line(bytes, 0, 1) else {
        return Err(IoError::EmptyCloud {
            path: path.to_path_buf(),
            detail: " (no data lines)".into(),
        });
    };
    let first = &bytes[start..end];
    let comma = first.contains(&b',');
    let mut ranges = [(0usize, 0usize); table::MAX_FIELDS];
    let nf = table::split_fields(first, comma, &mut ranges);
    let user_targets = columns.map(|spec| parse_spec(path, spec)).transpose()?;
    // A header line has a non-numeric field (where a column spec reads one).
    let is_header = ranges[..nf.min(table::MAX_FIELDS)]
        .iter()
        .enumerate()
        .filter(|(k, _)| {
            user_targets
                .as_ref()
                .is_none_or(|t| t.get(*k).is_some_and(|t| *t != Target::Skip))
        })
        .any(|(_, &(a, b))| parse_f64(&first[a..b]).is_none());
    let (body_start, body_line) = if is_header {
        (end + 1, line + 1)
    } else {
        (start, line)
    };
    let targets = match user_targets {
        Some(t) => t,
        None if is_header => {
            let t: Vec<Target> = ranges[..nf.min(table::MAX_FIELDS)]
                .iter()
                .map(|&(a, b)| {
                    let name = String::from_utf8_lossy(&first[a..b]);
                    let name = name.trim_start_matches("//").trim_matches('"');
                    Target::from_name(name)
                        .filter(|t| *t != Target::Skip)
                        .unwrap_or(Target::Skip)
                })
                .collect();
            check_targets(
                path,
                &t,
                &format!("header line {line} '{}'", crate::error::snippet(first)),
            )?;
            t
        }
        None => {
            use Target::*;
            match nf {
                3 => vec![X, Y, Z],
                4 => vec![X, Y, Z, Intensity],
                6 => vec![X, Y, Z, R, G, B],
                7 => vec![X, Y, Z, Intensity, R, G, B],
                n => {
                    return Err(IoError::InvalidOption {
                        path: path.to_path_buf(),
                        message: format!(
                            "line {line} has {n} fields and no header names them; pass a column \
                             spec such as 'x,y,z,intensity,_' (defaults exist for 3, 4, 6 and 7 \
                             fields: xyz, xyz+intensity, xyz+rgb, xyz+intensity+rgb)"
                        ),
                    })
                }
            }
        }
    };
    Ok(XyzLayout {
        targets,
        comma,
        body_start: body_start.min(bytes.len()),
        body_line,
    })
}
