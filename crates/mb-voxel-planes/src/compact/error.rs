//! Errors of reading a compact voxel-planes file.

use std::path::PathBuf;

/// Where in a compact file a check failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Place {
    /// A byte offset in the file itself (header, payload frame, checksum).
    File(u64),
    /// A byte offset in the decompressed payload (the columns).
    Payload(u64),
}

impl Place {
    /// The byte offset (in the file or in the payload).
    pub fn offset(&self) -> u64 {
        match self {
            Self::File(o) | Self::Payload(o) => *o,
        }
    }
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::File(o) => write!(f, "byte {o}"),
            Self::Payload(o) => write!(f, "byte {o} of the decompressed payload"),
        }
    }
}

/// Why a compact voxel-planes file could not be read or applied.
#[derive(Debug, thiserror::Error)]
pub enum CompactError {
    /// A field fails a check; `place` says where, `field` which field.
    #[error("compact voxel-planes data is damaged at {place}, field `{field}`: {reason}; re-copy or re-create the file")]
    Malformed {
        /// Where the field starts.
        place: Place,
        /// The field's name in the format description (module [`crate::compact`]).
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The file was written by a newer (or unknown) format version.
    #[error("compact voxel-planes data at byte 8, field `version`: format version {found} is not supported; this build reads versions 1 to {supported}: upgrade mb-voxel-planes")]
    UnsupportedVersion {
        /// Version in the file.
        found: u16,
        /// Version this build reads and writes.
        supported: u16,
    },
    /// A delta cannot be applied to this map.
    #[error("cannot apply the delta: {0}")]
    DeltaMismatch(String),
    /// Reading or writing a file failed.
    #[error("{action} `{path}`: {source}")]
    Io {
        /// "cannot read", "cannot write", ...
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
}

impl CompactError {
    /// A [`CompactError::Malformed`] error.
    pub(crate) fn at(place: Place, field: &'static str, reason: impl Into<String>) -> Self {
        Self::Malformed {
            place,
            field,
            reason: reason.into(),
        }
    }
}
