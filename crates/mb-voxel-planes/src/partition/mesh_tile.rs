//! Meshing one tile of a map.

use std::borrow::Cow;

use crate::error::VoxelMapError;
use crate::map::VoxelMap;
use crate::mesh::{MeshParams, VoxelPolygons};
use crate::partition::tiling::{halo_blocks, TileId, Tiling};

impl VoxelMap {
    /// The polygons of the voxels in `tile`, exactly those of [`VoxelMap::mesh`] of the whole
    /// map whose keys lie in the tile, in key order — provided this map holds the tile's halo
    /// ([`halo_blocks`] of `params`): the whole map, a [`VoxelMap::restrict`]ed one, or a
    /// tile's owner merged from pieces and global parts. Blocks beyond the halo are left out
    /// before meshing.
    ///
    /// # Errors
    /// As [`VoxelMap::restrict`].
    pub fn mesh_tile(
        &self,
        tiling: Tiling,
        tile: TileId,
        params: &MeshParams,
    ) -> Result<VoxelPolygons, VoxelMapError> {
        let halo = halo_blocks(params);
        let beyond = self
            .sorted_blocks()
            .iter()
            .any(|(bk, _)| !tiling.in_halo(*bk, tile, halo));
        let map = if beyond {
            Cow::Owned(self.restrict(tiling, tile, halo)?)
        } else {
            Cow::Borrowed(self)
        };
        let mut polygons = map.mesh(params);
        polygons.polygons.retain(|p| tiling.tile_of(p.key) == tile);
        Ok(polygons)
    }
}
