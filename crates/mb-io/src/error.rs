//! The crate's error type: every variant names the file and, where it applies, the line, byte
//! offset, point index or field.

use std::path::PathBuf;

/// An I/O, format or content error. Every variant names the file; the `Display` text says what
/// is wrong, where, and (where there is one) how to fix it.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file or folder could not be opened or read.
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        /// File.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The output could not be written (nothing was left at the target: writes are atomic).
    #[error("{}: cannot write: {source} (the target was left untouched)", path.display())]
    Write {
        /// File.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The format could not be told from the extension or the contents.
    #[error("{}: unknown format: {reason} (supported: .ply .pcd .xyz .txt .csv .pts .las .laz .bin, a 3DTK folder of scanNNN.3d files; or force one with the format option)", path.display())]
    UnknownFormat {
        /// File.
        path: PathBuf,
        /// Why detection failed.
        reason: String,
    },
    /// A malformed header line.
    #[error("{} line {line}: {message}", path.display())]
    Header {
        /// File.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A field that is not a number.
    #[error("{} line {line}: field {field} '{text}' is not a number", path.display())]
    NotANumber {
        /// File.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// 1-based field (column) number.
        field: usize,
        /// The offending text (at most 40 characters).
        text: String,
    },
    /// A data line with the wrong number of fields.
    #[error("{} line {line}: expected {expected} fields ({layout}) but found {found}", path.display())]
    ColumnCount {
        /// File.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// Expected number of fields.
        expected: usize,
        /// Number found.
        found: usize,
        /// The layout that set the expectation, e.g. `3dtk uosr: x y z reflectance`.
        layout: String,
    },
    /// The header promises more data than the file holds (detected before allocating).
    #[error("{}: header claims {claimed} {what} of {item_bytes} bytes but only {available} bytes follow the header at byte {offset}", path.display())]
    SizeMismatch {
        /// File.
        path: PathBuf,
        /// Element / point count claimed by the header.
        claimed: u64,
        /// What is counted (`vertices`, `points`, `faces`).
        what: String,
        /// Minimum bytes per item.
        item_bytes: u64,
        /// Bytes left in the file after the header.
        available: u64,
        /// Byte offset where the body starts.
        offset: u64,
    },
    /// A raw float32 record file whose size is not a whole number of records of the layout.
    #[error("{}: {size} bytes is not a whole number of {record_bytes}-byte records (layout {layout}): {records} whole records and {leftover} bytes left over; check the record layout (--columns; KITTI .bin: x,y,z,intensity; nuScenes .pcd.bin: x,y,z,intensity,ring; SUN RGB-D: x,y,z,r,g,b)", path.display())]
    RecordSize {
        /// File.
        path: PathBuf,
        /// File size in bytes.
        size: u64,
        /// Bytes per record (4 per field of the layout).
        record_bytes: u64,
        /// The layout, e.g. `x,y,z,intensity`.
        layout: String,
        /// Whole records in the file.
        records: u64,
        /// Bytes after the last whole record.
        leftover: u64,
    },
    /// The binary body ended early.
    #[error("{}: truncated at byte {offset}: {message}", path.display())]
    Truncated {
        /// File.
        path: PathBuf,
        /// Byte offset where more data was expected.
        offset: u64,
        /// What was being read.
        message: String,
    },
    /// Invalid binary or structural content at a byte offset (bad list count, index out of range,
    /// corrupt compression).
    #[error("{}: byte {offset}: {message}", path.display())]
    Corrupt {
        /// File.
        path: PathBuf,
        /// Byte offset.
        offset: u64,
        /// What is wrong.
        message: String,
    },
    /// Invalid content at a text line (e.g. a face index out of range in an ascii PLY).
    #[error("{} line {line}: {message}", path.display())]
    Content {
        /// File.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A NaN or infinite coordinate while `strict_nonfinite` is set.
    #[error("{} {location}: non-finite coordinate (NaN or infinity); unset strict_nonfinite to drop such points instead", path.display())]
    NonFinite {
        /// File.
        path: PathBuf,
        /// `line 17`, `vertex 5`, `point 3`.
        location: String,
    },
    /// A 3DTK scan without its pose file.
    #[error("{}: missing pose file: scan {scan} needs {} (or a .frames file next to it)", path.display(), path.display())]
    MissingPose {
        /// The missing `.pose` path.
        path: PathBuf,
        /// The scan (`scan003`).
        scan: String,
    },
    /// A malformed pose / frames file.
    #[error("{} line {line}: {message}", path.display())]
    Pose {
        /// File.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A 3DTK folder without scans in the requested range.
    #[error("{}: no scanNNN.3d files{range} in this folder", path.display())]
    NoScans {
        /// Folder.
        path: PathBuf,
        /// ` in range 3..=5` or empty.
        range: String,
    },
    /// The file held no (finite) point.
    #[error("{}: empty cloud: no points{detail}", path.display())]
    EmptyCloud {
        /// File.
        path: PathBuf,
        /// E.g. ` (12 non-finite points were dropped)`.
        detail: String,
    },
    /// An error reported by the `las` crate.
    #[error("{}: LAS/LAZ: {message}", path.display())]
    Las {
        /// File.
        path: PathBuf,
        /// The crate's message.
        message: String,
    },
    /// An invalid read option (column spec, forced format that does not fit).
    #[error("{}: invalid option: {message}", path.display())]
    InvalidOption {
        /// File.
        path: PathBuf,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A mesh or cloud that cannot be written as given.
    #[error("{}: cannot write this data: {message}", path.display())]
    InvalidData {
        /// File.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

impl IoError {
    /// The file the error is about.
    pub fn path(&self) -> &std::path::Path {
        match self {
            IoError::Read { path, .. }
            | IoError::Write { path, .. }
            | IoError::UnknownFormat { path, .. }
            | IoError::Header { path, .. }
            | IoError::NotANumber { path, .. }
            | IoError::ColumnCount { path, .. }
            | IoError::SizeMismatch { path, .. }
            | IoError::RecordSize { path, .. }
            | IoError::Truncated { path, .. }
            | IoError::Corrupt { path, .. }
            | IoError::Content { path, .. }
            | IoError::NonFinite { path, .. }
            | IoError::MissingPose { path, .. }
            | IoError::Pose { path, .. }
            | IoError::NoScans { path, .. }
            | IoError::EmptyCloud { path, .. }
            | IoError::Las { path, .. }
            | IoError::InvalidOption { path, .. }
            | IoError::InvalidData { path, .. } => path,
        }
    }
}

/// Shorten a token for an error message.
pub(crate) fn snippet(bytes: &[u8]) -> String {
    let s = String::from_utf8_lossy(bytes);
    if s.chars().count() > 40 {
        let mut t: String = s.chars().take(40).collect();
        t.push('…');
        t
    } else {
        s.into_owned()
    }
}
