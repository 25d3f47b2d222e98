//! Errors of the map and its files.

use std::path::PathBuf;

use crate::key::VoxelKey;

/// Why a map operation failed. Each message says what is wrong and what to do.
#[derive(Debug, thiserror::Error)]
pub enum VoxelMapError {
    /// The voxel size is not a finite positive number of metres.
    #[error("voxel size {0} is invalid: give a finite edge length in metres greater than 0")]
    InvalidVoxelSize(f64),
    /// A point is NaN or infinite.
    #[error("point {index} is not finite: drop NaN/inf points before inserting")]
    NonFinitePoint {
        /// Index of the point in the slice.
        index: usize,
    },
    /// A coordinate is too far from the origin for this voxel size (|p/s| must stay below 2^30).
    #[error("point {index} lies {coordinate} m from the origin, more than 2^30 voxels of {voxel_size} m: shift the cloud to a local origin (Ensemble::georef_offset) or use a larger voxel size")]
    OutOfRange {
        /// Index of the point (usize::MAX for the sensor origin).
        index: usize,
        /// The offending coordinate.
        coordinate: f64,
        /// The map's voxel size.
        voxel_size: f64,
    },
    /// An attribute slice does not have one value per point.
    #[error("attribute `{attribute}` has {found} values for {expected} points")]
    AttributeLength {
        /// Attribute name.
        attribute: &'static str,
        /// Number of points.
        expected: usize,
        /// Number of values.
        found: usize,
    },
    /// `remove` was given points the map does not hold (not the scan that was inserted).
    #[error("cannot remove: voxel {key:?} holds {held} points but the removed scan puts {removed} there; remove exactly the scan that was inserted (same points, same sensor origin)")]
    RemoveMismatch {
        /// The first voxel (in key order) that does not hold enough points.
        key: VoxelKey,
        /// Points the map holds there.
        held: u32,
        /// Points the removed scan would take away.
        removed: u32,
    },
    /// A voxel would reach 2^21 points ([`crate::stats::MAX_VOXEL_POINTS`], the bound of exact
    /// statistics); that voxel's new points were not added.
    #[error("voxel {0:?} would hold 2^21 (2,097,152) points or more, the most one voxel keeps exactly; its new points were not added: use a smaller voxel size, or thin the points first")]
    CountOverflow(VoxelKey),
    /// Two maps of different voxel sizes cannot be merged.
    #[error("cannot merge a map of voxel size {other} m into one of {this} m: build both parts at the same voxel size")]
    VoxelSizeMismatch {
        /// This map's voxel size.
        this: f64,
        /// The other map's voxel size.
        other: f64,
    },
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
    /// The file is not a voxel map written by this crate.
    #[error("`{path}` is not a voxel-planes map (wrong magic bytes); it must be a file written by VoxelMap::save")]
    NotAVoxelMap {
        /// The file.
        path: PathBuf,
    },
    /// The file was written by a newer (or unknown) format version.
    #[error("`{path}` uses voxel-map format version {found}; this build reads version {supported}: upgrade mb-voxel-planes or re-create the map")]
    UnsupportedVersion {
        /// The file.
        path: PathBuf,
        /// Version in the file.
        found: u32,
        /// Version this build reads and writes.
        supported: u32,
    },
    /// The file is shorter or longer than its header says (truncated copy, partial download).
    #[error("`{path}` is damaged: its header announces {voxels} voxels ({expected} bytes) but the file has {found} bytes; re-copy or re-create it")]
    Truncated {
        /// The file.
        path: PathBuf,
        /// Voxels announced by the header.
        voxels: u64,
        /// Expected file length.
        expected: u64,
        /// Actual length.
        found: u64,
    },
    /// The contents fail a consistency check (checksum, ordering, non-finite values).
    #[error("`{path}` is damaged: {reason}; re-copy or re-create it")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What check failed.
        reason: String,
    },
}
