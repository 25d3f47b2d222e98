//! Options of the GLB writer.

use mb_core::Rgb;
use nalgebra::{Point3, Vector3};

/// How [`crate::to_glb_bytes`] lays the mesh out.
#[derive(Debug, Clone, Default)]
pub struct GlbOptions {
    /// The origin positions are stored relative to (`None`: the centre of the vertices'
    /// bounding box). It is written as the node's `translation`, as JSON doubles.
    pub origin: Option<Point3<f64>>,
    /// Added to the node's `translation`, so a GLB of a mesh in a local frame carries the
    /// georeferenced position (pass `mb_core::Ensemble::georef_offset`). Zero by default.
    pub georef_offset: Vector3<f64>,
    /// Where `NORMAL` comes from.
    pub normals: Normals,
    /// Where `COLOR_0` comes from.
    pub colors: VertexColors,
    /// How the buffer views are coded.
    pub compression: GlbCompression,
}

/// The coding of a GLB's buffer views.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum GlbCompression {
    /// Plain little-endian arrays: every glTF reader opens the file.
    #[default]
    None,
    /// `EXT_meshopt_compression`, lossless (meshoptimizer's vertex and index codecs): the
    /// same mesh in 35–60 % of the bytes on the 3DTK sample's meshes (once gzip'd, smaller
    /// only where the vertices are distinct, as voxel planes' are); needs a reader with the
    /// extension (three.js with `MeshoptDecoder`, gltfpack, Blender, this crate).
    Meshopt,
}

/// The `NORMAL` attribute.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Normals {
    /// The mesh's face normals (flat shading; a vertex is split where its faces' normals
    /// differ), or area-weighted vertex normals when the mesh has none.
    #[default]
    Faces,
    /// Area-weighted vertex normals (smooth shading, shared vertices) even when the mesh has
    /// face normals.
    Smooth,
    /// No `NORMAL` attribute (viewers compute flat normals).
    Off,
}

/// The `COLOR_0` attribute.
#[derive(Debug, Clone, Default)]
pub enum VertexColors {
    /// The mesh's face colours, exact (a vertex is split where its faces' colours differ);
    /// no `COLOR_0` when the mesh has none.
    #[default]
    Faces,
    /// Per mesh vertex the area-weighted mean (in linear light) of the adjacent faces'
    /// colours: smooth colour, shared vertices; no `COLOR_0` when the mesh has none.
    SmoothFaces,
    /// A face scalar through a colour map (faces exact, as with [`VertexColors::Faces`]).
    Scalar(ScalarColors),
    /// No `COLOR_0` attribute.
    Off,
}

/// A face scalar drawn through a colour map.
#[derive(Debug, Clone)]
pub struct ScalarColors {
    /// The face scalar's name (`planarity`, `temperature`, ...); a missing name is an error.
    pub name: String,
    /// The values mapped to the colour map's ends (`None`: the finite values' min and max).
    pub range: Option<(f64, f64)>,
    /// The colour map from `[0, 1]` (clamped) to sRGB; NaN values are passed as NaN.
    pub colormap: fn(f64) -> Rgb,
}
