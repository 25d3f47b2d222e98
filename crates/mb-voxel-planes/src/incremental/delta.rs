//! The change one incremental update makes to the mesh.

use crate::key::VoxelKey;
use crate::mesh::polygon::Polygon;

/// The change produced by one [`crate::incremental::IncrementalMap::update`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MeshDelta {
    /// Voxels whose polygon is new or different, with the new polygon, sorted by key.
    pub changed: Vec<(VoxelKey, Polygon)>,
    /// Voxels that lost their polygon, sorted by key.
    pub deleted: Vec<VoxelKey>,
    /// Windows re-solved.
    pub recomputed: usize,
    /// Whether the whole map was re-meshed (first update, changed parameters, loaded map, or
    /// more than a quarter of the voxels touched).
    pub full: bool,
}
