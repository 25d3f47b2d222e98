//! The global sums of a map without its voxels.

use crate::error::VoxelMapError;
use crate::map::VoxelMap;

impl VoxelMap {
    /// A map with no voxels and no points that carries this map's global sums: the points
    /// inserted without a sensor origin (which orient the voxels no sensor saw) and the
    /// attribute flags. Merged into a tile's owner together with the tile's pieces
    /// ([`VoxelMap::split_tiles`]) of every part, it makes the owner's map mesh as the whole
    /// map does.
    ///
    /// # Errors
    /// As [`VoxelMap::restrict`].
    pub fn global_part(&self) -> Result<VoxelMap, VoxelMapError> {
        self.rebuilt(true, Vec::new())
    }
}
