//! # mb-gltf: glTF binary (`.glb`) output and input for triangle meshes
//!
//! [`to_glb_bytes`] / [`write_glb`] store a [`mb_core::TriangleMesh`] as one glTF 2.0 node
//! holding one indexed triangle primitive (Khronos glTF 2.0 specification):
//!
//! - `POSITION` as f32 **relative to an origin** (by default the centre of the bounding box)
//!   that is written as the node's `translation` in JSON doubles, so large georeferenced
//!   coordinates keep their precision (f32 world coordinates would round to centimetres at
//!   100 km); `min`/`max` as the spec requires;
//! - `NORMAL` (unit), `COLOR_0` (from `face_colors`, linear light as normalised u16, so the
//!   sRGB bytes come back exactly), one float custom attribute `_NAME` per face scalar
//!   (`_PLANARITY`, `_PLANE_SOURCE`, `_TEMPERATURE`, ...), u32 indices (componentType 5125);
//! - `asset.generator` naming meshbench; a double-sided, non-metallic material.
//!
//! glTF attributes are per vertex and the mesh's are per face: where the mesh has per-face
//! attributes, each mesh vertex is split into one output vertex per distinct set of the
//! adjacent faces' attributes (bit-exact: flat shading, exact colours and scalars; voxel
//! planes' vertices are already per polygon, so nothing is duplicated there). Without them,
//! vertices are shared and get area-weighted normals. The triangles and their order are kept
//! exactly. A GLB is limited to 4 GiB (u32 lengths): a larger mesh is refused before anything
//! is built, with [`GltfError::TooLarge`] advising binary PLY or meshing a smaller region.
//!
//! [`GlbCompression::Meshopt`] codes every buffer view with `EXT_meshopt_compression`
//! (meshoptimizer's lossless codecs): the same mesh, bit for bit, in 35–60 % of the bytes on
//! the 3DTK sample's meshes, for readers with the extension (three.js's `MeshoptDecoder`).
//!
//! [`from_glb_bytes`] / [`read_glb`] read such a file (or any GLB whose triangle lists lie in
//! its BIN chunk, plain or meshopt-coded) back; every count and offset is checked against the
//! bytes present before anything is allocated, and errors give the byte offset or the JSON
//! pointer.
//!
//! ```
//! use mb_core::TriangleMesh;
//! use nalgebra::Point3;
//!
//! let mesh = TriangleMesh {
//!     vertices: vec![
//!         Point3::new(500_000.0, 5_000_000.0, 10.0),
//!         Point3::new(500_001.0, 5_000_000.0, 10.0),
//!         Point3::new(500_000.0, 5_000_001.0, 10.0),
//!     ],
//!     triangles: vec![[0, 1, 2]],
//!     face_colors: Some(vec![[200, 30, 7]]),
//!     ..TriangleMesh::default()
//! };
//! let glb = mb_gltf::to_glb_bytes(&mesh, &mb_gltf::GlbOptions::default()).unwrap();
//! assert_eq!(&glb[..4], b"glTF");
//! let back = mb_gltf::from_glb_bytes(&glb).unwrap();
//! assert_eq!(back.triangles, mesh.triangles);
//! assert_eq!(back.face_colors, mesh.face_colors);
//! // Millimetres survive at 5,000 km from the frame's origin.
//! assert!((back.vertices[1] - mesh.vertices[1]).norm() < 1e-6);
//! assert!(mb_gltf::from_glb_bytes(&glb[..40]).is_err());
//! ```

mod accessor;
mod color;
mod container;
mod error;
mod layout;
mod meshopt;
mod names;
mod options;
mod read;
mod write;

pub use container::GLB_LIMIT;
pub use error::GltfError;
pub use options::{GlbCompression, GlbOptions, Normals, ScalarColors, VertexColors};
pub use read::{from_glb_bytes, read_glb};
pub use write::{to_glb_bytes, write_glb, GENERATOR};
