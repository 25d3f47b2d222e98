//! The crate's error type.

use std::path::PathBuf;

/// What went wrong writing or reading a GLB, and where.
#[derive(Debug, thiserror::Error)]
pub enum GltfError {
    /// The mesh to write is inconsistent (index out of range, non-finite vertex, attribute
    /// length).
    #[error("cannot write the mesh as glTF: {0}")]
    InvalidMesh(#[from] mb_core::MeshValidationError),
    /// The GLB would pass the format's 4 GiB limit (its length fields are 32-bit).
    #[error(
        "the mesh needs a {bytes}-byte GLB ({vertices} vertices, {triangles} triangles) but a GLB \
         holds at most {limit} bytes (u32 lengths); write it as binary PLY (`-o mesh.ply`), or mesh \
         a smaller region (crop the input) and write several GLB files"
    )]
    TooLarge {
        /// Bytes the GLB would take.
        bytes: u64,
        /// The format's limit.
        limit: u64,
        /// Vertices the GLB would hold (after the per-face split).
        vertices: u64,
        /// Triangles.
        triangles: u64,
    },
    /// [`crate::VertexColors::Scalar`] names a face scalar the mesh does not have.
    #[error("no face scalar `{name}` to colour by; the mesh has: {}", if available.is_empty() { "none".to_string() } else { available.join(", ") })]
    NoSuchScalar {
        /// The name asked for.
        name: String,
        /// The mesh's face scalars.
        available: Vec<String>,
    },
    /// The GLB container (header or chunk) is malformed at `offset`.
    #[error("GLB container, byte {offset}: {reason}")]
    Container {
        /// Byte offset in the file.
        offset: u64,
        /// What is wrong.
        reason: String,
    },
    /// The JSON chunk is not valid glTF JSON.
    #[error(
        "GLB JSON chunk (starts at byte {chunk_offset}), line {line}, column {column}: {reason}"
    )]
    Json {
        /// Byte offset of the JSON chunk's data in the file.
        chunk_offset: u64,
        /// 1-based line in the JSON text.
        line: usize,
        /// 1-based column in the JSON text.
        column: usize,
        /// The parser's message.
        reason: String,
    },
    /// A value of the glTF document is invalid or inconsistent with the binary chunk.
    #[error("glTF document at `{pointer}`: {reason}")]
    Document {
        /// JSON pointer of the offending field (`/accessors/3/count`).
        pointer: String,
        /// What is wrong.
        reason: String,
    },
    /// The document uses a glTF feature this reader does not handle.
    #[error("glTF document at `{pointer}`: unsupported: {reason}")]
    Unsupported {
        /// JSON pointer of the field.
        pointer: String,
        /// What is not supported.
        reason: String,
    },
    /// Reading or writing the file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// An error in a named file.
    #[error("{}: {source}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// The error.
        source: Box<GltfError>,
    },
}

impl GltfError {
    /// A [`GltfError::Document`] error.
    pub(crate) fn doc(pointer: impl Into<String>, reason: impl Into<String>) -> GltfError {
        GltfError::Document {
            pointer: pointer.into(),
            reason: reason.into(),
        }
    }

    /// A [`GltfError::Unsupported`] error.
    pub(crate) fn unsupported(pointer: impl Into<String>, reason: impl Into<String>) -> GltfError {
        GltfError::Unsupported {
            pointer: pointer.into(),
            reason: reason.into(),
        }
    }

    /// A [`GltfError::Container`] error.
    pub(crate) fn container(offset: u64, reason: impl Into<String>) -> GltfError {
        GltfError::Container {
            offset,
            reason: reason.into(),
        }
    }
}
