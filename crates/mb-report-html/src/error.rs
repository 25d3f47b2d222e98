//! The errors of this crate.

/// What went wrong writing a page.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A mesh does not hold together (an index past the vertices, a per-face array of the
    /// wrong length).
    #[error("mesh '{name}' cannot be shown: {reason}")]
    InvalidMesh {
        /// The mesh's name in the scene.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// Reading a file the page embeds (an SVG plot) or writing the page failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The scene description could not be serialised.
    #[error("scene '{scene}': {source}")]
    Json {
        /// The scene's title.
        scene: String,
        /// The underlying error.
        source: serde_json::Error,
    },
    /// A mesh could not be written as glTF binary.
    #[error("mesh '{name}' as glTF: {source}")]
    Gltf {
        /// The mesh's name in the scene.
        name: String,
        /// The underlying error.
        source: mb_gltf::GltfError,
    },
}
