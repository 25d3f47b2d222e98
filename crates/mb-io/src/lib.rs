//! mb-io: point-cloud readers and mesh writers.
//!
//! API contract (other crates code against these names; the bodies are being filled in):
//! - [`read_input`]: read a file or a 3DTK scan folder into an [`mb_core::Ensemble`] in metric,
//!   right-handed, z-up world coordinates.
//! - [`write_mesh`]: write a mesh atomically as binary/ascii PLY or OBJ.

use std::path::{Path, PathBuf};

use mb_core::{Ensemble, TriangleMesh};

/// Input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFormat {
    /// Stanford PLY (ascii, binary little/big endian).
    Ply,
    /// Point Cloud Library PCD (ascii, binary, binary_compressed).
    Pcd,
    /// Whitespace- or comma-separated text with a column spec.
    Xyz,
    /// ASPRS LAS / LAZ.
    Las,
    /// A 3DTK scan folder (uos family).
    Dtk,
}

/// Options for [`read_input`].
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// Force a format instead of detecting it.
    pub format: Option<InputFormat>,
    /// Column spec for text formats, e.g. `"x,y,z,intensity"`.
    pub columns: Option<String>,
    /// 3DTK: first scan index to read (inclusive).
    pub start: Option<usize>,
    /// 3DTK: last scan index to read (inclusive).
    pub end: Option<usize>,
    /// Make NaN/Inf points an error instead of dropping them.
    pub strict_nonfinite: bool,
    /// 3DTK `uosr`: the fourth column holds temperature (°C, the thermal scan sets) rather than
    /// reflectance.
    pub reflectance_is_temperature: bool,
}

/// What [`read_input`] returns.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The scans.
    pub ensemble: Ensemble,
    /// Name of the detected format, e.g. `"ply binary_little_endian"`, `"3dtk uosr"`.
    pub format: String,
    /// Points dropped because a coordinate was NaN or infinite.
    pub dropped_nonfinite: usize,
    /// Human-readable warnings (already counted, for the caller to print once).
    pub warnings: Vec<String>,
}

/// Mesh output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// Binary little-endian PLY (default).
    PlyBinary,
    /// ASCII PLY.
    PlyAscii,
    /// Wavefront OBJ.
    Obj,
}

/// I/O errors; every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// Anything else, with the file.
    #[error("{path}: {message}")]
    Other {
        /// File.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// Read a file or 3DTK folder.
pub fn read_input(path: &Path, options: &ReadOptions) -> Result<Loaded, IoError> {
    let _ = options;
    Err(IoError::Other {
        path: path.to_path_buf(),
        message: "reader not implemented yet".into(),
    })
}

/// Write a mesh atomically; returns the bytes written.
pub fn write_mesh(path: &Path, mesh: &TriangleMesh, format: MeshFormat) -> Result<u64, IoError> {
    let _ = (mesh, format);
    Err(IoError::Other {
        path: path.to_path_buf(),
        message: "writer not implemented yet".into(),
    })
}
