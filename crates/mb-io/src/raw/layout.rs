//! Headerless little-endian float32 point records — KITTI `.bin` (`x,y,z,intensity`),
//! nuScenes `.pcd.bin` (`x,y,z,intensity,ring`), SUN RGB-D (`x,y,z,r,g,b`, colour 0–1) — laid
//! out by a column spec as the XYZ reader's, 4 bytes per field. This file parses the layout;
//! the records are read in chunks by [`super::cloud`].

use std::path::Path;

use crate::error::IoError;
use crate::table::spec::{layout_name, parse_spec};
use crate::table::Target;

/// The layouts of the common datasets, for error messages.
pub(crate) const KNOWN_LAYOUTS: &str = "KITTI .bin: x,y,z,intensity; nuScenes .pcd.bin: \
     x,y,z,intensity,ring; SUN RGB-D: x,y,z,r,g,b (colour 0–1)";

/// Bytes per field.
pub(crate) const FIELD_BYTES: usize = 4;

/// A record layout.
pub(crate) struct RawLayout {
    pub targets: Vec<Target>,
    /// As a column spec (`x,y,z,intensity`).
    pub name: String,
}

impl RawLayout {
    /// Bytes per record.
    pub(crate) fn record_bytes(&self) -> usize {
        FIELD_BYTES * self.targets.len()
    }
}

/// The layout from the user's column spec (required: the records carry no header).
pub(crate) fn parse_layout(path: &Path, columns: Option<&str>) -> Result<RawLayout, IoError> {
    let Some(spec) = columns else {
        return Err(IoError::InvalidOption {
            path: path.to_path_buf(),
            message: format!(
                "a raw float32 record file has no header: give its record layout with the \
                 columns option (--columns), e.g. {KNOWN_LAYOUTS}"
            ),
        });
    };
    let targets = parse_spec(path, spec).map_err(|e| match e {
        IoError::InvalidOption { path, message } => IoError::InvalidOption {
            path,
            message: format!("{message} (raw float32 records; {KNOWN_LAYOUTS})"),
        },
        other => other,
    })?;
    Ok(RawLayout {
        name: layout_name(&targets),
        targets,
    })
}
