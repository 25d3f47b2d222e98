//! The crate's error type.

use std::path::PathBuf;

use mb_core::MeshValidationError;

/// What went wrong in an evaluation, a plot or a render, and how to fix it.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// The mesh has no triangle, so there is no surface to measure against.
    #[error("the mesh has no triangles: nothing to measure distances to (did the mesher fail silently?)")]
    EmptyMesh,
    /// The mesh is inconsistent (index out of range, NaN vertex, attribute length).
    #[error("the mesh is invalid: {0}; fix the mesher output (TriangleMesh::validate must pass)")]
    InvalidMesh(#[from] MeshValidationError),
    /// Every triangle has zero area, so the surface cannot be sampled by area.
    #[error("the mesh's total area is zero (all {triangles} triangles are degenerate): cannot sample it by area")]
    ZeroAreaMesh {
        /// Triangle count.
        triangles: usize,
    },
    /// A point set that must not be empty was empty.
    #[error("the {what} point set is empty; pass at least one point")]
    EmptyPoints {
        /// Which point set.
        what: &'static str,
    },
    /// A point is NaN or infinite.
    #[error("{what} point {index} is not finite; validate the cloud (PointCloud::validate) first")]
    NonFinitePoint {
        /// Which point set.
        what: &'static str,
        /// Index of the point.
        index: usize,
    },
    /// A parameter is out of its valid range.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The value given, formatted.
        value: String,
        /// What the valid range is.
        reason: &'static str,
    },
    /// A named per-face scalar was asked for but the mesh does not carry it.
    #[error("the mesh has no face scalar `{name}` (available: {available:?}); pick one of those or use ColorMode::Normal")]
    MissingScalar {
        /// The name asked for.
        name: String,
        /// The names the mesh carries.
        available: Vec<String>,
    },
    /// A mesh was to be drawn in its own colours but carries none.
    #[error(
        "the mesh has no face colours; colour it from a cloud with RGB, or use ColorMode::Normal"
    )]
    MissingColors,
    /// Per-element values do not match the element count.
    #[error("{what} has {found} values for {expected} elements")]
    LengthMismatch {
        /// Which input.
        what: &'static str,
        /// Elements.
        expected: usize,
        /// Values given.
        found: usize,
    },
    /// Reading or writing a file failed.
    #[error("cannot write {path}: {source}; check that the directory exists and is writable")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// Drawing a chart or text failed inside plotters.
    #[error("drawing {what} failed: {message}")]
    Draw {
        /// What was drawn.
        what: String,
        /// The backend's message.
        message: String,
    },
    /// Encoding an image failed.
    #[error("encoding PNG {path} failed: {message}")]
    Encode {
        /// The file.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
}
