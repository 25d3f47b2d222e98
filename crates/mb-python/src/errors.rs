//! The workspace's typed errors as Python exceptions, with the command line's messages.
//!
//! Bad parameters, inputs and files raise `ValueError`; a file that cannot be opened, read or
//! written raises the matching `OSError` subclass (`FileNotFoundError`, `PermissionError`, ...).

use mb_core::MeshError;
use mb_eval::EvalError;
use mb_io::IoError;
use mb_voxel_planes::VoxelMapError;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyPermissionError, PyValueError};
use pyo3::PyErr;

/// An OS error with the workspace's message (path and what to do) in the right subclass.
fn os_error(kind: std::io::ErrorKind, message: String) -> PyErr {
    match kind {
        std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
        std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
        _ => PyOSError::new_err(message),
    }
}

/// A mesher's error: always the caller's input or parameters.
pub fn mesh_error(e: MeshError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A reader's or writer's error.
pub fn io_error(e: IoError) -> PyErr {
    match &e {
        IoError::Read { source, .. } | IoError::Write { source, .. } => {
            os_error(source.kind(), e.to_string())
        }
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// A compact map file's error (`path` names the file for a damaged one).
pub fn compact_error(e: mb_voxel_planes::compact::CompactError, path: &str) -> PyErr {
    match &e {
        mb_voxel_planes::compact::CompactError::Io { source, .. } => {
            os_error(source.kind(), e.to_string())
        }
        _ => PyValueError::new_err(format!("{path}: {e}")),
    }
}

/// A GLB reader's or writer's error.
pub fn gltf_error(e: mb_gltf::GltfError) -> PyErr {
    let kind = match &e {
        mb_gltf::GltfError::Io { source, .. } => Some(source.kind()),
        mb_gltf::GltfError::File { source, .. } => match source.as_ref() {
            mb_gltf::GltfError::Io { source, .. } => Some(source.kind()),
            _ => None,
        },
        _ => None,
    };
    match kind {
        Some(kind) => os_error(kind, e.to_string()),
        None => PyValueError::new_err(e.to_string()),
    }
}

/// A voxel map's error; `prefix` names the mesher as the command line does (`voxel-planes: `).
pub fn map_error(e: VoxelMapError, prefix: &str) -> PyErr {
    match &e {
        VoxelMapError::Io { source, .. } => os_error(source.kind(), e.to_string()),
        _ => PyValueError::new_err(format!("{prefix}{e}")),
    }
}

/// A metric's error.
pub fn eval_error(e: EvalError) -> PyErr {
    match &e {
        EvalError::Io { source, .. } => os_error(source.kind(), e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}
